// The map file format: encode → decode keeps every field bit for bit, and every kind of damage
// (truncation, flipped bits in each section, foreign files, newer versions, counts beyond the
// tuning's capacities) is refused with a message naming the file, the section and the offset.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <random>

#include "core/map_file.h"

using namespace bodynav::core;

namespace {

constexpr const char* kName = "test.bnm";

Tuning smallTuning() {
  Tuning t;
  t.graph.max_nodes = 50;
  t.graph.features_per_node = 20;
  return t;
}

MapData sampleMap(DescriptorKind kind, size_t nodes, uint32_t seed) {
  std::mt19937 rng(seed);
  MapData m;
  m.kind = kind;
  m.cameras = 4;
  m.features_per_node = 20;
  m.max_nodes = 50;
  for (double yaw : {0.0, 90.0, 180.0, -90.0}) {
    m.rig.cameras.push_back({yaw, -0.5625, 80, 160, 120});
    auto& lens = m.rig.cameras.back().lens_deg;
    lens[0] = yaw / 360, lens[1] = -3.25, lens[2] = 0.125, lens[3] = 0.75 + yaw / 1000;
  }
  m.rig.H = {{0, 90, 180, -90}, {-90, 0, 90, 180}, {180, -90, 0, 90}, {90, 180, -1000, 0}};
  m.rig.antisymmetry_error_deg = 3.25;
  m.rig.circular_error_deg = 0.5;
  m.rig.matches_used = 1234;
  m.merges = 3;
  for (size_t i = 0; i < nodes; ++i) {
    Node n;
    n.id = static_cast<uint32_t>(i);
    n.created_s = 0.1 * static_cast<double>(i) + 1e-9;
    if (i == 2) n.mark = "kitchen";
    const size_t nf = 5 + rng() % 60;
    n.features.reset(kind, nf);
    for (size_t k = 0; k < nf; ++k) {
      Feature f;
      f.x = static_cast<float>(rng() % 16000) / 100.0f;
      f.y = static_cast<float>(rng() % 12000) / 100.0f;
      f.response = static_cast<float>(rng()) / 1e9f;
      f.camera = static_cast<uint8_t>(k % 4);
      if (kind == DescriptorKind::Orb) {
        uint8_t d[32];
        for (auto& b : d) b = static_cast<uint8_t>(rng());
        n.features.push(f, d);
      } else {
        float d[128];
        for (auto& v : d) v = static_cast<float>(rng() % 1000) / 7.0f;
        n.features.push(f, d);
      }
    }
    if (i > 0) n.edges.push_back({static_cast<uint32_t>(i - 1), 179.5, -12.25});
    if (i + 1 < nodes)
      n.edges.push_back({static_cast<uint32_t>(i + 1), 3.5,
                         i % 3 == 0 ? std::numeric_limits<double>::quiet_NaN() : 12.25});
    m.nodes.push_back(std::move(n));
  }
  m.truth_world = "home";
  for (size_t i = 0; i < nodes; ++i) m.truth.push_back({1.5 * i, -0.25 * i, 10.0 * i});
  return m;
}

std::vector<uint8_t> bytesOf(const MapData& m) {
  return encodeMap(m.view()).encode();
}

MapLimits limits(DescriptorKind kind = DescriptorKind::Orb) {
  MapLimits l = MapLimits::fromTuning(smallTuning());
  l.kind = kind;
  return l;
}

bool sameBits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

void expectSame(const MapData& a, const MapData& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.cameras, b.cameras);
  EXPECT_EQ(a.merges, b.merges);
  EXPECT_EQ(a.rig.H, b.rig.H);
  ASSERT_EQ(a.rig.cameras.size(), b.rig.cameras.size());
  for (size_t c = 0; c < a.rig.cameras.size(); ++c) {
    EXPECT_TRUE(sameBits(a.rig.cameras[c].k_deg_per_px, b.rig.cameras[c].k_deg_per_px));
    for (int l = 0; l < 4; ++l)
      EXPECT_TRUE(sameBits(a.rig.cameras[c].lens_deg[l], b.rig.cameras[c].lens_deg[l]));
    EXPECT_EQ(a.rig.cameras[c].width, b.rig.cameras[c].width);
  }
  for (size_t i = 0; i < a.nodes.size(); ++i) {
    const Node &x = a.nodes[i], &y = b.nodes[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_TRUE(sameBits(x.created_s, y.created_s));
    EXPECT_EQ(x.mark, y.mark);
    ASSERT_EQ(x.features.size(), y.features.size());
    for (size_t k = 0; k < x.features.size(); ++k) {
      EXPECT_EQ(x.features.feature(k).x, y.features.feature(k).x);
      EXPECT_EQ(x.features.feature(k).camera, y.features.feature(k).camera);
      const size_t db = x.features.kind() == DescriptorKind::Orb ? 32 : 512;
      EXPECT_EQ(std::memcmp(x.features.descriptor(k), y.features.descriptor(k), db), 0);
    }
    ASSERT_EQ(x.edges.size(), y.edges.size());
    for (size_t k = 0; k < x.edges.size(); ++k) {
      EXPECT_EQ(x.edges[k].to, y.edges[k].to);
      EXPECT_TRUE(sameBits(x.edges[k].departure_bearing_deg, y.edges[k].departure_bearing_deg));
      EXPECT_TRUE(sameBits(x.edges[k].frame_rotation_deg, y.edges[k].frame_rotation_deg));
    }
  }
  EXPECT_EQ(a.truth_world, b.truth_world);
  ASSERT_EQ(a.truth.size(), b.truth.size());
}

// Where each section starts in the encoded file (header offset, payload length).
struct Span {
  std::string tag;
  size_t at, len;
};
std::vector<Span> sectionsOf(const std::vector<uint8_t>& b) {
  std::vector<Span> out;
  size_t off = kMapHeaderBytes;
  while (off < b.size()) {
    uint64_t len = 0;
    for (int i = 0; i < 8; ++i) len |= static_cast<uint64_t>(b[off + 12 + i]) << (8 * i);
    out.push_back({std::string(reinterpret_cast<const char*>(&b[off]), 4), off, len});
    off += kSectionHeaderBytes + len + 4;
  }
  return out;
}

}  // namespace

