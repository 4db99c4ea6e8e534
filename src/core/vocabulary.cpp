#include "vocabulary.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace bodynav::core {

namespace {

// Sorted (word, count) runs of a word list; kNone entries dropped.
void countWords(std::vector<uint32_t>& words, std::vector<std::pair<uint32_t, uint16_t>>& out) {
  std::sort(words.begin(), words.end());
  out.clear();
  for (size_t i = 0; i < words.size();) {
    size_t j = i;
    while (j < words.size() && words[j] == words[i]) ++j;
    if (words[i] != Vocabulary::kNone)
      out.push_back({words[i], static_cast<uint16_t>(std::min<size_t>(j - i, 65535))});
    i = j;
  }
}

}  // namespace

Vocabulary::Vocabulary(DescriptorKind kind, const VocabularyOptions& o)
    : kind_(kind),
      o_(o),
      desc_bytes_(kind == DescriptorKind::Orb ? FeatureSet::kOrbBytes
                                              : FeatureSet::kSiftDims * sizeof(float)) {
  o_.branching = std::max<size_t>(2, o_.branching);
  o_.leaf_size = std::max<size_t>(o_.branching, o_.leaf_size);
  // Capacity reserved once: pages are touched only as words are made.
  centres_.reserve(o_.max_words * desc_bytes_);
  postings_.reserve(o_.max_words);
  tree_.reserve(2 + 2 * o_.max_words * o_.branching / o_.leaf_size);
  tree_.push_back(TreeNode{});
  node_words_.resize(o_.max_nodes);
  norm_.assign(o_.max_nodes, 0.0f);
  norm_at_nodes_.assign(o_.max_nodes, 0);
  acc_.assign(o_.max_nodes, 0.0f);
  touched_.reserve(o_.max_nodes);
}

float Vocabulary::distance(const void* a, const void* b) const {
  if (kind_ == DescriptorKind::Orb)
    return static_cast<float>(
        hamming32(static_cast<const uint8_t*>(a), static_cast<const uint8_t*>(b)));
  const float* x = static_cast<const float*>(a);
  const float* y = static_cast<const float*>(b);
  float s = 0;
  for (size_t i = 0; i < FeatureSet::kSiftDims; ++i) {
    const float d = x[i] - y[i];
    s += d * d;
  }
  return std::sqrt(s);
}

const void* Vocabulary::wordDesc(uint32_t w) const {
  return centres_.data() + static_cast<size_t>(w) * desc_bytes_;
}

void Vocabulary::leavesFor(const void* desc, std::vector<uint32_t>& leaves) const {
  // Best bin first: tree nodes ordered by their centre's distance; children within `radius` of
  // the best child stay as alternatives, and up to max_leaves leaves are visited (the first is
  // the greedy one). A descriptor near a border then still finds its word across it.
  leaves.clear();
  thread_local std::vector<std::pair<float, uint32_t>> heap;
  heap.clear();
  heap.push_back({0.0f, 0});
  const auto cmp = [](const auto& a, const auto& b) { return a.first > b.first; };
  while (!heap.empty() && leaves.size() < o_.max_leaves) {
    std::pop_heap(heap.begin(), heap.end(), cmp);
    const uint32_t t = heap.back().second;
    heap.pop_back();
    const TreeNode& tn = tree_[t];
    if (tn.children.empty()) {
      leaves.push_back(t);
      continue;
    }
    float best = 1e30f;
    thread_local std::vector<std::pair<float, uint32_t>> kids;
    kids.clear();
    for (uint32_t c : tn.children) {
      const float d = distance(desc, wordDesc(tree_[c].centre));
      best = std::min(best, d);
      kids.push_back({d, c});
    }
    for (const auto& k : kids)
      if (k.first <= best + radius()) {
        heap.push_back(k);
        std::push_heap(heap.begin(), heap.end(), cmp);
      }
  }
}

uint32_t Vocabulary::nearestIn(const std::vector<uint32_t>& leaves, const void* desc,
                               float& dist) const {
  uint32_t best = kNone;
  dist = 1e30f;
  for (uint32_t leaf : leaves)
    for (uint32_t w : tree_[leaf].words) {
      const float d = distance(desc, wordDesc(w));
      if (d < dist) dist = d, best = w;
    }
  return best;
}

uint32_t Vocabulary::lookup(const void* desc) const {
  thread_local std::vector<uint32_t> leaves;
  leavesFor(desc, leaves);
  float d = 0;
  const uint32_t w = nearestIn(leaves, desc, d);
  return w != kNone && d <= radius() ? w : kNone;
}

