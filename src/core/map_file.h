// The map file: a versioned binary container of sections, and the map's own sections (tuning
// capacities, rig, graph, optional simulation ground truth) encoded on it. Pure encoding and
// validation: bytes in, bytes out; writing and reading files safely lives in src/app/map_store.
//
// Layout (all integers little-endian, floats as their IEEE-754 bits, never a raw struct):
//   header  : magic "BNMAP\r\n\x1a" (8) · format version u32 · section count u32 · CRC-32 of
//             the previous 16 bytes u32
//   section : tag (4 ASCII chars) · section version u32 · flags u32 (bit 0: required) ·
//             payload length u64 · payload · CRC-32 u32 over tag..payload
// A reader skips a section it does not know unless it is flagged required (then the file needs
// a newer bodynav); the map decoder then checks that the sections it needs are there. Every
// count and length is checked against the capacities of the tuning before memory is taken.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bodynav/common/result.h"
#include "place_graph.h"
#include "rig_model.h"
#include "tuning.h"

namespace bodynav::core {

constexpr std::array<uint8_t, 8> kMapMagic = {'B', 'N', 'M', 'A', 'P', '\r', '\n', 0x1a};
constexpr uint32_t kMapFormatVersion = 1;
constexpr size_t kMapHeaderBytes = 20;
constexpr size_t kSectionHeaderBytes = 20;  // tag, version, flags, length
constexpr uint32_t kSectionRequired = 1;

uint32_t crc32(std::span<const uint8_t> data, uint32_t crc = 0);

// Little-endian writer into a growing buffer.
class ByteWriter {
 public:
  void u8(uint8_t v) { buf_.push_back(v); }
  void u32(uint32_t v);
  void u64(uint64_t v);
  void f32(float v);
  void f64(double v);
  void bytes(const void* p, size_t n);
  void str(const std::string& s);  // u32 length + bytes
  std::vector<uint8_t>& buffer() { return buf_; }
  const std::vector<uint8_t>& buffer() const { return buf_; }

 private:
  std::vector<uint8_t> buf_;
};

// Bounds-checked little-endian reader over one section's payload. The first failure sticks: later
// reads return 0 and error() says what ran out where (the offset is in the whole file).
class ByteReader {
 public:
  ByteReader(std::span<const uint8_t> data, size_t file_offset, std::string where)
      : d_(data), base_(file_offset), where_(std::move(where)) {}
  uint8_t u8();
  uint32_t u32();
  uint64_t u64();
  float f32();
  double f64();
  bool bytes(void* out, size_t n);
  bool str(std::string& out, size_t max_len);
  size_t remaining() const { return failed_ ? 0 : d_.size() - pos_; }
  size_t fileOffset() const { return base_ + pos_; }
  // Records an error at the current offset (e.g. a count beyond capacity); returns false.
  bool fail(const std::string& what);
  bool failed() const { return failed_; }
  const std::string& error() const { return error_; }

 private:
  bool need(size_t n);
  std::span<const uint8_t> d_;
  size_t pos_ = 0, base_;
  std::string where_, error_;
  bool failed_ = false;
};

struct Section {
  std::array<char, 4> tag{};
  uint32_t version = 1;
  uint32_t flags = 0;
  std::vector<uint8_t> payload;
  size_t payload_offset = 0;  // in the file, when read
  std::string tagName() const { return std::string(tag.data(), 4); }
};

// The generic container: sections in order, framed and checksummed.
class SectionFile {
 public:
  // `tag`: exactly 4 printable ASCII characters.
  void add(const std::string& tag, uint32_t version, bool required, std::vector<uint8_t> payload);
  const Section* find(const std::string& tag) const;
  const std::vector<Section>& sections() const { return sections_; }
  std::vector<uint8_t> encode() const;
  // Validates the magic, the format version, each section's framing and CRC. `name` (the file)
  // starts every error message. Sections whose tag is not in `known` are skipped when optional
  // and refused when flagged required. No section may be longer than `max_section_bytes`.
  static Result<SectionFile> parse(std::span<const uint8_t> bytes, const std::string& name,
                                   const std::vector<std::string>& known, size_t max_section_bytes);

 private:
  std::vector<Section> sections_;
};

// Ground truth of a simulated recording: where each node was made (for map plot and checks).
struct TruePose {
  double x = 0, y = 0, yaw_deg = 0;
};

struct MapData;

// What encodeMap() writes, borrowed from its owner (a navigator's graph is not copied to save).
struct MapView {
  DescriptorKind kind = DescriptorKind::Orb;
  uint32_t cameras = 0, features_per_node = 0, max_nodes = 0;
  const RigModel* rig = nullptr;
  std::span<const Node> nodes;
  uint64_t merges = 0;
  std::span<const TruePose> truth;
  std::string truth_world;
};

// Everything a saved map holds.
struct MapData {
  DescriptorKind kind = DescriptorKind::Orb;
  // The capacities the map was made with (TUNE section).
  uint32_t cameras = 0;
  uint32_t features_per_node = 0;  // per camera
  uint32_t max_nodes = 0;
  RigModel rig;
  std::vector<Node> nodes;
  uint64_t merges = 0;          // loop closures merged into this graph
  std::vector<TruePose> truth;  // empty, or one per node (simulation only)
  std::string truth_world;      // the simulated world's name, with truth
  MapView view() const {
    return {kind, cameras, features_per_node, max_nodes, &rig, nodes, merges, truth, truth_world};
  }
};

// Limits applied while decoding, from the tuning of the unit that loads the map.
struct MapLimits {
  DescriptorKind kind = DescriptorKind::Orb;
  size_t max_nodes = 0;
  size_t features_per_node = 0;     // per camera
  size_t max_cameras = 16;          // a navigator sets its board's camera count
  size_t max_edges_per_node = 256;  // walked paths and loop closures at one place
  size_t max_mark_bytes = 256;
  static MapLimits fromTuning(const Tuning& t);
};

// Section tags of the map.
constexpr const char* kTagTuning = "TUNE";
constexpr const char* kTagRig = "RIGM";
constexpr const char* kTagGraph = "GRPH";
constexpr const char* kTagTruth = "TRUE";

// Tags decodeMapBytes() accepts (a new section's tag goes here) and the longest section the
// limits allow.
std::vector<std::string> mapKnownTags();
size_t mapMaxSectionBytes(const MapLimits& limits);

// The map's sections on a SectionFile (callers may add more, e.g. a vocabulary, before encode()).
SectionFile encodeMap(const MapView& map);
// Checks every field: kind and capacities against `limits`, ids, edge targets, cameras, finite
// numbers. Errors name the file, the section and the offset.
Result<MapData> decodeMap(const SectionFile& file, const std::string& name,
                          const MapLimits& limits);
// Both steps, from bytes.
Result<MapData> decodeMapBytes(std::span<const uint8_t> bytes, const std::string& name,
                               const MapLimits& limits);

}  // namespace bodynav::core