TEST(Crc32, KnownValue) {
  const char* s = "123456789";
  EXPECT_EQ(crc32({reinterpret_cast<const uint8_t*>(s), 9}), 0xCBF43926u);
}

TEST(MapFile, RoundTripKeepsEveryFieldAndReencodesToTheSameBytes) {
  for (DescriptorKind kind : {DescriptorKind::Orb, DescriptorKind::Sift}) {
    const MapData m = sampleMap(kind, 12, 7);
    const auto bytes = bytesOf(m);
    auto back = decodeMapBytes(bytes, kName, limits(kind));
    ASSERT_TRUE(back) << back.message();
    expectSame(m, back.value());
    EXPECT_EQ(bytesOf(back.value()), bytes);
  }
}

// A map saved before the bearing model had lens terms (RIGM version 1: θ, k, cx, width and
// height per camera) loads with a linear model, as it was recorded.
TEST(MapFile, RigVersion1LoadsAsALinearBearingModel) {
  const MapData m = sampleMap(DescriptorKind::Orb, 4, 5);
  const SectionFile now = encodeMap(m.view());
  SectionFile old;
  for (const auto& s : now.sections()) {
    std::vector<uint8_t> p = s.payload;
    uint32_t version = s.version;
    if (s.tagName() == "RIGM") {
      ASSERT_EQ(version, 2u);
      const size_t nc = p[0] | p[1] << 8 | p[2] << 16 | static_cast<size_t>(p[3]) << 24;
      std::vector<uint8_t> v1(p.begin(), p.begin() + 4);
      size_t at = 4;
      for (size_t c = 0; c < nc; ++c, at += 64)  // 3 f64 and 2 u32, then the 4 lens terms
        v1.insert(v1.end(), p.begin() + static_cast<long>(at),
                  p.begin() + static_cast<long>(at + 32));
      v1.insert(v1.end(), p.begin() + static_cast<long>(at), p.end());
      p = std::move(v1);
      version = 1;
    }
    old.add(s.tagName(), version, (s.flags & kSectionRequired) != 0, std::move(p));
  }
  auto back = decodeMapBytes(old.encode(), kName, limits());
  ASSERT_TRUE(back) << back.message();
  ASSERT_EQ(back.value().rig.cameras.size(), 4u);
  for (size_t c = 0; c < 4; ++c) {
    const auto& cb = back.value().rig.cameras[c];
    EXPECT_TRUE(cb.linear());
    EXPECT_TRUE(sameBits(cb.k_deg_per_px, m.rig.cameras[c].k_deg_per_px));
    EXPECT_TRUE(sameBits(cb.theta_deg, m.rig.cameras[c].theta_deg));
  }
  EXPECT_EQ(back.value().rig.H, m.rig.H);
  EXPECT_EQ(back.value().nodes.size(), m.nodes.size());
}

