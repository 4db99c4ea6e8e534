// Memory, measured: what the map holds at capacity, and what the guidance's per-frame path
// allocates.
//
// BM_MapMemory/N: the heap a PlaceGraph and a Vocabulary hold once N nodes are in them (500, and
// 4,000 = graph.max_nodes in config/default.yaml), against the raw feature bytes a node must keep
// (payload_per_node_KB: 600 × (32-byte ORB descriptor + Feature)). Synthetic map as in
// bench_vocabulary: 600 descriptors per node (4 cameras × graph.features_per_node 150) drawn with
// 4-bit noise from a pool of landmarks (40 per node, as there), a window of it moving along the
// walk so that neighbouring nodes share landmarks; the nodes are a chain (edges both ways) put in
// with PlaceGraph::restore, as the map loader does. The vocabulary has the unit's capacities
// (closure.max_words, graph.max_nodes = N), as LoopCloser makes it. The heap is counted twice: by
// this executable's operator new / delete (live bytes, malloc_usable_size) and by glibc's
// mallinfo2 (uordblks + hblkhd: blocks from the heap and from mmap, malloc calls outside operator
// new included); rss_MB is the growth of the resident set (pages touched: reserved capacity that
// was never written does not count there). The time is the building of the map. MB = 10^6 bytes,
// KB = 1024 bytes.
//
// BM_GuideStep/T: operator new calls and bytes in Guide::step, per frame (the design: "the
// per-frame path does not allocate"); the time is the step's. A chain of 12 places recorded with
// PlaceGraph::observe, guided from node 0 to node 11 over pre-generated views: four frames at
// each place on the way, eight at the goal (enough for guide.arrive_frames), a new Guide::start
// (neither timed nor counted) at each walk's beginning and after "arrived". The tuning (T) is that
// of tests/core/guidance_test.cpp's ChainGraph fixture: on the Tuning defaults (0), or on
// config/default.yaml's, as the unit ships (1). Counted after a warm-up over every view.
// BM_RecordFrame/T: the same for PlaceGraph::observe while recording, apart for the frames that
// made a node and the others.
//
// Reference: BM_MatchOneNode, one matchFeatures of a view against one node, with the same
// counters.
//
// The counters report what the code does; nothing here passes or fails.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <new>
#include <random>
#include <string>

#include "../core/synthetic_views.h"
#include "app/tuning_file.h"
#include "core/features.h"
#include "core/guidance.h"
#include "core/place_graph.h"
#include "core/tuning.h"
#include "core/vocabulary.h"

using namespace bodynav::core;
using bodynav::synthetic::flatRig;
using bodynav::synthetic::place;
using bodynav::synthetic::revisit;

// ---- Allocation counting: the global operator new / delete of this executable only.

namespace {

std::atomic<uint64_t> g_allocs{0};       // operator new calls that returned memory
std::atomic<uint64_t> g_alloc_bytes{0};  // bytes they took (usable size)
std::atomic<int64_t> g_live_bytes{0};    // taken less freed

void* counted(void* p) {
  if (p) {
    const size_t n = malloc_usable_size(p);
    g_allocs.fetch_add(1, std::memory_order_relaxed);
    g_alloc_bytes.fetch_add(n, std::memory_order_relaxed);
    g_live_bytes.fetch_add(static_cast<int64_t>(n), std::memory_order_relaxed);
  }
  return p;
}

void* plainAlloc(size_t n) {
  return counted(std::malloc(n ? n : 1));
}

void* alignedAlloc(size_t n, std::align_val_t al) {
  const size_t a = std::max(static_cast<size_t>(al), sizeof(void*));
  const size_t rounded = (std::max<size_t>(n, 1) + a - 1) / a * a;  // aligned_alloc wants this
  return counted(std::aligned_alloc(a, rounded));
}

// Not inlined: GCC would see free() on memory from operator new at the call sites
// (-Wmismatched-new-delete) once the replacement operator delete is inlined into them.
[[gnu::noinline]] void release(void* p) {
  if (!p) return;
  g_live_bytes.fetch_sub(static_cast<int64_t>(malloc_usable_size(p)), std::memory_order_relaxed);
  std::free(p);
}

void* mustHave(void* p) {
  if (!p) throw std::bad_alloc();
  return p;
}

}  // namespace

