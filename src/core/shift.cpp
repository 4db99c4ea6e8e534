#include "shift.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bodynav::core {

namespace {

// The densest window [v[i], v[i] + width] over sorted values: returns {count, first index}.
// A histogram whose bin slides to where the votes are, so a peak never straddles two bins.
std::pair<int, size_t> densestWindow(const std::vector<float>& v, float width) {
  int best = 0;
  size_t best_i = 0;
  size_t j = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    if (j < i) j = i;
    while (j < v.size() && v[j] - v[i] <= width) ++j;
    const int n = static_cast<int>(j - i);
    if (n > best) {
      best = n;
      best_i = i;
    }
  }
  return {best, best_i};
}

}  // namespace

ShiftEstimate voteShift(const std::vector<float>& dx, const std::vector<float>& dy,
                        const ShiftParams& p) {
  ShiftEstimate e;
  const bool use_dy = !dy.empty() && std::isfinite(p.max_abs_dy);
  std::vector<float> v;
  v.reserve(dx.size());
  for (size_t i = 0; i < dx.size(); ++i) {
    if (!std::isfinite(dx[i]) || std::fabs(dx[i]) > p.max_abs_dx) continue;
    if (use_dy && i < dy.size() && !(std::fabs(dy[i]) <= p.max_abs_dy)) continue;
    v.push_back(dx[i]);
  }
  e.used = static_cast<int>(v.size());
  if (v.empty()) return e;
  std::sort(v.begin(), v.end());

  const float bin = std::max(p.bin_px, 1e-6f);
  const float refine = p.refine_px > 0 ? p.refine_px : bin;
  const auto [peak, first] = densestWindow(v, bin);

  // Start at the median of the peak window, then mean-shift inside ±refine to the sub-pixel mean.
  double c = v[first + static_cast<size_t>(peak) / 2];
  int votes = 0;
  for (int it = 0; it < 5; ++it) {
    const auto lo = std::lower_bound(v.begin(), v.end(), static_cast<float>(c - refine));
    const auto hi = std::upper_bound(v.begin(), v.end(), static_cast<float>(c + refine));
    votes = static_cast<int>(hi - lo);
    if (votes == 0) break;
    double sum = 0;
    for (auto q = lo; q != hi; ++q) sum += *q;
    const double next = sum / votes;
    const bool done = std::fabs(next - c) < 1e-3;
    c = next;
    if (done) break;
  }

  // The best rival: the densest window among the offsets clear of this peak.
  std::vector<float> rest;
  rest.reserve(v.size());
  for (float x : v)
    if (std::fabs(x - c) > refine + bin) rest.push_back(x);
  const int rival = densestWindow(rest, bin).first;

  e.shift_px = c;
  e.votes = votes;
  e.confidence = std::clamp(static_cast<double>(peak - rival) / e.used, 0.0, 1.0);
  e.valid = votes >= p.min_votes;
  return e;
}

BODYNAV_POPCNT_CLONES
void matchForShift(const FeatureSet& a, const FeatureSet& b, const ShiftMatchParams& p,
                   std::vector<Match>& out) {
  out.clear();
  if (a.size() == 0 || b.size() == 0 || a.kind() != b.kind()) return;
  const bool orb = a.kind() == DescriptorKind::Orb;
  auto dist = [&](size_t i, size_t j) -> float {
    if (orb) return static_cast<float>(hamming32(a.orb(i), b.orb(j)));
    const float* x = a.sift(i);
    const float* y = b.sift(j);
    float d = 0;
    for (size_t k = 0; k < FeatureSet::kSiftDims; ++k) {
      const float t = x[k] - y[k];
      d += t * t;
    }
    return std::sqrt(d);
  };
  constexpr float kInf = std::numeric_limits<float>::infinity();
  // For each feature of b, its nearest feature of a in the band (for the mutual check).
  std::vector<float> best_b(b.size(), kInf);
  std::vector<uint32_t> arg_b(b.size(), 0);
  for (size_t i = 0; i < a.size(); ++i) {
    const Feature& fa = a.feature(i);
    float best = kInf, second = kInf;
    uint32_t bi = 0;
    for (size_t j = 0; j < b.size(); ++j) {
      const Feature& fb = b.feature(j);
      if (fb.camera != fa.camera || !(std::fabs(fb.y - fa.y) <= p.max_abs_dy)) continue;
      const float d = dist(i, j);
      if (d < best) {
        second = best;
        best = d;
        bi = static_cast<uint32_t>(j);
      } else if (d < second) {
        second = d;
      }
      if (d < best_b[j]) {
        best_b[j] = d;
        arg_b[j] = static_cast<uint32_t>(i);
      }
    }
    if (best == kInf || best > p.max_distance) continue;
    if (p.ratio < 1.0f && !(best < p.ratio * second)) continue;
    out.push_back({static_cast<uint32_t>(i), bi, best});
  }
  size_t n = 0;
  for (const Match& m : out)
    if (arg_b[m.b] == m.a) out[n++] = m;
  out.resize(n);
}

ShiftEstimate estimateShift(const FeatureSet& a, const FeatureSet& b,
                            const std::vector<Match>& matches, const ShiftParams& p) {
  std::vector<float> dx, dy;
  dx.reserve(matches.size());
  dy.reserve(matches.size());
  for (const Match& m : matches) {
    if (m.a >= a.size() || m.b >= b.size()) continue;
    const Feature& fa = a.feature(m.a);
    const Feature& fb = b.feature(m.b);
    if (fa.camera != fb.camera) continue;
    if (p.camera >= 0 && fa.camera != p.camera) continue;
    dx.push_back(fb.x - fa.x);
    dy.push_back(fb.y - fa.y);
  }
  return voteShift(dx, dy, p);
}

}  // namespace bodynav::core