TEST(MapFile, LittleEndianHeaderLayout) {
  const auto b = bytesOf(sampleMap(DescriptorKind::Orb, 2, 1));
  EXPECT_EQ(std::memcmp(b.data(), kMapMagic.data(), 8), 0);
  EXPECT_EQ(b[8], kMapFormatVersion);  // u32 little-endian
  EXPECT_EQ(b[9] | b[10] | b[11], 0);
  EXPECT_EQ(b[12], 4);  // TUNE, RIGM, GRPH, TRUE
  const auto s = sectionsOf(b);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0].tag, "TUNE");
  EXPECT_EQ(s[1].tag, "RIGM");
  EXPECT_EQ(s[2].tag, "GRPH");
  EXPECT_EQ(s[3].tag, "TRUE");
}

TEST(MapFile, EveryTruncationIsRefused) {
  const auto b = bytesOf(sampleMap(DescriptorKind::Orb, 6, 2));
  // Every cut in the header and section headers, and a stride through the payloads.
  for (size_t cut = 0; cut < b.size(); cut += cut < 64 ? 1 : 37) {
    std::vector<uint8_t> t(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(cut));
    auto r = decodeMapBytes(t, kName, limits());
    ASSERT_FALSE(r) << "cut at " << cut << " accepted";
    EXPECT_EQ(r.message().rfind(std::string(kName) + ": ", 0), 0u) << r.message();
    if (cut >= kMapHeaderBytes) {
      EXPECT_NE(r.message().find("truncated"), std::string::npos)
          << "cut " << cut << ": " << r.message();
    }
  }
}

TEST(MapFile, FlippedBitInEachSectionIsRefusedNamingIt) {
  const auto b = bytesOf(sampleMap(DescriptorKind::Orb, 6, 3));
  const auto secs = sectionsOf(b);
  for (size_t si = 0; si < secs.size(); ++si) {
    const auto& s = secs[si];
    // The section's header, first, middle and last payload byte, and its CRC.
    std::vector<size_t> at = {s.at,
                              s.at + 4,
                              s.at + 12,
                              s.at + kSectionHeaderBytes,
                              s.at + kSectionHeaderBytes + s.len / 2,
                              s.at + kSectionHeaderBytes + s.len - 1,
                              s.at + kSectionHeaderBytes + s.len + 2};
    for (size_t pos : at)
      for (int bit : {0, 5}) {
        auto c = b;
        c[pos] ^= static_cast<uint8_t>(1u << bit);
        auto r = decodeMapBytes(c, kName, limits());
        ASSERT_FALSE(r) << "flip at " << pos << " in " << s.tag << " accepted";
        const std::string& msg = r.message();
        EXPECT_EQ(msg.rfind(std::string(kName) + ": ", 0), 0u) << msg;
        EXPECT_NE(msg.find("section " + std::to_string(si + 1)), std::string::npos)
            << "flip at " << pos << ": " << msg;
        EXPECT_NE(msg.find("offset"), std::string::npos) << msg;
      }
  }
  // And in the file header.
  for (size_t pos = 8; pos < kMapHeaderBytes; ++pos) {
    auto c = b;
    c[pos] ^= 0x10;
    auto r = decodeMapBytes(c, kName, limits());
    ASSERT_FALSE(r) << "header flip at " << pos;
    EXPECT_NE(r.message().find("header checksum"), std::string::npos) << r.message();
  }
}

