// Rig training on a perfect synthetic rig: four pinhole cameras at 0/90/180/-90°, landmarks on a
// circle around the person, each with its own descriptor; the person turns twice at constant speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "core/rig_training.h"

using namespace bodynav::core;

namespace {

struct Landmark {
  double bearing_deg;
  double y;
  uint8_t desc[32];
};

constexpr int kW = 640, kH = 480;
const double kYaw[4] = {0, 90, 180, -90};

// Features seen at body yaw `yaw_deg` (world bearings → each camera's pinhole column).
FeatureSet observe(const std::vector<Landmark>& lms, double yaw_deg, std::mt19937& rng) {
  FeatureSet fs(DescriptorKind::Orb, 4 * lms.size());
  const double f = (kW / 2.0) / std::tan(M_PI / 4);
  std::uniform_int_distribution<int> bit(0, 255);
  for (uint8_t c = 0; c < 4; ++c)
    for (const auto& l : lms) {
      const double rel = wrapDeg(l.bearing_deg - yaw_deg - kYaw[c]);
      if (std::fabs(rel) >= 44) continue;
      Feature ft;
      ft.x = static_cast<float>(kW / 2.0 - f * std::tan(rel * M_PI / 180));
      ft.y = static_cast<float>(l.y);
      ft.camera = c;
      ft.response = 1;
      uint8_t d[32];
      std::copy(l.desc, l.desc + 32, d);
      d[bit(rng) % 32] ^= static_cast<uint8_t>(1 << (bit(rng) % 8));  // a flipped bit of noise
      fs.push(ft, d);
    }
  return fs;
}

std::vector<Landmark> landmarks(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-180, 180), Y(40, 440);
  std::vector<Landmark> out(static_cast<size_t>(n));
  for (auto& l : out) {
    l.bearing_deg = U(rng);
    l.y = Y(rng);
    for (auto& b : l.desc) b = static_cast<uint8_t>(rng());
  }
  return out;
}

// The largest error of a learned bearing model against the 90° pinhole it should describe.
double pinholeError(const CameraBearing& cb, double yaw_deg) {
  const double f = (kW / 2.0) / std::tan(M_PI / 4);
  double worst = 0;
  for (int q = 0; q <= 32; ++q) {
    const double x = kW * q / 32.0;
    const double truth = yaw_deg - std::atan((x - kW / 2.0) / f) * 180 / M_PI;
    worst = std::max(worst, std::fabs(wrapDeg(cb.bearingDeg(x) - truth)));
  }
  return worst;
}

// Two turns in 160 frames at 10 Hz; `uneven_deg` (over 0) swings the yaw about the steady
// pace's by that much, three times over the recording (the pace ±21 % at 8°).
RigTrainer spinRecording(const std::vector<Landmark>& lms, const TrainingParams& p,
                         std::mt19937& rng, double uneven_deg = 0) {
  std::vector<CameraBearing> init(4);
  for (auto& c : init) c.width = kW, c.height = kH;
  RigTrainer trainer(init, p);
  const int frames = 160;
  for (int i = 0; i < frames; ++i) {
    const double t = i * 0.1, u = t / ((frames - 1) * 0.1);
    trainer.add(observe(lms, 720.0 * u + uneven_deg * std::sin(2 * M_PI * 3 * u), rng), t);
  }
  return trainer;
}

// Four 90° linear cameras at kYaw, and the features of landmarks on a floor plan seen from
// (ox, oy) facing yaw_deg, each in the camera nearest its bearing (match i is landmark i).
struct Point {
  double x, y;
};

RigModel linearRig() {
  RigModel rig;
  for (double th : kYaw) {
    CameraBearing c;
    c.theta_deg = th;
    c.k_deg_per_px = -90.0 / kW;
    c.cx_px = kW / 2.0;
    c.width = kW, c.height = kH;
    rig.cameras.push_back(c);
  }
  return rig;
}

