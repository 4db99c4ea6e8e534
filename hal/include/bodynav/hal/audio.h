// Audio cues: a stereo-panned tone for directions, and short spoken words.
#pragma once

#include <cstdint>
#include <string>

#include "bodynav/common/result.h"

namespace bodynav::hal {

struct AudioCue {
  enum class Kind : uint8_t { Tone, Word, Silence };
  Kind kind = Kind::Tone;
  float pan = 0.0f;             // -1 = full left, +1 = full right
  float frequency_hz = 880.0f;  // timbre/pitch tells front from back
  uint16_t duration_ms = 120;
  float volume = 0.7f;  // 0..1
  std::string word;     // for Kind::Word ("arrived", "lost", ...)
};

class AudioSink {
 public:
  virtual ~AudioSink() = default;
  virtual Status open() = 0;
  virtual void close() = 0;
  virtual Status play(const AudioCue& cue) = 0;
};

}  // namespace bodynav::hal
