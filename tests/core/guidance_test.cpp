#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <tuple>

#include "core/guidance.h"
#include "synthetic_views.h"

using namespace bodynav::core;
using bodynav::synthetic::flatRig;
using bodynav::synthetic::place;
using bodynav::synthetic::revisit;
using bodynav::synthetic::viewFrom;

namespace {

std::vector<double> evenly(int m) {
  std::vector<double> az;
  for (int i = 0; i < m; ++i) az.push_back(wrapDeg(360.0 * i / m));
  return az;
}

// The view after the body turned left by `deg`: each landmark's body bearing drops by `deg`,
// and it is seen by the camera whose axis is nearest (flatRig: 90° apart, 0.15°/px).
void addTurned(const FeatureSet& src, double deg, FeatureSet& out) {
  for (size_t i = 0; i < src.size(); ++i) {
    Feature f = src.feature(i);
    const double cams[4] = {0.0, 90.0, 180.0, -90.0};
    const double b = wrapDeg(cams[f.camera] - 0.15 * (f.x - 320.0) - deg);
    int best = 0;
    for (int c = 1; c < 4; ++c)
      if (std::fabs(wrapDeg(b - cams[c])) < std::fabs(wrapDeg(b - cams[best]))) best = c;
    f.camera = static_cast<uint8_t>(best);
    f.x = static_cast<float>(320.0 - wrapDeg(b - cams[best]) / 0.15);
    out.push(f, src.descriptor(i));
  }
}

// `v` seen from a step away: each landmark's bearing grows by p·sin(bearing), none ahead and
// behind, most abeam (p = 12: a step ahead, those abeam fall behind); flatRig: 0.15°/px, bearing
// falls with x. With rng, a pixel or two of jitter (a view identical to a node's has no parallax).
// turn_deg turns the step (90: p·cos(bearing), a step to one side: ahead and behind move most).
FeatureSet parallaxed(const FeatureSet& v, const RigModel& rig, double p_deg,
                      std::mt19937* rng = nullptr, double turn_deg = 0) {
  std::uniform_real_distribution<float> U(-2.0f, 2.0f);
  FeatureSet out(DescriptorKind::Orb, v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    Feature f = v.feature(i);
    const double b = (rig.cameras[f.camera].bearingDeg(f.x) + turn_deg) * M_PI / 180;
    f.x -= static_cast<float>(p_deg * std::sin(b) / 0.15);
    if (rng) f.x += U(*rng);
    out.push(f, v.descriptor(i));
  }
  return out;
}

FeatureSet seenFromAhead(const FeatureSet& v, const RigModel& rig) {
  return parallaxed(v, rig, 12);
}

// `v` with its last 40 % of landmarks near: their bearings swept by `deg` (a walk down a
// corridor: the far landmarks, most of them, do not move; the near ones sweep by).
FeatureSet nearSwept(const FeatureSet& v, const RigModel& rig, double deg) {
  const size_t near_from = v.size() * 6 / 10;
  FeatureSet near(DescriptorKind::Orb, v.size() - near_from);
  for (size_t i = near_from; i < v.size(); ++i) near.push(v.feature(i), v.descriptor(i));
  const FeatureSet swept = parallaxed(near, rig, deg);
  FeatureSet out(DescriptorKind::Orb, v.size());
  for (size_t i = 0; i < near_from; ++i) out.push(v.feature(i), v.descriptor(i));
  for (size_t i = 0; i < swept.size(); ++i) out.push(swept.feature(i), swept.descriptor(i));
  return out;
}

// One view holding both views' features (a look-alike view: some of one place, some of another).
FeatureSet joined(const FeatureSet& a, const FeatureSet& b) {
  FeatureSet f(DescriptorKind::Orb, a.size() + b.size());
  for (const FeatureSet* s : {&a, &b})
    for (size_t i = 0; i < s->size(); ++i) f.push(s->feature(i), s->orb(i));
  return f;
}

}  // namespace

// The filter's likelihood: ((1 + m²) / (ε + Ψ))^exponent, Ψ taken as 100 under min_matches.
TEST(NodeLikelihood, IsTheMatchCountSquaredOverTheMeanDistance) {
  Tuning::Filter f;
  f.epsilon = 1;
  f.likelihood_exponent = 1;
  EXPECT_DOUBLE_EQ(nodeLikelihood(10, 20, f), 101.0 / 21.0);
  EXPECT_DOUBLE_EQ(nodeLikelihood(0, std::numeric_limits<double>::infinity(), f), 1.0 / 101.0);
  EXPECT_GT(nodeLikelihood(11, 20, f), nodeLikelihood(10, 20, f)) << "more matches, more likely";
  EXPECT_LT(nodeLikelihood(10, 25, f), nodeLikelihood(10, 20, f)) << "farther matches, less";
  f.likelihood_exponent = 0.5;
  EXPECT_DOUBLE_EQ(nodeLikelihood(10, 20, f), std::sqrt(101.0 / 21.0));
}

TEST(BeltMapping, EightMotors) {
  const auto az = evenly(8);  // 0, 45, 90, ... counter-clockwise
  std::vector<float> I;
  directionToMotors(0, az, 1.0, I);
  EXPECT_FLOAT_EQ(I[0], 1.0f);
  for (size_t i = 1; i < 8; ++i) EXPECT_FLOAT_EQ(I[i], 0.0f);
  directionToMotors(22.5, az, 1.0, I);  // halfway between 0° and 45°: split evenly
  EXPECT_NEAR(I[0], 0.5f, 1e-6);
  EXPECT_NEAR(I[1], 0.5f, 1e-6);
  directionToMotors(-80, az, 0.8, I);  // near -90° (motor 6)
  EXPECT_FLOAT_EQ(I[6], 0.8f);
  directionToMotors(175, az, 1.0, I);  // near 180° (motor 4)
  EXPECT_FLOAT_EQ(I[4], 1.0f);
  directionToMotors(-160, az, 1.0, I);  // between 180° (4) and -135° (5), closer to 4
  EXPECT_GT(I[4], I[5]);
  EXPECT_GT(I[5], 0.0f);
}

TEST(BeltMapping, SixteenMotors) {
  const auto az = evenly(16);  // 22.5° apart
  std::vector<float> I;
  directionToMotors(45, az, 1.0, I);
  EXPECT_FLOAT_EQ(I[2], 1.0f);
  directionToMotors(-33.75, az, 1.0, I);  // halfway between -22.5 (15) and -45 (14)
  EXPECT_NEAR(I[15], 0.5f, 1e-6);
  EXPECT_NEAR(I[14], 0.5f, 1e-6);
  float sum = 0;
  for (float v : I) sum += v;
  EXPECT_NEAR(sum, 1.0f, 1e-6);
}

TEST(ReactiveHeading, PointsTowardWhereTheTargetViewWasTaken) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> R(3, 8), A(-M_PI, M_PI);
  std::vector<std::pair<double, double>> lm;
  for (int i = 0; i < 80; ++i) {
    const double r = R(rng), a = A(rng);
    lm.push_back({r * std::cos(a), r * std::sin(a)});
  }
  const RigModel rig = flatRig();
  const FeatureSet target = viewFrom(lm, 0, 0, 0);
  std::vector<Match> matches;
  for (uint32_t i = 0; i < lm.size(); ++i) matches.push_back({i, i, 0});
  // From several places and headings, the heading leads (roughly) to the target.
  for (const auto& [px, py, yaw] : std::vector<std::tuple<double, double, double>>{
           {-2, 1, 30}, {1.5, -1.5, -120}, {0.5, 2, 90}, {-1, -1, 180}}) {
    const FeatureSet now = viewFrom(lm, px, py, yaw);
    const Homing h = homingDirection(rig, now, target, matches, 180.0);
    ASSERT_TRUE(h.valid);
    const double want = wrapDeg(std::atan2(-py, -px) * 180 / M_PI - yaw);
    EXPECT_LT(std::fabs(wrapDeg(h.direction_deg - want)), 25.0)
        << "from (" << px << ", " << py << ") facing " << yaw << ": " << h.direction_deg
        << " instead of " << want;
    EXPECT_GT(h.consistency, 0.2);
    EXPECT_GT(h.parallax_deg, 3.0) << "a metre or more off the spot";
  }
  // On the spot, only turned: no parallax.
  const Homing here = homingDirection(rig, viewFrom(lm, 0, 0, 50), target, matches, 180.0);
  ASSERT_TRUE(here.valid);
  EXPECT_LT(here.parallax_deg, 0.5);
}

// Seen through a door 8 m off, only the landmarks on the line to the target match (the far wall
// beyond it): their parallax is under any gate, but they lie in one or two sectors and none off
// the heading's line. On the spot the landmarks lie all round, off the line too, without
// parallax; 1.8 m off, those off the line show it.
TEST(ReactiveHeading, TellsLandmarksOnTheLineToTheTargetFromThoseAllRound) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> R(3, 8), A(-M_PI, M_PI), X(-30, -15), Y(-2.5, 2.5);
  std::vector<std::pair<double, double>> lm;
  for (int i = 0; i < 80; ++i) {
    const double r = R(rng), a = A(rng);
    lm.push_back({r * std::cos(a), r * std::sin(a)});  // the room round the target
  }
  for (int i = 0; i < 30; ++i) lm.push_back({X(rng), Y(rng)});  // the far wall beyond it
  const RigModel rig = flatRig();
  const FeatureSet target = viewFrom(lm, 0, 0, 0);
  std::vector<Match> all, door;
  for (uint32_t i = 0; i < lm.size(); ++i) {
    all.push_back({i, i, 0});
    if (i >= 80) door.push_back({i, i, 0});
  }
  const Homing through = homingDirection(rig, viewFrom(lm, 8, 0, 20), target, door);
  ASSERT_TRUE(through.valid);
  EXPECT_LT(through.parallax_deg, 4.0) << "the median parallax passes the gate 8 m off";
  EXPECT_LE(through.sectors, 2);
  EXPECT_EQ(through.off_axis_landmarks, 0);
  EXPECT_LT(through.off_axis_parallax_deg, 0) << "none off the line: not measured";
  const Homing here = homingDirection(rig, viewFrom(lm, 0, 0, 50), target, all);
  EXPECT_EQ(here.sectors, 8);
  EXPECT_GT(here.off_axis_landmarks, 20);
  EXPECT_LT(here.off_axis_parallax_deg, 0.5);
  const Homing off = homingDirection(rig, viewFrom(lm, 1.5, -1, -30), target, all);
  ASSERT_TRUE(off.valid);
  EXPECT_GT(off.off_axis_landmarks, 10);
  EXPECT_GT(off.off_axis_parallax_deg, 4.0);
}

// A corridor 2 m wide: walls 1 m either side, landmarks along them out to 30 m both ways (near
// and far landmarks mixed), the target view at (0, 0) facing along it, and views to home from.
struct Corridor {
  std::vector<std::pair<double, double>> lm;
  RigModel rig = flatRig();
  FeatureSet target;
  std::vector<Match> matches;
  std::vector<std::tuple<double, double, double>> poses = {
      {-2, 0.5, 30}, {1.5, -0.6, -120}, {2.5, 0.2, 90}, {-1, -0.4, 180}, {0.6, 0.6, 0}};
  Corridor() {
    for (double x = -30; x <= 30; x += 0.75) lm.push_back({x, 1.0}), lm.push_back({x + 0.3, -1.0});
    target = viewFrom(lm, 0, 0, 0);
    for (uint32_t i = 0; i < lm.size(); ++i) matches.push_back({i, i, 0});
  }
};

TEST(ReactiveHeading, ConeLeadsTowardTheTargetWhateverTheLandmarksDistances) {
  // Near and far landmarks mix (the pairwise rule's weak case). From several places and
  // headings, under the true rotation, the cone leads within a few degrees of the target.
  const Corridor c;
  const std::vector<std::pair<double, double>>& lm = c.lm;
  const RigModel& rig = c.rig;
  const FeatureSet& target = c.target;
  const std::vector<Match>& matches = c.matches;
  for (const auto& [px, py, yaw] : c.poses) {
    const FeatureSet now = viewFrom(lm, px, py, yaw);
    const double want = wrapDeg(std::atan2(-py, -px) * 180 / M_PI - yaw);
    const Homing h = homingCone(rig, now, target, matches, 45.0, 2.0, yaw);
    ASSERT_TRUE(h.valid) << "from (" << px << ", " << py << ")";
    EXPECT_LT(std::fabs(wrapDeg(h.direction_deg - want)), 8.0)
        << "from (" << px << ", " << py << ") facing " << yaw << ": " << h.direction_deg
        << " instead of " << want;
    EXPECT_LT(h.arc_deg, 20.0) << "landmarks on both walls pin the way down";
    EXPECT_GT(h.consistency, 0.8);
    EXPECT_NEAR(h.gamma_deg, yaw, 1e-9);
    // Without a rotation given it measures the views' own, and still leads the right way.
    const Homing own = homingCone(rig, now, target, matches);
    ASSERT_TRUE(own.valid);
    EXPECT_LT(std::fabs(wrapDeg(own.direction_deg - want)), 45.0);
  }
  // A rotation given 90° off turns every sector: the heading it gives is not the way.
  const FeatureSet now = viewFrom(lm, -2, 0.5, 30);
  const Homing off = homingCone(rig, now, target, matches, 180.0, 2.0, 120);
  EXPECT_FALSE(
      off.valid &&
      std::fabs(wrapDeg(off.direction_deg - wrapDeg(std::atan2(-0.5, 2) * 180 / M_PI - 30))) < 8.0);
  // On the spot, only turned: every landmark's parallax is zero, no sector says anything.
  const Homing here = homingCone(rig, viewFrom(lm, 0, 0, 50), target, matches, 45.0, 2.0, 50);
  EXPECT_FALSE(here.valid);
  EXPECT_LT(here.parallax_deg, 0.5);
}

TEST(ReactiveHeading, JointConeFindsTheRotationItsLandmarksAgreeOn) {
  // The corridor above. Given a rotation 4° off, the plain cone's sectors turn with it and
  // its way is off; searched within 10° of it, the rotation the landmarks agree on is the true
  // one within a degree, and the way with it.
  const Corridor c;
  double plain_worst = 0, joint_worst = 0;
  for (const auto& [px, py, yaw] : c.poses) {
    const FeatureSet now = viewFrom(c.lm, px, py, yaw);
    const double want = wrapDeg(std::atan2(-py, -px) * 180 / M_PI - yaw);
    const Homing plain = homingCone(c.rig, now, c.target, c.matches, 45.0, 2.0, yaw + 4.0);
    if (plain.valid)
      plain_worst = std::max(plain_worst, std::fabs(wrapDeg(plain.direction_deg - want)));
    const Homing j = homingConeJoint(c.rig, now, c.target, c.matches, yaw + 4.0, 10.0, 0.25);
    ASSERT_TRUE(j.valid) << "from (" << px << ", " << py << ")";
    joint_worst = std::max(joint_worst, std::fabs(wrapDeg(j.direction_deg - want)));
    EXPECT_NEAR(wrapDeg(j.gamma_deg - yaw), 0.0, 1.0) << "from (" << px << ", " << py << ")";
    EXPECT_LT(std::fabs(wrapDeg(j.direction_deg - want)), 8.0)
        << "from (" << px << ", " << py << ") facing " << yaw << ": " << j.direction_deg
        << " instead of " << want;
  }
  EXPECT_GT(plain_worst, 10.0) << "the rotation 4° off misleads the plain cone";
  EXPECT_LT(joint_worst, 0.5 * plain_worst);
  // A span of 0 is the plain cone under the rotation given.
  const FeatureSet now = viewFrom(c.lm, -2, 0.5, 30);
  const Homing a = homingConeJoint(c.rig, now, c.target, c.matches, 34.0, 0.0, 0.25);
  const Homing b = homingCone(c.rig, now, c.target, c.matches, 45.0, 2.0, 34.0);
  EXPECT_EQ(a.valid, b.valid);
  EXPECT_DOUBLE_EQ(a.direction_deg, b.direction_deg);
}

TEST(ReactiveHeading, JointConeIsTheBestOfThePlainCones) {
  // homingConeJoint scores each rotation by its vote alone; it must give what taking homingCone
  // at every step and keeping the best (the nearest the given rotation among equals) gives,
  // field for field, here with a quarter of the matches pointing at random landmarks.
  const Corridor c;
  std::mt19937 rng(5);
  std::vector<Match> m = c.matches;
  for (Match& x : m)
    if (rng() % 4 == 0) x.b = static_cast<uint32_t>(rng() % c.lm.size());
  int compared = 0;
  for (const auto& [px, py, yaw] : c.poses)
    for (const double off : {-7.0, -2.5, 0.0, 3.0, 8.0}) {
      const FeatureSet now = viewFrom(c.lm, px, py, yaw);
      const double g0 = yaw + off, span = 10.0, step = 0.25;
      Homing want;
      double best = -1;
      for (int i = -40; i <= 40; ++i) {
        const double g = g0 + i * step;
        const Homing h = homingCone(c.rig, now, c.target, m, 45.0, 2.0, g);
        if (!h.valid) continue;
        const double score = h.consistency - 1e-4 * std::fabs(g - g0);
        if (score > best) best = score, want = h;
      }
      const Homing got = homingConeJoint(c.rig, now, c.target, m, g0, span, step, 45.0, 2.0);
      ASSERT_EQ(got.valid, want.valid) << "from (" << px << ", " << py << "), " << off << " off";
      if (!want.valid) continue;
      ++compared;
      EXPECT_EQ(got.gamma_deg, want.gamma_deg);
      EXPECT_EQ(got.direction_deg, want.direction_deg);
      EXPECT_EQ(got.consistency, want.consistency);
      EXPECT_EQ(got.arc_deg, want.arc_deg);
      EXPECT_EQ(got.landmarks, want.landmarks);
      EXPECT_EQ(got.parallax_deg, want.parallax_deg);
      EXPECT_EQ(got.parallax_p80_deg, want.parallax_p80_deg);
    }
  EXPECT_GE(compared, 20);
  // Too few matches for any cone: none.
  const std::vector<Match> few(m.begin(), m.begin() + 3);
  EXPECT_FALSE(
      homingConeJoint(c.rig, viewFrom(c.lm, 1, 0, 0), c.target, few, 0, 10, 0.25, 45, 2).valid);
}

