#include "map_file.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace bodynav::core {

namespace {

std::array<uint32_t, 256> makeCrcTable() {
  std::array<uint32_t, 256> t{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}

std::string offsetText(size_t off) {
  return "offset " + std::to_string(off);
}

bool validTag(const std::string& tag) {
  if (tag.size() != 4) return false;
  return std::all_of(tag.begin(), tag.end(), [](char c) { return c >= 0x21 && c <= 0x7e; });
}

uint32_t getU32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
         static_cast<uint32_t>(p[2]) << 16 | static_cast<uint32_t>(p[3]) << 24;
}

uint64_t getU64(const uint8_t* p) {
  return static_cast<uint64_t>(getU32(p)) | static_cast<uint64_t>(getU32(p + 4)) << 32;
}

}  // namespace

uint32_t crc32(std::span<const uint8_t> data, uint32_t crc) {
  static const std::array<uint32_t, 256> table = makeCrcTable();
  crc = ~crc;
  for (uint8_t b : data) crc = table[(crc ^ b) & 0xff] ^ (crc >> 8);
  return ~crc;
}

// --- ByteWriter ---------------------------------------------------------------------------------

void ByteWriter::u32(uint32_t v) {
  for (int i = 0; i < 4; ++i) buf_.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void ByteWriter::u64(uint64_t v) {
  for (int i = 0; i < 8; ++i) buf_.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void ByteWriter::f32(float v) {
  u32(std::bit_cast<uint32_t>(v));
}
void ByteWriter::f64(double v) {
  u64(std::bit_cast<uint64_t>(v));
}
void ByteWriter::bytes(const void* p, size_t n) {
  const auto* b = static_cast<const uint8_t*>(p);
  buf_.insert(buf_.end(), b, b + n);
}
void ByteWriter::str(const std::string& s) {
  u32(static_cast<uint32_t>(s.size()));
  bytes(s.data(), s.size());
}

// --- ByteReader ---------------------------------------------------------------------------------

bool ByteReader::fail(const std::string& what) {
  if (!failed_) {
    error_ = where_ + " at " + offsetText(fileOffset()) + ": " + what;
    failed_ = true;
  }
  return false;
}

bool ByteReader::need(size_t n) {
  if (failed_) return false;
  if (d_.size() - pos_ < n)
    return fail("needs " + std::to_string(n) + " more bytes, the section has " +
                std::to_string(d_.size() - pos_));
  return true;
}

uint8_t ByteReader::u8() {
  if (!need(1)) return 0;
  return d_[pos_++];
}
uint32_t ByteReader::u32() {
  if (!need(4)) return 0;
  const uint32_t v = getU32(d_.data() + pos_);
  pos_ += 4;
  return v;
}
uint64_t ByteReader::u64() {
  if (!need(8)) return 0;
  const uint64_t v = getU64(d_.data() + pos_);
  pos_ += 8;
  return v;
}
float ByteReader::f32() {
  return std::bit_cast<float>(u32());
}
double ByteReader::f64() {
  return std::bit_cast<double>(u64());
}
bool ByteReader::bytes(void* out, size_t n) {
  if (!need(n)) return false;
  std::memcpy(out, d_.data() + pos_, n);
  pos_ += n;
  return true;
}
bool ByteReader::str(std::string& out, size_t max_len) {
  const uint32_t n = u32();
  if (failed_) return false;
  if (n > max_len)
    return fail("a text of " + std::to_string(n) + " bytes, more than the " +
                std::to_string(max_len) + " allowed");
  if (!need(n)) return false;
  out.assign(reinterpret_cast<const char*>(d_.data() + pos_), n);
  pos_ += n;
  return true;
}

// --- SectionFile --------------------------------------------------------------------------------

void SectionFile::add(const std::string& tag, uint32_t version, bool required,
                      std::vector<uint8_t> payload) {
  Section s;
  std::memcpy(s.tag.data(), tag.data(), std::min<size_t>(4, tag.size()));
  s.version = version;
  s.flags = required ? kSectionRequired : 0;
  s.payload = std::move(payload);
  sections_.push_back(std::move(s));
}

const Section* SectionFile::find(const std::string& tag) const {
  for (const auto& s : sections_)
    if (s.tagName() == tag) return &s;
  return nullptr;
}

std::vector<uint8_t> SectionFile::encode() const {
  ByteWriter w;
  w.bytes(kMapMagic.data(), kMapMagic.size());
  w.u32(kMapFormatVersion);
  w.u32(static_cast<uint32_t>(sections_.size()));
  w.u32(crc32(w.buffer()));
  for (const auto& s : sections_) {
    const size_t start = w.buffer().size();
    w.bytes(s.tag.data(), 4);
    w.u32(s.version);
    w.u32(s.flags);
    w.u64(s.payload.size());
    w.bytes(s.payload.data(), s.payload.size());
    w.u32(crc32(std::span<const uint8_t>(w.buffer()).subspan(start)));
  }
  return std::move(w.buffer());
}

Result<SectionFile> SectionFile::parse(std::span<const uint8_t> bytes, const std::string& name,
                                       const std::vector<std::string>& known,
                                       size_t max_section_bytes) {
  auto err = [&](const std::string& what) { return makeError(name + ": " + what); };
  if (bytes.size() < kMapHeaderBytes ||
      !std::equal(kMapMagic.begin(), kMapMagic.end(), bytes.begin())) {
    if (bytes.size() >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N')
      return err("not a bodynav map (this is a PNG image)");
    if (bytes.size() < kMapMagic.size() ||
        !std::equal(kMapMagic.begin(), kMapMagic.end(), bytes.begin()))
      return err("not a bodynav map (no BNMAP magic number at offset 0)");
    return err("truncated: " + std::to_string(bytes.size()) + " bytes, shorter than the header");
  }
  const uint32_t version = getU32(bytes.data() + 8);
  const uint32_t count = getU32(bytes.data() + 12);
  if (getU32(bytes.data() + 16) != crc32(bytes.subspan(0, 16)))
    return err("header checksum mismatch at offset 16 (the file is corrupt)");
  if (version > kMapFormatVersion)
    return err("format version " + std::to_string(version) + " is newer than this bodynav's " +
               std::to_string(kMapFormatVersion) + " (update bodynav)");
  if (version == 0) return err("format version 0 is not valid");
  SectionFile f;
  size_t off = kMapHeaderBytes;
  for (uint32_t i = 0; i < count; ++i) {
    const std::string where = "section " + std::to_string(i + 1) + " of " + std::to_string(count);
    if (bytes.size() - off < kSectionHeaderBytes)
      return err("truncated in the header of " + where + " at " + offsetText(off));
    Section s;
    std::memcpy(s.tag.data(), bytes.data() + off, 4);
    s.version = getU32(bytes.data() + off + 4);
    s.flags = getU32(bytes.data() + off + 8);
    const uint64_t len = getU64(bytes.data() + off + 12);
    const std::string tag = s.tagName();
    const std::string label = where + (validTag(tag) ? " '" + tag + "'" : "");
    if (len > max_section_bytes)
      return err(label + " at " + offsetText(off) + ": length " + std::to_string(len) +
                 " exceeds the " + std::to_string(max_section_bytes) +
                 " bytes the tuning's capacities allow");
    if (bytes.size() - off - kSectionHeaderBytes < len + 4)
      return err("truncated: " + label + " at " + offsetText(off) + " declares " +
                 std::to_string(len) + " bytes, the file has " +
                 std::to_string(bytes.size() - off - kSectionHeaderBytes) + " left");
    const size_t crc_at = off + kSectionHeaderBytes + static_cast<size_t>(len);
    if (getU32(bytes.data() + crc_at) != crc32(bytes.subspan(off, crc_at - off)))
      return err("checksum mismatch in " + label + " (" + offsetText(off) + " to " +
                 offsetText(crc_at) + "): the file is corrupt");
    if (!validTag(tag)) return err(label + " at " + offsetText(off) + ": invalid tag");
    const bool is_known = std::find(known.begin(), known.end(), tag) != known.end();
    if (!is_known && (s.flags & kSectionRequired))
      return err(label + " is required but unknown to this bodynav (update bodynav)");
    if (f.find(tag)) return err(label + " at " + offsetText(off) + ": a second '" + tag + "'");
    s.payload_offset = off + kSectionHeaderBytes;
    s.payload.assign(bytes.begin() + static_cast<std::ptrdiff_t>(s.payload_offset),
                     bytes.begin() + static_cast<std::ptrdiff_t>(crc_at));
    if (is_known) f.sections_.push_back(std::move(s));  // unknown optional: skipped
    off = crc_at + 4;
  }
  if (off != bytes.size())
    return err(std::to_string(bytes.size() - off) + " stray bytes after the last section at " +
               offsetText(off));
  return f;
}

// --- The map's sections -------------------------------------------------------------------------

MapLimits MapLimits::fromTuning(const Tuning& t) {
  MapLimits l;
  l.kind = t.features.type == "sift" ? DescriptorKind::Sift : DescriptorKind::Orb;
  l.max_nodes = t.graph.max_nodes;
  l.features_per_node = t.graph.features_per_node;
  return l;
}

namespace {

constexpr uint32_t kTuneVersion = 1, kRigVersion = 2, kGraphVersion = 2, kTruthVersion = 1;

size_t descriptorBytes(DescriptorKind k) {
  return k == DescriptorKind::Orb ? FeatureSet::kOrbBytes : FeatureSet::kSiftDims * 4;
}
constexpr size_t kFeatureBytes = 4 * 3 + 1;  // x, y, response, camera
constexpr size_t kEdgeBytes = 4 + 8 + 8;
// id, created, mark len, merged_into, features, edges
constexpr size_t kNodeFixedBytes = 4 + 8 + 4 + 4 + 4 + 4;

const char* kindName(DescriptorKind k) {
  return k == DescriptorKind::Orb ? "orb" : "sift";
}

}  // namespace

std::vector<std::string> mapKnownTags() {
  return {kTagTuning, kTagRig, kTagGraph, kTagTruth};
}

size_t mapMaxSectionBytes(const MapLimits& l) {
  const size_t per_node =
      kNodeFixedBytes + l.max_mark_bytes +
      l.features_per_node * l.max_cameras * (kFeatureBytes + descriptorBytes(l.kind)) +
      l.max_edges_per_node * kEdgeBytes;
  return 1024 + l.max_nodes * per_node;
}

SectionFile encodeMap(const MapView& m) {
  static const RigModel kNoRig;
  const RigModel& rig = m.rig ? *m.rig : kNoRig;
  SectionFile f;
  {
    ByteWriter w;
    w.u8(static_cast<uint8_t>(m.kind));
    w.u32(m.cameras);
    w.u32(m.features_per_node);
    w.u32(m.max_nodes);
    f.add(kTagTuning, kTuneVersion, true, std::move(w.buffer()));
  }
  {
    ByteWriter w;
    w.u32(static_cast<uint32_t>(rig.cameras.size()));
    for (const auto& c : rig.cameras) {
      w.f64(c.theta_deg);
      w.f64(c.k_deg_per_px);
      w.f64(c.cx_px);
      w.u32(static_cast<uint32_t>(c.width));
      w.u32(static_cast<uint32_t>(c.height));
      for (double l : c.lens_deg) w.f64(l);  // version 2: the lens terms
    }
    w.u32(static_cast<uint32_t>(rig.H.size()));
    for (const auto& row : rig.H) {
      w.u32(static_cast<uint32_t>(row.size()));
      for (double v : row) w.f64(v);
    }
    w.f64(rig.antisymmetry_error_deg);
    w.f64(rig.circular_error_deg);
    w.u64(rig.matches_used);
    f.add(kTagRig, kRigVersion, true, std::move(w.buffer()));
  }
  {
    ByteWriter w;
    w.u32(static_cast<uint32_t>(m.nodes.size()));
    w.u64(m.merges);
    for (const auto& n : m.nodes) {
      w.u32(n.id);
      w.f64(n.created_s);
      w.str(n.mark);
      w.u32(n.merged_into);  // version 2: loop closure
      const FeatureSet& fs = n.features;
      w.u32(static_cast<uint32_t>(fs.size()));
      for (size_t i = 0; i < fs.size(); ++i) {
        const Feature& ft = fs.feature(i);
        w.f32(ft.x);
        w.f32(ft.y);
        w.f32(ft.response);
        w.u8(ft.camera);
      }
      for (size_t i = 0; i < fs.size(); ++i) {
        if (fs.kind() == DescriptorKind::Orb) {
          w.bytes(fs.orb(i), FeatureSet::kOrbBytes);
        } else {
          const float* d = fs.sift(i);
          for (size_t k = 0; k < FeatureSet::kSiftDims; ++k) w.f32(d[k]);
        }
      }
      w.u32(static_cast<uint32_t>(n.edges.size()));
      for (const auto& e : n.edges) {
        w.u32(e.to);
        w.f64(e.departure_bearing_deg);
        w.f64(e.frame_rotation_deg);
      }
    }
    f.add(kTagGraph, kGraphVersion, true, std::move(w.buffer()));
  }
  if (!m.truth.empty()) {
    ByteWriter w;
    w.str(m.truth_world);
    w.u32(static_cast<uint32_t>(m.truth.size()));
    for (const auto& p : m.truth) {
      w.f64(p.x);
      w.f64(p.y);
      w.f64(p.yaw_deg);
    }
    f.add(kTagTruth, kTruthVersion, false, std::move(w.buffer()));
  }
  return f;
}

Result<MapData> decodeMap(const SectionFile& file, const std::string& name,
                          const MapLimits& limits) {
  MapData m;
  auto section = [&](const char* tag, uint32_t max_version) -> Result<const Section*> {
    const Section* s = file.find(tag);
    if (!s) return makeError(name + ": the required section '" + tag + "' is missing");
    if (s->version == 0 || s->version > max_version)
      return makeError(name + ": section '" + tag + "' has version " + std::to_string(s->version) +
                       ", this bodynav reads up to " + std::to_string(max_version));
    return s;
  };
  auto reader = [&](const Section& s) {
    return ByteReader(s.payload, s.payload_offset, name + ": section '" + s.tagName() + "'");
  };
  auto finishSection = [&](ByteReader& r) -> Status {
    if (!r.failed() && r.remaining() != 0)
      r.fail(std::to_string(r.remaining()) + " unread bytes at the end of the section");
    if (r.failed()) return makeError(r.error());
    return {};
  };

  // TUNE: descriptor kind and capacities; the map must fit this unit's.
  auto tune = section(kTagTuning, kTuneVersion);
  if (!tune) return tune.error();
  {
    ByteReader r = reader(*tune.value());
    const uint8_t kind = r.u8();
    if (!r.failed() && kind > static_cast<uint8_t>(DescriptorKind::Sift))
      r.fail("unknown descriptor kind " + std::to_string(kind));
    m.kind = static_cast<DescriptorKind>(kind);
    if (!r.failed() && m.kind != limits.kind)
      r.fail(std::string("the map holds ") + kindName(m.kind) + " descriptors, the tuning uses " +
             kindName(limits.kind));
    m.cameras = r.u32();
    if (!r.failed() && (m.cameras == 0 || m.cameras > limits.max_cameras))
      r.fail(std::to_string(m.cameras) + " cameras, allowed 1.." +
             std::to_string(limits.max_cameras));
    m.features_per_node = r.u32();
    if (!r.failed() && m.features_per_node > limits.features_per_node)
      r.fail("made with " + std::to_string(m.features_per_node) +
             " features per node and camera, more than the tuning's " +
             std::to_string(limits.features_per_node));
    m.max_nodes = r.u32();
    if (auto s = finishSection(r); !s) return s.error();
  }

  // RIGM: the rig the map was recorded with.
  auto rigs = section(kTagRig, kRigVersion);
  if (!rigs) return rigs.error();
  {
    ByteReader r = reader(*rigs.value());
    const uint32_t nc = r.u32();
    if (!r.failed() && nc != 0 && nc != m.cameras)
      r.fail("the rig has " + std::to_string(nc) + " cameras, the map " +
             std::to_string(m.cameras));
    for (uint32_t i = 0; i < nc && !r.failed(); ++i) {
      CameraBearing c;
      c.theta_deg = r.f64();
      c.k_deg_per_px = r.f64();
      c.cx_px = r.f64();
      const uint32_t w = r.u32(), h = r.u32();
      if (!r.failed() && (w > 1u << 16 || h > 1u << 16))
        r.fail("camera " + std::to_string(i) + " of " + std::to_string(w) + "x" +
               std::to_string(h) + " pixels");
      if (!r.failed() &&
          !(std::isfinite(c.theta_deg) && std::isfinite(c.k_deg_per_px) && std::isfinite(c.cx_px)))
        r.fail("camera " + std::to_string(i) + " has a non-finite bearing model");
      if (rigs.value()->version >= 2)
        for (double& l : c.lens_deg) {
          l = r.f64();
          if (!r.failed() && !(std::isfinite(l) && std::fabs(l) <= CameraBearing::kMaxLensDeg))
            r.fail("camera " + std::to_string(i) + " has lens terms out of range");
        }
      c.width = static_cast<int>(w);
      c.height = static_cast<int>(h);
      m.rig.cameras.push_back(c);
    }
    const uint32_t rows = r.u32();
    if (!r.failed() && rows != nc)
      r.fail("match matrix of " + std::to_string(rows) + " rows for " + std::to_string(nc) +
             " cameras");
    for (uint32_t i = 0; i < rows && !r.failed(); ++i) {
      const uint32_t cols = r.u32();
      if (!r.failed() && cols != nc)
        r.fail("match matrix row " + std::to_string(i) + " has " + std::to_string(cols) +
               " columns");
      std::vector<double> row;
      for (uint32_t j = 0; j < cols && !r.failed(); ++j) row.push_back(r.f64());
      m.rig.H.push_back(std::move(row));
    }
    m.rig.antisymmetry_error_deg = r.f64();
    m.rig.circular_error_deg = r.f64();
    m.rig.matches_used = r.u64();
    if (auto s = finishSection(r); !s) return s.error();
  }

  // GRPH: nodes with their features and edges.
  auto graph = section(kTagGraph, kGraphVersion);
  if (!graph) return graph.error();
  {
    ByteReader r = reader(*graph.value());
    const uint32_t count = r.u32();
    if (!r.failed() && count > limits.max_nodes)
      r.fail(std::to_string(count) + " nodes, more than the tuning's max_nodes " +
             std::to_string(limits.max_nodes));
    if (!r.failed() && static_cast<uint64_t>(count) * kNodeFixedBytes > r.remaining())
      r.fail(std::to_string(count) + " nodes cannot fit in the " + std::to_string(r.remaining()) +
             " bytes left");
    m.merges = r.u64();
    const size_t max_features = limits.features_per_node * m.cameras;
    const size_t dbytes = descriptorBytes(m.kind);
    if (!r.failed()) m.nodes.reserve(count);
    std::vector<uint8_t> desc(dbytes);
    for (uint32_t i = 0; i < count && !r.failed(); ++i) {
      Node n;
      n.id = r.u32();
      const std::string at = "node " + std::to_string(i);
      if (!r.failed() && n.id != i)
        r.fail(at + " has id " + std::to_string(n.id) + " (ids must run 0..n-1)");
      n.created_s = r.f64();
      if (!r.failed() && !std::isfinite(n.created_s)) r.fail(at + ": non-finite creation time");
      r.str(n.mark, limits.max_mark_bytes);
      if (graph.value()->version >= 2) {
        n.merged_into = r.u32();
        // Merges go from a newer node into an older one, so following them always ends.
        if (!r.failed() && n.merged_into != kNoNode && n.merged_into >= i)
          r.fail(at + " is merged into node " + std::to_string(n.merged_into) +
                 " (must be an older node)");
      }
      const uint32_t nf = r.u32();
      if (!r.failed() && nf > max_features)
        r.fail(at + " has " + std::to_string(nf) + " features, more than the " +
               std::to_string(max_features) + " the tuning allows");
      if (!r.failed() && static_cast<uint64_t>(nf) * (kFeatureBytes + dbytes) > r.remaining())
        r.fail(at + ": " + std::to_string(nf) + " features cannot fit in the bytes left");
      if (r.failed()) break;
      n.features.reset(m.kind, nf);
      std::vector<Feature> feats(nf);
      for (auto& ft : feats) {
        ft.x = r.f32();
        ft.y = r.f32();
        ft.response = r.f32();
        ft.camera = r.u8();
        if (r.failed()) break;
        if (ft.camera >= m.cameras)
          r.fail(at + ": a feature on camera " + std::to_string(ft.camera) + " of " +
                 std::to_string(m.cameras));
        else if (!std::isfinite(ft.x) || !std::isfinite(ft.y) || !std::isfinite(ft.response))
          r.fail(at + ": a feature with a non-finite position or response");
      }
      for (uint32_t k = 0; k < nf && !r.failed(); ++k) {
        if (m.kind == DescriptorKind::Orb) {
          r.bytes(desc.data(), dbytes);
        } else {
          float* d = reinterpret_cast<float*>(desc.data());
          for (size_t j = 0; j < FeatureSet::kSiftDims; ++j) d[j] = r.f32();
        }
        if (!r.failed()) n.features.push(feats[k], desc.data());
      }
      const uint32_t ne = r.u32();
      if (!r.failed() && ne > limits.max_edges_per_node)
        r.fail(at + " has " + std::to_string(ne) + " edges, more than the " +
               std::to_string(limits.max_edges_per_node) + " allowed");
      if (!r.failed() && static_cast<uint64_t>(ne) * kEdgeBytes > r.remaining())
        r.fail(at + ": " + std::to_string(ne) + " edges cannot fit in the bytes left");
      for (uint32_t k = 0; k < ne && !r.failed(); ++k) {
        Edge e;
        e.to = r.u32();
        e.departure_bearing_deg = r.f64();
        e.frame_rotation_deg = r.f64();
        if (r.failed()) break;
        if (e.to >= count || e.to == i)
          r.fail(at + ": an edge to node " + std::to_string(e.to) + " (the graph has " +
                 std::to_string(count) + ")");
        else if (!std::isfinite(e.departure_bearing_deg) || std::isinf(e.frame_rotation_deg))
          r.fail(at + ": an edge with a non-finite bearing");
        n.edges.push_back(e);
      }
      m.nodes.push_back(std::move(n));
    }
    if (auto s = finishSection(r); !s) return s.error();
  }

  // TRUE (optional): simulation ground truth, one pose per node.
  if (const Section* t = file.find(kTagTruth)) {
    if (t->version == 0 || t->version > kTruthVersion)
      return makeError(name + ": section 'TRUE' has version " + std::to_string(t->version) +
                       ", this bodynav reads up to " + std::to_string(kTruthVersion));
    ByteReader r = reader(*t);
    r.str(m.truth_world, limits.max_mark_bytes);
    const uint32_t count = r.u32();
    if (!r.failed() && count != m.nodes.size())
      r.fail(std::to_string(count) + " true poses for " + std::to_string(m.nodes.size()) +
             " nodes");
    for (uint32_t i = 0; i < count && !r.failed(); ++i) {
      TruePose p;
      p.x = r.f64();
      p.y = r.f64();
      p.yaw_deg = r.f64();
      m.truth.push_back(p);
    }
    if (auto s = finishSection(r); !s) return s.error();
  }
  return m;
}

Result<MapData> decodeMapBytes(std::span<const uint8_t> bytes, const std::string& name,
                               const MapLimits& limits) {
  auto f = SectionFile::parse(bytes, name, mapKnownTags(), mapMaxSectionBytes(limits));
  if (!f) return f.error();
  return decodeMap(f.value(), name, limits);
}

}  // namespace bodynav::core
