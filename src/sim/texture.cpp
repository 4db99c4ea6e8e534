#include "texture.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

namespace fs = std::filesystem;

namespace bodynav::sim {

namespace {

constexpr int kLog2Size = 9;  // 512 × 512 texels per tile

uint64_t hashName(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string findPhoto(const std::string& file) {
  for (const auto& dir : textureSearchPath()) {
    const fs::path p = fs::path(dir) / file;
    if (fs::exists(p)) return p.string();
  }
  return {};
}

cv::Mat procedural(const TextureSpec& s, int size) {
  std::mt19937_64 rng(hashName(s.name));
  std::uniform_real_distribution<double> U(0, 1);
  cv::Mat img(size, size, CV_8UC1, cv::Scalar(150));
  if (s.procedural == "bricks") {
    img.setTo(110);
    const int rows = 8, cols = 4;
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c <= cols; ++c) {
        const int x0 = c * size / cols - ((r % 2) ? size / (2 * cols) : 0);
        const int y0 = r * size / rows;
        cv::rectangle(img, cv::Rect(x0 + 3, y0 + 3, size / cols - 6, size / rows - 6),
                      cv::Scalar(120 + 80 * U(rng)), cv::FILLED);
      }
  } else if (s.procedural == "tiles") {
    const int n = 8;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c)
        cv::rectangle(img, cv::Rect(c * size / n + 2, r * size / n + 2, size / n - 4, size / n - 4),
                      cv::Scalar(((r + c) % 2 ? 170 : 140) + 20 * U(rng)), cv::FILLED);
  } else if (s.procedural == "stripes") {
    for (int x = 0; x < size; x += size / 16)
      cv::rectangle(img, cv::Rect(x, 0, size / 32, size), cv::Scalar(80 + 100 * U(rng)),
                    cv::FILLED);
  } else if (s.procedural == "blobs") {
    for (int i = 0; i < 60; ++i) {
      const cv::Point c(static_cast<int>(U(rng) * size), static_cast<int>(U(rng) * size));
      const int r = static_cast<int>(5 + U(rng) * size / 10);
      if (U(rng) < 0.5)
        cv::circle(img, c, r, cv::Scalar(40 + 180 * U(rng)), cv::FILLED, cv::LINE_AA);
      else
        cv::rectangle(img, cv::Rect(c.x, c.y, r * 2, r), cv::Scalar(40 + 180 * U(rng)), cv::FILLED);
    }
  }
  // "grain" (and every pattern) gets a little seeded noise so it is never perfectly flat.
  cv::Mat n(size, size, CV_8UC1);
  cv::RNG cvrng(hashName(s.name) & 0xffffffffu);
  cvrng.fill(n, cv::RNG::NORMAL, 0, s.procedural == "grain" ? 18 : 6);
  cv::Mat f;
  img.convertTo(f, CV_16SC1);
  cv::Mat nf;
  n.convertTo(nf, CV_16SC1);
  cv::GaussianBlur(nf, nf, cv::Size(3, 3), 0);
  f += nf;
  f.convertTo(img, CV_8UC1);
  return img;
}

void addMips(Texture& t, const cv::Mat& level0) {
  cv::Mat cur = level0;
  int lg = kLog2Size;
  while (true) {
    MipLevel m;
    m.log2_size = lg;
    m.texels.assign(cur.datastart, cur.dataend);
    t.mips.push_back(std::move(m));
    if (lg == 0) break;
    cv::Mat next;
    cv::resize(cur, next, cv::Size(cur.cols / 2, cur.rows / 2), 0, 0, cv::INTER_AREA);
    cur = next;
    --lg;
  }
}

}  // namespace

std::vector<std::string> textureSearchPath() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("BODYNAV_TEXTURES")) out.emplace_back(env);
  out.emplace_back("/usr/share/doc/opencv-doc/examples/data");
  return out;
}

Result<std::vector<Texture>> buildTextures(const World& w, std::vector<std::string>* missing) {
  std::vector<Texture> out;
  const int size = 1 << kLog2Size;
  for (const auto& s : w.textures) {
    Texture t;
    t.name = s.name;
    t.texels_per_m_u = size / s.width_m;
    t.texels_per_m_v = size / s.height_m;
    cv::Mat img;
    if (s.plain >= 0) {
      img = cv::Mat(size, size, CV_8UC1, cv::Scalar(s.plain));
      t.origin = "plain";
    } else if (!s.photo.empty()) {
      const std::string path = findPhoto(s.photo);
      if (!path.empty()) {
        cv::Mat photo = cv::imread(path, cv::IMREAD_GRAYSCALE);
        if (photo.empty())
          return makeError(w.file + ": texture '" + s.name + "': cannot read photo " + path);
        const cv::Rect roi(static_cast<int>(s.crop[0] * photo.cols),
                           static_cast<int>(s.crop[1] * photo.rows),
                           std::max(2, static_cast<int>(s.crop[2] * photo.cols)),
                           std::max(2, static_cast<int>(s.crop[3] * photo.rows)));
        const cv::Rect clipped = roi & cv::Rect(0, 0, photo.cols, photo.rows);
        cv::resize(photo(clipped), img, cv::Size(size, size), 0, 0, cv::INTER_AREA);
        t.origin = "photo:" + s.photo;
      } else {
        if (missing) missing->push_back(s.photo);
        t.fallback = true;
      }
    }
    if (img.empty()) {
      img = procedural(s, size);
      t.origin = "procedural:" + s.procedural;
    }
    // Contrast around the mean, brightness as a gain, then optional grain.
    const double mean = cv::mean(img)[0];
    cv::Mat f;
    img.convertTo(f, CV_32FC1);
    f = (f - mean) * s.contrast + mean * s.brightness;
    if (s.noise > 0) {
      cv::Mat n(size, size, CV_32FC1);
      cv::RNG rng(static_cast<uint64_t>(hashName(s.name + "#grain")));
      rng.fill(n, cv::RNG::NORMAL, 0, s.noise);
      f += n;
    }
    f.convertTo(img, CV_8UC1);
    addMips(t, img);
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace bodynav::sim