// Landmarks with their own descriptors, seen from a pose (as viewFrom).
FeatureSet distinctView(const std::vector<std::pair<double, double>>& lm, double px, double py,
                        double yaw_deg) {
  FeatureSet v = viewFrom(lm, px, py, yaw_deg);
  FeatureSet f(DescriptorKind::Orb, lm.size());
  std::mt19937 rng(99);  // the same descriptors for landmark i in every view
  for (size_t i = 0; i < v.size(); ++i) {
    uint8_t d[32];
    for (auto& b : d) b = static_cast<uint8_t>(rng());
    f.push(v.feature(i), d);
  }
  return f;
}

// Two nodes 4 m apart along x among the landmarks, both made facing along +x.
PlaceGraph twoNodesAlongX(const std::vector<std::pair<double, double>>& lm, const Tuning& t) {
  PlaceGraph g(t, DescriptorKind::Orb);
  std::vector<Node> nodes(2);
  for (uint32_t i = 0; i < 2; ++i) {
    nodes[i].id = i;
    nodes[i].features = distinctView(lm, 4.0 * i, 0, 0);
    nodes[i].created_s = i;
  }
  nodes[0].edges.push_back({1, 0.0, 0.0});
  nodes[1].edges.push_back({0, 180.0, 0.0});
  g.restore(std::move(nodes));
  return g;
}

// A walker who has drifted sideways off the taught path along a corridor is steered back onto
// it: the rotation on the landmarks ahead carries the offset's parallax. The all-round rotation
// goes by whatever holds most landmarks — here the near end wall behind, whose parallax has the
// other sign — and would steer farther off.
TEST(PathFollowing, SteersBackOntoTheTaughtPath) {
  std::vector<std::pair<double, double>> lm;  // a 2.4 m corridor along x, and its two ends
  for (double x = -3; x <= 14; x += 0.8) lm.push_back({x, 1.2}), lm.push_back({x, -1.2});
  for (double y = -1.1; y <= 1.1; y += 0.2) lm.push_back({14.5, y});
  for (double y = -1.15; y <= 1.15; y += 0.05) lm.push_back({-3.5, y});  // a poster wall
  const RigModel rig = flatRig();
  auto rawDirection = [&](double gain, double offset) {
    Tuning t;
    t.guide.ahead_gain = gain;
    t.graph.max_nodes = 8;
    const PlaceGraph g = twoNodesAlongX(lm, t);
    Guide guide(g, rig, t);
    guide.start(0, 1);
    const GuideStep s = guide.step(distinctView(lm, 0.0, offset, 0), 0.1);  // beside node 0
    EXPECT_EQ(s.node, 0u);
    EXPECT_TRUE(s.gamma_valid);
    EXPECT_NEAR(s.gamma_deg, 0.0, 10.0) << "facing along the path";
    return s.raw_direction_deg;
  };
  for (const double offset : {0.5, -0.5}) {  // left (+y) or right of the path
    const double with = rawDirection(1.0, offset), without = rawDirection(0.0, offset);
    // Left of the path: turn right (negative), and the other way round.
    EXPECT_LT(with * offset, 0.0) << offset << ": " << with;
    EXPECT_GT(std::fabs(with), 1.0) << offset;
    EXPECT_GT(without * offset, 0.0) << "the all-round rotation alone steers away: " << without;
  }
  // On the path, no correction.
  EXPECT_NEAR(rawDirection(1.0, 0.0), 0.0, 1.0);
}

// A walker a hand's breadth from a corridor's right wall is turned away from it (the step's
// parallax tells the wall's distance), more than a walker further off; in the corridor's middle,
// 1.2 m from either wall, the cue is as without the rule.
TEST(PathFollowing, KeepsOffAWallBesideTheWalk) {
  std::vector<std::pair<double, double>> lm;  // a 2.4 m corridor along x, and its two ends
  for (double x = -3; x <= 14; x += 0.1) lm.push_back({x, 1.2}), lm.push_back({x, -1.2});
  for (double y = -1.1; y <= 1.1; y += 0.2) lm.push_back({14.5, y}), lm.push_back({-3.5, y});
  const RigModel rig = flatRig();
  auto rawDirection = [&](double clear_m, double offset) {
    Tuning t;
    t.guide.wall_clear_m = clear_m;
    t.graph.max_nodes = 8;
    const PlaceGraph g = twoNodesAlongX(lm, t);
    Guide guide(g, rig, t);
    guide.start(0, 1);
    guide.step(distinctView(lm, 0.0, offset, 0), 0.1);
    const GuideStep s = guide.step(distinctView(lm, 0.11, offset, 0), 0.1);  // a step on
    EXPECT_EQ(s.node, 0u);
    return s;
  };
  const GuideStep near = rawDirection(0.6, -0.95), plain = rawDirection(0, -0.95);
  EXPECT_NEAR(near.wall_right_m, 0.25, 0.08);
  EXPECT_GT(near.wall_left_m, 1.5);
  EXPECT_GT(near.wall_steer_deg, 10.0) << "left, away from the wall";
  EXPECT_NEAR(near.raw_direction_deg - plain.raw_direction_deg, near.wall_steer_deg, 0.5);
  EXPECT_EQ(plain.wall_steer_deg, 0.0);
  const GuideStep farther = rawDirection(0.6, -0.75);
  EXPECT_GT(farther.wall_steer_deg, 0.0);
  EXPECT_LT(farther.wall_steer_deg, near.wall_steer_deg);
  const GuideStep middle = rawDirection(0.6, 0.0);
  EXPECT_EQ(middle.wall_steer_deg, 0.0);
  EXPECT_NEAR(middle.raw_direction_deg, rawDirection(0, 0.0).raw_direction_deg, 1e-9);
}

// Walking through the goal's spot, 0.3 m beside it (the parallax never falls near 0 there):
// with guide.arrive_flip_s the spot's ground-fixed bearing reverses within a couple of seconds
// and the unit says "arrived" just past it; without (the other arrival rules off), it never
// does. Turning round on the spot 1.5 m before the goal reverses the bearing in the body frame
// only, and says nothing.
TEST(FlipArrival, ArrivesWalkingThroughTheGoalNotTurningBeforeIt) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> X(-6, 12), Y(-6, 6);
  std::vector<std::pair<double, double>> lm;
  while (lm.size() < 120) {
    const double x = X(rng), y = Y(rng);
    if (std::fabs(y) > 2.0) lm.push_back({x, y});
  }
  const RigModel rig = flatRig();
  Tuning t;
  t.graph.max_nodes = 8;
  t.guide.arrive_frames = 1000;  // the other arrival rules off
  t.guide.arrive_pass_factor = 0;
  t.guide.arrive_dwell_s = 0;
  t.guide.arrive_edge_share = 0;
  PlaceGraph g(t, DescriptorKind::Orb);
  std::vector<Node> nodes(3);
  for (uint32_t i = 0; i < 3; ++i) {
    nodes[i].id = i;
    nodes[i].features = distinctView(lm, 3.0 * i, 0, 0);  // along +x, 3 m apart
    nodes[i].created_s = 3.0 * i;
  }
  nodes[0].edges.push_back({1, 0.0, 0.0});
  nodes[1].edges.push_back({0, 180.0, 0.0});
  nodes[1].edges.push_back({2, 0.0, 0.0});
  nodes[2].edges.push_back({1, 180.0, 0.0});
  g.restore(std::move(nodes));
  // Walks from x = 0 along y = 0.3 at 1.1 m/s to x = 6; the x it said "arrived" at (-1: never).
  auto walk = [&](double flip_s, bool turn_first) {
    Tuning tf = t;
    tf.guide.arrive_flip_s = flip_s;
    Guide guide(g, rig, tf);
    guide.start(0, 1);
    if (turn_first)  // at x = 1.5, a whole turn to the left, 15° a frame
      for (int k = 0; k <= 24; ++k)
        if (guide.step(distinctView(lm, 1.5, 0.3, 15.0 * k), 0.1).cue.kind == CueKind::Arrived)
          return 1.5;
    for (double x = turn_first ? 1.5 : 0.0; x <= 6.0; x += 0.11) {
      const GuideStep s = guide.step(distinctView(lm, x, 0.3, 0), 0.1);
      if (s.cue.kind == CueKind::Arrived) {
        EXPECT_EQ(s.arrived_by, ArrivalRule::Flip) << arrivalRuleName(s.arrived_by);
        return x;
      }
    }
    return -1.0;
  };
  EXPECT_EQ(walk(0, false), -1.0) << "without the rule nothing says arrived";
  const double at = walk(2.5, false);
  EXPECT_GT(at, 3.0) << "past the spot";
  EXPECT_LT(at, 4.5) << "just past it";
  const double turned = walk(2.5, true);
  EXPECT_GT(turned, 3.0) << "turning round before the goal is no pass";
  EXPECT_LT(turned, 4.5);
}

class ChainGraph : public ::testing::Test {
 protected:
  void SetUp() override {
    tuning.graph.max_nodes = 64;
    tuning.features.per_camera = 50;
    // The chain's nodes are 3 s apart and its walks stay a few frames at each: the wait before
    // "arrived" apart (WaitsItsShareOfTheEdgeBeforeArriving sets it).
    tuning.guide.arrive_edge_share = 0;
    recordChain(0);
  }
  // Records the chain: the first view of each place makes a node (views of different places
  // share nothing, but for the first `shared` features of place 9, which are place 8's).
  void recordChain(size_t shared) {
    std::mt19937 rng(3);
    places.clear();
    for (int i = 0; i < 12; ++i) places.push_back(place(rng));
    if (shared > 0) {
      FeatureSet nine(DescriptorKind::Orb, places[9].size());
      for (size_t i = 0; i < places[9].size(); ++i) {
        const FeatureSet& from = i < shared ? places[8] : places[9];
        uint8_t d[32];
        std::copy(from.orb(i), from.orb(i) + 32, d);
        nine.push(from.feature(i), d);
      }
      places[9] = std::move(nine);
    }
    graph = std::make_unique<PlaceGraph>(tuning, DescriptorKind::Orb);
    for (int i = 0; i < 12; ++i) {
      for (int k = 0; k < 3; ++k)
        graph->observe(revisit(places[static_cast<size_t>(i)], rng, 0.9), i * 3.0 + k, rig);
    }
  }
  // Place 3 seen from a step ahead of where its node was made.
  FeatureSet place3FromAhead(std::mt19937& rng) const {
    return seenFromAhead(revisit(places[3], rng, 0.8), rig);
  }
  // Guides from node 0 to node 11, walking four frames at each of 0, 1, 2 and 3.
  void walkToNode3(Guide& g, std::mt19937& rng) {
    g.start(0, 11);
    for (uint32_t n : {0u, 1u, 2u, 3u})
      for (int k = 0; k < 4; ++k) g.step(revisit(places[n], rng, 0.8), 0.1);
  }
  // Guides from node 11 to node 8, walking five frames at each of 11, 10 and 9; true when it
  // said "arrived" on the way.
  bool approachGoal8(Guide& g, std::mt19937& rng) {
    g.start(11, 8);
    for (uint32_t n : {11u, 10u, 9u})
      for (int k = 0; k < 5; ++k)
        if (g.step(revisit(places[n], rng, 0.7), 0.1).cue.kind == CueKind::Arrived) return true;
    return false;
  }
  // After approachGoal8 (seeded), walks `cycles` times through the views of `cycle_nodes`,
  // counting in `on_watched` the frames estimated on `watched`: the frame (from 1) it said
  // "arrived" on, 0 if it never did, -1 if it did on the way.
  int cycleAtGoal8(unsigned seed, int cycles, const std::vector<uint32_t>& cycle_nodes,
                   uint32_t watched, int& on_watched) {
    std::mt19937 rng(seed);
    Guide g(*graph, rig, tuning);
    on_watched = 0;
    if (approachGoal8(g, rng)) return -1;
    int frame = 0;
    for (int cycle = 0; cycle < cycles; ++cycle)
      for (const uint32_t n : cycle_nodes) {
        const GuideStep st = g.step(revisit(places[n], rng, 0.7), 0.1);
        on_watched += st.node == watched;
        ++frame;
        if (st.cue.kind == CueKind::Arrived) return frame;
      }
    return 0;
  }
  // cycleAtGoal8 over 8 cycles with `key` set to off_s, the estimate meant to flicker to node 10
  // (two hops off) in each.
  int flickerAtGoal8(unsigned seed, const std::vector<uint32_t>& cycle_nodes, double& key,
                     double off_s) {
    key = off_s;
    int off = 0;
    const int arrived = cycleAtGoal8(seed, 8, cycle_nodes, 10u, off);
    EXPECT_GE(off, arrived == 0 ? 8 : 1) << "the estimate must move to node 10 in this test";
    return arrived;
  }
  // After approachGoal8 (seeded), `frames` frames of view(rng, i) with the estimate meant to stay
  // on `node`: the frame (from 1) it said "arrived" on, with the rule in `by`; 0 if it never
  // did, -1 if it did on the way. Before "arrived" the estimate must have been on `node` on all
  // but `slack` of the frames; when it never says it, on at least `min_on` of them.
  int stayAtGoal8(unsigned seed, int frames, uint32_t node,
                  const std::function<FeatureSet(std::mt19937&, int)>& view, int slack, int min_on,
                  ArrivalRule& by) {
    std::mt19937 rng(seed);
    Guide g(*graph, rig, tuning);
    by = ArrivalRule::None;
    if (approachGoal8(g, rng)) return -1;
    int on_node = 0;
    for (int i = 0; i < frames; ++i) {
      const GuideStep st = g.step(view(rng, i), 0.1);
      on_node += st.node == node;
      if (st.cue.kind == CueKind::Arrived) {
        by = st.arrived_by;
        EXPECT_GE(on_node, i + 1 - slack)
            << "the estimate must stay on node " << node << " in this test";
        return i + 1;
      }
    }
    EXPECT_GE(on_node, min_on) << "the estimate must stay on node " << node << " in this test";
    return 0;
  }
  // (ReanchorsTheTrackedRotationAfterAJump) The frames until γ settles after a wrong edge.
  // `view` (when set) makes the k-th frame's view at `to` (from 1), and `fallback_at` (when set)
  // gets the first of those frames whose γ is the node's measurement alone (0: none).
  int framesToSettleAfterAWrongEdge(
      const Tuning& t, uint32_t to, int frames,
      const std::function<FeatureSet(std::mt19937&, int)>& view = nullptr,
      int* fallback_at = nullptr) const;
  Tuning tuning;
  RigModel rig = flatRig();
  std::vector<FeatureSet> places;
  std::unique_ptr<PlaceGraph> graph;
  // Places 0-6 recorded as a chain whose walk turns left at place 3 (90°, 15° a frame) and goes
  // on: node 3's way on turns, the way in is straight.
  std::unique_ptr<PlaceGraph> turningChain(std::mt19937& rng) const {
    auto turning = std::make_unique<PlaceGraph>(tuning, DescriptorKind::Orb);
    double t = 0;
    for (int i = 0; i < 7; ++i) {
      const FeatureSet& pl = places[static_cast<size_t>(i)];
      for (int k = 0; k < 3; ++k, t += 0.1) turning->observe(revisit(pl, rng, 0.9), t, rig);
      if (i != 3) continue;
      for (int k = 1; k <= 12; ++k, t += 0.1) {  // turning, then on the way on
        FeatureSet v(DescriptorKind::Orb, pl.size());
        addTurned(revisit(pl, rng, 0.9), 15.0 * std::min(k, 6), v);
        turning->observe(v, t, rig);
      }
    }
    return turning;
  }
};

TEST_F(ChainGraph, OneNodePerPlaceWithDepartureBearings) {
  ASSERT_EQ(graph->size(), 12u);
  for (uint32_t i = 0; i + 1 < 12; ++i) {
    const Edge* fwd = graph->edge(i, i + 1);
    const Edge* back = graph->edge(i + 1, i);
    ASSERT_TRUE(fwd && back);
    EXPECT_NEAR(fwd->departure_bearing_deg, 0.0, 1.0);  // the views did not rotate
    EXPECT_NEAR(std::fabs(back->departure_bearing_deg), 180.0, 1e-9);
  }
}

// Graphs recorded from scratch: one place seen for four frames (one node), then whatever the
// test walks next.
class PlaceGraphEdges : public ::testing::Test {
 protected:
  // Starts `graph` on a place of its own (seeded), its first node made.
  void startAt(size_t per_camera, unsigned seed) {
    tuning.graph.max_nodes = 16;
    tuning.features.per_camera = per_camera;
    rng.seed(seed);
    p = place(rng);
    graph = std::make_unique<PlaceGraph>(tuning, DescriptorKind::Orb);
    for (int k = 0; k < 4; ++k) graph->observe(revisit(p, rng, 0.95), k * 0.1, rig);
    ASSERT_EQ(graph->size(), 1u);
  }
  std::pair<const Edge*, const Edge*> walkTurningBeforeTheNextNode(double lead_s,
                                                                   bool arrival_lead);
  Tuning tuning;
  std::mt19937 rng;
  FeatureSet p{DescriptorKind::Orb, 0};
  const RigModel rig = flatRig();
  std::unique_ptr<PlaceGraph> graph;
};

