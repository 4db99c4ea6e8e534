// The shift estimator (histogram vote + sub-pixel mean) on a textured image shifted by known
// amounts, with garbage matches added, and on unrelated images; and `bodynav compare` end to end on
// generated PNGs (JSON output, rotation through a rig file).
#include "core/shift.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <string>

#include "core/features.h"

using namespace bodynav::core;
namespace fs = std::filesystem;

namespace {

// A textured grey image: Debian's opencv-doc building photo when installed (cropped / padded to
// the size), else blurred noise with shapes.
cv::Mat texture(int w, int h, uint64_t seed, bool allow_photo = true) {
  const char* photo = "/usr/share/doc/opencv-doc/examples/data/building.jpg";
  if (allow_photo && fs::exists(photo)) {
    cv::Mat m = cv::imread(photo, cv::IMREAD_GRAYSCALE);
    if (!m.empty()) {
      cv::resize(m, m, cv::Size(w, h), 0, 0, cv::INTER_AREA);
      return m;
    }
  }
  cv::RNG rng(seed);
  cv::Mat small(h / 8, w / 8, CV_8UC1);
  rng.fill(small, cv::RNG::UNIFORM, 0, 256);
  cv::Mat m;
  cv::resize(small, m, cv::Size(w, h), 0, 0, cv::INTER_CUBIC);
  cv::Mat fine(h, w, CV_8UC1);
  rng.fill(fine, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(fine, fine, cv::Size(0, 0), 1.5);
  cv::addWeighted(m, 0.6, fine, 0.4, 0, m);
  for (int i = 0; i < 60; ++i) {
    const cv::Point p(rng.uniform(0, w), rng.uniform(0, h));
    const cv::Scalar c(rng.uniform(0, 256));
    if (i % 2)
      cv::circle(m, p, rng.uniform(4, 30), c, rng.uniform(-1, 4));
    else
      cv::rectangle(m, p, p + cv::Point(rng.uniform(5, 60), rng.uniform(5, 60)), c,
                    rng.uniform(-1, 4));
  }
  return m;
}

// Content moved right by dx (sub-pixel: bilinear).
cv::Mat shifted(const cv::Mat& m, double dx) {
  cv::Mat t = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, 0);
  cv::Mat out;
  cv::warpAffine(m, out, t, m.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  return out;
}

FeatureSet extract(const cv::Mat& g, const std::string& type = "orb", size_t n = 1000) {
  ExtractorOptions o;
  o.upright = true;
  if (type == "orb") o.patch_px = 31;
  auto ex = makeExtractor(type, n, o);
  FeatureSet fs(ex->kind(), n);
  ex->extract(g.data, g.cols, g.rows, static_cast<int>(g.step), 0, fs);
  return fs;
}

ShiftParams params() {
  ShiftParams p;
  p.bin_px = 12;
  return p;
}

}  // namespace

class KnownShift : public ::testing::TestWithParam<double> {};

TEST_P(KnownShift, RecoveredWithinOnePixel) {
  const double dx = GetParam();
  for (const bool photo : {true, false}) {  // the photo where installed, and the synthetic texture
    SCOPED_TRACE(photo ? "photo" : "synthetic");
    const cv::Mat a = texture(640, 480, 1, photo);
    const cv::Mat b = shifted(a, dx);
    const FeatureSet fa = extract(a), fb = extract(b);
    ASSERT_GT(fa.size(), 300u);

    std::vector<Match> m;
    matchForShift(fa, fb, ShiftMatchParams{}, m);
    const ShiftEstimate e = estimateShift(fa, fb, m, params());
    ASSERT_TRUE(e.valid);
    EXPECT_NEAR(e.shift_px, dx, 1.0);
    EXPECT_GT(e.votes, 50);
    EXPECT_GT(e.confidence, 0.3);

    // The ratio-test matches of the place recognition give the same answer.
    matchFeatures(fa, fb, 0.8f, m);
    const ShiftEstimate r = estimateShift(fa, fb, m, params());
    ASSERT_TRUE(r.valid);
    EXPECT_NEAR(r.shift_px, dx, 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Shifts, KnownShift, ::testing::Values(37.5, -120.0, 0.0, 3.25, 210.0));

TEST(Shift, SiftRecoversTheShift) {
  const cv::Mat a = texture(480, 360, 2);
  const cv::Mat b = shifted(a, -55.5);
  const FeatureSet fa = extract(a, "sift", 600), fb = extract(b, "sift", 600);
  std::vector<Match> m;
  matchForShift(fa, fb, ShiftMatchParams{}, m);
  const ShiftEstimate e = estimateShift(fa, fb, m, params());
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.shift_px, -55.5, 1.0);
}

TEST(Shift, GarbageMatchesDoNotMoveTheEstimate) {
  const cv::Mat a = texture(640, 480, 3);
  const cv::Mat b = shifted(a, 37.5);
  const FeatureSet fa = extract(a), fb = extract(b);
  std::vector<Match> m;
  matchForShift(fa, fb, ShiftMatchParams{}, m);
  const ShiftEstimate clean = estimateShift(fa, fb, m, params());
  ASSERT_TRUE(clean.valid);

  // As many garbage matches as good ones: random pairs, so random offsets.
  std::mt19937 rng(7);
  std::uniform_int_distribution<uint32_t> ia(0, static_cast<uint32_t>(fa.size() - 1));
  std::uniform_int_distribution<uint32_t> ib(0, static_cast<uint32_t>(fb.size() - 1));
  const size_t n = m.size();
  for (size_t i = 0; i < n; ++i) m.push_back({ia(rng), ib(rng), 50});
  const ShiftEstimate noisy = estimateShift(fa, fb, m, params());
  ASSERT_TRUE(noisy.valid);
  EXPECT_NEAR(noisy.shift_px, 37.5, 1.0);
  EXPECT_NEAR(noisy.shift_px, clean.shift_px, 0.5);
  EXPECT_LT(noisy.confidence, clean.confidence);
  EXPECT_GT(noisy.confidence, 0.2);

  // Indices out of range are ignored, not read.
  m.push_back({static_cast<uint32_t>(fa.size()) + 5, 0, 1});
  EXPECT_NEAR(estimateShift(fa, fb, m, params()).shift_px, noisy.shift_px, 1e-9);
}

TEST(Shift, UnrelatedImagesGiveLowConfidence) {
  const cv::Mat a = texture(640, 480, 11, false);
  const cv::Mat b = texture(640, 480, 12, false);
  const FeatureSet fa = extract(a), fb = extract(b);
  std::vector<Match> m;
  matchFeatures(fa, fb, 0.8f, m);
  const size_t unrelated_ratio_matches = m.size();
  matchFeatures(fa, extract(shifted(a, 20)), 0.8f, m);
  EXPECT_LT(unrelated_ratio_matches * 10, m.size());  // far fewer ratio-test matches

  matchForShift(fa, fb, ShiftMatchParams{}, m);  // mutual matches exist, but disagree
  const ShiftEstimate e = estimateShift(fa, fb, m, params());
  EXPECT_LT(e.confidence, 0.1) << e.votes << " of " << e.used;
  EXPECT_LT(e.votes, e.used / 5 + 3);
}

TEST(Vote, InliersAmongUniformOutliers) {
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0, 1.5f);
  std::uniform_real_distribution<float> any(-500, 500);
  std::vector<float> dx, dy;
  for (int i = 0; i < 40; ++i) dx.push_back(12.3f + noise(rng)), dy.push_back(0);
  for (int i = 0; i < 120; ++i) dx.push_back(any(rng)), dy.push_back(any(rng) / 5);
  const ShiftEstimate e = voteShift(dx, dy, params());
  ASSERT_TRUE(e.valid);
  EXPECT_NEAR(e.shift_px, 12.3, 1.0);
  EXPECT_EQ(e.used, 160);
  EXPECT_GT(e.confidence, 0.1);

  // Limiting |dy| drops most outliers (the inliers have dy = 0).
  ShiftParams p = params();
  p.max_abs_dy = 10;
  const ShiftEstimate f = voteShift(dx, dy, p);
  EXPECT_LT(f.used, 90);
  EXPECT_NEAR(f.shift_px, 12.3, 1.0);
  EXPECT_GT(f.confidence, e.confidence);

  // The search range: a peak outside it is not found.
  p.max_abs_dx = 10;
  EXPECT_GT(std::fabs(voteShift(dx, dy, p).shift_px - 12.3), 1.0);
}

TEST(Vote, EmptyOrTooFewVotesIsNotValid) {
  EXPECT_FALSE(voteShift({}, {}, params()).valid);
  EXPECT_EQ(voteShift({}, {}, params()).used, 0);
  EXPECT_FALSE(voteShift({5, 300}, {}, params()).valid);
  const ShiftEstimate e = voteShift({5, 5.5f, 6}, {}, params());
  EXPECT_TRUE(e.valid);
  EXPECT_NEAR(e.shift_px, 5.5, 1e-6);
}

TEST(Shift, OnlySameCameraMatchesCount) {
  FeatureSet a(DescriptorKind::Orb, 8), b(DescriptorKind::Orb, 8);
  const uint8_t d[32] = {};
  for (int i = 0; i < 4; ++i) {
    Feature f;
    f.x = 100.0f + 10 * i;
    f.y = 50;
    f.camera = 0;
    a.push(f, d);
    f.x += 20;  // camera 0: +20 px
    b.push(f, d);
  }
  for (int i = 0; i < 4; ++i) {
    Feature f;
    f.x = 100.0f + 10 * i;
    f.y = 50;
    f.camera = 1;
    a.push(f, d);
    f.x -= 60;  // camera 1: −60 px
    f.camera = i < 2 ? 1 : 2;
    b.push(f, d);
  }
  std::vector<Match> m;
  for (uint32_t i = 0; i < 8; ++i) m.push_back({i, i, 0});
  ShiftParams p = params();
  p.min_votes = 2;
  const ShiftEstimate all = estimateShift(a, b, m, p);
  EXPECT_EQ(all.used, 6);  // two matches join camera 1 to camera 2
  EXPECT_NEAR(all.shift_px, 20, 1e-6);
  p.camera = 1;
  const ShiftEstimate c1 = estimateShift(a, b, m, p);
  EXPECT_EQ(c1.used, 2);
  EXPECT_NEAR(c1.shift_px, -60, 1e-6);
}

// ---- bodynav compare, end to end ----

namespace {

struct CliRun {
  int rc = -1;
  std::string out;
};

CliRun runCompare(const std::string& args) {
  const std::string cmd = std::string(BODYNAV_BINARY) + " compare " + args + " 2>/dev/null";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) r.out += buf;
  r.rc = pclose(p);
  return r;
}

// The number after "key": in a flat JSON object; NaN for null or absent.
double jsonNumber(const std::string& json, const std::string& key) {
  const auto k = json.find("\"" + key + "\":");
  if (k == std::string::npos) return NAN;
  const char* s = json.c_str() + k + key.size() + 3;
  while (*s == ' ') ++s;
  if (!std::strncmp(s, "null", 4)) return NAN;
  return std::strtod(s, nullptr);
}

class CompareCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bodynav-compare-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    const cv::Mat a = texture(512, 384, 21);
    cv::Mat colour;
    cv::cvtColor(shifted(a, -42.0), colour, cv::COLOR_GRAY2BGR);  // colour input is accepted
    cv::imwrite((dir_ / "a.png").string(), a);
    cv::imwrite((dir_ / "b.png").string(), colour);
    cv::imwrite((dir_ / "other.png").string(), texture(512, 384, 22, false));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* f) const { return (dir_ / f).string(); }
  fs::path dir_;
};

}  // namespace