TEST(MapFile, ForeignFilesAreRefused) {
  const uint8_t png[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H',
                         'D',  'R', 0,   0,   1,    0,    0,    0,    1, 0, 8, 6,  0,   0};
  auto r = decodeMapBytes(png, kName, limits());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.message(), std::string(kName) + ": not a bodynav map (this is a PNG image)");

  std::mt19937 rng(9);
  std::vector<uint8_t> noise(4096);
  for (auto& v : noise) v = static_cast<uint8_t>(rng());
  r = decodeMapBytes(noise, kName, limits());
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("no BNMAP magic number"), std::string::npos);

  auto b = bytesOf(sampleMap(DescriptorKind::Orb, 3, 4));
  b[3] = 'X';  // wrong magic
  r = decodeMapBytes(b, kName, limits());
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("no BNMAP magic number"), std::string::npos);

  EXPECT_FALSE(decodeMapBytes({}, kName, limits()));
}

TEST(MapFile, NewerFormatVersionAsksForAnUpdate) {
  auto b = bytesOf(sampleMap(DescriptorKind::Orb, 3, 5));
  b[8] = kMapFormatVersion + 1;
  const uint32_t crc = crc32({b.data(), 16});
  for (int i = 0; i < 4; ++i) b[16 + i] = static_cast<uint8_t>(crc >> (8 * i));
  auto r = decodeMapBytes(b, kName, limits());
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("format version 2 is newer"), std::string::npos) << r.message();
}

TEST(MapFile, UnknownOptionalSectionIsSkippedUnknownRequiredRefused) {
  const MapData m = sampleMap(DescriptorKind::Orb, 4, 6);
  SectionFile f = encodeMap(m.view());
  f.add("XTRA", 1, false, {1, 2, 3});
  auto r = decodeMapBytes(f.encode(), kName, limits());
  ASSERT_TRUE(r) << r.message();
  expectSame(m, r.value());

  SectionFile g = encodeMap(m.view());
  g.add("VNXT", 1, true, {1, 2, 3});
  r = decodeMapBytes(g.encode(), kName, limits());
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("'VNXT' is required but unknown"), std::string::npos) << r.message();
}

TEST(MapFile, MissingRequiredSectionIsNamed) {
  const MapData m = sampleMap(DescriptorKind::Orb, 4, 6);
  SectionFile full = encodeMap(m.view());
  SectionFile f;
  for (const auto& s : full.sections())
    if (s.tagName() != "GRPH") f.add(s.tagName(), s.version, true, s.payload);
  auto r = decodeMapBytes(f.encode(), kName, limits());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.message(), std::string(kName) + ": the required section 'GRPH' is missing");
}

TEST(MapFile, CapacitiesOfTheTuningBoundTheMap) {
  const auto b = bytesOf(sampleMap(DescriptorKind::Orb, 12, 8));
  MapLimits l = limits();
  l.max_nodes = 10;
  auto r = decodeMapBytes(b, kName, l);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("12 nodes, more than the tuning's max_nodes 10"), std::string::npos)
      << r.message();

  l = limits();
  l.features_per_node = 10;  // the map was made with 20
  r = decodeMapBytes(b, kName, l);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("section 'TUNE'"), std::string::npos) << r.message();

  r = decodeMapBytes(b, kName, limits(DescriptorKind::Sift));
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("the map holds orb descriptors, the tuning uses sift"),
            std::string::npos)
      << r.message();
}

