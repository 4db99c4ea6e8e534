// A simulated person guided by nothing but the belt: reacts after a delay, turns at a bounded rate
// with heading noise, walks at human speed, stops at walls and slides along them.
#pragma once

#include <cstdint>
#include <deque>
#include <random>

#include "renderer.h"
#include "world.h"

namespace bodynav::sim {

struct PersonParams {
  double reaction_s = 0.6;
  double turn_rate_max_deg_s = 90;
  double heading_noise_deg = 8;  // std of the person's heading error (slowly varying)
  double speed_min_mps = 1.0, speed_max_mps = 1.3;
  double walk_below_deg = 60;  // walks when the cue is within this of straight ahead
  double body_radius_m = 0.2;  // no nearer a wall than this (a 0.9 m door leaves ±0.25 m)
};

// What the person feels now: a direction (body frame, counter-clockwise positive) or nothing.
struct Felt {
  bool go = false;    // a direction to follow
  bool stop = false;  // arrived / lost: stand still (and, if lost, turn slowly)
  bool lost = false;
  double direction_deg = 0;
};

class Person {
 public:
  Person(const World& w, BodyPose start, const PersonParams& p, uint64_t seed);
  void feel(double t_s, const Felt& f);  // what the belt says at time t
  void step(double t_s, double dt_s);
  const BodyPose& pose() const { return pose_; }
  double yawRate() const { return yaw_rate_; }
  double walked() const { return walked_m_; }
  // Time spent walking into a wall (or furniture): a wall took part of the step (sliding along
  // it) or all of it (stopped there). Where guidance went wrong, how long the person was held.
  double againstWallsS() const { return against_walls_s_; }
  double stoppedByWallsS() const { return stopped_by_walls_s_; }

 private:
  const World& w_;
  PersonParams p_;
  std::mt19937_64 rng_;
  BodyPose pose_;
  struct Pending {
    double act_s;
    Felt felt;
    double yaw_at_feel_rad;
  };
  std::deque<Pending> pending_;
  Felt acting_;
  double speed_ = 1.15;
  double noise_deg_ = 0;
  double yaw_rate_ = 0;
  double walked_m_ = 0;
  double against_walls_s_ = 0, stopped_by_walls_s_ = 0;
  double target_yaw_ = 0;
  bool has_target_ = false;
};

}  // namespace bodynav::sim