TEST_F(CompareCli, PrintsOneJsonObjectWithTheShift) {
  const CliRun r = runCompare(path("a.png") + " " + path("b.png"));
  ASSERT_EQ(r.rc, 0) << r.out;
  ASSERT_FALSE(r.out.empty());
  EXPECT_EQ(r.out.front(), '{');
  EXPECT_EQ(r.out.substr(r.out.size() - 2), "}\n");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
  EXPECT_NEAR(jsonNumber(r.out, "shift_px"), -42.0, 1.0) << r.out;
  EXPECT_GE(jsonNumber(r.out, "matches"), 12) << r.out;
  EXPECT_TRUE(std::isfinite(jsonNumber(r.out, "similarity"))) << r.out;
  EXPECT_NE(r.out.find("\"rotation_deg\": null"), std::string::npos) << r.out;

  // The other way round: the opposite shift.
  const CliRun back = runCompare(path("b.png") + " " + path("a.png") + " --features sift");
  ASSERT_EQ(back.rc, 0);
  EXPECT_NEAR(jsonNumber(back.out, "shift_px"), 42.0, 1.0) << back.out;
}

TEST_F(CompareCli, UnrelatedImagesHaveNoSimilarity) {
  const CliRun r = runCompare(path("a.png") + " " + path("other.png"));
  ASSERT_EQ(r.rc, 0);
  EXPECT_NE(r.out.find("\"similarity\": null"), std::string::npos) << r.out;
  EXPECT_LT(jsonNumber(r.out, "confidence"), 0.1) << r.out;
}

