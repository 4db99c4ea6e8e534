// Monotonic time source. The simulated clock makes runs deterministic: sleeping advances it.
#pragma once

#include <cstdint>

namespace bodynav::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual int64_t nowNs() const = 0;
  // Blocks (or, for a simulated clock, jumps) until nowNs() >= t_ns.
  virtual void sleepUntilNs(int64_t t_ns) = 0;
};

// CLOCK_MONOTONIC.
class MonotonicClock final : public Clock {
 public:
  int64_t nowNs() const override;
  void sleepUntilNs(int64_t t_ns) override;
};

// Time moves only when told to; sleepUntilNs() jumps there at once.
class SimClock final : public Clock {
 public:
  explicit SimClock(int64_t start_ns = 0) : now_ns_(start_ns) {}
  int64_t nowNs() const override { return now_ns_; }
  void sleepUntilNs(int64_t t_ns) override {
    if (t_ns > now_ns_) now_ns_ = t_ns;
  }
  void advanceNs(int64_t dt_ns) { now_ns_ += dt_ns; }

 private:
  int64_t now_ns_;
};

}  // namespace bodynav::hal