TEST(MapFile, HugeCountsAreRefusedBeforeAllocating) {
  // A node with a feature count near 2^32, with a valid CRC: refused by count, not by bad_alloc.
  MapData m = sampleMap(DescriptorKind::Orb, 2, 10);
  SectionFile f = encodeMap(m.view());
  SectionFile g;
  for (const auto& s : f.sections()) {
    auto p = s.payload;
    if (s.tagName() == "GRPH") {
      // node 0: count u32, merges u64, id u32, created f64, mark len u32 (0), merged_into u32
      // → feature count.
      const size_t at = 4 + 8 + 4 + 8 + 4 + 4;
      p[at] = p[at + 1] = p[at + 2] = 0xff;
      p[at + 3] = 0x7f;
    }
    g.add(s.tagName(), s.version, s.flags & kSectionRequired, p);
  }
  auto r = decodeMapBytes(g.encode(), kName, limits());
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("node 0 has 2147483647 features, more than the 80"), std::string::npos)
      << r.message();
}

TEST(MapFile, EdgesOutOfRangeAreRefused) {
  MapData m = sampleMap(DescriptorKind::Orb, 4, 11);
  m.nodes[1].edges.push_back({9, 0, 0});
  auto r = decodeMapBytes(bytesOf(m), kName, limits());
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("node 1: an edge to node 9 (the graph has 4)"), std::string::npos)
      << r.message();
  m = sampleMap(DescriptorKind::Orb, 4, 11);
  m.nodes[2].id = 7;
  r = decodeMapBytes(bytesOf(m), kName, limits());
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("node 2 has id 7"), std::string::npos) << r.message();
}

TEST(PlaceGraphRestore, KeepsNodesAndMerges) {
  const Tuning t = smallTuning();
  MapData m = sampleMap(DescriptorKind::Orb, 5, 12);
  PlaceGraph g(t, DescriptorKind::Orb);
  g.restore(m.nodes);
  EXPECT_EQ(g.size(), 5u);
  EXPECT_EQ(g.merges(), 0u);
  EXPECT_EQ(g.findMark("kitchen"), 2u);
  EXPECT_EQ(g.path(0, 4).size(), 5u);
  EXPECT_EQ(g.last(), 4u);
}

TEST(MapFile, MergedNodesRoundTripAndMustPointToAnOlderNode) {
  MapData m = sampleMap(DescriptorKind::Orb, 6, 14);
  m.nodes[5].merged_into = 1;  // loop closure: node 5 lives on in node 1
  m.nodes[5].edges.clear();
  m.nodes[4].edges.erase(m.nodes[4].edges.begin() + 1);  // 4 → 5 went with it
  m.merges = 1;
  auto back = decodeMapBytes(bytesOf(m), kName, limits());
  ASSERT_TRUE(back) << back.message();
  EXPECT_EQ(back->nodes[5].merged_into, 1u);
  EXPECT_EQ(back->nodes[4].merged_into, kNoNode);
  PlaceGraph g(smallTuning(), DescriptorKind::Orb);
  g.restore(back->nodes);
  EXPECT_EQ(g.merges(), 1u);
  EXPECT_EQ(g.activeCount(), 5u);
  EXPECT_EQ(g.resolve(5), 1u);
  m.nodes[2].merged_into = 3;  // into a newer node: could loop
  auto bad = decodeMapBytes(bytesOf(m), kName, limits());
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("node 2 is merged into node 3 (must be an older node)"),
            std::string::npos)
      << bad.message();
}

TEST(MapFile, EdgeCountBeyondTheLimitIsRefused) {
  MapData m = sampleMap(DescriptorKind::Orb, 4, 13);
  for (int k = 0; k < 5; ++k) m.nodes[0].edges.push_back({1, 0, 0});
  MapLimits l = limits();
  l.max_edges_per_node = 4;
  auto r = decodeMapBytes(bytesOf(m), kName, l);
  ASSERT_FALSE(r);
  EXPECT_NE(r.message().find("node 0 has 6 edges, more than the 4 allowed"), std::string::npos)
      << r.message();
  EXPECT_TRUE(decodeMapBytes(bytesOf(m), kName, limits()));
}
