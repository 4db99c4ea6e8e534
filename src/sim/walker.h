// A person walking a route: human speed with small changes, body sway with each step, smooth
// turns at corners; or turning in place (for rig training). Deterministic from a seed.
#pragma once

#include <cstdint>
#include <random>

#include "renderer.h"
#include "world.h"

namespace bodynav::sim {

struct WalkerParams {
  double speed_min_mps = 1.0;
  double speed_max_mps = 1.4;
  double speed_change_per_s = 0.15;  // std of the speed's random walk
  double step_hz = 1.8;              // steps per second
  double sway_m = 0.025;             // lateral sway amplitude
  double yaw_sway_deg = 1.5;         // heading wobble with the steps
  double bob_m = 0.015;              // vertical bob
  double turn_rate_max_deg_s = 120;  // when turning at corners
  double lookahead_m = 0.7;
  double spin_rate_deg_s = 45;  // turning in place (spin routes)
};

struct WalkerState {
  BodyPose pose;
  double t_s = 0;
  double distance_m = 0;  // along the route
  double speed_mps = 0;
  double yaw_rate_rad_s = 0;
  bool done = false;
};

class Walker {
 public:
  Walker(const Route& route, const WalkerParams& p, uint64_t seed);
  const WalkerState& state() const { return s_; }
  // Advances by dt seconds; returns the new state.
  const WalkerState& step(double dt_s);
  double routeLength() const { return route_.length(); }
  double walkedLength() const { return walked_m_; }

 private:
  Vec2 pointAt(double s, Vec2* tangent) const;
  const Route& route_;
  WalkerParams p_;
  std::mt19937_64 rng_;
  WalkerState s_;
  std::vector<double> cum_;  // cumulative length per vertex
  double heading_ = 0;       // smoothed travel heading
  double phase_ = 0;         // step phase
  double walked_m_ = 0;
  double spun_rad_ = 0;
  double speed_target_ = 1.2;
};

}  // namespace bodynav::sim
