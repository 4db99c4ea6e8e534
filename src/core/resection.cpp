#include "core/resection.h"

#include <algorithm>
#include <cmath>

namespace bodynav::core {

namespace {

constexpr double kDeg = M_PI / 180.0;

// The least-squares place whose lines of sight (bearing beta_k through landmark k) pass nearest
// the landmarks, each line's perpendicular miss weighted by 1 / (its range)^2 from the place
// before (so the sum is about that of the squared bearing misses); false where the lines do not
// fix a place (all about parallel). `cond` gets the normal matrix's eigenvalue ratio.
bool solvePlace(const double* lx, const double* ly, const double* beta, const uint8_t* use,
                size_t n, double& px, double& py, double& cond, int passes) {
  bool have = false;
  for (int pass = 0; pass < passes; ++pass) {
    double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
    for (size_t k = 0; k < n; ++k) {
      if (!use[k]) continue;
      const double nx = -std::sin(beta[k]), ny = std::cos(beta[k]);
      double w = 1.0;
      if (have) w = 1.0 / std::max(0.01, (lx[k] - px) * (lx[k] - px) + (ly[k] - py) * (ly[k] - py));
      const double c = nx * lx[k] + ny * ly[k];
      a11 += w * nx * nx, a12 += w * nx * ny, a22 += w * ny * ny;
      b1 += w * nx * c, b2 += w * ny * c;
    }
    const double det = a11 * a22 - a12 * a12;
    const double tr = a11 + a22;
    if (tr <= 0) return false;
    const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
    const double lmax = 0.5 * tr + disc, lmin = 0.5 * tr - disc;
    cond = lmax > 0 ? lmin / lmax : 0;
    if (cond < 1e-6) return false;
    px = (a22 * b1 - a12 * b2) / det;
    py = (a11 * b2 - a12 * b1) / det;
    have = true;
  }
  return have;
}

double wrapRad(double a) {
  return a - 2 * M_PI * std::floor((a + M_PI) / (2 * M_PI));
}

}  // namespace

void triangulateEdge(const RigModel& rig, const FeatureSet& node, const FeatureSet& neighbour,
                     const std::vector<Match>& matches, double departure_deg, double rotation_deg,
                     double min_angle_deg, double max_range, std::vector<EdgeLandmark>& out) {
  out.clear();
  const double tx = std::cos(departure_deg * kDeg), ty = std::sin(departure_deg * kDeg);
  const double min_sin = std::sin(std::clamp(min_angle_deg, 0.0, 89.0) * kDeg);
  const size_t cams = rig.cameras.size();
  for (const Match& m : matches) {
    const Feature& fa = node.feature(m.a);
    const Feature& fb = neighbour.feature(m.b);
    if (fa.camera >= cams || fb.camera >= cams) continue;
    const double a = rig.cameras[fa.camera].bearingDeg(fa.x) * kDeg;
    const double b = (rig.cameras[fb.camera].bearingDeg(fb.x) + rotation_deg) * kDeg;
    const double ux = std::cos(a), uy = std::sin(a), vx = std::cos(b), vy = std::sin(b);
    // s·u − t·v = T, s, t > 0.
    const double det = vx * uy - ux * vy;
    if (std::fabs(det) < min_sin) continue;  // |u × v| is the sine of the angle they meet at
    const double s = (vx * ty - vy * tx) / det;
    const double t = (ux * ty - uy * tx) / det;
    if (s <= 0 || t <= 0 || s > max_range) continue;
    out.push_back({m.a, s * ux, s * uy});
  }
  std::sort(out.begin(), out.end(),
            [](const EdgeLandmark& x, const EdgeLandmark& y) { return x.feature < y.feature; });
  out.erase(std::unique(out.begin(), out.end(),
                        [](const EdgeLandmark& x, const EdgeLandmark& y) {
                          return x.feature == y.feature;
                        }),
            out.end());
}

double Resection::directionTo(double px, double py) const {
  return wrapRad(std::atan2(py - y, px - x) - gamma_deg * kDeg) / kDeg;
}

Resection resect(const RigModel& rig, const FeatureSet& now, const std::vector<Match>& matches,
                 const std::vector<EdgeLandmark>& lm, double gamma0_deg, double span_deg,
                 double inlier_deg, int min_inliers) {
  Resection r;
  // The landmarks seen now: their positions and their bearings in the body frame (bounded
  // scratch, reused).
  thread_local std::vector<double> lx, ly, phi, beta, res;
  thread_local std::vector<uint8_t> use;
  lx.clear(), ly.clear(), phi.clear();
  const size_t cams = rig.cameras.size();
  for (const Match& m : matches) {
    auto it = std::lower_bound(lm.begin(), lm.end(), m.b,
                               [](const EdgeLandmark& e, uint32_t f) { return e.feature < f; });
    if (it == lm.end() || it->feature != m.b) continue;
    const Feature& f = now.feature(m.a);
    if (f.camera >= cams) continue;
    lx.push_back(it->x), ly.push_back(it->y);
    phi.push_back(rig.cameras[f.camera].bearingDeg(f.x) * kDeg);
  }
  const size_t n = lx.size();
  r.landmarks = static_cast<int>(n);
  if (static_cast<int>(n) < min_inliers) return r;
  beta.resize(n), res.resize(n), use.assign(n, 1);
  const double cut = inlier_deg * kDeg;
  // Cost at one rotation: the place from every landmark, then from those it explains.
  auto evaluate = [&](double theta, double& px, double& py, double& cond, int& inl) {
    for (size_t k = 0; k < n; ++k) beta[k] = phi[k] + theta;
    std::fill(use.begin(), use.end(), 1);
    if (!solvePlace(lx.data(), ly.data(), beta.data(), use.data(), n, px, py, cond, 2)) return 1e30;
    for (int round = 0; round < 2; ++round) {
      inl = 0;
      for (size_t k = 0; k < n; ++k) {
        res[k] = std::fabs(wrapRad(std::atan2(ly[k] - py, lx[k] - px) - beta[k]));
        use[k] = res[k] <= 2 * cut;
        inl += res[k] <= cut;
      }
      if (round == 1 || inl < 3) break;
      double qx = px, qy = py, qc = cond;
      if (!solvePlace(lx.data(), ly.data(), beta.data(), use.data(), n, qx, qy, qc, 2)) break;
      px = qx, py = qy, cond = qc;
    }
    double cost = 0;
    for (size_t k = 0; k < n; ++k) cost += std::min(res[k] * res[k], cut * cut);
    return cost;
  };
  double best = 1e30, best_theta = gamma0_deg * kDeg;
  const double step = 0.5 * kDeg;
  const int steps = static_cast<int>(std::ceil(span_deg / 0.5));
  for (int i = -steps; i <= steps; ++i) {
    const double theta = gamma0_deg * kDeg + i * step;
    double px = 0, py = 0, cond = 0;
    int inl = 0;
    const double c = evaluate(theta, px, py, cond, inl);
    if (c < best) best = c, best_theta = theta;
  }
  if (best >= 1e30) return r;
  // Refined in tenths of a degree about the best half-degree.
  double fine = best_theta;
  for (int i = -5; i <= 5; ++i) {
    const double theta = best_theta + i * 0.1 * kDeg;
    double px = 0, py = 0, cond = 0;
    int inl = 0;
    const double c = evaluate(theta, px, py, cond, inl);
    if (c < best) best = c, fine = theta;
  }
  double px = 0, py = 0, cond = 0;
  int inl = 0;
  evaluate(fine, px, py, cond, inl);
  r.x = px, r.y = py;
  r.gamma_deg = wrapRad(fine) / kDeg;
  r.inliers = inl;
  std::vector<double>& in_res = beta;  // (reused: the inliers' residuals)
  in_res.clear();
  for (size_t k = 0; k < n; ++k)
    if (res[k] <= cut) in_res.push_back(res[k]);
  if (!in_res.empty()) {
    std::nth_element(in_res.begin(), in_res.begin() + static_cast<long>(in_res.size() / 2),
                     in_res.end());
    r.residual_deg = in_res[in_res.size() / 2] / kDeg;
  }
  r.valid = inl >= min_inliers && 2 * inl >= static_cast<int>(n) && cond >= 0.02;
  return r;
}

}  // namespace bodynav::core
