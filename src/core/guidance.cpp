#include "guidance.h"

#include <algorithm>
#include <cmath>

namespace bodynav::core {

namespace {
// A cue toward `direction_body_deg`: "go", or "turn round" when the way lies behind.
CueKind goKind(double direction_body_deg) {
  return std::fabs(direction_body_deg) > 135.0 ? CueKind::TurnAround : CueKind::Go;
}

// The time between two nodes' creation while recording.
double createdGap(const PlaceGraph& g, uint32_t a, uint32_t b) {
  return std::fabs(g.node(a).created_s - g.node(b).created_s);
}
}  // namespace

const char* arrivalRuleName(ArrivalRule r) {
  switch (r) {
    case ArrivalRule::Frames:
      return "frames";
    case ArrivalRule::Dwell:
      return "dwell";
    case ArrivalRule::Pass:
      return "pass";
    case ArrivalRule::Sparse:
      return "sparse";
    case ArrivalRule::Flip:
      return "flip";
    case ArrivalRule::Spot:
      return "spot";
    case ArrivalRule::Near:
      return "near";
    case ArrivalRule::None:
      break;
  }
  return "none";
}

double nodeLikelihood(double m, double psi, const Tuning::Filter& f) {
  return std::pow((1.0 + m * m) / (f.epsilon + (std::isfinite(psi) ? psi : 100.0)),
                  f.likelihood_exponent);
}

NodeFilter::NodeFilter(const PlaceGraph& g, const Tuning& t) : g_(g), t_(t) {
  belief_.assign(t.graph.max_nodes, 0.0);
  prior_.assign(t.graph.max_nodes, 0.0);
  lik_.assign(t.graph.max_nodes, 0.0);
  window_.reserve(t.graph.max_nodes);
  in_window_.assign(t.graph.max_nodes, 0);
  near_.reserve(64);
  scratch_.reserve(t.features.per_camera * 16);
  scores_.reserve(t.graph.max_nodes);
  map_matches_.reserve(t.features.per_camera * 16);
  pred_rot_.assign(t.graph.max_nodes, 0.0);
  pred_hops_.assign(t.graph.max_nodes, 0);
  pred_stamp_.assign(t.graph.max_nodes, 0);
  bfs_.reserve(t.graph.max_nodes);
}

void NodeFilter::predictRotations() {
  // One BFS from the tracked node over the edges with a known frame rotation, up to a few hops
  // past the window (the window is centred on the estimate, which may have moved on from it).
  if (pred_node_ >= g_.size() || !g_.node(pred_node_).active()) return;
  // (The global check's candidates may lie anywhere: with global_verify_deg, the whole graph.)
  const int limit = verify_global_ ? static_cast<int>(g_.size()) : t_.filter.neighbourhood_hops + 3;
  bfs_.clear();
  bfs_.push_back(pred_node_);
  pred_stamp_[pred_node_] = stamp_;
  pred_rot_[pred_node_] = 0;
  pred_hops_[pred_node_] = 0;
  for (size_t k = 0; k < bfs_.size(); ++k) {
    const uint32_t v = bfs_[k];
    if (pred_hops_[v] >= limit) continue;
    for (const Edge& e : g_.node(v).edges) {
      if (e.to >= g_.size() || pred_stamp_[e.to] == stamp_ || std::isnan(e.frame_rotation_deg))
        continue;
      pred_stamp_[e.to] = stamp_;
      pred_rot_[e.to] = pred_rot_[v] + e.frame_rotation_deg;  // yaw(to) − yaw(pred_node_)
      pred_hops_[e.to] = pred_hops_[v] + 1;
      bfs_.push_back(e.to);
    }
  }
}

void NodeFilter::reset(uint32_t node) {
  std::fill(belief_.begin(), belief_.end(), 0.0);
  if (node < g_.size()) belief_[node] = 1.0;
  map_ = node;
  low_frames_ = 0;
  weak_ = false;
}

void NodeFilter::setGoal(uint32_t goal) {
  goal_hops_.assign(g_.size(), -1);
  if (goal >= g_.size()) return;
  g_.neighbours(goal, static_cast<int>(g_.size()), near_);
  for (const auto& [i, h] : near_) goal_hops_[i] = h;
}

void NodeFilter::resetUniform() {
  std::fill(belief_.begin(), belief_.end(), 0.0);
  for (size_t i = 0; i < g_.size(); ++i) belief_[i] = 1.0 / static_cast<double>(g_.size());
  map_ = kNoNode;
  low_frames_ = 1000;
  weak_ = false;
}

void NodeFilter::score(uint32_t node, const FeatureSet& obs, double& lik) {
  matchFeatures(obs, g_.node(node).features, static_cast<float>(t_.features.ratio), scratch_);
  const Similarity s = similarity(scratch_, t_.features.min_matches);
  double m = std::isfinite(s.psi) ? s.matches : 0.0;
  int agreeing = -1;
  if (m > 0 && use_pred_ && pred_stamp_[node] == stamp_) {  // (use_pred_: with a rig)
    // γ(node) = yaw_now − yaw_node = γ(tracked node) − (yaw_node − yaw_tracked)
    agreeing =
        matchesAgreeingWith(*rig_, obs, g_.node(node).features, scratch_,
                            wrapDeg(pred_gamma_deg_ - pred_rot_[node]), t_.filter.verify_track_deg);
    m = agreeing;
  } else if (m > 0 && rig_ && (use_pred_ || t_.filter.verify_bin_deg > 0)) {
    // (A node with no known rotation path from the tracked one is checked about its own peak,
    // the window as wide: left unchecked, it kept every match and outweighed the checked.)
    const double bin = use_pred_ ? t_.filter.verify_track_deg / 2 : t_.filter.verify_bin_deg;
    const Rotation r = relativeRotation(*rig_, obs, g_.node(node).features, scratch_, bin);
    agreeing = r.valid ? r.votes : 0;
    m = agreeing;
  }
  lik = nodeLikelihood(m, s.psi, t_.filter);
  scores_.push_back({node, s.matches, s.psi, lik, agreeing});
  if (node == map_) map_matches_ = scratch_;
}

void NodeFilter::lookWider(const FeatureSet& obs) {
  if (!vocab_ || vocab_->nodes() == 0) return;
  vocab_->query(obs, t_.closure.relocalize_candidates, hits_);
  auto add = [&](uint32_t i) {
    if (i < g_.size() && g_.node(i).active() &&
        std::find(window_.begin(), window_.end(), i) == window_.end())
      window_.push_back(i);
  };
  for (const auto& h : hits_) {
    add(h.node);
    for (const auto& e : g_.node(h.node).edges) add(e.to);
  }
}

FilterEstimate NodeFilter::update(const FeatureSet& obs) {
  FilterEstimate est;
  const size_t n = g_.size();
  if (n == 0) return est;
  const bool global = map_ == kNoNode || low_frames_ >= 10;
  window_.clear();
  scores_.clear();
  if (global) {
    lookWider(obs);
    if (window_.empty())
      for (uint32_t i = 0; i < n; ++i)
        if (g_.node(i).active()) window_.push_back(i);
    est.relocalized = true;
  } else {
    // Nodes within the neighbourhood of the current estimate (one bounded BFS).
    g_.neighbours(map_, t_.filter.neighbourhood_hops, near_);
    for (const auto& [i, h] : near_) window_.push_back(i);
  }
  // window_[local..] are the nodes beyond the local window a weak view looks at.
  const size_t local = window_.size();
  if (!global && weak_) lookWider(obs);
  // window_[widened..] are the global check's candidates (filter.global_check_frames).
  const size_t widened = window_.size();
  if (!global && t_.filter.global_check_frames > 0 && vocab_ && vocab_->nodes() > 0 &&
      ++check_frames_ >= t_.filter.global_check_frames) {
    check_frames_ = 0;
    vocab_->query(obs, t_.closure.relocalize_candidates, hits_);
    for (const auto& h : hits_)
      if (h.node < n && g_.node(h.node).active() &&
          std::find(window_.begin(), window_.end(), h.node) == window_.end())
        window_.push_back(h.node);
  }
  if (++stamp_ == 0) {
    std::fill(in_window_.begin(), in_window_.end(), 0);
    std::fill(pred_stamp_.begin(), pred_stamp_.end(), 0);
    stamp_ = 1;
  }
  for (uint32_t i : window_) in_window_[i] = stamp_;
  use_pred_ = !global && rig_ && t_.filter.verify_track_deg > 0 && pred_node_ != kNoNode;
  verify_global_ = !global && rig_ && t_.filter.global_verify_deg > 0 && pred_node_ != kNoNode &&
                   window_.size() > widened;
  if (use_pred_ || verify_global_) predictRotations();
  // Prediction: Gaussian over hops from every node with belief.
  const double s2 = 2 * t_.filter.transition_sigma_hops * t_.filter.transition_sigma_hops;
  for (uint32_t i : window_) prior_[i] = 0;
  if (global) {
    for (uint32_t i : window_) prior_[i] = 1.0;
  } else {
    // (From the window and the widened nodes only: a global check's candidate is weighed on
    // its own view, not on belief it held before.)
    for (size_t k = 0; k < widened; ++k) {
      const uint32_t j = window_[k];
      if (belief_[j] < 1e-9) continue;
      g_.neighbours(j, 3, near_);
      const double bias = advancing_ ? t_.filter.advance_bias : 0.0;
      const int dj = j < goal_hops_.size() ? goal_hops_[j] : -1;
      for (const auto& [i, h] : near_) {
        if (in_window_[i] != stamp_) continue;
        double w = -h * h / s2;
        if (bias > 0 && dj >= 0 && i < goal_hops_.size() && goal_hops_[i] >= 0)
          w += bias * (dj - goal_hops_[i]);
        prior_[i] += belief_[j] * std::exp(w);
      }
    }
  }
  double top = 0;  // the best prior of the window (and the widened nodes)
  for (size_t k = 0; k < widened; ++k) top = std::max(top, prior_[window_[k]]);
  if (!global && widened > local)
    for (size_t k = local; k < widened; ++k)
      prior_[window_[k]] = std::max(prior_[window_[k]], t_.filter.widen_prior * top);
  // Update.
  double total = 0;
  uint32_t best = window_.front();
  const uint32_t old_map = map_;
  int window_best = 0;  // matches of the window's best-matching node
  for (size_t k = 0; k < widened; ++k) {
    const uint32_t i = window_[k];
    score(i, obs, lik_[i]);
    window_best = std::max(window_best, scores_.back().matches);
    prior_[i] *= lik_[i];
    total += prior_[i];
  }
  // The global check's candidates count only where they clearly outmatch the window; then at
  // the window's best prior. The rest are left out (prior 0), as if never looked at.
  for (size_t k = widened; k < window_.size(); ++k) {
    const uint32_t i = window_[k];
    score(i, obs, lik_[i]);
    int m = scores_.back().matches;
    if (verify_global_ && m > 0 && pred_stamp_[i] == stamp_) {
      // (Each edge's frame rotation was measured while recording, a few degrees off: the
      // tolerance grows with the hops it was carried over.)
      const double tol = std::min(
          180.0, t_.filter.global_verify_deg + t_.filter.global_verify_hop_deg * pred_hops_[i]);
      m = matchesAgreeingWith(*rig_, obs, g_.node(i).features, scratch_,
                              wrapDeg(pred_gamma_deg_ - pred_rot_[i]), tol);
      scores_.back().agreeing = m;
    }
    const bool strong = m >= t_.filter.global_min_matches &&
                        m >= t_.filter.global_ratio * static_cast<double>(window_best);
    prior_[i] = strong ? top * lik_[i] : 0.0;
    total += prior_[i];
  }
  std::fill(belief_.begin(), belief_.begin() + static_cast<long>(n), 0.0);
  if (total <= 0) return est;
  for (uint32_t i : window_) {
    belief_[i] = prior_[i] / total;
    if (belief_[i] > belief_[best]) best = i;
  }
  map_ = best;
  if (map_ != old_map) {  // matches of the new MAP node for the rotation
    matchFeatures(obs, g_.node(map_).features, static_cast<float>(t_.features.ratio), map_matches_);
  }
  double conf = belief_[best];
  for (const auto& e : g_.node(best).edges) conf += belief_[e.to];
  est.node = best;
  est.confidence = std::min(1.0, conf);
  if (!global &&
      std::find(window_.begin() + static_cast<long>(widened), window_.end(), best) != window_.end())
    est.relocalized = true;
  if (t_.filter.widen_matches > 0)
    for (const auto& sc : scores_)
      if (sc.node == best) weak_ = sc.matches < t_.filter.widen_matches;
  low_frames_ = est.confidence < t_.filter.lost_confidence ? low_frames_ + 1 : 0;
  return est;
}

Guide::Guide(const PlaceGraph& g, const RigModel& rig, const Tuning& t)
    : g_(g), rig_(rig), t_(t), filter_(g, t) {
  filter_.setRig(&rig_);
  vo_matches_.reserve(t.features.per_camera * 16);
  homing_matches_.reserve(t.features.per_camera * 16);
  ahead_matches_.reserve(t.features.per_camera * 16);
  way_path_.reserve(t.graph.max_nodes);
  near_path_.reserve(t.graph.max_nodes);
}

void Guide::setGoal(uint32_t goal) {
  goal_ = goal;
  filter_.setGoal(goal);
  filter_.setAdvancing(false);
  clock_s_ = 0;
  goal_held_s_ = 0;
  dwell_frames_ = 0;
  goal_best_parallax_ = -1;
  visit_best_ = -1;
  visit_frames_ = 0;
  goal_best_at_s_ = 0;
  near_.clear();
  goal_around_s_ = arrive_wait_s_ = 0;
  goal_gap_s_ = -1;
  spot_frames_ = 0;
  near_s_ = 0;
  ring_s_ = ring_wait_s_ = 0;
  ring_from_ = kNoNode;
  off_ring_s_ = 0;
  ring_fresh_ = true;
  sparse_frames_ = 0;
  flip_run_ = sightings_n_ = 0;
  if (goal < g_.size()) {
    const Node& n = g_.node(goal);
    double edge_s = -1;  // the recording's time from the goal to its nearest neighbour
    for (const Edge& e : n.edges) {
      const double gap = createdGap(g_, e.to, goal);
      if (gap <= t_.guide.arrive_near_gap_s) near_.push_back(e.to);
      if (edge_s < 0 || gap < edge_s) edge_s = gap;
    }
    if (edge_s > 0) arrive_wait_s_ = t_.guide.arrive_edge_share * edge_s;
    goal_gap_s_ = edge_s;
  }
  // The most of the goal's features a neighbour's view matches (guide.arrive_share_of_neighbour).
  goal_nb_share_ = 0;
  if (t_.guide.arrive_share_of_neighbour > 0 && goal < g_.size())
    goal_nb_share_ = g_.neighbourShare(goal, static_cast<float>(t_.features.ratio), goal_matches_);
  still_ref_at_s_ = retreat_until_s_ = sidestep_until_s_ = -1;
  blocked_at_s_ = -1e9;
  view_still_ = false;
  still_looks_ = 0;
  held_ = retreat_held_ = false;
  best_hops_ = 0;
  step_frames_ = 0;
  detour_clock_s_ = progress_at_s_ = step_from_s_ = 0;
  detour_until_s_ = -1;
  detour_legs_ = 0;
  window_turn_deg_ = 0;
  innov_n_ = innov_at_ = 0;
  off_map_s_ = off_x_ = off_y_ = 0;
  backtrack_until_s_ = -1;
  since_jump_ = -1;
  track_valid_ = false;
  rejected_n_ = 0;  // (rejected_ carries on, as it always has)
  have_dir_ = false;
  arrive_frames_ = beside_frames_ = lost_frames_ = 0;
  last_node_ = came_from_ = turn_node_ = ahead_node_ = kNoNode;
  turn_passed_ = false;
  turn_s_ = turn_seen_s_ = 0;
  turn_behind_ = 0;
}

void Guide::start(uint32_t from, uint32_t goal) {
  setGoal(goal);
  filter_.reset(from);
}

void Guide::startLost(uint32_t goal) {
  setGoal(goal);
  filter_.resetUniform();
}

GuideStep Guide::step(const FeatureSet& obs, double dt_s) {
  const GuideStep out = stepOnce(obs, dt_s);
  filter_.setAdvancing(out.cue.kind == CueKind::Go && !view_still_ && clock_s_ >= retreat_until_s_);
  return out;
}

bool Guide::reanchor(double innovation_deg, double& shift) {
  const int n = std::min(t_.guide.gamma_reanchor_frames, kMaxReanchor);
  innov_[innov_at_] = innovation_deg;
  innov_at_ = (innov_at_ + 1) % n;
  if (innov_n_ < n) ++innov_n_;
  if (innov_n_ < n) return false;
  // The circular median (the member with the least summed distance to the others: n ≤ 64).
  double best = 0, best_cost = 1e300;
  for (int i = 0; i < n; ++i) {
    double cost = 0;
    for (int j = 0; j < n; ++j) cost += std::fabs(wrapDeg(innov_[j] - innov_[i]));
    if (cost < best_cost) best_cost = cost, best = innov_[i];
  }
  if (std::fabs(best) <= t_.guide.gamma_gate_deg) return false;
  int near = 0;
  double sum = 0;
  for (int j = 0; j < n; ++j) {
    const double d = wrapDeg(innov_[j] - best);
    if (std::fabs(d) <= t_.guide.gamma_gate_deg) ++near, sum += d;
  }
  if (near < t_.guide.gamma_reanchor_share * n) return false;
  shift = wrapDeg(best + sum / near);
  innov_n_ = 0;  // the disagreements were with the old anchor
  since_jump_ = -1;
  return true;
}

GuideStep Guide::stepOnce(const FeatureSet& obs, double dt_s) {
  GuideStep out;
  clock_s_ += dt_s;
  // The rotation since the last frame (tracking): it also predicts, for the filter's check of
  // each node's matches (filter.verify_track_deg), the view's rotation against the tracked node.
  Rotation d;
  if (prev_obs_.size() > 0)
    d = frameRotation(rig_, obs, prev_obs_, static_cast<float>(t_.features.ratio),
                      t_.features.track_cone_deg,
                      t_.features.max_turn_rate_deg_s * std::max(dt_s, 0.02), vo_matches_,
                      t_.features.track_axis_search);
  if (d.valid && (t_.guide.wall_clear_m > 0 || diagnostics_)) {
    // How near the walls beside the walk are: the step (at the pace walk_speed_mps) over its
    // share of the wall's distance.
    const SideFlow sf = sideFlow(rig_, obs, prev_obs_, vo_matches_, d.gamma_deg);
    const double step_m = t_.guide.walk_speed_mps * dt_s;
    auto dist = [step_m](double share, int n) {
      if (n < SideFlow::kMinLandmarks) return -1.0;  // (too few landmarks on that side)
      // (No step's parallax, or a median against the step: nothing near.)
      return std::min(99.0, step_m / std::max(share, 1e-6));
    };
    // (A wall a hand's breadth off fills a side camera with a few landmarks, fewer than it
    // needs on every other frame: a side not measured keeps its last distance for kWallHoldS.)
    constexpr double kWallHoldS = 0.5;
    const double m[2] = {dist(sf.left, sf.left_n), dist(sf.right, sf.right_n)};
    for (int i = 0; i < 2; ++i)
      if (m[i] >= 0)
        wall_m_[i] = m[i], wall_at_s_[i] = clock_s_;
      else if (clock_s_ - wall_at_s_[i] > kWallHoldS)
        wall_m_[i] = -1;
    out.wall_left_m = wall_m_[0], out.wall_right_m = wall_m_[1];
  }
  if (track_valid_ && d.valid)
    filter_.setPredictedRotation(track_node_, wrapDeg(track_gamma_deg_ + d.gamma_deg));
  else
    filter_.setPredictedRotation(kNoNode, 0);
  const FilterEstimate est = filter_.update(obs);
  out.node = est.node;
  out.confidence = est.confidence;
  if (est.node != last_node_) came_from_ = last_node_, last_node_ = est.node;
  if (est.node == kNoNode) {
    out.cue.kind = CueKind::Lost;
    return out;
  }
  Rotation meas = relativeRotation(rig_, obs, g_.node(est.node).features, filter_.mapMatches(), 2.0,
                                   t_.guide.measure_cone_deg);
  if (t_.guide.measure_translation || diagnostics_) {
    const Rotation refined =
        translationFreeRotation(rig_, obs, g_.node(est.node).features, filter_.mapMatches(), meas);
    // (Traces print the one not used beside the one used.)
    out.meas_other_gamma_deg = t_.guide.measure_translation ? meas.gamma_deg : refined.gamma_deg;
    if (t_.guide.measure_translation) meas = refined;
  }
  // Predict γ from the rotation since the last frame (many matches, little parallax), carried
  // over to the new node's frame when the estimate moved along an edge whose frame rotation is
  // known; the node's own measurement corrects the prediction when the two agree.
  bool predicted = false;
  double pred = 0;
  if (d.valid) turned_deg_ = wrapDeg(turned_deg_ + d.gamma_deg);
  out.turned_deg = turned_deg_;
  if (track_valid_ && prev_obs_.size() > 0) {
    if (d.valid) {
      pred = track_gamma_deg_ + d.gamma_deg;
      predicted = true;
      if (est.node != track_node_) {
        // Along the edge, or (when the estimate jumped a few nodes) along the shortest path: a
        // jump that dropped the tracked γ took the node's own measurement instead, parallax
        // and all (home: 33° off after a jump between the two sides of a merged doorway).
        const double r =
            g_.pathRotation(track_node_, est.node, static_cast<size_t>(t_.guide.track_jump_hops));
        if (std::isfinite(r)) {
          pred -= r;
          // A jump of two hops or more arms the re-anchoring (guide.gamma_reanchor_frames).
          if (t_.guide.gamma_reanchor_frames > 0 && !g_.edge(track_node_, est.node))
            since_jump_ = 0, innov_n_ = 0;
        } else {
          predicted = false;
        }
      }
    }
  }
  if (since_jump_ >= 0 && ++since_jump_ > 3 * t_.guide.gamma_reanchor_frames)
    since_jump_ = -1;  // long after the jump: the tracked γ is trusted again
  if (diagnostics_) {
    const Homing hn = homingTo(obs, est.node, filter_.mapMatches());
    if (comparedView(hn))
      out.node_parallax_deg = hn.parallax_deg, out.node_parallax_p80_deg = hn.parallax_p80_deg;
    if (hn.valid) out.node_heading_deg = hn.direction_deg, out.node_consistency = hn.consistency;
  }
  const bool meas_ok = meas.valid && meas.votes >= 5;
  if (meas.valid) out.meas_gamma_deg = meas.gamma_deg, out.meas_votes = meas.votes;
  const bool meas_strong = meas.confident();
  double gamma = 0;
  bool gamma_ok = false;
  double shift = 0;
  if (!predicted) innov_n_ = 0;  // a new anchor: earlier disagreements were with another
  if (predicted && meas_strong && since_jump_ >= 0 &&
      reanchor(wrapDeg(meas.gamma_deg - pred), shift)) {
    gamma = wrapDeg(pred + shift);
    gamma_ok = true;
    rejected_ = rejected_n_ = 0;
    out.gamma_source = 4;
  } else if (predicted && meas_strong &&
             std::fabs(wrapDeg(meas.gamma_deg - pred)) <= t_.guide.gamma_gate_deg) {
    gamma = wrapDeg(pred + t_.guide.gamma_gain * wrapDeg(meas.gamma_deg - pred));
    gamma_ok = true;
    rejected_ = rejected_n_ = 0;
    out.gamma_source = 1;
  } else if (predicted && (rejected_ < 30 || !meas_ok ||
                           (t_.guide.gamma_fallback_mad_deg > 0 && !rejectionsAgree()))) {
    // The node disagrees (parallax, a wrong peak): trust the prediction for a while (and,
    // with guide.gamma_fallback_mad_deg, until the node's disagreements agree with each other).
    gamma = wrapDeg(pred);
    gamma_ok = true;
    ++rejected_;
    if (meas_ok) rejected_innov_[rejected_n_++ % kMaxRejected] = wrapDeg(meas.gamma_deg - pred);
    out.gamma_source = 2;
  } else if (meas_ok) {
    gamma = meas.gamma_deg;
    gamma_ok = true;
    rejected_ = rejected_n_ = 0;
    out.gamma_source = 3;
  }
  track_valid_ = gamma_ok;
  track_gamma_deg_ = gamma;
  track_node_ = est.node;
  prev_obs_.assign(obs);
  Rotation rot = meas;
  rot.gamma_deg = gamma;
  out.gamma_valid = gamma_ok;
  out.gamma_deg = gamma;
  if (t_.guide.backtrack_after_s > 0 && backtrack(dt_s, out)) return out;
  if (est.confidence < t_.filter.lost_confidence || !out.gamma_valid) {
    if (++lost_frames_ >= 5) {
      out.cue.kind = CueKind::Lost;
      return out;
    }
  } else {
    lost_frames_ = 0;
  }
  // At the goal node: how far off its own view (the reactive heading and the parallax).
  // (The goal is the filter's MAP node here: its matches are the ones the filter just made.)
  Homing goal_view;
  if (est.node == goal_ && t_.guide.arrive_parallax_deg > 0)
    goal_view = homingTo(obs, goal_, filter_.mapMatches());
  // ... and how much of it is in view (guide.arrive_share_of_neighbour).
  bool share_ok = t_.guide.arrive_share_of_neighbour <= 0;
  if (!share_ok && est.node == goal_) {
    out.goal_share = goalShare(obs);
    share_ok = out.goal_share >= t_.guide.arrive_share_of_neighbour * goal_nb_share_;
  }
  const double pass_gate = t_.guide.arrive_pass_factor * t_.guide.arrive_parallax_deg;
  // Around the goal: the belief on it and its close neighbours.
  double near_mass = goal_ < g_.size() ? filter_.belief()[goal_] : 0;
  for (uint32_t n : near_) near_mass += filter_.belief()[n];
  const bool around = near_mass >= t_.guide.arrive_confidence;
  out.goal_mass = near_mass;
  // (The estimate on the goal counts too: beside the spot the belief spreads over the goal's
  // neighbours, and circling the spot it dips under arrive_confidence now and then.) A frame
  // with the estimate on a neighbour of the goal holds the count; only one two hops off or more
  // starts it again: circling within 1.5 m of a goal in the middle of a hall, the estimate moved
  // between the goal and both its neighbours every second (atrium point-to-point 3).
  // Off the ring for under guide.arrive_around_off_s in a row is a flicker that holds it too: at
  // 0.3-0.6 m from the goal (its parallax 0.5-3°), the estimate went two hops off for a frame or
  // three every second or two, and the count never reached the wait (home homing 303).
  const bool ring = est.node == goal_ || (goal_ < g_.size() && g_.edge(goal_, est.node));
  off_ring_s_ = ring ? 0 : off_ring_s_ + dt_s;
  if (around || est.node == goal_)
    goal_around_s_ += dt_s;
  else if (!ring && off_ring_s_ >= t_.guide.arrive_around_off_s - 1e-9)
    goal_around_s_ = 0;
  // Nor sooner after the estimate came within a hop of the goal than the recording took from
  // the node it left to the goal: in a corridor the goal's view is within the gate 2.4 m off,
  // and the estimate went from two hops off to the goal in 0.2 s of walking (the recording took
  // 1.5 s; office-loop point-to-point 102).
  // Off the ring for under arrive_ring_off_s is a flicker, not a way in: circling a goal in a
  // small room (home), the estimate is two hops off for a frame or two now and then.
  if (!ring) ring_from_ = est.node;
  if (!ring && off_ring_s_ >= t_.guide.arrive_ring_off_s) {
    ring_s_ = 0;
    ring_fresh_ = true;
  } else if (ring && ring_fresh_) {  // (ring_s_ is 0: cleared off the ring, or by setGoal)
    ring_fresh_ = false;
    const double share = t_.guide.arrive_ring_share;
    ring_wait_s_ = share > 0 && ring_from_ != kNoNode ? share * recordedTime(ring_from_, goal_) : 0;
  } else if (!ring_fresh_) {
    ring_s_ += dt_s;  // on the ring, or a flicker off it (not one before the first way on)
  }
  // The stay within two hops of the goal (guide.arrive_sparse_s) ends on a frame farther off.
  if (t_.guide.arrive_sparse_s > 0 && !ring) {
    bool two_hops = false;
    if (goal_ < g_.size())
      for (const Edge& e : g_.node(goal_).edges) two_hops = two_hops || g_.edge(e.to, est.node);
    if (!two_hops) sparse_frames_ = 0;
  }
  if (flipArrival(obs, est.node, goal_view, out) && ring_s_ >= ring_wait_s_) {
    out.cue.kind = CueKind::Arrived;
    out.arrived_by = ArrivalRule::Flip;
    return out;
  }
  if (spotArrival(obs, est, out.goal_share) && ring_s_ >= ring_wait_s_) {
    out.cue.kind = CueKind::Arrived;
    out.arrived_by = ArrivalRule::Spot;
    return out;
  }
  if (nearArrival(obs, est, dt_s) && ring_s_ >= ring_wait_s_) {
    out.cue.kind = CueKind::Arrived;
    out.arrived_by = ArrivalRule::Near;
    return out;
  }
  if (est.node == goal_) {
    // Arrived only when the goal is the MAP node and holds the belief (with its close neighbours
    // only, which share it beside the spot: atrium replay 102, seven frames 0.8-1.0 m from the
    // goal within the gate, the goal alone under arrive_confidence), and (when measured) the
    // view is that of the goal's own spot — or as near to it as the person gets: the goal has
    // held the belief for arrive_dwell_s, its parallax has not improved for as long (standing
    // at it, or circling round it), and it is within arrive_dwell_factor of the gate.
    const bool held = around;
    goal_held_s_ = held ? goal_held_s_ + dt_s : 0;
    if (!held) dwell_frames_ = 0;
    // A view that cannot be compared does not hold it back, unless arrive_needs_view. (On the
    // spot exactly no landmark's bearing changed and there is no heading, only the parallax.)
    bool on_spot =
        !goal_view.valid &&
        (!t_.guide.arrive_needs_view ||
         (comparedView(goal_view) && goal_view.parallax_deg <= t_.guide.arrive_parallax_deg));
    bool dwelt = false;
    if (goal_view.valid) {
      out.goal_parallax_deg = goal_view.parallax_deg;
      out.goal_parallax_p80_deg = goal_view.parallax_p80_deg;
      on_spot = goal_view.parallax_deg <= t_.guide.arrive_parallax_deg;
      if (goal_best_parallax_ < 0 || goal_view.parallax_deg < goal_best_parallax_ - 0.5) {
        goal_best_parallax_ = goal_view.parallax_deg;
        goal_best_at_s_ = clock_s_;
      }
      const double dwell = t_.guide.arrive_dwell_s;
      // (Counted over the stay, not in a row: in a small room one frame's parallax swings
      // between 10° and 20° half a metre from the spot; home replay 103.) Not while the person
      // is held (the view has not moved for blocked_s while the belt said go, within the last
      // arrive_dwell_s): that is an obstacle between them and the spot, not the spot. In the
      // library a reading table held the person 3.5 m from the goal, sliding along it towards
      // its end for 8 s, and the unit said "arrived" there (mezzanine point-to-point 100).
      if (dwell > 0 && share_ok && goal_held_s_ >= dwell && clock_s_ - goal_best_at_s_ >= dwell &&
          clock_s_ - blocked_at_s_ >= dwell &&
          goal_view.parallax_deg <= t_.guide.arrive_dwell_factor * t_.guide.arrive_parallax_deg)
        dwelt = ++dwell_frames_ >= 5;
    }
    // ... or walking past it: a person who walks on at full pace holds the goal for under a
    // second (home: 0.1 m from it, 5 frames short). The parallax passes through its least at
    // the nearest point; once its running median has been within arrive_pass_factor of the
    // gate in this visit and has risen again by arrive_pass_rise_deg, the spot is just behind.
    // Not while the person is held (the last look at the view found it not moving): held at a
    // reading table 3.5 m from the goal and sliding along it, the parallax fell to 2.3° and rose
    // to 6° again, and the unit said "arrived" there (mezzanine point-to-point 100).
    bool passed = false;
    if (pass_gate > 0 && goal_view.valid && held) {
      const int k = std::clamp(t_.guide.arrive_pass_frames, 1, kMaxPassFrames);
      visit_par_[visit_frames_++ % k] = goal_view.parallax_deg;
      if (visit_frames_ >= k) {
        double last[kMaxPassFrames];
        std::copy(visit_par_, visit_par_ + k, last);
        std::nth_element(last, last + k / 2, last + k);
        const double median = last[k / 2];
        // (The least only from frames with enough of the goal in view.)
        if (share_ok) visit_best_ = visit_best_ < 0 ? median : std::min(visit_best_, median);
        passed = visit_best_ >= 0 && visit_best_ <= pass_gate &&
                 median >= visit_best_ + t_.guide.arrive_pass_rise_deg && !view_still_;
      }
    }
    // arrive_frames at the spot, in a run that a view of the goal outside the gate breaks (they
    // were counted over the whole visit: in atrium replay 101 the parallax 3.3 m from the goal
    // dipped under the gate now and then, and the unit said "arrived" there).
    if (held && on_spot && share_ok)
      ++arrive_frames_;
    else
      arrive_frames_ = beside_frames_ = 0;
    if ((arrive_frames_ >= t_.guide.arrive_frames || dwelt || passed) &&
        goal_around_s_ >= arrive_wait_s_ && ring_s_ >= ring_wait_s_) {
      out.cue.kind = CueKind::Arrived;
      out.arrived_by = arrive_frames_ >= t_.guide.arrive_frames ? ArrivalRule::Frames
                       : dwelt                                  ? ArrivalRule::Dwell
                                                                : ArrivalRule::Pass;
      return out;
    }
    if (share_ok && sparseArrival(goal_view, est.confidence)) {
      out.cue.kind = CueKind::Arrived;
      out.arrived_by = ArrivalRule::Sparse;
      return out;
    }
  } else {
    // A frame on a close neighbour while the belief stays around the goal does not break the
    // run, as long as the goal has most of the run's frames: beside the spot the estimate moves
    // between the goal and its neighbour every few frames (atrium replay 102: 0.7-1.1 m from
    // the goal, parallax 0.6-2.5°). Walking away from the goal along a corridor, the neighbour
    // has most, and the goal's view stays within the gate well over 2 m off (office-loop replay
    // 100: 1.0° at 2.7 m).
    const bool beside = around && std::find(near_.begin(), near_.end(), est.node) != near_.end();
    if (!beside || ++beside_frames_ > arrive_frames_) arrive_frames_ = beside_frames_ = 0;
    goal_held_s_ = 0;
    dwell_frames_ = 0;
    visit_frames_ = 0;
    visit_best_ = -1;
  }
  // Next via point: the node after this one on the shortest path to the goal, or after the node
  // the estimate just fell back from (guide.regress_hold_s).
  std::vector<uint32_t>& path = way_path_;
  g_.path(est.node, goal_, path);
  uint32_t way_node = est.node;
  double way_gamma = rot.gamma_deg;
  if (t_.guide.regress_hold_s > 0 &&
      holdWayOn(est.node, path.size(), rot.gamma_deg, d, way_node, way_gamma)) {
    g_.path(way_node, goal_, path);
    out.held_way = true;
  }
  double dep = 0;
  if (path.size() >= 2) {
    out.next = path[1];
    dep = g_.edge(path[0], path[1])->departure_bearing_deg;
  } else if (path.size() == 1) {
    // At the goal node but not sure yet: head on as when the node was made.
    out.next = goal_;
    const auto& edges = g_.node(goal_).edges;
    dep = edges.empty() ? 0 : wrapDeg(edges.front().departure_bearing_deg + 180.0);
  } else {
    out.cue.kind = CueKind::Lost;
    return out;
  }
  if (!out.gamma_valid) {
    // Keep the last direction while the rotation is momentarily unknown.
    out.cue.kind = have_dir_ ? CueKind::Go : CueKind::Lost;
    out.cue.direction_body_deg = wrapDeg(shown_deg_ - turned_deg_);
    out.cue.strength = 0.5;
    return out;
  }
  double raw = wrapDeg(dep - way_gamma);
  const double way = raw;
  if (t_.guide.blocked_s > 0) checkBlocked(obs, est.node, out, raw);
  if (out.retreat) {
    // Leading back to the node's spot (checkBlocked).
  } else if (goal_view.valid && goal_view.consistency >= t_.guide.homing_min_consistency) {
    raw = goal_view.direction_deg;  // the last metres: toward the goal's own spot
  } else if (!out.held_way && turnSpot(obs, est.node, out.next, rot.gamma_deg, dt_s, raw, out)) {
    // Toward a turn node's own spot before its way on (guide.turn_spot_deg).
  } else if (!out.held_way && approach(obs, est.node, raw, out)) {
    // Toward the node's own spot first (guide.approach_parallax_deg).
  } else {
    if (t_.guide.ahead_gain > 0 && meas.valid && !out.held_way) {
      // Bearing-only path following (Krajník et al.'s convergence theorem for teach and repeat):
      // the rotation measured on the landmarks ahead alone differs from the tracked one (free of
      // parallax) by the parallax of a sideways offset from the taught path; steering by it
      // brings the walker back onto the path instead of parallel to it. (Against the node's
      // all-round measurement the difference was ~0 whenever most matches lay ahead: home,
      // 0.75 m off the path for 4 m with no correction.)
      ahead_matches_.clear();
      const FeatureSet& nf = g_.node(est.node).features;
      for (const auto& m : filter_.mapMatches()) {
        const Feature& f = nf.feature(m.b);
        if (f.camera < rig_.cameras.size() &&
            std::fabs(wrapDeg(rig_.cameras[f.camera].bearingDeg(f.x) - dep)) <=
                t_.guide.ahead_cone_deg)
          ahead_matches_.push_back(m);
      }
      const Rotation ahead = relativeRotation(rig_, obs, nf, ahead_matches_);
      out.ahead_votes = ahead.valid ? ahead.votes : 0;
      if (ahead.valid && ahead.votes >= 8) {
        out.lateral_deg = std::clamp(wrapDeg(ahead.gamma_deg - rot.gamma_deg), -30.0, 30.0);
        raw = wrapDeg(raw - t_.guide.ahead_gain * out.lateral_deg);
      }
    }
    if (t_.guide.wall_clear_m > 0) {
      // Off the walls: a person who keeps to the taught bearing a step beside the taught path
      // slides along a corridor's wall and through the first door in it (office-loop replay
      // 200: the copy room). Away from a wall nearer than wall_clear_m, the more the nearer.
      const double c = t_.guide.wall_clear_m;
      auto nearness = [c](double m) { return m < 0 ? 0.0 : std::clamp((c - m) / c, 0.0, 1.0); };
      out.wall_steer_deg =
          t_.guide.wall_turn_deg * (nearness(out.wall_right_m) - nearness(out.wall_left_m));
      raw = wrapDeg(raw + out.wall_steer_deg);
    }
    if (t_.guide.homing_weight > 0 && out.next != kNoNode && !out.held_way) {
      // Toward where the next via point's view was taken, while it is in sight.
      matchFeatures(obs, g_.node(out.next).features, static_cast<float>(t_.features.ratio),
                    homing_matches_);
      const Homing hm = homingTo(obs, out.next, homing_matches_);
      if (hm.valid && hm.consistency >= t_.guide.homing_min_consistency) {
        const double w = t_.guide.homing_weight;
        const double x = std::cos(raw * M_PI / 180) + w * std::cos(hm.direction_deg * M_PI / 180);
        const double y = std::sin(raw * M_PI / 180) + w * std::sin(hm.direction_deg * M_PI / 180);
        if (std::hypot(x, y) > 1e-6) raw = std::atan2(y, x) * 180 / M_PI;
      }
    }
  }
  if (t_.guide.detour_after_s > 0) detour(path.size(), dt_s, way, out, raw);
  out.raw_direction_deg = raw;
  // Exponential smoothing on the unit circle, then hysteresis on what is shown — both on the
  // direction in a frame fixed to the ground (the body's own turning, frame to frame, added
  // back), so that the belt follows a turning person at once instead of a smoothing time late:
  // smoothed in the body frame, a 90°/s turn left the cue tens of degrees behind, and the person
  // turned past the way to go and back (home: circling at the doorways).
  const double world = wrapDeg(raw + turned_deg_);
  const double a = t_.guide.smoothing_s > 0 ? std::min(1.0, dt_s / t_.guide.smoothing_s) : 1.0;
  if (!have_dir_) {
    smooth_x_ = std::cos(world * M_PI / 180), smooth_y_ = std::sin(world * M_PI / 180);
    shown_deg_ = world;
    have_dir_ = true;
  } else {
    smooth_x_ = (1 - a) * smooth_x_ + a * std::cos(world * M_PI / 180);
    smooth_y_ = (1 - a) * smooth_y_ + a * std::sin(world * M_PI / 180);
  }
  const double smoothed = std::atan2(smooth_y_, smooth_x_) * 180 / M_PI;
  if (std::fabs(wrapDeg(smoothed - shown_deg_)) > t_.guide.hysteresis_deg * 0.5)
    shown_deg_ = smoothed;
  out.cue.direction_body_deg = wrapDeg(shown_deg_ - turned_deg_);
  out.cue.kind = goKind(out.cue.direction_body_deg);
  out.cue.strength = std::clamp(est.confidence, 0.3, 1.0);
  return out;
}

bool Guide::backtrack(double dt_s, GuideStep& out) {
  // (On the map again: guidance as before, the filter's global check finds the place.)
  if (static_cast<int>(filter_.mapMatches().size()) >= t_.guide.backtrack_matches) {
    off_map_s_ = off_x_ = off_y_ = 0;
    backtrack_until_s_ = -1;
    return false;
  }
  if (backtrack_until_s_ < 0) {
    // Walking off the map: the belt said go (a direction shown, not lost) on the last frame. It
    // leads back after backtrack_after_s of it, or sooner when the filter is about to say
    // "lost" (a frame before it would) after a second of it.
    if (!have_dir_) return false;
    if (lost_frames_ == 0) {
      off_map_s_ += dt_s;
      off_x_ += std::cos(turned_deg_ * M_PI / 180), off_y_ += std::sin(turned_deg_ * M_PI / 180);
    }
    const bool losing = lost_frames_ >= 4 && off_map_s_ >= 1.0;
    if (off_map_s_ < t_.guide.backtrack_after_s && !losing) return false;
    if (std::hypot(off_x_, off_y_) < 1e-6) return false;  // turning on the spot: no way back
    backtrack_deg_ = wrapDeg(std::atan2(off_y_, off_x_) * 180 / M_PI + 180.0);
    backtrack_until_s_ = clock_s_ + t_.guide.backtrack_factor * off_map_s_;
  }
  if (clock_s_ > backtrack_until_s_) return false;  // led back as long: "lost" from here
  // (Shown as it is, the ground-fixed direction kept for the smoothing after it.)
  shown_deg_ = backtrack_deg_;
  smooth_x_ = std::cos(backtrack_deg_ * M_PI / 180);
  smooth_y_ = std::sin(backtrack_deg_ * M_PI / 180);
  out.backtrack = true;
  out.raw_direction_deg = wrapDeg(backtrack_deg_ - turned_deg_);
  out.cue.direction_body_deg = out.raw_direction_deg;
  out.cue.kind = goKind(out.cue.direction_body_deg);
  out.cue.strength = 0.5;
  return true;
}

bool Guide::rejectionsAgree() const {
  // The median absolute deviation of the run's disagreements (the last kMaxRejected), about
  // their median taken on the circle (unwrapped about the first): a tracked γ that is off
  // shows the same disagreement frame after frame; parallax beside a wall or a door jamb moves
  // it with every step and turn.
  const int n = std::min(rejected_n_, kMaxRejected);
  if (n < 10) return false;
  double u[kMaxRejected], d[kMaxRejected];
  for (int i = 0; i < n; ++i) u[i] = d[i] = wrapDeg(rejected_innov_[i] - rejected_innov_[0]);
  std::nth_element(d, d + n / 2, d + n);
  const double med = d[n / 2];
  for (int i = 0; i < n; ++i) d[i] = std::fabs(u[i] - med);
  std::nth_element(d, d + n / 2, d + n);
  return d[n / 2] <= t_.guide.gamma_fallback_mad_deg;
}

bool Guide::holdWayOn(uint32_t node, size_t hops, double gamma, const Rotation& d,
                      uint32_t& way_node, double& way_gamma) {
  // A fall back by one hop (further from the goal, beside the node left) soon after: the way on
  // of the node left, and the rotation against its frame carried on frame to frame (the edge's
  // frame rotation is not always known). (Not from the goal itself: the arrival rules see the
  // estimate there.)
  if (ahead_node_ < g_.size() && node != ahead_node_ && ahead_node_ != goal_ &&
      hops > ahead_hops_ && clock_s_ - ahead_seen_s_ <= t_.guide.regress_hold_s && d.valid &&
      g_.edge(node, ahead_node_)) {
    ahead_gamma_deg_ = wrapDeg(ahead_gamma_deg_ + d.gamma_deg);
    way_node = ahead_node_;
    way_gamma = ahead_gamma_deg_;
    return true;
  }
  ahead_node_ = node;
  ahead_hops_ = hops;
  ahead_seen_s_ = clock_s_;
  ahead_gamma_deg_ = gamma;
  return false;
}

bool Guide::spotArrival(const FeatureSet& obs, const FilterEstimate& est, double goal_share) {
  // On the goal's spot by the stricter test (guide.arrive_spot_p80_deg), with the estimate on
  // the goal: beside a doorway goal that the recording walked through three times, the belief
  // spread over the nodes made there (0.33-0.41 on the goal while the person stood on its spot,
  // the estimate on the goal for 0.6 s), and neither the belief nor the edge wait let the
  // frames count (home point-to-point 202). (Not on a neighbour: walking straight at the spot
  // the landmarks ahead and behind keep their bearings, and 2.7-2.2 m off, the estimate on the
  // neighbour, the 80th percentile was 6-10°: atrium point-to-point 202.) Only where the goal's
  // nearest neighbour is a walk of at most arrive_spot_max_gap_s away: nodes made that close
  // together mean a view that changes within a step, where the parallax tells the spot from a
  // metre off; in mezzanine's halls the nodes are 4-6 s apart, and a fifth of the views 2-3 m
  // off pass the test.
  const double gap = t_.guide.arrive_spot_max_gap_s;
  if (t_.guide.arrive_spot_p80_deg <= 0 || t_.guide.arrive_parallax_deg <= 0 || est.node != goal_ ||
      goal_gap_s_ < 0 || goal_gap_s_ > gap || est.confidence < t_.guide.arrive_confidence) {
    spot_frames_ = 0;
    return false;
  }
  // (Matched again, as the probe matches: the filter's matches to its MAP node are checked
  // against the tracked rotation. Once a frame: goal_share >= 0 is this frame's, its matches
  // in goal_matches_.)
  const double share = goal_share >= 0 ? goal_share : goalShare(obs);
  const Homing v = homingTo(obs, goal_, goal_matches_);
  // (Not while a look found the view still: held at a wall beside the goal is not on it.)
  const bool on = comparedView(v) && v.parallax_deg <= t_.guide.arrive_parallax_deg &&
                  v.parallax_p80_deg <= t_.guide.arrive_spot_p80_deg &&
                  share >= t_.guide.arrive_spot_share && !view_still_;
  spot_frames_ = on ? spot_frames_ + 1 : 0;
  return spot_frames_ >= t_.guide.arrive_frames;
}

bool Guide::nearArrival(const FeatureSet& obs, const FilterEstimate& est, double dt_s) {
  // Near the goal's spot for long (guide.arrive_near_s): the goal's own view (matched afresh)
  // within the gate over a stay within arrive_near_hops of the goal, whatever node the estimate
  // is on. Held against the hall's end wall 0.6 m from the goal, the estimate sat on its
  // neighbours for a minute (the goal's view matched less than theirs), the goal's median
  // parallax 0.4-4.0°, and no rule that wants the estimate on the goal said "arrived" (home
  // homing 138). The stricter test does not hold there (the 80th percentile 10-35°, 6-10 % of
  // the goal's features matched, facing the wall), and held still counts: held there is at it.
  const double gap = t_.guide.arrive_spot_max_gap_s;
  if (t_.guide.arrive_near_s <= 0 || t_.guide.arrive_parallax_deg <= 0 || goal_gap_s_ < 0 ||
      goal_gap_s_ > gap) {
    near_s_ = 0;
    return false;
  }
  std::vector<uint32_t>& path = near_path_;
  g_.path(est.node, goal_, path);
  if (path.empty() || path.size() > static_cast<size_t>(t_.guide.arrive_near_hops) + 1) {
    near_s_ = 0;  // (farther off: the stay ends)
    return false;
  }
  goalShare(obs);  // (the matches, in goal_matches_)
  const Homing v = homingTo(obs, goal_, goal_matches_);
  if (!comparedView(v)) return false;  // (too thin to tell: neither counts nor ends it)
  if (v.parallax_deg > t_.guide.arrive_parallax_deg) {
    near_s_ = 0;
    return false;
  }
  near_s_ += dt_s;
  return near_s_ >= t_.guide.arrive_near_s - 1e-9;
}

bool Guide::sparseArrival(const Homing& goal_view, double confidence) {
  // (Only a view that was compared: a frame on the goal whose view matched too little is no
  // sign of the spot, and with the estimate moving among the nodes there, belief alone is
  // none either.)
  if (t_.guide.arrive_sparse_s <= 0 || !comparedView(goal_view) ||
      goal_view.parallax_deg > t_.guide.arrive_parallax_deg ||
      confidence < t_.guide.arrive_confidence)
    return false;
  const int k = std::clamp(t_.guide.arrive_frames, 1, kMaxSparseFrames);
  if (sparse_frames_ == 0) sparse_first_s_ = clock_s_;
  sparse_at_s_[sparse_frames_++ % k] = clock_s_;
  if (sparse_frames_ < k) return false;
  const double oldest = sparse_at_s_[sparse_frames_ % k];  // the k-th last, overwritten next
  return clock_s_ - oldest <= t_.guide.arrive_sparse_s + 1e-9 &&
         clock_s_ - sparse_first_s_ >= arrive_wait_s_ - 1e-9 && ring_s_ >= ring_wait_s_ &&
         !view_still_;
}

bool Guide::flipArrival(const FeatureSet& obs, uint32_t node, const Homing& goal_view,
                        GuideStep& out) {
  if (t_.guide.arrive_flip_s <= 0 || goal_ >= g_.size()) return false;
  if (node != goal_ && !g_.edge(goal_, node)) {  // off the ring: a new stay
    flip_run_ = sightings_n_ = 0;
    return false;
  }
  Homing h = goal_view;
  if (node != goal_ || t_.guide.arrive_parallax_deg <= 0) {
    matchFeatures(obs, g_.node(goal_).features, static_cast<float>(t_.features.ratio),
                  flip_matches_);
    h = homingTo(obs, goal_, flip_matches_);
  }
  const double b = wrapDeg(h.direction_deg + turned_deg_);
  out.flip_landmarks = h.landmarks;
  out.flip_consistency = h.consistency;
  out.flip_bearing_deg = b;
  // A frame without a usable view breaks the run (a sighting is frames in a row).
  if (!h.valid || h.consistency < t_.guide.homing_min_consistency || view_still_) {
    flip_run_ = 0;
    return false;
  }
  out.flip_counted = true;
  if (flip_run_ > 0 &&
      std::fabs(wrapDeg(b - flip_bearing_[(flip_run_ - 1) % kFlipFrames])) > kFlipSpreadDeg)
    flip_run_ = 0;
  flip_bearing_[flip_run_++ % kFlipFrames] = b;
  if (flip_run_ < kFlipFrames) return false;
  // The sighting: the circular mean of the run's last frames.
  double sx = 0, sy = 0;
  for (const double d : flip_bearing_)
    sx += std::cos(d * M_PI / 180), sy += std::sin(d * M_PI / 180);
  const Sighting now{clock_s_, std::atan2(sy, sx) * 180 / M_PI};
  bool passed = false;
  const int kept = std::min(sightings_n_, kMaxSightings);
  for (int k = 0; k < kept && !passed; ++k) {
    const Sighting& e = sightings_[k];
    passed = now.at_s - e.at_s <= t_.guide.arrive_flip_s + 1e-9 &&
             std::fabs(wrapDeg(now.bearing_deg - e.bearing_deg)) >= t_.guide.arrive_flip_deg;
  }
  sightings_[sightings_n_++ % kMaxSightings] = now;
  return passed;
}

double Guide::goalShare(const FeatureSet& view) {
  return matchedShare(view, g_.node(goal_).features, static_cast<float>(t_.features.ratio),
                      goal_matches_);
}

double Guide::recordedTime(uint32_t from, uint32_t to) const {
  // The recording's time along the fewest-hops path: each step's gap in creation time. A gap of
  // over kClosureGapS is an edge loop closure made between visits far apart in time; its own
  // walk is not known and counts nothing.
  constexpr double kClosureGapS = 20;
  thread_local std::vector<uint32_t> path;
  g_.path(from, to, path);
  double s = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const double gap = createdGap(g_, path[i], path[i - 1]);
    if (gap <= kClosureGapS) s += gap;
  }
  return s;
}