FeatureSet observePlan(const RigModel& rig, const std::vector<Point>& pts, double ox, double oy,
                       double yaw_deg) {
  FeatureSet fs(DescriptorKind::Orb, pts.size());
  uint8_t d[32] = {0};
  for (size_t i = 0; i < pts.size(); ++i) {
    const double b = wrapDeg(std::atan2(pts[i].y - oy, pts[i].x - ox) * 180 / M_PI - yaw_deg);
    uint8_t c = 0;
    for (uint8_t k = 1; k < 4; ++k)
      if (std::fabs(wrapDeg(b - kYaw[k])) < std::fabs(wrapDeg(b - kYaw[c]))) c = k;
    Feature f;
    f.camera = c;
    f.x = static_cast<float>(kW / 2.0 + wrapDeg(b - kYaw[c]) / rig.cameras[c].k_deg_per_px);
    f.y = 100;
    f.response = static_cast<float>(i);  // tags the landmark
    fs.push(f, d);
  }
  return fs;
}

std::vector<Match> identityMatches(size_t n) {
  std::vector<Match> m;
  for (uint32_t i = 0; i < n; ++i) m.push_back({i, i, 0});
  return m;
}

}  // namespace

TEST(RigTraining, PerfectRigGivesH0) {
  std::mt19937 rng(5);
  const auto lms = landmarks(240, rng);
  std::vector<CameraBearing> init(4);
  for (auto& c : init) c.width = kW, c.height = kH;
  TrainingParams p;
  p.turns = 2;
  RigTrainer trainer(init, p);
  const int frames = 160;
  for (int i = 0; i < frames; ++i) {
    const double t = i * 0.1;
    trainer.add(observe(lms, 720.0 * t / ((frames - 1) * 0.1), rng), t);
  }
  auto rig = trainer.train();
  ASSERT_TRUE(rig.ok()) << rig.message();
  const double H0[4][4] = {
      {0, 90, 180, -90}, {-90, 0, 90, 180}, {180, -90, 0, 90}, {90, 180, -90, 0}};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(
          std::fabs(wrapDeg(rig->H[static_cast<size_t>(i)][static_cast<size_t>(j)] - H0[i][j])),
          0.0, 2.0)
          << "H(" << i << "," << j
          << ") = " << rig->H[static_cast<size_t>(i)][static_cast<size_t>(j)];
  EXPECT_LT(rig->antisymmetry_error_deg, 2.0);
  EXPECT_LT(rig->circular_error_deg, 2.0);
  for (int c = 0; c < 4; ++c) {
    EXPECT_NEAR(wrapDeg(rig->cameras[static_cast<size_t>(c)].theta_deg - kYaw[c]), 0.0, 1.0) << c;
    // The bearing model is the pinhole's across the image, lens terms and all.
    EXPECT_LT(pinholeError(rig->cameras[static_cast<size_t>(c)], kYaw[c]), 0.5) << c;
    EXPECT_NEAR(-rig->cameras[static_cast<size_t>(c)].slopeDegPerPx(kW / 2.0), 57.2958 / (kW / 2.0),
                0.03 * 57.2958 / (kW / 2.0))
        << c;
  }
  // Relative rotation through the learned model: the same place seen 37° later.
  const FeatureSet a = observe(lms, 10, rng), b = observe(lms, 47, rng);
  std::vector<Match> m;
  matchFeatures(b, a, 0.8f, m);
  const Rotation r = relativeRotation(rig.value(), b, a, m);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.gamma_deg, 37.0, 2.0);
  // And a half turn: features move to the opposite cameras.
  const FeatureSet c = observe(lms, 190, rng);
  matchFeatures(c, a, 0.8f, m);
  const Rotation r2 = relativeRotation(rig.value(), c, a, m);
  ASSERT_TRUE(r2.valid);
  EXPECT_NEAR(std::fabs(wrapDeg(r2.gamma_deg - 180.0)), 0.0, 2.0);
}

// Without the lens terms the same recording gives a line through the pinhole's atan: degrees
// off at the image edges, which the rotation between frames inherits (and the test above
// would catch).
TEST(RigTraining, ALinearModelMissesTheLensAndTheLensTermsFindIt) {
  std::mt19937 rng(5);
  const auto lms = landmarks(240, rng);
  TrainingParams p;
  p.lens = false;
  auto linear = spinRecording(lms, p, rng).train();
  ASSERT_TRUE(linear.ok()) << linear.message();
  p.lens = true;
  auto lens = spinRecording(lms, p, rng).train();
  ASSERT_TRUE(lens.ok()) << lens.message();
  for (size_t c = 0; c < 4; ++c) {
    EXPECT_TRUE(linear->cameras[c].linear());
    EXPECT_GT(pinholeError(linear->cameras[c], kYaw[c]), 3.0) << c;
    EXPECT_LT(pinholeError(lens->cameras[c], kYaw[c]), 0.5) << c;
    // The inverse finds the column again.
    for (double x : {3.0, 100.0, 320.0, 600.0})
      EXPECT_NEAR(lens->cameras[c].columnOf(lens->cameras[c].bearingDeg(x)), x, 0.01) << c;
  }
}

