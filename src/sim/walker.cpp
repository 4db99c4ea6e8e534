#include "walker.h"

#include <algorithm>
#include <cmath>

namespace bodynav::sim {

Walker::Walker(const Route& route, const WalkerParams& p, uint64_t seed)
    : route_(route), p_(p), rng_(seed * 2654435761ull + 99) {
  std::uniform_real_distribution<double> U(p.speed_min_mps, p.speed_max_mps);
  speed_target_ = U(rng_);
  s_.speed_mps = speed_target_;
  if (route.kind == Route::Kind::Spin) {
    s_.pose.x_m = route.at.x;
    s_.pose.y_m = route.at.y;
    s_.pose.yaw_rad = route.start_yaw_deg * M_PI / 180.0;
    s_.speed_mps = 0;
    return;
  }
  cum_.push_back(0);
  for (size_t i = 1; i < route.points.size(); ++i)
    cum_.push_back(cum_.back() + std::hypot(route.points[i].x - route.points[i - 1].x,
                                            route.points[i].y - route.points[i - 1].y));
  Vec2 tan;
  const Vec2 p0 = pointAt(0, &tan);
  heading_ = std::atan2(tan.y, tan.x);
  s_.pose.x_m = p0.x;
  s_.pose.y_m = p0.y;
  s_.pose.yaw_rad = heading_;
}

Vec2 Walker::pointAt(double s, Vec2* tangent) const {
  s = std::clamp(s, 0.0, cum_.back());
  size_t i = static_cast<size_t>(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin());
  i = std::clamp<size_t>(i, 1, cum_.size() - 1);
  const Vec2& a = route_.points[i - 1];
  const Vec2& b = route_.points[i];
  const double seg = cum_[i] - cum_[i - 1];
  const double f = seg > 0 ? (s - cum_[i - 1]) / seg : 0;
  if (tangent) *tangent = {(b.x - a.x) / std::max(seg, 1e-9), (b.y - a.y) / std::max(seg, 1e-9)};
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
}

const WalkerState& Walker::step(double dt) {
  if (s_.done) return s_;
  std::normal_distribution<double> N(0.0, 1.0);
  const double prev_yaw = s_.pose.yaw_rad;
  s_.t_s += dt;
  if (route_.kind == Route::Kind::Spin) {
    // Turning in place: a roughly constant rate with small wobble, as a person would.
    const double rate = p_.spin_rate_deg_s * M_PI / 180.0 * (1.0 + 0.05 * N(rng_));
    spun_rad_ += rate * dt;
    const double total = route_.turns * 2 * M_PI;
    if (spun_rad_ >= total) {
      spun_rad_ = total;
      s_.done = true;
    }
    s_.pose.yaw_rad = wrapPi(route_.start_yaw_deg * M_PI / 180.0 + spun_rad_);
    s_.pose.bob_m = 0.003 * std::sin(2 * M_PI * 0.7 * s_.t_s);
    s_.yaw_rate_rad_s = wrapPi(s_.pose.yaw_rad - prev_yaw) / dt;
    return s_;
  }

  // Speed: a bounded random walk around a per-person preferred speed; slower in sharp turns.
  speed_target_ += p_.speed_change_per_s * std::sqrt(dt) * N(rng_);
  speed_target_ = std::clamp(speed_target_, p_.speed_min_mps, p_.speed_max_mps);
  Vec2 tan;
  const Vec2 ahead = pointAt(s_.distance_m + p_.lookahead_m, &tan);
  const Vec2 here = pointAt(s_.distance_m, nullptr);
  double desired = heading_;
  if (std::hypot(ahead.x - here.x, ahead.y - here.y) > 1e-6)
    desired = std::atan2(ahead.y - here.y, ahead.x - here.x);
  const double err = wrapPi(desired - heading_);
  const double max_turn = p_.turn_rate_max_deg_s * M_PI / 180.0 * dt;
  heading_ = wrapPi(heading_ + std::clamp(err, -max_turn, max_turn));
  const double slow = std::clamp(1.0 - std::fabs(err) / M_PI, 0.75, 1.0);
  s_.speed_mps = std::max(p_.speed_min_mps, speed_target_ * slow);

  const double ds = s_.speed_mps * dt;
  s_.distance_m = std::min(s_.distance_m + ds, cum_.back());
  phase_ += 2 * M_PI * p_.step_hz * dt;
  Vec2 t2;
  const Vec2 c = pointAt(s_.distance_m, &t2);
  // Sway: one lateral cycle per two steps; bob: one per step.
  const double lat = p_.sway_m * std::sin(phase_ / 2);
  const double nx = -std::sin(heading_), ny = std::cos(heading_);
  const double px = s_.pose.x_m, py = s_.pose.y_m;
  s_.pose.x_m = c.x + lat * nx;
  s_.pose.y_m = c.y + lat * ny;
  s_.pose.yaw_rad = wrapPi(heading_ + p_.yaw_sway_deg * M_PI / 180.0 * std::sin(phase_ / 2 + 0.8));
  s_.pose.bob_m = p_.bob_m * std::sin(phase_);
  s_.yaw_rate_rad_s = wrapPi(s_.pose.yaw_rad - prev_yaw) / dt;
  walked_m_ += std::hypot(s_.pose.x_m - px, s_.pose.y_m - py);
  if (s_.distance_m >= cum_.back() - 1e-9) s_.done = true;
  return s_;
}

}  // namespace bodynav::sim
