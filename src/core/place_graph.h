// The place graph: nodes are places (their kept features per camera and their own frame, the body
// orientation when they were made), edges are walked paths with departure bearings in the source
// node's frame (≈ 0° along the walk, ≈ 180° back). Capacities are fixed at init.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "features.h"
#include "rig_training.h"
#include "tuning.h"

namespace bodynav::core {

constexpr uint32_t kNoNode = std::numeric_limits<uint32_t>::max();

struct Edge {
  uint32_t to = kNoNode;
  double departure_bearing_deg = 0;  // in the source node's frame
  // yaw(to) − yaw(from): how the target node's frame is turned against the source's, measured
  // when the edge was walked (NaN when unknown).
  double frame_rotation_deg = std::numeric_limits<double>::quiet_NaN();
};

struct Node {
  uint32_t id = 0;
  FeatureSet features;
  std::vector<Edge> edges;
  double created_s = 0;
  std::string mark;  // a place the user marked here ("" = none)
  // A node merged into another by loop closure keeps its id but nothing else: its features,
  // edges and mark moved to `merged_into`.
  uint32_t merged_into = kNoNode;
  bool active() const { return merged_into == kNoNode; }
};

struct RecordStep {
  bool created = false;     // a new node was made this frame
  uint32_t node = kNoNode;  // the current (last) node
  Similarity sim;           // current vs last node
};

class PlaceGraph {
 public:
  PlaceGraph(const Tuning& t, DescriptorKind kind);
  // RECORD: one observation of the walk. Makes a node when Ψ(current, last node) > δ or the views
  // no longer match. Returns false in `created` when the graph is full.
  RecordStep observe(const FeatureSet& obs, double t_s, const RigModel& rig);
  void mark(const std::string& name);  // marks the last node
  // RECORD ends: makes a node of the last frame observed, when at least
  // graph.finish_min_frames were walked since the last node (and the graph is not full).
  // Returns the new node, or kNoNode.
  uint32_t finish(double t_s);

  size_t size() const { return nodes_.size(); }  // ids in use, merged nodes included
  size_t activeCount() const { return nodes_.size() - merged_; }
  size_t merges() const { return merged_; }
  bool full() const { return nodes_.size() >= max_nodes_; }
  const Node& node(uint32_t id) const { return nodes_[id]; }
  const std::vector<Node>& nodes() const { return nodes_; }
  // The node the recording is at: the newest, or the one it was merged into.
  uint32_t last() const { return nodes_.empty() ? kNoNode : resolve(last_); }
  // Follows merges to the node that holds an id now.
  uint32_t resolve(uint32_t id) const;

  // Loop closure: merges node `from` into `into`. gamma_deg = yaw(from) − yaw(into), measured
  // with the match matrix; every edge of `from` is re-expressed in `into`'s frame, and the
  // features of `from` that `into` lacks (per `matches`, a = from, b = into) are added within
  // the per-camera capacity, their bearings turned into `into`'s frame through the rig model.
  void merge(uint32_t from, uint32_t into, double gamma_deg, const std::vector<Match>& matches,
             const RigModel& rig);
  // An edge each way between two nodes the walk did not go between (a place seen again from a
  // step away): bearing_deg is the way from a to b in a's frame, frame_rot_deg = yaw(b) − yaw(a).
  void link(uint32_t a, uint32_t b, double bearing_deg, double frame_rot_deg);
  uint32_t findMark(const std::string& name) const;
  // Rebuilds the graph from saved nodes (ids 0..n-1, edges in range, merges into older nodes:
  // the map loader checks); a recording continues from the last node.
  void restore(std::vector<Node> nodes);
  // Shortest path in hops (BFS); empty if unreachable.
  std::vector<uint32_t> path(uint32_t from, uint32_t to) const;
  // ... into `out` (cleared). The search's own buffers are kept per thread, so once they and
  // `out` have grown to the graph's size a search allocates nothing (the per-frame path).
  void path(uint32_t from, uint32_t to, std::vector<uint32_t>& out) const;
  const Edge* edge(uint32_t from, uint32_t to) const;
  // yaw(b) − yaw(a), composed from the frame rotations along the shortest path; NaN when there
  // is no path, the path is longer than max_hops, or an edge on it has no measured rotation.
  double pathRotation(uint32_t a, uint32_t b, size_t max_hops = SIZE_MAX) const;
  // Every node within `limit` hops of `a` (a itself at 0), with its hop count, by one bounded
  // BFS into `out` (cleared; no allocation once it has grown to the neighbourhood's size).
  void neighbours(uint32_t a, int limit, std::vector<std::pair<uint32_t, int>>& out) const;
  // The most of node a's features that one of its neighbours' views matches (matchedShare with
  // `ratio`; 0 with no neighbour): what a view a step off a shares of a.
  double neighbourShare(uint32_t a, float ratio, std::vector<Match>& scratch) const;

 private:
  uint32_t addNode(const FeatureSet& obs, double t_s);
  const Tuning& t_;
  DescriptorKind kind_;
  size_t max_nodes_;
  std::vector<Node> nodes_;
  uint32_t last_ = kNoNode;
  size_t merged_ = 0;
  std::vector<Match> scratch_;
  // Rotations (relative to the last node) of the frames walked since it was made: their mean is
  // the departure bearing of the edge to the next node.
  double dep_sx_ = 0, dep_sy_ = 0;
  // graph.departure_travel: the same sums over the directions stepped in (relative to the last
  // node's frame) and how many; and the last frame's step (updateTrack).
  double trav_sx_ = 0, trav_sy_ = 0;
  int trav_n_ = 0;
  bool step_valid_ = false;
  double step_deg_ = 0;
  double last_gamma_deg_ = 0;
  bool last_gamma_valid_ = false;
  // With graph.arrival_lead: the same rotations of the last frames before the next node, with
  // their times (a ring of fixed size; past kArrivalFrames the oldest fall out): their mean is
  // the heading the walk came in on, and the reverse of it the way back.
  static constexpr size_t kArrivalFrames = 128;
  struct Heading {
    double t_s, gamma_deg;
  };
  std::vector<Heading> arrival_;  // ring, kArrivalFrames long once full
  size_t arrival_next_ = 0;       // the slot the next frame goes in
  void clearArrival() { arrival_.clear(), arrival_next_ = 0; }
  double arrivalHeading(double t_s, double fallback_deg) const;
  // The rotation of the current frame against the last node, tracked frame to frame (many
  // matches, little parallax) and corrected by the node's own confident measurements: the
  // frame that makes a new node has, by definition, little overlap left with the last one, so
  // its own measurement is the least reliable of the walk (home: 30-150° off at corners).
  FeatureSet prev_obs_;
  std::vector<Match> track_matches_;
  double track_deg_ = 0;
  bool track_valid_ = false;
  bool updateTrack(const FeatureSet& obs, double t_s, const Rotation& rot, const RigModel& rig);
  double prev_t_s_ = 0;  // the time of prev_obs_
  // Adds a node made from `obs`, linked both ways to the last one (frame rotation `frame_rot`,
  // tracked when `known`).
  uint32_t addLinkedNode(const FeatureSet& obs, double t_s, bool known, double frame_rot);
  size_t frames_since_node_ = 0;  // frames observed (and tracked) since the last node
  double last_made_s_ = 0;        // when the last node was made (graph.max_node_interval_s)
  int ref_matches_ = -1;          // matches of the first frame after the last node was made
};

}  // namespace bodynav::core