// Nobody turns at a steady pace. The source's H takes each pair of frames' rotation from the
// pace, so a pace that varies puts H degrees off, and the bearing model with it; the rotation
// measured frame to frame, and each frame weighed by its share of the turn
// (TrainingParams::measured_turn), put them back.
TEST(RigTraining, AnUnevenPaceIsMeasuredNotAssumed) {
  std::mt19937 rng(5);
  const auto lms = landmarks(240, rng);
  TrainingParams p;
  auto worst = [](const RigModel& rig, double& h, double& theta) {
    h = theta = 0;
    for (size_t i = 0; i < 4; ++i) {
      for (size_t j = 0; j < 4; ++j)
        h = std::max(h, std::fabs(wrapDeg(rig.H[i][j] - wrapDeg(kYaw[j] - kYaw[i]))));
      theta = std::max(theta, pinholeError(rig.cameras[i], kYaw[i]));
    }
  };
  p.measured_turn = false;
  auto steady = spinRecording(lms, p, rng, 8).train();
  ASSERT_TRUE(steady.ok()) << steady.message();
  p.measured_turn = true;
  auto measured = spinRecording(lms, p, rng, 8).train();
  ASSERT_TRUE(measured.ok()) << measured.message();
  double h_steady, th_steady, h_measured, th_measured;
  worst(steady.value(), h_steady, th_steady);
  worst(measured.value(), h_measured, th_measured);
  // (Each adjacent pair of H off the same way: 7.5° round the circle.)
  EXPECT_GT(steady->circular_error_deg, 5.0) << "the pace's rotations put H off";
  EXPECT_GT(th_steady, 0.4) << "... and the bearing model";
  EXPECT_LT(measured->circular_error_deg, 2.5);
  EXPECT_LT(measured->antisymmetry_error_deg, 1.0);
  EXPECT_LT(h_measured, 1.5);
  EXPECT_LT(th_measured, 0.25);
  // At a steady pace the measured rotations change nothing that matters.
  auto even = spinRecording(lms, p, rng).train();
  ASSERT_TRUE(even.ok()) << even.message();
  double h_even, th_even;
  worst(even.value(), h_even, th_even);
  EXPECT_LT(h_even, 2.0);
  EXPECT_LT(th_even, 0.5);
}

TEST(RigTraining, TooFewFramesIsAnError) {
  RigTrainer t({CameraBearing{}}, TrainingParams{});
  auto r = t.train();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find("need at least 20"), std::string::npos);
}

// Walking forward past a near wall: the wall's features shift by many degrees per step, a far
// wall's by one or two, the end walls' not at all. Voting along the walk's axis (straight ahead and
// behind) measures the body's own turn; voting with every match is pulled toward the far wall's
// parallax.
TEST(RelativeRotation, AlongTheWalkIgnoresTheParallaxBeside) {
  const RigModel rig = linearRig();
  // A corridor: a near wall 0.5 m to the left, a densely textured far wall 3 m to the right,
  // end walls 10 m ahead and behind.
  std::vector<Point> pts;
  for (int i = 0; i < 30; ++i) pts.push_back({-3.0 + 0.2 * i, 0.5});
  for (int i = 0; i < 120; ++i) pts.push_back({-6.0 + 0.1 * i, -3.0});
  for (int i = 0; i < 20; ++i)
    pts.push_back({10.0, -1.0 + 0.1 * i}), pts.push_back({-10.0, -1.0 + 0.1 * i});
  auto observe = [&](double ox, double oy, double yaw) {
    return observePlan(rig, pts, ox, oy, yaw);
  };
  const FeatureSet then = observe(0, 0, 0), now = observe(0.12, 0, 1.0);
  const std::vector<Match> m = identityMatches(pts.size());
  const Rotation along = relativeRotation(rig, now, then, m, 2.0, 35.0);
  const Rotation all = relativeRotation(rig, now, then, m, 2.0, 90.0);
  ASSERT_TRUE(along.valid);
  ASSERT_TRUE(all.valid);
  EXPECT_NEAR(along.gamma_deg, 1.0, 0.2);
  EXPECT_GT(std::fabs(all.gamma_deg - 1.0), 0.5) << "the case must be one that biases the vote";

  // The same step taken facing 45° to the left of the walk (sliding along the wall, turned in
  // a doorway): straight ahead is no longer the walk's axis. Searching for the axis finds it.
  const FeatureSet then45 = observe(0, 0, 45), now45 = observe(0.12, 0, 46.0);
  const Rotation body = relativeRotation(rig, now45, then45, m, 2.0, 35.0);
  ASSERT_TRUE(body.valid);
  EXPECT_GT(std::fabs(body.gamma_deg - 1.0), 0.5) << "the body's axis must be biased here";
  const Rotation searched = walkAxisRotation(rig, now45, then45, m, 35.0);
  ASSERT_TRUE(searched.valid);
  EXPECT_NEAR(searched.gamma_deg, 1.0, 0.3);
  // Facing along the walk, the search keeps the body's axis.
  const Rotation ahead = walkAxisRotation(rig, now, then, m, 35.0);
  ASSERT_TRUE(ahead.valid);
  EXPECT_NEAR(ahead.gamma_deg, 1.0, 0.2);
}

