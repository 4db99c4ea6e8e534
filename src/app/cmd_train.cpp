// bodynav train: learn the rig model from a rotate-in-place recording.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "args.h"
#include "bodynav/common/config_reader.h"
#include "commands.h"
#include "core/features.h"
#include "core/rig_training.h"
#include "replay/replay.h"
#include "rig_file.h"
#include "sim/renderer.h"
#include "tuning_file.h"

namespace fs = std::filesystem;

namespace bodynav::app {

namespace {}  // namespace

Result<core::RigModel> trainRig(hal::CameraRig& cams, const core::Tuning& tuning, double turns,
                                bool show_progress) {
  if (auto s = cams.open(); !s) return s.error();
  std::vector<core::CameraBearing> init;
  for (size_t c = 0; c < cams.cameraCount(); ++c) {
    core::CameraBearing b;
    b.width = cams.info(c).width;
    b.height = cams.info(c).height;
    init.push_back(b);
  }
  core::TrainingParams tp;
  tp.turns = turns;
  tp.ratio = static_cast<float>(tuning.features.ratio);
  core::RigTrainer trainer(init, tp);
  auto extractor = core::makeExtractor(tuning.features.type, tuning.features.per_camera);
  const size_t cap = tuning.features.per_camera * cams.cameraCount();
  core::FeatureSet fs(extractor->kind(), cap);
  hal::FrameSet frames;
  int64_t t0 = 0;
  while (!cams.endOfStream()) {
    if (auto s = cams.capture(frames); !s) return s.error();
    if (frames.index == 0) t0 = frames.t_ns;
    fs.clear();
    for (size_t c = 0; c < frames.frames.size(); ++c) {
      const auto& f = frames.frames[c];
      extractor->extract(f.data, f.width, f.height, f.stride_bytes, static_cast<uint8_t>(c), fs);
    }
    trainer.add(fs, static_cast<double>(frames.t_ns - t0) * 1e-9);
    if (show_progress && trainer.frames() % 20 == 0)
      std::fprintf(stderr, "\rtrain: features of %zu frames", trainer.frames());
  }
  if (show_progress) std::fputc('\n', stderr);
  return trainer.train([&](size_t done, size_t total) {
    if (show_progress) std::fprintf(stderr, "\rtrain: matched %zu / %zu frame pairs", done, total);
    if (show_progress && done == total) std::fputc('\n', stderr);
  });
}

int cmdTrain(int argc, char** argv, int first) {
  auto args = Args::parse(argc, argv, first, {"input", "out", "turns", "config"},
                          {"help", "quiet", "truth"});
  if (!args) return fail(args.message());
  const Args& a = args.value();
  if (a.has("help")) {
    std::fputs(
        "usage: bodynav train --input DATASET --out RIG.yaml [--turns N] [--config FILE] "
        "[--truth]\n"
        "Learns the rig model (match matrix H and each camera's pixel-to-bearing model) from a\n"
        "recording of the wearer turning in place N times (default 2), and reports H's\n"
        "antisymmetry and circular-equality errors. The pace need not be steady: the rotation\n"
        "between frames is measured. --truth compares with a simulated dataset's rig_truth.yaml\n"
        "(evaluation only).\n",
        stdout);
    return 0;
  }
  if (!a.has("input") || !a.has("out")) return fail("train needs --input and --out (see --help)");
  auto turns = parseNumber("--turns", a.get("turns", "2"), 1, 20);
  if (!turns) return fail(turns.message());
  auto cfg = findShipped("config", a.get("config", "default"));
  if (!cfg) return fail(cfg.message());
  auto tuning = loadTuning(cfg.value());
  if (!tuning) return fail(tuning.message());
  hal::replay::ReplayCameraRig cams(a.get("input"));
  const auto t0 = std::chrono::steady_clock::now();
  auto rig = trainRig(cams, tuning.value(), turns.value(), !a.has("quiet"));
  if (!rig) return fail(rig.message());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (auto s = saveRigFile(a.get("out"), rig.value()); !s) return fail(s.message());
  std::printf(
      "rig: %zu cameras from %zu matches in %.1f s; H antisymmetry error %.2f deg, circular error "
      "%.2f deg\n",
      rig->cameras.size(), rig->matches_used, secs, rig->antisymmetry_error_deg,
      rig->circular_error_deg);
  for (size_t c = 0; c < rig->cameras.size(); ++c) {
    const auto& b = rig->cameras[c];
    std::printf(
        "  camera %zu: theta %.2f deg, %.4f deg/px at the centre, lens terms %.2f %.2f %.2f %.2f "
        "deg (hfov %.1f deg)\n",
        c, b.theta_deg, b.slopeDegPerPx(b.cx_px), b.lens_deg[0], b.lens_deg[1], b.lens_deg[2],
        b.lens_deg[3], b.bearingDeg(0) - b.bearingDeg(b.width));
  }
  if (a.has("truth")) {
    // Evaluation only: compare with the simulator's drawn rig.
    try {
      auto r = config::Reader::fromFile((fs::path(a.get("input")) / "rig_truth.yaml").string());
      auto cams_t = r.sequence("cameras");
      const double yaw0 = cams_t[0].number("yaw_deg", -400, 400);
      for (size_t c = 0; c < cams_t.size() && c < rig->cameras.size(); ++c) {
        const double yaw = cams_t[c].number("yaw_deg", -400, 400);
        const double hfov = cams_t[c].number("hfov_deg", 1, 360);
        const double w = cams_t[c].number("width", 1, 1e5);
        // The simulator's cameras are pinholes (sim::CameraModel::bearingDeg), in the frame of
        // camera 0 as the learned model is.
        const auto& b = rig->cameras[c];
        sim::CameraModel truth;
        truth.width = static_cast<int>(w);
        truth.hfov_deg = hfov;
        truth.yaw_deg = yaw - yaw0;
        double worst = 0;
        for (int q = 0; q <= 16; ++q) {
          const double x = w * q / 16.0;
          worst = std::max(worst, std::fabs(core::wrapDeg(b.bearingDeg(x) - truth.bearingDeg(x))));
        }
        std::printf(
            "  truth %zu: theta %.2f deg (error %.2f), hfov %.1f deg (fit %.1f), bearing error "
            "at most %.2f deg across the image\n",
            c, core::wrapDeg(yaw - yaw0), core::wrapDeg(b.theta_deg - (yaw - yaw0)), hfov,
            b.bearingDeg(0) - b.bearingDeg(w), worst);
      }
    } catch (const config::ConfigError& e) {
      return fail(e.what());
    }
  }
  std::printf("wrote %s\n", a.get("out").c_str());
  return 0;
}

}  // namespace bodynav::app
