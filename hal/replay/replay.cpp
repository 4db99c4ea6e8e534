#include "replay.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "bodynav/common/config_reader.h"
#include "bodynav/hal/board.h"

namespace fs = std::filesystem;

namespace bodynav::hal::replay {

namespace {

constexpr const char* kFormat = "bodynav-dataset-1";

std::string frameName(uint64_t frame) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%06llu.png", static_cast<unsigned long long>(frame));
  return buf;
}

}  // namespace

Result<DatasetInfo> readDataset(const std::string& dir) {
  DatasetInfo info;
  const std::string meta = (fs::path(dir) / "dataset.yaml").string();
  if (!fs::exists(meta)) return makeError(meta + ": not found (not a bodynav dataset folder)");
  try {
    auto r = config::Reader::fromFile(meta);
    r.choice("format", {kFormat});
    info.rate_hz = r.number("rate_hz", 0.1, 1000);
    info.source = r.string("source", "");
    r.boolean("ground_truth_pose", false);
    for (auto& c : r.sequence("cameras")) {
      CameraInfo ci;
      ci.name = c.string("name");
      ci.width = static_cast<int>(c.integer("width", 16, 8192));
      ci.height = static_cast<int>(c.integer("height", 16, 8192));
      ci.nominal_yaw_deg = c.number("nominal_yaw_deg", -360, 360, 0);
      ci.nominal_hfov_deg = c.number("nominal_hfov_deg", 0, 360, 0);
      if (ci.name.find('/') != std::string::npos || ci.name.empty() || ci.name[0] == '.')
        c.fail("name", "'" + ci.name + "' is not a plain folder name");
      info.cameras.push_back(ci);
    }
    if (info.cameras.empty()) r.fail("cameras", "the list is empty");
    r.finish();
  } catch (const config::ConfigError& e) {
    return makeError(e.what());
  }

  const std::string csv = (fs::path(dir) / "poses.csv").string();
  std::ifstream in(csv);
  if (!in) return makeError(csv + ": cannot open");
  std::string line;
  if (!std::getline(in, line)) return makeError(csv + ":1: empty file (expected a header)");
  bool with_pose;
  if (line == "frame,t_ns")
    with_pose = false;
  else if (line == "frame,t_ns,x_m,y_m,yaw_deg")
    with_pose = true;
  else
    return makeError(csv + ":1: unexpected header '" + line +
                     "' (expected frame,t_ns or frame,t_ns,x_m,y_m,yaw_deg)");
  int ln = 1;
  while (std::getline(in, line)) {
    ++ln;
    if (line.empty()) continue;
    PoseRecord rec;
    unsigned long long frame = 0;
    long long t = 0;
    int n;
    char tail = 0;
    if (with_pose) {
      n = std::sscanf(line.c_str(), "%llu,%lld,%lf,%lf,%lf%c", &frame, &t, &rec.x_m, &rec.y_m,
                      &rec.yaw_deg, &tail);
      rec.has_pose = true;
      if (n != 5)
        return makeError(csv + ":" + std::to_string(ln) + ": malformed row '" + line + "'");
    } else {
      n = std::sscanf(line.c_str(), "%llu,%lld%c", &frame, &t, &tail);
      if (n != 2)
        return makeError(csv + ":" + std::to_string(ln) + ": malformed row '" + line + "'");
    }
    rec.frame = frame;
    rec.t_ns = t;
    if (!info.records.empty() && rec.t_ns < info.records.back().t_ns)
      return makeError(csv + ":" + std::to_string(ln) + ": timestamp goes backwards");
    info.records.push_back(rec);
  }
  return info;
}

// ---------------------------------------------------------------------------------------------
struct DatasetWriter::Impl {
  std::string dir;
  std::vector<CameraInfo> cameras;
  bool with_pose = false;
  std::ofstream csv;
  uint64_t written = 0;
  std::vector<int> png_params{cv::IMWRITE_PNG_COMPRESSION, 1};
};

DatasetWriter::DatasetWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DatasetWriter::DatasetWriter(DatasetWriter&&) noexcept = default;
DatasetWriter& DatasetWriter::operator=(DatasetWriter&&) noexcept = default;
DatasetWriter::~DatasetWriter() = default;

