// Localisation on the place graph (the node filter), and the body-relative guidance it feeds:
// direction = departure bearing − γ, smoothed with hysteresis, plus arrived / lost / turn-around.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "place_graph.h"
#include "vocabulary.h"

namespace bodynav::core {

struct FilterEstimate {
  uint32_t node = kNoNode;
  double confidence = 0;  // posterior mass of the MAP node and its direct neighbours
  bool relocalized = false;
};

// A node's likelihood from its view's match count m (those that count: all, or the ones that
// agree on the rotation) and Ψ (the mean match distance; infinite: under min_matches):
// ((1 + m²) / (ε + Ψ))^likelihood_exponent, Ψ taken as 100 where infinite.
double nodeLikelihood(double m, double psi, const Tuning::Filter& f);

// Discrete Bayes filter over node labels, on a window of nodes around the current estimate:
// prediction with a Gaussian over graph hops, update with p(z|x) ∝ m_x² / (ε + Ψ_x), m_x the match
// count. (The source uses 1/(ε + Ψ); the mean match distance alone barely separates nodes, the
// match count does: documented deviation.)
class NodeFilter {
 public:
  NodeFilter(const PlaceGraph& g, const Tuning& t);
  void reset(uint32_t node);  // known start (e.g. the end of a recording)
  void resetUniform();        // no idea (kidnapped)
  // With a vocabulary, relocalization compares against its best hits and their neighbours
  // instead of every node.
  void setVocabulary(const Vocabulary* v) { vocab_ = v; }
  // The rig's bearing model, for the checks of the matches (filter.verify_bin_deg,
  // filter.verify_track_deg); without one every match counts.
  void setRig(const RigModel* rig) { rig_ = rig; }
  // The rotation of the view the next update compares, relative to `node`'s frame, as tracked
  // (filter.verify_track_deg); kNoNode: none known.
  void setPredictedRotation(uint32_t node, double gamma_deg) {
    pred_node_ = node;
    pred_gamma_deg_ = gamma_deg;
  }
  // The goal the person is led to, for the directed motion prior (filter.advance_bias): hop
  // counts to it are taken once, here; kNoNode: none.
  void setGoal(uint32_t goal);
  // Whether the next update expects the person to walk toward the goal (the belt says go).
  void setAdvancing(bool on) { advancing_ = on; }
  FilterEstimate update(const FeatureSet& obs);
  const std::vector<double>& belief() const { return belief_; }
  // The matches of the last update against the MAP node (for the rotation).
  const std::vector<Match>& mapMatches() const { return map_matches_; }
  struct Score {
    uint32_t node;
    int matches;
    double psi, likelihood;
    int agreeing = -1;  // matches that agree on the rotation (-1: not checked)
  };
  // What the last update measured for each node of its window (for inspection and tests).
  const std::vector<Score>& lastScores() const { return scores_; }

