// A simulated building: a 2-D floor plan with wall heights and textures, lights, routes and places.
//
// World files are YAML (src/sim/worlds/<name>.yaml); see worlds/README.md for the format.
// Coordinates are metres in the world frame (x east, y north); yaw is counter-clockwise from +x.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "bodynav/common/result.h"

namespace bodynav::sim {

struct Vec2 {
  double x = 0, y = 0;
};

// An angle in radians wrapped into (-π, π].
inline double wrapPi(double a) {
  a = std::fmod(a + M_PI, 2 * M_PI);
  if (a <= 0) a += 2 * M_PI;
  return a - M_PI;
}

struct TextureSpec {
  std::string name;
  std::string photo;              // file name looked up in the texture search path; empty = none
  double crop[4] = {0, 0, 1, 1};  // x, y, w, h as fractions of the photo
  double width_m = 2.0;           // one tile covers width_m × height_m of surface
  double height_m = 2.0;
  double contrast = 1.0;    // around the mean
  double brightness = 1.0;  // gain on the mean
  int plain = -1;           // >= 0: a flat grey level instead of a photo
  double noise = 0.0;       // grey-level std of fine procedural grain added to the surface
  std::string procedural;   // fallback pattern when the photo is missing: blobs|bricks|tiles|grain
};

struct Wall {
  Vec2 a, b;
  double height_m = 2.6;
  int texture = 0;        // index into World::textures
  double u_offset_m = 0;  // texture offset along the wall, so equal textures differ between walls
  int obstacle = -1;      // closed polygon id (furniture, pillar) or -1 for a plain wall
};

struct Light {
  Vec2 at;
  double intensity = 0.5;
  double radius_m = 5.0;
};

struct Route {
  enum class Kind { Path, Spin };
  std::string name;
  Kind kind = Kind::Path;
  std::vector<Vec2> points;  // Path: the polyline walked
  Vec2 at;                   // Spin: where the person turns in place
  double turns = 2.0;        // Spin: number of full turns
  double start_yaw_deg = 0;  // Spin: initial heading
  double length() const;
};

struct Place {
  std::string name;
  Vec2 at;
};

struct World {
  std::string name;
  std::string description;
  std::string file;
  double ceiling_height_m = 2.6;
  int floor_texture = 0;
  int ceiling_texture = 0;
  double ambient = 0.6;
  std::vector<Light> lights;
  std::vector<TextureSpec> textures;
  std::vector<Wall> walls;
  int obstacle_count = 0;
  std::vector<Route> routes;
  std::vector<Place> places;
  Vec2 min, max;  // bounds of all walls

  const Route* route(const std::string& name) const;  // nullptr if none
  std::string routeNames() const;
};

// Loads and validates a world file; errors name file, line and key.
Result<World> loadWorld(const std::string& path);
// Finds a world by name (or takes a path ending in .yaml): $BODYNAV_WORLDS, the installed share
// folder, then the source tree.
Result<std::string> findWorld(const std::string& name_or_path);
std::vector<std::string> worldSearchPath();

// Nearest wall hit of a segment a→b (for walkers that stop at walls); returns false if none.
bool segmentHitsWall(const World& w, Vec2 a, Vec2 b, double min_height_m = 0.0);
// Distance from p to the nearest wall at least min_height_m tall (infinity when none).
double wallClearance(const World& w, Vec2 p, double min_height_m = 0.0);
// The same distance, and the nearest wall's point nearest to p (p itself when there is none).
double nearestWallPoint(const World& w, Vec2 p, double min_height_m, Vec2& nearest);

}  // namespace bodynav::sim
