// Learns the rig model (match matrix H and per-camera bearing models) from a rotate-in-place
// recording, and measures rotations between two observations with it.
//
// Training (design notes, "Match matrix"): the person turns in place `turns` times at a roughly
// constant speed, so the body rotation between frames a and b is η = 360°·turns·(t_b − t_a)/T.
// Every feature match between camera r in frame b and camera s in frame a then says
//   η = bearing_s(x_a) − bearing_r(x_b),  bearing_c(x) = θ_c + k_c (x − cx_c).
// H(r, s) is the robust circular mean of η per camera pair (the source's coarse matrix); θ and k
// come from a robust least-squares fit over all matches (θ_0 = 0 fixes the body frame).
#pragma once

#include <functional>
#include <vector>

#include "bodynav/common/result.h"
#include "features.h"
#include "rig_model.h"

namespace bodynav::core {

struct TrainingParams {
  double turns = 2.0;
  float ratio = 0.8f;
  size_t pair_stride = 0;  // frame gap step between compared frames; 0 = about 1/20 turn
  double outlier_deg = 6.0;
  bool lens = true;  // fit the lens terms of the bearing model (rig_model.h); false: linear
  // The body's rotation between frames measured (frame to frame, with the bearing model of a
  // first fit, scaled to `turns`) in place of a steady pace's, for a second fit; false: the pace
  // alone (the source).
  bool measured_turn = true;
};

class RigTrainer {
 public:
  RigTrainer(std::vector<CameraBearing> cameras, const TrainingParams& p);
  void add(const FeatureSet& features, double t_s);
  size_t frames() const { return frames_.size(); }
  // progress(done, total) is called while pairs are matched.
  Result<RigModel> train(const std::function<void(size_t, size_t)>& progress = {}) const;