 private:
  void score(uint32_t node, const FeatureSet& obs, double& lik);
  // Adds the vocabulary's best hits for the view, and their neighbours, to the window.
  void lookWider(const FeatureSet& obs);
  const PlaceGraph& g_;
  const Tuning& t_;
  const Vocabulary* vocab_ = nullptr;
  const RigModel* rig_ = nullptr;
  uint32_t pred_node_ = kNoNode;
  double pred_gamma_deg_ = 0;
  // Per node, the rotation predicted for this update (valid where pred_stamp_ == stamp_): one
  // bounded BFS from pred_node_ composing the edges' frame rotations.
  std::vector<double> pred_rot_;
  std::vector<int> pred_hops_;  // ... and over how many hops (the BFS's own depth too)
  std::vector<uint32_t> pred_stamp_, bfs_;
  bool use_pred_ = false;       // this update checks the matches against pred_rot_
  bool verify_global_ = false;  // ... and its global check's candidates (global_verify_deg)
  void predictRotations();
  std::vector<Vocabulary::Hit> hits_;
  std::vector<double> belief_, prior_, lik_;
  std::vector<int> goal_hops_;  // per node, hops to the goal (-1: unreachable or no goal)
  bool advancing_ = false;
  std::vector<uint32_t> window_;
  std::vector<std::pair<uint32_t, int>> near_;  // BFS scratch
  std::vector<uint32_t> in_window_;             // stamp per node: in this frame's window
  uint32_t stamp_ = 0;
  std::vector<Match> scratch_, map_matches_;
  std::vector<Score> scores_;
  uint32_t map_ = kNoNode;
  int low_frames_ = 0;
  int check_frames_ = 0;  // frames since the last global check
  bool weak_ = false;     // the last update's MAP node matched under widen_matches
};

enum class CueKind : uint8_t { None, Go, Arrived, Lost, TurnAround };

struct Cue {
  CueKind kind = CueKind::None;
  double direction_body_deg = 0;  // counter-clockwise positive, 0 = straight ahead
  double strength = 0;            // 0..1
};

// The rules that say "arrived" (guide.arrive_*): frames at the spot, a dwell beside it, the
// parallax passing its least, a sparse stay within two hops, the spot's bearing flipping.
enum class ArrivalRule { None, Frames, Dwell, Pass, Sparse, Flip, Spot, Near };
const char* arrivalRuleName(ArrivalRule r);

struct GuideStep {
  Cue cue;
  uint32_t node = kNoNode;  // where the filter thinks we are
  uint32_t next = kNoNode;  // the via point we head for
  double gamma_deg = 0;     // rotation now vs the node's frame
  bool gamma_valid = false;
  double raw_direction_deg = 0;  // before smoothing
  double confidence = 0;
  double goal_parallax_deg = -1;      // median parallax against the goal's view (-1: not measured)
  double goal_parallax_p80_deg = -1;  // ... its 80th percentile (the near landmarks)
  double goal_share = -1;             // share of the goal's features matched (-1: not measured)
  double goal_mass = 0;               // the belief on the goal and its close neighbours
  double lateral_deg = 0;  // rotation ahead − tracked: a sideways offset's parallax (0: none)
  int ahead_votes = -1;    // matches that voted for the rotation ahead (-1: not measured)
  double wall_left_m = -1, wall_right_m = -1;  // the walls beside the walk (sideFlow; -1: not
                                               // measured, 99: no step's parallax)
  double wall_steer_deg = 0;                   // the cue's turn away from them
  double moved_deg = -1;   // parallax against the view blocked_s ago (-1: not measured now)
  bool retreat = false;    // blocked: leading back to the node's own spot
  bool sidestep = false;   // blocked on the spot itself: stepping to one side
  bool detour = false;     // no step nearer the goal for a while: round an obstacle
  bool backtrack = false;  // off the map for a while: back the way the body walked since
  bool approach = false;   // far from the node's own spot: toward it before its way on
  bool turn_spot = false;  // at a turn: toward the node's own spot before its way on
  bool held_way = false;   // the estimate fell back a hop: the way on of the node it left
  double retreat_parallax_deg = -1;      // ... the parallax to that spot (-1: not measured)
  double retreat_parallax_p80_deg = -1;  // ... its 80th percentile
  // ... the ground-fixed bearing to that spot (NaN: no heading) and its turn since the lead
  // back's first heading (guide.retreat_pass_deg).
  double retreat_bearing_deg = std::numeric_limits<double>::quiet_NaN();
  double retreat_swing_deg = 0;
  double moved_share = -1;  // share of the view matched again in the view blocked_s ago
  // Where γ came from: 0 none, 1 the tracked prediction corrected by the node, 2 the prediction
  // alone, 3 the node's measurement alone, 4 re-anchored on the node's recent measurements
  // (guide.gamma_reanchor_frames).
  int gamma_source = 0;
  double meas_gamma_deg = 0;  // the node's own measurement of γ (meas_votes 0: none)
  int meas_votes = 0;
  // Diagnostics: the other of the two measurements (the vote alone, or refined by the step's
  // sign test: guide.measure_translation).
  double meas_other_gamma_deg = 0;
  double turned_deg = 0;  // the body's turning since the walk began, frame to frame
  // With Guide::setDiagnostics: the view against the estimated node's own (the reactive
  // heading to its spot and the parallax; -1 and NaN: not measured).
  double node_parallax_deg = -1, node_parallax_p80_deg = -1;
  double node_heading_deg = std::numeric_limits<double>::quiet_NaN(), node_consistency = -1;
  // Which rule said "arrived" (with cue.kind Arrived; None otherwise).
  ArrivalRule arrived_by = ArrivalRule::None;
  // guide.arrive_flip_s: this frame's view of the goal on its ring (landmarks -1: none taken),
  // the spot's ground-fixed bearing, and whether it counted toward a sighting.
  int flip_landmarks = -1;
  double flip_consistency = -1, flip_bearing_deg = 0;
  bool flip_counted = false;
};

// Reactive heading (Şahin, design notes): from matched features seen now and in a target view,
// the body-frame direction that leads toward where the target view was taken. For each pair of
// matched landmarks (i, j) with bearings u now (c) and in the target (t): A = sgn(u_i·u_j now −
// then) (the pair looks narrower now: we are farther away, go toward it), B = 1 when the pair keeps
// its left-right order, u_ij = (1 + B(A − 1)) · bisector of u_i^c and u_j^c; h = Σ u_ij. It needs
// only bearings within each view, not the rotation between them. Matches whose bearing change
// strays more than `inlier_deg` from the views' rotation are left out (mismatches).
struct Homing {
  bool valid = false;
  double direction_deg = 0;  // body frame, counter-clockwise positive
  double consistency = 0;    // |h| / pairs, 0..1
  double parallax_deg = 0;  // median |bearing change − rotation| of the landmarks: ~0 on the spot
  double parallax_p80_deg = 0;  // ... its 80th percentile (the near landmarks beside the way)
  int landmarks = 0;
  double gamma_deg = 0;  // homingCone: the rotation between the views it took
  double arc_deg = 360;  // ... how wide the run of best-agreed headings is (its middle is taken)
  // homingDirection: how far round the landmarks lie (45° sectors of the bearing now holding
  // one), and those 45° or more off the heading's line: their count and median parallax (-1 if
  // none). A landmark on the line between here and the target shows no parallax however far
  // off the target is (seen through a door, only those match); one off the line shows it.
  int sectors = 0;
  int off_axis_landmarks = 0;
  double off_axis_parallax_deg = -1;
};
Homing homingDirection(const RigModel& rig, const FeatureSet& now, const FeatureSet& target,
                       const std::vector<Match>& matches, double inlier_deg = 45.0,
                       size_t max_landmarks = 160);
// The same heading from the geometry of each landmark alone, given the rotation γ between the
// views: a landmark seen along u now and along v in the target view (v turned into the body's
// frame now by γ) lies at a·u from here and at b·v from the target, a, b > 0, so the way to the
// target, a·u − b·v, lies in the sector between u and −v (180° less the landmark's parallax
// wide). Each landmark votes for its sector, weighted min(1, |parallax| / parallax_scale_deg)
// (a far landmark's side of the way is within the bearings' noise); the heading is the middle
// of the run of directions that the most weight agrees on. Unlike the pairwise rule it takes no
// landmark's distance to be like another's: a near wall beside a door and the far end of a
// corridor each say only what their own bearings imply. consistency = 2·(agreeing weight /
// all weight) − 1, so that random sides give about 0 and unanimity 1. γ: `gamma_deg`, or when
// NaN, relativeRotation's between the two views.
Homing homingCone(const RigModel& rig, const FeatureSet& now, const FeatureSet& target,
                  const std::vector<Match>& matches, double inlier_deg = 45.0,
                  double parallax_scale_deg = 2.0, double gamma_deg = NAN);
// The cone under the rotation that its landmarks agree on best: homingCone at every rotation
// within span_deg of gamma0_deg in steps of step_deg, the one of the greatest consistency taken
// (the nearest to gamma0_deg among equals). Under the true rotation every landmark's sector
// holds the way; a rotation off by e turns each far landmark's sector to the same side, and
// landmarks all round then hold no common way. (Open loop, mezzanine: the cone is 4-5 deg off
// the way under the true rotation and 13-30 deg under one 3 deg off.)
Homing homingConeJoint(const RigModel& rig, const FeatureSet& now, const FeatureSet& target,
                       const std::vector<Match>& matches, double gamma0_deg, double span_deg,
                       double step_deg, double inlier_deg = 45.0, double parallax_scale_deg = 2.0);
// The views were compared: a heading, or (on the spot exactly, where no bearing changed and
// there is no heading) enough landmarks for the parallax.
inline bool comparedView(const Homing& h) {
  return h.valid || h.landmarks >= 4;
}

class Guide {
 public:
  Guide(const PlaceGraph& g, const RigModel& rig, const Tuning& t);
  void start(uint32_t from_node, uint32_t goal);
  void startLost(uint32_t goal);
  GuideStep step(const FeatureSet& obs, double dt_s);
  const NodeFilter& filter() const { return filter_; }
  void setVocabulary(const Vocabulary* v) { filter_.setVocabulary(v); }
  uint32_t goal() const { return goal_; }
  // Also measures, every frame, the view against the estimated node's own (GuideStep::node_*):
  // for traces, not for guidance.
  void setDiagnostics(bool on) { diagnostics_ = on; }

