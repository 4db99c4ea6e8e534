#include "core/resection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

#include "synthetic_views.h"

using namespace bodynav::core;
using bodynav::synthetic::flatRig;
using bodynav::synthetic::viewFrom;

namespace {

constexpr double kDeg = M_PI / 180;

// A room 8 x 6 m: landmarks along its four walls, the node at (0, 0) facing +x, its neighbour
// 2.5 m on at (2.4, 0.7) turned 25°.
struct Room {
  std::vector<std::pair<double, double>> lm;
  double nx = 2.4, ny = 0.7, nyaw = 25;
  Room() {
    for (double x = -3.7; x <= 4.8; x += 0.4) lm.push_back({x, 3.0}), lm.push_back({x + 0.2, -3.0});
    for (double y = -2.8; y <= 2.8; y += 0.4) lm.push_back({-3.9, y}), lm.push_back({5.0, y + 0.1});
  }
  double base() const { return std::hypot(nx, ny); }
  std::vector<Match> all() const {
    std::vector<Match> m;
    for (uint32_t i = 0; i < lm.size(); ++i) m.push_back({i, i, 0});
    return m;
  }
  // The node's landmarks from the two views, triangulated with the edge as given.
  std::vector<EdgeLandmark> edge(double dep_off_deg = 0, double rot_off_deg = 0) const {
    std::vector<EdgeLandmark> out;
    triangulateEdge(flatRig(), viewFrom(lm, 0, 0, 0), viewFrom(lm, nx, ny, nyaw), all(),
                    std::atan2(ny, nx) / kDeg + dep_off_deg, nyaw + rot_off_deg, 2.0, 20.0, out);
    return out;
  }
};

}  // namespace

TEST(Resection, TriangulatesTheLandmarksTheTwoViewsShare) {
  const Room room;
  const auto lm = room.edge();
  // All but the few seen about along the baseline (their rays meet under 2°).
  EXPECT_GT(lm.size(), room.lm.size() * 8 / 10);
  for (const EdgeLandmark& e : lm) {
    ASSERT_LT(e.feature, room.lm.size());
    const auto [x, y] = room.lm[e.feature];
    EXPECT_NEAR(e.x * room.base(), x, 0.05) << "landmark " << e.feature;
    EXPECT_NEAR(e.y * room.base(), y, 0.05) << "landmark " << e.feature;
  }
}

TEST(Resection, FindsThePlaceAndRotationFromAThirdView) {
  const Room room;
  const auto lm = room.edge();
  const RigModel rig = flatRig();
  for (const auto& [px, py, yaw] : std::vector<std::tuple<double, double, double>>{
           {-1.5, 1.2, 30}, {1.0, -1.8, -120}, {3.5, 2.0, 170}, {0.4, 0.3, 5}, {-2.5, -2.0, 80}}) {
    const FeatureSet now = viewFrom(room.lm, px, py, yaw);
    // From a rotation 8° off, as a tracked one beside a wall.
    const Resection r = resect(rig, now, room.all(), lm, yaw + 8.0);
    ASSERT_TRUE(r.valid) << "from (" << px << ", " << py << ")";
    EXPECT_NEAR(r.x * room.base(), px, 0.05);
    EXPECT_NEAR(r.y * room.base(), py, 0.05);
    EXPECT_NEAR(wrapDeg(r.gamma_deg - yaw), 0.0, 0.3);
    const double to_node = wrapDeg(std::atan2(-py, -px) / kDeg - yaw);
    EXPECT_NEAR(wrapDeg(r.directionTo(0, 0) - to_node), 0.0, 2.0);
    const double to_nb = wrapDeg(std::atan2(room.ny - py, room.nx - px) / kDeg - yaw);
    EXPECT_NEAR(wrapDeg(r.directionTo(room.nx / room.base(), room.ny / room.base()) - to_nb), 0.0,
                2.0);
    EXPECT_GE(r.inliers, r.landmarks * 9 / 10);
  }
}

TEST(Resection, StandsOutliersAndAnEdgeSomewhatOff) {
  const Room room;
  const RigModel rig = flatRig();
  std::mt19937 rng(3);
  const double px = -1.2, py = 1.5, yaw = 60;
  const FeatureSet now = viewFrom(room.lm, px, py, yaw);
  // A third of the matches now point at random landmarks.
  std::vector<Match> m = room.all();
  for (Match& x : m)
    if (rng() % 3 == 0) x.b = static_cast<uint32_t>(rng() % room.lm.size());
  const Resection r = resect(rig, now, m, room.edge(), yaw - 5.0);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.x * room.base(), px, 0.1);
  EXPECT_NEAR(r.y * room.base(), py, 0.1);
  EXPECT_NEAR(wrapDeg(r.directionTo(0, 0) - wrapDeg(std::atan2(-py, -px) / kDeg - yaw)), 0.0, 3.0);
  // The edge recorded 10° off (departure) and 3° off (rotation): the layout is bent, yet the
  // way to the node's spot stays within a quarter turn's tenth.
  const Resection bent = resect(rig, now, room.all(), room.edge(10.0, 3.0), yaw);
  ASSERT_TRUE(bent.valid);
  EXPECT_NEAR(wrapDeg(bent.directionTo(0, 0) - wrapDeg(std::atan2(-py, -px) / kDeg - yaw)), 0.0,
              10.0);
}

TEST(Resection, RefusesWhatCannotFixAPlace) {
  const Room room;
  const RigModel rig = flatRig();
  const auto lm = room.edge();
  const FeatureSet now = viewFrom(room.lm, 1, 1, 0);
  // Five landmarks: under min_inliers.
  std::vector<Match> few;
  for (uint32_t i = 0; i < 5; ++i) few.push_back({i, lm[i].feature, 0});
  EXPECT_FALSE(resect(rig, now, few, lm, 0).valid);
  // Matches that no bearing set explains (every one to a random landmark).
  std::mt19937 rng(9);
  std::vector<Match> noise;
  for (uint32_t i = 0; i < room.lm.size(); ++i)
    noise.push_back({i, static_cast<uint32_t>(rng() % room.lm.size()), 0});
  EXPECT_FALSE(resect(rig, now, noise, lm, 0).valid);
}
