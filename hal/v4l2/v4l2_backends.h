// Video4Linux cameras: mmap streaming with a fixed buffer count, conversion to grey into buffers
// allocated at open(), kernel (monotonic) timestamps, and a rig that groups the cameras' frames by
// timestamp. A camera that disappears is reported at once and reopened with back-off.
//
// Board file section (see board/rpi4-usb4.yaml):
//   cameras: {backend: v4l2, fps, buffers, sync_tolerance_ms, retry_ms, retry_max_ms, timeout_ms,
//             devices: [{name, device: /dev/v4l/by-path/..., format: auto|grey|yuyv|mjpeg,
//                        width, height, yaw_deg, hfov_deg, ...}]}
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bodynav/hal/camera.h"
#include "bodynav/hal/internal/sections.h"

namespace bodynav::hal::v4l2 {

enum class PixelFormat : uint8_t { Auto, Grey, Yuyv, Mjpeg };

struct CameraSettings {
  internal::CameraMount mount;
  std::string device;  // /dev/videoN or a stable link under /dev/v4l/by-id, /dev/v4l/by-path
  PixelFormat format = PixelFormat::Auto;
};

struct RigSettings {
  std::vector<CameraSettings> cameras;
  double fps = 30;
  int buffers = 4;
  double sync_tolerance_ms = 20;
  int retry_ms = 200;  // first reopen attempt after a loss; doubles up to retry_max_ms
  int retry_max_ms = 5000;
  int timeout_ms = 2000;  // no frame for this long counts as a lost camera
};

// One frame in `format` converted to 8-bit grey into `grey` (width x height, rows packed): GREY
// rows copied and YUYV's luma taken from rows `stride` bytes apart; MJPEG (`bytes` long) decoded,
// and a frame of another size is an error. What the camera does with each frame it takes.
Status frameToGrey(PixelFormat format, const uint8_t* src, size_t bytes, int width, int height,
                   int stride, uint8_t* grey);

// One capture device. Not thread-safe; the rig drives it from the loop.
class V4l2Camera {
 public:
  explicit V4l2Camera(const CameraSettings& s, const RigSettings& rig);
  ~V4l2Camera();
  V4l2Camera(const V4l2Camera&) = delete;
  V4l2Camera& operator=(const V4l2Camera&) = delete;

  Status open();
  void close();
  bool isOpen() const { return fd_ >= 0; }
  // Takes the newest queued frame (waiting up to timeout_ms for one) and converts it to grey.
  Status grabLatest();
  // Waits for the next frame (not the newest): used to move a camera that lags behind the others.
  Status grabNext();
  const std::string& device() const { return s_.device; }
  const std::string& resolvedPath() const { return path_; }
  PixelFormat format() const { return format_; }
  double fps() const { return fps_; }
  const uint8_t* grey() const { return grey_.data(); }
  int width() const { return width_; }
  int height() const { return height_; }
  int64_t tNs() const { return t_ns_; }
  uint64_t sequence() const { return sequence_; }

 private:
  struct Mapped {
    void* data = nullptr;
    size_t length = 0;
  };
  Status fail(const std::string& what) const;
  Status waitReadable(int timeout_ms);
  Status convert(int index, size_t bytes);

  CameraSettings s_;
  const RigSettings& rig_;
  std::string path_;
  int fd_ = -1;
  PixelFormat format_ = PixelFormat::Auto;
  int width_ = 0, height_ = 0, stride_ = 0;
  double fps_ = 0;
  std::vector<Mapped> buffers_;
  std::vector<uint8_t> grey_;
  int64_t t_ns_ = 0;
  uint64_t sequence_ = 0;
};

class V4l2Rig final : public CameraRig {
 public:
  explicit V4l2Rig(RigSettings s);
  ~V4l2Rig() override;
  Status open() override;
  void close() override;
  size_t cameraCount() const override { return s_.cameras.size(); }
  const CameraInfo& info(size_t c) const override { return s_.cameras[c].mount.info; }
  Status capture(FrameSet& out) override;
  V4l2Camera& camera(size_t c) { return *cams_[c]; }
  // How many times a camera was lost and came back.
  uint64_t losses() const { return losses_; }
  uint64_t recoveries() const { return recoveries_; }

 private:
  struct Health {
    bool lost = false;
    int64_t retry_at_ns = 0;
    int backoff_ms = 0;
  };
  Status lose(size_t c, const std::string& why);

  RigSettings s_;
  std::vector<std::unique_ptr<V4l2Camera>> cams_;
  std::vector<Health> health_;
  uint64_t index_ = 0, losses_ = 0, recoveries_ = 0;
};

}  // namespace bodynav::hal::v4l2
