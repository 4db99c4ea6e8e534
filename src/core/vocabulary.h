// Incremental bag of words: no pre-trained vocabulary. Words are made as descriptors arrive (a
// word = a centre descriptor + the radius it covers: Hamming bits for ORB, L2 for SIFT), each word
// lists the nodes that hold it, and nodes are scored against a query by TF-IDF cosine.
//
// The index is an incremental vocabulary tree: internal tree nodes have up to `branching` children
// with centre descriptors; leaves hold up to `leaf_size` words and split (farthest-point centres
// among their words) when they overflow. A lookup descends best bin first and visits up to
// `max_leaves` leaves: a few hundred distances instead of one per word (tests/bench/
// bench_vocabulary measures it at 10,000 nodes against an exact linear search and against matching
// every node). As in any vocabulary tree the search is approximate: a descriptor may get a new
// word where an exact search would have found one elsewhere; the cost is recall, never a wrong
// node.
//
// Capacities are fixed at construction: max_words words (centres preallocated) and max_nodes
// nodes. When the vocabulary is full, a descriptor with no word inside the radius is assigned to
// the nearest word of its leaf instead (counted in overflowed()): the vocabulary stops growing but
// every node is still indexed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "features.h"

namespace bodynav::core {

struct VocabularyOptions {
  size_t max_words = 200000;
  size_t max_nodes = 4000;
  float radius_orb = 40;     // Hamming bits (of 256)
  float radius_sift = 200;   // L2 on OpenCV's SIFT descriptors (norm ≈ 512)
  size_t branching = 16;     // children per tree node
  size_t leaf_size = 64;     // words per leaf before it splits
  size_t max_leaves = 4;     // leaves a lookup visits (best bin first)
  double stop_share = 0.25;  // words held by more than this share of the nodes are ignored
};

class Vocabulary {
 public:
  static constexpr uint32_t kNone = 0xffffffffu;

  Vocabulary(DescriptorKind kind, const VocabularyOptions& o);

  // Indexes node `node` with the words of `fs` (creating words while there is room). A node may
  // be added once; addNode on an id that holds words adds to them.
  void addNode(uint32_t node, const FeatureSet& fs);
  // Moves every word of `from` to `into` (a merge); `from` then holds nothing.
  void mergeNodes(uint32_t from, uint32_t into);

  struct Hit {
    uint32_t node;
    float score;  // TF-IDF cosine, 0..1
  };
  // The k best nodes for `fs` (no words are created), best first.
  void query(const FeatureSet& fs, size_t k, std::vector<Hit>& out) const;
  // Cosine between the indexed node and `fs`' words (0 when the node holds none).
  float score(uint32_t node, const FeatureSet& fs) const;

  size_t words() const { return word_count_; }
  size_t nodes() const { return active_nodes_; }
  bool full() const { return word_count_ >= o_.max_words; }
  size_t overflowed() const { return overflowed_; }
  size_t indexed() const { return indexed_; }  // descriptors indexed so far
  // Bytes its buffers hold (capacities, the reserves taken at init included), without the
  // allocator's own overhead per block (tests/bench/bench_memory measures the heap).
  size_t memoryBytes() const;
  DescriptorKind kind() const { return kind_; }

 private:
  struct TreeNode {
    std::vector<uint32_t> children;  // tree node ids (internal) — empty for a leaf
    std::vector<uint32_t> words;     // word ids (leaf)
    uint32_t centre = kNone;         // word id whose descriptor is this node's centre
  };
  float distance(const void* a, const void* b) const;
  const void* wordDesc(uint32_t w) const;
  void leavesFor(const void* desc, std::vector<uint32_t>& leaves) const;
  // Nearest word in `leaves` to desc (kNone if they are empty), with its distance.
  uint32_t nearestIn(const std::vector<uint32_t>& leaves, const void* desc, float& dist) const;
  // The word within the radius of desc (kNone if none); assign() makes one when there is room.
  uint32_t lookup(const void* desc) const;
  uint32_t assign(const void* desc);
  void split(uint32_t leaf);
  void quantize(const FeatureSet& fs, std::vector<uint32_t>& words) const;
  float radius() const { return kind_ == DescriptorKind::Orb ? o_.radius_orb : o_.radius_sift; }
  float idf(uint32_t w) const;
  void refreshNorm(uint32_t node) const;

  DescriptorKind kind_;
  VocabularyOptions o_;
  size_t desc_bytes_;
  std::vector<uint8_t> centres_;  // max_words descriptors, preallocated
  size_t word_count_ = 0;
  std::vector<TreeNode> tree_;
  // Postings: per word, (node, term count); per node, (word, term count).
  std::vector<std::vector<std::pair<uint32_t, uint16_t>>> postings_;
  std::vector<std::vector<std::pair<uint32_t, uint16_t>>> node_words_;
  size_t active_nodes_ = 0;
  size_t overflowed_ = 0;
  size_t indexed_ = 0;
  // Node norms with the idf of the time they were computed; refreshed when the node changes or
  // the node count has grown by a tenth since (idf drifts slowly).
  mutable std::vector<float> norm_;
  mutable std::vector<uint32_t> norm_at_nodes_;
  mutable std::vector<float> acc_;
  mutable std::vector<uint32_t> touched_;
  mutable std::vector<uint32_t> qwords_;
};

}  // namespace bodynav::core
