// Cameras through libcamera (CSI cameras on a Raspberry Pi, and anything else libcamera drives):
// one stream per camera, requests with buffers allocated once at open() and reused, completion
// handed from libcamera's thread to the loop through a queue, conversion to grey into the rig's
// preallocated buffers, and a rig that groups frames by timestamp like the v4l2 backend.
//
// Board file section (see board/rpi5-csi.yaml):
//   cameras: {backend: libcamera, buffers, sync_tolerance_ms, timeout_ms,
//             devices: [{name, id: (libcamera camera id; default: the n-th camera), width, height,
//                        yaw_deg, hfov_deg, ...}]}
#include <sys/mman.h>

#include <libcamera/libcamera.h>
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>

#include "bodynav/common/config_reader.h"
#include "bodynav/hal/board.h"
#include "bodynav/hal/internal/sections.h"

namespace bodynav::hal {
namespace {

namespace lc = libcamera;

struct LcSettings {
  std::vector<internal::CameraMount> mounts;
  std::vector<std::string> ids;  // empty string: the n-th camera libcamera lists
  int buffers = 4;
  double sync_tolerance_ms = 20;
  int timeout_ms = 3000;
};

class LcCamera {
 public:
  LcCamera(std::shared_ptr<lc::Camera> cam, const internal::CameraMount& mount)
      : cam_(std::move(cam)), mount_(mount) {}
  ~LcCamera() { close(); }

  Status open(int buffers) {
    const std::string who = "camera '" + mount_.info.name + "' (" + cam_->id() + ")";
    if (cam_->acquire() < 0) return makeError(who + ": cannot acquire (in use?)");
    acquired_ = true;
    // Grey straight from the sensor if it can, else a format whose first plane is luma, else RGB.
    const lc::PixelFormat prefs[] = {lc::formats::R8,   lc::formats::YUV420, lc::formats::NV12,
                                     lc::formats::YUYV, lc::formats::BGR888, lc::formats::RGB888};
    std::string offered;
    for (const auto& pf : prefs) {
      cfg_ = cam_->generateConfiguration({lc::StreamRole::Viewfinder});
      if (!cfg_ || cfg_->empty()) return fail(who + ": no stream configuration");
      lc::StreamConfiguration& sc = cfg_->at(0);
      sc.pixelFormat = pf;
      sc.size = lc::Size(static_cast<unsigned>(mount_.info.width),
                         static_cast<unsigned>(mount_.info.height));
      sc.bufferCount = static_cast<unsigned>(buffers);
      if (cfg_->validate() == lc::CameraConfiguration::Invalid) continue;
      if (sc.pixelFormat != pf) {
        offered += (offered.empty() ? "" : ", ") + sc.pixelFormat.toString();
        continue;
      }
      if (static_cast<int>(sc.size.width) != mount_.info.width ||
          static_cast<int>(sc.size.height) != mount_.info.height)
        return fail(who + ": offers " + sc.size.toString() + " instead of " +
                    std::to_string(mount_.info.width) + "x" + std::to_string(mount_.info.height));
      format_ = pf;
      break;
    }
    if (!format_.isValid())
      return fail(who + ": none of R8, YUV420, NV12, YUYV, BGR888, RGB888 (offers " + offered +
                  ")");
    if (cam_->configure(cfg_.get()) < 0) return fail(who + ": configure failed");
    const lc::StreamConfiguration& sc = cfg_->at(0);
    stream_ = sc.stream();
    stride_ = static_cast<int>(sc.stride);
    alloc_ = std::make_unique<lc::FrameBufferAllocator>(cam_);
    if (alloc_->allocate(stream_) < 0) return fail(who + ": cannot allocate buffers");
    for (const auto& fb : alloc_->buffers(stream_)) {
      const auto& plane = fb->planes()[0];
      const size_t map_len = plane.offset + plane.length;
      void* base = mmap(nullptr, map_len, PROT_READ, MAP_SHARED, plane.fd.get(), 0);
      if (base == MAP_FAILED) return fail(who + ": cannot map a buffer");
      maps_[fb.get()] = Mapped{base, map_len, static_cast<const uint8_t*>(base) + plane.offset};
      auto req = cam_->createRequest();
      if (!req || req->addBuffer(stream_, fb.get()) < 0)
        return fail(who + ": cannot make a request");
      requests_.push_back(std::move(req));
    }
    grey_.assign(static_cast<size_t>(mount_.info.width) * mount_.info.height, 0);
    cam_->requestCompleted.connect(this, &LcCamera::completed);
    if (cam_->start() < 0) return fail(who + ": cannot start");
    started_ = true;
    for (auto& r : requests_)
      if (cam_->queueRequest(r.get()) < 0) return fail(who + ": cannot queue a request");
    who_ = who;
    return {};
  }

