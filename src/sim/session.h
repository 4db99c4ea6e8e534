// One simulated world run: the world, its textures and renderer, the true (drawn) rig, the sensor
// model, and the body pose that whoever drives the simulation (a walker, a simulated person) sets.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bodynav/common/result.h"
#include "renderer.h"
#include "rig.h"
#include "sensor.h"
#include "world.h"

namespace bodynav::sim {

struct SessionSettings {
  std::string world = "home";  // name or path
  std::string route;           // empty = the world's first route
  uint64_t seed = 1;
  SensorParams sensor;
  RigPerturbation perturbation;
};

class Session {
 public:
  static Result<std::unique_ptr<Session>> create(const SessionSettings& s,
                                                 const std::vector<CameraModel>& nominal);
  const World& world() const { return *world_; }
  Renderer& renderer() { return *renderer_; }
  Sensor& sensor() { return *sensor_; }
  const SessionSettings& settings() const { return settings_; }
  const std::vector<CameraModel>& nominalRig() const { return nominal_; }
  const std::vector<CameraModel>& trueRig() const { return truth_; }  // ground truth: sim only
  const std::vector<std::string>& missingPhotos() const { return missing_; }
  const Route& route() const { return *route_; }

  // The body's current pose and turn rate, set by the driver before each capture.
  BodyPose pose;
  double yaw_rate_rad_s = 0;

 private:
  Session() = default;
  SessionSettings settings_;
  std::unique_ptr<World> world_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<Sensor> sensor_;
  std::vector<CameraModel> nominal_, truth_;
  std::vector<std::string> missing_;
  const Route* route_ = nullptr;
};

}  // namespace bodynav::sim