// A turn on the spot between two nodes: the way back from the new node is not straight behind but
// turned by the rotation between the two nodes' frames.
TEST_F(PlaceGraphEdges, WayBackAfterACornerIsTurned) {
  ASSERT_NO_FATAL_FAILURE(startAt(50, 11));
  // The body turned left by 90°: what camera c saw is now seen by the camera 90° to its right.
  FeatureSet turned = revisit(p, rng, 0.3);
  FeatureSet view(DescriptorKind::Orb, turned.size());
  for (size_t i = 0; i < turned.size(); ++i) {
    Feature f = turned.feature(i);
    f.camera = static_cast<uint8_t>((f.camera + 3) % 4);  // 0 → -90°, 90° → 0, ...
    view.push(f, turned.descriptor(i));
  }
  graph->observe(view, 0.5, rig);
  ASSERT_EQ(graph->size(), 2u) << "the turned, thinner view makes a new node";
  const Edge* fwd = graph->edge(0, 1);
  const Edge* back = graph->edge(1, 0);
  ASSERT_TRUE(fwd && back);
  ASSERT_TRUE(std::isfinite(fwd->frame_rotation_deg));
  EXPECT_NEAR(fwd->frame_rotation_deg, 90.0, 3.0);
  EXPECT_NEAR(fwd->departure_bearing_deg, 0.0, 3.0);  // walked straight on before turning
  // Back is behind where the body faced at node 0: after turning left, that is on the left now.
  EXPECT_NEAR(back->departure_bearing_deg, 90.0, 3.0);
}

// A walk from node 0 straight on for 0.3 s, then turning left on the spot 15° a frame while the
// next place comes into view, until the old place is all but gone at 105°: a new node. Returns
// the edges 0 -> 1 and 1 -> 0 (null where missing).
std::pair<const Edge*, const Edge*> PlaceGraphEdges::walkTurningBeforeTheNextNode(
    double lead_s, bool arrival_lead) {
  tuning.graph.departure_lead_s = lead_s;
  tuning.graph.arrival_lead = arrival_lead;
  startAt(100, 12);
  const FeatureSet q = place(rng);  // what comes into view
  for (int k = 1; k <= 6; ++k) {
    FeatureSet view(DescriptorKind::Orb, p.size() + q.size());
    addTurned(revisit(p, rng, 0.95), 15.0 * k, view);
    addTurned(revisit(q, rng, 0.15 * k), 15.0 * k, view);
    graph->observe(view, 0.4 + 0.1 * k, rig);
    EXPECT_EQ(graph->size(), 1u) << "frame " << k;
  }
  FeatureSet view(DescriptorKind::Orb, p.size() + q.size());
  addTurned(revisit(p, rng, 0.03), 105.0, view);
  addTurned(revisit(q, rng, 0.95), 105.0, view);
  graph->observe(view, 1.1, rig);
  EXPECT_EQ(graph->size(), 2u);
  return {graph->edge(0, 1), graph->edge(1, 0)};
}

// The frame that makes a new node has little left in common with the last node, so its own
// rotation against it is weak; the rotation between the two nodes' frames is tracked frame to
// frame instead (here the body keeps turning in that last frame: only the tracking knows).
TEST_F(PlaceGraphEdges, FrameRotationIsTrackedFrameToFrame) {
  const auto [fwd, back] = walkTurningBeforeTheNextNode(0, false);
  ASSERT_TRUE(fwd && back);
  EXPECT_NEAR(fwd->frame_rotation_deg, 105.0, 3.0);
  EXPECT_NEAR(back->frame_rotation_deg, -105.0, 3.0);
  EXPECT_NEAR(wrapDeg(back->departure_bearing_deg -
                      (fwd->departure_bearing_deg + 180.0 - fwd->frame_rotation_deg)),
              0.0, 1e-6);
}

// With graph.departure_lead_s the departure is the heading of the walk's first moments from the
// node, not its mean over the edge.
TEST_F(PlaceGraphEdges, DepartureIsTheWaysFirstHeadingWhenAsked) {
  const Edge* mean = walkTurningBeforeTheNextNode(0, false).first;
  ASSERT_TRUE(mean);
  EXPECT_GT(mean->departure_bearing_deg, 30.0) << "the mean over the edge turns with the walk";
  const Edge* lead = walkTurningBeforeTheNextNode(0.35, false).first;
  ASSERT_TRUE(lead);
  EXPECT_NEAR(lead->departure_bearing_deg, 0.0, 3.0) << "the first 0.35 s went straight on";
}

// With graph.arrival_lead too, the way back is the reverse of the heading the walk came in on
// (its last 0.35 s: 60°, 75° and 90° in node 0's frame, so 255° - 105° = 150° in node 1's), not
// of its first steps (180° - 105° = 75°): through a door and round, the way back goes back
// through the door.
TEST_F(PlaceGraphEdges, TheWayBackIsTheReverseOfTheWayInWhenAsked) {
  const auto [fwd, back] = walkTurningBeforeTheNextNode(0.35, true);
  ASSERT_TRUE(fwd && back);
  EXPECT_NEAR(fwd->departure_bearing_deg, 0.0, 3.0) << "the departure is as without arrival_lead";
  EXPECT_NEAR(back->departure_bearing_deg, 150.0, 4.0);
  const Edge* first = walkTurningBeforeTheNextNode(0.35, false).second;
  ASSERT_TRUE(first);
  EXPECT_NEAR(first->departure_bearing_deg, 75.0, 4.0)
      << "without it, the reverse of the first steps";
}

// Walking on from a node, its own view is pulled by the parallax of what is beside the walk;
// here its landmarks all seem turned by 10° while the rest of the view (a new place, three times
// as many landmarks, seen from the first frame on) keeps still, so frame to frame nothing
// turns. Corrected toward the node's own measurement all along the edge, the tracked rotation
// (and with it the edge's frame rotation) drifts toward the 10°; with
// graph.track_correct_max_s only the frames soon after the node correct it, and it stays at 0.
TEST_F(PlaceGraphEdges, TheNodesOwnPulledViewCorrectsTheTrackOnlySoonAfterItWhenAsked) {
  auto frameRotation = [&](double max_s) {
    tuning.graph.track_correct_max_s = max_s;
    startAt(100, 15);
    FeatureSet q(DescriptorKind::Orb, 600);
    for (int k = 0; k < 3; ++k) {
      const FeatureSet a = place(rng);
      for (size_t i = 0; i < a.size(); ++i) q.push(a.feature(i), a.descriptor(i));
    }
    auto frame = [&](double turn_deg, double keep_p) {
      FeatureSet view(DescriptorKind::Orb, p.size() + q.size());
      addTurned(revisit(p, rng, keep_p), turn_deg, view);
      addTurned(revisit(q, rng, 0.95), 0.0, view);
      return view;
    };
    graph->observe(frame(0.0, 0.95), 0.4, rig);
    for (int k = 0; k < 20; ++k) graph->observe(frame(10.0, 0.95), 0.5 + 0.1 * k, rig);
    EXPECT_EQ(graph->size(), 1u) << "the node's place is still in view";
    graph->observe(frame(10.0, 0.02), 2.5, rig);  // and then gone
    EXPECT_EQ(graph->size(), 2u);
    const Edge* fwd = graph->edge(0, 1);
    return fwd ? fwd->frame_rotation_deg : NAN;
  };
  EXPECT_GT(std::fabs(frameRotation(0)), 7.0) << "pulled toward the node's own 10°";
  EXPECT_NEAR(frameRotation(0.3), 0.0, 2.0) << "only the first frames corrected it";
}

// Where the recording stops is where the user stands when they ask for the way home: it becomes
// a node of its own, linked to the last one with the rotation tracked since.
TEST_F(PlaceGraphEdges, TheEndOfARecordingIsANodeOfItsOwn) {
  ASSERT_NO_FATAL_FAILURE(startAt(100, 14));
  for (int k = 1; k <= 3; ++k) {  // turning left on the spot, 10° a frame
    FeatureSet view(DescriptorKind::Orb, p.size());
    addTurned(revisit(p, rng, 0.95), 10.0 * k, view);
    graph->observe(view, 0.3 + 0.1 * k, rig);
  }
  ASSERT_EQ(graph->size(), 1u) << "still the same place";
  EXPECT_EQ(graph->finish(0.7), 1u);
  ASSERT_EQ(graph->size(), 2u);
  EXPECT_EQ(graph->last(), 1u);
  const Edge* fwd = graph->edge(0, 1);
  ASSERT_TRUE(fwd && graph->edge(1, 0));
  EXPECT_NEAR(fwd->frame_rotation_deg, 30.0, 3.0);
  EXPECT_EQ(graph->finish(0.8), kNoNode) << "nothing walked since the last node";
  // A recording that stops right after making a node adds nothing.
  tuning.graph.finish_min_frames = 3;
  PlaceGraph fresh(tuning, DescriptorKind::Orb);
  fresh.observe(revisit(p, rng, 0.95), 0, rig);
  fresh.observe(revisit(p, rng, 0.95), 0.1, rig);
  EXPECT_EQ(fresh.finish(0.2), kNoNode);
  EXPECT_EQ(fresh.size(), 1u);
}

// In an open hall the view changes slowly: without a bound, nodes fell 7-16 m apart. With
// graph.max_node_interval_s, a view that has barely changed still makes a node that often.
TEST_F(PlaceGraphEdges, ANodeAtLeastEveryIntervalWhileTheViewChangesLittle) {
  for (const double interval : {0.0, 1.0}) {
    tuning.graph.max_node_interval_s = interval;
    ASSERT_NO_FATAL_FAILURE(startAt(100, 15));
    for (int k = 4; k < 40; ++k) graph->observe(revisit(p, rng, 0.95), k * 0.1, rig);
    // 3.9 s of the same place: one node, or one at 0 s and one a second after each.
    EXPECT_EQ(graph->size(), interval > 0 ? 4u : 1u) << "interval " << interval;
    for (uint32_t i = 1; i < graph->size(); ++i)
      EXPECT_NEAR(graph->node(i).created_s - graph->node(i - 1).created_s, 1.0, 0.05);
  }
}

// In a hall a turn barely changes the view: the edge round a corner led along its chord. With
// graph.new_node_turn_deg a node is made once the body has turned that far from the last one's
// frame (and, with graph.new_node_turn_min_s, the last one is that old), and its edge's frame
// rotation is the turn.
TEST_F(PlaceGraphEdges, ANodeAtATurnWhileTheViewChangesLittle) {
  for (const auto& [turn, min_s] :
       std::vector<std::pair<double, double>>{{0, 0}, {35, 0}, {35, 1}}) {
    tuning.graph.new_node_turn_deg = turn;
    tuning.graph.new_node_turn_min_s = min_s;
    ASSERT_NO_FATAL_FAILURE(startAt(100, 16));
    for (int k = 1; k <= 6; ++k) {  // turning left, 10° a frame, the same place in view
      FeatureSet view(DescriptorKind::Orb, p.size());
      addTurned(revisit(p, rng, 0.95), 10.0 * k, view);
      graph->observe(view, 0.3 + 0.1 * k, rig);
    }
    if (turn == 0 || min_s > 0) {
      // The last frame is 0.9 s after the node: with new_node_turn_min_s 1, too soon.
      EXPECT_EQ(graph->size(), 1u)
          << "the same place: no new node (" << turn << "°, " << min_s << " s)";
      continue;
    }
    // 35° passed on the 4th frame (the turn tracked as of the frame before): a node on the 5th.
    ASSERT_EQ(graph->size(), 2u);
    const Edge* fwd = graph->edge(0, 1);
    ASSERT_TRUE(fwd && graph->edge(1, 0));
    EXPECT_NEAR(fwd->frame_rotation_deg, 50.0, 3.0);
  }
}

// A chain whose recording turned left at place 3 (the node made on its first frame, then the
// body turned 90° in 15° steps before walking on): at node 3 the way on turns from the way in.
// Seen from a step before the spot, with guide.turn_spot_deg the cue leads on toward the spot
// (straight on) instead of turning there; once a view from a step past it shows the spot
// behind, the cue takes the turn.
TEST_F(ChainGraph, LeadsToATurnNodesSpotBeforeTurning) {
  std::mt19937 rng(31);
  const auto turning_graph = turningChain(rng);
  const PlaceGraph& turning = *turning_graph;
  ASSERT_EQ(turning.size(), 7u);
  const Edge* on = turning.edge(3, 4);
  const Edge* in = turning.edge(3, 2);
  ASSERT_TRUE(on && in);
  EXPECT_GT(on->departure_bearing_deg, 45.0) << "the way on turns left";
  EXPECT_NEAR(std::fabs(in->departure_bearing_deg), 180.0, 5.0) << "the way in is straight";
  auto behind = [&] { return parallaxed(revisit(places[3], rng, 0.8), rig, -12, &rng); };
  auto past = [&] { return parallaxed(revisit(places[3], rng, 0.8), rig, 12, &rng); };
  // A guide led from node 0 to the goal 6 along nodes 0-2, the way on alone.
  auto walkedToTheTurn = [&] {
    tuning.guide.blocked_s = 0;
    tuning.guide.ahead_gain = 0;
    auto g = std::make_unique<Guide>(turning, rig, tuning);
    g->start(0, 6);
    for (uint32_t n : {0u, 1u, 2u})
      for (int k = 0; k < 4; ++k) g->step(revisit(places[n], rng, 0.8), 0.1);
    return g;
  };
  for (const double gate : {45.0, 0.0}) {
    tuning.guide.turn_spot_deg = gate;
    const auto guide = walkedToTheTurn();
    Guide& g = *guide;
    int toward = 0;
    for (int k = 0; k < 10; ++k) {
      const GuideStep s = g.step(behind(), 0.1);
      ASSERT_EQ(s.node, 3u) << "frame " << k;
      if (s.turn_spot) {
        ++toward;
        EXPECT_NEAR(s.raw_direction_deg, 0.0, 30.0) << "on toward the spot, frame " << k;
      } else {
        EXPECT_NEAR(s.raw_direction_deg, on->departure_bearing_deg, 15.0)
            << "the turn, frame " << k;
      }
    }
    if (gate > 0) {
      EXPECT_GE(toward, 8) << "led on to the spot";
    } else {
      EXPECT_EQ(toward, 0);
    }
    // A step past the spot: the turn within a few frames, and (the spot passed) no more lead.
    GuideStep s;
    for (int k = 0; k < 4; ++k) s = g.step(past(), 0.1);
    EXPECT_FALSE(s.turn_spot);
    // (Within 25°: the parallax from past the spot moves the measured rotation too.)
    EXPECT_NEAR(s.raw_direction_deg, on->departure_bearing_deg, 25.0) << "gate " << gate;
    for (int k = 0; k < 5; ++k) EXPECT_FALSE(g.step(behind(), 0.1).turn_spot) << "passed";
  }
  // The same turn seen from a step before the spot and a step to its left: the reactive heading
  // leads ahead-right, toward the spot; with guide.turn_spot_way_in the cue leads along the way
  // in (straight on) instead, and takes the turn once the spot is behind.
  auto aside = [&] {
    return parallaxed(parallaxed(revisit(places[3], rng, 0.8), rig, -12, &rng), rig, -8, nullptr,
                      90);
  };
  double heading_mean = 0, way_in_mean = 0;
  for (const bool way_in : {false, true}) {
    tuning.guide.turn_spot_deg = 45;
    tuning.guide.turn_spot_way_in = way_in;
    const auto guide = walkedToTheTurn();
    Guide& g = *guide;
    int toward = 0;
    double sum = 0;
    for (int k = 0; k < 5; ++k) {
      const GuideStep s = g.step(aside(), 0.1);
      ASSERT_EQ(s.node, 3u) << "frame " << k;
      if (s.turn_spot) ++toward, sum += s.raw_direction_deg;
    }
    ASSERT_GE(toward, 4) << "way in " << way_in;
    (way_in ? way_in_mean : heading_mean) = sum / toward;
    GuideStep s;
    for (int k = 0; k < 4; ++k) s = g.step(past(), 0.1);
    EXPECT_FALSE(s.turn_spot) << "the spot passed, way in " << way_in;
    EXPECT_NEAR(s.raw_direction_deg, on->departure_bearing_deg, 25.0) << "way in " << way_in;
  }
  EXPECT_LT(heading_mean, -15.0) << "the reactive heading: ahead-right, toward the spot";
  // (Within 15°: the parallax of the step aside moves the measured rotation too.)
  EXPECT_NEAR(way_in_mean, 0.0, 15.0) << "along the way in";
  EXPECT_GT(way_in_mean - heading_mean, 25.0);
}