// A step of 0.12 m along a corridor, 0.3 m from its right wall and 1.5 m from its left, turning
// 1° as it goes: each side's measure is the step over the wall's distance.
// A side with no landmarks is not measured; standing still, nothing is near.
TEST(SideFlow, TellsHowNearTheWallsBesideTheWalkAre) {
  const RigModel rig = linearRig();
  std::vector<Point> pts;
  for (int i = 0; i <= 120; ++i) pts.push_back({-3.0 + 0.05 * i, -0.3});
  for (int i = 0; i <= 30; ++i) pts.push_back({-3.0 + 0.2 * i, 1.5});
  const std::vector<Match> m = identityMatches(pts.size());
  const FeatureSet then = observePlan(rig, pts, 0, 0, 0);
  const FeatureSet now = observePlan(rig, pts, 0.12, 0, 1.0);
  const SideFlow f = sideFlow(rig, now, then, m, 1.0);
  auto distance = [](double share) { return 0.12 / share; };
  ASSERT_GE(f.right_n, 6);
  ASSERT_GE(f.left_n, 6);
  EXPECT_NEAR(distance(f.right), 0.3, 0.02);
  EXPECT_NEAR(distance(f.left), 1.5, 0.1);
  // The turn not taken out reads as parallax: the far wall's distance is then well off.
  const SideFlow unturned = sideFlow(rig, now, then, m, 0.0);
  EXPECT_GT(std::fabs(distance(unturned.left) - 1.5), 0.3);

  std::vector<Point> right_only(pts.begin(), pts.begin() + 121);
  const SideFlow one = sideFlow(rig, observePlan(rig, right_only, 0.12, 0, 0),
                                observePlan(rig, right_only, 0, 0, 0), identityMatches(121), 0.0);
  EXPECT_EQ(one.left, -1.0);
  EXPECT_LT(one.left_n, 6);
  EXPECT_NEAR(distance(one.right), 0.3, 0.02);

  const SideFlow still = sideFlow(rig, then, then, m, 0.0);
  EXPECT_NEAR(still.right, 0.0, 0.01);
  EXPECT_NEAR(still.left, 0.0, 0.01);
}

