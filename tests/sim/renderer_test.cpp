#include "sim/renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/texture.h"
#include "sim/walker.h"

using namespace bodynav::sim;

namespace {

// A 20 m square hall with light walls and one dark full-height pillar.
World hallWithPillar(Vec2 pillar) {
  World w;
  w.name = "test";
  w.ceiling_height_m = 3.0;
  TextureSpec light;
  light.name = "light";
  light.plain = 200;
  TextureSpec dark;
  dark.name = "dark";
  dark.plain = 10;
  w.textures = {light, dark};
  w.floor_texture = w.ceiling_texture = 0;
  w.ambient = 1.0;
  auto wall = [&](Vec2 a, Vec2 b, int tex, int obstacle) {
    Wall s;
    s.a = a, s.b = b, s.height_m = 3.0, s.texture = tex, s.obstacle = obstacle;
    w.walls.push_back(s);
  };
  wall({-10, -10}, {10, -10}, 0, -1);
  wall({10, -10}, {10, 10}, 0, -1);
  wall({10, 10}, {-10, 10}, 0, -1);
  wall({-10, 10}, {-10, -10}, 0, -1);
  const double h = 0.1;
  wall({pillar.x - h, pillar.y - h}, {pillar.x + h, pillar.y - h}, 1, 0);
  wall({pillar.x + h, pillar.y - h}, {pillar.x + h, pillar.y + h}, 1, 0);
  wall({pillar.x + h, pillar.y + h}, {pillar.x - h, pillar.y + h}, 1, 0);
  wall({pillar.x - h, pillar.y + h}, {pillar.x - h, pillar.y - h}, 1, 0);
  w.min = {-10, -10};
  w.max = {10, 10};
  return w;
}

// Column centre of the dark pixels on the image's middle row.
double darkColumn(const std::vector<uint8_t>& img, int width, int height) {
  const uint8_t* row = img.data() + static_cast<size_t>(height / 2) * width;
  double sum = 0;
  int n = 0;
  for (int u = 0; u < width; ++u)
    if (row[u] < 60) sum += u + 0.5, ++n;
  return n ? sum / n : -1;
}

}  // namespace

TEST(Renderer, KnownPillarAppearsAtItsProjectedColumn) {
  const Vec2 pillar{6.0, 2.0};
  World w = hallWithPillar(pillar);
  auto tex = buildTextures(w, nullptr);
  ASSERT_TRUE(tex.ok());
  Renderer r(w, std::move(tex).value());
  CameraModel cam;
  cam.width = 320, cam.height = 240, cam.hfov_deg = 90, cam.height_m = 1.5;
  const int id = r.addCamera(cam);
  std::vector<uint8_t> img(320 * 240);
  for (double yaw_deg : {0.0, 10.0, -20.0}) {
    r.render(id, {0, 0, yaw_deg * M_PI / 180, 0}, img.data(), 320);
    // Pinhole: u = cx - f tan(bearing), bearing counter-clockwise from the optical axis.
    const double f = 160.0 / std::tan(M_PI / 4);
    const double bearing = std::atan2(pillar.y, pillar.x) - yaw_deg * M_PI / 180;
    const double expected = 160.0 - f * std::tan(bearing);
    EXPECT_NEAR(darkColumn(img, 320, 240), expected, 1.0) << "yaw " << yaw_deg;
  }
  // A camera mounted 30° to the left sees it 30° further right in its image.
  cam.yaw_deg = 30;
  const int id2 = r.addCamera(cam);
  r.render(id2, {0, 0, 0, 0}, img.data(), 320);
  const double f = 160.0;
  EXPECT_NEAR(darkColumn(img, 320, 240), 160.0 - f * std::tan(std::atan2(2.0, 6.0) - M_PI / 6),
              1.0);
}

TEST(Renderer, WallTopAndFloorAtExpectedRows) {
  // Facing a wall 10 m away: its top edge (3 m) and bottom (0 m) project to known rows.
  World w = hallWithPillar({-5, -5});
  w.textures[0].plain = 200;
  w.floor_texture = 1;  // dark floor, light wall, light ceiling
  w.ceiling_texture = 1;
  auto tex = buildTextures(w, nullptr);
  ASSERT_TRUE(tex.ok());
  Renderer r(w, std::move(tex).value());
  CameraModel cam;
  cam.width = 200, cam.height = 200, cam.hfov_deg = 90, cam.height_m = 1.5;
  const int id = r.addCamera(cam);
  std::vector<uint8_t> img(200 * 200);
  r.render(id, {0, 0, 0, 0}, img.data(), 200);
  const double f = 100.0;
  const double top_row = 100.0 - f * (3.0 - 1.5) / 10.0;  // 85
  const double bottom_row = 100.0 + f * 1.5 / 10.0;       // 115
  int first = -1, last = -1;
  for (int v = 0; v < 200; ++v)
    if (img[static_cast<size_t>(v) * 200 + 100] > 60) {
      if (first < 0) first = v;
      last = v;
    }
  EXPECT_NEAR(first, top_row, 1.0);
  EXPECT_NEAR(last + 1, bottom_row, 1.0);
}

