// Ray-casting renderer: pinhole grey views of a world from a camera worn on the body.
//
// The floor plan is 2-D with wall heights, so every view ray's horizontal direction decides which
// walls it can meet. Rays are grouped by that direction into a 360° "panorama" of columns
// (kColumns around the circle); each column is cast once per frame against the walls, and every
// pixel then only looks up its column's hit list and its own elevation. Per-pixel directions and
// texture levels are tabulated once per camera model, so a frame does no trigonometry per pixel.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "texture.h"
#include "world.h"

namespace bodynav::sim {

// One camera as mounted on the body. Body frame: x forward, y left, z up; yaw positive to the left.
struct CameraModel {
  int width = 640;
  int height = 480;
  double hfov_deg = 90;
  double yaw_deg = 0;     // mounting azimuth relative to the body's forward direction
  double pitch_deg = 0;   // positive = looking up
  double roll_deg = 0;    // positive = clockwise seen from behind the camera
  double height_m = 1.4;  // above the floor
  // The body bearing (degrees, left positive) that pixel column x sees on the horizon, pitch
  // and roll left out: the pinhole's yaw − atan((x − width/2) / f). Ground truth for the
  // learned bearing model (core::CameraBearing), for evaluation only.
  double bearingDeg(double x) const {
    const double f = (width / 2.0) / std::tan(hfov_deg * M_PI / 360.0);
    return yaw_deg - std::atan((x - width / 2.0) / f) * 180.0 / M_PI;
  }
};

// Where the body is: position, heading (counter-clockwise from world +x) and a vertical bob.
struct BodyPose {
  double x_m = 0, y_m = 0;
  double yaw_rad = 0;
  double bob_m = 0;
};

struct WallHit {
  double distance_m = 0;
  int wall = -1;
};

class Renderer {
 public:
  static constexpr int kColumns = 8192;
  static constexpr int kMaxHits = 8;

  Renderer(const World& world, std::vector<Texture> textures);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Tabulates a camera's per-pixel rays; returns its id for render().
  int addCamera(const CameraModel& cam);
  const CameraModel& camera(int id) const;

  // Renders camera `id` at `pose` into out (width × height, row stride in bytes). `gain` scales the
  // exposure (1 = nominal). Noise and blur are the caller's (see sensor.h).
  void render(int id, const BodyPose& pose, uint8_t* out, int stride, float gain = 1.0f);
  // Each column's ray is tested only against the walls whose arc, seen from the pose, holds it
  // (on by default); off, against every wall. The image is the same either way.
  void setWallCulling(bool on);

  // The nearest wall (of any height) along a horizontal ray, for tests and the plan drawing.
  WallHit castRay(double x_m, double y_m, double angle_rad) const;
  const World& world() const { return world_; }
  const std::vector<Texture>& textures() const { return textures_; }

 private:
  struct Impl;
  const World& world_;
  std::vector<Texture> textures_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bodynav::sim
