#include "sensor.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace bodynav::sim {

namespace {
constexpr size_t kNoiseTable = 1u << 20;
}

Sensor::Sensor(const SensorParams& p, uint64_t seed, size_t cameras)
    : p_(p), rng_(seed * 0x9E3779B97F4A7C15ull + 17), gain_(cameras, 1.0) {
  std::normal_distribution<double> N(0.0, p.noise_sigma);
  noise_.resize(kNoiseTable);
  for (auto& n : noise_) n = static_cast<int8_t>(std::clamp(std::lround(N(rng_)), -127L, 127L));
}

float Sensor::nextGain(size_t camera, double dt_s) {
  std::normal_distribution<double> N(0.0, p_.exposure_drift_per_s * std::sqrt(std::max(dt_s, 0.0)));
  double& g = gain_[camera];
  // Mean-reverting so the gain wanders but comes back, like an auto-exposure loop.
  g += N(rng_) + 0.05 * (1.0 - g) * dt_s * 10.0;
  g = std::clamp(g, p_.gain_min, p_.gain_max);
  return static_cast<float>(g);
}

void Sensor::apply(size_t, uint8_t* img, int width, int height, int stride, double yaw_rate,
                   double pixel_angle) {
  if (p_.motion_blur) {
    const int len = static_cast<int>(std::fabs(yaw_rate) * p_.exposure_ms * 1e-3 / pixel_angle);
    if (len >= 2) {
      cv::Mat m(height, width, CV_8UC1, img, static_cast<size_t>(stride));
      cv::blur(m, m, cv::Size(len | 1, 1));
    }
  }
  if (p_.noise_sigma <= 0) return;
  std::uniform_int_distribution<size_t> U(0, kNoiseTable - 1);
  size_t k = U(rng_);
  for (int v = 0; v < height; ++v) {
    uint8_t* row = img + static_cast<size_t>(v) * stride;
    for (int u = 0; u < width; ++u) {
      const int x = row[u] + noise_[k];
      k = (k + 1) & (kNoiseTable - 1);
      row[u] = static_cast<uint8_t>(x < 0 ? 0 : (x > 255 ? 255 : x));
    }
    k = (k + 7919) & (kNoiseTable - 1);  // decorrelate rows
  }
}

}  // namespace bodynav::sim