// Past a turn node the estimate falls back to the node before it now and then: with
// guide.regress_hold_s the cue keeps the turn node's way on through such a flicker (and only for
// that long); without, each frame back leads straight on toward the turn node again.
TEST_F(ChainGraph, HoldsTheWayOnThroughAFallBackOfOneHop) {
  std::mt19937 rng(41);
  const auto turning_graph = turningChain(rng);
  const PlaceGraph& turning = *turning_graph;
  ASSERT_EQ(turning.size(), 7u);
  const Edge* on = turning.edge(3, 4);
  const Edge* to3 = turning.edge(2, 3);
  ASSERT_TRUE(on && to3);
  ASSERT_GT(on->departure_bearing_deg, 45.0) << "the way on turns left";
  ASSERT_NEAR(to3->departure_bearing_deg, 0.0, 5.0) << "the way to the turn node is straight";
  tuning.guide.blocked_s = 0;
  tuning.guide.ahead_gain = 0;  // the way on alone
  for (const double hold : {1.0, 0.0}) {
    tuning.guide.regress_hold_s = hold;
    Guide g(turning, rig, tuning);
    g.start(0, 6);
    for (uint32_t n : {0u, 1u, 2u, 3u})
      for (int k = 0; k < 4; ++k) g.step(revisit(places[n], rng, 0.8), 0.1);
    GuideStep s = g.step(revisit(places[3], rng, 0.8), 0.1);
    ASSERT_EQ(s.node, 3u);
    EXPECT_NEAR(s.raw_direction_deg, on->departure_bearing_deg, 15.0) << "the turn";
    // Back a step for 1.5 s (place 2's view, and some of place 3's): the estimate falls back to
    // node 2.
    auto back = [&] {
      FeatureSet v(DescriptorKind::Orb, places[2].size() + places[3].size());
      addTurned(revisit(places[2], rng, 0.9), 0, v);
      addTurned(revisit(places[3], rng, 0.3), 0, v);
      return v;
    };
    int on2 = 0, held = 0;
    for (int k = 0; k < 15; ++k) {
      s = g.step(back(), 0.1);
      if (s.node != 2u) continue;
      ++on2;
      const double t_s = 0.1 * (k + 1);
      if (hold > 0 && t_s < hold - 0.15) {
        EXPECT_TRUE(s.held_way) << "frame " << k;
        EXPECT_EQ(s.next, 4u) << "frame " << k;
        EXPECT_NEAR(s.raw_direction_deg, on->departure_bearing_deg, 15.0) << "frame " << k;
      }
      held += s.held_way;
    }
    ASSERT_GE(on2, 12) << "hold " << hold;
    if (hold == 0) {
      EXPECT_EQ(held, 0);
    }
    // Longer than the hold on node 2: its own way on, toward node 3 straight ahead.
    EXPECT_FALSE(s.held_way) << "hold " << hold;
    EXPECT_EQ(s.next, 3u);
    EXPECT_NEAR(s.raw_direction_deg, 0.0, 15.0) << "hold " << hold;
  }
}

// A person held by a wall (a step beside the taught path, the way on pointing through the wall)
// sees the same view while the belt says go: after guide.blocked_s the belt leads back to the
// node's own spot instead of on into the wall.
TEST_F(ChainGraph, LeadsBackToTheNodesSpotWhenBlocked) {
  for (const double blocked_s : {2.0, 0.0}) {
    tuning.guide.blocked_s = blocked_s;
    std::mt19937 rng(17);
    Guide g(*graph, rig, tuning);
    walkToNode3(g, rng);
    GuideStep s;
    for (int k = 0; k < 15; ++k) s = g.step(place3FromAhead(rng), 0.1);  // held there 1.5 s
    ASSERT_EQ(s.node, 3u);
    ASSERT_EQ(s.cue.kind, CueKind::Go);
    EXPECT_FALSE(s.retreat);
    EXPECT_NEAR(s.cue.direction_body_deg, 0.0, 15.0) << "on along the chain";
    bool retreated = false;
    for (int k = 0; k < 25; ++k) {  // 4 s in all
      s = g.step(place3FromAhead(rng), 0.1);
      retreated = retreated || s.retreat;
    }
    EXPECT_EQ(retreated, blocked_s > 0) << "blocked_s " << blocked_s;
    if (blocked_s > 0) {
      EXPECT_EQ(s.cue.kind, CueKind::TurnAround) << "back to the node's spot, behind";
      EXPECT_GT(std::fabs(s.cue.direction_body_deg), 150.0);
    } else {
      EXPECT_EQ(s.cue.kind, CueKind::Go);
      EXPECT_NEAR(s.cue.direction_body_deg, 0.0, 15.0);
    }
  }
}

// Held at a close wall, turning on the spot, a person sees little of the view again a look later
// (most features new each frame) though nothing moved: with guide.blocked_share_held the view is
// still all the same (its near landmarks did not move), and the belt leads back; without, the
// share matched again is under guide.blocked_share and the belt goes on saying go.
TEST_F(ChainGraph, LeadsBackWhenHeldThoughLittleOfTheViewIsSeenAgain) {
  auto sparse = [this](std::mt19937& rng) {
    FeatureSet v(DescriptorKind::Orb, 600);
    addTurned(seenFromAhead(revisit(places[3], rng, 0.5), rig), 0, v);
    addTurned(place(rng), 0, v);  // new each frame: never matched again
    addTurned(place(rng), 0, v);
    return v;
  };
  for (const bool held : {true, false}) {
    tuning.guide.blocked_share_held = held;
    std::mt19937 rng(23);
    Guide g(*graph, rig, tuning);
    walkToNode3(g, rng);
    bool retreated = false;
    double share = -1;
    for (int k = 0; k < 40; ++k) {  // 4 s held there
      const GuideStep s = g.step(sparse(rng), 0.1);
      ASSERT_EQ(s.node, 3u) << "frame " << k;
      if (s.moved_share >= 0) share = s.moved_share;
      retreated = retreated || s.retreat;
    }
    ASSERT_GE(share, 0) << "a look at the view was taken";
    EXPECT_LT(share, tuning.guide.blocked_share) << "little of the view seen again";
    EXPECT_EQ(retreated, held) << "blocked_share_held " << held;
  }
}

// Held against a wall between two nodes, the estimate moves between them: with
// guide.retreat_hold_hops the lead back to the node it began on goes on (matched on its own)
// while the estimate is on a neighbour; without, it ends as soon as the estimate leaves.
TEST_F(ChainGraph, LeadsBackToTheNodeItBeganOnWhileTheEstimateMovesNextDoor) {
  // Place 3 still seen from ahead (fewer of its landmarks), and place 4's in view.
  auto between = [this](std::mt19937& rng) {
    FeatureSet v(DescriptorKind::Orb, places[3].size() + places[4].size());
    addTurned(seenFromAhead(revisit(places[3], rng, 0.6), rig), 0, v);
    addTurned(revisit(places[4], rng, 0.9), 0, v);
    return v;
  };
  for (const int hops : {0, 1}) {
    tuning.guide.retreat_hold_hops = hops;
    std::mt19937 rng(17);
    Guide g(*graph, rig, tuning);
    walkToNode3(g, rng);
    GuideStep s;
    bool retreated = false;
    for (int k = 0; k < 25 && !retreated; ++k) {  // held there until the lead back begins
      s = g.step(place3FromAhead(rng), 0.1);
      retreated = s.retreat;
    }
    ASSERT_TRUE(retreated) << "hops " << hops;
    ASSERT_EQ(s.node, 3u);
    int on4 = 0, led_back_on4 = 0;
    for (int k = 0; k < 15; ++k) {  // 1.5 s, within retreat_s
      s = g.step(between(rng), 0.1);
      if (s.node != 4u) continue;
      ++on4;
      if (s.retreat) {
        ++led_back_on4;
        EXPECT_GT(std::fabs(s.raw_direction_deg), 120.0) << "back to node 3's spot, behind";
      }
    }
    ASSERT_GE(on4, 10) << "the estimate moved to node 4 (hops " << hops << ")";
    if (hops > 0)
      EXPECT_EQ(led_back_on4, on4) << "led back to node 3 all along";
    else
      EXPECT_EQ(led_back_on4, 0) << "the lead back ended with the estimate on node 4";
  }
}

// Held a little ahead of the node's spot, where the parallax to its view is already under
// arrive_parallax_deg (in a small room, a metre off): the lead back ends on its first frame,
// unless guide.retreat_min_s asks for that long of it first.
TEST_F(ChainGraph, LeadsBackForAtLeastRetreatMinSeconds) {
  auto nearby = [this](std::mt19937& rng) {
    return parallaxed(revisit(places[3], rng, 0.8), rig, 2.5);
  };
  for (const double min_s : {0.0, 1.0}) {
    tuning.guide.retreat_min_s = min_s;
    std::mt19937 rng(17);
    Guide g(*graph, rig, tuning);
    walkToNode3(g, rng);
    int retreat_frames = 0, measured = 0;
    for (int k = 0; k < 40; ++k) {  // held there 4 s: one look after 2 s finds the view still
      const GuideStep s = g.step(nearby(rng), 0.1);
      ASSERT_EQ(s.node, 3u);
      retreat_frames += s.retreat;
      if (s.retreat_parallax_deg >= 0) {
        ++measured;
        EXPECT_LT(s.retreat_parallax_deg, tuning.guide.arrive_parallax_deg) << "under the gate";
      }
    }
    EXPECT_GE(measured, 1) << "min " << min_s;
    if (min_s > 0) {
      EXPECT_GE(retreat_frames, 8) << "led back for a second";
      EXPECT_LE(retreat_frames, 11);
    } else {
      EXPECT_EQ(retreat_frames, 0) << "on the spot by the parallax: on again at once";
    }
  }
}

// Held a little off the node's spot, where the median parallax to its view is under
// arrive_parallax_deg but the near landmarks still disagree: with guide.retreat_end_p80_deg
// under their 80th percentile the lead back goes on (to retreat_s); over it, or off, it ends
// on its first frame as before.
TEST_F(ChainGraph, LeadsBackUntilTheNearLandmarksAgreeWhenAsked) {
  auto nearby = [this](std::mt19937& rng) {
    return parallaxed(revisit(places[3], rng, 0.8), rig, 2.5);
  };
  for (const double p80 : {0.0, 1.0, 20.0}) {
    tuning.guide.retreat_end_p80_deg = p80;
    std::mt19937 rng(17);
    Guide g(*graph, rig, tuning);
    walkToNode3(g, rng);
    int retreat_frames = 0, measured = 0;
    double p80_min = 1e9, p80_max = -1;
    for (int k = 0; k < 40; ++k) {  // held there 4 s: one look after 2 s finds the view still
      const GuideStep s = g.step(nearby(rng), 0.1);
      ASSERT_EQ(s.node, 3u);
      retreat_frames += s.retreat;
      if (s.retreat_parallax_deg >= 0) {
        ++measured;
        EXPECT_LT(s.retreat_parallax_deg, tuning.guide.arrive_parallax_deg) << "under the gate";
        p80_min = std::min(p80_min, s.retreat_parallax_p80_deg);
        p80_max = std::max(p80_max, s.retreat_parallax_p80_deg);
      }
    }
    ASSERT_GE(measured, 1) << "p80 gate " << p80;
    // The view's near landmarks: between the two gates tried.
    EXPECT_GT(p80_min, 1.0);
    EXPECT_LT(p80_max, 20.0);
    if (p80 == 1.0) {
      EXPECT_GE(retreat_frames, 15) << "led back while the near landmarks disagree";
    } else {
      EXPECT_EQ(retreat_frames, 0) << "gate " << p80 << ": on the spot, on again at once";
    }
  }
}

// Held a little ahead of the node's spot, where the parallax to its view is under
// arrive_parallax_deg: with guide.retreat_pass_deg the lead back goes on while the spot lies
// behind, and ends within a few frames once the person has walked past it (its bearing, fixed to
// the ground, swung round); off, it ends on its first frame as before.
TEST_F(ChainGraph, LeadsBackUntilTheSpotIsPassedWhenAsked) {
  auto ahead = [this](std::mt19937& rng) {
    return parallaxed(revisit(places[3], rng, 0.8), rig, 2.5, &rng);
  };
  auto past = [this](std::mt19937& rng) {  // a little behind the spot: walked back past it
    return parallaxed(revisit(places[3], rng, 0.8), rig, -4, &rng);
  };
  for (const double pass : {0.0, 90.0}) {
    tuning.guide.retreat_pass_deg = pass;
    std::mt19937 rng(17);
    Guide g(*graph, rig, tuning);
    walkToNode3(g, rng);
    int first = -1, led = 0, bearings = 0;
    double swing_max = 0;
    for (int k = 0; k < 40; ++k) {  // held there 4 s: one look after 2 s finds the view still
      const GuideStep s = g.step(ahead(rng), 0.1);
      ASSERT_EQ(s.node, 3u);
      if (s.retreat && first < 0) first = k;
      led += s.retreat;
      if (!std::isnan(s.retreat_bearing_deg)) {
        ++bearings;
        swing_max = std::max(swing_max, s.retreat_swing_deg);
      }
    }
    if (pass <= 0) {
      EXPECT_EQ(led, 0) << "on the spot by the parallax: on again at once";
      EXPECT_EQ(bearings, 0) << "no bearing taken with the rule off";
      continue;
    }
    ASSERT_GE(first, 0) << "led back";
    EXPECT_EQ(led, 40 - first) << "led back all along while the spot lay behind";
    EXPECT_LT(swing_max, 45.0) << "the spot's bearing held still";
    int still_led = 0, ended_at = -1;
    for (int k = 0; k < 10; ++k) {
      const GuideStep s = g.step(past(rng), 0.1);
      ASSERT_EQ(s.node, 3u);
      if (s.retreat) {
        ++still_led;
      } else if (ended_at < 0) {
        ended_at = k;
        EXPECT_GT(s.retreat_swing_deg, 90.0) << "ended on the swing";
      }
    }
    EXPECT_GE(ended_at, 1) << "two frames past the spot, not one";
    EXPECT_LE(ended_at, 3) << "ended soon after the spot was passed";
    EXPECT_EQ(still_led, ended_at) << "and stayed ended";
  }
}

// Held a little ahead of the node's spot, the heading to it jumps round while the view does not
// move (the same parallax, the other way): that ends the lead back on the spot's bearing,
// unless guide.retreat_pass_parallax_share asks for the view to have moved toward the node's
// first; walking on past the spot, close to it, ends it either way.
TEST_F(ChainGraph, AHeadingThatJumpsWithoutTheViewMovingDoesNotPassTheSpotWhenAsked) {
  auto view = [this](std::mt19937& rng, double p) {
    return parallaxed(revisit(places[3], rng, 0.8), rig, p, &rng);
  };
  tuning.guide.retreat_pass_deg = 90;
  for (const double share : {0.0, 0.6}) {
    tuning.guide.retreat_pass_parallax_share = share;
    std::mt19937 rng(17);
    Guide g(*graph, rig, tuning);
    walkToNode3(g, rng);
    int led = 0;
    for (int k = 0; k < 40; ++k) {  // held there 4 s: one look after 2 s finds the view still
      const GuideStep s = g.step(view(rng, 2.5), 0.1);
      ASSERT_EQ(s.node, 3u);
      led += s.retreat;
    }
    ASSERT_GE(led, 10) << "share " << share << ": led back";
    int jumped_led = 0;
    double swing_max = 0;
    for (int k = 0; k < 10; ++k) {  // the heading now says the spot lies the other way
      const GuideStep s = g.step(view(rng, -2.5), 0.1);
      ASSERT_EQ(s.node, 3u);
      jumped_led += s.retreat;
      if (!std::isnan(s.retreat_bearing_deg)) swing_max = std::max(swing_max, s.retreat_swing_deg);
    }
    EXPECT_GT(swing_max, 90.0) << "share " << share << ": the spot's bearing swung";
    if (share <= 0) {
      EXPECT_LE(jumped_led, 2) << "ended on the swing";
      continue;
    }
    EXPECT_EQ(jumped_led, 10) << "the view did not move: still led back";
    int past_led = 0;
    for (int k = 0; k < 10; ++k) {  // walked on past the spot, close to it
      const GuideStep s = g.step(view(rng, -0.8), 0.1);
      ASSERT_EQ(s.node, 3u);
      past_led += s.retreat;
    }
    EXPECT_LE(past_led, 3) << "ended soon after the spot was passed";
  }
}

// With guide.retreat_pass_held the spot's bearing ends only a lead back that began held (the
// near landmarks still too); one that began while the near landmarks swept by (a walk down a
// corridor, the far ones still) ends on the parallax as before.
TEST_F(ChainGraph, TheSpotsBearingEndsOnlyALeadBackThatBeganHeldWhenAsked) {
  // The view a little ahead of node 3's spot; with `sweep`, its last 40 % of landmarks are near
  // and their bearings sweep by 1.5° a frame.
  auto view = [this](std::mt19937& rng, bool sweep, int k) {
    const FeatureSet v = parallaxed(revisit(places[3], rng, 0.8), rig, 2.5, &rng);
    return sweep ? nearSwept(v, rig, 1.5 * (k + 1)) : v;
  };
  tuning.guide.retreat_pass_deg = 90;
  for (const bool sweep : {false, true})
    for (const bool held_only : {false, true}) {
      tuning.guide.retreat_pass_held = held_only;
      std::mt19937 rng(17);
      Guide g(*graph, rig, tuning);
      walkToNode3(g, rng);
      int bearings = 0, still_looks = 0;
      for (int k = 0; k < 40; ++k) {  // 4 s: one look after 2 s finds the view still
        const GuideStep s = g.step(view(rng, sweep, k), 0.1);
        ASSERT_EQ(s.node, 3u);
        still_looks += s.moved_deg >= 0 && s.moved_deg <= tuning.guide.blocked_parallax_deg;
        bearings += !std::isnan(s.retreat_bearing_deg);
      }
      const std::string what =
          std::string(sweep ? "swept" : "held") + (held_only ? ", held only" : ", any lead back");
      EXPECT_GE(still_looks, 1) << what << ": the median parallax says still";
      if (sweep && held_only) {
        EXPECT_EQ(bearings, 0) << what << ": the parallax ends it";
      } else {
        EXPECT_GE(bearings, 10) << what << ": the bearing ends it";
      }
    }
}

