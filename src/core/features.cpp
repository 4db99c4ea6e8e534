#include "features.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <opencv2/features2d.hpp>

namespace bodynav::core {

void FeatureSet::reset(DescriptorKind kind, size_t capacity) {
  kind_ = kind;
  size_ = 0;
  features_.assign(capacity, Feature{});
  if (kind == DescriptorKind::Orb) {
    orb_.assign(capacity * kOrbBytes, 0);
    sift_.clear();
  } else {
    sift_.assign(capacity * kSiftDims, 0.0f);
    orb_.clear();
  }
}

bool FeatureSet::push(const Feature& f, const void* d) {
  if (size_ == features_.size()) return false;
  features_[size_] = f;
  if (kind_ == DescriptorKind::Orb)
    std::memcpy(orb_.data() + size_ * kOrbBytes, d, kOrbBytes);
  else
    std::memcpy(sift_.data() + size_ * kSiftDims, d, kSiftDims * sizeof(float));
  ++size_;
  return true;
}

void FeatureSet::assign(const FeatureSet& o) {
  if (kind_ != o.kind_ || capacity() < o.size()) reset(o.kind_, o.capacity());
  clear();
  for (size_t i = 0; i < o.size(); ++i) push(o.feature(i), o.descriptor(i));
}

void FeatureSet::keep(const std::vector<uint32_t>& idx) {
  size_t n = 0;
  for (uint32_t i : idx) {
    if (i >= size_) continue;
    features_[n] = features_[i];
    if (kind_ == DescriptorKind::Orb)
      std::memmove(orb_.data() + n * kOrbBytes, orb_.data() + i * kOrbBytes, kOrbBytes);
    else
      std::memmove(sift_.data() + n * kSiftDims, sift_.data() + i * kSiftDims,
                   kSiftDims * sizeof(float));
    ++n;
  }
  size_ = n;
}

namespace {

class CvExtractor final : public FeatureExtractor {
 public:
  CvExtractor(DescriptorKind kind, size_t per_camera, const ExtractorOptions& opt)
      : kind_(kind), per_camera_(per_camera), upright_(opt.upright) {
    if (kind == DescriptorKind::Orb) {
      // FAST threshold lowered from 20: indoor walls are often low-contrast.
      const int patch = opt.patch_px > 0 ? opt.patch_px : 21;
      const int fast = opt.fast_threshold > 0 ? opt.fast_threshold : 12;
      det_ = cv::ORB::create(static_cast<int>(per_camera), 1.2f, 6, patch, 0, 2,
                             cv::ORB::HARRIS_SCORE, patch, fast);
    } else {
      det_ = cv::SIFT::create(static_cast<int>(per_camera));
    }
  }
  DescriptorKind kind() const override { return kind_; }
  void extract(const uint8_t* image, int width, int height, int stride, uint8_t camera,
               FeatureSet& out) override {
    cv::Mat img(height, width, CV_8UC1, const_cast<uint8_t*>(image), static_cast<size_t>(stride));
    kps_.clear();
    if (upright_) {
      // Detect, drop the orientation, describe (compute keeps the given angles).
      det_->detect(img, kps_);
      for (auto& k : kps_) k.angle = 0;
      det_->compute(img, kps_, desc_);
    } else {
      det_->detectAndCompute(img, cv::noArray(), kps_, desc_);
    }
    const size_t n = std::min(kps_.size(), per_camera_);
    for (size_t i = 0; i < n; ++i) {
      Feature f;
      f.x = kps_[i].pt.x;
      f.y = kps_[i].pt.y;
      f.response = kps_[i].response;
      f.camera = camera;
      if (!out.push(f, desc_.ptr(static_cast<int>(i)))) break;
    }
  }

 private:
  DescriptorKind kind_;
  size_t per_camera_;
  bool upright_;
  cv::Ptr<cv::Feature2D> det_;
  std::vector<cv::KeyPoint> kps_;
  cv::Mat desc_;
};

}  // namespace

std::unique_ptr<FeatureExtractor> makeExtractor(const std::string& type, size_t per_camera) {
  return makeExtractor(type, per_camera, ExtractorOptions{});
}

std::unique_ptr<FeatureExtractor> makeExtractor(const std::string& type, size_t per_camera,
                                                const ExtractorOptions& options) {
  return std::make_unique<CvExtractor>(type == "sift" ? DescriptorKind::Sift : DescriptorKind::Orb,
                                       per_camera, options);
}

BODYNAV_POPCNT_CLONES
void matchFeatures(const FeatureSet& a, const FeatureSet& b, float ratio, std::vector<Match>& out) {
  out.clear();
  if (a.size() == 0 || b.size() < 2 || a.kind() != b.kind()) return;
  const size_t nb = b.size();
  if (a.kind() == DescriptorKind::Orb) {
    for (size_t i = 0; i < a.size(); ++i) {
      const uint8_t* da = a.orb(i);
      int best = 1 << 30, second = 1 << 30;
      uint32_t bi = 0;
      for (size_t j = 0; j < nb; ++j) {
        const int d = hamming32(da, b.orb(j));
        if (d < best) {
          second = best;
          best = d;
          bi = static_cast<uint32_t>(j);
        } else if (d < second) {
          second = d;
        }
      }
      if (best < ratio * second && best <= 80)
        out.push_back({static_cast<uint32_t>(i), bi, static_cast<float>(best)});
    }
  } else {
    for (size_t i = 0; i < a.size(); ++i) {
      const float* da = a.sift(i);
      float best = 1e30f, second = 1e30f;
      uint32_t bi = 0;
      for (size_t j = 0; j < nb; ++j) {
        const float* db = b.sift(j);
        float d = 0;
        for (size_t k = 0; k < FeatureSet::kSiftDims; ++k) {
          const float t = da[k] - db[k];
          d += t * t;
        }
        if (d < best) {
          second = best;
          best = d;
          bi = static_cast<uint32_t>(j);
        } else if (d < second) {
          second = d;
        }
      }
      if (best < ratio * ratio * second)
        out.push_back({static_cast<uint32_t>(i), bi, std::sqrt(best)});
    }
  }
  // Keep one match per feature of b (the closest), so one landmark does not vote many times.
  std::sort(out.begin(), out.end(), [](const Match& x, const Match& y) {
    return x.b != y.b ? x.b < y.b : x.distance < y.distance;
  });
  size_t n = 0;
  for (size_t i = 0; i < out.size(); ++i)
    if (i == 0 || out[i].b != out[i - 1].b) out[n++] = out[i];
  out.resize(n);
}

Similarity similarity(const std::vector<Match>& matches, int min_matches) {
  Similarity s;
  s.matches = static_cast<int>(matches.size());
  if (s.matches < min_matches) return s;
  double sum = 0;
  for (const auto& m : matches) sum += m.distance;
  s.psi = sum / s.matches;
  return s;
}

double matchedShare(const FeatureSet& a, const FeatureSet& b, float ratio,
                    std::vector<Match>& out) {
  matchFeatures(a, b, ratio, out);
  return static_cast<double>(out.size()) / static_cast<double>(std::max<size_t>(1, b.size()));
}

}  // namespace bodynav::core