uint32_t Vocabulary::assign(const void* desc) {
  thread_local std::vector<uint32_t> leaves;
  leavesFor(desc, leaves);
  const uint32_t leaf = leaves.empty() ? 0 : leaves.front();
  float d = 0;
  const uint32_t w = nearestIn(leaves, desc, d);
  if (w != kNone && d <= radius()) return w;
  if (full()) {
    if (w != kNone) ++overflowed_;
    return w;
  }
  const uint32_t id = static_cast<uint32_t>(word_count_++);
  const auto* p = static_cast<const uint8_t*>(desc);
  centres_.insert(centres_.end(), p, p + desc_bytes_);
  postings_.emplace_back();
  tree_[leaf].words.push_back(id);
  if (tree_[leaf].words.size() > o_.leaf_size) split(leaf);
  return id;
}

void Vocabulary::split(uint32_t leaf) {
  // Farthest-point choice of `branching` centres among the leaf's words, then each word goes to
  // its nearest centre; the leaf becomes an internal node.
  std::vector<uint32_t> words = std::move(tree_[leaf].words);
  tree_[leaf].words.clear();
  std::vector<uint32_t> centres{words.front()};
  std::vector<float> nearest(words.size(), 1e30f);
  while (centres.size() < o_.branching) {
    size_t far = 0;
    float fd = -1;
    for (size_t i = 0; i < words.size(); ++i) {
      nearest[i] = std::min(nearest[i], distance(wordDesc(words[i]), wordDesc(centres.back())));
      if (nearest[i] > fd) fd = nearest[i], far = i;
    }
    if (fd <= 0) break;
    centres.push_back(words[far]);
  }
  const uint32_t first = static_cast<uint32_t>(tree_.size());
  for (uint32_t c : centres) {
    TreeNode child;
    child.centre = c;
    tree_.push_back(std::move(child));
  }
  for (uint32_t w : words) {
    uint32_t best = 0;
    float bd = 1e30f;
    for (uint32_t c = 0; c < centres.size(); ++c) {
      const float d = distance(wordDesc(w), wordDesc(centres[c]));
      if (d < bd) bd = d, best = c;
    }
    tree_[first + best].words.push_back(w);
  }
  for (uint32_t c = 0; c < centres.size(); ++c) tree_[leaf].children.push_back(first + c);
}

void Vocabulary::quantize(const FeatureSet& fs, std::vector<uint32_t>& words) const {
  words.clear();
  for (size_t i = 0; i < fs.size(); ++i) words.push_back(lookup(fs.descriptor(i)));
}

void Vocabulary::addNode(uint32_t node, const FeatureSet& fs) {
  if (node >= o_.max_nodes || fs.kind() != kind_) return;
  std::vector<uint32_t> words;
  for (size_t i = 0; i < fs.size(); ++i) words.push_back(assign(fs.descriptor(i)));
  indexed_ += fs.size();
  std::vector<std::pair<uint32_t, uint16_t>> counts;
  countWords(words, counts);
  auto& mine = node_words_[node];
  if (mine.empty() && !counts.empty()) ++active_nodes_;
  // Merge the sorted runs into the node's list and the postings.
  std::vector<std::pair<uint32_t, uint16_t>> merged;
  merged.reserve(mine.size() + counts.size());
  size_t a = 0, b = 0;
  while (a < mine.size() || b < counts.size()) {
    if (b == counts.size() || (a < mine.size() && mine[a].first < counts[b].first)) {
      merged.push_back(mine[a++]);
    } else if (a == mine.size() || counts[b].first < mine[a].first) {
      postings_[counts[b].first].push_back({node, counts[b].second});
      merged.push_back(counts[b++]);
    } else {
      const uint16_t c = static_cast<uint16_t>(std::min(65535, mine[a].second + counts[b].second));
      for (auto& p : postings_[mine[a].first])
        if (p.first == node) p.second = c;
      merged.push_back({mine[a].first, c});
      ++a, ++b;
    }
  }
  mine = std::move(merged);
  norm_at_nodes_[node] = 0;
}

void Vocabulary::mergeNodes(uint32_t from, uint32_t into) {
  if (from >= o_.max_nodes || into >= o_.max_nodes || from == into) return;
  auto& src = node_words_[from];
  if (src.empty()) return;
  auto& dst = node_words_[into];
  if (dst.empty()) ++active_nodes_;
  std::vector<std::pair<uint32_t, uint16_t>> merged;
  merged.reserve(src.size() + dst.size());
  size_t a = 0, b = 0;
  while (a < dst.size() || b < src.size()) {
    if (b == src.size() || (a < dst.size() && dst[a].first < src[b].first)) {
      merged.push_back(dst[a++]);
      continue;
    }
    auto& post = postings_[src[b].first];
    if (a == dst.size() || src[b].first < dst[a].first) {
      for (auto& p : post)
        if (p.first == from) p.first = into;
      merged.push_back(src[b++]);
    } else {
      const uint16_t c = static_cast<uint16_t>(std::min(65535, dst[a].second + src[b].second));
      post.erase(
          std::remove_if(post.begin(), post.end(), [&](const auto& p) { return p.first == from; }),
          post.end());
      for (auto& p : post)
        if (p.first == into) p.second = c;
      merged.push_back({dst[a].first, c});
      ++a, ++b;
    }
  }
  dst = std::move(merged);
  src.clear();
  src.shrink_to_fit();
  --active_nodes_;
  norm_at_nodes_[into] = 0;
}