 private:
  // One frame; step() then tells the filter whether the person is expected to walk on.
  GuideStep stepOnce(const FeatureSet& obs, double dt_s);
  const PlaceGraph& g_;
  const RigModel& rig_;
  const Tuning& t_;
  NodeFilter filter_;
  uint32_t goal_ = kNoNode;
  double smooth_x_ = 1, smooth_y_ = 0;
  double shown_deg_ = 0;   // in the ground-fixed frame of turned_deg_
  double turned_deg_ = 0;  // the body's rotation since the start, summed frame to frame
  bool have_dir_ = false;
  int arrive_frames_ = 0, beside_frames_ = 0;  // this run's frames at the spot, beside it
  int dwell_frames_ = 0;                       // this stay's frames near enough (dwell rule)
  double clock_s_ = 0;                         // time guided so far
  double goal_around_s_ = 0;  // how long the estimate or the belief has been on the goal
  double arrive_wait_s_ = 0;  // ... before any rule may say "arrived" (guide.arrive_edge_share)
  double goal_gap_s_ = -1;    // the recording's time from the goal to its nearest neighbour
  int spot_frames_ = 0;       // frames in a row on the goal's spot (guide.arrive_spot_p80_deg)
  double near_s_ = 0;         // time on the goal's spot in the stay near it (arrive_near_s)
  // Since the estimate was last two hops or more from the goal (on ring_from_), and the wait
  // that asks for before "arrived" (guide.arrive_ring_share).
  double ring_s_ = 0, ring_wait_s_ = 0;
  uint32_t ring_from_ = kNoNode;
  double off_ring_s_ = 0;     // how long the estimate has been two hops off or more, in a row
  bool ring_fresh_ = true;    // the next frame on the ring is a way in: its wait is measured
  double goal_held_s_ = 0;    // how long the goal node has held the belief
  double goal_nb_share_ = 0;  // the most of the goal's features a neighbour's view matches
  double goal_best_parallax_ = -1, goal_best_at_s_ = 0;  // least parallax at the goal, and when
  // This visit of the goal (while it holds the belief): the last parallaxes measured (a ring),
  // how many, and the least of their running median.
  static constexpr int kMaxPassFrames = 9;
  double visit_par_[kMaxPassFrames] = {};
  int visit_frames_ = 0;
  double visit_best_ = -1;
  std::vector<uint32_t> near_;  // the goal's close neighbours (guide.arrive_near_gap_s)
  // This stay within two hops of the goal (guide.arrive_sparse_s): the times of its last
  // frames at the spot (a ring), how many, and the time of its first.
  static constexpr int kMaxSparseFrames = 32;
  double sparse_at_s_[kMaxSparseFrames] = {};
  int sparse_frames_ = 0;
  double sparse_first_s_ = 0;
  // guide.arrive_flip_s: the goal spot's ground-fixed bearing on the last frames (for a
  // sighting) and the sightings of this stay on the ring (a ring of times and bearings).
  static constexpr int kFlipFrames = 3, kMaxSightings = 64;
  static constexpr double kFlipSpreadDeg = 25;
  double flip_bearing_[kFlipFrames] = {};
  int flip_run_ = 0;
  struct Sighting {
    double at_s, bearing_deg;
  };
  Sighting sightings_[kMaxSightings] = {};
  int sightings_n_ = 0;
  std::vector<Match> flip_matches_;
  // Takes this frame's view of the goal (`goal_view` when the estimate is on the goal) into the
  // stay's sightings, and says whether the spot was walked through.
  bool flipArrival(const FeatureSet& obs, uint32_t node, const Homing& goal_view, GuideStep& out);
  // A new walk to goal: clears what start and startLost share (clock, arrival, blocked, tracking).
  void setGoal(uint32_t goal);
  // guide.arrive_spot_p80_deg: counts a frame on the goal's spot by the stricter test into the
  // run, and says whether the run has now arrived.
  // (goal_share: this frame's goalShare(obs), its matches in goal_matches_; -1: not taken yet.)
  bool spotArrival(const FeatureSet& obs, const FilterEstimate& est, double goal_share);
  bool nearArrival(const FeatureSet& obs, const FilterEstimate& est, double dt_s);
  // guide.arrive_sparse_s: counts a frame on the goal at its spot into this stay, and says
  // whether the stay has now arrived.
  bool sparseArrival(const Homing& goal_view, double confidence);
  // The recording's time from `from` to `to` along the fewest-hops path.
  double recordedTime(uint32_t from, uint32_t to) const;
  // The share of the goal's features `view` matches (matchedShare), the matches in goal_matches_.
  double goalShare(const FeatureSet& view);
  int lost_frames_ = 0;
  // guide.backtrack_after_s: how long the view has been off the map (the estimated node sharing
  // under backtrack_matches with it) while the belt said go, the ground-fixed heading walked
  // meanwhile (a sum of unit vectors), and the lead back: its direction and until when.
  double off_map_s_ = 0, off_x_ = 0, off_y_ = 0;
  double backtrack_deg_ = 0, backtrack_until_s_ = -1;
  // Sets the cue (and true) while leading back out of what the map never saw.
  bool backtrack(double dt_s, GuideStep& out);
  // γ tracking: the rotation since the previous frame (many matches, little parallax) predicts γ;
  // the node's own measurement corrects it when it agrees (see Guide::step).
  FeatureSet prev_obs_;
  // The reactive heading toward `node`'s view from obs's `matches` with it (none: too few).
  Homing homingTo(const FeatureSet& obs, uint32_t node, const std::vector<Match>& matches) const;
  std::vector<Match> vo_matches_, homing_matches_, ahead_matches_;
  // The path to the goal from the estimate (or the way on held), and arrive_near_s's.
  std::vector<uint32_t> way_path_, near_path_;
  double wall_m_[2] = {-1, -1};         // the walls beside the walk, left and right (-1: none)
  double wall_at_s_[2] = {-1e9, -1e9};  // ... when each was last measured
  // Blocked (guide.blocked_s): compares the view with the one blocked_s ago; while blocked at
  // `node`, sets out.retreat and `raw` to the way back to the node's own spot.
  void checkBlocked(const FeatureSet& obs, uint32_t node, GuideStep& out, double& raw);
  // The view to compare with, when it was taken, and the retreat.
  FeatureSet still_ref_;
  double still_ref_at_s_ = -1;
  double blocked_seen_s_ = -1;  // when the check last ran
  double blocked_at_s_ = -1e9;  // when it last found the view not moving while the belt said go
  bool view_still_ = false;     // ... and whether its last look found that
  int still_looks_ = 0;         // ... how many looks in a row have
  double retreat_until_s_ = -1, retreat_from_s_ = -1;
  uint32_t retreat_node_ = kNoNode;
  // guide.retreat_pass_deg: the spot's ground-fixed bearing on the lead back's first frame with
  // a heading (when set), and the frames in a row it has lain past the gate since.
  double retreat_bearing0_deg_ = 0;
  bool retreat_bearing0_set_ = false;
  double retreat_parallax0_deg_ = 0;  // ... the median parallax against the node then
  int retreat_behind_ = 0;
  bool retreat_held_ = false;  // ... and whether the lead back began held (guide.retreat_pass_held)
  // guide.retreat_hold_hops: the nodes near retreat_node_ on which the lead back goes on, and
  // the view's matches with retreat_node_ when the estimate is on one of them.
  std::vector<std::pair<uint32_t, int>> retreat_near_;
  std::vector<Match> retreat_matches_, goal_matches_;
  double sidestep_until_s_ = -1;  // held on the spot: stepping aside until then
  bool held_ = false;             // the last blocked check: nothing in view moved at all
  double window_turn_deg_ = 0;    // the largest |cue| since the last blocked check
  double sidestep_sign_ = -1;     // which side (+1 left), turned each time
  // Approach (guide.approach_parallax_deg): sets `raw` toward `node`'s own spot while the view is
  // far from its own and the spot is not behind the way on; false when it does not apply.
  bool approach(const FeatureSet& obs, uint32_t node, double& raw, GuideStep& out) const;
  // Turn spot (guide.turn_spot_deg): sets `raw` toward `node`'s own spot at a turn until the
  // spot is passed; false when it does not apply. `next` is the via point after it, `gamma`
  // the rotation against the node's frame.
  bool turnSpot(const FeatureSet& obs, uint32_t node, uint32_t next, double gamma, double dt_s,
                double& raw, GuideStep& out);
  // The way on held (guide.regress_hold_s): sets `way_node` and `way_gamma` (the rotation
  // against its frame) to the node nearest the goal the estimate was on lately when `node`
  // (`hops` on the path to the goal, `gamma` against its frame) is a fall back by one hop from
  // it and `d` (the rotation since the last frame) is known; false (and `node` becomes that
  // node) otherwise.
  bool holdWayOn(uint32_t node, size_t hops, double gamma, const Rotation& d, uint32_t& way_node,
                 double& way_gamma);
  uint32_t ahead_node_ = kNoNode;  // ... that node
  size_t ahead_hops_ = 0;          // ... its path's length to the goal (nodes)
  double ahead_seen_s_ = 0;        // ... when the estimate was last on it
  double ahead_gamma_deg_ = 0;     // ... the rotation against its frame now
  bool diagnostics_ = false;
  uint32_t last_node_ = kNoNode;  // the estimate's node on the last frame
  uint32_t came_from_ = kNoNode;  // ... and the one before the present one
  uint32_t turn_node_ = kNoNode;  // the turn node being approached, or passed
  bool turn_passed_ = false;      // ... its spot passed (or the time spent)
  double turn_s_ = 0;             // ... time led toward it
  double turn_seen_s_ = 0;        // ... when the estimate was last on it
  int turn_behind_ = 0;           // ... frames in a row with the spot behind the way in
  // Detour (guide.detour_after_s): turns `raw` aside from it (from `way`, the plain way on,
  // during a retreat) while no step nearer the goal (`hops` from the estimate) has been made
  // for a while.
  void detour(size_t hops, double dt_s, double way, GuideStep& out, double& raw);
  size_t best_hops_ = 0;        // fewest hops to the goal so far (0: none yet)
  double detour_clock_s_ = 0;   // time guided with a direction (lost frames do not count)
  double progress_at_s_ = 0;    // ... when best_hops_ last fell
  int step_frames_ = 0;         // frames in a row nearer than best_hops_ (a step, once held)
  double step_from_s_ = 0;      // ... since when
  double detour_until_s_ = -1;  // this leg turns aside until then
  int detour_legs_ = 0;         // legs since the last step
  double detour_sign_ = -1;     // the side of the last leg (+1 left)
  // guide.gamma_reanchor_frames: the last confident measurements' disagreements with the
  // tracked γ (a ring), and how many.
  static constexpr int kMaxReanchor = 64;
  double innov_[kMaxReanchor] = {};
  int innov_n_ = 0, innov_at_ = 0;
  int since_jump_ = -1;  // frames since a jump of two hops or more armed it (-1: not armed)
  // Adds a disagreement; true with `shift` set when the ring, full, agrees on one past the gate.
  bool reanchor(double innovation_deg, double& shift);
  bool track_valid_ = false;
  double track_gamma_deg_ = 0;
  uint32_t track_node_ = kNoNode;
  int rejected_ = 0;
  // guide.gamma_fallback_mad_deg: the disagreements of the node's measurements with the tracked
  // γ in this run of rejections (a ring), how many; and whether they agree with each other.
  static constexpr int kMaxRejected = 32;
  double rejected_innov_[kMaxRejected] = {};
  int rejected_n_ = 0;
  bool rejectionsAgree() const;
};

// Belt mapping: intensities per motor for a direction — the nearest motor, or the two adjacent
// motors with split intensity when the direction falls between them.
void directionToMotors(double direction_deg, const std::vector<double>& motor_azimuths_deg,
                       double strength, std::vector<float>& intensity_out);

}  // namespace bodynav::core
