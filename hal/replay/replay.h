// Recorded datasets: one folder with dataset.yaml, poses.csv and a PNG per camera per frame.
//
//   DIR/dataset.yaml   format, camera names and sizes, frame rate, provenance
//   DIR/poses.csv      frame,t_ns[,x_m,y_m,yaw_deg]   (pose columns only when ground truth exists)
//   DIR/<camera>/NNNNNN.png   8-bit grey
//
// DatasetWriter writes it (the simulator uses it); ReplayCameraRig plays it back through the HAL.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bodynav/common/result.h"
#include "bodynav/hal/camera.h"

namespace bodynav::hal::replay {

struct PoseRecord {
  uint64_t frame = 0;
  int64_t t_ns = 0;
  bool has_pose = false;
  double x_m = 0, y_m = 0, yaw_deg = 0;
};

struct DatasetInfo {
  std::vector<CameraInfo> cameras;
  double rate_hz = 10;
  std::string source;  // free text: how it was made
  std::vector<PoseRecord> records;
};

// Reads dataset.yaml and poses.csv (not the images). Errors name the file and line.
Result<DatasetInfo> readDataset(const std::string& dir);

class DatasetWriter {
 public:
  static Result<DatasetWriter> create(const std::string& dir, std::vector<CameraInfo> cameras,
                                      double rate_hz, const std::string& source, bool with_pose);
  DatasetWriter(DatasetWriter&&) noexcept;
  DatasetWriter& operator=(DatasetWriter&&) noexcept;
  ~DatasetWriter();
  // Writes one frame set (and its pose, when the dataset has poses).
  Status write(const FrameSet& frames, const std::optional<PoseRecord>& pose);
  Status finish();  // flushes poses.csv
  uint64_t framesWritten() const;

 private:
  struct Impl;
  explicit DatasetWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class ReplayCameraRig final : public CameraRig {
 public:
  explicit ReplayCameraRig(std::string dir, bool loop = false);
  ~ReplayCameraRig() override;
  Status open() override;
  void close() override;
  size_t cameraCount() const override;
  const CameraInfo& info(size_t camera) const override;
  Status capture(FrameSet& out) override;
  bool endOfStream() const override;
  // Ground truth of the frame set last captured, when the dataset has it.
  const PoseRecord* lastRecord() const;
  const DatasetInfo& dataset() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bodynav::hal::replay