  void close() {
    if (started_) cam_->stop();  // completes (cancels) every queued request
    started_ = false;
    cam_->requestCompleted.disconnect(this);
    {
      std::lock_guard lk(mu_);
      done_.clear();
    }
    requests_.clear();
    for (auto& [fb, m] : maps_) munmap(m.base, m.length);
    maps_.clear();
    if (alloc_ && stream_) alloc_->free(stream_);
    alloc_.reset();
    if (acquired_) cam_->release();
    acquired_ = false;
    cfg_.reset();
    stream_ = nullptr;
  }

  // Newest completed frame (waiting up to timeout_ms for one); older completions are requeued.
  Status grab(int timeout_ms, bool next_only) {
    lc::Request* r = nullptr;
    {
      std::unique_lock lk(mu_);
      if (!cv_.wait_for(lk, std::chrono::milliseconds(timeout_ms), [&] { return !done_.empty(); }))
        return makeError(who_ + ": no frame for " + std::to_string(timeout_ms) + " ms");
      if (next_only) {
        r = done_.front();
        done_.pop_front();
      } else {
        r = done_.back();
        done_.pop_back();
      }
      while (!next_only && !done_.empty()) {
        requeue(done_.front());
        done_.pop_front();
      }
    }
    lc::FrameBuffer* fb = r->buffers().begin()->second;
    const lc::FrameMetadata& md = fb->metadata();
    Status st = {};
    if (md.status != lc::FrameMetadata::FrameSuccess)
      st = makeError(who_ + ": frame failed");
    else
      convert(maps_.at(fb).data);
    t_ns_ = static_cast<int64_t>(md.timestamp);
    sequence_ = md.sequence;
    requeue(r);
    return st;
  }

  const uint8_t* grey() const { return grey_.data(); }
  int64_t tNs() const { return t_ns_; }
  uint64_t sequence() const { return sequence_; }
  std::string formatName() const { return format_.toString(); }

 private:
  struct Mapped {
    void* base = nullptr;
    size_t length = 0;
    const uint8_t* data = nullptr;
  };

  Status fail(const std::string& what) {
    close();
    return makeError(what);
  }

  // libcamera's thread: only hand the request over.
  void completed(lc::Request* r) {
    if (r->status() == lc::Request::RequestCancelled) return;
    std::lock_guard lk(mu_);
    done_.push_back(r);
    cv_.notify_all();
  }

  void requeue(lc::Request* r) {
    r->reuse(lc::Request::ReuseBuffers);
    (void)cam_->queueRequest(r);
  }

  void convert(const uint8_t* src) {
    const int w = mount_.info.width, h = mount_.info.height;
    for (int y = 0; y < h; ++y) {
      const uint8_t* row = src + static_cast<size_t>(y) * stride_;
      uint8_t* out = &grey_[static_cast<size_t>(y) * w];
      if (format_ == lc::formats::YUYV) {
        for (int x = 0; x < w; ++x) out[x] = row[2 * x];
      } else if (format_ == lc::formats::BGR888 || format_ == lc::formats::RGB888) {
        // libcamera's BGR888 is stored B, G, R in memory... as the DRM fourcc says: R at byte 2.
        const bool r_last = format_ == lc::formats::BGR888;
        for (int x = 0; x < w; ++x) {
          const uint8_t* p = row + 3 * x;
          const int r = r_last ? p[2] : p[0], g = p[1], b = r_last ? p[0] : p[2];
          out[x] = static_cast<uint8_t>((77 * r + 150 * g + 29 * b) >> 8);
        }
      } else {  // R8, and the luma plane of YUV420 / NV12
        std::copy(row, row + w, out);
      }
    }
  }

  std::shared_ptr<lc::Camera> cam_;
  internal::CameraMount mount_;
  std::string who_;
  std::unique_ptr<lc::CameraConfiguration> cfg_;
  lc::Stream* stream_ = nullptr;
  lc::PixelFormat format_;
  int stride_ = 0;
  std::unique_ptr<lc::FrameBufferAllocator> alloc_;
  std::vector<std::unique_ptr<lc::Request>> requests_;
  std::map<lc::FrameBuffer*, Mapped> maps_;
  std::vector<uint8_t> grey_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<lc::Request*> done_;
  bool acquired_ = false, started_ = false;
  int64_t t_ns_ = 0;
  uint64_t sequence_ = 0;
};

class LibcameraRig final : public CameraRig {
 public:
  explicit LibcameraRig(LcSettings s) : s_(std::move(s)) {}
  ~LibcameraRig() override { close(); }

