// What the unit knows about its own (uncalibrated) camera rig, all learned from one rotate-in-place
// recording: the match matrix H and each camera's horizontal pixel-to-bearing model.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace bodynav::core {

// Bearing of a pixel column in the body frame, degrees, counter-clockwise (left) positive:
// bearing = theta_deg + k_deg_per_px · (x − cx_px). k is negative (x grows to the right).
struct CameraBearing {
  double theta_deg = 0;
  double k_deg_per_px = 0;
  double cx_px = 0;
  int width = 0, height = 0;
  double bearingDeg(double x) const { return theta_deg + k_deg_per_px * (x - cx_px); }
};

struct RigModel {
  std::vector<CameraBearing> cameras;
  // H[i][j]: the user rotation (deg) when a feature seen now on camera i matches one seen before
  // on camera j (coarse, per camera pair); -1000 where no pair was observed.
  std::vector<std::vector<double>> H;
  double antisymmetry_error_deg = 0;  // mean |H(i,j) + H(j,i)|
  double circular_error_deg = 0;      // |Σ_i H(i, i+1 mod n)| (mod 360)
  size_t matches_used = 0;
  bool valid() const { return !cameras.empty(); }
};

inline double wrapDeg(double a) {
  a = std::fmod(a + 180.0, 360.0);
  if (a < 0) a += 360.0;
  return a - 180.0;
}

}  // namespace bodynav::core
