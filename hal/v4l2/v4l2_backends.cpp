#include "v4l2_backends.h"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "bodynav/common/config_reader.h"
#include "bodynav/hal/board.h"

namespace bodynav::hal::v4l2 {
namespace {

int64_t monoNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

int xioctl(int fd, unsigned long req, void* arg) {
  int r;
  do r = ioctl(fd, req, arg);
  while (r < 0 && errno == EINTR);
  return r;
}

const char* formatName(PixelFormat f) {
  switch (f) {
    case PixelFormat::Grey:
      return "GREY";
    case PixelFormat::Yuyv:
      return "YUYV";
    case PixelFormat::Mjpeg:
      return "MJPEG";
    case PixelFormat::Auto:
      break;
  }
  return "auto";
}

uint32_t fourcc(PixelFormat f) {
  switch (f) {
    case PixelFormat::Grey:
      return V4L2_PIX_FMT_GREY;
    case PixelFormat::Yuyv:
      return V4L2_PIX_FMT_YUYV;
    case PixelFormat::Mjpeg:
      return V4L2_PIX_FMT_MJPEG;
    case PixelFormat::Auto:
      break;
  }
  return 0;
}

}  // namespace

// -------------------------------------------------------------------------------------- camera

V4l2Camera::V4l2Camera(const CameraSettings& s, const RigSettings& rig) : s_(s), rig_(rig) {}

V4l2Camera::~V4l2Camera() {
  close();
}

Status V4l2Camera::fail(const std::string& what) const {
  return makeError("camera '" + s_.mount.info.name + "' (" + s_.device + "): " + what);
}

Status V4l2Camera::open() {
  close();
  std::error_code ec;
  path_ = std::filesystem::canonical(s_.device, ec).string();
  if (ec) return fail("not present (" + ec.message() + ")");
  fd_ = ::open(path_.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) return fail(std::string("cannot open: ") + std::strerror(errno));
  auto bail = [&](const std::string& what) {
    const Status st = fail(what);
    close();
    return st;
  };
  v4l2_capability cap{};
  if (xioctl(fd_, VIDIOC_QUERYCAP, &cap) < 0)
    return bail(std::string("not a V4L2 device: ") + std::strerror(errno));
  const uint32_t caps =
      (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
  if (!(caps & V4L2_CAP_VIDEO_CAPTURE)) return bail("not a single-planar video capture device");
  if (!(caps & V4L2_CAP_STREAMING)) return bail("does not support streaming I/O");

  // Formats the driver offers, and the one to use.
  std::vector<uint32_t> offered;
  for (uint32_t i = 0;; ++i) {
    v4l2_fmtdesc d{};
    d.index = i;
    d.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (xioctl(fd_, VIDIOC_ENUM_FMT, &d) < 0) break;
    offered.push_back(d.pixelformat);
  }
  auto offers = [&](PixelFormat f) {
    return std::find(offered.begin(), offered.end(), fourcc(f)) != offered.end();
  };
  format_ = s_.format;
  if (format_ == PixelFormat::Auto) {
    for (PixelFormat f : {PixelFormat::Grey, PixelFormat::Yuyv, PixelFormat::Mjpeg})
      if (offers(f)) {
        format_ = f;
        break;
      }
    if (format_ == PixelFormat::Auto) return bail("offers none of GREY, YUYV, MJPEG");
  } else if (!offers(format_)) {
    return bail(std::string("does not offer ") + formatName(format_));
  }

  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  fmt.fmt.pix.width = static_cast<uint32_t>(s_.mount.info.width);
  fmt.fmt.pix.height = static_cast<uint32_t>(s_.mount.info.height);
  fmt.fmt.pix.pixelformat = fourcc(format_);
  fmt.fmt.pix.field = V4L2_FIELD_NONE;
  if (xioctl(fd_, VIDIOC_S_FMT, &fmt) < 0)
    return bail(std::string("VIDIOC_S_FMT: ") + std::strerror(errno));
  if (fmt.fmt.pix.pixelformat != fourcc(format_))
    return bail(std::string("driver refused ") + formatName(format_));
  if (static_cast<int>(fmt.fmt.pix.width) != s_.mount.info.width ||
      static_cast<int>(fmt.fmt.pix.height) != s_.mount.info.height)
    return bail("driver offers " + std::to_string(fmt.fmt.pix.width) + "x" +
                std::to_string(fmt.fmt.pix.height) + " instead of " +
                std::to_string(s_.mount.info.width) + "x" + std::to_string(s_.mount.info.height) +
                " in " + formatName(format_));
  width_ = static_cast<int>(fmt.fmt.pix.width);
  height_ = static_cast<int>(fmt.fmt.pix.height);
  stride_ = static_cast<int>(fmt.fmt.pix.bytesperline);

  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  parm.parm.capture.timeperframe.numerator = 1000;
  parm.parm.capture.timeperframe.denominator = static_cast<uint32_t>(rig_.fps * 1000);
  fps_ = rig_.fps;
  if (xioctl(fd_, VIDIOC_S_PARM, &parm) == 0 && parm.parm.capture.timeperframe.numerator > 0)
    fps_ = static_cast<double>(parm.parm.capture.timeperframe.denominator) /
           parm.parm.capture.timeperframe.numerator;

  v4l2_requestbuffers req{};
  req.count = static_cast<uint32_t>(rig_.buffers);
  req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  req.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd_, VIDIOC_REQBUFS, &req) < 0)
    return bail(std::string("VIDIOC_REQBUFS: ") + std::strerror(errno));
  if (req.count < 2) return bail("driver gave " + std::to_string(req.count) + " buffers, needs 2");
  buffers_.assign(req.count, Mapped{});
  for (uint32_t i = 0; i < req.count; ++i) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    b.index = i;
    if (xioctl(fd_, VIDIOC_QUERYBUF, &b) < 0)
      return bail(std::string("VIDIOC_QUERYBUF: ") + std::strerror(errno));
    void* p = mmap(nullptr, b.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, b.m.offset);
    if (p == MAP_FAILED) return bail(std::string("mmap: ") + std::strerror(errno));
    buffers_[i] = Mapped{p, b.length};
    if (xioctl(fd_, VIDIOC_QBUF, &b) < 0)
      return bail(std::string("VIDIOC_QBUF: ") + std::strerror(errno));
  }
  grey_.assign(static_cast<size_t>(width_) * height_, uint8_t{0});
  v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(fd_, VIDIOC_STREAMON, &type) < 0)
    return bail(std::string("VIDIOC_STREAMON: ") + std::strerror(errno));
  return {};
}

