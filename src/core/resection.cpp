#include "resection.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace bodynav::core {

namespace {
struct V2 {
  double x = 0, y = 0;
};
V2 unit(double deg) {
  return {std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180)};
}
double cross(V2 a, V2 b) {
  return a.x * b.y - a.y * b.x;
}
double bearing(V2 v) {
  return std::atan2(v.y, v.x) * 180 / M_PI;
}

struct Near {
  V2 at;           // the landmark, in the node's frame
  double now_deg;  // its bearing in the view (body frame)
};
struct Far {
  double dir_deg;  // its direction, in the node's frame
  double now_deg;
};

struct Fit {
  int inliers = -1, near = 0;
  double gamma = 0;
  V2 c;
};

// The inliers of the pose (gamma, c).
Fit score(const std::vector<Near>& nr, const std::vector<Far>& fr, double gamma, V2 c, double tau) {
  Fit f;
  f.gamma = gamma, f.c = c, f.inliers = 0;
  for (const auto& l : nr)
    if (std::fabs(wrapDeg(bearing({l.at.x - c.x, l.at.y - c.y}) - gamma - l.now_deg)) <= tau)
      ++f.inliers, ++f.near;
  for (const auto& l : fr)
    if (std::fabs(wrapDeg(l.dir_deg - gamma - l.now_deg)) <= tau) ++f.inliers;
  return f;
}

// The best position under rotation gamma from the sampled pairs of near landmarks (each pair's
// two lines of sight meet at it).
Fit bestAt(const std::vector<Near>& nr, const std::vector<Far>& fr,
           const std::vector<std::pair<int, int>>& pairs, double gamma, double tau) {
  Fit best;
  const double min_sin = std::sin(5.0 * M_PI / 180);
  for (const auto& [k, l] : pairs) {
    const V2 wk = unit(nr[k].now_deg + gamma), wl = unit(nr[l].now_deg + gamma);
    const double den = cross(wk, wl);
    if (std::fabs(den) < min_sin) continue;
    const V2 d{nr[k].at.x - nr[l].at.x, nr[k].at.y - nr[l].at.y};
    const double sk = cross(d, wl) / den, sl = cross(d, wk) / den;
    if (sk <= 0 || sl <= 0) continue;
    const Fit f = score(nr, fr, gamma, {nr[k].at.x - sk * wk.x, nr[k].at.y - sk * wk.y}, tau);
    if (f.inliers > best.inliers) best = f;
  }
  return best;
}
}  // namespace

Resection resect(const RigModel& rig, const FeatureSet& now, const FeatureSet& node,
                 const FeatureSet& neighbour, const std::vector<Match>& now_to_node,
                 const std::vector<Match>& node_to_neighbour, double neighbour_bearing_deg,
                 double neighbour_rotation_deg, const ResectionParams& p) {
  Resection r;
  const size_t nc = rig.cameras.size();
  // The neighbour's feature for each of the node's.
  thread_local std::vector<int> other;
  other.assign(node.size(), -1);
  for (const auto& m : node_to_neighbour)
    if (m.a < other.size()) other[m.a] = static_cast<int>(m.b);
  // Triangulated in the node's frame, the neighbour's spot at unit distance.
  thread_local std::vector<Near> nr;
  thread_local std::vector<Far> fr;
  nr.clear(), fr.clear();
  const V2 P = unit(neighbour_bearing_deg);
  const double min_sin = std::sin(p.min_triangulation_deg * M_PI / 180);
  for (const auto& m : now_to_node) {
    if (m.b >= node.size() || other[m.b] < 0) continue;
    const Feature& fn = now.feature(m.a);
    const Feature& fi = node.feature(m.b);
    const Feature& fj = neighbour.feature(static_cast<uint32_t>(other[m.b]));
    if (fn.camera >= nc || fi.camera >= nc || fj.camera >= nc) continue;
    const double bn = rig.cameras[fn.camera].bearingDeg(fn.x);
    const double bi = rig.cameras[fi.camera].bearingDeg(fi.x);
    const double bj = rig.cameras[fj.camera].bearingDeg(fj.x) + neighbour_rotation_deg;
    const V2 u1 = unit(bi), u2 = unit(bj);
    const double den = cross(u1, u2);
    if (std::fabs(den) < min_sin) {
      // Rays (nearly) parallel: far, when both views see it the same way round.
      if (std::fabs(wrapDeg(bi - bj)) < 10) fr.push_back({bi, bn});
      continue;
    }
    const double s = cross(P, u2) / den, t = cross(P, u1) / den;
    if (s <= 0 || t <= 0) continue;  // the rays meet behind a view: a false match
    if (s > 200) {
      fr.push_back({bi, bn});
      continue;
    }
    nr.push_back({{s * u1.x, s * u1.y}, bn});
  }
  r.landmarks = static_cast<int>(nr.size() + fr.size());
  if (nr.size() < 3) return r;
  // The same pairs under every rotation, so that the rotations' scores compare.
  std::mt19937_64 rng(p.seed);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(nr.size()) - 1);
  std::vector<std::pair<int, int>> pairs;
  for (int k = 0; k < p.pairs; ++k) {
    const int a = pick(rng), b = pick(rng);
    if (a != b) pairs.emplace_back(a, b);
  }
  Fit best;
  const double step = std::max(p.step_deg, 0.05);
  const int steps = static_cast<int>(std::floor(std::min(p.range_deg, 180.0) / step));
  for (int k = -steps; k <= steps; ++k) {
    const Fit f = bestAt(nr, fr, pairs, wrapDeg(p.gamma0_deg + k * step), p.inlier_deg);
    if (f.inliers > best.inliers) best = f;
  }
  if (best.inliers < 0) return r;
  // Finer round the best rotation.
  for (int k = -4; k <= 4; ++k) {
    const Fit f = bestAt(nr, fr, pairs, wrapDeg(best.gamma + k * step / 4), p.inlier_deg);
    if (f.inliers > best.inliers) best = f;
  }
  // The position by least squares over the near inliers' lines of sight (the rotation held).
  double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
  for (const auto& l : nr) {
    const V2 rel{l.at.x - best.c.x, l.at.y - best.c.y};
    if (std::fabs(wrapDeg(bearing(rel) - best.gamma - l.now_deg)) > p.inlier_deg) continue;
    const V2 w = unit(l.now_deg + best.gamma);
    const V2 n{-w.y, w.x};  // n · (c − L) = 0
    const double q = n.x * l.at.x + n.y * l.at.y;
    a11 += n.x * n.x, a12 += n.x * n.y, a22 += n.y * n.y, b1 += n.x * q, b2 += n.y * q;
  }
  const double det = a11 * a22 - a12 * a12;
  if (det > 1e-9) {
    const Fit f = score(nr, fr, best.gamma,
                        {(a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det}, p.inlier_deg);
    if (f.inliers >= best.inliers) best = f;
  }
  r.inliers = best.inliers;
  r.near_inliers = best.near;
  r.gamma_deg = wrapDeg(best.gamma);
  r.distance = std::hypot(best.c.x, best.c.y);
  r.direction_deg = wrapDeg(bearing({-best.c.x, -best.c.y}) - best.gamma);
  r.valid = best.near >= 3 && best.inliers >= 6;
  return r;
}

}  // namespace bodynav::core
