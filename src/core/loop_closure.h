// Loop closure while recording (design notes, "Loop closure"): each new node is indexed in the
// incremental bag of words and queried against the older map; Smith–Waterman local alignment of
// the newest nodes' look-alike scores against the map's node sequence (forwards and backwards, so
// a corridor walked the other way closes too) finds aligned runs; a run of at least min_length
// nodes whose pairs each pass a feature check (matches and an agreeing rotation through the match
// matrix) is merged pair by pair. A single look-alike node never closes a loop. After a closure
// the alignment is followed: each next new node is checked against the map nodes around the last
// merge and merged at once when it passes, until the walk leaves the known part.
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "place_graph.h"
#include "vocabulary.h"

namespace bodynav::core {

struct MergeEvent {
  uint32_t from = kNoNode, into = kNoNode;
  double gamma_deg = 0;  // yaw(from) − yaw(into)
  int matches = 0;
  double sector_share = 0;  // share of the matches in the fullest 60° sector of bearings
};

class LoopCloser {
 public:
  LoopCloser(const Tuning& t, DescriptorKind kind);
  // Call after graph.observe() made node `id` (and before the next observation). Returns the
  // merges it made.
  const std::vector<MergeEvent>& onNewNode(PlaceGraph& g, uint32_t id, double t_s,
                                           const RigModel& rig);
  // Indexes a node without looking for loops (e.g. the first of a recording, or a loaded map).
  void index(const PlaceGraph& g, uint32_t id);
  const Vocabulary& vocabulary() const { return vocab_; }
  size_t closures() const { return closures_; }  // alignments that merged

  // Smith–Waterman over a score matrix (rows: newest nodes in order, columns: map nodes in
  // order), linear gap penalty. Returns the aligned (row, column) pairs of the best local
  // alignment, first to last, and its score. Exposed for tests.
  static std::vector<std::pair<size_t, size_t>> align(const std::vector<float>& reward, size_t rows,
                                                      size_t cols, float gap, float& score);

 private:
  // Feature check of a candidate pair; fills the match count, the rotation and the share of the
  // matches in the fullest sector (sectorShare).
  bool verify(const PlaceGraph& g, uint32_t a, uint32_t b, const RigModel& rig, double& gamma,
              int& matches, double& sector_share);
  bool tryFollow(PlaceGraph& g, uint32_t id, const RigModel& rig);
  bool tryAlign(PlaceGraph& g, double t_s, const RigModel& rig);

  const Tuning& t_;
  Vocabulary vocab_;
  struct Recent {
    uint32_t id;
    std::vector<Vocabulary::Hit> hits;
  };
  std::deque<Recent> recent_;
  std::vector<MergeEvent> events_;
  static double sectorShare(const RigModel& rig, const FeatureSet& fs,
                            const std::vector<Match>& matches);
  std::vector<Match> scratch_, best_pair_matches_;
  uint32_t follow_ = kNoNode;  // map node of the last merge, while following
  int follow_misses_ = 0;
  size_t closures_ = 0;
};

}  // namespace bodynav::core