void* operator new(size_t n) {
  return mustHave(plainAlloc(n));
}
void* operator new[](size_t n) {
  return mustHave(plainAlloc(n));
}
void* operator new(size_t n, const std::nothrow_t&) noexcept {
  return plainAlloc(n);
}
void* operator new[](size_t n, const std::nothrow_t&) noexcept {
  return plainAlloc(n);
}
void* operator new(size_t n, std::align_val_t al) {
  return mustHave(alignedAlloc(n, al));
}
void* operator new[](size_t n, std::align_val_t al) {
  return mustHave(alignedAlloc(n, al));
}
void* operator new(size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return alignedAlloc(n, al);
}
void* operator new[](size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return alignedAlloc(n, al);
}
void operator delete(void* p) noexcept {
  release(p);
}
void operator delete[](void* p) noexcept {
  release(p);
}
void operator delete(void* p, size_t) noexcept {
  release(p);
}
void operator delete[](void* p, size_t) noexcept {
  release(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  release(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  release(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  release(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  release(p);
}
void operator delete(void* p, size_t, std::align_val_t) noexcept {
  release(p);
}
void operator delete[](void* p, size_t, std::align_val_t) noexcept {
  release(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  release(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  release(p);
}

namespace {

uint64_t allocCount() {
  return g_allocs.load(std::memory_order_relaxed);
}
uint64_t allocBytes() {
  return g_alloc_bytes.load(std::memory_order_relaxed);
}

struct Heap {
  int64_t live = 0;      // operator new's live bytes
  int64_t mallinfo = 0;  // glibc: heap blocks in use + mmapped blocks
  int64_t rss = 0;       // resident set
};

Heap heapNow() {
  Heap h;
  h.live = g_live_bytes.load(std::memory_order_relaxed);
  const struct mallinfo2 mi = mallinfo2();
  h.mallinfo = static_cast<int64_t>(mi.uordblks + mi.hblkhd);
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    long size = 0, resident = 0;
    if (std::fscanf(f, "%ld %ld", &size, &resident) == 2) h.rss = resident * sysconf(_SC_PAGESIZE);
    std::fclose(f);
  }
  return h;
}

constexpr double kMB = 1e6, kKB = 1024;

// ---- 1. The map at capacity.

constexpr size_t kCameras = 4, kPerCamera = 150, kPerNode = kCameras * kPerCamera;
constexpr size_t kLandmarksPerNode = 40, kWindow = 3000;  // bench_vocabulary: 400,000 for 10,000

void noisy(const uint8_t* src, uint8_t* d, std::mt19937& rng, int flips) {
  std::copy(src, src + 32, d);
  for (int k = 0; k < flips; ++k) {
    const unsigned b = rng() % 256;
    d[b / 8] ^= static_cast<uint8_t>(1u << (b % 8));
  }
}

// The nodes of a walk, as the map loader makes them (features at their exact size, a chain of
// edges both ways: 0° along the walk, 180° back). The landmark pool is freed on return.
std::vector<Node> syntheticNodes(size_t count) {
  const size_t pool_n = kLandmarksPerNode * count;
  std::mt19937 rng(7);
  std::vector<uint8_t> pool(pool_n * 32);
  for (auto& b : pool) b = static_cast<uint8_t>(rng());
  std::vector<Node> nodes(count);
  for (size_t n = 0; n < count; ++n) {
    Node& nd = nodes[n];
    nd.id = static_cast<uint32_t>(n);
    nd.created_s = static_cast<double>(n);
    nd.features.reset(DescriptorKind::Orb, kPerNode);
    // Landmarks near this node's place on the walk (a window of the pool moving along).
    const size_t base = n * (pool_n - kWindow) / count;
    for (size_t i = 0; i < kPerNode; ++i) {
      uint8_t d[32];
      noisy(&pool[(base + rng() % kWindow) * 32], d, rng, 4);
      nd.features.push(Feature{0, 0, 1, static_cast<uint8_t>(i / kPerCamera)}, d);
    }
    if (n > 0) {
      nd.edges.push_back(Edge{static_cast<uint32_t>(n - 1), 180, 0});
      nodes[n - 1].edges.push_back(Edge{static_cast<uint32_t>(n), 0, 0});
    }
  }
  return nodes;
}

void BM_MapMemory(benchmark::State& st) {
  const size_t count = static_cast<size_t>(st.range(0));
  Tuning tuning;
  tuning.graph.max_nodes = count;
  tuning.graph.features_per_node = kPerCamera;
  VocabularyOptions vo;  // as LoopCloser's
  vo.max_words = tuning.closure.max_words;
  vo.max_nodes = count;
  vo.radius_orb = static_cast<float>(tuning.closure.word_radius_orb);
  vo.radius_sift = static_cast<float>(tuning.closure.word_radius_sift);
  for (auto _ : st) {
    st.PauseTiming();
    const Heap h0 = heapNow();
    std::vector<Node> nodes = syntheticNodes(count);
    st.ResumeTiming();
    auto graph = std::make_unique<PlaceGraph>(tuning, DescriptorKind::Orb);
    graph->restore(std::move(nodes));
    const Heap h1 = heapNow();
    auto vocab = std::make_unique<Vocabulary>(DescriptorKind::Orb, vo);
    for (const Node& nd : graph->nodes()) vocab->addNode(nd.id, nd.features);
    const Heap h2 = heapNow();
    st.PauseTiming();
    const double graph_b = static_cast<double>(h1.live - h0.live);
    const double vocab_b = static_cast<double>(h2.live - h1.live);
    const double payload_b = static_cast<double>(kPerNode * (32 + sizeof(Feature)));
    st.counters["graph_MB"] = graph_b / kMB;
    st.counters["vocabulary_MB"] = vocab_b / kMB;
    st.counters["vocabulary_reported_MB"] = static_cast<double>(vocab->memoryBytes()) / kMB;
    st.counters["graph_mallinfo_MB"] = static_cast<double>(h1.mallinfo - h0.mallinfo) / kMB;
    st.counters["vocabulary_mallinfo_MB"] = static_cast<double>(h2.mallinfo - h1.mallinfo) / kMB;
    st.counters["rss_MB"] = static_cast<double>(h2.rss - h0.rss) / kMB;
    st.counters["per_node_KB"] = (graph_b + vocab_b) / static_cast<double>(count) / kKB;
    st.counters["payload_per_node_KB"] = payload_b / kKB;
    st.counters["overhead"] = graph_b / static_cast<double>(count) / payload_b;
    st.counters["words"] = static_cast<double>(vocab->words());
    vocab.reset();
    graph.reset();
    st.ResumeTiming();
  }
}
BENCHMARK(BM_MapMemory)->Arg(500)->Arg(4000)->Iterations(1)->Unit(benchmark::kMillisecond);

// ---- 2. Allocations on the guidance's per-frame path.

constexpr uint32_t kPlaces = 12;
// Four frames at each place on the way, and at the goal enough for guide.arrive_frames (5) to
// say "arrived".
constexpr int kFramesAtPlace = 4, kFramesAtGoal = 8, kPasses = 8;
constexpr size_t kFramesPerPass = (kPlaces - 1) * kFramesAtPlace + kFramesAtGoal;

// The ChainGraph fixture's map, and kPasses walks from place 0 to place 11 along it.
struct Chain {
  Tuning tuning;
  RigModel rig = flatRig();
  std::vector<FeatureSet> places;
  std::unique_ptr<PlaceGraph> graph;
  std::vector<FeatureSet> views;      // kPasses × kFramesPerPass
  std::vector<uint32_t> view_places;  // ... the place each is a view of
};

Chain makeChain(bool shipped) {
  Chain ch;
  if (shipped) {
    auto t = bodynav::app::loadTuning(std::string(BODYNAV_SOURCE_DIR) + "/config/default.yaml");
    if (!t) {
      std::fprintf(stderr, "bench_memory: %s\n", t.message().c_str());
      std::exit(2);
    }
    ch.tuning = t.value();
  }
  ch.tuning.graph.max_nodes = 64;
  ch.tuning.features.per_camera = 50;
  ch.tuning.guide.arrive_edge_share = 0;
  std::mt19937 rng(3);
  for (uint32_t i = 0; i < kPlaces; ++i) ch.places.push_back(place(rng));
  // The first view of each place makes its node (views of different places share nothing).
  ch.graph = std::make_unique<PlaceGraph>(ch.tuning, DescriptorKind::Orb);
  for (uint32_t i = 0; i < kPlaces; ++i)
    for (int k = 0; k < 3; ++k)
      ch.graph->observe(revisit(ch.places[i], rng, 0.9), i * 3.0 + k, ch.rig);
  std::mt19937 walk(11);
  for (int p = 0; p < kPasses; ++p)
    for (uint32_t n = 0; n < kPlaces; ++n)
      for (int k = 0; k < (n + 1 == kPlaces ? kFramesAtGoal : kFramesAtPlace); ++k) {
        ch.views.push_back(revisit(ch.places[n], walk, 0.8));
        ch.view_places.push_back(n);
      }
  return ch;
}

// The fixture's tuning (the Tuning defaults otherwise), or config/default.yaml's with the
// fixture's changes.
const Chain& chain(bool shipped) {
  static const Chain fixture = makeChain(false);
  static const Chain config = makeChain(true);
  return shipped ? config : fixture;
}

// Walks the views in order, a new guidance (g.start) at the start of each pass and after
// "arrived" (which skips to the next pass).
class Walk {
 public:
  Walk(const Chain& c, Guide& g) : c_(c), g_(g) {}
  bool startsPass() const { return i_ % kFramesPerPass == 0; }
  void start() { g_.start(0, kPlaces - 1); }
  const FeatureSet& view() const { return c_.views[i_]; }
  uint32_t place() const { return c_.view_places[i_]; }  // node id = place id
  // After the step on view(): true when it said "arrived".
  bool advance(const GuideStep& s) {
    const bool arrived = s.cue.kind == CueKind::Arrived;
    i_ = arrived ? (i_ / kFramesPerPass + 1) * kFramesPerPass : i_ + 1;
    if (i_ >= c_.views.size()) i_ = 0;
    return arrived;
  }

 private:
  const Chain& c_;
  Guide& g_;
  size_t i_ = 0;
};

void BM_GuideStep(benchmark::State& st) {
  const Chain& c = chain(st.range(0) == 1);
  Guide g(*c.graph, c.rig, c.tuning);
  Walk w(c, g);
  for (size_t f = 0; f < c.views.size(); ++f) {  // warm-up: every view once
    if (w.startsPass()) w.start();
    w.advance(g.step(w.view(), 0.1));
  }
  uint64_t allocs = 0, bytes = 0, max_allocs = 0, frames = 0, arrivals = 0, on_node = 0;
  for (auto _ : st) {
    if (w.startsPass()) {
      st.PauseTiming();
      w.start();
      st.ResumeTiming();
    }
    const uint64_t a0 = allocCount(), b0 = allocBytes();
    const GuideStep s = g.step(w.view(), 0.1);
    const uint64_t da = allocCount() - a0;
    bytes += allocBytes() - b0;
    allocs += da;
    max_allocs = std::max(max_allocs, da);
    ++frames;
    benchmark::DoNotOptimize(s);
    on_node += s.node == w.place();
    arrivals += w.advance(s);
  }
  const double n = static_cast<double>(frames);
  st.counters["allocs_per_frame"] = static_cast<double>(allocs) / n;
  st.counters["bytes_per_frame"] = static_cast<double>(bytes) / n;
  st.counters["max_allocs_in_a_frame"] = static_cast<double>(max_allocs);
  // That the walk is followed: passes that said "arrived", and the share of frames whose
  // estimate is the node of the place in view.
  st.counters["arrivals"] = static_cast<double>(arrivals);
  st.counters["on_its_node"] = static_cast<double>(on_node) / n;
  st.counters["graph_nodes"] = static_cast<double>(c.graph->size());
}
// Arg 0: the fixture's tuning; 1: config/default.yaml's (as the unit ships).
BENCHMARK(BM_GuideStep)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Recording: operator new calls in PlaceGraph::observe per frame, apart for the frames that made
// a node (its features are copied into a buffer of their own) and those that did not. The chain's
// places, six views each (the first makes the node); a new graph, neither timed nor counted, for
// each walk of the twelve places, its first place's frames (which grow its buffers) not counted.
void BM_RecordFrame(benchmark::State& st) {
  const Chain& c = chain(st.range(0) == 1);
  constexpr int kViews = 6;
  std::mt19937 rng(5);
  std::vector<FeatureSet> views;
  for (uint32_t n = 0; n < kPlaces; ++n)
    for (int k = 0; k < kViews; ++k) views.push_back(revisit(c.places[n], rng, 0.8));
  std::unique_ptr<PlaceGraph> g;
  size_t i = views.size();
  uint64_t made = 0, made_allocs = 0, other = 0, other_allocs = 0, max_other = 0;
  for (auto _ : st) {
    if (i == views.size()) {
      st.PauseTiming();
      g = std::make_unique<PlaceGraph>(c.tuning, DescriptorKind::Orb);
      i = 0;
      st.ResumeTiming();
    }
    const uint64_t a0 = allocCount();
    const RecordStep r = g->observe(views[i], 0.1 * static_cast<double>(i), c.rig);
    const uint64_t da = allocCount() - a0;
    // (The first place's frames grow the new graph's buffers: they are not counted.)
    if (i++ < kViews) continue;
    if (r.created) {
      ++made, made_allocs += da;
    } else {
      ++other, other_allocs += da;
      max_other = std::max(max_other, da);
    }
  }
  st.counters["allocs_per_node_made"] =
      made ? static_cast<double>(made_allocs) / static_cast<double>(made) : 0.0;
  st.counters["allocs_per_other_frame"] =
      other ? static_cast<double>(other_allocs) / static_cast<double>(other) : 0.0;
  st.counters["max_allocs_in_an_other_frame"] = static_cast<double>(max_other);
  // That each place made one node: the walks' nodes counted over the walks (less the first).
  st.counters["nodes_per_walk"] =
      static_cast<double>(made) /
      std::max(1.0, static_cast<double>(made + other) / static_cast<double>(views.size() - kViews));
}
BENCHMARK(BM_RecordFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Reference: one ratio-test match of a view against one node (the filter does a few per frame).
void BM_MatchOneNode(benchmark::State& st) {
  const Chain& c = chain(false);
  const FeatureSet& node = c.graph->node(5).features;
  const FeatureSet& view = c.views[5 * kFramesAtPlace];
  std::vector<Match> out;
  out.reserve(view.size());
  uint64_t allocs = 0, bytes = 0, max_allocs = 0, runs = 0;
  for (auto _ : st) {
    const uint64_t a0 = allocCount(), b0 = allocBytes();
    matchFeatures(view, node, 0.8f, out);
    const uint64_t da = allocCount() - a0;
    bytes += allocBytes() - b0;
    allocs += da;
    max_allocs = std::max(max_allocs, da);
    ++runs;
    benchmark::DoNotOptimize(out.data());
  }
  st.counters["allocs_per_match"] = static_cast<double>(allocs) / static_cast<double>(runs);
  st.counters["bytes_per_match"] = static_cast<double>(bytes) / static_cast<double>(runs);
  st.counters["max_allocs_in_a_match"] = static_cast<double>(max_allocs);
  st.counters["matches"] = static_cast<double>(out.size());
}
BENCHMARK(BM_MatchOneNode)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