Result<DatasetWriter> DatasetWriter::create(const std::string& dir, std::vector<CameraInfo> cameras,
                                            double rate_hz, const std::string& source,
                                            bool with_pose) {
  auto impl = std::make_unique<Impl>();
  impl->dir = dir;
  impl->cameras = std::move(cameras);
  impl->with_pose = with_pose;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return makeError(dir + ": cannot create folder: " + ec.message());
  for (const auto& c : impl->cameras) {
    fs::create_directories(fs::path(dir) / c.name, ec);
    if (ec)
      return makeError((fs::path(dir) / c.name).string() +
                       ": cannot create folder: " + ec.message());
  }
  {
    const std::string meta = (fs::path(dir) / "dataset.yaml").string();
    std::ofstream m(meta);
    if (!m) return makeError(meta + ": cannot write");
    m << "format: " << kFormat << "\n";
    m << "rate_hz: " << rate_hz << "\n";
    m << "source: \"" << source << "\"\n";
    m << "ground_truth_pose: " << (with_pose ? "true" : "false") << "\n";
    m << "cameras:\n";
    for (const auto& c : impl->cameras)
      m << "  - {name: " << c.name << ", width: " << c.width << ", height: " << c.height
        << ", nominal_yaw_deg: " << c.nominal_yaw_deg
        << ", nominal_hfov_deg: " << c.nominal_hfov_deg << "}\n";
    if (!m.flush()) return makeError(meta + ": write failed");
  }
  const std::string csv = (fs::path(dir) / "poses.csv").string();
  impl->csv.open(csv);
  if (!impl->csv) return makeError(csv + ": cannot write");
  impl->csv << (with_pose ? "frame,t_ns,x_m,y_m,yaw_deg\n" : "frame,t_ns\n");
  return DatasetWriter(std::move(impl));
}

Status DatasetWriter::write(const FrameSet& frames, const std::optional<PoseRecord>& pose) {
  auto& d = *impl_;
  if (frames.frames.size() != d.cameras.size())
    return makeError("dataset writer: frame set has " + std::to_string(frames.frames.size()) +
                     " cameras, the dataset " + std::to_string(d.cameras.size()));
  for (size_t c = 0; c < d.cameras.size(); ++c) {
    const Frame& f = frames.frames[c];
    cv::Mat img(f.height, f.width, CV_8UC1, const_cast<uint8_t*>(f.data), f.stride_bytes);
    const std::string path = (fs::path(d.dir) / d.cameras[c].name / frameName(d.written)).string();
    bool ok = false;
    try {
      ok = cv::imwrite(path, img, d.png_params);
    } catch (const cv::Exception& e) {
      return makeError(path + ": cannot write: " + e.what());
    }
    if (!ok) return makeError(path + ": cannot write (disk full or not writable?)");
  }
  char row[160];
  if (d.with_pose) {
    const PoseRecord p = pose.value_or(PoseRecord{});
    std::snprintf(row, sizeof row, "%llu,%lld,%.4f,%.4f,%.3f\n",
                  static_cast<unsigned long long>(d.written), static_cast<long long>(frames.t_ns),
                  p.x_m, p.y_m, p.yaw_deg);
  } else {
    std::snprintf(row, sizeof row, "%llu,%lld\n", static_cast<unsigned long long>(d.written),
                  static_cast<long long>(frames.t_ns));
  }
  d.csv << row;
  if (!d.csv) return makeError(d.dir + "/poses.csv: write failed (disk full?)");
  ++d.written;
  return {};
}

Status DatasetWriter::finish() {
  impl_->csv.flush();
  if (!impl_->csv) return makeError(impl_->dir + "/poses.csv: write failed (disk full?)");
  impl_->csv.close();
  return {};
}

uint64_t DatasetWriter::framesWritten() const {
  return impl_->written;
}

// ---------------------------------------------------------------------------------------------
struct ReplayCameraRig::Impl {
  std::string dir;
  bool loop = false;
  DatasetInfo info;
  std::vector<std::vector<uint8_t>> buffers;
  std::vector<uchar> file_bytes;
  size_t next = 0;
  const PoseRecord* last = nullptr;
  bool opened = false;
};