TEST(Renderer, SameInputsSameFramesBitForBit) {
  World w = hallWithPillar({3, 1});
  auto t1 = buildTextures(w, nullptr), t2 = buildTextures(w, nullptr);
  Renderer a(w, std::move(t1).value()), b(w, std::move(t2).value());
  CameraModel cam;
  cam.width = 160, cam.height = 120, cam.roll_deg = 2.0, cam.pitch_deg = -3.0;
  a.addCamera(cam);
  b.addCamera(cam);
  std::vector<uint8_t> x(160 * 120), y(160 * 120);
  a.render(0, {0.3, -0.2, 0.4, 0.01}, x.data(), 160);
  b.render(0, {0.3, -0.2, 0.4, 0.01}, y.data(), 160);
  EXPECT_EQ(x, y);
  b.render(0, {0.3, -0.2, 0.45, 0.01}, y.data(), 160);
  EXPECT_NE(x, y);
}

TEST(Renderer, CastRayFindsNearestWall) {
  World w = hallWithPillar({5, 0});
  auto tex = buildTextures(w, nullptr);
  Renderer r(w, std::move(tex).value());
  const auto hit = r.castRay(0, 0, 0);
  EXPECT_NEAR(hit.distance_m, 4.9, 1e-9);
  EXPECT_EQ(hit.wall, 7);  // the pillar's west face
  EXPECT_NEAR(r.castRay(0, 0, M_PI).distance_m, 10.0, 1e-9);
}

// The per-pose wall buckets leave every image as it is when every wall is tested in every
// column: along the shipped worlds' routes, and from the hard poses (a hand's breadth from a
// wall's end, on a wall's line beyond its end, on a wall itself).
TEST(Renderer, WallCullingLeavesTheImageAsItWas) {
  for (const char* name : {"mezzanine", "home"}) {
    World w = loadWorld(findWorld(name).value()).value();
    Renderer r(w, buildTextures(w, nullptr).value());
    for (double yaw : {0.0, 90.0, 180.0, -90.0}) {
      CameraModel cam;
      cam.width = 160, cam.height = 120, cam.yaw_deg = yaw, cam.roll_deg = 1.5;
      cam.pitch_deg = -2;
      r.addCamera(cam);
    }
    std::vector<BodyPose> poses;
    Walker walker(w.routes.front(), WalkerParams{}, 3);
    for (int i = 0; i < 400 && !walker.state().done; ++i) {
      const BodyPose p = walker.step(0.25).pose;
      if (i % 8 == 0) poses.push_back(p);
    }
    for (size_t i = 0; i < w.walls.size(); i += 11) {
      const Wall& s = w.walls[i];
      const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y, len = std::hypot(ex, ey);
      if (len < 1e-3) continue;
      const double ux = ex / len, uy = ey / len;
      poses.push_back({s.a.x - 0.05 * uy - 0.05 * ux, s.a.y + 0.05 * ux - 0.05 * uy, 0.3, 0});
      poses.push_back({s.b.x + 0.5 * ux, s.b.y + 0.5 * uy, 1.1, 0});   // on its line
      poses.push_back({s.a.x + 0.5 * ex, s.a.y + 0.5 * ey, -2.0, 0});  // on the wall
    }
    std::vector<uint8_t> on(160 * 120), off(160 * 120);
    size_t differing = 0, compared = 0;
    for (const BodyPose& p : poses)
      for (int c = 0; c < 4; ++c) {
        r.setWallCulling(true);
        r.render(c, p, on.data(), 160);
        r.setWallCulling(false);
        r.render(c, p, off.data(), 160);
        differing += on != off ? 1 : 0;
        ++compared;
      }
    EXPECT_GT(compared, 150u) << name;
    EXPECT_EQ(differing, 0u) << name << ": images that differ, of " << compared;
  }
}
