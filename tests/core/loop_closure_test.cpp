// Bag of words, Smith–Waterman alignment, node merging and loop closure on hand-made inputs.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "core/loop_closure.h"
#include "core/place_graph.h"
#include "core/vocabulary.h"

namespace bodynav::core {
namespace {

// A place: n random ORB descriptors at fixed image positions of one camera.
FeatureSet randomPlace(std::mt19937& rng, size_t n) {
  FeatureSet fs(DescriptorKind::Orb, n);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_real_distribution<float> px(10, 630);
  for (size_t i = 0; i < n; ++i) {
    uint8_t d[32];
    for (auto& b : d) b = static_cast<uint8_t>(byte(rng));
    fs.push({px(rng), px(rng) * 0.7f, 1.0f, 0}, d);
  }
  return fs;
}

// The same place seen again: every descriptor with `flips` bits flipped, positions shifted by dx.
FeatureSet revisit(const FeatureSet& p, std::mt19937& rng, int flips, float dx = 0) {
  FeatureSet fs(DescriptorKind::Orb, p.size());
  std::uniform_int_distribution<int> bit(0, 255);
  for (size_t i = 0; i < p.size(); ++i) {
    uint8_t d[32];
    std::copy(p.orb(i), p.orb(i) + 32, d);
    for (int k = 0; k < flips; ++k) {
      const int b = bit(rng);
      d[b / 8] ^= static_cast<uint8_t>(1u << (b % 8));
    }
    Feature f = p.feature(i);
    f.x += dx;
    fs.push(f, d);
  }
  return fs;
}

RigModel oneCameraRig() {
  RigModel rig;
  CameraBearing c;
  c.theta_deg = 0;
  c.k_deg_per_px = -0.25;  // 160° over 640 px, so shifted features stay in view
  c.cx_px = 320;
  c.width = 640;
  c.height = 480;
  rig.cameras.push_back(c);
  rig.H = {{0.0}};
  return rig;
}

TEST(Vocabulary, FindsTheNodeANoisyViewCameFrom) {
  std::mt19937 rng(1);
  VocabularyOptions o;
  o.max_nodes = 100;
  Vocabulary v(DescriptorKind::Orb, o);
  std::vector<FeatureSet> places;
  for (uint32_t n = 0; n < 60; ++n) {
    places.push_back(randomPlace(rng, 150));
    v.addNode(n, places.back());
  }
  EXPECT_EQ(v.nodes(), 60u);
  EXPECT_GT(v.words(), 60u * 100);  // random descriptors rarely share a word
  std::vector<Vocabulary::Hit> hits;
  for (uint32_t n : {0u, 17u, 59u}) {
    v.query(revisit(places[n], rng, 6), 5, hits);
    ASSERT_FALSE(hits.empty());
    EXPECT_EQ(hits[0].node, n);
    EXPECT_GT(hits[0].score, 0.5f);
    if (hits.size() > 1) {
      EXPECT_LT(hits[1].score, 0.1f);
    }
  }
  // An unrelated view scores low everywhere.
  v.query(randomPlace(rng, 150), 5, hits);
  for (const auto& h : hits) EXPECT_LT(h.score, 0.1f);
}

TEST(Vocabulary, FullVocabularyStillIndexesEveryNode) {
  std::mt19937 rng(2);
  VocabularyOptions o;
  o.max_nodes = 50;
  o.max_words = 500;
  Vocabulary v(DescriptorKind::Orb, o);
  std::vector<FeatureSet> places;
  for (uint32_t n = 0; n < 20; ++n) {
    places.push_back(randomPlace(rng, 100));
    v.addNode(n, places.back());
  }
  EXPECT_EQ(v.words(), 500u);
  EXPECT_TRUE(v.full());
  EXPECT_EQ(v.overflowed(), 20u * 100 - 500);
  EXPECT_EQ(v.nodes(), 20u);
  std::vector<Vocabulary::Hit> hits;
  v.query(places[3], 3, hits);  // words of early nodes are still exact
  ASSERT_FALSE(hits.empty());
  EXPECT_EQ(hits[0].node, 3u);
}

TEST(Vocabulary, MergedNodeAnswersForBoth) {
  std::mt19937 rng(3);
  VocabularyOptions o;
  o.max_nodes = 10;
  Vocabulary v(DescriptorKind::Orb, o);
  const FeatureSet a = randomPlace(rng, 100), b = randomPlace(rng, 100), c = randomPlace(rng, 100);
  v.addNode(0, a);
  v.addNode(1, b);
  v.addNode(2, c);
  v.mergeNodes(2, 0);
  EXPECT_EQ(v.nodes(), 2u);
  std::vector<Vocabulary::Hit> hits;
  v.query(c, 3, hits);
  ASSERT_FALSE(hits.empty());
  EXPECT_EQ(hits[0].node, 0u);
  EXPECT_GT(v.score(0, a), 0.3f);
  EXPECT_EQ(v.score(2, c), 0.0f);
}

TEST(SmithWaterman, FindsTheDiagonalRunAndIgnoresSingleHits) {
  const size_t rows = 8, cols = 30;
  std::vector<float> r(rows * cols, -1.0f);
  for (size_t i = 2; i < 7; ++i) r[i * cols + (i + 10)] = 1.0f;  // rows 2..6 ↔ cols 12..16
  r[0 * cols + 3] = 1.0f;                                        // a lone look-alike
  float score = 0;
  const auto pairs = LoopCloser::align(r, rows, cols, 0.6f, score);
  ASSERT_EQ(pairs.size(), 5u);
  for (size_t k = 0; k < pairs.size(); ++k) {
    EXPECT_EQ(pairs[k].first, 2 + k);
    EXPECT_EQ(pairs[k].second, 12 + k);
  }
  EXPECT_FLOAT_EQ(score, 5.0f);
  // Only lone hits: the best alignment is one cell.
  std::vector<float> lone(rows * cols, -1.0f);
  lone[1 * cols + 5] = lone[4 * cols + 20] = lone[6 * cols + 2] = 1.0f;
  const auto p2 = LoopCloser::align(lone, rows, cols, 0.6f, score);
  EXPECT_FLOAT_EQ(score, 1.0f);
  EXPECT_EQ(p2.size(), 1u);
}

TEST(PlaceGraphMerge, EdgesMoveIntoTheTargetFrame) {
  Tuning t;
  t.graph.max_nodes = 20;
  PlaceGraph g(t, DescriptorKind::Orb);
  std::mt19937 rng(4);
  const RigModel rig = oneCameraRig();
  for (int i = 0; i < 4; ++i) g.observe(randomPlace(rng, 80), i * 10.0, rig);
  ASSERT_EQ(g.size(), 4u);  // unrelated views: a chain 0-1-2-3
  const double back_dep = g.edge(3, 2)->departure_bearing_deg;
  g.merge(3, 0, 90.0, {}, rig);
  EXPECT_FALSE(g.node(3).active());
  EXPECT_EQ(g.resolve(3), 0u);
  EXPECT_EQ(g.last(), 0u);
  EXPECT_EQ(g.activeCount(), 3u);
  EXPECT_EQ(g.merges(), 1u);
  ASSERT_NE(g.edge(0, 2), nullptr);
  ASSERT_NE(g.edge(2, 0), nullptr);
  EXPECT_EQ(g.edge(2, 3), nullptr);
  EXPECT_NEAR(g.edge(0, 2)->departure_bearing_deg, wrapDeg(back_dep + 90.0), 1e-9);
  // The loop 0-1-2-0 now gives the short way.
  EXPECT_EQ(g.path(2, 0), (std::vector<uint32_t>{2, 0}));
  EXPECT_EQ(g.path(3, 1), (std::vector<uint32_t>{0, 1}));
  // Unmatched features of node 3 were added to node 0 (turned by 90°: some leave its view).
  EXPECT_GT(g.node(0).features.size(), 80u);
}

// The tests' rig is one camera of 160°: all its matches lie in one half of the view, which the
// closure's half-view check would refuse (it is for rings that see all round).
Tuning oneCameraTuning() {
  Tuning t;
  t.graph.max_nodes = 200;
  t.closure.max_half_share = 1.0;
  return t;
}

TEST(LoopCloser, ClosesARevisitedRunAndNotALoneLookAlike) {
  Tuning t = oneCameraTuning();
  t.closure.exclude_s = 30;
  PlaceGraph g(t, DescriptorKind::Orb);
  LoopCloser lc(t, DescriptorKind::Orb);
  std::mt19937 rng(5);
  const RigModel rig = oneCameraRig();
  std::vector<FeatureSet> places;
  double time = 0;
  auto add = [&](const FeatureSet& fs) {
    const auto r = g.observe(fs, time, rig);
    EXPECT_TRUE(r.created);
    const auto ev = lc.onNewNode(g, r.node, time, rig);
    time += 10;
    return ev;
  };
  for (int i = 0; i < 12; ++i) {
    places.push_back(randomPlace(rng, 150));
    EXPECT_TRUE(add(places.back()).empty());
  }
  // One look-alike of place 5 among new places: no closure.
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(add(randomPlace(rng, 150)).empty());
  EXPECT_TRUE(add(revisit(places[5], rng, 8)).empty());
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(add(randomPlace(rng, 150)).empty());
  EXPECT_EQ(g.merges(), 0u);
  // Places 2..7 walked again (views shifted by 20 px = 5°): closes after min_length nodes.
  size_t merged = 0;
  for (int p = 2; p <= 7; ++p) {  // nodes 19..24
    for (const auto& m : add(revisit(places[p], rng, 8, 20.0f))) {
      ++merged;
      EXPECT_EQ(m.into + 17, m.from);      // node 19 saw place 2, node 20 place 3, ...
      EXPECT_NEAR(m.gamma_deg, 5.0, 1.0);  // content 20 px right = turned 5° to the left
    }
  }
  EXPECT_EQ(merged, 6u);
  EXPECT_EQ(g.merges(), 6u);
  EXPECT_EQ(lc.closures(), 1u);
  EXPECT_EQ(g.last(), 7u);
  // The node before the revisit now leads straight to place 2: the loop is closed.
  EXPECT_EQ(g.path(18, 2), (std::vector<uint32_t>{18, 2}));
  EXPECT_EQ(g.activeCount(), 19u);
}

// A building with the same notice board in several places: views that share only the board
// (all their matches in one narrow sector of bearings) must not close a loop, however many in a
// row; with the sector check off, the same walk does close one (so the check is what refuses).
TEST(LoopCloser, ARunOfViewsSharingOneRepeatedObjectIsNotALoop) {
  for (const bool check : {true, false}) {
    Tuning t = oneCameraTuning();
    t.graph.min_node_matches = 100;  // every view a node (they share the board)
    if (!check) t.closure.max_sector_share = 1.0;
    PlaceGraph g(t, DescriptorKind::Orb);
    LoopCloser lc(t, DescriptorKind::Orb);
    std::mt19937 rng(7);
    const RigModel rig = oneCameraRig();
    // The board: 70 features within 20 px (5°) of bearing.
    FeatureSet board(DescriptorKind::Orb, 70);
    {
      const FeatureSet b = randomPlace(rng, 70);
      std::uniform_real_distribution<float> px(560, 580);
      for (size_t i = 0; i < b.size(); ++i) {
        Feature f = b.feature(i);
        f.x = px(rng);
        board.push(f, b.descriptor(i));
      }
    }
    auto withBoard = [&] {
      const FeatureSet p = randomPlace(rng, 80);  // the node keeps 150 per camera
      const FeatureSet bb = revisit(board, rng, 8);
      FeatureSet fs(DescriptorKind::Orb, p.size() + bb.size());
      for (size_t i = 0; i < p.size(); ++i) fs.push(p.feature(i), p.descriptor(i));
      for (size_t i = 0; i < bb.size(); ++i) fs.push(bb.feature(i), bb.descriptor(i));
      return fs;
    };
    double time = 0;
    size_t merged = 0;
    auto add = [&](const FeatureSet& fs) {
      const auto r = g.observe(fs, time, rig);
      EXPECT_TRUE(r.created);
      merged += lc.onNewNode(g, r.node, time, rig).size();
      time += 10;
    };
    // (Enough other places that the board's words are not among the commonest, which the
    // vocabulary ignores.)
    for (int i = 0; i < 20; ++i) add(randomPlace(rng, 150));
    for (int i = 0; i < 5; ++i) add(withBoard());  // a stretch along the board
    for (int i = 0; i < 20; ++i) add(randomPlace(rng, 150));
    // Elsewhere, another stretch along another copy of the board.
    for (int i = 0; i < 5; ++i) add(withBoard());
    if (check) {
      EXPECT_EQ(merged, 0u);
      EXPECT_EQ(lc.closures(), 0u);
    } else {
      EXPECT_GE(merged, t.closure.min_length) << "the walk must be one that would close";
    }
  }
}

// A ring of four 90° cameras (0, 90, 180, -90°), so a place can be seen facing any way.
RigModel ringRig() {
  RigModel rig;
  for (int k = 0; k < 4; ++k) {
    CameraBearing c;
    c.theta_deg = wrapDeg(90.0 * k);
    c.k_deg_per_px = -90.0 / 640;
    c.cx_px = 320;
    c.width = 640;
    c.height = 480;
    rig.cameras.push_back(c);
  }
  rig.H = {{0, 90, 180, -90}, {-90, 0, 90, 180}, {180, -90, 0, 90}, {90, 180, -90, 0}};
  return rig;
}

// A place all round: n random features on each camera.
FeatureSet ringPlace(std::mt19937& rng, size_t n) {
  FeatureSet fs(DescriptorKind::Orb, 4 * n);
  for (uint8_t c = 0; c < 4; ++c) {
    const FeatureSet p = randomPlace(rng, n);
    for (size_t i = 0; i < p.size(); ++i) {
      Feature f = p.feature(i);
      f.camera = c;
      fs.push(f, p.descriptor(i));
    }
  }
  return fs;
}

// The place seen again by a body turned `quarters` × 90° to the left (γ = 90° · quarters): what
// camera c saw, camera c − quarters sees at the same column.
FeatureSet ringRevisit(const FeatureSet& p, std::mt19937& rng, int quarters) {
  FeatureSet r = revisit(p, rng, 8);
  FeatureSet fs(DescriptorKind::Orb, r.size());
  for (size_t i = 0; i < r.size(); ++i) {
    Feature f = r.feature(i);
    f.camera = static_cast<uint8_t>(((f.camera - quarters) % 4 + 4) % 4);
    fs.push(f, r.descriptor(i));
  }
  return fs;
}

// Builds a walk node by node as a recording would, with the frame rotation of each step given
// (what tracking measured), and runs loop closure after each node.
struct Walk {
  Tuning t;
  PlaceGraph g;
  LoopCloser lc;
  RigModel rig = ringRig();
  size_t merged = 0;
  std::vector<MergeEvent> events;
  // A small map (100 nodes) with the given tuning otherwise.
  static Tuning small(Tuning t) {
    t.graph.max_nodes = 100;
    return t;
  }
  explicit Walk(const Tuning& tuning = Tuning())
      : t(small(tuning)), g(t, DescriptorKind::Orb), lc(t, DescriptorKind::Orb) {}
  // yaw(new) − yaw(last) = frame_rot; returns the new node's id.
  uint32_t add(const FeatureSet& fs, double t_s, double frame_rot) {
    std::vector<Node> ns = g.nodes();
    Node n;
    n.id = static_cast<uint32_t>(ns.size());
    n.features = fs;
    n.created_s = t_s;
    if (!ns.empty()) {
      // The walk goes on from where the last node is now: merged, the node it went into, whose
      // frame is turned by the merges' γ = yaw(last) − yaw(into) (as PlaceGraph::merge turns
      // the recording's tracking).
      auto prev = static_cast<uint32_t>(ns.size() - 1);
      double turn = 0;
      while (!ns[prev].active()) {
        for (const auto& m : events)
          if (m.from == prev) turn += m.gamma_deg;
        prev = ns[prev].merged_into;
      }
      ns[prev].edges.push_back({n.id, wrapDeg(turn), wrapDeg(frame_rot + turn)});
      n.edges.push_back({prev, 180.0, -wrapDeg(frame_rot + turn)});
    }
    ns.push_back(std::move(n));
    g.restore(std::move(ns));
    const uint32_t id = static_cast<uint32_t>(g.size() - 1);
    for (const auto& e : lc.onNewNode(g, id, t_s, rig)) events.push_back(e), ++merged;
    return id;
  }
  // n new places all round (per_camera features on each camera), one every dt_s seconds from
  // t = 0, straight on; their views.
  std::vector<FeatureSet> newPlaces(std::mt19937& rng, int n, double dt_s, size_t per_camera = 60) {
    std::vector<FeatureSet> out;
    for (int i = 0; i < n; ++i) {
      out.push_back(ringPlace(rng, per_camera));
      add(out.back(), dt_s * i, 0.0);
    }
    return out;
  }
};

// Places 0..11, then the walk turns round and goes back along places 9..4, seen turned by 180°:
// the run aligns the other way (Smith–Waterman over the reversed order) and each node merges
// into the place it saw (node 13 saw place 9, node 14 place 8, ... node 18 place 4).
TEST(LoopCloser, ClosesARunWalkedTheOtherWay) {
  Walk w;
  std::mt19937 rng(6);
  const std::vector<FeatureSet> places = w.newPlaces(rng, 12, 10.0);  // nodes 0..11
  double time = 110;
  w.add(ringPlace(rng, 60), time += 10, 180.0);  // node 12: turned round
  for (int p = 9; p >= 4; --p) w.add(ringRevisit(places[p], rng, 2), time += 10, 0.0);
  EXPECT_EQ(w.merged, 6u);
  EXPECT_EQ(w.lc.closures(), 1u);
  for (const auto& m : w.events) {
    EXPECT_EQ(m.from + m.into, 22u) << m.from << " into " << m.into;
    EXPECT_NEAR(std::fabs(m.gamma_deg), 180.0, 5.0)
        << m.from << " into " << m.into << " " << m.gamma_deg;
  }
}

// A detour into a dead end and back within a few seconds: the walk turns round (its tracked
// rotation says 180°) and sees, turned round, the place it passed 3 s before. One pair closes it,
// so homing does not walk the detour; the same view with a walk that did not turn does not, nor a
// 90° corner (an open hall matches round corners), nor anything with the rule off.
TEST(LoopCloser, ATurnBackCloseInTimeClosesOnOnePairTheWalkAgreesWith) {
  // 0: turned back; 1: the walk did not turn; 2: rule off; 3: a 90° corner, not a turn back
  for (const int variant : {0, 1, 2, 3}) {
    Tuning t;
    if (variant == 2) t.closure.retrace_min_s = 0;
    Walk w(t);
    std::mt19937 rng(11);
    const std::vector<FeatureSet> places = w.newPlaces(rng, 10, 1.0);  // nodes 0..9
    const uint32_t id = w.add(ringRevisit(places[7], rng, variant == 3 ? 1 : 2), 10.0,
                              variant == 1   ? 0.0
                              : variant == 3 ? 90.0
                                             : 180.0);
    if (variant == 0) {
      ASSERT_EQ(w.merged, 1u);
      EXPECT_EQ(w.events[0].from, id);
      EXPECT_EQ(w.events[0].into, 7u);
      EXPECT_NEAR(std::fabs(w.events[0].gamma_deg), 180.0, 2.0);
      // The way back from the turn now leads from place 7 straight on to 6.
      EXPECT_EQ(w.g.path(id, 0).size(), 8u);  // 7, 6, ..., 0
    } else {
      EXPECT_EQ(w.merged, 0u) << "variant " << variant;
    }
  }
}

// The place seen from a step along the 0° axis: each landmark's bearing b moves by shift_deg ·
// sin(b) (a landmark abeam moves most, one ahead or behind not at all), on the ring rig.
FeatureSet ringStepped(const FeatureSet& p, const RigModel& rig, double shift_deg) {
  FeatureSet fs(DescriptorKind::Orb, p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    Feature f = p.feature(i);
    const CameraBearing& c = rig.cameras[f.camera];
    const double b = c.bearingDeg(f.x);
    f.x += static_cast<float>(shift_deg * std::sin(b * M_PI / 180.0) / c.k_deg_per_px);
    fs.push(f, p.orb(i));
  }
  return fs;
}

// A turn back whose view, turned round, is of the place passed 3 s before but from a step away
// (its landmarks' bearings moved by up to 6°: the room's door on the way in, a step inside it on
// the way out). Any parallax merges it as before; with closure.retrace_max_parallax_deg 2 only
// the view from the same spot does. Each merge says the parallax it measured.
TEST(LoopCloser, ATurnBackMergesOnlyOnTheSameSpotWhenAsked) {
  for (const double shift : {0.0, 6.0})
    for (const double max_parallax : {0.0, 2.0}) {
      Tuning t;
      t.closure.retrace_max_parallax_deg = max_parallax;
      Walk w(t);
      std::mt19937 rng(11);
      const std::vector<FeatureSet> places = w.newPlaces(rng, 10, 1.0);  // nodes 0..9
      const FeatureSet seen = ringRevisit(ringStepped(places[7], w.rig, shift), rng, 2);
      const uint32_t id = w.add(seen, 10.0, 180.0);
      const std::string what =
          "shift " + std::to_string(shift) + ", max " + std::to_string(max_parallax);
      if (shift > 0 && max_parallax > 0) {
        EXPECT_EQ(w.merged, 0u) << what;
        continue;
      }
      ASSERT_EQ(w.merged, 1u) << what;
      EXPECT_EQ(w.events[0].from, id);
      EXPECT_EQ(w.events[0].into, 7u);
      if (shift > 0)
        EXPECT_GT(w.events[0].parallax_deg, 3.0) << what;
      else
        EXPECT_NEAR(w.events[0].parallax_deg, 0.0, 0.5) << what;
    }
}

// The same turn back seen from a step away, with closure.retrace_link_far: not merged but
// linked, an edge each way (the second the reverse of the first, turned into the other node's
// frame), so the plan from the turn still skips the detour, one hop longer than a merge.
TEST(LoopCloser, ATurnBackFromAStepAwayIsLinkedWhenAsked) {
  Tuning t;
  t.closure.retrace_max_parallax_deg = 2;
  t.closure.retrace_link_far = true;
  Walk w(t);
  std::mt19937 rng(11);
  const std::vector<FeatureSet> places = w.newPlaces(rng, 10, 1.0);  // nodes 0..9
  const uint32_t id = w.add(ringRevisit(ringStepped(places[7], w.rig, 6.0), rng, 2), 10.0, 180.0);
  ASSERT_EQ(w.events.size(), 1u);
  EXPECT_TRUE(w.events[0].linked);
  EXPECT_GT(w.events[0].parallax_deg, 3.0);
  EXPECT_EQ(w.g.merges(), 0u) << "nothing merged";
  EXPECT_TRUE(w.g.node(id).active());
  const Edge* there = w.g.edge(id, 7);
  const Edge* back = w.g.edge(7, id);
  ASSERT_TRUE(there && back);
  // (The step's parallax pulls the measured rotation a few degrees.)
  EXPECT_NEAR(std::fabs(there->frame_rotation_deg), 180.0, 6.0);
  EXPECT_NEAR(wrapDeg(back->frame_rotation_deg + there->frame_rotation_deg), 0.0, 1e-9);
  EXPECT_NEAR(wrapDeg(back->departure_bearing_deg -
                      (there->departure_bearing_deg + 180.0 - there->frame_rotation_deg)),
              0.0, 1e-9);
  EXPECT_EQ(w.g.path(id, 0).size(), 9u) << "the new node, 7, 6, ..., 0";
  // The walk goes on from the new node: the next one links to it, not to 7.
  const uint32_t next = w.add(ringPlace(rng, 60), 11.0, 0.0);
  EXPECT_TRUE(w.g.edge(id, next));
  EXPECT_FALSE(w.g.edge(7, next));
}

// The walk crosses its way: ten places straight on, a second apart, then a turn of 90° onto a
// place passed 6 s before, seen from a step beside it (landmarks moved by up to 1.5°). Neither a
// loop (one pair) nor a turn back (90°), so nothing closes it without
// closure.cross_link_parallax_deg; with it the two nodes are linked, and the plan from the new one
// goes by the place passed, not back along the walk. Not where the walk's rotation disagrees with
// the view's, nor from a few steps away (up to 5°: its landmarks' median parallax over the key's
// 3°, their 80th percentile under 10°), nor on a walk that did not turn between (straight on along
// a hall, views metres apart match with little parallax: the view of place 3 seen unturned, the
// walk turned by 0°).
TEST(LoopCloser, TheWalkCrossingItsWayIsLinkedWhenAsked) {
  // 0: key off; 1: on; 2: on, the walk did not turn (the view turned); 3: on, the view from a
  // few steps away; 4: on, neither the walk nor the view turned
  for (const int variant : {0, 1, 2, 3, 4}) {
    Tuning t;
    if (variant > 0) t.closure.cross_link_parallax_deg = 3;
    Walk w(t);
    std::mt19937 rng(11);
    const std::vector<FeatureSet> places = w.newPlaces(rng, 10, 1.0);  // nodes 0..9
    const FeatureSet seen = ringRevisit(ringStepped(places[3], w.rig, variant == 3 ? 5.0 : 1.5),
                                        rng, variant == 4 ? 0 : 1);  // turned 90° to the left
    const uint32_t id = w.add(seen, 10.0, variant == 2 || variant == 4 ? 0.0 : 90.0);
    const std::string what = "variant " + std::to_string(variant);
    EXPECT_EQ(w.g.merges(), 0u) << what;
    if (variant != 1) {
      EXPECT_TRUE(w.events.empty()) << what;
      EXPECT_EQ(w.g.path(id, 0).size(), 11u) << what << ": back along the walk, 9, 8, ..., 0";
      continue;
    }
    ASSERT_EQ(w.events.size(), 1u);
    EXPECT_TRUE(w.events[0].linked && w.events[0].crossed);
    EXPECT_EQ(w.events[0].into, 3u);
    EXPECT_NEAR(w.events[0].gamma_deg, 90.0, 3.0);
    EXPECT_LT(w.events[0].parallax_deg, 1.5);
    const Edge* there = w.g.edge(id, 3);
    ASSERT_TRUE(there && w.g.edge(3, id));
    EXPECT_NEAR(there->frame_rotation_deg, -90.0, 3.0);
    EXPECT_EQ(w.g.path(id, 0).size(), 5u) << "the new node, 3, 2, 1, 0";
  }
}

// After a turn back, the walk goes on back along the places it passed (closure.retrace_follow):
// each node sees the place before, turned round. With the key the walk is followed from the
// retrace's pair and each node merges into the place it saw, so the plan from the last one leads
// straight on back; without it, the node beside the turn's pair stays apart, and the plan from
// the last node is longer. A walk that turns off into places not seen before merges nothing more.
TEST(LoopCloser, TheWalkBackFromARetraceIsFollowedWhenAsked) {
  // 0: key off; 1: on; 2: on, and the walk turns off into new places after the turn back
  for (const int variant : {0, 1, 2}) {
    Tuning t;
    t.closure.retrace_follow = variant != 0;
    Walk w(t);
    std::mt19937 rng(11);
    const std::vector<FeatureSet> places = w.newPlaces(rng, 10, 1.0);  // nodes 0..9, 1 s apart
    const uint32_t turn = w.add(ringRevisit(places[7], rng, 2), 10.0, 180.0);
    ASSERT_EQ(w.merged, 1u) << "variant " << variant;  // the retrace itself, into place 7
    EXPECT_EQ(w.events[0].from, turn);
    uint32_t last = turn;
    for (int p = 6; p >= 4; --p)
      last = w.add(variant == 2 ? ringPlace(rng, 60) : ringRevisit(places[p], rng, 2),
                   10.0 + (7 - p), 0.0);
    if (variant == 1) {
      ASSERT_EQ(w.merged, 4u);
      for (size_t k = 1; k < 4; ++k) {
        EXPECT_EQ(w.events[k].from, turn + k);
        EXPECT_EQ(w.events[k].into, 7u - k);
        EXPECT_NEAR(std::fabs(w.events[k].gamma_deg), 180.0, 2.0) << k;
      }
      EXPECT_EQ(w.g.path(w.g.resolve(last), 0).size(), 5u);  // 4, 3, 2, 1, 0
    } else if (variant == 0) {
      // (The retrace rule alone still takes a node three hops on from the turn, place 5, but not
      // the one beside the turn's pair: place 6, two hops from it.)
      EXPECT_LT(w.merged, 4u);
      for (const auto& m : w.events) EXPECT_NE(m.from, turn + 1);
      EXPECT_GT(w.g.path(w.g.resolve(last), 0).size(), 5u);
    } else {
      EXPECT_EQ(w.merged, 1u);
    }
  }
}

// Twelve places 10 s apart, then places 2..6 again from t = 130 s, straight on: one loop closes
// (the test asserts it), and the walk is being followed. add() goes on 10 s after the last node.
struct Following {
  Walk w;
  std::mt19937 rng;
  std::vector<FeatureSet> places;
  double time = 120;
  size_t before = 0;  // merges before the test's own nodes
  explicit Following(unsigned seed, const Tuning& t = Tuning(), size_t per_camera = 60)
      : w(t), rng(seed), places(w.newPlaces(rng, 12, 10.0, per_camera)) {
    for (int p = 2; p <= 6; ++p) add(ringRevisit(places[p], rng, 0));
    before = w.merged;
  }
  // The last two merges were node a into place pa, then node b into place pb.
  void expectLastTwo(uint32_t a, uint32_t pa, uint32_t b, uint32_t pb,
                     const std::string& name) const {
    ASSERT_GE(w.events.size(), 2u) << name;
    const MergeEvent& ma = w.events[w.events.size() - 2];
    EXPECT_EQ(ma.from, a) << name;
    EXPECT_EQ(ma.into, pa) << name;
    EXPECT_EQ(w.events.back().from, b) << name;
    EXPECT_EQ(w.events.back().into, pb) << name;
  }
  uint32_t add(const FeatureSet& fs, double frame_rot = 0.0) {
    return w.add(fs, time += 10, frame_rot);
  }
};

// After a loop closed, the walk is followed node by node; a view that matches the next map node
// but at a rotation the walk contradicts (the walker turned 90° off the revisited corridor, and a
// look-alike sits there) is not merged. The same view with a walk that went straight on is.
TEST(LoopCloser, FollowingRefusesAPairTheWalksRotationContradicts) {
  for (const bool turned : {false, true}) {
    Following f(12);
    ASSERT_EQ(f.w.lc.closures(), 1u);
    f.add(ringRevisit(f.places[7], f.rng, 0), turned ? 90.0 : 0.0);
    EXPECT_EQ(f.w.merged - f.before, turned ? 0u : 1u) << (turned ? "turned" : "straight");
  }
}

// Following a closed loop (the last merge: place 6), the walk goes on straight ahead and sees a
// view all round of place 4, two places back along the known run: the map goes back where the
// walk went on (a view of what lies ahead, seen from a map node behind), so it is not merged.
// The same walk seeing place 7, ahead, is.
TEST(LoopCloser, FollowingRefusesAMapNodeBehindTheWalk) {
  for (const int place : {4, 7}) {
    Following f(18);
    ASSERT_EQ(f.w.lc.closures(), 1u);
    ASSERT_EQ(f.w.events.back().into, 6u);
    f.add(ringRevisit(f.places[place], f.rng, 0));
    EXPECT_EQ(f.w.merged - f.before, place == 7 ? 1u : 0u) << "place " << place;
  }
}

// Following a closed loop, once a node has not merged (the walk may have turned off the revisit
// at a junction), a weak view of a map node ahead (what a view a few metres along the old walk
// shares with it) passes the feature check but is not merged: resuming the follow needs
// closure.follow_resume_matches. The same weak view is merged with that floor lowered to the
// feature check's; a fuller view is merged after the miss too.
TEST(LoopCloser, FollowingResumesAfterAMissOnlyOnAStrongView) {
  // 0: a miss, then 44 of place 8's features (11 per camera); 1: the same, floor 40;
  // 2: a miss, then 72 of them (18 per camera)
  for (const int variant : {0, 1, 2}) {
    Tuning t;
    if (variant == 1) t.closure.follow_resume_matches = t.closure.verify_min_matches;
    Following f(14, t);
    ASSERT_EQ(f.w.lc.closures(), 1u);
    f.add(ringPlace(f.rng, 60));  // somewhere new: no merge
    ASSERT_EQ(f.w.merged, f.before);
    const size_t per_camera = variant == 2 ? 18 : 11;
    const int place = 8;
    const FeatureSet seen = ringRevisit(f.places[place], f.rng, 0);
    const FeatureSet other = ringPlace(f.rng, 45);
    FeatureSet view(DescriptorKind::Orb, seen.size() + other.size());
    for (size_t i = 0; i < seen.size(); ++i)
      if (i % 60 < per_camera) view.push(seen.feature(i), seen.descriptor(i));
    for (size_t i = 0; i < other.size(); ++i) view.push(other.feature(i), other.descriptor(i));
    ASSERT_GE(4 * per_camera, t.closure.verify_min_matches) << "the feature check must pass";
    f.add(view);
    EXPECT_EQ(f.w.merged - f.before, variant == 0 ? 0u : 1u) << "variant " << variant;
    if (variant != 0) {
      ASSERT_FALSE(f.w.events.empty());
      EXPECT_EQ(f.w.events.back().into, static_cast<uint32_t>(place)) << "variant " << variant;
    }
  }
}

// Following a closed loop, a weak view of the next map node (44 matches, all round), or a strong
// one seen from one side only (one object, e.g. a corner's poster), is held: it merges once the
// next node follows it, and is dropped when the next node is somewhere new (where the walk turns
// off the revisit at a corner, the turning node's view still shares a few dozen matches with the
// map node 3-5 m along the old walk, and the node after it nothing). With closure.confirm_nodes 0
// nothing waits: the weak view merges at once, and the one-sided view is refused.
TEST(LoopCloser, AWeakOrOneSidedFollowWaitsForTheNextNode) {
  struct Variant {
    bool one_sided, next_follows, hold;
  };
  for (const Variant v :
       {Variant{false, false, true}, Variant{false, true, true}, Variant{false, false, false},
        Variant{true, false, true}, Variant{true, true, true}, Variant{true, false, false}}) {
    const std::string name = std::string(v.one_sided ? "one-sided" : "weak") +
                             (v.next_follows ? ", then place 8" : ", then somewhere new") +
                             (v.hold ? "" : ", confirm_nodes 0");
    Tuning t;
    if (!v.hold) t.closure.confirm_nodes = 0;
    // 150 features per camera: a one-sided view can then hold over follow_resume_matches.
    Following f(16, t, 150);
    ASSERT_EQ(f.w.lc.closures(), 1u);
    // Place 7 again: 11 of every 150 features per camera (weak), or all of camera 0's left half
    // (bearings 0-45°: one 60° sector), and new features for the rest of the view.
    const FeatureSet seen = ringRevisit(f.places[7], f.rng, 0);
    const FeatureSet other = ringPlace(f.rng, 120);
    FeatureSet view(DescriptorKind::Orb, seen.size() + other.size());
    size_t kept = 0;
    for (size_t i = 0; i < seen.size(); ++i)
      if (v.one_sided ? seen.feature(i).camera == 0 && seen.feature(i).x < 320 : i % 150 < 11)
        view.push(seen.feature(i), seen.descriptor(i)), ++kept;
    for (size_t i = 0; i < other.size(); ++i) view.push(other.feature(i), other.descriptor(i));
    if (v.one_sided)
      ASSERT_GE(kept, t.closure.follow_resume_matches + 5) << "the view must be strong";
    else
      ASSERT_LT(kept, t.closure.follow_resume_matches) << "the view must be weak";
    const uint32_t held = f.add(view);
    if (!v.hold) {
      EXPECT_EQ(f.w.merged - f.before, v.one_sided ? 0u : 1u) << name;
      continue;
    }
    EXPECT_EQ(f.w.merged, f.before) << name << ": held, not merged yet";
    if (v.next_follows) {
      const uint32_t next = f.add(ringRevisit(f.places[8], f.rng, 0));
      ASSERT_EQ(f.w.merged - f.before, 2u) << name;
      f.expectLastTwo(held, 7, next, 8, name);
      EXPECT_EQ(f.w.lc.followsUnconfirmed(), 0u) << name;
    } else {
      f.add(ringPlace(f.rng, 150));
      EXPECT_EQ(f.w.merged, f.before) << name;
      EXPECT_TRUE(f.w.g.node(held).active()) << name;
      EXPECT_EQ(f.w.lc.followsUnconfirmed(), 1u) << name;
    }
  }
}

// A held follow pair whose new node looks more like the next node's map node than like its own
// (it shares 44 features with place 7, and 100 with place 8 seen turned by 90°, which the walk's
// rotation refuses for it) is dropped when the next node merges into place 8.
TEST(LoopCloser, AHeldNodeThatLooksMoreLikeTheNextMapNodeIsDropped) {
  Following f(17);
  ASSERT_EQ(f.w.lc.closures(), 1u);
  const FeatureSet seven = ringRevisit(f.places[7], f.rng, 0);
  const FeatureSet eight = ringRevisit(f.places[8], f.rng, 1);
  FeatureSet view(DescriptorKind::Orb, seven.size() + eight.size());
  for (size_t i = 0; i < seven.size(); ++i)
    if (i % 60 < 11) view.push(seven.feature(i), seven.descriptor(i));
  for (size_t i = 0; i < eight.size(); ++i)
    if (i % 60 < 25) view.push(eight.feature(i), eight.descriptor(i));
  const uint32_t held = f.add(view);
  ASSERT_EQ(f.w.merged, f.before) << "the weak pair with place 7 is held";
  const uint32_t next = f.add(ringRevisit(f.places[8], f.rng, 0));
  ASSERT_EQ(f.w.merged - f.before, 1u);
  EXPECT_EQ(f.w.events.back().from, next);
  EXPECT_EQ(f.w.events.back().into, 8u);
  EXPECT_TRUE(f.w.g.node(held).active()) << "the held node was merged";
  EXPECT_EQ(f.w.lc.followsUnconfirmed(), 1u);
}

// A held follow pair is confirmed only by a sure pair. Weak views of places 7 and 8 in a row: the
// second is itself held, so the first is dropped; a view all round of place 9 then confirms the
// second. With place 8 seen all round instead, the first is merged as before.
TEST(LoopCloser, AHeldPairIsConfirmedOnlyByASurePair) {
  for (const bool weak_next : {true, false}) {
    const char* name = weak_next ? "weak, then weak" : "weak, then sure";
    Following f(19);
    ASSERT_EQ(f.w.lc.closures(), 1u);
    // 11 of every 60 features per camera: under follow_resume_matches, seen all round.
    const auto weak = [&](const FeatureSet& place) {
      const FeatureSet seen = ringRevisit(place, f.rng, 0);
      FeatureSet view(DescriptorKind::Orb, seen.size());
      for (size_t i = 0; i < seen.size(); ++i)
        if (i % 60 < 11) view.push(seen.feature(i), seen.descriptor(i));
      return view;
    };
    const uint32_t first = f.add(weak(f.places[7]));
    ASSERT_EQ(f.w.merged, f.before) << name << ": the first weak pair is held";
    const uint32_t second =
        f.add(weak_next ? weak(f.places[8]) : ringRevisit(f.places[8], f.rng, 0));
    if (!weak_next) {
      ASSERT_EQ(f.w.merged - f.before, 2u) << name;
      f.expectLastTwo(first, 7, second, 8, name);
      EXPECT_EQ(f.w.lc.followsUnconfirmed(), 0u) << name;
      continue;
    }
    EXPECT_EQ(f.w.merged, f.before) << name << ": the second is held too";
    EXPECT_EQ(f.w.lc.followsUnconfirmed(), 1u) << name << ": the first is dropped";
    const uint32_t third = f.add(ringRevisit(f.places[9], f.rng, 0));
    ASSERT_EQ(f.w.merged - f.before, 2u) << name;
    f.expectLastTwo(second, 8, third, 9, name);
    EXPECT_TRUE(f.w.g.node(first).active()) << name << ": the dropped node stays";
    EXPECT_EQ(f.w.lc.followsUnconfirmed(), 1u) << name;
  }
}

// A stretch that looks like places 5..8 (a parallel corridor with the same posters), after which
// the walk goes on somewhere new: the alignment is found but the walk does not follow it, so
// nothing is merged (closure.confirm_nodes). Merged at once with confirm_nodes 0; and where the
// walk does go on along the old places (place 9 next), the opening and the next node merge.
TEST(LoopCloser, AnOpeningMergesOnlyOnceTheWalkFollowsIt) {
  // 0: look-alike, confirmation on; 1: the same, confirm_nodes 0; 2: a true revisit of 5..9
  for (const int variant : {0, 1, 2}) {
    Tuning t;
    if (variant == 1) t.closure.confirm_nodes = 0;
    Walk w(t);
    std::mt19937 rng(15);
    const std::vector<FeatureSet> places = w.newPlaces(rng, 20, 10.0);  // nodes 0..19
    double time = 200;
    for (int p = 5; p <= 8; ++p) w.add(ringRevisit(places[p], rng, 0), time += 10, 0.0);
    const size_t after_run = w.merged;
    if (variant == 2) {
      w.add(ringRevisit(places[9], rng, 0), time += 10, 0.0);
      EXPECT_EQ(w.merged, 5u);
      EXPECT_EQ(w.lc.closures(), 1u);
      ASSERT_EQ(w.events.size(), 5u);
      for (size_t i = 0; i < 4; ++i) EXPECT_EQ(w.events[i].into, 5 + i);
      EXPECT_EQ(w.events[4].into, 9u);
      EXPECT_TRUE(w.events[0].opening);
      EXPECT_FALSE(w.events[4].opening);
      continue;
    }
    for (int i = 0; i < 3; ++i) w.add(ringPlace(rng, 60), time += 10, 0.0);
    if (variant == 0) {
      EXPECT_EQ(after_run, 0u) << "an opening waits for the walk to follow it";
      EXPECT_EQ(w.merged, 0u);
      EXPECT_EQ(w.lc.closures(), 0u);
      EXPECT_EQ(w.lc.unconfirmed(), 1u);
    } else {
      EXPECT_EQ(w.merged, 4u) << "the same run is an alignment that would close";
      EXPECT_EQ(w.lc.closures(), 1u);
    }
  }
}

// An aligned run whose pairs disagree on the frames' rotation: a pair whose measured rotation the
// two walks contradict is left out of the merge, the rest close.
TEST(LoopCloser, AnOpeningAlignmentKeepsOnlyPairsThatAgreeOnTheRotation) {
  Walk w;
  std::mt19937 rng(13);
  const std::vector<FeatureSet> places = w.newPlaces(rng, 12, 10.0);
  double time = 120;
  std::vector<uint32_t> ids;
  // Places 2..7 again, straight on; place 4's view comes turned by 90° (a look-alike of it).
  for (int p = 2; p <= 7; ++p)
    ids.push_back(w.add(ringRevisit(places[p], rng, p == 4 ? 1 : 0), time += 10, 0.0));
  EXPECT_EQ(w.lc.closures(), 1u);
  for (const auto& e : w.events) EXPECT_NE(e.into, 4u) << "the contradicting pair merged";
  EXPECT_TRUE(w.g.node(ids[2]).active());
  EXPECT_GE(w.merged, 4u);
}

// Two stretches of corridor with the same mural on one wall: the views share the mural (half the
// view, spread over 180° of bearings, so no 60° sector holds most of it) and nothing on the other
// wall. Matches confined to one half of the view are one object, not the same place: no loop;
// with the half-view check off, the same walk closes.
TEST(LoopCloser, AMuralOnOneWallIsNotALoop) {
  for (const bool check : {true, false}) {
    Tuning t;
    if (!check) t.closure.max_half_share = 1.0;
    Walk w(t);
    std::mt19937 rng(14);
    const FeatureSet mural = ringPlace(rng, 60);
    auto alongMural = [&] {  // cameras 0 and 1 see the mural, 2 and 3 a wall of their own
      const FeatureSet m = revisit(mural, rng, 8);
      const FeatureSet other = ringPlace(rng, 60);
      FeatureSet fs(DescriptorKind::Orb, m.size());
      for (size_t i = 0; i < m.size(); ++i) {
        const bool on_mural = m.feature(i).camera < 2;
        fs.push(on_mural ? m.feature(i) : other.feature(i),
                on_mural ? m.descriptor(i) : other.descriptor(i));
      }
      return fs;
    };
    double time = 0;
    for (int i = 0; i < 20; ++i) w.add(ringPlace(rng, 60), time += 10, 0.0);
    for (int i = 0; i < 5; ++i) w.add(alongMural(), time += 10, 0.0);
    for (int i = 0; i < 20; ++i) w.add(ringPlace(rng, 60), time += 10, 0.0);
    for (int i = 0; i < 5; ++i) w.add(alongMural(), time += 10, 0.0);
    if (check)
      EXPECT_EQ(w.merged, 0u);
    else
      EXPECT_GE(w.merged, t.closure.min_length) << "the walk must be one that would close";
  }
}

}  // namespace
}  // namespace bodynav::core