  Status open() override {
    close();
    manager_ = std::make_unique<lc::CameraManager>();
    if (manager_->start() < 0) {
      manager_.reset();
      return makeError("libcamera: camera manager does not start");
    }
    // The camera list is let go before any close(): a camera still referenced when the manager
    // stops outlives its pipeline.
    Status st = openCameras();
    if (!st) close();
    if (!st) return st;
    index_ = 0;
    return {};
  }

  void close() override {
    cams_.clear();
    if (manager_) manager_->stop();
    manager_.reset();
  }

  size_t cameraCount() const override { return s_.mounts.size(); }
  const CameraInfo& info(size_t c) const override { return s_.mounts[c].info; }
  std::string formatOf(size_t c) const { return cams_[c]->formatName(); }

  Status capture(FrameSet& out) override {
    if (cams_.size() != s_.mounts.size()) return makeError("libcamera rig: capture before open");
    for (auto& c : cams_)
      if (auto st = c->grab(s_.timeout_ms, false); !st) return st;
    const int64_t tol = static_cast<int64_t>(s_.sync_tolerance_ms * 1e6);
    for (int step = 0;; ++step) {
      size_t oldest = 0;
      int64_t lo = cams_[0]->tNs(), hi = lo;
      for (size_t c = 1; c < cams_.size(); ++c) {
        if (cams_[c]->tNs() < lo) {
          lo = cams_[c]->tNs();
          oldest = c;
        }
        hi = std::max(hi, cams_[c]->tNs());
      }
      if (hi - lo <= tol) break;
      if (step >= 4 * s_.buffers * static_cast<int>(cams_.size()))
        return makeError("libcamera rig: cameras do not meet within " +
                         std::to_string(s_.sync_tolerance_ms) + " ms");
      if (auto st = cams_[oldest]->grab(s_.timeout_ms, true); !st) return st;
    }
    out.frames.resize(cams_.size());
    for (size_t c = 0; c < cams_.size(); ++c) {
      Frame& f = out.frames[c];
      f.data = cams_[c]->grey();
      f.width = s_.mounts[c].info.width;
      f.height = s_.mounts[c].info.height;
      f.stride_bytes = f.width;
      f.t_ns = cams_[c]->tNs();
      f.sequence = cams_[c]->sequence();
    }
    out.t_ns = cams_[0]->tNs();
    out.index = index_++;
    return {};
  }

  Status openCameras() {
    const auto all = manager_->cameras();
    for (size_t i = 0; i < s_.mounts.size(); ++i) {
      std::shared_ptr<lc::Camera> cam;
      if (!s_.ids[i].empty())
        cam = manager_->get(s_.ids[i]);
      else if (i < all.size())
        cam = all[i];
      if (!cam) {
        std::string listed;
        for (const auto& c : all) listed += (listed.empty() ? "" : ", ") + ("'" + c->id() + "'");
        return makeError(
            "camera '" + s_.mounts[i].info.name + "': libcamera has no camera " +
            (s_.ids[i].empty() ? "number " + std::to_string(i) : "'" + s_.ids[i] + "'") +
            " (it lists " + (listed.empty() ? "none" : listed) + ")");
      }
      cams_.push_back(std::make_unique<LcCamera>(cam, s_.mounts[i]));
      if (auto st = cams_.back()->open(s_.buffers); !st) return st;
    }
    return {};
  }

 private:
  LcSettings s_;
  std::unique_ptr<lc::CameraManager> manager_;
  std::vector<std::unique_ptr<LcCamera>> cams_;
  uint64_t index_ = 0;
};

}  // namespace

void registerLibcameraBackends(Registry& r) {
  r.addCameraRig("libcamera",
                 [](config::Reader& s, BuildContext&) -> Result<std::unique_ptr<CameraRig>> {
                   LcSettings l;
                   l.mounts = internal::readCameraMounts(
                       s, [&](config::Reader& d, size_t) { l.ids.push_back(d.string("id", "")); });
                   l.buffers = static_cast<int>(s.integer("buffers", 2, 32, 4));
                   l.sync_tolerance_ms = s.number("sync_tolerance_ms", 0.1, 1000, 20);
                   l.timeout_ms = static_cast<int>(s.integer("timeout_ms", 50, 60000, 3000));
                   return std::unique_ptr<CameraRig>(std::make_unique<LibcameraRig>(std::move(l)));
                 });
}

}  // namespace bodynav::hal