// Held on the node's spot itself (a door jamb beside the way): there is no spot to lead back to,
// so with guide.sidestep_deg the cue turns to one side for sidestep_s, and to the other side
// the next time it is held; without it the cue keeps saying straight on.
TEST_F(ChainGraph, StepsAsideWhenHeldOnTheSpotItself) {
  // 0: held there, sidestep 60°; 1: held there, sidestep off; 2: walking on along a corridor
  // (the far landmarks, most of them, do not move; the near ones sweep by), sidestep 60°
  for (const int variant : {0, 1, 2}) {
    const double sidestep = variant == 1 ? 0.0 : 60.0;
    tuning.guide.blocked_s = 2.0;
    tuning.guide.sidestep_deg = sidestep;
    std::mt19937 rng(20);
    Guide g(*graph, rig, tuning);
    walkToNode3(g, rng);
    std::vector<int> sides;  // the side of each sidestep, in order
    int frames_aside = 0, still_by_median = 0;
    for (int k = 0; k < 60; ++k) {  // 6 s at node 3's spot
      FeatureSet view = revisit(places[3], rng, 0.8);
      // (The near landmarks' bearings sweep by 1.5° a frame.)
      if (variant == 2) view = nearSwept(view, rig, 1.5 * (k + 1));
      const GuideStep s = g.step(view, 0.1);
      ASSERT_EQ(s.node, 3u);
      if (s.moved_deg >= 0 && s.moved_deg <= tuning.guide.blocked_parallax_deg) ++still_by_median;
      if (variant != 2) {
        EXPECT_FALSE(s.retreat) << "on the spot: nothing to lead back to";
      }
      if (!s.sidestep) {
        if (!s.retreat) {
          EXPECT_NEAR(s.raw_direction_deg, 0.0, 10.0) << "frame " << k;
        }
        continue;
      }
      ++frames_aside;
      EXPECT_NEAR(std::fabs(s.raw_direction_deg), sidestep, 10.0) << "frame " << k;
      const int side = s.raw_direction_deg > 0 ? 1 : -1;
      if (sides.empty() || sides.back() != side) sides.push_back(side);
    }
    if (variant == 0) {
      EXPECT_GE(frames_aside, 20) << "two sidesteps of 1.5 s";
      ASSERT_GE(sides.size(), 2u);
      EXPECT_EQ(sides[1], -sides[0]) << "the other side the second time";
    } else {
      EXPECT_EQ(frames_aside, 0) << "variant " << variant;
    }
    EXPECT_GE(still_by_median, 2) << "variant " << variant << ": the median parallax says still";
  }
}

// guide.sidestep_looks: the step aside waits for that many looks in a row (every blocked_s) that
// found the view not moving; walking a corridor, one look now and then does.
TEST_F(ChainGraph, StepsAsideOnlyAfterEnoughLooksInARow) {
  tuning.guide.blocked_s = 2.0;
  tuning.guide.sidestep_deg = 60;
  auto firstAside = [&](int looks) {
    tuning.guide.sidestep_looks = looks;
    std::mt19937 rng(23);
    Guide g(*graph, rig, tuning);
    walkToNode3(g, rng);
    for (int k = 0; k < 120; ++k)  // 12 s held at node 3's spot
      if (g.step(revisit(places[3], rng, 0.8), 0.1).sidestep) return k;
    return -1;
  };
  const int one = firstAside(1), three = firstAside(3);
  ASSERT_GE(one, 0);
  EXPECT_GE(three, one + 38) << "two more looks, 2 s apart";
  EXPECT_LE(three, one + 42);
}

// In a hall the estimate moves on to a node metres before its spot, off to one side of it, and
// the node's way on points into a wall: with guide.approach_parallax_deg the cue leads to the
// node's own spot first. A view from past the spot (the estimate lagging the walk) is not led
// back: the spot lies behind the way on.
TEST_F(ChainGraph, ApproachesTheNodesSpotFromBesideIt) {
  // Place 3 seen from a few metres to one side: the bearings of the landmarks ahead and behind
  // change most.
  auto beside = [this](std::mt19937& rng) {
    return parallaxed(revisit(places[3], rng, 0.8), rig, 12, nullptr, 90);
  };
  tuning.guide.blocked_s = 0;
  tuning.guide.ahead_gain = 0;  // the way on alone, straight along the chain
  for (const double gate : {8.0, 0.0}) {
    tuning.guide.approach_parallax_deg = gate;
    std::mt19937 rng(22);
    Guide g(*graph, rig, tuning);
    walkToNode3(g, rng);
    constexpr int kFrames = 20;
    int toward = 0;
    for (int k = 0; k < kFrames; ++k) {
      const GuideStep s = g.step(beside(rng), 0.1);
      ASSERT_EQ(s.node, 3u);
      if (s.approach) {
        ++toward;
        EXPECT_GT(std::fabs(s.raw_direction_deg), 45.0) << "to the side, frame " << k;
        EXPECT_LT(std::fabs(s.raw_direction_deg), 135.0) << "frame " << k;
      } else {
        EXPECT_NEAR(s.raw_direction_deg, 0.0, 15.0) << "the way on, frame " << k;
      }
    }
    if (gate > 0) {
      EXPECT_GE(toward, kFrames * 3 / 4) << "led to the spot";
    } else {
      EXPECT_EQ(toward, 0);
    }
    // From a step past the spot, the way to it is behind: the cue keeps to the way on.
    Guide lag(*graph, rig, tuning);
    walkToNode3(lag, rng);
    for (int k = 0; k < 20; ++k) {
      const GuideStep s = lag.step(place3FromAhead(rng), 0.1);
      ASSERT_EQ(s.node, 3u);
      EXPECT_FALSE(s.approach) << "frame " << k;
      EXPECT_NEAR(s.raw_direction_deg, 0.0, 15.0) << "frame " << k;
    }
  }
}

// Caught at an obstacle the way points through (a table in a hall), the person slides along it
// to where the way is square to it and the estimate makes no step nearer the goal: after
// guide.detour_after_s the cue turns aside, to alternate sides, each leg twice as long as the
// one before with the plain cue between them; the first step nearer the goal ends it.
TEST_F(ChainGraph, DetoursToAlternateSidesWhileNoStepIsMade) {
  for (const double after : {3.0, 0.0}) {
    tuning.guide.blocked_s = 0;
    tuning.guide.detour_after_s = after;
    tuning.guide.detour_deg = 90;
    tuning.guide.detour_s = 1;
    tuning.guide.detour_gap_s = 1;
    std::mt19937 rng(21);
    Guide g(*graph, rig, tuning);
    walkToNode3(g, rng);
    // (side, frames) of each run of frames: 0 on the way, +1 / -1 aside to the left / right.
    std::vector<std::pair<int, int>> runs;
    for (int k = 0; k < 110; ++k) {  // 11 s at node 3
      const GuideStep s = g.step(revisit(places[3], rng, 0.8), 0.1);
      ASSERT_EQ(s.node, 3u);
      ASSERT_EQ(s.cue.kind, CueKind::Go);
      int side = 0;
      if (s.detour) {
        EXPECT_NEAR(std::fabs(s.raw_direction_deg), 90.0, 12.0) << "frame " << k;
        side = s.raw_direction_deg > 0 ? 1 : -1;
      } else {
        EXPECT_NEAR(s.raw_direction_deg, 0.0, 12.0) << "frame " << k;
      }
      if (runs.empty() || runs.back().first != side) runs.emplace_back(side, 0);
      ++runs.back().second;
    }
    if (after == 0) {
      EXPECT_EQ(runs.size(), 1u) << "never aside";
      continue;
    }
    // On the way until 3 s after the walk's step on from node 0 (nodes 1-3 held under a second
    // each, a second together: 1.2 s before the first frame here), then 1 s aside, 1 s on, 2 s
    // to the other side, 1 s on, 4 s to the first side.
    ASSERT_GE(runs.size(), 6u);
    EXPECT_EQ(runs[0].first, 0);
    EXPECT_NEAR(runs[0].second, 18, 3);
    EXPECT_NE(runs[1].first, 0);
    EXPECT_NEAR(runs[1].second, 10, 1);
    EXPECT_EQ(runs[2].first, 0);
    EXPECT_NEAR(runs[2].second, 10, 1);
    EXPECT_EQ(runs[3].first, -runs[1].first) << "the other side the second time";
    EXPECT_NEAR(runs[3].second, 20, 1);
    EXPECT_EQ(runs[4].first, 0);
    EXPECT_EQ(runs[5].first, runs[1].first);
    EXPECT_GE(runs[5].second, 20) << "4 s, or until the walk's end";
    // A step nearer the goal ends it, once the estimate has held it for a second.
    GuideStep s;
    for (int k = 0; k < 12; ++k) s = g.step(revisit(places[4], rng, 0.8), 0.1);
    ASSERT_EQ(s.node, 4u);
    EXPECT_FALSE(s.detour);
    EXPECT_NEAR(s.raw_direction_deg, 0.0, 12.0);
  }
}

// Walking off the map (guide.backtrack_after_s): past node 3 the views are of a place the
// recording never saw, and the belt goes on saying go (the estimate holds, the rotation tracked
// frame to frame). After a second of it the cue leads back the way the body walked: behind; once
// the body has turned round, straight ahead; on the map again, the way on as before. Led back
// for up to 1.5 times as long as the walk off it took; without the key, never.
TEST_F(ChainGraph, LeadsBackTheWayItWalkedOffTheMap) {
  for (const double after : {1.0, 0.0}) {
    tuning.guide.blocked_s = 0;
    tuning.guide.backtrack_after_s = after;
    std::mt19937 rng(21);
    Guide g(*graph, rig, tuning);
    walkToNode3(g, rng);
    std::mt19937 other(99);
    const FeatureSet far = place(other);  // no node's
    // The view off the map: the unseen place, and a few of node 3's landmarks still in sight
    // (fewer than backtrack_matches), so that the estimate holds as it did in the hall.
    auto unseenView = [&](double turned) {
      FeatureSet v(DescriptorKind::Orb, far.size() + places[3].size());
      addTurned(revisit(far, rng, 0.9), turned, v);
      addTurned(revisit(places[3], rng, 0.02), turned, v);
      return v;
    };
    int first = -1;  // the first frame (from 0) leading back
    GuideStep s;
    for (int k = 0; k < 14; ++k) {
      s = g.step(unseenView(0), 0.1);
      if (s.backtrack && first < 0) first = k;
    }
    if (after == 0) {
      EXPECT_EQ(first, -1) << "never without the key";
      continue;
    }
    EXPECT_GE(first, 9) << "not before a second off the map";
    EXPECT_LE(first, 13);
    EXPECT_TRUE(s.backtrack);
    EXPECT_NEAR(std::fabs(s.cue.direction_body_deg), 180.0, 10.0) << "behind";
    EXPECT_EQ(s.cue.kind, CueKind::TurnAround);
    // The body turns round, 15° a frame: the way back comes round to straight ahead.
    for (int k = 1; k <= 12; ++k) s = g.step(unseenView(15.0 * k), 0.1);
    EXPECT_TRUE(s.backtrack);
    EXPECT_NEAR(s.cue.direction_body_deg, 0.0, 15.0) << "the way back, now ahead";
    // Back on the map (node 3's view, turned round as the body is): the way on again.
    for (int k = 0; k < 3; ++k) {
      FeatureSet v(DescriptorKind::Orb, places[3].size());
      addTurned(revisit(places[3], rng, 0.8), 180.0, v);
      s = g.step(v, 0.1);
    }
    EXPECT_FALSE(s.backtrack) << "on the map again";
    // Off it once more, and held there: led back for at most 1.5 times the second walked off.
    int led = 0;
    for (int k = 0; k < 60; ++k) led += g.step(unseenView(180.0), 0.1).backtrack ? 1 : 0;
    EXPECT_GT(led, 0);
    EXPECT_LE(led, 20) << "1.5 x the second or so walked off, and a frame";
  }
}

// A pause in the cue (the rotation unknown, then lost: the person is told to stand still) starts
// the blocked check afresh: standing still through it is not being blocked, until the person
// stands for blocked_s with the belt saying go again.
TEST_F(ChainGraph, BlockedCheckStartsAfreshAfterAPause) {
  tuning.guide.blocked_s = 2.0;
  std::mt19937 rng(18);
  Guide g(*graph, rig, tuning);
  walkToNode3(g, rng);
  for (int k = 0; k < 15; ++k) ASSERT_FALSE(g.step(place3FromAhead(rng), 0.1).retreat);
  const FeatureSet nothing(DescriptorKind::Orb, 0);  // the cameras see nothing for a second
  for (int k = 0; k < 10; ++k) ASSERT_NE(g.step(nothing, 0.1).cue.kind, CueKind::Arrived);
  for (int k = 0; k < 15; ++k)
    ASSERT_FALSE(g.step(place3FromAhead(rng), 0.1).retreat) << "frame " << k << " after the pause";
  bool retreated = false;
  for (int k = 0; k < 10; ++k) retreated = g.step(place3FromAhead(rng), 0.1).retreat || retreated;
  EXPECT_TRUE(retreated) << "still held there 2 s after the pause";
}

TEST_F(ChainGraph, PlannerFindsShortestPaths) {
  const auto p = graph->path(9, 2);
  ASSERT_EQ(p.size(), 8u);
  EXPECT_EQ(p.front(), 9u);
  EXPECT_EQ(p.back(), 2u);
  for (size_t i = 1; i < p.size(); ++i) EXPECT_EQ(p[i], p[i - 1] - 1);
  EXPECT_EQ(graph->path(4, 4).size(), 1u);
  EXPECT_TRUE(graph->path(0, 99).empty());
  // Into a vector the caller keeps (the per-frame path): the same path, the vector cleared first
  // and not grown again once it held the longest.
  std::vector<uint32_t> into{7, 7, 7};
  graph->path(9, 2, into);
  EXPECT_EQ(into, p);
  const uint32_t* kept = into.data();
  graph->path(4, 6, into);
  EXPECT_EQ(into, (std::vector<uint32_t>{4, 5, 6}));
  EXPECT_EQ(into.data(), kept) << "no new buffer for a shorter path";
  graph->path(0, 99, into);
  EXPECT_TRUE(into.empty());
  std::vector<std::pair<uint32_t, int>> near;
  graph->neighbours(0, 10, near);
  const auto at5 =
      std::find_if(near.begin(), near.end(), [](const auto& p) { return p.first == 5; });
  ASSERT_NE(at5, near.end());
  EXPECT_EQ(at5->second, 5);
  graph->neighbours(0, 3, near);  // node 5 lies beyond the limit
  EXPECT_EQ(near.size(), 4u);
  EXPECT_TRUE(std::none_of(near.begin(), near.end(), [](const auto& p) { return p.first == 5; }));
}

TEST_F(ChainGraph, FilterConvergesAndFollowsTheWalk) {
  std::mt19937 rng(11);
  NodeFilter f(*graph, tuning);
  f.reset(0);
  // Walk the chain forward: the estimate follows node by node.
  for (uint32_t i = 0; i < 12; ++i) {
    FilterEstimate e;
    for (int k = 0; k < 2; ++k) e = f.update(revisit(places[i], rng, 0.6));
    EXPECT_EQ(e.node, i);
    EXPECT_GT(e.confidence, 0.8);
  }
  // Kidnapped: no idea where we are, the whole graph is searched.
  f.resetUniform();
  const FilterEstimate e = f.update(revisit(places[7], rng, 0.6));
  EXPECT_TRUE(e.relocalized);
  EXPECT_EQ(e.node, 7u);
}

// Between two nodes on the way to the goal (node 0), the view shares as much with node 5 as
// with node 4. With filter.advance_bias, on frames the person is expected to walk on, the
// belief moves toward the goal's side sooner; while not advancing, the bias changes nothing; a
// clear view of node 5 holds the estimate there whatever the bias.
TEST_F(ChainGraph, TheBeliefLeansTowardTheGoalWhileThePersonWalksOn) {
  struct Variant {
    double bias;
    bool advancing;
  };
  std::vector<double> on4;
  std::vector<uint32_t> est;
  for (const Variant v : {Variant{0, true}, Variant{1, false}, Variant{1, true}}) {
    Tuning t = tuning;
    t.filter.advance_bias = v.bias;
    std::mt19937 rng(21);
    NodeFilter f(*graph, t);
    f.reset(5);
    f.setGoal(0);
    f.setAdvancing(v.advancing);
    FilterEstimate e;
    for (int k = 0; k < 3; ++k) {
      e = f.update(revisit(places[5], rng, 0.6));
      ASSERT_EQ(e.node, 5u) << v.bias << " " << v.advancing << ": a clear view of node 5";
    }
    for (int k = 0; k < 2; ++k) {
      const FeatureSet a = revisit(places[5], rng, 0.35), b = revisit(places[4], rng, 0.35);
      FeatureSet mixed(DescriptorKind::Orb, a.size() + b.size());
      for (const FeatureSet* src : {&a, &b})
        for (size_t i = 0; i < src->size(); ++i) mixed.push(src->feature(i), src->descriptor(i));
      e = f.update(mixed);
    }
    on4.push_back(f.belief()[4]);
    est.push_back(e.node);
  }
  EXPECT_DOUBLE_EQ(on4[1], on4[0]) << "not advancing: no bias";
  EXPECT_GT(on4[2], on4[0] + 0.1) << "advancing: the belief leans toward node 4";
  EXPECT_EQ(est[2], 4u);
}