 private:
  std::vector<CameraBearing> init_;
  TrainingParams p_;
  std::vector<FeatureSet> frames_;
  std::vector<double> t_;
};

// Calls fn(bearing_now, bearing_then) for each match (a = now, b = then) whose features' cameras
// the rig has: the bearings (deg, body frame, not wrapped) the two views see the landmark at.
// Every per-match estimate below starts from these.
template <class Fn>
void forEachMatchBearing(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                         const std::vector<Match>& matches, Fn&& fn) {
  const size_t cams = rig.cameras.size();
  for (const auto& m : matches) {
    const Feature& fn_now = now.feature(m.a);
    const Feature& fn_then = then.feature(m.b);
    if (fn_now.camera >= cams || fn_then.camera >= cams) continue;
    fn(rig.cameras[fn_now.camera].bearingDeg(fn_now.x),
       rig.cameras[fn_then.camera].bearingDeg(fn_then.x));
  }
}

struct Rotation {
  double gamma_deg = 0;   // yaw_now − yaw_then, counter-clockwise positive
  double confidence = 0;  // share of matches in the vote's peak
  int votes = 0;
  int matches = 0;
  bool valid = false;
  // Enough agreeing matches to trust on its own (not only as a correction of a tracked value).
  bool confident() const { return valid && votes >= 10 && confidence >= 0.3; }
};

// Relative rotation between `now` and `then` from their matches (a = now, b = then): histogram
// vote over the per-match rotations, then a circular mean inside the peak. With axis_cone_deg <
// 90 only the matches whose bearing now lies within that of straight ahead or straight behind
// vote (when at least 12 do): walking forward moves those least, whatever their distance, while
// a near wall beside the walk shifts by many degrees per step and biases the vote (home, a 1.5 m
// room: 2° a frame, 20° an edge).
Rotation relativeRotation(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                          const std::vector<Match>& matches, double bin_deg = 2.0,
                          double axis_cone_deg = 90.0);

// The rotation under which every match's bearing change is what a straight step gives (a
// seed's vote corrected): a step in direction φ shifts each landmark away from φ toward φ + 180°
// by an amount that depends on its distance, so with the right rotation the residuals (bearing
// change − rotation) on one side of the step's axis are all ≤ 0 and on the other all ≥ 0, and
// landmarks along the axis keep their bearing whatever their distance. For every step direction
// (step_deg apart) and rotation (within window_deg of the seed, every 0.5°) the matches whose
// residual has the wrong sign by more than tol_deg are counted; the rotation returned is the one
// nearest the seed's among those within a thirtieth of the matches of the fewest (the least
// correction that makes the view a step's; a mismatch or two must not carry it off), and the
// seed's own when those spread over more than max_spread_deg (in a small room with a wall a
// hand's breadth away no one rotation stands out). The histogram vote alone takes the commonest
// residual, which a poster on a near wall pulls (office-loop: 20° off half a metre from a
// node's spot, and the tracked rotation then rejected the right value for 3 s). The seed's
// votes and confidence are kept: the sign test says which rotation, not how far to trust it.
Rotation translationFreeRotation(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                                 const std::vector<Match>& matches, const Rotation& seed,
                                 double window_deg = 30.0, double tol_deg = 1.5,
                                 double step_deg = 5.0, double max_spread_deg = 8.0);

// How many of the matches imply a rotation (as relativeRotation measures it per match) within
// tol_deg of expected_deg.
int matchesAgreeingWith(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                        const std::vector<Match>& matches, double expected_deg, double tol_deg);

// relativeRotation along the walk's axis, not taken to be the body's: a person sliding along a
// wall, or turned while stepping through a door, walks at an angle to where they face, and the
// features straight ahead then move with every step (office-loop replay 102: 1° a frame too far
// left for 6 s through a door, 45° in all). The axes 15° apart are tried; along the walk the
// features ahead and behind agree on the rotation, so the axis whose two ends agree clearly
// better than the body's corrects the body axis's vote.
Rotation walkAxisRotation(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                          const std::vector<Match>& matches, double axis_cone_deg);

// How near the surfaces beside the walk are, from one step's parallax (optic-flow balance, as
// bees centre in a corridor): a landmark on a wall at distance d beside a step straight ahead,
// at bearing b now and t a step ago (the rotation taken out), gives cot(t) − cot(b) = step / d.
// Per side (bearings 20-160° either way), the median over its landmarks: the step over the
// nearest wall's distance. -1 where under kMinLandmarks on that side were matched.
struct SideFlow {
  static constexpr int kMinLandmarks = 6;
  double left = -1, right = -1;
  int left_n = 0, right_n = 0;
};
SideFlow sideFlow(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                  const std::vector<Match>& matches, double rotation_deg);

// The direction of the step between two frames (`now` a step after `then`; matches a = now,
// b = then), in now's body frame (0 ahead, counter-clockwise positive): with the rotation taken
// out, a step toward φ moves a landmark at bearing b away from φ by k·sin(b − φ), k the step over
// its distance. One k fits all (least squares: the change is C − A·sin b + B·cos b, φ =
// atan2(B, A), C what is left of the rotation), refitted without the matches far off the first fit.
// `parallax_deg` is the fitted k in degrees and `agree` the share of the moved landmarks (over
// kStepMovedDeg) on the side of φ that their change says; valid with at least 12 fitted matches, a
// parallax of at least min_parallax_deg (a step, not a pause) and agree at least 0.7. The body's
// heading and the way it walks differ wherever it turns ahead of a corner or steps aside: the mean
// step direction over an edge is its chord (graph.departure_travel).
constexpr double kStepMovedDeg = 0.3;
struct StepDirection {
  double direction_deg = 0;
  double parallax_deg = 0;
  double agree = 0;
  int matches = 0;
  bool valid = false;
};
StepDirection stepDirection(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                            const std::vector<Match>& matches, double rotation_deg,
                            double min_parallax_deg = 0.5);

// The rotation since the previous frame, which tracking integrates (many matches, little
// parallax): `now` matched against `prev` into `scratch`, voted along the walk's axis; invalid
// unless at least 8 matches agree, and invalid beyond max_abs_deg (a turn faster than a person
// turns is a wrong peak: cameras 90° apart, a room's walls alike). One definition for recording
// and guidance (and rig training's measured turn, with a 1° bin). With search_axis the walk's
// axis is found as walkAxisRotation does (bin_deg is relativeRotation's, otherwise).
Rotation frameRotation(const RigModel& rig, const FeatureSet& now, const FeatureSet& prev,
                       float ratio, double axis_cone_deg, double max_abs_deg,
                       std::vector<Match>& scratch, bool search_axis = false, double bin_deg = 2.0);

}  // namespace bodynav::core
