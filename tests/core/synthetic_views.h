// Synthetic views for the guidance tests and benchmarks: random places over a flat 4-camera rig
// (cameras 90° apart, 0.15° a pixel), seen again with a few bits flipped and some features lost.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "core/features.h"
#include "core/rig_model.h"

namespace bodynav::synthetic {

// A place: 200 random descriptors spread over 4 cameras.
inline core::FeatureSet place(std::mt19937& rng) {
  core::FeatureSet f(core::DescriptorKind::Orb, 200);
  for (int i = 0; i < 200; ++i) {
    uint8_t d[32];
    for (auto& b : d) b = static_cast<uint8_t>(rng());
    core::Feature ft;
    ft.x = static_cast<float>(rng() % 640);
    ft.y = static_cast<float>(rng() % 480);
    ft.camera = static_cast<uint8_t>(i % 4);
    ft.response = static_cast<float>(rng() % 100);
    f.push(ft, d);
  }
  return f;
}

// The same place seen again: most features back with a few flipped bits, some lost.
inline core::FeatureSet revisit(const core::FeatureSet& p, std::mt19937& rng, double keep) {
  core::FeatureSet f(core::DescriptorKind::Orb, p.size());
  std::uniform_real_distribution<double> U(0, 1);
  for (size_t i = 0; i < p.size(); ++i) {
    if (U(rng) > keep) continue;
    uint8_t d[32];
    std::copy(p.orb(i), p.orb(i) + 32, d);
    for (int k = 0; k < 6; ++k) d[rng() % 32] ^= static_cast<uint8_t>(1u << (rng() % 8));
    f.push(p.feature(i), d);
  }
  return f;
}

inline core::RigModel flatRig() {
  core::RigModel r;
  for (double yaw : {0.0, 90.0, 180.0, -90.0}) r.cameras.push_back({yaw, -0.15, 320, 640, 480});
  return r;
}

// Landmarks (x, y) seen from a pose (yaw counter-clockwise from +x): features on the flat rig's
// cameras.
inline core::FeatureSet viewFrom(const std::vector<std::pair<double, double>>& lm, double px,
                                 double py, double yaw_deg) {
  core::FeatureSet f(core::DescriptorKind::Orb, lm.size());
  const core::RigModel rig = flatRig();
  for (const auto& [lx, ly] : lm) {
    const double b = core::wrapDeg(std::atan2(ly - py, lx - px) * 180 / M_PI - yaw_deg);
    size_t cam = 0;
    for (size_t c = 1; c < rig.cameras.size(); ++c)
      if (std::fabs(core::wrapDeg(b - rig.cameras[c].theta_deg)) <
          std::fabs(core::wrapDeg(b - rig.cameras[cam].theta_deg)))
        cam = c;
    core::Feature ft;
    ft.camera = static_cast<uint8_t>(cam);
    ft.x =
        static_cast<float>(rig.cameras[cam].cx_px + core::wrapDeg(b - rig.cameras[cam].theta_deg) /
                                                        rig.cameras[cam].k_deg_per_px);
    ft.y = 240;
    uint8_t d[32] = {0};
    f.push(ft, d);
  }
  return f;
}

}  // namespace bodynav::synthetic
