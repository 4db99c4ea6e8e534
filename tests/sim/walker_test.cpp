#include "sim/walker.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace bodynav::sim;

namespace {
Route lRoute() {
  Route r;
  r.name = "L";
  r.points = {{0, 0}, {20, 0}, {20, 15}};
  return r;
}
}  // namespace

TEST(Walker, CoversTheRouteAtHumanSpeed) {
  const Route r = lRoute();
  for (uint64_t seed : {1u, 2u, 3u}) {
    Walker w(r, WalkerParams{}, seed);
    const double dt = 0.1;
    double prev = 0;
    int steps = 0;
    while (!w.state().done && steps < 100000) {
      const auto& s = w.step(dt);
      const double v = (s.distance_m - prev) / dt;
      if (!s.done) {
        EXPECT_GE(v, 1.0 - 1e-9);
        EXPECT_LE(v, 1.4 + 1e-9);
      }
      prev = s.distance_m;
      ++steps;
    }
    ASSERT_TRUE(w.state().done);
    EXPECT_NEAR(w.state().distance_m, 35.0, 1e-6);
    const double mean_speed = 35.0 / w.state().t_s;
    EXPECT_GT(mean_speed, 1.0);
    EXPECT_LT(mean_speed, 1.4);
    // The body sways, so the walked length is a little longer than the route, never much.
    EXPECT_GT(w.walkedLength(), 35.0);
    EXPECT_LT(w.walkedLength(), 35.0 * 1.08);
    // It ends at the route's end, facing along the last leg (north).
    EXPECT_NEAR(w.state().pose.x_m, 20.0, 0.05);
    EXPECT_NEAR(w.state().pose.y_m, 15.0, 0.05);
    EXPECT_NEAR(w.state().pose.yaw_rad, M_PI / 2, 0.1);
  }
}

TEST(Walker, TurnsSmoothlyAtCorners) {
  const Route r = lRoute();
  Walker w(r, WalkerParams{}, 7);
  double max_rate = 0;
  while (!w.state().done) max_rate = std::max(max_rate, std::fabs(w.step(0.1).yaw_rate_rad_s));
  EXPECT_LT(max_rate * 180 / M_PI, 140.0);  // turn limit plus step wobble
  EXPECT_GT(max_rate * 180 / M_PI, 20.0);   // it did turn
}

TEST(Walker, SpinTurnsInPlace) {
  Route r;
  r.kind = Route::Kind::Spin;
  r.at = {2, 3};
  r.turns = 2;
  Walker w(r, WalkerParams{}, 5);
  double total = 0, prev = w.state().pose.yaw_rad;
  while (!w.state().done) {
    const auto& s = w.step(0.1);
    double d = s.pose.yaw_rad - prev;
    while (d > M_PI) d -= 2 * M_PI;
    while (d < -M_PI) d += 2 * M_PI;
    total += d;
    prev = s.pose.yaw_rad;
    EXPECT_DOUBLE_EQ(s.pose.x_m, 2.0);
    EXPECT_DOUBLE_EQ(s.pose.y_m, 3.0);
  }
  EXPECT_NEAR(total, 4 * M_PI, 1e-6);
  EXPECT_NEAR(w.state().t_s, 720.0 / 45.0, 1.5);
}

TEST(Walker, DeterministicPerSeed) {
  const Route r = lRoute();
  Walker a(r, WalkerParams{}, 11), b(r, WalkerParams{}, 11), c(r, WalkerParams{}, 12);
  for (int i = 0; i < 50; ++i) {
    a.step(0.1), b.step(0.1), c.step(0.1);
  }
  EXPECT_EQ(a.state().pose.x_m, b.state().pose.x_m);
  EXPECT_EQ(a.state().pose.yaw_rad, b.state().pose.yaw_rad);
  EXPECT_NE(a.state().distance_m, c.state().distance_m);
}
