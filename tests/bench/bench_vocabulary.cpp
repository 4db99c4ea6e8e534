// Bag-of-words query time at 10,000 nodes: the incremental vocabulary tree (src/core/vocabulary.h)
// against the reference it replaces, brute-force relocalization (matching the query against every
// node with the ratio-test matcher), and an exact linear nearest-word search over the same words.
//
// Synthetic map: 10,000 nodes of 600 ORB descriptors (4 cameras × 150), drawn with 4-bit noise
// from a pool of 400,000 "landmarks" so that neighbouring nodes share landmarks as places along a
// walk do. The query is a noisy view of node 5,000.
#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "core/features.h"
#include "core/vocabulary.h"

using namespace bodynav::core;

namespace {

constexpr size_t kNodes = 10000, kPerNode = 600, kPool = 400000;

struct Map {
  std::vector<FeatureSet> nodes;
  std::unique_ptr<Vocabulary> vocab;
  FeatureSet query;
};

void noisy(const uint8_t* src, uint8_t* d, std::mt19937& rng, int flips) {
  std::copy(src, src + 32, d);
  for (int k = 0; k < flips; ++k) {
    const unsigned b = rng() % 256;
    d[b / 8] ^= static_cast<uint8_t>(1u << (b % 8));
  }
}

const Map& map() {
  static Map m = [] {
    Map mp;
    std::mt19937 rng(7);
    std::vector<uint8_t> pool(kPool * 32);
    for (auto& b : pool) b = static_cast<uint8_t>(rng());
    VocabularyOptions o;
    o.max_nodes = kNodes;
    o.max_words = 2000000;
    mp.vocab = std::make_unique<Vocabulary>(DescriptorKind::Orb, o);
    mp.nodes.resize(kNodes);
    for (size_t n = 0; n < kNodes; ++n) {
      FeatureSet& fs = mp.nodes[n];
      fs.reset(DescriptorKind::Orb, kPerNode);
      // Landmarks near this node's place on the walk (a window of the pool moving along).
      const size_t base = n * (kPool - 3000) / kNodes;
      for (size_t i = 0; i < kPerNode; ++i) {
        uint8_t d[32];
        noisy(&pool[(base + rng() % 3000) * 32], d, rng, 4);
        fs.push(Feature{0, 0, 1, static_cast<uint8_t>(i / 150)}, d);
      }
      mp.vocab->addNode(static_cast<uint32_t>(n), fs);
    }
    mp.query.reset(DescriptorKind::Orb, kPerNode);
    const FeatureSet& src = mp.nodes[kNodes / 2];
    for (size_t i = 0; i < src.size(); ++i) {
      uint8_t d[32];
      noisy(src.orb(i), d, rng, 6);
      mp.query.push(src.feature(i), d);
    }
    return mp;
  }();
  return m;
}

void BM_VocabularyQuery10k(benchmark::State& st) {
  const Map& m = map();
  std::vector<Vocabulary::Hit> hits;
  for (auto _ : st) {
    m.vocab->query(m.query, 12, hits);
    benchmark::DoNotOptimize(hits.data());
  }
  st.counters["top_is_right"] = !hits.empty() && hits[0].node == kNodes / 2 ? 1 : 0;
  st.counters["words"] = static_cast<double>(m.vocab->words());
  st.counters["memory_MB"] = static_cast<double>(m.vocab->memoryBytes()) / 1e6;
}
BENCHMARK(BM_VocabularyQuery10k)->Unit(benchmark::kMillisecond);

// Reference 1: what relocalization did before — the matcher against every node.
void BM_Reference_MatchAllNodes10k(benchmark::State& st) {
  const Map& m = map();
  std::vector<Match> out;
  out.reserve(kPerNode);
  for (auto _ : st) {
    size_t best = 0, best_n = 0;
    for (size_t n = 0; n < kNodes; ++n) {
      matchFeatures(m.query, m.nodes[n], 0.8f, out);
      if (out.size() > best) best = out.size(), best_n = n;
    }
    benchmark::DoNotOptimize(best_n);
    st.counters["top_is_right"] = best_n == kNodes / 2 ? 1 : 0;
  }
}
BENCHMARK(BM_Reference_MatchAllNodes10k)->Unit(benchmark::kMillisecond)->Iterations(1);

// Reference 2: the words the tree finds, by an exact linear search over every word centre (what
// the tree's descent replaces), for the same query descriptors.
void BM_Reference_LinearWordSearch(benchmark::State& st) {
  const Map& m = map();
  // The word centres are private to the vocabulary; the pool of node descriptors stands in for
  // them at the same count (one centre per distinct landmark view).
  const size_t words = m.vocab->words();
  std::vector<const uint8_t*> centres;
  centres.reserve(words);
  for (size_t n = 0; n < kNodes && centres.size() < words; ++n)
    for (size_t i = 0; i < m.nodes[n].size() && centres.size() < words; ++i)
      centres.push_back(m.nodes[n].orb(i));
  for (auto _ : st) {
    size_t found = 0;
    for (size_t q = 0; q < m.query.size(); ++q) {
      int bd = 1000;
      for (const uint8_t* c : centres) bd = std::min(bd, hamming32(m.query.orb(q), c));
      found += bd <= 40;
    }
    benchmark::DoNotOptimize(found);
  }
  st.counters["words"] = static_cast<double>(centres.size());
}
BENCHMARK(BM_Reference_LinearWordSearch)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
