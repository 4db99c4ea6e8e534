// What the unit knows about its own (uncalibrated) camera rig, all learned from one rotate-in-place
// recording: the match matrix H and each camera's horizontal pixel-to-bearing model.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace bodynav::core {

// An angle in degrees into [-180, 180). Within a turn or two of the range it is a subtraction or
// an addition, not std::fmod: the same value bit for bit (fmod's result is exact, and so is the
// subtraction, its result being representable), at a fraction of the cost in the per-match loops
// (WrapDeg.IsFmodsValueBitForBit; bench_features: BM_HomingConeJoint).
inline double wrapDeg(double a) {
  double y = a + 180.0;
  if (y >= 0.0 && y < 360.0) {
  } else if (y >= 360.0 && y < 720.0) {
    y -= 360.0;
  } else if (y < 0.0 && y >= -360.0) {
    y += 360.0;
  } else {
    y = std::fmod(y, 360.0);
    if (y < 0) y += 360.0;
  }
  return y - 180.0;
}

// Bearing of a pixel column in the body frame, degrees, counter-clockwise (left) positive:
// bearing = theta_deg + k_deg_per_px · (x − cx_px) + lens(s), s = (x − cx_px) / (width / 2),
// lens(s) = c2 s² + c3 s³ + c4 s⁴ + c5 s⁵ (degrees; all 0: linear, as a 360° or an equidistant
// fisheye camera is). k is negative (x grows to the right). A rectilinear lens is not linear: a
// 90° pinhole camera's bearing is atan(s). A line fitted to it was 5° off at the edges, and the
// rotations it measured between frames were 10% too small at the centre and up to 70% too large
// at the edges, so the rotation tracked while walking drifted with every turn (office-loop: 70°
// in 15 s of a person swaying ±9° a frame).
struct CameraBearing {
  static constexpr double kMaxLensDeg = 90;  // what a rig or map file may hold per lens term
  double theta_deg = 0;
  double k_deg_per_px = 0;
  double cx_px = 0;
  int width = 0, height = 0;
  double lens_deg[4] = {0, 0, 0, 0};  // c2, c3, c4, c5
  bool linear() const {
    return lens_deg[0] == 0 && lens_deg[1] == 0 && lens_deg[2] == 0 && lens_deg[3] == 0;
  }
  double bearingDeg(double x) const {
    const double u = x - cx_px;
    double b = theta_deg + k_deg_per_px * u;
    if (width > 0 && !linear()) {
      const double q = u / (0.5 * width);
      b += q * q * (lens_deg[0] + q * (lens_deg[1] + q * (lens_deg[2] + q * lens_deg[3])));
    }
    return b;
  }
  // d bearing / dx at column x (deg per pixel).
  double slopeDegPerPx(double x) const {
    double d = k_deg_per_px;
    if (width > 0 && !linear()) {
      const double h = 0.5 * width, q = (x - cx_px) / h;
      d += q *
           (2 * lens_deg[0] + q * (3 * lens_deg[1] + q * (4 * lens_deg[2] + q * 5 * lens_deg[3]))) /
           h;
    }
    return d;
  }
  // The column that sees `bearing_deg` (the inverse; may fall outside the image).
  double columnOf(double bearing_deg) const {
    double x = cx_px + wrapDeg(bearing_deg - theta_deg) / k_deg_per_px;
    // Newton from the linear guess, only near the image (the polynomial holds only on it).
    if (linear() || x < -0.25 * width || x > 1.25 * width) return x;
    for (int it = 0; it < 6; ++it) {
      const double d = slopeDegPerPx(x);
      if (!(d < 0)) break;  // left the monotonic part
      const double step = wrapDeg(bearingDeg(x) - bearing_deg) / d;
      x -= step;
      if (std::fabs(step) < 1e-3) break;
    }
    return x;
  }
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

}  // namespace bodynav::core
