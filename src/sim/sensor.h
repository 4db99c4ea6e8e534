// Camera sensor effects on a rendered frame: slow exposure drift (auto-exposure hunting), Gaussian
// read noise and optional horizontal motion blur while the body turns. Deterministic from a seed.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace bodynav::sim {

struct SensorParams {
  double noise_sigma = 2.0;            // grey levels
  double exposure_drift_per_s = 0.04;  // std of the gain's random walk per second
  double gain_min = 0.75, gain_max = 1.3;
  bool motion_blur = false;
  double exposure_ms = 12.0;  // blur length = yaw rate × exposure
};

class Sensor {
 public:
  Sensor(const SensorParams& p, uint64_t seed, size_t cameras);
  // The exposure gain of a camera after dt seconds (a bounded random walk).
  float nextGain(size_t camera, double dt_s);
  // Adds read noise and, if enabled, blur for a body turning at yaw_rate (rad/s).
  void apply(size_t camera, uint8_t* img, int width, int height, int stride, double yaw_rate_rad_s,
             double pixel_angle_rad);
  const SensorParams& params() const { return p_; }

 private:
  SensorParams p_;
  std::mt19937_64 rng_;
  std::vector<double> gain_;
  std::vector<int8_t> noise_;  // precomputed N(0, sigma) samples, read from a random offset
  std::vector<uint8_t> blur_tmp_;
};

}  // namespace bodynav::sim
