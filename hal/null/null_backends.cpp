// The null backend: devices that accept every command and do nothing. Cameras give black frames of
// the sizes the board file states (useful to run the loop with no hardware at all).
#include <vector>

#include "bodynav/common/config_reader.h"
#include "bodynav/hal/board.h"
#include "bodynav/hal/internal/sections.h"

namespace bodynav::hal {
namespace {

class NullCameraRig final : public CameraRig {
 public:
  NullCameraRig(std::vector<internal::CameraMount> mounts, Clock* clock)
      : mounts_(std::move(mounts)), clock_(clock) {}
  Status open() override {
    buffers_.clear();
    for (const auto& m : mounts_)
      buffers_.emplace_back(static_cast<size_t>(m.info.width) * m.info.height, uint8_t{0});
    open_ = true;
    return {};
  }
  void close() override { open_ = false; }
  size_t cameraCount() const override { return mounts_.size(); }
  const CameraInfo& info(size_t c) const override { return mounts_[c].info; }
  Status capture(FrameSet& out) override {
    if (!open_) return makeError("null camera rig: capture before open");
    out.frames.resize(mounts_.size());
    const int64_t t = clock_ ? clock_->nowNs() : 0;
    for (size_t c = 0; c < mounts_.size(); ++c) {
      Frame& f = out.frames[c];
      f.data = buffers_[c].data();
      f.width = mounts_[c].info.width;
      f.height = mounts_[c].info.height;
      f.stride_bytes = f.width;
      f.t_ns = t;
      f.sequence = count_;
    }
    out.t_ns = t;
    out.index = count_++;
    return {};
  }

 private:
  std::vector<internal::CameraMount> mounts_;
  Clock* clock_;
  std::vector<std::vector<uint8_t>> buffers_;
  uint64_t count_ = 0;
  bool open_ = false;
};

class NullBelt final : public HapticBelt {
 public:
  explicit NullBelt(std::vector<double> az) : az_(std::move(az)) {}
  Status open() override { return {}; }
  void close() override {}
  size_t motorCount() const override { return az_.size(); }
  double motorAzimuthDeg(size_t m) const override { return az_[m]; }
  Status set(size_t motor, const MotorPattern&) override {
    if (motor >= az_.size()) return makeError("null belt: no motor " + std::to_string(motor));
    return {};
  }
  Status allOff() override { return {}; }

 private:
  std::vector<double> az_;
};

class NullAudio final : public AudioSink {
 public:
  Status open() override { return {}; }
  void close() override {}
  Status play(const AudioCue&) override { return {}; }
};

class NullButtons final : public Buttons {
 public:
  explicit NullButtons(std::vector<std::string> names) : names_(std::move(names)) {}
  Status open() override { return {}; }
  void close() override {}
  size_t buttonCount() const override { return names_.size(); }
  const std::string& name(size_t b) const override { return names_[b]; }
  bool poll(ButtonEvent&) override { return false; }

 private:
  std::vector<std::string> names_;
};

}  // namespace

void registerNullBackends(Registry& r) {
  r.addCameraRig(
      "null", [](config::Reader& s, BuildContext& ctx) -> Result<std::unique_ptr<CameraRig>> {
        return std::unique_ptr<CameraRig>(
            std::make_unique<NullCameraRig>(internal::readCameraMounts(s), ctx.board.clock.get()));
      });
  r.addBelt("null", [](config::Reader& s, BuildContext&) -> Result<std::unique_ptr<HapticBelt>> {
    return std::unique_ptr<HapticBelt>(std::make_unique<NullBelt>(internal::readMotorAzimuths(s)));
  });
  r.addAudio("null", [](config::Reader&, BuildContext&) -> Result<std::unique_ptr<AudioSink>> {
    return std::unique_ptr<AudioSink>(std::make_unique<NullAudio>());
  });
  r.addButtons("null", [](config::Reader& s, BuildContext&) -> Result<std::unique_ptr<Buttons>> {
    return std::unique_ptr<Buttons>(std::make_unique<NullButtons>(internal::readButtonNames(s)));
  });
}

}  // namespace bodynav::hal