void Guide::checkBlocked(const FeatureSet& obs, uint32_t node, GuideStep& out, double& raw) {
  // Blocked: the view blocked_s ago against this one, the turning taken out. A person held
  // by a wall beside a door (a step beside the taught path, the way on pointing through the
  // wall) sees the same view while the belt says go (home: 20 s at the kitchen door).
  // A fresh reference after a pause in the cue (lost, the rotation unknown): a person told to
  // stand still while lost is not blocked when the way is found again.
  const bool paused = clock_s_ - blocked_seen_s_ > 0.5;
  blocked_seen_s_ = clock_s_;
  window_turn_deg_ = std::max(window_turn_deg_, std::fabs(raw));  // the way, before any step aside
  if (still_ref_at_s_ < 0 || !have_dir_ || paused) {
    still_ref_.assign(obs);
    still_ref_at_s_ = clock_s_;
    view_still_ = false;
    still_looks_ = 0;
  } else if (clock_s_ - still_ref_at_s_ >= t_.guide.blocked_s - 1e-9) {
    matchFeatures(obs, still_ref_, static_cast<float>(t_.features.ratio), homing_matches_);
    const Homing mv = homingDirection(rig_, obs, still_ref_, homing_matches_);
    held_ = false;
    out.moved_share = static_cast<double>(homing_matches_.size()) /
                      static_cast<double>(std::max<size_t>(1, obs.size()));
    bool still = false;  // (too few landmarks matched again: the view moved on)
    if (mv.landmarks >= 4) {
      out.moved_deg = mv.parallax_deg;
      // Even the near landmarks (the 80th percentile) did not move.
      const bool near_still = mv.parallax_p80_deg <= t_.guide.blocked_parallax_deg;
      // Both: the matches favour the landmarks that changed least (far ones), so the
      // parallax alone was under a degree on some frames a metre apart (home); the share
      // matched again alone is high wherever the view is far.
      // (Or, with blocked_share_held, the near landmarks did not move either: turning on the
      // spot at a close wall, a fifth of the view matched again.)
      still = mv.parallax_deg <= t_.guide.blocked_parallax_deg &&
              (out.moved_share >= t_.guide.blocked_share ||
               (t_.guide.blocked_share_held && near_still));
      view_still_ = still;  // (a look that could not compare leaves it as it was)
      if (still) blocked_at_s_ = clock_s_;
      if (still && retreat_until_s_ < clock_s_) {
        retreat_node_ = node;
        retreat_from_s_ = clock_s_;
        retreat_until_s_ = clock_s_ + t_.guide.retreat_s;
        retreat_near_.clear();
        retreat_bearing0_set_ = false;
        retreat_behind_ = 0;
        if (t_.guide.retreat_hold_hops > 0)
          g_.neighbours(node, t_.guide.retreat_hold_hops, retreat_near_);
        // Held, for a step aside: even the near landmarks did not move, and the belt said
        // "straight on" all along. Walking a corridor, the far ones barely
        // move (office-loop point-to-point 101: "blocked" at 1 m/s, and a step aside led into
        // a side room); turning on the spot to the way at the start is not being held.
        held_ = near_still && window_turn_deg_ <= 45.0;
        retreat_held_ = held_;
      }
    }
    still_looks_ = still ? still_looks_ + 1 : 0;
    still_ref_.assign(obs);
    still_ref_at_s_ = clock_s_;
    window_turn_deg_ = 0;
  }
  // (With retreat_hold_hops, on as long as the estimate stays near the node it began on.)
  const bool on_retreat_node =
      node == retreat_node_ ||
      std::any_of(retreat_near_.begin(), retreat_near_.end(),
                  [node](const std::pair<uint32_t, int>& n) { return n.first == node; });
  if (clock_s_ < retreat_until_s_ && on_retreat_node) {
    const std::vector<Match>* matches = &filter_.mapMatches();
    if (node != retreat_node_) {  // the estimate moved on: the view against the node's own
      matchFeatures(obs, g_.node(retreat_node_).features, static_cast<float>(t_.features.ratio),
                    retreat_matches_);
      matches = &retreat_matches_;
    }
    const Homing back = homingTo(obs, retreat_node_, *matches);
    // (On the spot exactly, no landmark's bearing changed and there is no heading, only the
    // parallax.)
    const bool measured = comparedView(back);
    if (measured) {
      out.retreat_parallax_deg = back.parallax_deg;
      out.retreat_parallax_p80_deg = back.parallax_p80_deg;
    }
    // (Not before retreat_min_s: in a small room the parallax to a node's view 1.3 m off was
    // 0.7-1.8°, and the retreat ended on its first frame; home homing 102, held 1 m beside the
    // kitchen door against the hall wall.)
    // (Nor while the near landmarks still disagree, with retreat_end_p80_deg: home replay 100,
    // held 1.3 m off node 6 against the living room's south wall, the median was 2.9-3.6° when
    // the lead back ended, the 80th percentile 24-33°, and the person turned back to the wall.)
    const bool near_agree =
        t_.guide.retreat_end_p80_deg <= 0 || back.parallax_p80_deg <= t_.guide.retreat_end_p80_deg;
    const bool heading = back.valid && back.consistency >= t_.guide.homing_min_consistency;
    bool on_spot = measured && back.parallax_deg <= t_.guide.arrive_parallax_deg && near_agree;
    if (t_.guide.retreat_pass_deg > 0 && (retreat_held_ || !t_.guide.retreat_pass_held)) {
      // (The spot passed: its bearing, fixed to the ground, swung from where it first lay; on
      // the spot itself the heading is noise and two frames in a row end it soon. A frame
      // without a heading breaks the run.)
      on_spot = false;
      if (heading) {
        const double b = wrapDeg(back.direction_deg + turned_deg_);
        out.retreat_bearing_deg = b;
        if (!retreat_bearing0_set_) {
          retreat_bearing0_deg_ = b;
          retreat_parallax0_deg_ = back.parallax_deg;
          retreat_bearing0_set_ = true;
        }
        out.retreat_swing_deg = std::fabs(wrapDeg(b - retreat_bearing0_deg_));
        const bool moved =
            t_.guide.retreat_pass_parallax_share <= 0 ||
            back.parallax_deg <= t_.guide.retreat_pass_parallax_share * retreat_parallax0_deg_;
        retreat_behind_ =
            out.retreat_swing_deg > t_.guide.retreat_pass_deg && moved ? retreat_behind_ + 1 : 0;
        on_spot = retreat_behind_ >= 2;
      } else {
        retreat_behind_ = 0;
      }
    }
    if (on_spot && clock_s_ - retreat_from_s_ >= t_.guide.retreat_min_s - 1e-9) {
      retreat_until_s_ = -1;  // back on the spot: on again
      // Held on the spot itself (a door jamb beside the way; a wall a metre beside a corridor's
      // mouth in a hall, where the parallax says "on the spot" 2 m off): a step to one side,
      // the other side the next time (home: 78 s at the kitchen door; mezzanine: 16 min
      // against the entrance hall's wall 1 m from the corridor).
      if (t_.guide.sidestep_deg > 0 && held_ && still_looks_ >= t_.guide.sidestep_looks) {
        sidestep_sign_ = -sidestep_sign_;
        sidestep_until_s_ = clock_s_ + t_.guide.sidestep_s;
        held_ = false;
      }
    } else if (heading) {
      raw = back.direction_deg;
      out.retreat = true;
    }
  } else {
    retreat_until_s_ = -1;  // timed out, or the estimate moved on
  }
  if (!out.retreat && clock_s_ < sidestep_until_s_) {
    raw = wrapDeg(raw + sidestep_sign_ * t_.guide.sidestep_deg);
    out.sidestep = true;
  }
}

