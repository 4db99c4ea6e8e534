// A haptic belt of M vibration motors at known azimuths around the body.
#pragma once

#include <cstddef>
#include <cstdint>

#include "bodynav/common/result.h"

namespace bodynav::hal {

// How a motor vibrates: `pulses` bursts of on_ms each, separated by off_ms, repeated every
// period_ms (0 = play once). pulses = 0 means continuous at `intensity`.
struct MotorPattern {
  float intensity = 0.0f;  // 0..1
  uint16_t pulses = 0;
  uint16_t on_ms = 0;
  uint16_t off_ms = 0;
  uint16_t period_ms = 0;
  bool operator==(const MotorPattern&) const = default;
};

class HapticBelt {
 public:
  virtual ~HapticBelt() = default;
  virtual Status open() = 0;
  virtual void close() = 0;
  virtual size_t motorCount() const = 0;
  // Azimuth of a motor in the body frame: 0 = straight ahead, positive = to the left (counter-
  // clockwise seen from above), in (-180, 180].
  virtual double motorAzimuthDeg(size_t motor) const = 0;
  virtual Status set(size_t motor, const MotorPattern& pattern) = 0;
  virtual Status allOff() = 0;
};

}  // namespace bodynav::hal