// The person is at node 5, turned 30° from its frame, and sees a little of it; most of the view
// is the look of node 4 (the same texture elsewhere) with none of its layout: each of those
// matches implies another rotation. Counting every match the estimate moves to node 4; with
// filter.verify_bin_deg only the matches that agree on one rotation count, and it stays on 5.
TEST_F(ChainGraph, MatchesThatDisagreeOnTheRotationDoNotCount) {
  for (const double bin : {0.0, 5.0}) {
    Tuning t = tuning;
    t.filter.verify_bin_deg = bin;
    std::mt19937 rng(8);
    NodeFilter f(*graph, t);
    f.setRig(&rig);
    f.reset(5);
    FilterEstimate e;
    for (int k = 0; k < 5; ++k) {
      FeatureSet view(DescriptorKind::Orb, 400);
      addTurned(revisit(places[5], rng, 0.35), 30, view);
      const FeatureSet look = revisit(places[4], rng, 0.8);
      for (size_t i = 0; i < look.size(); ++i) {
        Feature ft = look.feature(i);
        ft.camera = static_cast<uint8_t>(rng() % 4);
        ft.x = static_cast<float>(rng() % 640);
        view.push(ft, look.descriptor(i));
      }
      e = f.update(view);
    }
    const NodeFilter::Score *s4 = nullptr, *s5 = nullptr;
    for (const auto& s : f.lastScores()) {
      if (s.node == 4) s4 = &s;
      if (s.node == 5) s5 = &s;
    }
    ASSERT_TRUE(s4 && s5) << bin;
    EXPECT_GT(s4->matches, s5->matches) << bin << ": more matches to the look-alike";
    if (bin == 0) {
      EXPECT_EQ(s4->agreeing, -1);
      EXPECT_EQ(e.node, 4u) << "every match counts";
    } else {
      EXPECT_LT(s4->agreeing, s4->matches / 4) << "the look-alike's matches scatter";
      EXPECT_GT(s5->agreeing, s5->matches * 3 / 4) << "the place's own agree";
      EXPECT_EQ(e.node, 5u) << "only the agreeing matches count";
    }
  }
}

// Node 2 holds twice node 1's look, but turned by 90° (a room's walls alike: the view matches it
// coherently, under a rotation 90° off); every frame rotation along 0-1-2 is 0. The person is at
// node 1 facing as it did. Counting every match, or without a tracked rotation, the estimate
// moves to node 2; with filter.verify_track_deg and the tracked rotation (0 against node 1),
// only node 1's matches agree with the rotation predicted for them, and it stays on node 1.
TEST(NodeFilterTrackCheck, MatchesUnderAWrongRotationDoNotCount) {
  Tuning t;
  t.graph.max_nodes = 8;
  t.features.per_camera = 50;
  std::mt19937 rng(31);
  const FeatureSet other = place(rng), look = place(rng);
  std::vector<Node> nodes(3);
  nodes[0].features = other;
  nodes[1].features = FeatureSet(DescriptorKind::Orb, look.size());
  nodes[2].features = FeatureSet(DescriptorKind::Orb, look.size());
  for (size_t i = 0; i < look.size(); ++i) {
    if (i < look.size() / 2) nodes[1].features.push(look.feature(i), look.descriptor(i));
    Feature f = look.feature(i);
    f.camera = static_cast<uint8_t>((f.camera + 1) % 4);
    nodes[2].features.push(f, look.descriptor(i));
  }
  for (uint32_t i = 0; i < 3; ++i) {
    nodes[i].id = i;
    nodes[i].created_s = i;
    if (i > 0) nodes[i].edges.push_back({i - 1, 180.0, 0.0});
    if (i < 2) nodes[i].edges.push_back({i + 1, 0.0, 0.0});
  }
  PlaceGraph g(t, DescriptorKind::Orb);
  g.restore(nodes);
  const RigModel rig = flatRig();
  struct Variant {
    double tol;
    bool predicted;
    uint32_t expect;
  };
  for (const Variant v : {Variant{0, true, 2}, Variant{20, false, 2}, Variant{20, true, 1}}) {
    Tuning tv = t;
    tv.filter.verify_track_deg = v.tol;
    NodeFilter f(g, tv);
    f.setRig(&rig);
    f.reset(1);
    FilterEstimate e;
    for (int k = 0; k < 3; ++k) {
      f.setPredictedRotation(v.predicted ? 1 : kNoNode, 0.0);
      e = f.update(revisit(look, rng, 0.8));
    }
    EXPECT_EQ(e.node, v.expect) << v.tol << " " << v.predicted;
    for (const auto& s : f.lastScores()) {
      const bool checked = v.tol > 0 && v.predicted;
      if (!checked) {
        EXPECT_EQ(s.agreeing, -1) << "not checked";
      } else if (s.node == 2) {
        EXPECT_LT(s.agreeing, 5) << "90° off";
      } else if (s.node == 1) {
        EXPECT_GT(s.agreeing, s.matches * 9 / 10);
      }
    }
  }
  // With the rotation between nodes 1 and 2 unknown, node 2 is checked about its own peak.
  nodes[1].edges[1].frame_rotation_deg = std::numeric_limits<double>::quiet_NaN();
  nodes[2].edges[0].frame_rotation_deg = std::numeric_limits<double>::quiet_NaN();
  g.restore(nodes);
  Tuning tv = t;
  tv.filter.verify_track_deg = 20;
  NodeFilter f(g, tv);
  f.setRig(&rig);
  f.reset(1);
  f.setPredictedRotation(1, 0.0);
  f.update(revisit(look, rng, 0.8));
  bool seen = false;
  for (const auto& s : f.lastScores())
    if (s.node == 2) {
      seen = true;
      EXPECT_GT(s.agreeing, s.matches * 9 / 10) << "coherent about its own peak";
    }
  EXPECT_TRUE(seen);
}

// The person is at node 9 while the filter is sure of node 1 (a walk off the map's way, beyond
// the 4-hop window): views of place 9 match nothing near node 1. With filter.widen_matches, a
// weak view makes the next frames look at the vocabulary's hits too, and the estimate moves to
// node 9; without, it stays near node 1. A good view of node 1 looks at its window alone.
TEST_F(ChainGraph, AWeakViewLooksBeyondTheLocalWindow) {
  Vocabulary v(DescriptorKind::Orb, VocabularyOptions{});
  for (uint32_t i = 0; i < graph->size(); ++i) v.addNode(i, graph->node(i).features);
  for (const bool widen : {false, true}) {
    Tuning t = tuning;
    t.filter.widen_matches = widen ? 20 : 0;
    std::mt19937 rng(12);
    NodeFilter f(*graph, t);
    f.setVocabulary(&v);
    f.reset(1);
    FilterEstimate e;
    for (int k = 0; k < 3; ++k) e = f.update(revisit(places[1], rng, 0.6));
    ASSERT_EQ(e.node, 1u) << widen;
    for (const auto& s : f.lastScores()) EXPECT_LE(s.node, 5u) << widen << ": a good view";
    for (int k = 0; k < 3; ++k) e = f.update(revisit(places[9], rng, 0.6));
    if (widen)
      EXPECT_EQ(e.node, 9u);
    else
      EXPECT_LE(e.node, 5u) << "without: within the window of node 1";
  }
}

// The person is at node 9 while the filter is sure of node 1 (beyond its 4-hop window), and the
// view still shares a fair number of matches with node 1 (a look-alike hall): not a weak view,
// so widen_matches does not look wider, and the belief, relative to node 1's window, stays
// sure. With filter.global_check_frames the vocabulary's hits are compared every few frames;
// node 9 outmatches the window by far and the estimate moves there. Without, or when the hit
// does not outmatch the window by global_ratio, it stays near node 1; a good view of node 1
// lets no candidate in.
TEST_F(ChainGraph, AStrongViewOfSomewhereElseOutsideTheWindowMovesTheEstimate) {
  Vocabulary v(DescriptorKind::Orb, VocabularyOptions{});
  for (uint32_t i = 0; i < graph->size(); ++i) v.addNode(i, graph->node(i).features);
  auto mixed = [&](std::mt19937& rng) {  // most of place 9, some of place 1
    const FeatureSet a = revisit(places[9], rng, 0.7);
    return joined(a, revisit(places[1], rng, 0.3));
  };
  struct Case {
    int every;
    double ratio;
    bool moves;
  };
  for (const Case c : {Case{0, 1.5, false}, Case{3, 1.5, true}, Case{3, 10.0, false}}) {
    Tuning t = tuning;
    t.filter.widen_matches = 20;  // (a view this good of node 1 is not a weak one)
    t.filter.global_check_frames = c.every;
    t.filter.global_ratio = c.ratio;
    t.filter.global_min_matches = 60;
    std::mt19937 rng(12);
    NodeFilter f(*graph, t);
    f.setVocabulary(&v);
    f.reset(1);
    FilterEstimate e;
    for (int k = 0; k < 6; ++k) {
      e = f.update(revisit(places[1], rng, 0.8));
      EXPECT_LE(e.node, 2u) << c.every << ": a good view of node 1";
      EXPECT_FALSE(e.relocalized);
      for (size_t i = 6; i < graph->size(); ++i) EXPECT_EQ(f.belief()[i], 0.0) << i;
    }
    bool relocalized = false;
    for (int k = 0; k < 6; ++k) {
      e = f.update(mixed(rng));
      relocalized |= e.relocalized;
    }
    if (c.moves) {
      EXPECT_EQ(e.node, 9u) << c.every;
      EXPECT_TRUE(relocalized);
    } else {
      EXPECT_LE(e.node, 5u) << c.every << "/" << c.ratio << ": within the window of node 1";
      EXPECT_FALSE(relocalized);
    }
  }
}

// As above, with the view of place 9 turned by 90° (each landmark a camera over: a look-alike
// room's walls match coherently, under a rotation far from the tracked one). The tracked rotation
// is 0 against node 1 and every frame rotation along the chain about 0, so it predicts about 0
// for node 9 too. With filter.global_verify_deg only the candidate's matches near that count:
// turned, node 9 stays out; seen as recorded, it comes in as without the check. The tolerance
// grows with the hops carried over (filter.global_verify_hop_deg): 8 hops at 10° lets 90° in.
TEST_F(ChainGraph, AGlobalCandidateUnderAWrongRotationStaysOut) {
  // (The chain's places share nothing, so its recording knew no frame rotation: 0 here.)
  std::vector<Node> nodes;
  for (uint32_t i = 0; i < graph->size(); ++i) {
    nodes.push_back(graph->node(i));
    for (Edge& e : nodes.back().edges) e.frame_rotation_deg = 0;
  }
  PlaceGraph chain(tuning, DescriptorKind::Orb);
  chain.restore(nodes);
  Vocabulary v(DescriptorKind::Orb, VocabularyOptions{});
  for (uint32_t i = 0; i < chain.size(); ++i) v.addNode(i, chain.node(i).features);
  auto turned = [](const FeatureSet& a) {
    FeatureSet b(a.kind(), a.size());
    addTurned(a, 90.0, b);
    return b;
  };
  struct Case {
    double verify, per_hop;
    bool turn, moves;
  };
  for (const Case c : {Case{0, 0, true, true}, Case{20, 0, true, false}, Case{20, 0, false, true},
                       Case{20, 3, true, false}, Case{20, 10, true, true}}) {
    Tuning t = tuning;
    t.filter.global_check_frames = 3;
    t.filter.global_min_matches = 60;
    t.filter.global_verify_deg = c.verify;
    t.filter.global_verify_hop_deg = c.per_hop;
    std::mt19937 rng(12);
    NodeFilter f(chain, t);
    f.setVocabulary(&v);
    f.setRig(&rig);
    f.reset(1);
    for (int k = 0; k < 6; ++k) {
      f.setPredictedRotation(1, 0.0);
      f.update(revisit(places[1], rng, 0.8));
    }
    FilterEstimate e;
    bool relocalized = false;
    int checked = 0;  // frames node 9 was weighed as a candidate with the check
    for (int k = 0; k < 6; ++k) {
      const FeatureSet a = revisit(places[9], rng, 0.7);
      f.setPredictedRotation(1, 0.0);
      e = f.update(joined(c.turn ? turned(a) : a, revisit(places[1], rng, 0.3)));
      relocalized |= e.relocalized;
      for (const auto& s : f.lastScores()) {
        if (s.node != 9) continue;
        if (c.verify <= 0) {
          EXPECT_EQ(s.agreeing, -1) << "not checked";
        } else if (s.agreeing >= 0) {
          ++checked;
          if (c.turn && !c.moves) {
            EXPECT_LT(s.agreeing, 5) << "90° off the prediction";
          } else {
            EXPECT_GT(s.agreeing, s.matches * 9 / 10) << "as predicted, or within 20° + 8 x 10°";
          }
        }
      }
    }
    if (c.verify > 0) {
      EXPECT_GE(checked, 1) << "node 9 was checked as a candidate";
    }
    if (c.moves) {
      EXPECT_EQ(e.node, 9u) << c.verify << "+" << c.per_hop << " " << c.turn;
      EXPECT_TRUE(relocalized);
    } else {
      EXPECT_LE(e.node, 5u) << c.verify << "+" << c.per_hop << " " << c.turn
                            << ": within the window of node 1";
      EXPECT_FALSE(relocalized);
    }
  }
}

// A global check that lets no candidate in leaves the update exactly as with the check off,
// while the window moves along the walk (a candidate that was in the window a frame before
// brings none of its belief back into the prediction).
TEST_F(ChainGraph, AGlobalCheckThatLetsNothingInChangesNothing) {
  Vocabulary v(DescriptorKind::Orb, VocabularyOptions{});
  for (uint32_t i = 0; i < graph->size(); ++i) v.addNode(i, graph->node(i).features);
  std::vector<std::vector<double>> beliefs[2];
  for (const int every : {0, 1}) {
    Tuning t = tuning;
    t.filter.global_check_frames = every;
    t.filter.global_ratio = 10;  // (nothing outmatches the window ten times)
    std::mt19937 rng(14);
    NodeFilter f(*graph, t);
    f.setVocabulary(&v);
    f.reset(0);
    for (uint32_t n = 0; n < 12; ++n)
      for (int k = 0; k < 2; ++k) {
        // Place n, and a little of the place the window has just left behind (a vocabulary
        // hit beyond the window that held belief a frame before).
        const FeatureSet a = revisit(places[n], rng, 0.6);
        f.update(joined(a, revisit(places[n < 5 ? n : n - 5], rng, 0.15)));
        beliefs[every].push_back(f.belief());
      }
  }
  ASSERT_EQ(beliefs[0].size(), beliefs[1].size());
  for (size_t k = 0; k < beliefs[0].size(); ++k)
    for (size_t i = 0; i < beliefs[0][k].size(); ++i)
      ASSERT_EQ(beliefs[0][k][i], beliefs[1][k][i]) << "frame " << k << ", node " << i;
}

TEST_F(ChainGraph, GuideSaysTurnAroundThenArrives) {
  std::mt19937 rng(13);
  Guide g(*graph, rig, tuning);
  g.start(11, 8);  // homing-like: back down the chain
  GuideStep s = g.step(revisit(places[11], rng, 0.7), 0.1);
  EXPECT_EQ(s.next, 10u);
  EXPECT_EQ(s.cue.kind, CueKind::TurnAround);  // departure 180° with γ ≈ 0
  EXPECT_NEAR(std::fabs(s.cue.direction_body_deg), 180.0, 2.0);
  bool arrived = false;
  for (uint32_t n : {10u, 9u, 8u})
    for (int k = 0; k < 5 && !arrived; ++k)
      arrived = g.step(revisit(places[n], rng, 0.7), 0.1).cue.kind == CueKind::Arrived;
  EXPECT_TRUE(arrived);
}

// The belt shows a direction fixed on the ground: when the body turns, the cue turns the other
// way at once (the rotation frame to frame), not a smoothing time later.
TEST_F(ChainGraph, TheCueHoldsItsDirectionWhileTheBodyTurns) {
  std::mt19937 rng(15);
  Guide g(*graph, rig, tuning);
  g.start(0, 11);
  GuideStep s;
  for (int k = 0; k < 10; ++k) s = g.step(revisit(places[0], rng, 0.9), 0.1);
  ASSERT_EQ(s.cue.kind, CueKind::Go);
  EXPECT_NEAR(s.cue.direction_body_deg, 0.0, 3.0) << "straight on, along the recording";
  for (const double turned : {30.0, 60.0}) {  // the body turns left, 30° a frame
    FeatureSet view(DescriptorKind::Orb, places[0].size());
    addTurned(revisit(places[0], rng, 0.9), turned, view);
    s = g.step(view, 0.1);
    ASSERT_EQ(s.cue.kind, CueKind::Go);
    EXPECT_NEAR(s.cue.direction_body_deg, -turned, 4.0) << "the way on is now to the right";
  }
}