void Guide::detour(size_t hops, double dt_s, double way, GuideStep& out, double& raw) {
  // A person caught at an obstacle the way points through slides along it to where the way is
  // square to it, and stays there: the blocked rule's lead back to the node's spot points
  // through it as well (mezzanine homing 101: 10 m of reading table between the person and
  // the node's spot, 11 minutes). Legs to alternate sides, each twice as long as the one
  // before, reach past an end of it whichever side it is nearer.
  // A step counts once the estimate has stayed nearer for kStepFrames: in a hall the estimate
  // flickers ahead for a few frames (mezzanine homing 101: 3 hops ahead in the library), and
  // measured against that the walk on down the corridor made no step for 20 s.
  constexpr int kStepFrames = 10;
  detour_clock_s_ += dt_s;
  if (best_hops_ == 0) {  // the walk's first frame with a way
    best_hops_ = hops;
    progress_at_s_ = detour_clock_s_;
    return;
  }
  if (hops >= best_hops_) {
    step_frames_ = 0;
  } else {
    if (step_frames_++ == 0) step_from_s_ = detour_clock_s_;
    if (step_frames_ >= kStepFrames) {
      best_hops_ = hops;
      progress_at_s_ = step_from_s_;
      step_frames_ = 0;
      detour_legs_ = 0;
      detour_until_s_ = -1;
    }
  }
  if (detour_legs_ == 0 && detour_clock_s_ < progress_at_s_ + t_.guide.detour_after_s) return;
  if (detour_clock_s_ >= detour_until_s_) {
    if (detour_legs_ > 0 && detour_clock_s_ < detour_until_s_ + t_.guide.detour_gap_s) return;
    detour_sign_ = -detour_sign_;
    detour_until_s_ = detour_clock_s_ + t_.guide.detour_s * (1 << std::min(detour_legs_, 3));
    ++detour_legs_;
  }
  // Aside from the way on (a lead back to the node's spot points through the obstacle too).
  raw = wrapDeg((out.retreat ? way : raw) + detour_sign_ * t_.guide.detour_deg);
  out.detour = true;
  out.retreat = false;
}