float Vocabulary::idf(uint32_t w) const {
  const size_t df = postings_[w].size();
  if (df == 0) return 0;
  const double n = static_cast<double>(std::max<size_t>(1, active_nodes_));
  if (active_nodes_ >= 20 && static_cast<double>(df) > o_.stop_share * n) return 0;
  return static_cast<float>(std::log((n + 1.0) / static_cast<double>(df)));
}

void Vocabulary::refreshNorm(uint32_t node) const {
  double s = 0;
  for (const auto& [w, c] : node_words_[node]) {
    const double v = c * idf(w);
    s += v * v;
  }
  norm_[node] = static_cast<float>(std::sqrt(s));
  norm_at_nodes_[node] = static_cast<uint32_t>(std::max<size_t>(1, active_nodes_));
}

void Vocabulary::query(const FeatureSet& fs, size_t k, std::vector<Hit>& out) const {
  out.clear();
  if (fs.kind() != kind_ || active_nodes_ == 0) return;
  quantize(fs, qwords_);
  std::vector<std::pair<uint32_t, uint16_t>> q;
  countWords(qwords_, q);
  double qn = 0;
  touched_.clear();
  for (const auto& [w, qc] : q) {
    const float wt = idf(w);
    if (wt <= 0) continue;
    qn += static_cast<double>(qc * wt) * (qc * wt);
    for (const auto& [n, c] : postings_[w]) {
      if (acc_[n] == 0) touched_.push_back(n);
      acc_[n] += static_cast<float>(qc) * c * wt * wt;
    }
  }
  qn = std::sqrt(qn);
  for (uint32_t n : touched_) {
    if (norm_at_nodes_[n] == 0 || static_cast<double>(active_nodes_) > 1.1 * norm_at_nodes_[n])
      refreshNorm(n);
    const double d = qn * norm_[n];
    if (d > 0) out.push_back({n, static_cast<float>(acc_[n] / d)});
    acc_[n] = 0;
  }
  const size_t keep = std::min(k, out.size());
  std::partial_sort(out.begin(), out.begin() + static_cast<long>(keep), out.end(),
                    [](const Hit& a, const Hit& b) {
                      return a.score != b.score ? a.score > b.score : a.node < b.node;
                    });
  out.resize(keep);
}

float Vocabulary::score(uint32_t node, const FeatureSet& fs) const {
  if (node >= o_.max_nodes || fs.kind() != kind_ || node_words_[node].empty()) return 0;
  quantize(fs, qwords_);
  std::vector<std::pair<uint32_t, uint16_t>> q;
  countWords(qwords_, q);
  const auto& mine = node_words_[node];
  double dot = 0, qn = 0;
  size_t a = 0;
  for (const auto& [w, qc] : q) {
    const double wt = idf(w);
    qn += (qc * wt) * (qc * wt);
    while (a < mine.size() && mine[a].first < w) ++a;
    if (a < mine.size() && mine[a].first == w) dot += qc * mine[a].second * wt * wt;
  }
  refreshNorm(node);
  const double d = std::sqrt(qn) * norm_[node];
  return d > 0 ? static_cast<float>(dot / d) : 0.0f;
}

size_t Vocabulary::memoryBytes() const {
  // Capacities, not sizes: the reserves taken at init count from the start.
  size_t b = centres_.capacity() + tree_.capacity() * sizeof(TreeNode);
  for (const auto& t : tree_) b += (t.children.capacity() + t.words.capacity()) * 4;
  b += (postings_.capacity() + node_words_.capacity()) * sizeof(postings_[0]);
  for (const auto& p : postings_) b += p.capacity() * sizeof(p[0]);
  for (const auto& p : node_words_) b += p.capacity() * sizeof(p[0]);
  b += (norm_.capacity() + acc_.capacity()) * sizeof(float);
  b += (norm_at_nodes_.capacity() + touched_.capacity() + qwords_.capacity()) * sizeof(uint32_t);
  return b;
}

}  // namespace bodynav::core
