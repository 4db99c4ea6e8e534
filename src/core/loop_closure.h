// Loop closure while recording (design notes, "Loop closure"): each new node is indexed in the
// incremental bag of words and queried against the older map; Smith–Waterman local alignment of
// the newest nodes' look-alike scores against the map's node sequence (forwards and backwards, so
// a corridor walked the other way closes too) finds aligned runs; a run of at least min_length
// nodes whose pairs each pass a feature check (matches and an agreeing rotation through the match
// matrix) is merged pair by pair. A single look-alike node never closes a loop. After a closure
// the alignment is followed: each next new node is checked against the map nodes around the last
// merge and merged at once when it passes, until the walk leaves the known part. A walk that
// turns back within a short time (a detour into a room, out by the same door) is closed by one
// pair: too recent for the alignment, but the walk's own tracked rotation predicts the pair's.
#pragma once

#include <cstdint>
#include <deque>
#include <limits>
#include <vector>

#include "place_graph.h"
#include "vocabulary.h"

namespace bodynav::core {

struct MergeEvent {
  uint32_t from = kNoNode, into = kNoNode;
  double gamma_deg = 0;  // yaw(from) − yaw(into)
  int matches = 0;
  double sector_share = 0;  // share of the matches in the fullest 60° sector of bearings
  double half_share = 0;    // ... and in the fullest half of the view (180°)
  // γ predicted from the walk since the last merge and the map's edges (NaN: not known, or an
  // opening alignment).
  double expected_deg = std::numeric_limits<double>::quiet_NaN();
  bool opening = false;  // merged by an opening alignment (else following a loop, or a retrace)
  // A follow pair held for the next node: the matches of `from` with the map node the next node
  // merged into (-1: not held).
  int held_next_matches = -1;
  double parallax_deg = -1;  // a retrace pair: its views' median parallax (-1: not measured)
  bool linked = false;       // ... linked (closure.retrace_link_far), not merged
  bool crossed = false;      // linked where the walk crossed its way (closure.cross_link_*)
};

// Why the last new node did not follow the last merge (or confirm the pending opening): the
// candidate with the most matches and what refused it. For the trace.
struct FollowMiss {
  uint32_t node = kNoNode;       // the new node (kNoNode: it followed, or was not tried)
  uint32_t candidate = kNoNode;  // kNoNode: no map node near enough to try
  int matches = 0;
  double gamma_deg = std::numeric_limits<double>::quiet_NaN();
  double expected_deg = std::numeric_limits<double>::quiet_NaN();
  double sector_share = 0;
  const char* why = "";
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
  // Opening alignments dropped because the walk did not follow them (closure.confirm_nodes).
  size_t unconfirmed() const { return unconfirmed_; }
  // Follow merges held for the next node (a weak or one-sided view) and dropped because it did
  // not follow them.
  size_t followsUnconfirmed() const { return follows_unconfirmed_; }
  // The follow pair held for the next node, if one is: true and its nodes.
  bool heldFollow(uint32_t& from, uint32_t& into) const {
    if (pending_.size() != 1 || pending_opening_) return false;
    from = pending_[0].a, into = pending_[0].b;
    return true;
  }
  const FollowMiss& lastMiss() const { return miss_; }

  // Smith–Waterman over a score matrix (rows: newest nodes in order, columns: map nodes in
  // order), linear gap penalty. Returns the aligned (row, column) pairs of the best local
  // alignment, first to last, and its score. Exposed for tests.
  static std::vector<std::pair<size_t, size_t>> align(const std::vector<float>& reward, size_t rows,
                                                      size_t cols, float gap, float& score);

 private:
  struct Check {
    double gamma = 0;       // yaw(a) − yaw(b)
    double confidence = 0;  // the rotation's (its vote's peak share)
    int matches = 0;
    double sector_share = 1, half_share = 1;  // spread()
    double parallax_deg = -1;                 // tryRetrace: the views' median parallax
  };
  // Feature check of a candidate pair: enough matches agreeing on a rotation. Leaves the
  // matches in scratch_.
  bool verify(const PlaceGraph& g, uint32_t a, uint32_t b, const RigModel& rig, Check& out);
  // The departure bearing (in `from`'s frame) of `from`'s edge on the shortest way to `to`,
  // within 3 hops; NaN when `to` is further.
  static double firstBearing(const PlaceGraph& g, uint32_t from, uint32_t to);
  // Follows the last merge (or confirms the pending opening and merges it) with node `id`.
  bool tryFollow(PlaceGraph& g, uint32_t id, const RigModel& rig);
  bool tryAlign(PlaceGraph& g, double t_s, const RigModel& rig);
  bool tryRetrace(PlaceGraph& g, uint32_t id, double t_s, const RigModel& rig);
  bool tryCross(PlaceGraph& g, uint32_t id, double t_s, const RigModel& rig);
  // tryRetrace's and tryCross's candidates: active, made between retrace_min_s and exclude_s
  // before t_s, and not within 2 hops of `id` (near_, filled by the caller).
  bool recentOtherPlace(const Node& n, uint32_t id, double t_s) const;
  // The most matches `id` has with any of its neighbours (0: none).
  size_t mostNeighbourMatches(const PlaceGraph& g, uint32_t id);
  // Merges `from` into `into` in the graph and the vocabulary, and records the event.
  void mergePair(PlaceGraph& g, uint32_t from, uint32_t into, const Check& c, double expected_deg,
                 const std::vector<Match>& matches, const RigModel& rig);

  const Tuning& t_;
  Vocabulary vocab_;
  struct Recent {
    uint32_t id;
    std::vector<Vocabulary::Hit> hits;
  };
  std::deque<Recent> recent_;
  std::vector<MergeEvent> events_;
  // The largest shares of the matches (by bearing of their feature in `fs`) that fall in one
  // 60° sector and in one half of the view.
  static void spread(const RigModel& rig, const FeatureSet& fs, const std::vector<Match>& matches,
                     double& sector, double& half);
  std::vector<Match> scratch_, best_pair_matches_, neighbour_matches_;
  std::vector<std::pair<uint32_t, int>> near_;  // BFS scratch
  uint32_t follow_ = kNoNode;                   // map node of the last merge, while following
  // ... and whether that follow began at a retrace (closure.retrace_follow): its candidates are
  // the map nodes at least retrace_min_s old, not exclude_s.
  bool follow_retrace_ = false;
  int follow_misses_ = 0;
  size_t closures_ = 0, unconfirmed_ = 0, follows_unconfirmed_ = 0;
  FollowMiss miss_;
  // An opening alignment waiting for the walk to follow it (closure.confirm_nodes): its pairs,
  // first to last, and how many new nodes have not confirmed it. Or (pending_opening_ false) one
  // follow pair on a weak or one-sided view, waiting for the next node.
  struct Pending {
    uint32_t a, b;  // new node, map node
    Check c;
    double expected_deg = std::numeric_limits<double>::quiet_NaN();
  };
  std::vector<Pending> pending_;
  bool pending_opening_ = true;
  size_t pending_misses_ = 0;
  void commitPending(PlaceGraph& g, const RigModel& rig);
};

}  // namespace bodynav::core
