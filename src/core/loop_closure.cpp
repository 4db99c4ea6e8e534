#include "loop_closure.h"

#include "guidance.h"

#include <algorithm>
#include <cmath>

namespace bodynav::core {

namespace {

VocabularyOptions vocabOptions(const Tuning& t) {
  VocabularyOptions o;
  o.max_words = t.closure.max_words;
  o.max_nodes = t.graph.max_nodes;
  o.radius_orb = static_cast<float>(t.closure.word_radius_orb);
  o.radius_sift = static_cast<float>(t.closure.word_radius_sift);
  return o;
}

// Bounded BFS over the graph from `root`, up to `max_hops`: calls visit(node, hops, first_deg)
// for each node reached (root first, at 0 hops), first_deg the departure bearing of root's edge
// it was first reached by (NaN for the root), until visit returns true. `skip` is neither
// visited nor walked through.
template <class Visit>
void walkOut(const PlaceGraph& g, uint32_t root, int max_hops, uint32_t skip, Visit&& visit) {
  struct Reached {
    uint32_t node;
    int hops;
    double first_deg;
  };
  std::vector<Reached> frontier{{root, 0, std::numeric_limits<double>::quiet_NaN()}};
  std::vector<uint32_t> seen{root, skip};
  for (size_t k = 0; k < frontier.size(); ++k) {
    const Reached r = frontier[k];
    if (visit(r.node, r.hops, r.first_deg)) return;
    if (r.hops >= max_hops) continue;
    for (const Edge& e : g.node(r.node).edges)
      if (std::find(seen.begin(), seen.end(), e.to) == seen.end()) {
        seen.push_back(e.to);
        frontier.push_back({e.to, r.hops + 1, r.hops == 0 ? e.departure_bearing_deg : r.first_deg});
      }
  }
}

}  // namespace

LoopCloser::LoopCloser(const Tuning& t, DescriptorKind kind)
    : t_(t), vocab_(kind, vocabOptions(t)) {
  scratch_.reserve(t.features.per_camera * 16);
  best_pair_matches_.reserve(t.features.per_camera * 16);
  neighbour_matches_.reserve(t.features.per_camera * 16);
}

void LoopCloser::index(const PlaceGraph& g, uint32_t id) {
  if (id < g.size() && g.node(id).active()) vocab_.addNode(id, g.node(id).features);
}

std::vector<std::pair<size_t, size_t>> LoopCloser::align(const std::vector<float>& reward,
                                                         size_t rows, size_t cols, float gap,
                                                         float& score) {
  std::vector<std::pair<size_t, size_t>> out;
  score = 0;
  if (rows == 0 || cols == 0) return out;
  const size_t w = cols + 1;
  std::vector<float> h((rows + 1) * w, 0.0f);
  std::vector<uint8_t> from((rows + 1) * w, 0);  // 0 stop, 1 diagonal, 2 up, 3 left
  size_t bi = 0, bj = 0;
  for (size_t i = 1; i <= rows; ++i)
    for (size_t j = 1; j <= cols; ++j) {
      const float d = h[(i - 1) * w + j - 1] + reward[(i - 1) * cols + j - 1];
      const float u = h[(i - 1) * w + j] - gap;
      const float l = h[i * w + j - 1] - gap;
      float best = 0;
      uint8_t f = 0;
      if (d > best) best = d, f = 1;
      if (u > best) best = u, f = 2;
      if (l > best) best = l, f = 3;
      h[i * w + j] = best;
      from[i * w + j] = f;
      if (best > score) score = best, bi = i, bj = j;
    }
  for (size_t i = bi, j = bj; i > 0 && j > 0 && from[i * w + j] != 0;) {
    const uint8_t f = from[i * w + j];
    if (f == 1) {
      out.push_back({i - 1, j - 1});
      --i, --j;
    } else if (f == 2) {
      --i;
    } else {
      --j;
    }
  }
  std::reverse(out.begin(), out.end());
  return out;
}

// The largest shares of the matches that fall in one 60° sector of bearings (two adjacent 30°
// bins) and in one half of the view (six bins): near 1 when everything matched is one object (a
// notice board or a mural that the building has several of), lower when the matches lie all
// round the view, as they do at the same place.
void LoopCloser::spread(const RigModel& rig, const FeatureSet& fs,
                        const std::vector<Match>& matches, double& sector, double& half) {
  int bins[12] = {0};
  int n = 0;
  for (const auto& m : matches) {
    const Feature& f = fs.feature(m.a);
    if (f.camera >= rig.cameras.size()) continue;
    const double b = wrapDeg(rig.cameras[f.camera].bearingDeg(f.x)) + 180.0;
    ++bins[std::clamp(static_cast<int>(b / 30.0), 0, 11)];
    ++n;
  }
  int best2 = 0, best6 = 0;
  for (int i = 0; i < 12; ++i) {
    int s6 = 0;
    for (int k = 0; k < 6; ++k) s6 += bins[(i + k) % 12];
    best2 = std::max(best2, bins[i] + bins[(i + 1) % 12]);
    best6 = std::max(best6, s6);
  }
  sector = n ? static_cast<double>(best2) / n : 1.0;
  half = n ? static_cast<double>(best6) / n : 1.0;
}

bool LoopCloser::verify(const PlaceGraph& g, uint32_t a, uint32_t b, const RigModel& rig,
                        Check& out) {
  const Node& na = g.node(a);
  const Node& nb = g.node(b);
  if (!na.active() || !nb.active() || a == b) return false;
  matchFeatures(na.features, nb.features, static_cast<float>(t_.features.ratio), scratch_);
  out.matches = static_cast<int>(scratch_.size());
  if (scratch_.size() < t_.closure.verify_min_matches) return false;
  const Rotation rot = relativeRotation(rig, na.features, nb.features, scratch_);
  if (!rot.valid || rot.confidence < t_.closure.verify_min_confidence) return false;
  out.gamma = rot.gamma_deg;
  out.confidence = rot.confidence;
  spread(rig, na.features, scratch_, out.sector_share, out.half_share);
  return true;
}

void LoopCloser::mergePair(PlaceGraph& g, uint32_t from, uint32_t into, const Check& c,
                           double expected_deg, const std::vector<Match>& matches,
                           const RigModel& rig) {
  g.merge(from, into, c.gamma, matches, rig);
  vocab_.mergeNodes(from, into);
  events_.push_back({from, into, c.gamma, c.matches, c.sector_share, c.half_share, expected_deg});
  events_.back().parallax_deg = c.parallax_deg;
}

double LoopCloser::firstBearing(const PlaceGraph& g, uint32_t from, uint32_t to) {
  double bearing = std::numeric_limits<double>::quiet_NaN();
  walkOut(g, from, 3, kNoNode, [&](uint32_t v, int, double first) {
    if (v != to) return false;
    bearing = first;
    return true;
  });
  return bearing;
}

bool LoopCloser::tryFollow(PlaceGraph& g, uint32_t id, const RigModel& rig) {
  // The map nodes within 3 hops of the last merge, or of the pending opening's last pair. That
  // pair is not merged yet, so the rotation the walk predicts runs through it:
  // yaw(id) − yaw(v) = [yaw(id) − yaw(a)] + γ(a, b) + [yaw(b) − yaw(v)].
  const bool confirming = !pending_.empty();
  const bool confirming_opening = confirming && pending_opening_;
  // closure.confirm_nodes 0: nothing waits (an opening or a follow on a weak view merges at
  // once, and a one-sided view is refused).
  const bool hold = t_.closure.confirm_nodes > 0;
  const size_t strong = t_.closure.follow_resume_matches;
  const uint32_t root = confirming ? pending_.back().b : follow_;
  const double to_pair = confirming ? g.pathRotation(pending_.back().a, id) : 0.0;
  const double t_new = g.node(id).created_s;
  // The way the walk went on from the root, in the root's frame: the departure bearing of the
  // first edge on its way to the new node (from the pending pair's new node, turned by its γ,
  // while that pair waits).
  const double walk_on =
      confirming ? wrapDeg(firstBearing(g, pending_.back().a, id) + pending_.back().c.gamma)
                 : firstBearing(g, root, id);
  uint32_t best = kNoNode;
  Check best_check;
  double best_expected = std::numeric_limits<double>::quiet_NaN();
  // Each map node within 3 hops of the root (not through the new node), with the departure
  // bearing of the root's edge it is reached by.
  // (After a retrace the old walk is seconds old: closure.retrace_follow.)
  const double min_age =
      follow_retrace_ && !confirming_opening ? t_.closure.retrace_min_s : t_.closure.exclude_s;
  walkOut(g, root, 3, id, [&](uint32_t v, int, double first) {
    if (g.node(v).created_s < t_new - min_age) {
      Check c;
      // Once a node has not merged, a weak view is not enough: the walk may have left the
      // revisit (at a junction it turns off, and a view a few metres along the old walk still
      // passes the feature check). Campus tuning seeds 100-103: all 3 false follow merges
      // (3.4-4.6 m apart, 40-49 matches) came after a miss. Confirming an opening asks the same
      // strong view, seen all round.
      // A view seen from one side (one sector holds most matches) is one object, e.g. the
      // corner's poster at a junction the walk turns off; it counts only when strong, and then
      // (like any weak view) it is held for the next node to follow (below).
      const bool checked = verify(g, id, v, rig, c);
      const char* why = nullptr;  // why v is not the best so far (for the trace)
      double expected = std::numeric_limits<double>::quiet_NaN();
      if (!checked)
        why = "feature check";
      else if (c.matches <= best_check.matches)
        why = nullptr;  // a better candidate was found: nothing to report
      else if (!std::isnan(first) && !std::isnan(walk_on) &&
               std::fabs(wrapDeg(first - walk_on)) > 90.0)
        // The map goes back where the walk went on: a view of what lies ahead, seen from a map
        // node behind (campus seeds 3, 5, 107, 108: 3.4-7.2 m back along the walk, 65-97
        // matches, most of them one-sided, after a merge at the wrong rotation).
        why = "behind the walk";
      else if ((follow_misses_ > 0 || confirming_opening) &&
               static_cast<size_t>(c.matches) < strong)
        why = "weak view after a miss";
      else if (c.sector_share > t_.closure.max_sector_share &&
               (!hold || confirming_opening || static_cast<size_t>(c.matches) < strong))
        why = "one sector";
      else {
        // The rotation the walk predicts: yaw(id) − yaw(v) along the edges from the new node
        // through the last merge into the map. A pair that disagrees is a look-alike the walk
        // has left the revisit for (campus: the next corridor's posters, 90-170° off).
        expected = confirming ? wrapDeg(to_pair + pending_.back().c.gamma - g.pathRotation(root, v))
                              : -g.pathRotation(id, v);
        if (std::isnan(expected) ||
            std::fabs(wrapDeg(c.gamma - expected)) <= t_.closure.max_rotation_error_deg) {
          best = v, best_check = c, best_expected = expected;
          best_pair_matches_ = scratch_;  // the merge below needs exactly these
        } else {
          why = "rotation";
        }
      }
      if (why && c.matches > miss_.matches)
        miss_ = {id,        v,
                 c.matches, checked ? c.gamma : std::numeric_limits<double>::quiet_NaN(),
                 expected,  c.sector_share,
                 why};
    }
    return false;
  });
  if (best == kNoNode) {
    if (miss_.node == kNoNode) miss_.node = id;  // no candidate at all
    return false;
  }
  miss_ = FollowMiss{};
  const bool sure = static_cast<size_t>(best_check.matches) >= strong &&
                    best_check.sector_share <= t_.closure.max_sector_share;
  if (confirming && !pending_opening_ && hold && !sure) {
    // A held pair is confirmed only by a sure one: the next node's pair is itself weak or one
    // sided, so the held one is dropped and the new one waits in its place. Where the first walk
    // left a gap, two weak views in a row merge a few metres off (campus seed 6: 3.3 m, 59
    // matches, confirmed by a held pair of 59; seed 9 on the rule before: 3.8 m, 45 matches).
    pending_.clear();
    ++follows_unconfirmed_;
  }
  if (!pending_.empty()) {
    const bool opening = pending_opening_;
    const Pending held = pending_.back();
    int held_next = -1;  // the held node's matches with this node's map node
    if (!opening) {
      matchFeatures(g.node(held.a).features, g.node(best).features,
                    static_cast<float>(t_.features.ratio), neighbour_matches_);
      held_next = static_cast<int>(neighbour_matches_.size());
    }
    if (!opening && held_next > held.c.matches) {
      // The held node looks more like this node's map node than like its own: its pair was the
      // best of a poor choice (campus tuning seed 107: merged 3.4 m back along the walk, 79
      // matches, and 139 with the next node's map node 0.7 m from it). Dropped.
      pending_.clear();
      ++follows_unconfirmed_;
    } else {
      commitPending(g, rig);
      if (!opening) {
        follow_ = held.b, follow_misses_ = 0;
        if (!events_.empty()) events_.back().held_next_matches = held_next;
      }
      // Those merges added features to map nodes: the pair's matches are found again.
      best = g.resolve(best);
      if (!g.node(id).active() || !g.node(best).active() || best == id) return true;
      matchFeatures(g.node(id).features, g.node(best).features,
                    static_cast<float>(t_.features.ratio), best_pair_matches_);
    }
  }
  // A weak or one-sided view is held until the next node follows it: where the walk turns off
  // the revisit at a corner, a view 3-5 m along the old walk still shares 46-77 matches with the
  // turning node's, but the node after it shares under 40 with anything near (campus tuning
  // seeds 101, 104-105: all 3 false follow merges; 21 of 54 true weak ones had no follower).
  if (hold && !sure) {
    pending_.assign(1, Pending{id, best, best_check, best_expected});
    pending_opening_ = false;
    pending_misses_ = 0;
    return true;
  }
  mergePair(g, id, best, best_check, best_expected, best_pair_matches_, rig);
  follow_ = best;
  follow_misses_ = 0;
  return true;
}

bool LoopCloser::tryAlign(PlaceGraph& g, double t_s, const RigModel& rig) {
  if (recent_.size() < t_.closure.min_length) return false;
  // Columns: the map's nodes old enough to be revisits, in the order they were made.
  std::vector<uint32_t> cols;
  std::vector<int> col_of(g.size(), -1);
  for (const Node& n : g.nodes())
    if (n.active() && n.created_s < t_s - t_.closure.exclude_s) {
      col_of[n.id] = static_cast<int>(cols.size());
      cols.push_back(n.id);
    }
  if (cols.size() < t_.closure.min_length) return false;
  const size_t rows = recent_.size(), nc = cols.size();
  float best_score = 0;
  std::vector<std::pair<uint32_t, uint32_t>> best_pairs;
  for (int dir = 0; dir < 2; ++dir) {  // the map walked the same way, then the other way
    std::vector<float> reward(rows * nc, -1.0f);
    for (size_t r = 0; r < rows; ++r)
      for (const auto& h : recent_[r].hits) {
        if (h.node >= col_of.size() || col_of[h.node] < 0) continue;
        const size_t c = static_cast<size_t>(col_of[h.node]);
        reward[r * nc + (dir == 0 ? c : nc - 1 - c)] = 1.0f;
      }
    float score = 0;
    const auto pairs = align(reward, rows, nc, 0.6f, score);
    if (score <= best_score) continue;
    best_score = score;
    best_pairs.clear();
    for (const auto& [r, c] : pairs)
      if (reward[r * nc + c] > 0)
        best_pairs.push_back({recent_[r].id, cols[dir == 0 ? c : nc - 1 - c]});
  }
  if (best_score < t_.closure.min_score || best_pairs.size() < t_.closure.min_length) return false;
  // Every pair must pass the feature check (enough of them, or the run is not a loop).
  struct Verified {
    uint32_t a, b;
    Check c;
  };
  std::vector<Verified> ok;
  for (const auto& [a, b] : best_pairs) {
    Check c;
    if (verify(g, a, b, rig, c)) ok.push_back({a, b, c});
  }
  if (ok.size() < t_.closure.min_length) return false;
  // The pairs must agree on how the two walks' frames are turned: γ_i − γ_r equals the rotation
  // walked from a_r to a_i minus the map's from b_r to b_i. The largest agreeing subset is kept
  // (a look-alike pair whose rotation the walk contradicts is not merged).
  std::vector<size_t> agree, best_agree;
  for (size_t r = 0; r < ok.size() && best_agree.size() < ok.size(); ++r) {
    agree.clear();
    for (size_t i = 0; i < ok.size(); ++i) {
      const double walked = i == r ? 0.0 : g.pathRotation(ok[r].a, ok[i].a);
      const double mapped = i == r ? 0.0 : g.pathRotation(ok[r].b, ok[i].b);
      // (Where either walk's rotation is unknown the pair cannot contradict: it is kept.)
      if (std::isnan(walked) || std::isnan(mapped) ||
          std::fabs(wrapDeg(ok[i].c.gamma - ok[r].c.gamma - walked + mapped)) <=
              t_.closure.max_rotation_error_deg)
        agree.push_back(i);
    }
    if (agree.size() > best_agree.size()) best_agree = agree;
  }
  if (best_agree.size() < t_.closure.min_length) return false;
  std::vector<Verified> kept;
  for (size_t i : best_agree) kept.push_back(ok[i]);
  ok.swap(kept);
  // A loop is opened only on pairs that match all round the view: in most of them neither one
  // sector nor one half of the view may hold nearly all the matches (then it is one repeated
  // object — a notice board, a mural on one wall — not the same place, where both walls match).
  const size_t spread_ok =
      static_cast<size_t>(std::count_if(ok.begin(), ok.end(), [&](const Verified& v) {
        return v.c.sector_share <= t_.closure.max_sector_share &&
               v.c.half_share <= t_.closure.max_half_share;
      }));
  if (2 * spread_ok < ok.size()) return false;
  pending_.clear();
  for (const auto& v : ok) pending_.push_back({v.a, v.b, v.c});
  pending_opening_ = true;
  pending_misses_ = 0;
  follow_ = kNoNode;
  follow_retrace_ = false;  // (an opening's follow asks exclude_s again)
  recent_.clear();
  if (t_.closure.confirm_nodes == 0) {
    follow_ = pending_.back().b;
    follow_misses_ = 0;
    commitPending(g, rig);
  }
  return true;
}

void LoopCloser::commitPending(PlaceGraph& g, const RigModel& rig) {
  for (const Pending& p : pending_) {
    if (!g.node(p.a).active() || !g.node(p.b).active()) continue;
    matchFeatures(g.node(p.a).features, g.node(p.b).features, static_cast<float>(t_.features.ratio),
                  scratch_);
    mergePair(g, p.a, p.b, p.c, p.expected_deg, scratch_, rig);
    events_.back().opening = pending_opening_;
  }
  if (pending_opening_) ++closures_;
  pending_.clear();
  pending_misses_ = 0;
}

bool LoopCloser::recentOtherPlace(const Node& n, uint32_t id, double t_s) const {
  if (!n.active() || n.id == id || n.created_s > t_s - t_.closure.retrace_min_s ||
      n.created_s < t_s - t_.closure.exclude_s)
    return false;
  return std::none_of(near_.begin(), near_.end(), [&](const auto& p) { return p.first == n.id; });
}

size_t LoopCloser::mostNeighbourMatches(const PlaceGraph& g, uint32_t id) {
  size_t most = 0;
  for (const Edge& e : g.node(id).edges) {
    if (!g.node(e.to).active()) continue;
    matchFeatures(g.node(id).features, g.node(e.to).features, static_cast<float>(t_.features.ratio),
                  neighbour_matches_);
    most = std::max(most, neighbour_matches_.size());
  }
  return most;
}

// A place the walk left a few seconds ago and came back to facing the other way: the nodes made
// between retrace_min_s and exclude_s ago and at least three hops back along the walk are checked
// one by one. One pair suffices because it must pass everything at once: the feature check, a
// view matched all round, more matches than with the node just left, views turned round (over
// 150°: walking back the way it came) and a walk whose tracked rotation turned back as well. Loop
// closure proper waits exclude_s, and a detour of a few seconds (home: into a room and out by
// the same door, 8 s) would otherwise stay in the map, and homing would walk it. A 90° corner is
// not enough: in an open hall, views 5 m apart round a corner match at the walk's rotation.
bool LoopCloser::tryRetrace(PlaceGraph& g, uint32_t id, double t_s, const RigModel& rig) {
  if (t_.closure.retrace_min_s <= 0 || !g.node(id).active()) return false;
  g.neighbours(id, 2, near_);
  // The old node must look at least as much like the view now as the node the walk just left
  // (about one node spacing away) does, and clearly more than a bare feature check: in an open
  // hall, views 5-14 m apart share 40-55 matches of distant walls at the walk's own rotation.
  // Measured only once a candidate has passed the other checks (most new nodes have none).
  size_t need = 0;
  uint32_t best = kNoNode;
  Check best_check;
  double best_walked = 0;
  uint32_t far = kNoNode;  // the best pair a step apart (closure.retrace_link_far)
  Check far_check;
  double far_bearing = 0, far_walked = 0;
  for (const Node& n : g.nodes()) {
    if (!recentOtherPlace(n, id, t_s)) continue;
    Check c;
    if (!verify(g, id, n.id, rig, c) || c.sector_share > t_.closure.max_sector_share ||
        c.half_share > t_.closure.max_half_share || std::fabs(c.gamma) < 150.0 ||
        c.matches <= best_check.matches)
      continue;
    if (need == 0)
      need =
          std::max<size_t>({t_.closure.verify_min_matches * 3 / 2, 1, mostNeighbourMatches(g, id)});
    if (static_cast<size_t>(c.matches) < need) continue;
    // The walk must have turned back too; its tracked rotation, integrated round a small room,
    // may drift by 30-40° (home), so it is asked only for a turn of over 90°.
    const double walked = g.pathRotation(n.id, id);  // yaw(id) − yaw(n)
    if (std::isnan(walked) || std::fabs(walked) < 90.0) continue;
    // How far apart the two spots are, by the parallax of the landmarks between the two views
    // (~0 on the same spot; closure.retrace_max_parallax_deg).
    const Homing h = homingDirection(rig, g.node(id).features, n.features, scratch_);
    c.parallax_deg = comparedView(h) ? h.parallax_deg : -1;
    if (t_.closure.retrace_max_parallax_deg > 0 &&
        (c.parallax_deg < 0 || c.parallax_deg > t_.closure.retrace_max_parallax_deg)) {
      // A step apart (closure.retrace_link_far): the way from the new node to the old one's
      // spot is the reactive heading, in the new node's frame.
      if (t_.closure.retrace_link_far && h.valid &&
          h.consistency >= t_.guide.homing_min_consistency && c.matches > far_check.matches)
        far = n.id, far_check = c, far_bearing = h.direction_deg, far_walked = walked;
      continue;
    }
    best = n.id, best_check = c, best_walked = walked;
    best_pair_matches_ = scratch_;
  }
  if (best == kNoNode && far != kNoNode) {
    // Linked, not merged: the walk goes on from the new node, and the plan may step across to
    // the old one (far_check.gamma = yaw(id) − yaw(far)).
    g.link(id, far, far_bearing, -far_check.gamma);
    events_.push_back({id, far, far_check.gamma, far_check.matches, far_check.sector_share,
                       far_check.half_share, far_walked});
    events_.back().parallax_deg = far_check.parallax_deg;
    events_.back().linked = true;
    recent_.clear();
    return true;
  }
  if (best == kNoNode) return false;
  mergePair(g, id, best, best_check, best_walked, best_pair_matches_, rig);
  recent_.clear();
  if (t_.closure.retrace_follow) {
    // The walk goes on back along the old one: followed from this pair (tryFollow).
    follow_ = best;
    follow_misses_ = 0;
    follow_retrace_ = true;
  }
  return true;
}

// A place the walk was at a few seconds ago and crosses now, at any angle (closure.cross_link_*):
// the walk back along a hall past the way out, a room's door passed again on the way to the
// next. Linked, not merged: the two views are a step or so apart and each keeps its own way on;
// the link only lets the plan (and the filter's transitions) step across. One pair must pass
// everything at once: the feature check (a sure rotation), a view matched all round and more
// than with the node before, a walk that turned between and whose rotation agrees, and the
// parallax of a spot within a step. Open loop on recordings (home maps 100-109 and 210-229;
// office-loop, atrium and mezzanine maps of seeds 1-3 and 200-211), the pairs this passes were
// 0.2-2.1 m apart (26 pairs, 14 of 30 home maps), and none of the 11 pairs 4.8-30 m apart in the
// atrium and mezzanine that passed the parallax: along a hall the matched landmarks are the far
// ones, whose parallax is small metres off; those pairs' walks turned by under 10° (a straight
// walk) or their rotations' confidence was 0.36-0.48.
bool LoopCloser::tryCross(PlaceGraph& g, uint32_t id, double t_s, const RigModel& rig) {
  const auto& c = t_.closure;
  if (c.cross_link_parallax_deg <= 0 || c.retrace_min_s <= 0 || !g.node(id).active()) return false;
  g.neighbours(id, 2, near_);
  size_t need = 0;  // the matches with the node before (measured once a candidate passed the rest)
  uint32_t best = kNoNode;
  Check best_check;
  double best_bearing = 0, best_walked = 0;
  for (const Node& n : g.nodes()) {
    if (!recentOtherPlace(n, id, t_s)) continue;
    Check k;
    if (!verify(g, id, n.id, rig, k) || k.confidence < c.cross_link_min_confidence ||
        k.sector_share > c.max_sector_share || k.half_share > c.max_half_share ||
        k.matches <= best_check.matches)
      continue;
    const double walked = g.pathRotation(n.id, id);  // yaw(id) − yaw(n)
    if (std::isnan(walked) || std::fabs(walked) < c.cross_link_min_turn_deg ||
        std::fabs(wrapDeg(k.gamma - walked)) > c.cross_link_rotation_deg)
      continue;
    const Homing h = homingDirection(rig, g.node(id).features, n.features, scratch_);
    if (!h.valid || h.consistency < t_.guide.homing_min_consistency ||
        h.parallax_deg > c.cross_link_parallax_deg || h.parallax_p80_deg > c.cross_link_p80_deg)
      continue;
    if (need == 0) need = std::max<size_t>(1, mostNeighbourMatches(g, id));
    if (static_cast<size_t>(k.matches) < need) continue;
    k.parallax_deg = h.parallax_deg;
    best = n.id, best_check = k, best_bearing = h.direction_deg, best_walked = walked;
  }
  if (best == kNoNode) return false;
  g.link(id, best, best_bearing, -best_check.gamma);
  events_.push_back({id, best, best_check.gamma, best_check.matches, best_check.sector_share,
                     best_check.half_share, best_walked});
  events_.back().parallax_deg = best_check.parallax_deg;
  events_.back().linked = true;
  events_.back().crossed = true;
  return true;
}

const std::vector<MergeEvent>& LoopCloser::onNewNode(PlaceGraph& g, uint32_t id, double t_s,
                                                     const RigModel& rig) {
  events_.clear();
  miss_ = FollowMiss{};
  if (id >= g.size() || !g.node(id).active()) return events_;
  std::vector<Vocabulary::Hit> hits;
  vocab_.query(g.node(id).features, t_.closure.candidates, hits);
  hits.erase(std::remove_if(hits.begin(), hits.end(),
                            [&](const Vocabulary::Hit& h) {
                              return h.node == id || !g.node(h.node).active() ||
                                     g.node(h.node).created_s >= t_s - t_.closure.exclude_s ||
                                     h.score < t_.closure.min_similarity;
                            }),
             hits.end());
  vocab_.addNode(id, g.node(id).features);
  if (!rig.valid()) return events_;
  if (!pending_.empty() && pending_opening_) {
    if (tryFollow(g, id, rig)) return events_;  // the opening confirmed: it and this node merged
    if (++pending_misses_ >= t_.closure.confirm_nodes) pending_.clear(), ++unconfirmed_;
  } else if (!pending_.empty()) {
    if (tryFollow(g, id, rig)) return events_;  // the held pair confirmed
    // Dropped: the held node and this one have not merged.
    pending_.clear(), ++follows_unconfirmed_;
    follow_misses_ += 2;
    if (follow_misses_ > 2) follow_ = kNoNode;
  } else if (follow_ != kNoNode) {
    if (tryFollow(g, id, rig)) return events_;
    if (++follow_misses_ > 2) follow_ = kNoNode;
  }
  recent_.push_back({id, std::move(hits)});
  while (recent_.size() > t_.closure.window_nodes) recent_.pop_front();
  if (!tryAlign(g, t_s, rig) && !tryRetrace(g, id, t_s, rig)) tryCross(g, id, t_s, rig);
  return events_;
}

}  // namespace bodynav::core
