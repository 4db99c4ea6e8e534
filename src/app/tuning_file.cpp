#include "tuning_file.h"

#include <algorithm>
#include <filesystem>

#include "bodynav/common/config_reader.h"

namespace fs = std::filesystem;

namespace bodynav::app {

namespace {

core::Tuning read(config::Reader& r) {
  core::Tuning t;
  if (auto s = r.optionalChild("loop"))
    t.loop.rate_hz = s->number("rate_hz", 1, 30, t.loop.rate_hz);
  if (auto s = r.optionalChild("features")) {
    t.features.type = s->choice("type", {"orb", "sift"}, t.features.type);
    t.features.per_camera = static_cast<size_t>(
        s->integer("per_camera", 50, 2000, static_cast<long>(t.features.per_camera)));
    t.features.ratio = s->number("ratio", 0.5, 0.95, t.features.ratio);
    t.features.min_matches =
        static_cast<int>(s->integer("min_matches", 4, 200, t.features.min_matches));
    t.features.track_cone_deg = s->number("track_cone_deg", 5, 90, t.features.track_cone_deg);
    t.features.track_axis_search = s->boolean("track_axis_search", t.features.track_axis_search);
    t.features.max_turn_rate_deg_s =
        s->number("max_turn_rate_deg_s", 30, 3600, t.features.max_turn_rate_deg_s);
  }
  if (auto s = r.optionalChild("graph")) {
    t.graph.new_node_similarity =
        s->number("new_node_similarity", 1, 256, t.graph.new_node_similarity);
    t.graph.max_nodes = static_cast<size_t>(
        s->integer("max_nodes", 10, 100000, static_cast<long>(t.graph.max_nodes)));
    t.graph.new_node_overlap = s->number("new_node_overlap", 0.05, 0.95, t.graph.new_node_overlap);
    t.graph.min_node_matches = static_cast<size_t>(
        s->integer("min_node_matches", 4, 2000, static_cast<long>(t.graph.min_node_matches)));
    t.graph.finish_min_frames = static_cast<size_t>(
        s->integer("finish_min_frames", 0, 1000, static_cast<long>(t.graph.finish_min_frames)));
    t.graph.back_turn_deg = s->number("back_turn_deg", 0, 180, t.graph.back_turn_deg);
    t.graph.track_correct_max_s =
        s->number("track_correct_max_s", 0, 600, t.graph.track_correct_max_s);
    t.graph.departure_lead_s = s->number("departure_lead_s", 0, 60, t.graph.departure_lead_s);
    t.graph.arrival_lead = s->boolean("arrival_lead", t.graph.arrival_lead);
    t.graph.departure_travel = s->boolean("departure_travel", t.graph.departure_travel);
    t.graph.new_node_turn_deg = s->number("new_node_turn_deg", 0, 180, t.graph.new_node_turn_deg);
    t.graph.new_node_turn_min_s =
        s->number("new_node_turn_min_s", 0, 600, t.graph.new_node_turn_min_s);
    t.graph.max_node_interval_s =
        s->number("max_node_interval_s", 0, 600, t.graph.max_node_interval_s);
    t.graph.features_per_node = static_cast<size_t>(
        s->integer("features_per_node", 20, 2000, static_cast<long>(t.graph.features_per_node)));
  }
  if (auto s = r.optionalChild("filter")) {
    t.filter.neighbourhood_hops =
        static_cast<int>(s->integer("neighbourhood_hops", 1, 50, t.filter.neighbourhood_hops));
    t.filter.transition_sigma_hops =
        s->number("transition_sigma_hops", 0.1, 20, t.filter.transition_sigma_hops);
    t.filter.epsilon = s->number("epsilon", 1e-6, 1000, t.filter.epsilon);
    t.filter.likelihood_exponent =
        s->number("likelihood_exponent", 0.01, 1, t.filter.likelihood_exponent);
    t.filter.lost_confidence = s->number("lost_confidence", 0, 1, t.filter.lost_confidence);
    t.filter.widen_matches =
        static_cast<int>(s->integer("widen_matches", 0, 2000, t.filter.widen_matches));
    t.filter.widen_prior = s->number("widen_prior", 1e-6, 1, t.filter.widen_prior);
    t.filter.global_check_frames =
        static_cast<int>(s->integer("global_check_frames", 0, 1000, t.filter.global_check_frames));
    t.filter.global_ratio = s->number("global_ratio", 1, 10, t.filter.global_ratio);
    t.filter.global_min_matches =
        static_cast<int>(s->integer("global_min_matches", 4, 2000, t.filter.global_min_matches));
    t.filter.advance_bias = s->number("advance_bias", 0, 5, t.filter.advance_bias);
    t.filter.verify_bin_deg = s->number("verify_bin_deg", 0, 45, t.filter.verify_bin_deg);
    t.filter.verify_track_deg = s->number("verify_track_deg", 0, 180, t.filter.verify_track_deg);
    t.filter.global_verify_deg = s->number("global_verify_deg", 0, 180, t.filter.global_verify_deg);
    t.filter.global_verify_hop_deg =
        s->number("global_verify_hop_deg", 0, 90, t.filter.global_verify_hop_deg);
  }
  if (auto s = r.optionalChild("guide")) {
    t.guide.smoothing_s = s->number("smoothing_s", 0, 10, t.guide.smoothing_s);
    t.guide.hysteresis_deg = s->number("hysteresis_deg", 0, 90, t.guide.hysteresis_deg);
    t.guide.arrive_confidence = s->number("arrive_confidence", 0, 1, t.guide.arrive_confidence);
    t.guide.gamma_gate_deg = s->number("gamma_gate_deg", 1, 180, t.guide.gamma_gate_deg);
    t.guide.gamma_gain = s->number("gamma_gain", 0, 1, t.guide.gamma_gain);
    t.guide.gamma_fallback_mad_deg =
        s->number("gamma_fallback_mad_deg", 0, 180, t.guide.gamma_fallback_mad_deg);
    t.guide.gamma_reanchor_frames =
        static_cast<int>(s->integer("gamma_reanchor_frames", 0, 64, t.guide.gamma_reanchor_frames));
    t.guide.gamma_reanchor_share =
        s->number("gamma_reanchor_share", 0.5, 1, t.guide.gamma_reanchor_share);
    t.guide.homing_weight = s->number("homing_weight", 0, 100, t.guide.homing_weight);
    t.guide.homing_min_consistency =
        s->number("homing_min_consistency", 0, 1, t.guide.homing_min_consistency);
    t.guide.homing_min_matches =
        static_cast<int>(s->integer("homing_min_matches", 4, 2000, t.guide.homing_min_matches));
    {
      // In HomingMethod's order.
      static const std::vector<std::string> kMethods = {"pairwise", "cone", "correct"};
      const std::string m = s->choice("homing_method", kMethods,
                                      kMethods[static_cast<size_t>(t.guide.homing_method)]);
      t.guide.homing_method = static_cast<core::Tuning::Guide::HomingMethod>(
          std::find(kMethods.begin(), kMethods.end(), m) - kMethods.begin());
    }
    t.guide.homing_cone_min_parallax_deg =
        s->number("homing_cone_min_parallax_deg", 0, 45, t.guide.homing_cone_min_parallax_deg);
    t.guide.homing_joint_span_deg =
        s->number("homing_joint_span_deg", 0, 45, t.guide.homing_joint_span_deg);
    t.guide.homing_cone_scale_deg =
        s->number("homing_cone_scale_deg", 0.1, 45, t.guide.homing_cone_scale_deg);
    t.guide.homing_max_arc_deg =
        s->number("homing_max_arc_deg", 1, 360, t.guide.homing_max_arc_deg);
    t.guide.homing_agree_deg = s->number("homing_agree_deg", 0, 180, t.guide.homing_agree_deg);
    t.guide.arrive_parallax_deg =
        s->number("arrive_parallax_deg", 0, 90, t.guide.arrive_parallax_deg);
    t.guide.arrive_dwell_s = s->number("arrive_dwell_s", 0, 600, t.guide.arrive_dwell_s);
    t.guide.arrive_dwell_factor =
        s->number("arrive_dwell_factor", 1, 20, t.guide.arrive_dwell_factor);
    t.guide.arrive_pass_factor = s->number("arrive_pass_factor", 0, 20, t.guide.arrive_pass_factor);
    t.guide.arrive_pass_rise_deg =
        s->number("arrive_pass_rise_deg", 0.5, 90, t.guide.arrive_pass_rise_deg);
    t.guide.arrive_pass_frames =
        static_cast<int>(s->integer("arrive_pass_frames", 1, 9, t.guide.arrive_pass_frames));
    t.guide.arrive_flip_s = s->number("arrive_flip_s", 0, 6, t.guide.arrive_flip_s);
    t.guide.arrive_flip_deg = s->number("arrive_flip_deg", 90, 180, t.guide.arrive_flip_deg);
    t.guide.arrive_frames =
        static_cast<int>(s->integer("arrive_frames", 1, 1000, t.guide.arrive_frames));
    t.guide.arrive_share_of_neighbour =
        s->number("arrive_share_of_neighbour", 0, 10, t.guide.arrive_share_of_neighbour);
    t.guide.arrive_around_off_s =
        s->number("arrive_around_off_s", 0, 60, t.guide.arrive_around_off_s);
    t.guide.arrive_edge_share = s->number("arrive_edge_share", 0, 10, t.guide.arrive_edge_share);
    t.guide.arrive_ring_share = s->number("arrive_ring_share", 0, 10, t.guide.arrive_ring_share);
    t.guide.arrive_ring_off_s = s->number("arrive_ring_off_s", 0, 60, t.guide.arrive_ring_off_s);
    t.guide.arrive_needs_view = s->boolean("arrive_needs_view", t.guide.arrive_needs_view);
    t.guide.arrive_sparse_s = s->number("arrive_sparse_s", 0, 600, t.guide.arrive_sparse_s);
    t.guide.arrive_near_gap_s = s->number("arrive_near_gap_s", 0, 60, t.guide.arrive_near_gap_s);
    t.guide.arrive_spot_p80_deg =
        s->number("arrive_spot_p80_deg", 0, 180, t.guide.arrive_spot_p80_deg);
    t.guide.arrive_spot_share = s->number("arrive_spot_share", 0, 1, t.guide.arrive_spot_share);
    t.guide.arrive_spot_max_gap_s =
        s->number("arrive_spot_max_gap_s", 0, 600, t.guide.arrive_spot_max_gap_s);
    t.guide.arrive_near_s = s->number("arrive_near_s", 0, 600, t.guide.arrive_near_s);
    t.guide.arrive_near_hops =
        static_cast<int>(s->integer("arrive_near_hops", 1, 50, t.guide.arrive_near_hops));
    t.guide.blocked_s = s->number("blocked_s", 0, 60, t.guide.blocked_s);
    t.guide.blocked_parallax_deg =
        s->number("blocked_parallax_deg", 0, 45, t.guide.blocked_parallax_deg);
    t.guide.blocked_share = s->number("blocked_share", 0, 1, t.guide.blocked_share);
    t.guide.blocked_share_held = s->boolean("blocked_share_held", t.guide.blocked_share_held);
    t.guide.retreat_s = s->number("retreat_s", 0, 60, t.guide.retreat_s);
    t.guide.retreat_min_s = s->number("retreat_min_s", 0, 60, t.guide.retreat_min_s);
    t.guide.retreat_end_p80_deg =
        s->number("retreat_end_p80_deg", 0, 180, t.guide.retreat_end_p80_deg);
    t.guide.retreat_pass_deg = s->number("retreat_pass_deg", 0, 180, t.guide.retreat_pass_deg);
    t.guide.retreat_pass_held = s->boolean("retreat_pass_held", t.guide.retreat_pass_held);
    t.guide.retreat_pass_parallax_share =
        s->number("retreat_pass_parallax_share", 0, 1, t.guide.retreat_pass_parallax_share);
    t.guide.retreat_hold_hops = s->integer("retreat_hold_hops", 0, 4, t.guide.retreat_hold_hops);
    t.guide.sidestep_deg = s->number("sidestep_deg", 0, 90, t.guide.sidestep_deg);
    t.guide.sidestep_s = s->number("sidestep_s", 0, 10, t.guide.sidestep_s);
    t.guide.sidestep_looks = s->integer("sidestep_looks", 1, 100, t.guide.sidestep_looks);
    t.guide.approach_parallax_deg =
        s->number("approach_parallax_deg", 0, 90, t.guide.approach_parallax_deg);
    t.guide.approach_max_turn_deg =
        s->number("approach_max_turn_deg", 10, 180, t.guide.approach_max_turn_deg);
    t.guide.turn_spot_deg = s->number("turn_spot_deg", 0, 180, t.guide.turn_spot_deg);
    t.guide.turn_spot_max_s = s->number("turn_spot_max_s", 0.5, 60, t.guide.turn_spot_max_s);
    t.guide.turn_spot_cone_deg =
        s->number("turn_spot_cone_deg", 10, 90, t.guide.turn_spot_cone_deg);
    t.guide.turn_spot_way_in = s->boolean("turn_spot_way_in", t.guide.turn_spot_way_in);
    t.guide.regress_hold_s = s->number("regress_hold_s", 0, 10, t.guide.regress_hold_s);
    t.guide.detour_after_s = s->number("detour_after_s", 0, 600, t.guide.detour_after_s);
    t.guide.detour_deg = s->number("detour_deg", 10, 135, t.guide.detour_deg);
    t.guide.detour_s = s->number("detour_s", 0.5, 60, t.guide.detour_s);
    t.guide.detour_gap_s = s->number("detour_gap_s", 0, 60, t.guide.detour_gap_s);
    t.guide.ahead_gain = s->number("ahead_gain", 0, 5, t.guide.ahead_gain);
    t.guide.ahead_cone_deg = s->number("ahead_cone_deg", 10, 180, t.guide.ahead_cone_deg);
    t.guide.backtrack_after_s = s->number("backtrack_after_s", 0, 600, t.guide.backtrack_after_s);
    t.guide.backtrack_matches =
        static_cast<int>(s->integer("backtrack_matches", 0, 2000, t.guide.backtrack_matches));
    t.guide.backtrack_factor = s->number("backtrack_factor", 0.1, 10, t.guide.backtrack_factor);
    t.guide.wall_clear_m = s->number("wall_clear_m", 0, 3, t.guide.wall_clear_m);
    t.guide.wall_turn_deg = s->number("wall_turn_deg", 0, 90, t.guide.wall_turn_deg);
    t.guide.walk_speed_mps = s->number("walk_speed_mps", 0.2, 3, t.guide.walk_speed_mps);
    t.guide.track_jump_hops =
        static_cast<int>(s->integer("track_jump_hops", 1, 50, t.guide.track_jump_hops));
    t.guide.measure_cone_deg = s->number("measure_cone_deg", 5, 90, t.guide.measure_cone_deg);
    t.guide.measure_translation = s->boolean("measure_translation", t.guide.measure_translation);
  }
  if (auto s = r.optionalChild("closure")) {
    auto& c = t.closure;
    c.enabled = s->boolean("enabled", c.enabled);
    c.max_words = static_cast<size_t>(
        s->integer("max_words", 1000, 20000000, static_cast<long>(c.max_words)));
    c.word_radius_orb = s->number("word_radius_orb", 1, 128, c.word_radius_orb);
    c.word_radius_sift = s->number("word_radius_sift", 1, 1000, c.word_radius_sift);
    c.candidates =
        static_cast<size_t>(s->integer("candidates", 1, 200, static_cast<long>(c.candidates)));
    c.min_similarity = s->number("min_similarity", 0, 1, c.min_similarity);
    c.window_nodes =
        static_cast<size_t>(s->integer("window_nodes", 2, 200, static_cast<long>(c.window_nodes)));
    c.min_length =
        static_cast<size_t>(s->integer("min_length", 2, 100, static_cast<long>(c.min_length)));
    c.min_score = s->number("min_score", 0.5, 100, c.min_score);
    c.exclude_s = s->number("exclude_s", 0, 3600, c.exclude_s);
    c.verify_min_matches = static_cast<size_t>(
        s->integer("verify_min_matches", 4, 2000, static_cast<long>(c.verify_min_matches)));
    c.follow_resume_matches = static_cast<size_t>(
        s->integer("follow_resume_matches", 4, 2000, static_cast<long>(c.follow_resume_matches)));
    c.confirm_nodes =
        static_cast<size_t>(s->integer("confirm_nodes", 0, 20, static_cast<long>(c.confirm_nodes)));
    c.verify_min_confidence = s->number("verify_min_confidence", 0, 1, c.verify_min_confidence);
    c.max_sector_share = s->number("max_sector_share", 0.1, 1, c.max_sector_share);
    c.max_half_share = s->number("max_half_share", 0.5, 1, c.max_half_share);
    c.max_rotation_error_deg =
        s->number("max_rotation_error_deg", 1, 180, c.max_rotation_error_deg);
    c.retrace_min_s = s->number("retrace_min_s", 0, 3600, c.retrace_min_s);
    c.retrace_follow = s->boolean("retrace_follow", c.retrace_follow);
    c.retrace_max_parallax_deg =
        s->number("retrace_max_parallax_deg", 0, 90, c.retrace_max_parallax_deg);
    c.retrace_link_far = s->boolean("retrace_link_far", c.retrace_link_far);
    c.cross_link_parallax_deg =
        s->number("cross_link_parallax_deg", 0, 90, c.cross_link_parallax_deg);
    c.cross_link_p80_deg = s->number("cross_link_p80_deg", 0, 90, c.cross_link_p80_deg);
    c.cross_link_rotation_deg =
        s->number("cross_link_rotation_deg", 0, 180, c.cross_link_rotation_deg);
    c.cross_link_min_turn_deg =
        s->number("cross_link_min_turn_deg", 0, 180, c.cross_link_min_turn_deg);
    c.cross_link_min_confidence =
        s->number("cross_link_min_confidence", 0, 1, c.cross_link_min_confidence);
    c.relocalize_candidates = static_cast<size_t>(
        s->integer("relocalize_candidates", 1, 500, static_cast<long>(c.relocalize_candidates)));
    if (c.min_length >= c.window_nodes)
      s->fail("min_length",
              "must be less than window_nodes (" + std::to_string(c.window_nodes) + ")");
  }
  r.finish();
  return t;
}

}  // namespace

Result<core::Tuning> loadTuning(const std::string& path) {
  try {
    auto r = config::Reader::fromFile(path);
    return read(r);
  } catch (const config::ConfigError& e) {
    return makeError(e.what());
  }
}

Result<core::Tuning> loadTuningFromString(const std::string& yaml, const std::string& name) {
  try {
    auto r = config::Reader::fromString(yaml, name);
    return read(r);
  } catch (const config::ConfigError& e) {
    return makeError(e.what());
  }
}

Result<std::string> findShipped(const std::string& kind, const std::string& name) {
  if (name.find('/') != std::string::npos ||
      (name.size() > 5 && name.substr(name.size() - 5) == ".yaml")) {
    if (!fs::exists(name)) return makeError(name + ": file not found");
    return name;
  }
  std::vector<fs::path> dirs;
  dirs.emplace_back("/etc/bodynav/" + kind);
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share/bodynav" / kind);
#ifdef BODYNAV_SOURCE_DIR
  dirs.emplace_back(std::string(BODYNAV_SOURCE_DIR) + "/" + kind);
#endif
  for (const auto& d : dirs) {
    const auto p = d / (name + ".yaml");
    if (fs::exists(p)) return p.string();
  }
  return makeError("no " + kind + " file named '" + name + "'");
}

}  // namespace bodynav::app