ReplayCameraRig::ReplayCameraRig(std::string dir, bool loop) : impl_(std::make_unique<Impl>()) {
  impl_->dir = std::move(dir);
  impl_->loop = loop;
}
ReplayCameraRig::~ReplayCameraRig() = default;

Status ReplayCameraRig::open() {
  auto info = readDataset(impl_->dir);
  if (!info) return info.error();
  impl_->info = std::move(info).value();
  impl_->buffers.clear();
  for (const auto& c : impl_->info.cameras)
    impl_->buffers.emplace_back(static_cast<size_t>(c.width) * c.height, uint8_t{0});
  impl_->file_bytes.reserve(1 << 20);
  impl_->next = 0;
  impl_->last = nullptr;
  impl_->opened = true;
  return {};
}

void ReplayCameraRig::close() {
  impl_->opened = false;
}
size_t ReplayCameraRig::cameraCount() const {
  return impl_->info.cameras.size();
}
const CameraInfo& ReplayCameraRig::info(size_t c) const {
  return impl_->info.cameras[c];
}
bool ReplayCameraRig::endOfStream() const {
  return !impl_->loop && impl_->next >= impl_->info.records.size();
}
const PoseRecord* ReplayCameraRig::lastRecord() const {
  return impl_->last;
}
const DatasetInfo& ReplayCameraRig::dataset() const {
  return impl_->info;
}

Status ReplayCameraRig::capture(FrameSet& out) {
  auto& d = *impl_;
  if (!d.opened) return makeError("replay " + d.dir + ": capture before open");
  if (d.next >= d.info.records.size()) {
    if (!d.loop || d.info.records.empty()) return makeError("replay " + d.dir + ": end of dataset");
    d.next = 0;
  }
  const PoseRecord& rec = d.info.records[d.next];
  out.frames.resize(d.info.cameras.size());
  for (size_t c = 0; c < d.info.cameras.size(); ++c) {
    const CameraInfo& ci = d.info.cameras[c];
    const std::string path = (fs::path(d.dir) / ci.name / frameName(rec.frame)).string();
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    if (!f) return makeError(path + ": missing frame");
    const auto size = static_cast<size_t>(f.tellg());
    d.file_bytes.resize(size);
    f.seekg(0);
    f.read(reinterpret_cast<char*>(d.file_bytes.data()), static_cast<std::streamsize>(size));
    // Decode straight into the buffer allocated at open(): imdecode reuses a Mat of the right size.
    cv::Mat dst(ci.height, ci.width, CV_8UC1, d.buffers[c].data());
    cv::Mat decoded = dst;
    try {
      cv::imdecode(d.file_bytes, cv::IMREAD_GRAYSCALE, &decoded);
    } catch (const cv::Exception& e) {
      return makeError(path + ": not a readable image: " + e.what());
    }
    if (decoded.empty()) return makeError(path + ": not a readable image");
    if (decoded.data != d.buffers[c].data())  // imdecode had to reallocate: wrong size
      return makeError(path + ": is " + std::to_string(decoded.cols) + "x" +
                       std::to_string(decoded.rows) + ", dataset.yaml says " +
                       std::to_string(ci.width) + "x" + std::to_string(ci.height));
    Frame& fr = out.frames[c];
    fr.data = d.buffers[c].data();
    fr.width = ci.width;
    fr.height = ci.height;
    fr.stride_bytes = ci.width;
    fr.t_ns = rec.t_ns;
    fr.sequence = rec.frame;
  }
  out.t_ns = rec.t_ns;
  out.index = d.next;
  d.last = &rec;
  ++d.next;
  return {};
}

void registerReplayBackends(Registry& r) {
  r.addCameraRig(
      "replay", [](config::Reader& s, BuildContext& ctx) -> Result<std::unique_ptr<CameraRig>> {
        std::string path = s.string("path");
        // Relative paths are relative to the board file's folder.
        if (!fs::path(path).is_absolute())
          path = (fs::path(ctx.board.file).parent_path() / path).lexically_normal().string();
        const bool loop = s.boolean("loop", false);
        return std::unique_ptr<CameraRig>(std::make_unique<ReplayCameraRig>(path, loop));
      });
}

}  // namespace bodynav::hal::replay

namespace bodynav::hal {
void registerReplayBackends(Registry& r) {
  replay::registerReplayBackends(r);
}
}  // namespace bodynav::hal
