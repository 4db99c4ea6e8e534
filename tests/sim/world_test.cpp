#include "sim/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace bodynav::sim;

namespace {

double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double t =
      std::clamp(((p.x - a.x) * ex + (p.y - a.y) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * ex), p.y - (a.y + t * ey));
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace

class ShippedWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedWorld, LoadsAndRoutesStayClearOfWalls) {
  auto path = findWorld(GetParam());
  ASSERT_TRUE(path.ok()) << path.message();
  auto w = loadWorld(path.value());
  ASSERT_TRUE(w.ok()) << w.message();
  EXPECT_EQ(w->name, GetParam());
  EXPECT_GT(w->walls.size(), 10u);
  bool has_path = false, has_spin = false;
  for (const auto& r : w->routes) {
    if (r.kind == Route::Kind::Spin) {
      has_spin = true;
      for (const auto& s : w->walls) EXPECT_GE(pointSegmentDistance(r.at, s.a, s.b), 0.3) << r.name;
      continue;
    }
    has_path = true;
    for (size_t i = 1; i < r.points.size(); ++i) {
      EXPECT_FALSE(segmentHitsWall(*w, r.points[i - 1], r.points[i])) << r.name << " segment " << i;
      const double len =
          std::hypot(r.points[i].x - r.points[i - 1].x, r.points[i].y - r.points[i - 1].y);
      for (double s = 0; s <= len; s += 0.25) {
        const double f = len > 0 ? s / len : 0;
        const Vec2 p{r.points[i - 1].x + f * (r.points[i].x - r.points[i - 1].x),
                     r.points[i - 1].y + f * (r.points[i].y - r.points[i - 1].y)};
        double clearance = 1e9;
        for (const auto& wall : w->walls)
          clearance = std::min(clearance, pointSegmentDistance(p, wall.a, wall.b));
        ASSERT_GE(clearance, 0.3) << r.name << " at (" << p.x << ", " << p.y << ")";
      }
    }
  }
  EXPECT_TRUE(has_path);
  EXPECT_TRUE(has_spin) << "every world has a spin route for rig training";
  EXPECT_FALSE(w->places.empty());
}

INSTANTIATE_TEST_SUITE_P(Worlds, ShippedWorld,
                         ::testing::Values("home", "office-loop", "atrium", "mezzanine"));

TEST(World, RouteLengthsMatchTheirBriefs) {
  auto length = [](const std::string& name, const std::string& route) {
    auto w = loadWorld(findWorld(name).value());
    EXPECT_TRUE(w.ok()) << w.message();
    if (!w.ok()) return 0.0;
    for (const auto& r : w->routes)
      if (r.name == route) return r.length();
    ADD_FAILURE() << name << " has no route " << route;
    return 0.0;
  };
  const double loop = length("office-loop", "loop");
  EXPECT_GT(loop, 120);
  EXPECT_LT(loop, 190);
  const double mezz = length("mezzanine", "walk");
  EXPECT_GT(mezz, 350);
  EXPECT_LT(mezz, 450);
}

TEST(World, ErrorsNameFileLineAndKey) {
  const std::string base =
      "name: t\nceiling: {height_m: 2.5, texture: w}\nfloor: {texture: w}\n"
      "textures:\n  w: {plain: 100}\n";
  auto p1 = writeTemp("bw1.yaml", base +
                                      "walls:\n  - {from: [0, 0], to: [1, 0], texture: "
                                      "x}\nroutes:\n  - {name: r, points: [[0, 1], [1, 1]]}\n");
  auto r1 = loadWorld(p1);
  ASSERT_FALSE(r1.ok());
  EXPECT_NE(r1.message().find("bw1.yaml:7: walls[0].texture: unknown texture 'x' (defined: w)"),
            std::string::npos)
      << r1.message();
  auto p2 =
      writeTemp("bw2.yaml", base +
                                "walls:\n  - {from: [0, 0], to: [1, 0], texture: w, height_m: "
                                "99}\nroutes:\n  - {name: r, points: [[0, 1], [1, 1]]}\n");
  auto r2 = loadWorld(p2);
  ASSERT_FALSE(r2.ok());
  EXPECT_NE(r2.message().find("walls[0].height_m: 99 is out of range [0.05, 30]"),
            std::string::npos)
      << r2.message();
  auto p3 =
      writeTemp("bw3.yaml", base +
                                "walls:\n  - {from: [0, 0], to: [1, 0], texture: w}\nroutes:\n  - "
                                "{name: r, kind: fly, points: [[0, 1], [1, 1]]}\n");
  auto r3 = loadWorld(p3);
  ASSERT_FALSE(r3.ok());
  EXPECT_NE(r3.message().find("routes[0].kind: 'fly' is not one of: path, spin"), std::string::npos)
      << r3.message();
  auto unknown = findWorld("atlantis");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.message().find("unknown world 'atlantis' (known: "), std::string::npos);
}