// A person who walks on past the goal at full pace holds it for a moment only: the unit says
// "arrived" as the view of the goal's spot passes by (the parallax falls to its least and rises
// again), not only after five frames standing on it. One low frame among high ones is noise.
TEST_F(ChainGraph, ArrivesWhenWalkingPastTheGoal) {
  // The goal's view from a step to the side, with jitter.
  auto offset = [this](double p, std::mt19937& rng) {
    return parallaxed(revisit(places[8], rng, 0.7), rig, -p, &rng);
  };
  auto walk = [&](const std::vector<double>& parallaxes) {
    std::mt19937 rng(16);
    Guide g(*graph, rig, tuning);
    if (approachGoal8(g, rng)) return true;
    double least = 1e9;
    for (const double p : parallaxes) {
      const GuideStep st = g.step(offset(p, rng), 0.1);
      EXPECT_EQ(st.node, 8u);
      if (st.goal_parallax_deg >= 0) least = std::min(least, st.goal_parallax_deg);
      if (st.cue.kind == CueKind::Arrived) {
        EXPECT_EQ(st.arrived_by, ArrivalRule::Pass) << arrivalRuleName(st.arrived_by);
        return true;
      }
    }
    EXPECT_LT(least, 1e9) << "the goal's parallax was measured";
    return false;
  };
  const std::vector<double> passing = {12, 8, 4, 2, 4, 8, 12, 16};
  const std::vector<double> noisy = {16, 12, 2, 12, 16, 12, 16, 20};  // one low frame
  for (const double pass : {1.0, 0.0}) {
    tuning.guide.arrive_pass_factor = pass;
    EXPECT_EQ(walk(passing), pass > 0) << "arrive_pass_factor " << pass;
    EXPECT_FALSE(walk(noisy)) << "arrive_pass_factor " << pass;
  }
}

// Held beside the goal (an obstacle between the person and its spot), sliding along the obstacle
// slowly: the parallax falls and rises again, but the view moves too little to be walking past.
TEST_F(ChainGraph, SlidingSlowlyPastTheSpotIsNotWalkingPast) {
  tuning.guide.arrive_frames = 1000;  // only the walking-past rule
  tuning.guide.arrive_dwell_s = 0;
  auto walk = [&](double blocked_s) {
    tuning.guide.blocked_s = blocked_s;
    std::mt19937 rng(21);
    Guide g(*graph, rig, tuning);
    if (approachGoal8(g, rng)) return -1;
    for (int i = 0; i < 140; ++i) {  // 14 s: from 8 down to 1 and up to 8 again
      const double p = 1 + std::fabs(i - 70) * 0.1;
      const GuideStep st = g.step(parallaxed(revisit(places[8], rng, 0.7), rig, p, &rng, 90), 0.1);
      if (st.cue.kind == CueKind::Arrived) return i;
    }
    return -2;
  };
  EXPECT_EQ(walk(2), -2);
  EXPECT_GT(walk(0), 70) << "without the check that the view moves, the rule fires";
}

// "Arrived" at the spot takes arrive_frames (5) in a row with the view within the parallax gate: a
// view that dips under it now and then (from a few metres off, in an open hall) is not there.
TEST_F(ChainGraph, ArrivesOnlyAfterARunOfFramesAtTheSpot) {
  tuning.guide.arrive_pass_factor = 0;  // the walking-past rule apart
  auto at = [this](double p, std::mt19937& rng) {
    return parallaxed(revisit(places[8], rng, 0.7), rig, -p, &rng);
  };
  auto walk = [&](const std::vector<double>& parallaxes) {
    std::mt19937 rng(17);
    Guide g(*graph, rig, tuning);
    if (approachGoal8(g, rng)) return -1;
    for (size_t i = 0; i < parallaxes.size(); ++i) {
      const GuideStep st = g.step(at(parallaxes[i], rng), 0.1);
      EXPECT_EQ(st.node, 8u);
      EXPECT_GE(st.goal_parallax_deg, 0) << "frame " << i << ": the goal's view was compared";
      if (st.cue.kind == CueKind::Arrived) {
        EXPECT_EQ(st.arrived_by, ArrivalRule::Frames) << arrivalRuleName(st.arrived_by);
        return static_cast<int>(i);
      }
    }
    return -2;
  };
  // Under the gate (4°) on six frames of twelve, never five in a row.
  EXPECT_EQ(walk({1, 12, 1, 1, 12, 1, 1, 12, 1, 12, 1, 12}), -2);
  // Five in a row: arrived on the fifth.
  EXPECT_EQ(walk({12, 12, 1, 1, 1, 1, 1, 12}), 6);
  // guide.arrive_frames sets the run: eight asks for eight in a row.
  tuning.guide.arrive_frames = 8;
  EXPECT_EQ(walk({12, 12, 1, 1, 1, 1, 1, 12}), -2);
  EXPECT_EQ(walk({12, 1, 1, 1, 1, 1, 1, 1, 1, 12}), 8);
}

// guide.arrive_share_of_neighbour: a view of the goal within the gate counts toward "arrived"
// only where it matches at least that share of what the goal's neighbour's view matched of the
// goal's features. Seen through a door from metres off, the few landmarks on the line to the
// goal match and show no parallax; on the spot more of the goal matches than from its neighbour.
// PlaceGraph::neighbourShare: the most of a node's features one of its neighbours' views matches.
// Place 9 shares 80 of place 8's 200 features; the other places share none.
TEST_F(ChainGraph, NeighbourShareIsTheMostANeighbourSharesOfThePlace) {
  std::vector<Match> scratch;
  EXPECT_LT(graph->neighbourShare(8, 0.8f, scratch), 0.05) << "nothing shared yet";
  recordChain(80);
  ASSERT_EQ(graph->size(), 12u);
  const double eight = graph->neighbourShare(8, 0.8f, scratch);
  EXPECT_GE(eight, 0.25);
  EXPECT_LE(eight, 0.5);
  EXPECT_GE(graph->neighbourShare(9, 0.8f, scratch), 0.25) << "node 8 shares place 9's first 80";
  EXPECT_LT(graph->neighbourShare(5, 0.8f, scratch), 0.05);
}

TEST_F(ChainGraph, ArrivesOnlyWithEnoughOfTheGoalInView) {
  recordChain(80);  // place 9 shares 80 of place 8's 200 features
  ASSERT_EQ(graph->size(), 12u);
  tuning.guide.arrive_pass_factor = 0;  // the walking-past rule apart
  tuning.guide.arrive_dwell_s = 0;      // ... and the dwell
  auto walk = [&](double keep, double factor, double& share) {
    tuning.guide.arrive_share_of_neighbour = factor;
    std::mt19937 rng(23);
    Guide g(*graph, rig, tuning);
    if (approachGoal8(g, rng)) return -1;
    share = 1;
    for (int i = 0; i < 30; ++i) {
      const GuideStep st = g.step(parallaxed(revisit(places[8], rng, keep), rig, -1, &rng), 0.1);
      if (st.node != 8u) return -3;
      if (factor > 0) {
        EXPECT_GE(st.goal_share, 0) << "frame " << i << ": the share was measured";
        share = std::min(share, st.goal_share);
      }
      if (st.cue.kind == CueKind::Arrived) {
        EXPECT_EQ(st.arrived_by, ArrivalRule::Frames) << arrivalRuleName(st.arrived_by);
        return i;
      }
    }
    return -2;
  };
  double share = 0;
  // A fifth of the goal in view (node 9's view matched about 0.4 of it), the parallax 1°:
  // arrived without the key, not with it.
  EXPECT_EQ(walk(0.2, 0, share), 4);
  EXPECT_EQ(walk(0.2, 0.8, share), -2);
  EXPECT_LT(share, 0.3);
  // Most of it in view: arrived on the fifth frame either way.
  EXPECT_EQ(walk(0.7, 0.8, share), 4);
  EXPECT_GE(share, 0.4);
}

// guide.arrive_edge_share: no "arrived" before the belief has been around the goal for that share
// of the recording's time from the goal to its nearest neighbour (the chain's nodes are 3 s
// apart), however long the view has been at the spot.
TEST_F(ChainGraph, WaitsItsShareOfTheEdgeBeforeArriving) {
  tuning.guide.arrive_pass_factor = 0;  // the walking-past rule apart
  auto walk = [&](double share) {
    tuning.guide.arrive_edge_share = share;
    std::mt19937 rng(17);
    Guide g(*graph, rig, tuning);
    if (approachGoal8(g, rng)) return -1;
    for (int i = 0; i < 40; ++i) {
      const GuideStep st = g.step(parallaxed(revisit(places[8], rng, 0.7), rig, -1, &rng), 0.1);
      if (st.cue.kind == CueKind::Arrived) return i;
    }
    return -2;
  };
  EXPECT_EQ(walk(0), 4) << "off: the fifth frame at the spot";
  const int half = walk(0.5);  // 1.5 s around the goal
  EXPECT_GE(half, 14);
  EXPECT_LE(half, 16);
  EXPECT_GE(walk(1), 29);  // 3 s
}

// guide.arrive_ring_share: no "arrived" sooner after the estimate came within a hop of the goal
// than that share of the recording's time from the node it left (node 10, two hops off; the
// chain's nodes are 3 s apart) to the goal: in a corridor the goal's view is within the gate
// metres off, and the estimate can jump from two hops off onto the goal.
TEST_F(ChainGraph, WaitsItsShareOfTheWayFromTwoHopsOff) {
  tuning.guide.arrive_pass_factor = 0;  // the walking-past rule apart
  auto walk = [&](double share, bool via9) {
    tuning.guide.arrive_ring_share = share;
    std::mt19937 rng(22);
    Guide g(*graph, rig, tuning);
    g.start(11, 8);
    std::vector<uint32_t> nodes = {11, 10};
    if (via9) nodes.push_back(9);
    for (uint32_t n : nodes)
      for (int k = 0; k < 5; ++k)
        if (g.step(revisit(places[n], rng, 0.7), 0.1).cue.kind == CueKind::Arrived) return -1;
    for (int i = 0; i < 100; ++i) {
      const GuideStep st = g.step(parallaxed(revisit(places[8], rng, 0.7), rig, -1, &rng), 0.1);
      if (st.cue.kind == CueKind::Arrived) return i;
    }
    return -2;
  };
  for (const bool via9 : {true, false}) {
    EXPECT_EQ(walk(0, via9), 4) << "off: the fifth frame at the spot";
    // 3 s from leaving node 10, 0.5 s of which on node 9 when it was seen.
    const int half = walk(0.5, via9);
    EXPECT_GE(half, via9 ? 24 : 29) << via9;
    EXPECT_LE(half, via9 ? 27 : 32) << via9;
  }
}

// Circling the goal's spot without reaching its view (the parallax within arrive_dwell_factor of
// the gate, not under it), the unit says "arrived" once the goal has held the belief for
// arrive_dwell_s and the parallax has stopped improving; not while the person is held (the view
// does not move while the belt says go): that is an obstacle between them and the spot.
TEST_F(ChainGraph, ArrivesAfterADwellRoundTheSpotButNotWhileHeld) {
  tuning.guide.arrive_pass_factor = 0;  // the walking-past rule apart
  auto walk = [&](double step_turn_deg) {
    std::mt19937 rng(20);
    Guide g(*graph, rig, tuning);
    if (approachGoal8(g, rng)) return -1;
    for (int i = 0; i < 300; ++i) {  // 30 s off the goal's view: over the gate, within 3 of it
      const FeatureSet v = revisit(places[8], rng, 0.7);
      const GuideStep st = g.step(parallaxed(v, rig, 11, &rng, 90 + i * step_turn_deg), 0.1);
      EXPECT_GT(st.goal_parallax_deg, tuning.guide.arrive_parallax_deg) << "frame " << i;
      EXPECT_LT(st.goal_parallax_deg, 3 * tuning.guide.arrive_parallax_deg) << "frame " << i;
      if (st.cue.kind == CueKind::Arrived) {
        EXPECT_EQ(st.arrived_by, ArrivalRule::Dwell) << arrivalRuleName(st.arrived_by);
        return i;
      }
      EXPECT_EQ(st.arrived_by, ArrivalRule::None);
    }
    return -2;
  };
  const int circling = walk(7);  // the step turns 7° a frame: round the spot in 5 s
  EXPECT_GE(circling, 49) << "not before arrive_dwell_s (5 s)";  // (68)
  EXPECT_LE(circling, 100);
  EXPECT_EQ(walk(0), -2) << "held: the same view for 30 s";  // (frame 105 without the gate)
  tuning.guide.arrive_dwell_s = 0;
  EXPECT_EQ(walk(7), -2) << "the dwell rule off";
}

// Circling a goal in the middle of a hall, the estimate moves between the goal and its
// neighbours: a frame on a neighbour (the belief off the goal) holds the wait, it does not start
// it again; a frame two hops off does.
TEST_F(ChainGraph, AFrameOnANeighbourHoldsTheWaitBeforeArriving) {
  tuning.guide.arrive_pass_factor = 0;  // the walking-past rule apart
  tuning.guide.arrive_dwell_s = 0;
  tuning.guide.arrive_near_gap_s = 1.0;  // no close neighbours: the belief on 9 is off the goal
  tuning.guide.arrive_edge_share = 0.5;  // 1.5 s: fifteen frames on the goal
  auto walk = [&](const std::vector<uint32_t>& cycle_nodes, uint32_t away) {
    int off = 0;
    const int arrived = cycleAtGoal8(19, 8, cycle_nodes, away, off);
    if (arrived == 0) {
      EXPECT_GT(off, 4) << "the estimate must move to node " << away << " in this test";
    }
    return arrived;
  };
  const std::vector<uint32_t> beside = {8, 8, 8, 8, 8, 8, 8, 9, 9, 9};
  const int held = walk(beside, 9u);
  EXPECT_GT(held, 15) << "the goal's frames add up to the wait";
  EXPECT_LT(held, 35);
  EXPECT_EQ(walk({8, 8, 8, 8, 8, 8, 8, 10, 10, 10}, 10u), 0)
      << "two hops off: the wait starts again";
}

// Circling a goal in a small room the estimate is two hops off for a frame or three now and
// then. With guide.arrive_around_off_s such a flicker holds the edge-share wait instead of
// starting it again; with guide.arrive_ring_off_s it neither starts the ring wait again nor
// stops its count. Without them, every flicker does.
TEST_F(ChainGraph, ABriefFrameTwoHopsOffIsAFlickerToEitherWaitWhenAsked) {
  tuning.guide.arrive_pass_factor = 0;  // the walking-past rule apart
  tuning.guide.arrive_dwell_s = 0;
  struct Case {
    const char* wait;
    unsigned seed;
    std::vector<uint32_t> cycle;
    double* key;
    int after, before;  // "arrived" between these frames with the key at 0.5 s
  };
  const Tuning base = tuning;
  const std::vector<Case> cases = {
      // 1.5 s: fifteen frames on the goal (no close neighbours)
      {"edge share",
       19,
       {8, 8, 8, 8, 8, 8, 8, 10, 10, 10},
       &tuning.guide.arrive_around_off_s,
       15,
       35},
      // from node 10 (two hops off), 6 s: 1.5 s from the way in (0.5 s on node 9)
      {"ring", 23, {8, 8, 8, 8, 8, 8, 8, 8, 10, 10}, &tuning.guide.arrive_ring_off_s, 10, 30}};
  for (const Case& c : cases) {
    tuning = base;
    if (c.key == &tuning.guide.arrive_around_off_s) {
      tuning.guide.arrive_near_gap_s = 1.0;
      tuning.guide.arrive_edge_share = 0.5;
    } else {
      tuning.guide.arrive_edge_share = 0;  // the ring wait alone
      tuning.guide.arrive_ring_share = 0.25;
    }
    EXPECT_EQ(flickerAtGoal8(c.seed, c.cycle, *c.key, 0), 0)
        << c.wait << ": every stay on node 10 starts the 1.5 s again";
    const int tolerant = flickerAtGoal8(c.seed, c.cycle, *c.key, 0.5);
    EXPECT_GT(tolerant, c.after) << c.wait;
    EXPECT_LT(tolerant, c.before) << c.wait;
    EXPECT_EQ(flickerAtGoal8(c.seed, c.cycle, *c.key, 0.1), 0)
        << c.wait << ": two or three frames two hops off are over 0.1 s";
  }
}

// The tolerance of guide.arrive_ring_off_s is for flickers off the ring after a way onto it: the
// frames before the first way on (from two and three hops off) do not count toward the ring wait.
TEST_F(ChainGraph, TheRingWaitStartsAtTheFirstWayOntoTheRingWhateverTheTolerance) {
  tuning.guide.arrive_pass_factor = 0;  // the walking-past rule apart
  tuning.guide.arrive_dwell_s = 0;
  tuning.guide.arrive_edge_share = 0;     // the ring wait alone
  tuning.guide.arrive_ring_share = 0.25;  // from node 10 (two hops off), 6 s: 1.5 s
  auto walk = [&](double off_s) {
    tuning.guide.arrive_ring_off_s = off_s;
    int on_goal = 0;
    // The approach: 0.5 s on node 11, 0.5 s on node 10, 0.5 s on node 9 (on the ring).
    const int arrived = cycleAtGoal8(31, 30, {8}, 8u, on_goal);
    EXPECT_GE(on_goal, arrived > 0 ? arrived - 1 : 25) << "the estimate must be on the goal";
    return arrived;
  };
  const int strict = walk(0);
  EXPECT_GT(strict, 7) << "1.5 s from the way onto the ring, 0.5 s of it on node 9";
  EXPECT_LT(strict, 14);
  EXPECT_EQ(walk(100), strict) << "a second off the ring before it is no flicker to count";
}