bool Guide::approach(const FeatureSet& obs, uint32_t node, double& raw, GuideStep& out) const {
  // In a hall the estimate moves on to a node metres before its spot (its view matches better
  // than the last node's), and the node's way on then points into a wall (mezzanine replay:
  // node 39 at the corridor's mouth took over 8-10 m along the gallery, and its way north held
  // the person against the gallery's north wall for 9 minutes). While the view is far from the
  // node's own (its median parallax over approach_parallax_deg) and the way to the spot is not
  // back behind the way on (an estimate that lags the walk), the cue leads to the spot.
  if (t_.guide.approach_parallax_deg <= 0) return false;
  const Homing to = homingTo(obs, node, filter_.mapMatches());
  if (!to.valid || to.consistency < t_.guide.homing_min_consistency ||
      to.parallax_deg <= t_.guide.approach_parallax_deg ||
      std::fabs(wrapDeg(to.direction_deg - raw)) > t_.guide.approach_max_turn_deg)
    return false;
  raw = to.direction_deg;
  out.approach = true;
  return true;
}

bool Guide::turnSpot(const FeatureSet& obs, uint32_t node, uint32_t next, double gamma, double dt_s,
                     double& raw, GuideStep& out) {
  if (t_.guide.turn_spot_deg <= 0 || next >= g_.size() || next == node) return false;
  const Edge* on = g_.edge(node, next);
  if (!on) return false;
  // The way in: from the node the estimate came from, or (when it came back from the way on,
  // the estimate moving to and fro between two nodes) from the node's one other neighbour.
  const Edge* back = nullptr;
  const Edge* other = nullptr;
  int others = 0;
  for (const Edge& e : g_.node(node).edges) {
    if (e.to == next) continue;
    ++others;
    other = &e;
    if (e.to == came_from_) back = &e;
  }
  if (!back && others == 1) back = other;
  if (!back) return false;
  const double in = wrapDeg(back->departure_bearing_deg + 180.0);  // in the node's frame
  if (std::fabs(wrapDeg(on->departure_bearing_deg - in)) < t_.guide.turn_spot_deg) return false;
  // (With turn_spot_way_in, as long as the way in took to walk while recording.)
  const bool way_in = t_.guide.turn_spot_way_in;
  const double max_s = way_in ? std::max(t_.guide.turn_spot_max_s, recordedTime(back->to, node))
                              : t_.guide.turn_spot_max_s;
  // (Back on the same turn node within a few seconds, as the estimate moves to and fro, the
  // approach goes on where it was, and a spot passed stays passed.)
  if (node != turn_node_ || clock_s_ - turn_seen_s_ > 2 * max_s) {
    turn_node_ = node;
    turn_passed_ = false;
    turn_s_ = 0;
    turn_behind_ = 0;
  }
  turn_seen_s_ = clock_s_;
  if (turn_passed_) return false;
  turn_s_ += dt_s;
  if (turn_s_ > max_s) {
    turn_passed_ = true;
    return false;
  }
  const double in_body = wrapDeg(in - gamma);  // the way in, in the body frame
  const Homing to = homingTo(obs, node, filter_.mapMatches());
  if (!to.valid || to.consistency < t_.guide.homing_min_consistency) {
    if (!way_in) return false;
    // (Along the way in, a frame without a heading to the spot neither passes it nor stops
    // the lead.)
    raw = in_body;
    out.turn_spot = true;
    return true;
  }
  // Passed: the spot lies behind along the way in (on the spot itself the heading is noise,
  // and two frames in a row end it soon).
  const double off_in = std::fabs(wrapDeg(to.direction_deg - in_body));
  if (off_in > 90.0) {
    if (++turn_behind_ >= 2) turn_passed_ = true;
    return false;
  }
  turn_behind_ = 0;
  if (off_in > t_.guide.turn_spot_cone_deg) return false;
  raw = way_in ? in_body : to.direction_deg;
  out.turn_spot = true;
  return true;
}