void V4l2Camera::close() {
  if (fd_ >= 0) {
    v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    (void)xioctl(fd_, VIDIOC_STREAMOFF, &type);
  }
  for (auto& m : buffers_)
    if (m.data) munmap(m.data, m.length);
  buffers_.clear();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Status V4l2Camera::waitReadable(int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  int r;
  do r = ::poll(&p, 1, timeout_ms);
  while (r < 0 && errno == EINTR);
  if (r < 0) return fail(std::string("poll: ") + std::strerror(errno));
  if (r == 0) return fail("no frame for " + std::to_string(timeout_ms) + " ms");
  if (p.revents & (POLLERR | POLLHUP | POLLNVAL)) {
    if (!std::filesystem::exists(path_)) return fail("device removed");
    if (!(p.revents & POLLIN)) return fail("device error (poll)");
  }
  return {};
}

Status frameToGrey(PixelFormat format, const uint8_t* src, size_t bytes, int width, int height,
                   int stride, uint8_t* grey) {
  switch (format) {
    case PixelFormat::Grey:
      for (int y = 0; y < height; ++y)
        std::memcpy(grey + static_cast<size_t>(y) * width, src + static_cast<size_t>(y) * stride,
                    static_cast<size_t>(width));
      return {};
    case PixelFormat::Yuyv:
      for (int y = 0; y < height; ++y) {
        const uint8_t* row = src + static_cast<size_t>(y) * stride;
        uint8_t* out = grey + static_cast<size_t>(y) * width;
        for (int x = 0; x < width; ++x) out[x] = row[2 * x];
      }
      return {};
    case PixelFormat::Mjpeg: {
      // Decoded into a Mat of its own, then copied: given an output Mat, OpenCV's imdecode returns
      // that Mat untouched when it cannot read the frame's header (4.6), which passed a corrupt
      // frame off as a good one showing the last frame's pixels.
      const cv::Mat buf(1, static_cast<int>(bytes), CV_8UC1, const_cast<uint8_t*>(src));
      const cv::Mat decoded = cv::imdecode(buf, cv::IMREAD_GRAYSCALE);
      if (decoded.empty()) return makeError("undecodable MJPEG frame");
      if (decoded.cols != width || decoded.rows != height)
        return makeError("MJPEG frame is " + std::to_string(decoded.cols) + "x" +
                         std::to_string(decoded.rows));
      decoded.copyTo(cv::Mat(height, width, CV_8UC1, grey));
      return {};
    }
    case PixelFormat::Auto:
      break;
  }
  return makeError("no format negotiated");
}

Status V4l2Camera::convert(int index, size_t bytes) {
  const auto* src = static_cast<const uint8_t*>(buffers_[static_cast<size_t>(index)].data);
  const Status st = frameToGrey(format_, src, bytes, width_, height_, stride_, grey_.data());
  return st ? st : fail(st.message());
}

Status V4l2Camera::grabLatest() {
  if (fd_ < 0) return fail("not open");
  int have = -1;
  v4l2_buffer last{};
  for (;;) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    if (xioctl(fd_, VIDIOC_DQBUF, &b) < 0) {
      if (errno == EAGAIN) {
        if (have >= 0) break;
        if (auto st = waitReadable(rig_.timeout_ms); !st) return st;
        continue;
      }
      if (errno == ENODEV || !std::filesystem::exists(path_)) return fail("device removed");
      return fail(std::string("VIDIOC_DQBUF: ") + std::strerror(errno));
    }
    if (have >= 0) (void)xioctl(fd_, VIDIOC_QBUF, &last);  // an older frame: give it back
    last = b;
    have = static_cast<int>(b.index);
  }
  Status st = {};
  if (last.flags & V4L2_BUF_FLAG_ERROR) st = fail("frame with error flag");
  if (st) st = convert(have, last.bytesused);
  if ((last.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC)
    t_ns_ = static_cast<int64_t>(last.timestamp.tv_sec) * 1'000'000'000 +
            static_cast<int64_t>(last.timestamp.tv_usec) * 1000;
  else
    t_ns_ = monoNs();
  sequence_ = last.sequence;
  if (xioctl(fd_, VIDIOC_QBUF, &last) < 0 && st)
    st = fail(std::string("VIDIOC_QBUF: ") + std::strerror(errno));
  return st;
}

Status V4l2Camera::grabNext() {
  if (auto st = waitReadable(rig_.timeout_ms); !st) return st;
  return grabLatest();
}

// ----------------------------------------------------------------------------------------- rig

V4l2Rig::V4l2Rig(RigSettings s) : s_(std::move(s)) {
  for (const auto& c : s_.cameras) cams_.push_back(std::make_unique<V4l2Camera>(c, s_));
  health_.assign(cams_.size(), Health{});
}

V4l2Rig::~V4l2Rig() {
  close();
}

Status V4l2Rig::open() {
  for (auto& c : cams_)
    if (auto st = c->open(); !st) {
      close();
      return st;
    }
  health_.assign(cams_.size(), Health{});
  index_ = 0;
  return {};
}

void V4l2Rig::close() {
  for (auto& c : cams_) c->close();
}

Status V4l2Rig::lose(size_t c, const std::string& why) {
  cams_[c]->close();
  health_[c].lost = true;
  health_[c].backoff_ms = s_.retry_ms;
  health_[c].retry_at_ns = monoNs() + s_.retry_ms * 1'000'000LL;
  ++losses_;
  return makeError(why + "; retrying every " + std::to_string(s_.retry_ms) + " ms and up");
}

Status V4l2Rig::capture(FrameSet& out) {
  const int64_t now = monoNs();
  for (size_t c = 0; c < cams_.size(); ++c) {
    Health& h = health_[c];
    if (!h.lost) continue;
    if (now < h.retry_at_ns)
      return makeError("camera '" + info(c).name + "' (" + cams_[c]->device() +
                       "): unavailable, next attempt in " +
                       std::to_string((h.retry_at_ns - now) / 1'000'000) + " ms");
    if (auto st = cams_[c]->open(); !st) {
      h.backoff_ms = std::min(h.backoff_ms * 2, s_.retry_max_ms);
      h.retry_at_ns = now + h.backoff_ms * 1'000'000LL;
      return makeError(st.message() + "; next attempt in " + std::to_string(h.backoff_ms) + " ms");
    }
    h = Health{};
    ++recoveries_;
  }
  for (size_t c = 0; c < cams_.size(); ++c)
    if (auto st = cams_[c]->grabLatest(); !st) return lose(c, st.message());
  // Move the camera with the oldest frame on until all frames fall within the tolerance.
  const int64_t tol_ns = static_cast<int64_t>(s_.sync_tolerance_ms * 1e6);
  const int max_steps = 4 * s_.buffers * static_cast<int>(cams_.size());
  for (int step = 0;; ++step) {
    size_t oldest = 0;
    int64_t lo = cams_[0]->tNs(), hi = lo;
    for (size_t c = 1; c < cams_.size(); ++c) {
      const int64_t t = cams_[c]->tNs();
      if (t < lo) {
        lo = t;
        oldest = c;
      }
      hi = std::max(hi, t);
    }
    if (hi - lo <= tol_ns) break;
    if (step >= max_steps)
      return makeError("cameras do not meet within " + std::to_string(s_.sync_tolerance_ms) +
                       " ms (spread " + std::to_string((hi - lo) / 1'000'000) + " ms)");
    if (auto st = cams_[oldest]->grabNext(); !st) return lose(oldest, st.message());
  }
  out.frames.resize(cams_.size());
  for (size_t c = 0; c < cams_.size(); ++c) {
    Frame& f = out.frames[c];
    f.data = cams_[c]->grey();
    f.width = cams_[c]->width();
    f.height = cams_[c]->height();
    f.stride_bytes = f.width;
    f.t_ns = cams_[c]->tNs();
    f.sequence = cams_[c]->sequence();
  }
  out.t_ns = cams_[0]->tNs();
  out.index = index_++;
  return {};
}

// ------------------------------------------------------------------------------------ registry

namespace {

Result<std::unique_ptr<CameraRig>> makeRig(config::Reader& s, BuildContext&) {
  RigSettings r;
  std::vector<std::string> devices;
  std::vector<PixelFormat> formats;
  auto mounts = internal::readCameraMounts(s, [&](config::Reader& d, size_t) {
    devices.push_back(d.string("device"));
    const std::string f = d.choice("format", {"auto", "grey", "yuyv", "mjpeg"}, "auto");
    formats.push_back(f == "grey"    ? PixelFormat::Grey
                      : f == "yuyv"  ? PixelFormat::Yuyv
                      : f == "mjpeg" ? PixelFormat::Mjpeg
                                     : PixelFormat::Auto);
  });
  for (size_t i = 0; i < mounts.size(); ++i)
    r.cameras.push_back(CameraSettings{mounts[i], devices[i], formats[i]});
  r.fps = s.number("fps", 1, 240, 30);
  r.buffers = static_cast<int>(s.integer("buffers", 2, 32, 4));
  r.sync_tolerance_ms = s.number("sync_tolerance_ms", 0.1, 1000, 20);
  r.retry_ms = static_cast<int>(s.integer("retry_ms", 10, 60000, 200));
  r.retry_max_ms = static_cast<int>(s.integer("retry_max_ms", r.retry_ms, 600000, 5000));
  r.timeout_ms = static_cast<int>(s.integer("timeout_ms", 50, 60000, 2000));
  return std::unique_ptr<CameraRig>(std::make_unique<V4l2Rig>(std::move(r)));
}

}  // namespace
}  // namespace bodynav::hal::v4l2

namespace bodynav::hal {

void registerV4l2Backends(Registry& r) {
  r.addCameraRig("v4l2", v4l2::makeRig);
}

}  // namespace bodynav::hal