// A room 5 × 4 m with a shelf 0.6 m beside the walk: 0.12 m steps in several directions of the
// body (sliding along a wall, turned in a doorway, stepping back), turning 2° each; whatever the
// landmarks' distances, the step direction comes back. Turning on the spot is no step; a turn
// not taken out of the bearings is not taken for one either.
TEST(StepDirection, FindsTheWayTheBodyStepped) {
  const RigModel rig = linearRig();
  std::vector<Point> pts;
  for (int i = 0; i <= 50; ++i)
    pts.push_back({-2.0 + 0.1 * i, 1.6}), pts.push_back({-2.0 + 0.1 * i, -2.4});
  for (int i = 0; i <= 40; ++i)
    pts.push_back({-2.0, -2.4 + 0.1 * i}), pts.push_back({3.0, -2.4 + 0.1 * i});
  for (int i = 0; i <= 10; ++i) pts.push_back({-0.5 + 0.1 * i, -0.6});  // the shelf
  const std::vector<Match> m = identityMatches(pts.size());
  const double yaw0 = 20, turn = 2;
  for (const double phi : {0.0, 35.0, -60.0, 90.0, 160.0}) {
    const double world = (yaw0 + turn + phi) * M_PI / 180;
    const FeatureSet then = observePlan(rig, pts, 0, 0, yaw0);
    const FeatureSet now =
        observePlan(rig, pts, 0.12 * std::cos(world), 0.12 * std::sin(world), yaw0 + turn);
    const StepDirection sd = stepDirection(rig, now, then, m, turn);
    ASSERT_TRUE(sd.valid) << "phi " << phi << ": parallax " << sd.parallax_deg << ", agree "
                          << sd.agree;
    EXPECT_NEAR(wrapDeg(sd.direction_deg - phi), 0.0, 4.0) << "phi " << phi;
    EXPECT_GE(sd.agree, 0.9) << "phi " << phi;
  }
  const FeatureSet here = observePlan(rig, pts, 0, 0, yaw0);
  const FeatureSet turned = observePlan(rig, pts, 0, 0, yaw0 + 3);
  EXPECT_FALSE(stepDirection(rig, turned, here, m, 3).valid) << "turning on the spot";
  EXPECT_LT(stepDirection(rig, turned, here, m, 0).agree, 0.7)
      << "a turn left in the bearings moves every side alike";
}

// Half a metre past a node's spot and a quarter of a metre beside it, in a corridor 2 m wide
// with a poster on the left wall just behind: its landmarks shift by 13-26°, they outnumber the
// rest, and the vote takes their commonest shift (16° off). The step's sign test finds the
// rotation under which every shift is what the step gives (within a thirtieth of the matches).
TEST(TranslationFreeRotation, UndoesTheParallaxThatBiasesTheVote) {
  const RigModel rig = linearRig();
  std::vector<Point> pts;
  for (int i = 0; i < 100; ++i) pts.push_back({-1.5 + 0.01 * i, 1.0});  // a poster behind, left
  for (int i = 0; i < 40; ++i)
    pts.push_back({-4.0 + 0.2 * i, 1.0}), pts.push_back({-4.0 + 0.2 * i, -1.0});  // the walls
  for (int i = 0; i < 6; ++i)
    pts.push_back({12.0, -0.9 + 0.3 * i}), pts.push_back({-12.0, -0.9 + 0.3 * i});  // the ends
  auto observe = [&](double ox, double oy, double yaw) {
    return observePlan(rig, pts, ox, oy, yaw);
  };
  const std::vector<Match> m = identityMatches(pts.size());
  const FeatureSet then = observe(0, 0, 0);
  for (const double yaw : {-20.0, 0.0, 25.0}) {
    const FeatureSet now = observe(0.5, 0.25, yaw);
    // γ = yaw_now − yaw_then, as relativeRotation measures it.
    const Rotation vote = relativeRotation(rig, now, then, m);
    ASSERT_TRUE(vote.valid) << yaw;
    EXPECT_GT(std::fabs(wrapDeg(vote.gamma_deg - yaw)), 5.0) << "the case must bias the vote";
    const Rotation r = translationFreeRotation(rig, now, then, m, vote);
    ASSERT_TRUE(r.valid) << yaw;
    EXPECT_NEAR(wrapDeg(r.gamma_deg - yaw), 0.0, 3.0) << yaw;
    EXPECT_EQ(r.votes, vote.votes) << "the seed's votes are kept";
    // On the spot itself every residual is 0: the rotation stays the vote's.
    const FeatureSet there = observe(0, 0, yaw);
    const Rotation at = relativeRotation(rig, there, then, m);
    ASSERT_TRUE(at.valid);
    EXPECT_NEAR(wrapDeg(translationFreeRotation(rig, there, then, m, at).gamma_deg - yaw), 0.0,
                0.3);
  }
  // An invalid seed is returned as it is.
  EXPECT_FALSE(translationFreeRotation(rig, then, then, m, Rotation{}).valid);

  // Only the walls beside the step, nothing along its axis: every rotation over a wide range
  // leaves each wall's shifts of one sign, so none stands out and the vote's is kept.
  pts.clear();
  for (int i = 0; i < 15; ++i)
    pts.push_back({-0.7 + 0.1 * i, 1.0}), pts.push_back({-0.7 + 0.1 * i, -1.0});
  const std::vector<Match> mb = identityMatches(pts.size());
  const FeatureSet then_b = observe(0, 0, 0), now_b = observe(0.3, 0, 10.0);
  const Rotation vote_b = relativeRotation(rig, now_b, then_b, mb);
  ASSERT_TRUE(vote_b.valid);
  EXPECT_EQ(translationFreeRotation(rig, now_b, then_b, mb, vote_b).gamma_deg, vote_b.gamma_deg);
  EXPECT_NE(translationFreeRotation(rig, now_b, then_b, mb, vote_b, 30.0, 1.5, 5.0, 90.0).gamma_deg,
            vote_b.gamma_deg)
      << "without the spread's limit the case must move the vote";
}