Homing Guide::homingTo(const FeatureSet& obs, uint32_t node,
                       const std::vector<Match>& matches) const {
  if (static_cast<int>(matches.size()) < t_.guide.homing_min_matches) return {};
  Homing h = homingDirection(rig_, obs, g_.node(node).features, matches);
  using Method = Tuning::Guide::HomingMethod;
  if (t_.guide.homing_method == Method::Pairwise) return h;
  // The tracked rotation, carried along the edges to another node (as the tracking carries it
  // when the estimate moves on); without one, the views' own (relativeRotation's).
  double seed = NAN;
  if (track_valid_ && track_node_ < g_.size()) {
    if (node == track_node_) {
      seed = track_gamma_deg_;
    } else {
      const double r =
          g_.pathRotation(track_node_, node, static_cast<size_t>(t_.guide.track_jump_hops));
      if (std::isfinite(r)) seed = wrapDeg(track_gamma_deg_ - r);
    }
  }
  Homing c;
  if (t_.guide.homing_joint_span_deg > 0) {
    if (std::isnan(seed)) {
      const Rotation own = relativeRotation(rig_, obs, g_.node(node).features, matches);
      if (own.valid) seed = own.gamma_deg;
    }
    if (!std::isnan(seed))
      c = homingConeJoint(rig_, obs, g_.node(node).features, matches, seed,
                          t_.guide.homing_joint_span_deg, 0.25, 45.0,
                          t_.guide.homing_cone_scale_deg);
  } else {
    c = homingCone(rig_, obs, g_.node(node).features, matches, 45.0, t_.guide.homing_cone_scale_deg,
                   seed);
  }
  const bool agree = t_.guide.homing_agree_deg <= 0 ||
                     (h.valid && std::fabs(wrapDeg(h.direction_deg - c.direction_deg)) <=
                                     t_.guide.homing_agree_deg);
  const bool taken = c.valid && c.arc_deg <= t_.guide.homing_max_arc_deg && agree;
  if (t_.guide.homing_method == Method::Correct) {
    // The pairwise rule's heading, validity and consistency, its direction the cone's where
    // the cone holds and the view is far enough off the node's for the sectors to be narrow.
    if (h.valid && taken && h.parallax_deg >= t_.guide.homing_cone_min_parallax_deg)
      h.direction_deg = c.direction_deg, h.arc_deg = c.arc_deg, h.gamma_deg = c.gamma_deg;
    return h;
  }
  h.valid = taken;
  h.direction_deg = c.direction_deg;
  h.consistency = c.consistency;
  h.arc_deg = c.arc_deg;
  h.gamma_deg = c.gamma_deg;
  return h;
}

