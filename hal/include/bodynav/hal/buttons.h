// Push buttons on the unit. The backend debounces and turns presses into events.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "bodynav/common/result.h"

namespace bodynav::hal {

struct ButtonEvent {
  enum class Kind : uint8_t { Press, LongPress };
  size_t button = 0;  // index into the board's button list
  Kind kind = Kind::Press;
  int64_t t_ns = 0;
};

class Buttons {
 public:
  virtual ~Buttons() = default;
  virtual Status open() = 0;
  virtual void close() = 0;
  virtual size_t buttonCount() const = 0;
  virtual const std::string& name(size_t button) const = 0;
  // Takes the next pending event, if any; never blocks.
  virtual bool poll(ButtonEvent& out) = 0;
};

}  // namespace bodynav::hal
