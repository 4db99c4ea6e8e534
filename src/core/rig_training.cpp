#include "rig_training.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

namespace bodynav::core {

namespace {

struct Obs {
  uint8_t r, s;    // camera now (frame b), camera before (frame a)
  float xb, xa;    // pixel columns
  double eta_deg;  // body rotation from a to b
  uint32_t a, b;   // the frames
};

// Circular mean of a camera pair's rotations (the source's estimate of H(r, s)), each with its
// weight. One camera pair's matches spread over about ±FOV around the true value, so a narrow
// histogram peak would be noisy; instead the mean is taken again within ±90° of the previous
// mean, which drops mismatches from the far side of the circle.
double robustCircularMean(const std::vector<std::pair<double, double>>& v) {
  double mean = 0;
  for (int iter = 0; iter < 3; ++iter) {
    double sx = 0, sy = 0;
    for (const auto& [a, w] : v) {
      if (iter > 0 && std::fabs(wrapDeg(a - mean)) > 90.0) continue;
      sx += w * std::cos(a * M_PI / 180), sy += w * std::sin(a * M_PI / 180);
    }
    if (sx == 0 && sy == 0) break;
    mean = std::atan2(sy, sx) * 180 / M_PI;
  }
  return mean;
}

// The upper median of a non-empty v (reorders it).
double median(std::vector<double>& v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// The source's match matrix: H(r, s) is the circular mean of the rotations of camera pair
// (r, s)'s matches; with its antisymmetry and circular-equality errors.
// `span` (when not empty): each frame's share of the turn, which weighs its matches: frames
// come evenly in time, and where the pace was slow they crowd one part of the turn.
void coarseMatchMatrix(const std::vector<Obs>& obs, size_t N, const std::vector<double>& span,
                       RigModel& rig) {
  rig.H.assign(N, std::vector<double>(N, -1000.0));
  std::vector<std::vector<std::vector<std::pair<double, double>>>> per(
      N, std::vector<std::vector<std::pair<double, double>>>(N));
  for (const auto& o : obs)
    per[o.r][o.s].push_back({o.eta_deg, span.empty() ? 1.0 : span[o.a] * span[o.b]});
  for (size_t i = 0; i < N; ++i)
    for (size_t j = 0; j < N; ++j)
      if (per[i][j].size() >= 10) rig.H[i][j] = robustCircularMean(per[i][j]);
  // Neighbour cameras (by their pair counts) for the circular check: i → the camera that shares
  // the most matches with it in the positive rotation direction is simply i+1 in board order.
  double asym = 0;
  int asym_n = 0;
  for (size_t i = 0; i < N; ++i)
    for (size_t j = i + 1; j < N; ++j)
      if (rig.H[i][j] > -999 && rig.H[j][i] > -999) {
        asym += std::fabs(wrapDeg(rig.H[i][j] + rig.H[j][i]));
        ++asym_n;
      }
  rig.antisymmetry_error_deg = asym_n ? asym / asym_n : 0;
  double circ = 0;
  bool circ_ok = N >= 2;
  for (size_t i = 0; i < N; ++i) {
    const double h = rig.H[i][(i + 1) % N];
    if (h < -999) circ_ok = false;
    circ += h;
  }
  rig.circular_error_deg = circ_ok ? std::fabs(wrapDeg(circ)) : -1;
}

// The fine model (each camera's θ, k and lens terms) from the matches' rotations, started from
// the coarse H; false when the fit is singular. `used`: the matches in the last fit.
bool fitBearings(const std::vector<Obs>& obs, size_t N, const TrainingParams& p, RigModel& rig,
                 size_t& used) {
  // Fine model: θ_c (c ≥ 1), k_c and the lens terms c2..c5 of each camera (rig_model.h) by
  // robust linear least squares. Start from the coarse H along camera 0 and a 90° field of view
  // guess. k is solved as K = k · width/2 (degrees at the image edge), so that every unknown's
  // column is of order 1. Where the lens terms make a camera's model fold over (not monotonic
  // across its image: too few features at its edges), the fit is redone linear.
  for (size_t c = 0; c < N; ++c) {
    auto& cb = rig.cameras[c];
    cb.cx_px = cb.width / 2.0;
    if (cb.k_deg_per_px == 0) cb.k_deg_per_px = -90.0 / std::max(1, cb.width);
    if (c > 0 && rig.H[0][c] > -999) cb.theta_deg = rig.H[0][c];
    std::fill(std::begin(cb.lens_deg), std::end(cb.lens_deg), 0.0);
  }
  rig.cameras[0].theta_deg = 0;
  const std::vector<CameraBearing> start = rig.cameras;
  constexpr int kLens = 4;
  used = 0;
  std::vector<char> inlier(obs.size(), 1);
  for (int lens = p.lens ? 1 : 0; lens >= 0; --lens) {
    rig.cameras = start;
    const int per = lens ? 1 + kLens : 1;  // unknowns per camera besides θ
    const int U = static_cast<int>(N) - 1 + per * static_cast<int>(N);
    std::vector<double> row(static_cast<size_t>(U));
    std::vector<char> in_row(static_cast<size_t>(U), 0);
    std::vector<int> nz;
    for (int iter = 0; iter < 6; ++iter) {
      cv::Mat A = cv::Mat::zeros(U, U, CV_64F), bvec = cv::Mat::zeros(U, 1, CV_64F);
      const double tol = iter < 2 ? 30.0 : p.outlier_deg;
      used = 0;
      for (size_t q = 0; q < obs.size(); ++q) {
        const Obs& o = obs[q];
        const auto& cs = rig.cameras[o.s];
        const auto& cr = rig.cameras[o.r];
        const double pred = cs.bearingDeg(o.xa) - cr.bearingDeg(o.xb);
        const double res = wrapDeg(o.eta_deg - pred);
        inlier[q] = std::fabs(res) <= tol;
        if (!inlier[q]) continue;
        const double target = pred + res;  // η unwrapped next to the prediction
        // target = bearing_s(xa) − bearing_r(xb), each θ + K·q + c2·q² + … + c5·q⁵ (θ_0 = 0):
        // linear in the unknowns
        nz.clear();
        auto add = [&](int i, double v) {
          if (!in_row[static_cast<size_t>(i)]) in_row[static_cast<size_t>(i)] = 1, nz.push_back(i);
          row[static_cast<size_t>(i)] += v;
        };
        if (o.s > 0) add(o.s - 1, 1);
        if (o.r > 0) add(o.r - 1, -1);
        auto camera = [&](int c, double x, const CameraBearing& cb, double sign) {
          const double qx = (x - cb.cx_px) / (0.5 * cb.width);
          const int base = static_cast<int>(N) - 1 + per * c;
          add(base, sign * qx);
          double pw = qx;
          for (int l = 0; l < per - 1; ++l) add(base + 1 + l, sign * (pw *= qx));
        };
        camera(o.s, o.xa, cs, 1);
        camera(o.r, o.xb, cr, -1);
        for (int i : nz) {
          const double ri = row[static_cast<size_t>(i)];
          if (ri != 0) {
            for (int j : nz) A.at<double>(i, j) += ri * row[static_cast<size_t>(j)];
            bvec.at<double>(i) += ri * target;
          }
        }
        for (int i : nz) row[static_cast<size_t>(i)] = 0, in_row[static_cast<size_t>(i)] = 0;
        ++used;
      }
      // A weak prior keeps unobserved parameters at their start values (the lens terms at 0).
      for (int i = 0; i < U; ++i) {
        double w = 1e-3, at = 0;
        if (i < static_cast<int>(N) - 1) {
          at = rig.cameras[static_cast<size_t>(i) + 1].theta_deg;
        } else {
          const int c = (i - static_cast<int>(N) + 1) / per,
                    l = (i - static_cast<int>(N) + 1) % per;
          const auto& cb = rig.cameras[static_cast<size_t>(c)];
          if (l == 0)
            at = cb.k_deg_per_px * 0.5 * cb.width;
          else
            w = 1.0;
        }
        A.at<double>(i, i) += w;
        bvec.at<double>(i) += w * at;
      }
      cv::Mat x;
      if (!cv::solve(A, bvec, x, cv::DECOMP_CHOLESKY)) return false;
      for (size_t c = 1; c < N; ++c)
        rig.cameras[c].theta_deg = wrapDeg(x.at<double>(static_cast<int>(c) - 1));
      for (size_t c = 0; c < N; ++c) {
        auto& cb = rig.cameras[c];
        const int base = static_cast<int>(N) - 1 + per * static_cast<int>(c);
        cb.k_deg_per_px = x.at<double>(base) / (0.5 * cb.width);
        for (int l = 0; l < per - 1; ++l) cb.lens_deg[l] = x.at<double>(base + 1 + l);
      }
    }
    bool monotonic = true;
    for (const auto& cb : rig.cameras)
      for (int q = 0; q <= 32; ++q)
        if (!(cb.slopeDegPerPx(cb.width * q / 32.0) < 0)) monotonic = false;
    if (monotonic) break;
  }
  return true;
}

}  // namespace

RigTrainer::RigTrainer(std::vector<CameraBearing> cameras, const TrainingParams& p)
    : init_(std::move(cameras)), p_(p) {}

void RigTrainer::add(const FeatureSet& f, double t_s) {
  frames_.push_back(f);
  t_.push_back(t_s);
}

Result<RigModel> RigTrainer::train(const std::function<void(size_t, size_t)>& progress) const {
  const size_t n = frames_.size(), N = init_.size();
  if (n < 20) return makeError("rig training: " + std::to_string(n) + " frames, need at least 20");
  const double T = t_.back() - t_.front();
  if (T <= 0) return makeError("rig training: timestamps do not increase");
  const double omega = 360.0 * p_.turns / T;  // deg/s
  const size_t per_turn = static_cast<size_t>(std::max(1.0, n / p_.turns));
  const size_t stride = p_.pair_stride ? p_.pair_stride : std::max<size_t>(1, per_turn / 20);

  // Frame gaps symmetric about half a turn (g and per_turn − g), so every camera pair sees its
  // rotations sampled evenly on both sides and the circular means are not biased.
  std::vector<size_t> gaps;
  for (size_t g = 1; g <= per_turn / 2; g += stride) {
    gaps.push_back(g);
    if (per_turn - g != g && per_turn > g) gaps.push_back(per_turn - g);
  }
  // Every gap is used with the same first frames, so no rotation is sampled more than another.
  const size_t max_gap = gaps.empty() ? 0 : *std::max_element(gaps.begin(), gaps.end());
  const size_t firsts = n > max_gap ? n - max_gap : 0;
  std::vector<Obs> obs;
  std::vector<Match> m;
  size_t total = 0, done = 0;
  for (size_t a = 0; a < firsts; ++a)
    for (size_t g : gaps)
      if (a + g < n) ++total;
  for (size_t a = 0; a < firsts; ++a) {
    for (size_t g : gaps) {
      const size_t b = a + g;
      if (b >= n) continue;
      matchFeatures(frames_[b], frames_[a], p_.ratio, m);
      const double eta = omega * (t_[b] - t_[a]);
      for (const auto& mm : m) {
        const Feature& fb = frames_[b].feature(mm.a);
        const Feature& fa = frames_[a].feature(mm.b);
        if (std::fabs(fb.y - fa.y) > 0.15 * init_[fb.camera].height)
          continue;  // rotation keeps rows
        obs.push_back({fb.camera, fa.camera, fb.x, fa.x, eta, static_cast<uint32_t>(a),
                       static_cast<uint32_t>(b)});
      }
      ++done;
      if (progress && done % 200 == 0) progress(done, total);
    }
  }
  if (progress) progress(total, total);
  if (obs.size() < 50 * N)
    return makeError("rig training: only " + std::to_string(obs.size()) +
                     " feature matches in the rotation; turn slowly in a textured place");

  RigModel rig;
  rig.cameras = init_;
  coarseMatchMatrix(obs, N, {}, rig);
  size_t used = 0;
  if (!fitBearings(obs, N, p_, rig, used)) return makeError("rig training: the fit is singular");
  if (p_.measured_turn) {
    // Nobody turns at a steady pace: the body's rotation from frame to frame, measured with the
    // first fit's bearing model and scaled to the turns made, in place of the pace's; then H
    // (each frame's matches weighed by its share of the turn: frames come evenly in time, and
    // crowd where the pace was slow) and the fine model again. A pace ±21 % about the mean put
    // each adjacent pair of a perfect rig's H about 2° off the same way (7.5° round the circle;
    // test AnUnevenPaceIsMeasuredNotAssumed). Kept only when the measured turn is within
    // kTurnTolerance of the turns made.
    constexpr double kTurnTolerance = 0.15;
    std::vector<double> turned(n, 0.0);
    bool measured = true;
    for (size_t k = 1; k < n && measured; ++k) {
      const Rotation r =
          frameRotation(rig, frames_[k], frames_[k - 1], p_.ratio, 90.0, 180.0, m, false, 1.0);
      measured = r.valid;
      turned[k] = turned[k - 1] + r.gamma_deg;
    }
    const double total = 360.0 * p_.turns;
    if (measured && std::fabs(turned[n - 1] / total - 1.0) <= kTurnTolerance) {
      for (double& y : turned) y *= total / turned[n - 1];
      for (Obs& o : obs) o.eta_deg = turned[o.b] - turned[o.a];
      std::vector<double> span(n);
      for (size_t k = 0; k < n; ++k)
        span[k] = (turned[std::min(k + 1, n - 1)] - turned[k > 0 ? k - 1 : 0]) /
                  (k > 0 && k + 1 < n ? 2.0 : 1.0) / (total / static_cast<double>(n - 1));
      RigModel again;
      again.cameras = init_;
      coarseMatchMatrix(obs, N, span, again);
      size_t again_used = 0;
      if (fitBearings(obs, N, p_, again, again_used)) rig = std::move(again), used = again_used;
    }
  }
  rig.matches_used = used;
  for (const auto& c : rig.cameras)
    if (!(c.k_deg_per_px < 0))
      return makeError("rig training: a camera's bearing model did not converge");
  return rig;
}

Rotation relativeRotation(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                          const std::vector<Match>& matches, double bin_deg, double axis_cone_deg) {
  Rotation r;
  r.matches = static_cast<int>(matches.size());
  if (matches.size() < 4 || !rig.valid()) return r;
  constexpr int kMaxBins = 720;
  const int bins = std::min(kMaxBins, static_cast<int>(std::lround(360.0 / bin_deg)));
  int hist[kMaxBins] = {0};
  // Reused scratch, never grows past the match capacity.
  thread_local std::vector<double> g;
  g.clear();
  // Per-match rotations; `cone` < 90 keeps only the matches along the walk's axis.
  auto collect = [&](double cone) {
    forEachMatchBearing(rig, now, then, matches, [&](double bn, double bt) {
      const double a = std::fabs(wrapDeg(bn));
      if (cone < 90.0 && std::min(a, 180.0 - a) > cone) return;
      g.push_back(wrapDeg(bt - bn));
    });
  };
  if (axis_cone_deg < 90.0) {
    collect(axis_cone_deg);
    if (g.size() < 12) g.clear();  // too few along the axis: all of them vote
  }
  if (g.empty()) collect(90.0);
  for (double v : g) hist[static_cast<int>((v + 180.0) / 360.0 * bins) % bins]++;
  int best = 0, best_score = -1;
  for (int i = 0; i < bins; ++i) {
    const int s = hist[(i + bins - 1) % bins] + 2 * hist[i] + hist[(i + 1) % bins];
    if (s > best_score) best_score = s, best = i;
  }
  const double peak = -180.0 + (best + 0.5) * 360.0 / bins;
  double sum = 0;
  int n = 0;
  for (double v : g) {
    const double d = wrapDeg(v - peak);
    if (std::fabs(d) <= 2.0 * bin_deg) sum += d, ++n;
  }
  if (n < 3) return r;
  r.gamma_deg = wrapDeg(peak + sum / n);
  r.votes = n;
  r.confidence = static_cast<double>(n) / static_cast<double>(g.size());
  r.valid = true;
  return r;
}

Rotation translationFreeRotation(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                                 const std::vector<Match>& matches, const Rotation& seed,
                                 double window_deg, double tol_deg, double step_deg,
                                 double max_spread_deg) {
  if (!seed.valid || !rig.valid() || matches.size() < 4) return seed;
  constexpr double kGridDeg = 0.5;
  constexpr int kMaxGrid = 361;        // window_deg up to 90
  constexpr double kMismatchDeg = 45;  // residuals past this are mismatches, not parallax
  const int half =
      std::clamp(static_cast<int>(std::lround(window_deg / kGridDeg)), 1, (kMaxGrid - 1) / 2);
  const int grid = 2 * half + 1;
  const double lo = -half * kGridDeg;
  // Bearing in `then` and residual against the seed, per match (reused scratch).
  thread_local std::vector<double> bt, res;
  bt.clear(), res.clear();
  forEachMatchBearing(rig, now, then, matches, [&](double bn, double b) {
    const double r = wrapDeg(b - bn - seed.gamma_deg);
    if (std::fabs(r) > kMismatchDeg) return;
    bt.push_back(b), res.push_back(r);
  });
  if (bt.size() < 4) return seed;
  const int dirs = std::clamp(static_cast<int>(std::lround(360.0 / step_deg)), 4, 360);
  // Counts per direction and rotation, then the rotation nearest the seed's among those within
  // `slack` of the best count (a mismatch or two must not carry the rotation off).
  thread_local std::vector<int> counts;
  counts.assign(static_cast<size_t>(dirs) * grid, 0);
  int best = -1;
  int diff[kMaxGrid + 1];
  for (int k = 0; k < dirs; ++k) {
    const double phi = k * 360.0 / dirs;
    std::fill(diff, diff + grid + 1, 0);
    for (size_t i = 0; i < bt.size(); ++i) {
      // Left of the step's axis (0 < bearing − φ < 180°) the landmark's residual is ≤ 0, so it
      // agrees with rotations of at least res − tol; right of it, with those of at most res + tol.
      const bool left = wrapDeg(bt[i] - phi) > 0;
      if (left) {
        const int g = static_cast<int>(std::ceil((res[i] - tol_deg - lo) / kGridDeg));
        if (g < grid) ++diff[std::max(g, 0)];
      } else {
        const int g = static_cast<int>(std::floor((res[i] + tol_deg - lo) / kGridDeg));
        if (g >= 0) ++diff[0], --diff[std::min(g, grid - 1) + 1];
      }
    }
    int count = 0;
    for (int g = 0; g < grid; ++g) {
      count += diff[g];
      counts[static_cast<size_t>(k) * grid + g] = count;
      best = std::max(best, count);
    }
  }
  const int slack = std::max(1, static_cast<int>(bt.size()) / 30);
  double nearest = 1e9, least = 1e9, most = -1e9;
  for (int k = 0; k < dirs; ++k)
    for (int g = 0; g < grid; ++g)
      if (counts[static_cast<size_t>(k) * grid + g] >= best - slack) {
        const double v = lo + g * kGridDeg;
        if (std::fabs(v) < std::fabs(nearest)) nearest = v;
        least = std::min(least, v), most = std::max(most, v);
      }
  Rotation r = seed;
  if (most - least > max_spread_deg) return r;  // no one rotation stands out: the vote's
  if (nearest < 1e8) r.gamma_deg = wrapDeg(seed.gamma_deg + nearest);
  return r;
}

int matchesAgreeingWith(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                        const std::vector<Match>& matches, double expected_deg, double tol_deg) {
  if (!rig.valid()) return 0;
  int n = 0;
  forEachMatchBearing(rig, now, then, matches, [&](double bn, double bt) {
    n += std::fabs(wrapDeg(bt - bn - expected_deg)) <= tol_deg;
  });
  return n;
}

Rotation walkAxisRotation(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                          const std::vector<Match>& matches, double axis_cone_deg) {
  Rotation d = relativeRotation(rig, now, then, matches, 2.0, axis_cone_deg);
  if (axis_cone_deg >= 90.0 || !d.valid) return d;
  // Along the walk the features ahead and those behind both keep their bearing, so the two ends
  // of the axis agree on the rotation; across it, one side's parallax is positive and the
  // other's negative (a near wall beside the walk shifts uniformly, which a spread or a peak
  // cannot tell from a turn). Each end's median residual against the body axis's vote.
  thread_local std::vector<double> bn, res, end_a, end_b;
  bn.clear(), res.clear();
  forEachMatchBearing(rig, now, then, matches, [&](double b, double b_then) {
    const double e = wrapDeg(b_then - b - d.gamma_deg);
    if (std::fabs(e) > 10.0) return;  // a wrong match, or far more parallax than a step gives
    bn.push_back(b), res.push_back(e);
  });
  constexpr double kStepDeg = 15, kClearlyDeg = 0.3;
  constexpr size_t kMinEnd = 6;
  double body_gap = -1, best_gap = 1e9, best_shift = 0;
  for (double axis = 0; axis < 180.0 - 1e-9; axis += kStepDeg) {
    end_a.clear(), end_b.clear();
    for (size_t i = 0; i < bn.size(); ++i) {
      const double a = wrapDeg(bn[i] - axis);
      if (std::fabs(a) <= axis_cone_deg) end_a.push_back(res[i]);
      if (std::fabs(a) >= 180.0 - axis_cone_deg) end_b.push_back(res[i]);
    }
    if (end_a.size() < kMinEnd || end_b.size() < kMinEnd) continue;
    const double ma = median(end_a), mb = median(end_b), gap = std::fabs(ma - mb);
    if (axis == 0) body_gap = gap;
    if (gap < best_gap) best_gap = gap, best_shift = 0.5 * (ma + mb);
  }
  // Another axis only when its ends agree clearly better than the body's (or the body's cannot
  // be compared, one end seeing too little).
  if (best_gap < 1e9 && (body_gap < 0 || best_gap < body_gap - kClearlyDeg))
    d.gamma_deg = wrapDeg(d.gamma_deg + best_shift);
  return d;
}

SideFlow sideFlow(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                  const std::vector<Match>& matches, double rotation_deg) {
  constexpr double kMinSideDeg = 20, kMaxChangeDeg = 45;
  thread_local std::vector<double> left, right;
  left.clear(), right.clear();
  forEachMatchBearing(rig, now, then, matches, [&](double b, double b_then) {
    if (std::fabs(b) < kMinSideDeg || std::fabs(b) > 180.0 - kMinSideDeg) return;
    // (then − now − rotation: a step ahead turns a landmark on the left back, to larger
    // bearings, a negative change; on the right a positive one.)
    const double e = wrapDeg(b_then - b - rotation_deg);
    if (std::fabs(e) > kMaxChangeDeg) return;  // a wrong match
    // Where it lay a step ago, in today's frame; on a wall at distance d beside the walk,
    // cot(then) − cot(now) is exactly step / d (left; the other sign on the right).
    const double t = b + e;
    if (t * b <= 0 || std::fabs(t) < 5 || std::fabs(t) > 175) return;
    const double q = 1 / std::tan(t * M_PI / 180) - 1 / std::tan(b * M_PI / 180);
    (b > 0 ? left : right).push_back(b > 0 ? q : -q);
  });
  SideFlow f;
  f.left_n = static_cast<int>(left.size()), f.right_n = static_cast<int>(right.size());
  if (f.left_n >= SideFlow::kMinLandmarks) f.left = median(left);
  if (f.right_n >= SideFlow::kMinLandmarks) f.right = median(right);
  return f;
}

StepDirection stepDirection(const RigModel& rig, const FeatureSet& now, const FeatureSet& then,
                            const std::vector<Match>& matches, double rotation_deg,
                            double min_parallax_deg) {
  StepDirection out;
  if (!rig.valid()) return out;
  constexpr double kMaxChangeDeg = 15;  // more than a step gives: a wrong match
  constexpr int kMinMatches = 12;
  constexpr double kD = M_PI / 180.0;
  thread_local std::vector<double> sn, cs, ch;
  sn.clear(), cs.clear(), ch.clear();
  forEachMatchBearing(rig, now, then, matches, [&](double b, double b_then) {
    // (then − now − rotation: a landmark left of the step's axis moves back, to larger
    // bearings, a negative change.)
    const double e = wrapDeg(b_then - b - rotation_deg);
    if (std::fabs(e) > kMaxChangeDeg) return;
    sn.push_back(std::sin(b * kD)), cs.push_back(std::cos(b * kD)), ch.push_back(e);
  });
  // Least squares for (C, A, B) in change = C − A·sin b + B·cos b over the matches near the last
  // fit (gate > 0): C takes up what is left of the rotation (the tracked one is a few tenths of
  // a degree off, and a constant change spread unevenly round the circle would turn the step).
  double C = 0, A = 0, B = 0;
  auto fit = [&](double gate) {
    // Normal equations M·[C A B]' = v, M symmetric, for the regressors (1, −sin b, cos b).
    double M[3][3] = {}, v[3] = {};
    int n = 0;
    for (size_t i = 0; i < ch.size(); ++i) {
      if (gate > 0 && std::fabs(ch[i] - (C - A * sn[i] + B * cs[i])) > gate) continue;
      const double x[3] = {1.0, -sn[i], cs[i]};
      for (int r = 0; r < 3; ++r) {
        v[r] += x[r] * ch[i];
        for (int c = 0; c < 3; ++c) M[r][c] += x[r] * x[c];
      }
      ++n;
    }
    if (n < kMinMatches) return 0;
    // (Cramer's rule: a 3 × 3 system.)
    auto det3 = [](const double(&q)[3][3]) {
      return q[0][0] * (q[1][1] * q[2][2] - q[1][2] * q[2][1]) -
             q[0][1] * (q[1][0] * q[2][2] - q[1][2] * q[2][0]) +
             q[0][2] * (q[1][0] * q[2][1] - q[1][1] * q[2][0]);
    };
    const double d = det3(M);
    if (std::fabs(d) < 1e-9) return 0;
    double sol[3];
    for (int k = 0; k < 3; ++k) {
      double q[3][3];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) q[r][c] = c == k ? v[r] : M[r][c];
      sol[k] = det3(q) / d;
    }
    C = sol[0], A = sol[1], B = sol[2];
    return n;
  };
  if (fit(0) == 0) return out;
  // Refit without the matches far off the first fit (a mismatch, a landmark far nearer than the
  // rest): the gate is 2.5 times their median distance from it, at least 0.5°.
  thread_local std::vector<double> off;
  off.clear();
  for (size_t i = 0; i < ch.size(); ++i)
    off.push_back(std::fabs(ch[i] - (C - A * sn[i] + B * cs[i])));
  std::nth_element(off.begin(), off.begin() + static_cast<long>(off.size() / 2), off.end());
  const int n = fit(std::max(0.5, 2.5 * off[off.size() / 2]));
  if (n == 0) return out;
  out.matches = n;
  out.parallax_deg = std::hypot(A, B);
  out.direction_deg = wrapDeg(std::atan2(B, A) / kD);
  int moved = 0, agreeing = 0;
  for (size_t i = 0; i < ch.size(); ++i) {
    if (std::fabs(ch[i] - C) < kStepMovedDeg) continue;
    ++moved;
    // sin(b − φ) = sin b·cos φ − cos b·sin φ: left of the axis (> 0) the change is negative.
    const double side = sn[i] * A - cs[i] * B;
    agreeing += (side > 0) == (ch[i] - C < 0);
  }
  out.agree = moved ? static_cast<double>(agreeing) / moved : 0.0;
  out.valid = out.parallax_deg >= min_parallax_deg && out.agree >= 0.7;
  return out;
}

Rotation frameRotation(const RigModel& rig, const FeatureSet& now, const FeatureSet& prev,
                       float ratio, double axis_cone_deg, double max_abs_deg,
                       std::vector<Match>& scratch, bool search_axis, double bin_deg) {
  matchFeatures(now, prev, ratio, scratch);
  Rotation d = search_axis ? walkAxisRotation(rig, now, prev, scratch, axis_cone_deg)
                           : relativeRotation(rig, now, prev, scratch, bin_deg, axis_cone_deg);
  if (d.votes < 8 || std::fabs(d.gamma_deg) > max_abs_deg) d.valid = false;
  return d;
}

}  // namespace bodynav::core