namespace {
// Homing::parallax_deg and parallax_p80_deg from the landmarks' |parallax| (reordered; at
// least one).
void setParallax(std::vector<double>& par, Homing& h) {
  const size_t n = par.size();
  std::nth_element(par.begin(), par.begin() + static_cast<long>(n / 2), par.end());
  h.parallax_deg = par[n / 2];
  std::nth_element(par.begin(), par.begin() + static_cast<long>(n * 4 / 5), par.end());
  h.parallax_p80_deg = par[n * 4 / 5];
}
}  // namespace

Homing homingDirection(const RigModel& rig, const FeatureSet& now, const FeatureSet& target,
                       const std::vector<Match>& matches, double inlier_deg, size_t max_landmarks) {
  Homing h;
  const Rotation rot = relativeRotation(rig, now, target, matches);
  if (!rot.valid) return h;
  // Unit vectors of the inlier landmarks, now and in the target view (bounded scratch).
  // (par is reordered by setParallax; each landmark's own stays in par_of, for those off the
  // heading's line below. seen: the 45° sectors of the bearings now.)
  thread_local std::vector<double> cx, cy, tx, ty, par, par_of;
  cx.clear(), cy.clear(), tx.clear(), ty.clear(), par.clear(), par_of.clear();
  unsigned seen = 0;
  const size_t step = std::max<size_t>(1, (matches.size() + max_landmarks - 1) / max_landmarks);
  for (size_t k = 0; k < matches.size(); k += step) {
    const Feature& fn = now.feature(matches[k].a);
    const Feature& ft = target.feature(matches[k].b);
    if (fn.camera >= rig.cameras.size() || ft.camera >= rig.cameras.size()) continue;
    const double bc = rig.cameras[fn.camera].bearingDeg(fn.x);
    const double bt = rig.cameras[ft.camera].bearingDeg(ft.x);
    const double p = std::fabs(wrapDeg(bt - bc - rot.gamma_deg));
    if (p > inlier_deg) continue;
    par.push_back(p);
    par_of.push_back(p);
    seen |= 1u << (static_cast<unsigned>((wrapDeg(bc) + 180.0) / 45.0) & 7u);
    cx.push_back(std::cos(bc * M_PI / 180)), cy.push_back(std::sin(bc * M_PI / 180));
    tx.push_back(std::cos(bt * M_PI / 180)), ty.push_back(std::sin(bt * M_PI / 180));
  }
  const size_t n = cx.size();
  h.landmarks = static_cast<int>(n);
  if (n < 4) return h;
  setParallax(par, h);
  double hx = 0, hy = 0;
  size_t pairs = 0;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const double dc = cx[i] * cx[j] + cy[i] * cy[j], dt = tx[i] * tx[j] + ty[i] * ty[j];
      const double Cc = cx[i] * cy[j] - cy[i] * cx[j], Ct = tx[i] * ty[j] - ty[i] * tx[j];
      const double bx = cx[i] + cx[j], by = cy[i] + cy[j];
      const double bn = std::hypot(bx, by);
      if (bn < 1e-6 || dc == dt) continue;  // opposite landmarks, or no change
      const double A = dc > dt ? 1.0 : -1.0;
      const double B = Cc * Ct > 0 ? 1.0 : 0.0;
      const double f = 1.0 + B * (A - 1.0);
      hx += f * bx / bn, hy += f * by / bn;
      ++pairs;
    }
  if (pairs == 0) return h;
  h.consistency = std::hypot(hx, hy) / static_cast<double>(pairs);
  h.direction_deg = std::atan2(hy, hx) * 180 / M_PI;
  h.valid = true;
  // How far round the landmarks lie, and the parallax of those off the heading's line.
  const double ux = std::cos(h.direction_deg * M_PI / 180),
               uy = std::sin(h.direction_deg * M_PI / 180);
  const double off_cos = std::cos(M_PI / 4);
  par.clear();
  for (size_t i = 0; i < n; ++i)
    if (std::fabs(cx[i] * ux + cy[i] * uy) <= off_cos) par.push_back(par_of[i]);
  h.sectors = __builtin_popcount(seen);
  h.off_axis_landmarks = static_cast<int>(par.size());
  if (!par.empty()) {
    std::nth_element(par.begin(), par.begin() + static_cast<long>(par.size() / 2), par.end());
    h.off_axis_parallax_deg = par[par.size() / 2];
  }
  return h;
}

