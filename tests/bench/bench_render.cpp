// Renderer speed: one frame set of the shipped sim rig (4 × 640×480) on one core, against two
// references measured in the same run: a plain copy of the same pixels, and OpenCV's remap (one
// table look-up with bilinear interpolation per pixel), the cheapest "real" per-pixel image op.
#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include "sim/renderer.h"
#include "sim/texture.h"
#include "sim/walker.h"

using namespace bodynav::sim;

namespace {

struct Fixture {
  World world;
  std::unique_ptr<Renderer> renderer;
  std::vector<BodyPose> poses;
  std::vector<std::vector<uint8_t>> out;
  explicit Fixture(const std::string& name) {
    world = loadWorld(findWorld(name).value()).value();
    renderer = std::make_unique<Renderer>(world, buildTextures(world, nullptr).value());
    for (double yaw : {0.0, 90.0, 180.0, -90.0}) {
      CameraModel c;
      c.yaw_deg = yaw;
      c.roll_deg = 1.5;
      c.pitch_deg = -2;
      renderer->addCamera(c);
      out.emplace_back(640 * 480);
    }
    Walker w(world.routes.front(), WalkerParams{}, 1);
    for (int i = 0; i < 200 && !w.state().done; ++i) poses.push_back(w.step(0.1).pose);
  }
};

void BM_RenderRig4x640x480(benchmark::State& state, const char* world) {
  Fixture f(world);
  size_t i = 0;
  for (auto _ : state) {
    const BodyPose& p = f.poses[i++ % f.poses.size()];
    for (int c = 0; c < 4; ++c) f.renderer->render(c, p, f.out[static_cast<size_t>(c)].data(), 640);
    benchmark::DoNotOptimize(f.out[0].data());
  }
  state.counters["walls"] = static_cast<double>(f.world.walls.size());
}
BENCHMARK_CAPTURE(BM_RenderRig4x640x480, home, "home")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderRig4x640x480, office_loop, "office-loop")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderRig4x640x480, atrium, "atrium")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RenderRig4x640x480, mezzanine, "mezzanine")->Unit(benchmark::kMillisecond);

void BM_Reference_Copy4x640x480(benchmark::State& state) {
  std::vector<uint8_t> src(640 * 480 * 4, 7), dst(640 * 480 * 4);
  for (auto _ : state) {
    std::copy(src.begin(), src.end(), dst.begin());
    benchmark::DoNotOptimize(dst.data());
  }
}
BENCHMARK(BM_Reference_Copy4x640x480)->Unit(benchmark::kMillisecond);

void BM_Reference_Remap4x640x480(benchmark::State& state) {
  cv::setNumThreads(1);
  cv::Mat src(480, 640, CV_8UC1), dst;
  cv::randu(src, 0, 255);
  cv::Mat mx(480, 640, CV_32FC1), my(480, 640, CV_32FC1);
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      mx.at<float>(y, x) = 639.0f - x * 0.97f;
      my.at<float>(y, x) = y * 0.99f + 0.3f;
    }
  for (auto _ : state) {
    for (int c = 0; c < 4; ++c) cv::remap(src, dst, mx, my, cv::INTER_LINEAR);
    benchmark::DoNotOptimize(dst.data);
  }
}
BENCHMARK(BM_Reference_Remap4x640x480)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