// Beside the goal in a small room the estimate sits on nodes one and two hops off on most frames
// and on the goal one frame in five: no run of arrive_frames on the goal comes. With
// guide.arrive_sparse_s the frames at the spot count within that time while the estimate stays
// within two hops, and not before the edge wait from the first of them; a frame three hops off
// ends the stay.
TEST_F(ChainGraph, ArrivesOnFramesAtTheSpotNotInARowWhenAsked) {
  tuning.guide.arrive_pass_factor = 0;  // the walking-past rule apart
  tuning.guide.arrive_dwell_s = 0;
  tuning.guide.arrive_edge_share = 0.5;  // 3 s from the goal to its neighbours: a 1.5 s wait
  tuning.guide.blocked_s = 0;            // (the cycle's views repeat: no look for a still view)
  // Twenty cycles of five frames; the share of them the estimate must spend on `watched`.
  auto walk = [&](double sparse_s, const std::vector<uint32_t>& cycle, uint32_t watched,
                  int per_cycle) {
    tuning.guide.arrive_sparse_s = sparse_s;
    int on_watched = 0;
    const int arrived = cycleAtGoal8(37, 20, cycle, watched, on_watched);
    const int frames = arrived > 0 ? arrived : 100;
    EXPECT_GE(on_watched, frames / 5 * per_cycle - 1)
        << "the estimate must follow the view to node " << watched << " in this test";
    return arrived;
  };
  const std::vector<uint32_t> two_off = {8, 9, 10, 10, 9};  // one and two hops off
  EXPECT_EQ(walk(0, two_off, 10u, 2), 0) << "off: no run of five frames on the goal";
  // The goal's frames come at 1, 6, 11, ...: the fifth, 2 s after the first, is past the wait.
  EXPECT_EQ(walk(5, two_off, 10u, 2), 21);
  tuning.guide.arrive_edge_share = 1;  // a 3 s wait: the seventh
  EXPECT_EQ(walk(5, two_off, 10u, 2), 31);
  EXPECT_EQ(walk(1, two_off, 10u, 2), 0) << "five frames at the spot are 2 s apart: not within 1 s";
  EXPECT_EQ(walk(5, {8, 9, 10, 11, 10}, 11u, 1), 0) << "three hops off each time: the stay ends";
  // The same views over and over: a look (every blocked_s) finds the view still, as held at
  // an obstacle beside the goal, and the frames at the spot do not arrive while it does.
  tuning.guide.blocked_s = 2;
  EXPECT_EQ(walk(5, two_off, 10u, 2), 0) << "held";
}

// With guide.arrive_spot_p80_deg, five frames on the goal's spot by the stricter test (the 80th
// percentile of the parallax within it too, a share of the goal's features matched) say
// "arrived" with the estimate on the goal, before the edge wait (here 3 s) that the other rules
// keep, where the goal's nearest neighbour was made within guide.arrive_spot_max_gap_s of it. A
// view whose near landmarks moved (the median within the gate, the 80th percentile not) is not
// the spot; nor is the goal's spot seen with the estimate on a neighbour.
TEST_F(ChainGraph, ArrivesOnTheGoalsSpotBeforeTheWaitWhenAsked) {
  tuning.guide.arrive_pass_factor = 0;  // the walking-past rule apart
  tuning.guide.arrive_dwell_s = 0;
  tuning.guide.arrive_edge_share = 1;  // 3 s from the goal to its neighbours: 30 frames
  tuning.guide.blocked_s = 0;          // (the views repeat: no look for a still view)
  // The frame (from 1) it said "arrived" on and by which rule; 0 if it did not in 20 frames.
  auto walk = [&](double p80_deg, double max_gap_s, double near_sweep_deg, bool beside,
                  ArrivalRule& by) {
    tuning.guide.arrive_spot_p80_deg = p80_deg;
    tuning.guide.arrive_spot_max_gap_s = max_gap_s;
    auto view = [&](std::mt19937& rng, int) {
      FeatureSet v = revisit(places[8], rng, beside ? 0.35 : 0.7);
      if (near_sweep_deg > 0) v = nearSwept(v, rig, near_sweep_deg);
      if (beside) v = joined(revisit(places[9], rng, 0.8), v);
      return v;
    };
    return stayAtGoal8(41, 20, beside ? 9u : 8u, view, 1, 18, by);
  };
  ArrivalRule by;
  EXPECT_EQ(walk(0, 5, 0, false, by), 0) << "off: the edge wait holds it";
  EXPECT_EQ(walk(12, 5, 0, false, by), 5) << "five frames at the goal's spot";
  EXPECT_EQ(by, ArrivalRule::Spot) << arrivalRuleName(by);
  EXPECT_EQ(walk(12, 5, 30, false, by), 0) << "the near landmarks moved: not the spot";
  EXPECT_EQ(walk(12, 2, 0, false, by), 0) << "the goal's neighbours were made 3 s from it";
  EXPECT_EQ(walk(12, 5, 0, true, by), 0) << "the estimate on a neighbour";
}

// With guide.arrive_near_s, a stay within arrive_near_hops of the goal whose frames see the goal's
// own view (matched afresh) within the gate for that long says "arrived", whatever node the
// estimate is on: at the goal's spot, the estimate held on its neighbour (whose view matched
// more than the goal's), it says it after arrive_near_s, and still when the person is held there
// (the view not moving). Not with the estimate three hops off, nor where the goal's view is that
// of a step away (over the gate) now and then or throughout, nor where the goal's nearest
// neighbour was made farther than arrive_spot_max_gap_s from it.
TEST_F(ChainGraph, ArrivesNearTheGoalsSpotForLongWhenAsked) {
  tuning.guide.arrive_pass_factor = 0;  // the other rules apart
  tuning.guide.arrive_dwell_s = 0;
  tuning.guide.blocked_s = 0;  // (the views repeat: no look for a still view, unless asked)
  // The frame (from 1) it said "arrived" on in 40, and by which rule; 0 if it did not. Every
  // `away_every`-th frame (0: none; 1: all) sees the goal's view from a step away.
  auto stay = [&](double near_s, uint32_t node, int away_every, double max_gap_s, ArrivalRule& by) {
    tuning.guide.arrive_near_s = near_s;
    tuning.guide.arrive_spot_max_gap_s = max_gap_s;
    auto view = [&](std::mt19937& rng, int i) {
      FeatureSet goal = revisit(places[8], rng, 0.35);
      if (away_every > 0 && (i + 1) % away_every == 0) goal = parallaxed(goal, rig, 12, &rng);
      return joined(revisit(places[node], rng, 0.8), goal);
    };
    return stayAtGoal8(43, 40, node, view, 3, 35, by);
  };
  ArrivalRule by;
  EXPECT_EQ(stay(0, 9, 0, 5, by), 0) << "off: the estimate on the neighbour";
  const int near = stay(1.0, 9, 0, 5, by);
  EXPECT_GE(near, 10) << "a second of frames at the spot";
  EXPECT_LE(near, 12);
  EXPECT_EQ(by, ArrivalRule::Near) << arrivalRuleName(by);
  EXPECT_EQ(stay(1.0, 11, 0, 5, by), 0) << "three hops off";
  EXPECT_EQ(stay(1.0, 9, 8, 5, by), 0) << "a view from a step away every 8th frame ends the stay";
  EXPECT_EQ(stay(1.0, 9, 1, 5, by), 0) << "a step away throughout";
  EXPECT_EQ(stay(1.0, 9, 0, 2, by), 0) << "the goal's neighbours were made 3 s from it";
  tuning.guide.blocked_s = 1;  // a look every second finds the view still: held there
  const int held = stay(3.0, 9, 0, 5, by);
  EXPECT_GE(held, 30) << "held at the spot is at it";
  EXPECT_LE(held, 32);
}

// A view of the goal too thin to compare with the goal's (under homing_min_matches matches) counts
// toward the run at the spot by default; with guide.arrive_needs_view it does not: against a
// wall 7.7 m from the goal the estimate sat on the goal on a few matches of 600 and the unit
// said "arrived" (office-loop homing 7).
TEST_F(ChainGraph, AViewTooThinToCompareIsNotTheSpotWhenTheViewIsNeeded) {
  tuning.guide.arrive_pass_factor = 0;  // the walking-past rule apart
  tuning.guide.arrive_dwell_s = 0;
  auto walk = [&](bool needs_view, float share = 0.08f) {
    tuning.guide.arrive_needs_view = needs_view;
    std::mt19937 rng(29);
    Guide g(*graph, rig, tuning);
    if (approachGoal8(g, rng)) return -1;
    int on_goal = 0, uncompared = 0;
    for (int i = 0; i < 30; ++i) {
      const GuideStep st = g.step(revisit(places[8], rng, share), 0.1);  // 0.08: ~16 of 200
      on_goal += st.node == 8u;
      uncompared += st.goal_parallax_deg < 0;
      if (st.cue.kind == CueKind::Arrived) {
        EXPECT_GE(on_goal, 5);
        return i + 1;
      }
    }
    EXPECT_GE(on_goal, 20) << "the estimate must stay on the goal in this test";
    if (share < 0.1f) {
      EXPECT_GE(uncompared, 20) << "the goal's view must be too thin to compare in this test";
    }
    return 0;
  };
  const int by_default = walk(false);
  EXPECT_GE(by_default, 5) << "five frames on the goal make the run";
  EXPECT_LE(by_default, 15);
  EXPECT_EQ(walk(true), 0) << "no frame compared the view: never at the spot";
  // The goal's own view, seen from its spot exactly (no bearing changed: no heading, only the
  // parallax, 0): compared, and at the spot.
  const int full = walk(true, 0.7f);
  EXPECT_GE(full, 5);
  EXPECT_LE(full, 15);
}

// Beside the spot the estimate moves between the goal and a close neighbour every few frames:
// a frame on a neighbour made within arrive_near_gap_s of the goal while recording does not
// break the run of frames at the spot while the goal has most of the run; one farther off does.
TEST_F(ChainGraph, AFrameOnACloseNeighbourDoesNotBreakTheRunAtTheSpot) {
  tuning.guide.arrive_pass_factor = 0;  // the walking-past rule apart
  tuning.guide.arrive_dwell_s = 0;
  auto walk = [&](double gap_s, const std::vector<uint32_t>& cycle_nodes) {
    tuning.guide.arrive_near_gap_s = gap_s;
    int on_neighbour = 0;
    const int arrived = cycleAtGoal8(18, 6, cycle_nodes, 9u, on_neighbour);
    if (arrived == 0) {
      EXPECT_GT(on_neighbour, 4) << "the estimate must move to the neighbour in this test";
    }
    return arrived;
  };
  // The nodes were made 3 s apart.
  EXPECT_GT(walk(3.5, {8, 8, 9, 9}), 0) << "arrived, the neighbour's frames between the goal's";
  EXPECT_EQ(walk(1.0, {8, 8, 9, 9}), 0) << "the neighbour is not close: its frames break the run";
  EXPECT_EQ(walk(3.5, {8, 9, 9, 9}), 0) << "the neighbour has most of the frames: not there";
}

// A jump of the estimate carries γ along the edges' frame rotations; one measured 40° wrong
// (an error of the recording's tracking) leaves the tracked γ 40° off where the estimate lands,
// whose own measurement says so on every frame. The old rule waits 30 rejected frames for it;
// with guide.gamma_reanchor_frames the tracked γ takes it once that many agree, after a jump of
// two hops (not after a step along one edge: a run of measurements against the tracked γ there
// is more often a wrong peak that persists).
// The chain with edge 4 -> 5's frame rotation measured 40° wrong (truly 0: the places' views
// are not turned), guided 0..4 and then on to `to`: the frame at `to` (from 1) on which γ came
// within 5° of the truth; -1 when it stayed 40° off for `frames` frames, -2 when γ was lost, -3
// when the wrong rotation was not carried.
int ChainGraph::framesToSettleAfterAWrongEdge(
    const Tuning& t, uint32_t to, int frames,
    const std::function<FeatureSet(std::mt19937&, int)>& view, int* fallback_at) const {
  std::vector<Node> nodes = graph->nodes();
  auto setRotation = [&](uint32_t a, uint32_t b, double deg) {
    for (Edge& e : nodes[a].edges)
      if (e.to == b) e.frame_rotation_deg = deg;
    for (Edge& e : nodes[b].edges)
      if (e.to == a) e.frame_rotation_deg = -deg;
  };
  setRotation(4, 5, 40);
  setRotation(5, 6, 0);
  PlaceGraph wrong(tuning, DescriptorKind::Orb);
  wrong.restore(nodes);
  Guide g(wrong, rig, t);
  g.start(0, 11);
  std::mt19937 rng(21);
  for (uint32_t n : {0u, 1u, 2u, 3u, 4u})
    for (int k = 0; k < 4; ++k) g.step(revisit(places[n], rng, 0.9), 0.1);
  // On the way the view holds both for a moment (the rotation frame to frame needs a view
  // shared with the last frame).
  for (int k = 0; k < 2; ++k) {
    const FeatureSet a = revisit(places[4], rng, 0.9), b = revisit(places[to], rng, 0.9);
    FeatureSet both(DescriptorKind::Orb, a.size() + b.size());
    for (const FeatureSet* v : {&a, &b})
      for (size_t i = 0; i < v->size(); ++i) both.push(v->feature(i), v->descriptor(i));
    g.step(both, 0.1);
  }
  bool carried = false;
  if (fallback_at) *fallback_at = 0;
  for (int k = 1; k <= frames; ++k) {
    const GuideStep s = g.step(view ? view(rng, k) : revisit(places[to], rng, 0.9), 0.1);
    if (s.node != to) continue;
    if (!s.gamma_valid) return -2;
    if (fallback_at && *fallback_at == 0 && s.gamma_source == 3) *fallback_at = k;
    if (std::fabs(wrapDeg(s.gamma_deg + 40.0)) < 3.0) carried = true;
    if (carried && std::fabs(s.gamma_deg) < 5.0) return k;
  }
  return carried ? -1 : -3;
}

// A jump of the estimate carries γ along the edges' frame rotations; one measured 40° wrong
// (an error of the recording's tracking) leaves the tracked γ 40° off where the estimate lands,
// whose own measurement says so on every frame. The old rule waits 30 rejected frames for it;
// with guide.gamma_reanchor_frames the tracked γ takes it once that many agree, after a jump of
// two hops (not after a step along one edge: a run of measurements against the tracked γ there
// is more often a wrong peak that persists).
TEST_F(ChainGraph, ReanchorsTheTrackedRotationAfterAJump) {
  auto framesToSettle = [&](int reanchor, uint32_t to) {
    Tuning t = tuning;
    t.guide.gamma_reanchor_frames = reanchor;
    return framesToSettleAfterAWrongEdge(t, to, 20);
  };
  EXPECT_EQ(framesToSettle(0, 6), -1) << "the old rule waits 30 frames";
  const int with = framesToSettle(10, 6);
  // Ten measurements that agree: the frames seeing both places count among them.
  EXPECT_GE(with, 5) << "not on the first disagreeing frames";
  EXPECT_LE(with, 10);
  EXPECT_EQ(framesToSettle(10, 5), -1) << "one step along an edge does not arm it";
}

// After 30 frames on the tracked γ alone the node's measurement is taken (the 40° wrong edge
// above, one step along it). With guide.gamma_fallback_mad_deg, only once the run's
// disagreements agree with each other: where they all say 40°, a gate of 5° takes it on the
// same frame as the old rule; where they swing by 40° from frame to frame, it does not.
TEST_F(ChainGraph, FallsBackOnTheNodesRotationOnlyWhenItsDisagreementsAgree) {
  auto framesToSettle = [&](double mad) {
    Tuning t = tuning;
    t.guide.gamma_fallback_mad_deg = mad;
    return framesToSettleAfterAWrongEdge(t, 5, 45);
  };
  const int old_rule = framesToSettle(0);
  EXPECT_GT(old_rule, 25) << "the old rule waits 30 rejected frames";
  EXPECT_LE(old_rule, 33);
  EXPECT_EQ(framesToSettle(5), old_rule) << "disagreements that agree";
  // Parallax-like: the node's landmarks seem turned by 20° one frame and by -20° the next,
  // while a larger set of landmarks the map never saw holds the rotation frame to frame at 0
  // (the person stands still). The disagreements alternate between 20° and 60°.
  std::mt19937 far_rng(5);
  const FeatureSet far = revisit(place(far_rng), far_rng, 1.0), far2 = place(far_rng);
  auto swinging = [&](std::mt19937& rng, int k) {
    FeatureSet v(DescriptorKind::Orb, 600);
    addTurned(revisit(places[5], rng, 0.9), k == 1 ? 0.0 : (k % 2 ? 20.0 : -20.0), v);
    for (const FeatureSet* q : {&far, &far2}) {
      const FeatureSet r = revisit(*q, rng, 0.9);
      for (size_t i = 0; i < r.size(); ++i) v.push(r.feature(i), r.descriptor(i));
    }
    return v;
  };
  auto fallbackAt = [&](double mad) {
    Tuning t = tuning;
    t.guide.gamma_fallback_mad_deg = mad;
    int at = -1;
    framesToSettleAfterAWrongEdge(t, 5, 45, swinging, &at);
    return at;
  };
  const int old_swinging = fallbackAt(0);
  EXPECT_GT(old_swinging, 25) << "the old rule takes the swinging measurement after 30 frames";
  EXPECT_LE(old_swinging, 33);
  EXPECT_EQ(fallbackAt(5), 0) << "disagreements 20° apart are not taken with a 5° gate";
  EXPECT_EQ(fallbackAt(30), old_swinging) << "... but are with a gate wider than their spread";
}