namespace {
constexpr int kConeBins = 360;  // 1° each

// The cone's vote under one rotation, from each match's bearing now and in the target view (in
// the matches' order): each landmark within inlier_deg of parallax votes, with a weight rising to
// 1 at parallax_scale_deg, for the half-plane of headings that turn its bearing the way its
// parallax says. vote[b] is bin b's summed weight; par (if given) gets every inlier's |parallax|.
struct ConeVote {
  int landmarks = 0;
  double total = 0, best = -1;
  int at = 0;  // the first bin of the greatest vote
  double consistency() const { return std::max(0.0, 2.0 * best / total - 1.0); }
};
ConeVote coneVote(const std::vector<std::pair<double, double>>& bearings, double gamma_deg,
                  double inlier_deg, double parallax_scale_deg, double* vote,
                  std::vector<double>* par) {
  ConeVote v;
  // Sector votes as a difference array over the circle, the weights summed.
  double diff[kConeBins + 1] = {0};
  const double scale = std::max(parallax_scale_deg, 1e-3);
  for (const auto& [a, a_target] : bearings) {
    const double p = wrapDeg(a_target - a - gamma_deg);
    if (std::fabs(p) > inlier_deg) continue;
    ++v.landmarks;
    if (par) par->push_back(std::fabs(p));
    const double w = std::min(1.0, std::fabs(p) / scale);
    if (w <= 0) continue;
    // p > 0 (v counter-clockwise of u): the sector runs clockwise from u by 180 − p; p < 0:
    // counter-clockwise from u by 180 − |p|.
    const double from = p > 0 ? a - (180.0 - p) : a;
    const double width = 180.0 - std::fabs(p);
    int b0 = static_cast<int>(std::floor(from + 0.5)) % kConeBins;
    if (b0 < 0) b0 += kConeBins;
    const int len = std::max(1, static_cast<int>(std::lround(width)));
    const int b1 = b0 + len;  // exclusive, may pass kConeBins
    if (b1 <= kConeBins) {
      diff[b0] += w, diff[b1] -= w;
    } else {
      diff[b0] += w, diff[kConeBins] -= w;
      diff[0] += w, diff[b1 - kConeBins] -= w;
    }
    v.total += w;
  }
  double run = 0;
  for (int b = 0; b < kConeBins; ++b) {
    run += diff[b];
    vote[b] = run;
    if (run > v.best) v.best = run, v.at = b;
  }
  return v;
}

void matchBearings(const RigModel& rig, const FeatureSet& now, const FeatureSet& target,
                   const std::vector<Match>& matches, std::vector<std::pair<double, double>>& out) {
  out.clear();
  forEachMatchBearing(rig, now, target, matches,
                      [&](double a, double a_target) { out.emplace_back(a, a_target); });
}
}  // namespace