TEST_F(CompareCli, RotationThroughTheRigModel) {
  // Camera 0 of 512 px width: -0.2 °/px; the image is 512 px wide too.
  std::ofstream(path("rig.yaml")) << "format: bodynav-rig-1\n"
                                     "cameras:\n"
                                     "  - {theta_deg: 0, k_deg_per_px: -0.2, cx_px: 256, width: "
                                     "512, height: 384}\n"
                                     "H_deg:\n"
                                     "  - [0]\n";
  const CliRun r = runCompare(path("a.png") + " " + path("b.png") + " --rig " + path("rig.yaml"));
  ASSERT_EQ(r.rc, 0) << r.out;
  const double shift = jsonNumber(r.out, "shift_px");
  EXPECT_NEAR(jsonNumber(r.out, "rotation_deg"), 0.2 * shift, 1e-2) << r.out;
  EXPECT_NEAR(jsonNumber(r.out, "rotation_deg"), -8.4, 0.25) << r.out;
}

TEST_F(CompareCli, BrokenImageIsOneErrorLine) {
  {
    std::ifstream in(path("a.png"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(path("broken.png"), std::ios::binary) << bytes.substr(0, bytes.size() / 3);
  }
  const std::string err = path("err.txt");
  const std::string cmd = std::string(BODYNAV_BINARY) + " compare " + path("broken.png") + " " +
                          path("a.png") + " > /dev/null 2> " + err;
  EXPECT_NE(std::system(cmd.c_str()), 0);
  std::ifstream in(err);
  std::string line, rest;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("bodynav: ", 0), 0u) << line;
  EXPECT_NE(line.find("broken.png: cannot read the image"), std::string::npos) << line;
  EXPECT_FALSE(std::getline(in, rest)) << "a second line: " << rest;  // libpng's own kept out
}
