// Matcher speed: the project's popcount ratio-test matcher against OpenCV's BFMatcher (Hamming,
// knnMatch k = 2 + ratio test) on the same ORB descriptors, at the navigator's sizes (a frame's
// 4 × 300 features against a node's 4 × 150). Also ORB extraction on one 640×480 frame, and a
// node's rotation from 300 matches: the histogram vote (the reference) and the vote refined by
// the step's sign test (guide.measure_translation), which the guidance adds per frame.
#include <benchmark/benchmark.h>

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/features.h"
#include "core/guidance.h"
#include "core/rig_training.h"

using namespace bodynav::core;

namespace {

void randomSets(size_t na, size_t nb, FeatureSet& a, FeatureSet& b, cv::Mat& da, cv::Mat& db) {
  std::mt19937 rng(1);
  a.reset(DescriptorKind::Orb, na);
  b.reset(DescriptorKind::Orb, nb);
  da.create(static_cast<int>(na), 32, CV_8UC1);
  db.create(static_cast<int>(nb), 32, CV_8UC1);
  for (size_t i = 0; i < nb; ++i) {
    uint8_t d[32];
    for (auto& x : d) x = static_cast<uint8_t>(rng());
    b.push(Feature{}, d);
    std::copy(d, d + 32, db.ptr(static_cast<int>(i)));
  }
  for (size_t i = 0; i < na; ++i) {
    uint8_t d[32];
    if (i < nb / 2) {  // half of them are noisy copies: real matches
      std::copy(b.orb(i), b.orb(i) + 32, d);
      d[rng() % 32] ^= 0x11;
    } else {
      for (auto& x : d) x = static_cast<uint8_t>(rng());
    }
    a.push(Feature{}, d);
    std::copy(d, d + 32, da.ptr(static_cast<int>(i)));
  }
}

void BM_PopcountMatcher(benchmark::State& st) {
  FeatureSet a, b;
  cv::Mat da, db;
  randomSets(1200, 600, a, b, da, db);
  std::vector<Match> out;
  out.reserve(1200);
  for (auto _ : st) {
    matchFeatures(a, b, 0.8f, out);
    benchmark::DoNotOptimize(out.data());
  }
  st.counters["matches"] = static_cast<double>(out.size());
}
BENCHMARK(BM_PopcountMatcher)->Unit(benchmark::kMillisecond);

void BM_Reference_BFMatcherKnn(benchmark::State& st) {
  cv::setNumThreads(1);
  FeatureSet a, b;
  cv::Mat da, db;
  randomSets(1200, 600, a, b, da, db);
  cv::BFMatcher bf(cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  size_t good = 0;
  for (auto _ : st) {
    bf.knnMatch(da, db, knn, 2);
    for (const auto& k : knn)
      if (k.size() == 2 && k[0].distance < 0.8f * k[1].distance) ++good;
    benchmark::DoNotOptimize(good);
  }
  st.counters["matches"] =
      benchmark::Counter(static_cast<double>(good), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_Reference_BFMatcherKnn)->Unit(benchmark::kMillisecond);

void BM_OrbExtract640x480(benchmark::State& st) {
  cv::setNumThreads(1);
  cv::Mat img(480, 640, CV_8UC1);
  cv::randu(img, 0, 255);
  cv::GaussianBlur(img, img, cv::Size(5, 5), 1.5);
  auto ex = makeExtractor("orb", 300);
  FeatureSet fs(DescriptorKind::Orb, 300);
  for (auto _ : st) {
    fs.clear();
    ex->extract(img.data, 640, 480, 640, 0, fs);
    benchmark::DoNotOptimize(fs.size());
  }
}
BENCHMARK(BM_OrbExtract640x480)->Unit(benchmark::kMillisecond);

// 300 matches over four 90° cameras, a step of 0.4 m off the node's spot and a 12° turn, the
// landmarks 1-6 m away.
void rotationCase(RigModel& rig, FeatureSet& now, FeatureSet& then, std::vector<Match>& m) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> ang(-180, 180), dist(1, 6);
  for (int c = 0; c < 4; ++c) {
    CameraBearing cam;
    cam.theta_deg = 90.0 * c;
    cam.k_deg_per_px = -90.0 / 640;
    cam.cx_px = 320;
    cam.width = 640, cam.height = 480;
    rig.cameras.push_back(cam);
  }
  now.reset(DescriptorKind::Orb, 300);
  then.reset(DescriptorKind::Orb, 300);
  const uint8_t d[32] = {0};
  auto feature = [&](double bearing) {
    Feature f;
    const double b = std::remainder(bearing, 360.0);
    f.camera = static_cast<uint8_t>(std::lround((b < 0 ? b + 360 : b) / 90.0) % 4);
    f.x = static_cast<float>(320 + std::remainder(b - 90.0 * f.camera, 360.0) / (-90.0 / 640));
    return f;
  };
  for (uint32_t i = 0; i < 300; ++i) {
    const double a = ang(rng) * M_PI / 180, r = dist(rng);
    const double x = r * std::cos(a), y = r * std::sin(a);
    then.push(feature(a * 180 / M_PI), d);
    now.push(feature(std::atan2(y - 0.1, x - 0.4) * 180 / M_PI - 12.0), d);
    m.push_back({i, i, 0});
  }
}

struct RotationCase {
  RigModel rig;
  FeatureSet now, then;
  std::vector<Match> m;
  RotationCase() { rotationCase(rig, now, then, m); }
};

void BM_Reference_RelativeRotation(benchmark::State& st) {
  const RotationCase c;
  for (auto _ : st) benchmark::DoNotOptimize(relativeRotation(c.rig, c.now, c.then, c.m).gamma_deg);
}
BENCHMARK(BM_Reference_RelativeRotation)->Unit(benchmark::kMicrosecond);

void BM_RelativeRotationWithSignTest(benchmark::State& st) {
  const RotationCase c;
  for (auto _ : st) {
    const Rotation vote = relativeRotation(c.rig, c.now, c.then, c.m);
    benchmark::DoNotOptimize(translationFreeRotation(c.rig, c.now, c.then, c.m, vote).gamma_deg);
  }
}
BENCHMARK(BM_RelativeRotationWithSignTest)->Unit(benchmark::kMicrosecond);

// The reactive heading on the same case: one cone under a given rotation (the reference), and
// the joint cone over 10° either side of it in quarter degrees (guide.homing_joint_span_deg 10,
// the default), which the guidance takes per frame toward the next via point.
void BM_Reference_HomingCone(benchmark::State& st) {
  const RotationCase c;
  for (auto _ : st)
    benchmark::DoNotOptimize(homingCone(c.rig, c.now, c.then, c.m, 45.0, 2.0, 15.0));
}
BENCHMARK(BM_Reference_HomingCone)->Unit(benchmark::kMicrosecond);

// The joint cone as homingCone at every step (how it was first written; the reference).
void BM_Reference_HomingConeJointByPlainCones(benchmark::State& st) {
  const RotationCase c;
  for (auto _ : st) {
    Homing best;
    double best_score = -1;
    for (int i = -40; i <= 40; ++i) {
      const double g = 15.0 + i * 0.25;
      const Homing h = homingCone(c.rig, c.now, c.then, c.m, 45.0, 2.0, g);
      if (!h.valid) continue;
      const double score = h.consistency - 1e-4 * std::fabs(g - 15.0);
      if (score > best_score) best_score = score, best = h;
    }
    benchmark::DoNotOptimize(best);
  }
}
BENCHMARK(BM_Reference_HomingConeJointByPlainCones)->Unit(benchmark::kMicrosecond);

void BM_HomingConeJoint(benchmark::State& st) {
  const RotationCase c;
  for (auto _ : st)
    benchmark::DoNotOptimize(
        homingConeJoint(c.rig, c.now, c.then, c.m, 15.0, 10.0, 0.25, 45.0, 2.0));
}
BENCHMARK(BM_HomingConeJoint)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
