// Image features for place recognition: extraction (ORB default, SIFT option) into a set with a
// fixed capacity, a ratio-test matcher, and the similarity Ψ between two sets.
//
// A FeatureSet holds features of several cameras; each keeps its camera index and image position.
// Descriptors: ORB = 32 bytes (Hamming), SIFT = 128 floats (L2).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace bodynav::core {

enum class DescriptorKind : uint8_t { Orb, Sift };

struct Feature {
  float x = 0, y = 0;  // pixel position in its camera's image
  float response = 0;
  uint8_t camera = 0;
};

class FeatureSet {
 public:
  static constexpr size_t kOrbBytes = 32;
  static constexpr size_t kSiftDims = 128;

  FeatureSet() = default;
  FeatureSet(DescriptorKind kind, size_t capacity) { reset(kind, capacity); }
  // Takes the memory once; clear() keeps it.
  void reset(DescriptorKind kind, size_t capacity);
  void clear() { size_ = 0; }
  size_t size() const { return size_; }
  size_t capacity() const { return features_.size(); }
  bool full() const { return size_ == features_.size(); }
  DescriptorKind kind() const { return kind_; }

  // Returns false (and adds nothing) when full.
  bool push(const Feature& f, const void* descriptor);
  const Feature& feature(size_t i) const { return features_[i]; }
  const uint8_t* orb(size_t i) const { return orb_.data() + i * kOrbBytes; }
  const float* sift(size_t i) const { return sift_.data() + i * kSiftDims; }
  const void* descriptor(size_t i) const {
    return kind_ == DescriptorKind::Orb ? static_cast<const void*>(orb(i)) : sift(i);
  }
  // Becomes a copy of `o`, taking memory only when its capacity (or kind) does not fit.
  void assign(const FeatureSet& o);
  // Keeps only the features whose indices are listed (in that order).
  void keep(const std::vector<uint32_t>& indices);

 private:
  DescriptorKind kind_ = DescriptorKind::Orb;
  size_t size_ = 0;
  std::vector<Feature> features_;
  std::vector<uint8_t> orb_;
  std::vector<float> sift_;
};

class FeatureExtractor {
 public:
  virtual ~FeatureExtractor() = default;
  // Appends up to the per-camera capacity of features of one grey image to `out`.
  virtual void extract(const uint8_t* image, int width, int height, int stride, uint8_t camera,
                       FeatureSet& out) = 0;
  virtual DescriptorKind kind() const = 0;
};

// type: "orb" or "sift"; per_camera: features kept per image.
std::unique_ptr<FeatureExtractor> makeExtractor(const std::string& type, size_t per_camera);

// Extraction beyond the defaults above (which equal ExtractorOptions{}).
struct ExtractorOptions {
  // No orientation: descriptors on the image axes. A body-worn or robot camera barely rolls, and
  // dropping rotation invariance makes descriptors more distinctive (upright features match far
  // better across seasons: Krajník et al. 2016; on stromovka-path see scripts/eval-stromovka.sh).
  bool upright = false;
  int patch_px = 0;        // ORB only: descriptor patch and border size; 0 = 21
  int fast_threshold = 0;  // ORB only: 0 = 12
};
std::unique_ptr<FeatureExtractor> makeExtractor(const std::string& type, size_t per_camera,
                                                const ExtractorOptions& options);

struct Match {
  uint32_t a = 0, b = 0;  // indices into the two sets
  float distance = 0;
};

// Ratio-test matches of every feature of `a` against `b` (best / second best < ratio), with a
// mutual-uniqueness check on b. ORB descriptors use a 64-bit popcount loop rather than OpenCV's
// BFMatcher: on Debian's x86 build it measured ~7× faster at the navigator's sizes (tests/bench/
// bench_features runs both on the same descriptors).
void matchFeatures(const FeatureSet& a, const FeatureSet& b, float ratio, std::vector<Match>& out);
// matchFeatures(a, b, ...), and the share of b's features matched (0 for an empty b).
double matchedShare(const FeatureSet& a, const FeatureSet& b, float ratio, std::vector<Match>& out);

struct Similarity {
  double psi = std::numeric_limits<double>::infinity();  // mean match distance; lower = more alike
  int matches = 0;
};

// Ψ over the ratio-test matches; infinity when fewer than min_matches.
Similarity similarity(const std::vector<Match>& matches, int min_matches);

inline int hamming32(const uint8_t* a, const uint8_t* b) {
  const uint64_t* x = reinterpret_cast<const uint64_t*>(a);
  const uint64_t* y = reinterpret_cast<const uint64_t*>(b);
  return __builtin_popcountll(x[0] ^ y[0]) + __builtin_popcountll(x[1] ^ y[1]) +
         __builtin_popcountll(x[2] ^ y[2]) + __builtin_popcountll(x[3] ^ y[3]);
}

// On x86-64 a loop over hamming32 built for the baseline ISA calls libgcc's __popcountdi2 per
// word; this attribute compiles the loop's function twice (with the POPCNT instruction and
// without) and picks one at load time (an ifunc), so no CPU is assumed.
#if defined(__x86_64__) && defined(__ELF__) && (defined(__GNUC__) || defined(__clang__))
#define BODYNAV_POPCNT_CLONES __attribute__((target_clones("popcnt", "default")))
#else
#define BODYNAV_POPCNT_CLONES
#endif

}  // namespace bodynav::core