namespace {
// homingCone under a rotation given, from the matches' bearings (matchBearings).
Homing coneFromBearings(const std::vector<std::pair<double, double>>& bearings, double gamma_deg,
                        double inlier_deg, double parallax_scale_deg) {
  Homing h;
  thread_local std::vector<double> par;
  par.clear();
  double vote[kConeBins];
  const ConeVote v = coneVote(bearings, gamma_deg, inlier_deg, parallax_scale_deg, vote, &par);
  const size_t n = par.size();
  h.landmarks = static_cast<int>(n);
  h.gamma_deg = gamma_deg;
  if (n < 4) return h;
  setParallax(par, h);
  if (v.total < 2) return h;  // on the spot: hardly a landmark says anything
  // The run of bins within a hair of the best around it, its middle (circularly).
  const double tol = 1e-6 * v.total;
  const int at = v.at;
  int lo = 0, hi = 0;
  while (lo > -kConeBins + 1 &&
         vote[((at + lo - 1) % kConeBins + kConeBins) % kConeBins] >= v.best - tol)
    --lo;
  while (hi < kConeBins - 1 + lo && vote[(at + hi + 1) % kConeBins] >= v.best - tol) ++hi;
  h.direction_deg = wrapDeg(at + 0.5 * (lo + hi));
  h.arc_deg = hi - lo + 1;
  h.consistency = v.consistency();
  h.valid = true;
  return h;
}
}  // namespace

Homing homingCone(const RigModel& rig, const FeatureSet& now, const FeatureSet& target,
                  const std::vector<Match>& matches, double inlier_deg, double parallax_scale_deg,
                  double gamma_deg) {
  Rotation rot;
  if (std::isnan(gamma_deg))
    rot = relativeRotation(rig, now, target, matches);
  else
    rot.gamma_deg = gamma_deg, rot.valid = true;
  if (!rot.valid) return {};
  thread_local std::vector<std::pair<double, double>> bearings;
  matchBearings(rig, now, target, matches, bearings);
  return coneFromBearings(bearings, rot.gamma_deg, inlier_deg, parallax_scale_deg);
}

Homing homingConeJoint(const RigModel& rig, const FeatureSet& now, const FeatureSet& target,
                       const std::vector<Match>& matches, double gamma0_deg, double span_deg,
                       double step_deg, double inlier_deg, double parallax_scale_deg) {
  // The matches' bearings once, and at each rotation the vote alone (its consistency); the whole
  // cone, from the same bearings, only under the rotation kept. The same as homingCone at every
  // step, kept the same way (ReactiveHeading.JointConeIsTheBestOfThePlainCones), at about a third
  // of the cost: 300 matches over the default's 81 steps, 207-217 µs of CPU a call against 628-646
  // µs for homingCone at every step (bench_features, BM_HomingConeJoint against
  // BM_Reference_HomingConeJointByPlainCones, 3 runs on the 2-core host; wrapDeg's fast path
  // included, 264-270 µs without it).
  thread_local std::vector<std::pair<double, double>> bearings;
  matchBearings(rig, now, target, matches, bearings);
  double vote[kConeBins];
  double best_score = -1, best_g = NAN;
  const int steps = static_cast<int>(std::floor(span_deg / std::max(step_deg, 1e-3)));
  for (int i = -steps; i <= steps; ++i) {
    const double g = gamma0_deg + i * step_deg;
    const ConeVote v = coneVote(bearings, g, inlier_deg, parallax_scale_deg, vote, nullptr);
    if (v.landmarks < 4 || v.total < 2) continue;  // homingCone's result would not be valid
    const double score = v.consistency() - 1e-4 * std::fabs(g - gamma0_deg);
    if (score > best_score) best_score = score, best_g = g;
  }
  if (std::isnan(best_g)) return Homing{};
  return coneFromBearings(bearings, best_g, inlier_deg, parallax_scale_deg);
}

void directionToMotors(double dir, const std::vector<double>& az, double strength,
                       std::vector<float>& out) {
  out.assign(az.size(), 0.0f);
  if (az.empty()) return;
  // The two motors on either side of the direction.
  size_t lo = 0, hi = 0;
  double dlo = -1e9, dhi = 1e9;
  for (size_t i = 0; i < az.size(); ++i) {
    const double d = wrapDeg(az[i] - dir);  // > 0: motor is counter-clockwise of the direction
    if (d <= 0 && d > dlo) dlo = d, lo = i;
    if (d >= 0 && d < dhi) dhi = d, hi = i;
  }
  if (dlo < -1e8) {  // all motors on one side: use the nearest
    out[hi] = static_cast<float>(strength);
    return;
  }
  if (dhi > 1e8) {
    out[lo] = static_cast<float>(strength);
    return;
  }
  const double gap = dhi - dlo;
  if (lo == hi || gap < 1e-9) {
    out[lo] = static_cast<float>(strength);
    return;
  }
  const double f = -dlo / gap;  // 0 at lo, 1 at hi
  // Within a quarter of the gap of a motor: that motor alone; else split by proximity.
  if (f < 0.25) {
    out[lo] = static_cast<float>(strength);
  } else if (f > 0.75) {
    out[hi] = static_cast<float>(strength);
  } else {
    out[lo] = static_cast<float>(strength * (1 - f));
    out[hi] = static_cast<float>(strength * f);
  }
}

}  // namespace bodynav::core
