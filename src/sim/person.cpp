#include "person.h"

#include <algorithm>
#include <cmath>

namespace bodynav::sim {

Person::Person(const World& w, BodyPose start, const PersonParams& p, uint64_t seed)
    : w_(w), p_(p), rng_(seed * 0x51ED27ull + 3), pose_(start) {
  std::uniform_real_distribution<double> U(p.speed_min_mps, p.speed_max_mps);
  speed_ = U(rng_);
}

// A direction is felt relative to the body at that moment; the person turns by it after the
// reaction time, keeping track of how they have turned since.
void Person::feel(double t_s, const Felt& f) {
  pending_.push_back({t_s + p_.reaction_s, f, pose_.yaw_rad});
}

void Person::step(double t_s, double dt) {
  // Act on what was felt a reaction time ago.
  while (!pending_.empty() && pending_.front().act_s <= t_s) {
    acting_ = pending_.front().felt;
    if (acting_.go) {
      target_yaw_ = wrapPi(pending_.front().yaw_at_feel_rad + acting_.direction_deg * M_PI / 180.0);
      has_target_ = true;
    }
    pending_.pop_front();
  }
  // Heading error: a slowly wandering offset with the given std (Ornstein–Uhlenbeck, τ = 2 s).
  std::normal_distribution<double> N(0, 1);
  const double tau = 2.0;
  noise_deg_ += -noise_deg_ * dt / tau + p_.heading_noise_deg * std::sqrt(2 * dt / tau) * N(rng_);
  const double prev_yaw = pose_.yaw_rad;
  double speed = 0;
  if (acting_.go && has_target_) {
    const double want = wrapPi(target_yaw_ + noise_deg_ * M_PI / 180.0);
    const double err = wrapPi(want - pose_.yaw_rad);
    const double max_turn = p_.turn_rate_max_deg_s * M_PI / 180.0 * dt;
    pose_.yaw_rad = wrapPi(pose_.yaw_rad + std::clamp(err, -max_turn, max_turn));
    if (std::fabs(err) * 180 / M_PI < p_.walk_below_deg) speed = speed_;
  } else if (acting_.lost) {
    pose_.yaw_rad = wrapPi(pose_.yaw_rad + 20.0 * M_PI / 180.0 * dt);  // turn slowly to look
  }
  yaw_rate_ = wrapPi(pose_.yaw_rad - prev_yaw) / dt;
  if (speed > 0) {
    const double ds = speed * dt;
    const Vec2 a{pose_.x_m, pose_.y_m};
    const double dx = ds * std::cos(pose_.yaw_rad), dy = ds * std::sin(pose_.yaw_rad);
    // Walls (and furniture above knee height) stop the person, a disc of body_radius_m; they
    // slide along them where the way allows. (A crossing test alone let a person walk along a
    // wall's own line, parallel to it, and into the corners of rooms through it.)
    auto free = [&](double mx, double my) {
      const Vec2 b{a.x + mx, a.y + my};
      if (std::hypot(mx, my) < 1e-9 || segmentHitsWall(w_, a, b, 0.3)) return false;
      const double c = wallClearance(w_, b, 0.3);
      // Away from a wall it already touches is always allowed (a start too near one).
      return c >= p_.body_radius_m || c > wallClearance(w_, a, 0.3) + 1e-9;
    };
    double mx = dx, my = dy;
    if (!free(mx, my)) {
      against_walls_s_ += dt;
      if (free(dx, 0)) {
        my = 0;
      } else if (free(0, dy)) {
        mx = 0;
      } else {
        // Neither axis is free (a wall's end met at an angle: a door jamb, a table's corner; a
        // slanted wall): the step less its part into what is touched, along the normal from its
        // nearest point. (Stopped by both axes, a person pressed against a jamb with the way
        // through the door 40° off stood there for a minute: home homing 102.) Straight into
        // it, or into a corner of two walls, there is nothing left and the person stays.
        Vec2 q;
        const double c = nearestWallPoint(w_, a, 0.3, q);
        const double nx = c > 1e-9 ? (a.x - q.x) / c : 0.0, ny = c > 1e-9 ? (a.y - q.y) / c : 0.0;
        const double into = std::min(0.0, dx * nx + dy * ny);
        mx = dx - into * nx;
        my = dy - into * ny;
        if (!free(mx, my)) mx = my = 0;
        if (mx == 0 && my == 0) stopped_by_walls_s_ += dt;
      }
    }
    pose_.x_m += mx;
    pose_.y_m += my;
    walked_m_ += std::hypot(mx, my);
  }
}

}  // namespace bodynav::sim