// A rig that knows fewer cameras than the features name (a rig file from another board): every
// per-match estimate leaves those matches out instead of reading past the rig's cameras.
TEST(ForEachMatchBearing, LeavesOutTheCamerasTheRigLacks) {
  const RigModel rig = linearRig();
  std::vector<Point> pts;
  for (int i = 0; i < 72; ++i)
    pts.push_back({6.0 * std::cos(i * 5.0 * M_PI / 180), 6.0 * std::sin(i * 5.0 * M_PI / 180)});
  const std::vector<Match> m = identityMatches(pts.size());
  const FeatureSet then = observePlan(rig, pts, 0, 0, 0);
  const FeatureSet now = observePlan(rig, pts, 0, 0, 7);  // turned 7° left on the spot
  RigModel fewer = rig;
  fewer.cameras.pop_back();
  int kept = 0;
  for (const auto& mm : m)
    kept += now.feature(mm.a).camera < fewer.cameras.size() &&
            then.feature(mm.b).camera < fewer.cameras.size();
  ASSERT_GT(kept, 20);
  ASSERT_LT(kept, static_cast<int>(m.size()));
  int seen = 0;
  forEachMatchBearing(fewer, now, then, m, [&](double bn, double bt) {
    ++seen;
    EXPECT_NEAR(wrapDeg(bt - bn), 7.0, 1e-3);  // (float pixel columns)
  });
  EXPECT_EQ(seen, kept);
  EXPECT_EQ(matchesAgreeingWith(fewer, now, then, m, 7.0, 0.5), kept);
  EXPECT_EQ(matchesAgreeingWith(rig, now, then, m, 7.0, 0.5), static_cast<int>(m.size()));
  const Rotation r = relativeRotation(fewer, now, then, m);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.gamma_deg, 7.0, 0.5);
  EXPECT_EQ(r.votes, kept);
  const Rotation w = walkAxisRotation(fewer, now, then, m, 35.0);
  ASSERT_TRUE(w.valid);
  EXPECT_NEAR(w.gamma_deg, 7.0, 0.5);
}

TEST(WrapDeg, IsFmodsValueBitForBit) {
  // wrapDeg's additions and subtractions near the range give what std::fmod gives, to the bit:
  // over random angles within a few turns, at and beside the range's ends, and far out.
  auto reference = [](double a) {
    a = std::fmod(a + 180.0, 360.0);
    if (a < 0) a += 360.0;
    return a - 180.0;
  };
  std::vector<double> xs = {0.0,    -0.0,   180.0,   -180.0, 540.0, -540.0, 900.0,
                            -900.0, 1e-300, -1e-300, 1e9,    -1e9,  1e300,  -1e300};
  for (double edge : {-900.0, -540.0, -180.0, 180.0, 540.0, 900.0})
    for (double d : {-1e-9, -1e-13, 0.0, 1e-13, 1e-9}) {
      xs.push_back(edge + d);
      xs.push_back(std::nextafter(edge, edge - 1));
      xs.push_back(std::nextafter(edge, edge + 1));
    }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> near(-1000, 1000), tiny(-1e-6, 1e-6);
  for (int i = 0; i < 200000; ++i)
    xs.push_back(i % 2 ? near(rng) : 180.0 * (i % 11 - 5) + tiny(rng));
  for (const double x : xs) {
    const double got = wrapDeg(x), want = reference(x);
    ASSERT_EQ(std::memcmp(&got, &want, sizeof got), 0)
        << std::hexfloat << x << ": " << got << " against " << want;
    ASSERT_GE(got, -180.0);
    ASSERT_LE(got, 180.0);
  }
  EXPECT_TRUE(std::isnan(wrapDeg(NAN)));
}
