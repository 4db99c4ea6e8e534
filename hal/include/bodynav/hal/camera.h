// A camera rig: N cameras captured together as one FrameSet of 8-bit grey images.
//
// The rig allocates every frame buffer once, in open(); capture() fills those same buffers and
// hands out views into them, so the per-frame path never allocates. Frames of one rig may differ in
// size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bodynav/common/result.h"

namespace bodynav::hal {

// A view of one grey image owned by the rig. Valid until the next capture() or close().
struct Frame {
  const uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride_bytes = 0;
  int64_t t_ns = 0;       // capture time on the rig's clock
  uint64_t sequence = 0;  // per-camera frame counter
  uint8_t at(int x, int y) const { return data[static_cast<size_t>(y) * stride_bytes + x]; }
};

struct FrameSet {
  std::vector<Frame> frames;  // one per camera, sized once by the rig at open()
  int64_t t_ns = 0;           // the set's time (the rig's reference capture time)
  uint64_t index = 0;         // set counter from open()
};

struct CameraInfo {
  std::string name;
  int width = 0;
  int height = 0;
  // The mounting the board file states (nominal only: the rig is uncalibrated, and the core never
  // relies on these beyond an initial guess).
  double nominal_yaw_deg = 0;
  double nominal_hfov_deg = 0;
};

class CameraRig {
 public:
  virtual ~CameraRig() = default;
  virtual Status open() = 0;
  virtual void close() = 0;
  virtual size_t cameraCount() const = 0;
  virtual const CameraInfo& info(size_t camera) const = 0;
  // Fills `out` (views into the rig's own buffers). An error when a camera stops or the data ends;
  // endOfStream() tells the two apart for recorded data.
  virtual Status capture(FrameSet& out) = 0;
  virtual bool endOfStream() const { return false; }
};

}  // namespace bodynav::hal
