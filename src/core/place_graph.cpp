#include "place_graph.h"

#include <algorithm>
#include <cmath>

namespace bodynav::core {

namespace {
// The mean of headings summed as unit vectors (sx, sy); the fallback when none was summed.
double meanHeadingDeg(double sx, double sy, double fallback_deg) {
  return sx == 0 && sy == 0 ? fallback_deg : std::atan2(sy, sx) * 180.0 / M_PI;
}
}  // namespace

PlaceGraph::PlaceGraph(const Tuning& t, DescriptorKind kind)
    : t_(t), kind_(kind), max_nodes_(t.graph.max_nodes) {
  nodes_.reserve(max_nodes_);
  scratch_.reserve(t.features.per_camera * 16);
  arrival_.reserve(kArrivalFrames);
}

uint32_t PlaceGraph::addNode(const FeatureSet& obs, double t_s) {
  Node n;
  n.id = static_cast<uint32_t>(nodes_.size());
  n.created_s = t_s;
  last_made_s_ = t_s;
  // Keep the strongest features per camera, up to features_per_node each.
  std::vector<uint32_t> idx(obs.size());
  for (uint32_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::stable_sort(idx.begin(), idx.end(), [&](uint32_t a, uint32_t b) {
    const auto& fa = obs.feature(a);
    const auto& fb = obs.feature(b);
    return fa.camera != fb.camera ? fa.camera < fb.camera : fa.response > fb.response;
  });
  std::vector<uint32_t> keep;
  size_t count = 0;
  int cam = -1;
  for (uint32_t i : idx) {
    if (obs.feature(i).camera != cam) cam = obs.feature(i).camera, count = 0;
    if (count++ < t_.graph.features_per_node) keep.push_back(i);
  }
  n.features.reset(kind_, keep.size());
  for (uint32_t i : keep) n.features.push(obs.feature(i), obs.descriptor(i));
  nodes_.push_back(std::move(n));
  last_ = nodes_.back().id;
  return last_;
}

RecordStep PlaceGraph::observe(const FeatureSet& obs, double t_s, const RigModel& rig) {
  RecordStep r;
  if (nodes_.empty()) {
    r.created = true;
    r.node = addNode(obs, t_s);
    dep_sx_ = dep_sy_ = 0;
    trav_sx_ = trav_sy_ = 0, trav_n_ = 0;
    clearArrival();
    track_deg_ = 0;
    track_valid_ = true;
    prev_obs_.assign(obs);
    prev_t_s_ = t_s;
    return r;
  }
  Node& last = nodes_[resolve(last_)];
  matchFeatures(obs, last.features, static_cast<float>(t_.features.ratio), scratch_);
  r.sim = similarity(scratch_, t_.features.min_matches);
  const Rotation rot = relativeRotation(rig, obs, last.features, scratch_);
  if (ref_matches_ < 0) ref_matches_ = r.sim.matches;
  const bool unrelated =
      !std::isfinite(r.sim.psi) || r.sim.matches < static_cast<int>(t_.graph.min_node_matches);
  // The view has moved on: its overlap with the last node fell below a share of what it was
  // right after the node was made (the absolute level depends on how textured the place is).
  const bool moved_on = r.sim.matches < t_.graph.new_node_overlap * ref_matches_;
  const bool long_since =
      t_.graph.max_node_interval_s > 0 && t_s - last_made_s_ >= t_.graph.max_node_interval_s;
  // A turn: the body has turned this far from the last node's frame (tracked up to the last
  // frame). In a hall the view barely changes when the walk turns a corner, and an edge round
  // the corner would lead along its chord, across whatever the walk went round.
  const bool turned = t_.graph.new_node_turn_deg > 0 && track_valid_ &&
                      std::fabs(track_deg_) > t_.graph.new_node_turn_deg &&
                      t_s - last_made_s_ >= t_.graph.new_node_turn_min_s;
  if ((r.sim.psi > t_.graph.new_node_similarity || unrelated || moved_on || long_since || turned) &&
      !full()) {
    // The rotation between the two frames: the tracked one, else this frame's own (weak) one.
    const bool known = updateTrack(obs, t_s, rot, rig);
    const double frame_rot = known       ? track_deg_
                             : rot.valid ? rot.gamma_deg
                                         : std::numeric_limits<double>::quiet_NaN();
    r.created = true;
    r.node = addLinkedNode(obs, t_s, known, frame_rot);
    return r;
  }
  // The heading walked (relative to the last node's frame): the tracked rotation, else this
  // frame's own measurement when it is fair.
  const bool tracked = updateTrack(obs, t_s, rot, rig);
  // (With graph.departure_lead_s, the heading of the walk's first seconds from the node only:
  // a walk that turns before the next node has its mean heading along the chord, across what it
  // went round — a door's jamb, a table.)
  const double lead = t_.graph.departure_lead_s;
  const bool heading_known = tracked || (rot.valid && rot.confidence > 0.2);
  const double g = tracked ? track_deg_ : rot.gamma_deg;
  if (heading_known && (lead <= 0 || t_s - last_made_s_ <= lead)) {
    dep_sx_ += std::cos(g * M_PI / 180.0);
    dep_sy_ += std::sin(g * M_PI / 180.0);
    last_gamma_deg_ = g;
    last_gamma_valid_ = true;
    if (tracked && step_valid_) {
      trav_sx_ += std::cos(step_deg_ * M_PI / 180.0);
      trav_sy_ += std::sin(step_deg_ * M_PI / 180.0);
      ++trav_n_;
    }
  }
  if (heading_known && lead > 0 && t_.graph.arrival_lead) {
    const Heading h{t_s, g};
    if (arrival_.size() < kArrivalFrames)
      arrival_.push_back(h);
    else
      arrival_[arrival_next_] = h;
    arrival_next_ = (arrival_next_ + 1) % kArrivalFrames;
  }
  r.node = last.id;
  return r;
}

uint32_t PlaceGraph::addLinkedNode(const FeatureSet& obs, double t_s, bool known,
                                   double frame_rot) {
  // Departure bearing of last → new: the mean heading walked since `last` (relative to its
  // frame: the direction of the way walked when the pace is even).
  // (graph.departure_travel: the mean direction stepped in, with a few steps measured.)
  constexpr int kMinSteps = 3;
  const bool travel = t_.graph.departure_travel && trav_n_ >= kMinSteps;
  const double dep =
      travel ? meanHeadingDeg(trav_sx_, trav_sy_, 0)
             : meanHeadingDeg(dep_sx_, dep_sy_, last_gamma_valid_ ? last_gamma_deg_ : 0);
  const uint32_t prev = resolve(last_);
  const uint32_t id = addNode(obs, t_s);
  nodes_[prev].edges.push_back({id, wrapDeg(dep), frame_rot});
  // The way back, in the new node's frame: opposite to the way walked, turned by how the body
  // turned since `last` — at a corner the way back is not straight behind. Only the tracked
  // rotation turns it, and only for a clear turn (graph.back_turn_deg off the way walked);
  // otherwise straight behind.
  // (With graph.departure_lead_s and graph.arrival_lead, the heading the walk came in on over
  // its last departure_lead_s instead of the mean: the reverse of a walk that turned through a
  // door is not the reverse of its first steps.)
  const double in =
      t_.graph.departure_lead_s > 0 && t_.graph.arrival_lead ? arrivalHeading(t_s, dep) : dep;
  const bool turned =
      known && (travel || std::fabs(wrapDeg(frame_rot - in)) > t_.graph.back_turn_deg);
  const double back = turned ? in + 180.0 - frame_rot : 180.0;
  nodes_[id].edges.push_back({prev, wrapDeg(back), std::isnan(frame_rot) ? frame_rot : -frame_rot});
  dep_sx_ = dep_sy_ = 0;
  trav_sx_ = trav_sy_ = 0, trav_n_ = 0;
  clearArrival();
  last_gamma_valid_ = false;
  track_deg_ = 0;  // the new node's frame is this frame
  track_valid_ = true;
  ref_matches_ = -1;
  frames_since_node_ = 0;
  return id;
}

double PlaceGraph::arrivalHeading(double t_s, double fallback_deg) const {
  double sx = 0, sy = 0;
  for (const Heading& h : arrival_)
    if (t_s - h.t_s <= t_.graph.departure_lead_s) {
      sx += std::cos(h.gamma_deg * M_PI / 180.0);
      sy += std::sin(h.gamma_deg * M_PI / 180.0);
    }
  return meanHeadingDeg(sx, sy, fallback_deg);
}

uint32_t PlaceGraph::finish(double t_s) {
  // The place where the recording stops is where the user stands when they ask for the way
  // home, and the end of the route: a node of its own, from the last frame, so that guidance
  // starts on a node instead of applying the last node's departure from metres past it.
  if (nodes_.empty() || full() || frames_since_node_ < t_.graph.finish_min_frames ||
      prev_obs_.size() == 0)
    return kNoNode;
  return addLinkedNode(prev_obs_, t_s, track_valid_,
                       track_valid_ ? track_deg_ : std::numeric_limits<double>::quiet_NaN());
}

bool PlaceGraph::updateTrack(const FeatureSet& obs, double t_s, const Rotation& rot,
                             const RigModel& rig) {
  const bool strong = rot.confident();
  bool stepped = false;
  if (track_valid_ && prev_obs_.size() > 0) {
    const Rotation d = frameRotation(
        rig, obs, prev_obs_, static_cast<float>(t_.features.ratio), t_.features.track_cone_deg,
        t_.features.max_turn_rate_deg_s * std::max(t_s - prev_t_s_, 0.02), track_matches_,
        t_.features.track_axis_search);
    if (d.valid) {
      track_deg_ = wrapDeg(track_deg_ + d.gamma_deg);
      stepped = true;
      if (t_.graph.departure_travel) {
        const StepDirection sd = stepDirection(rig, obs, prev_obs_, track_matches_, d.gamma_deg);
        step_valid_ = sd.valid;
        step_deg_ = wrapDeg(track_deg_ + sd.direction_deg);  // in the last node's frame
      }
    }
  }
  if (!stepped) {
    step_valid_ = false;
    track_valid_ = strong;  // lost the thread: only a confident measurement picks it up
    if (strong) track_deg_ = rot.gamma_deg;
  } else if (strong && std::fabs(wrapDeg(rot.gamma_deg - track_deg_)) <= t_.guide.gamma_gate_deg &&
             (t_.graph.track_correct_max_s <= 0 ||
              t_s - last_made_s_ <= t_.graph.track_correct_max_s)) {
    // The same correction as guidance's tracked γ (guide.gamma_gate_deg, guide.gamma_gain).
    track_deg_ = wrapDeg(track_deg_ + t_.guide.gamma_gain * wrapDeg(rot.gamma_deg - track_deg_));
  }
  prev_obs_.assign(obs);
  prev_t_s_ = t_s;
  ++frames_since_node_;
  return track_valid_;
}

void PlaceGraph::link(uint32_t a, uint32_t b, double bearing_deg, double frame_rot_deg) {
  a = resolve(a), b = resolve(b);
  if (a == b || a >= nodes_.size() || b >= nodes_.size() || edge(a, b)) return;
  nodes_[a].edges.push_back({b, wrapDeg(bearing_deg), wrapDeg(frame_rot_deg)});
  // The way back, in b's frame: the reverse of the way there, turned into b's frame.
  nodes_[b].edges.push_back(
      {a, wrapDeg(bearing_deg + 180.0 - frame_rot_deg), wrapDeg(-frame_rot_deg)});
}

void PlaceGraph::mark(const std::string& name) {
  if (!nodes_.empty()) nodes_[last()].mark = name;
}

uint32_t PlaceGraph::resolve(uint32_t id) const {
  while (id < nodes_.size() && !nodes_[id].active()) id = nodes_[id].merged_into;
  return id;
}

void PlaceGraph::merge(uint32_t from, uint32_t into, double gamma_deg,
                       const std::vector<Match>& matches, const RigModel& rig) {
  if (from >= nodes_.size() || into >= nodes_.size() || from == into) return;
  Node& f = nodes_[from];
  Node& t = nodes_[into];
  if (!f.active() || !t.active()) return;
  // Edges leaving `from`: departure bearings turn into `into`'s frame (world bearing = yaw_f +
  // d = yaw_t + d'), and the target's frame rotation relative to the source changes by γ.
  for (const Edge& e : f.edges) {
    if (e.to == into) continue;
    Edge moved{e.to, wrapDeg(e.departure_bearing_deg + gamma_deg),
               std::isnan(e.frame_rotation_deg) ? e.frame_rotation_deg
                                                : wrapDeg(e.frame_rotation_deg + gamma_deg)};
    if (!edge(into, e.to)) t.edges.push_back(moved);
    // The reverse edge e.to → from now arrives at `into`.
    Node& o = nodes_[e.to];
    for (auto it = o.edges.begin(); it != o.edges.end(); ++it) {
      if (it->to != from) continue;
      Edge back = *it;
      o.edges.erase(it);
      back.to = into;
      if (!std::isnan(back.frame_rotation_deg))
        back.frame_rotation_deg = wrapDeg(back.frame_rotation_deg - gamma_deg);
      if (!edge(e.to, into)) o.edges.push_back(back);
      break;
    }
  }
  // Edges into `from` whose reverse was missing (not made by the walk) still arrive at `into`.
  for (auto& e : t.edges)
    if (e.to == from) e.to = into;
  t.edges.erase(
      std::remove_if(t.edges.begin(), t.edges.end(), [&](const Edge& e) { return e.to == into; }),
      t.edges.end());
  // Features `into` lacks, turned into its frame.
  if (rig.valid()) {
    std::vector<uint8_t> matched(f.features.size(), 0);
    for (const auto& m : matches)
      if (m.a < matched.size()) matched[m.a] = 1;
    std::vector<size_t> per_cam(rig.cameras.size(), 0);
    for (size_t i = 0; i < t.features.size(); ++i)
      if (t.features.feature(i).camera < per_cam.size()) ++per_cam[t.features.feature(i).camera];
    std::vector<std::pair<Feature, size_t>> add;
    for (size_t i = 0; i < f.features.size(); ++i) {
      if (matched[i]) continue;
      const Feature& ft = f.features.feature(i);
      if (ft.camera >= rig.cameras.size()) continue;
      const double b = wrapDeg(rig.cameras[ft.camera].bearingDeg(ft.x) + gamma_deg);
      // The camera whose view centre is nearest that bearing, if the bearing falls inside it.
      int best = -1;
      double bd = 1e9;
      for (size_t c = 0; c < rig.cameras.size(); ++c) {
        const CameraBearing& cb = rig.cameras[c];
        const double x = cb.columnOf(b);
        const double off = std::fabs(x - 0.5 * cb.width);
        if (x >= 0 && x < cb.width && off < bd) bd = off, best = static_cast<int>(c);
      }
      if (best < 0 || per_cam[static_cast<size_t>(best)] >= t_.graph.features_per_node) continue;
      const CameraBearing& cb = rig.cameras[static_cast<size_t>(best)];
      Feature moved = ft;
      moved.camera = static_cast<uint8_t>(best);
      moved.x = static_cast<float>(cb.columnOf(b));
      ++per_cam[static_cast<size_t>(best)];
      add.push_back({moved, i});
    }
    if (!add.empty()) {
      FeatureSet u(kind_, t.features.size() + add.size());
      for (size_t i = 0; i < t.features.size(); ++i)
        u.push(t.features.feature(i), t.features.descriptor(i));
      for (const auto& [ft, i] : add) u.push(ft, f.features.descriptor(i));
      t.features = std::move(u);
    }
  }
  if (t.mark.empty()) t.mark = f.mark;
  f.mark.clear();
  f.edges.clear();
  f.features = FeatureSet(kind_, 0);
  f.merged_into = into;
  ++merged_;
  if (last_ == from) {
    // The recording goes on from `into`: what was measured against `from`'s frame is turned
    // into `into`'s (yaw − yaw(into) = yaw − yaw(from) + γ), so the next edge keeps a tracked
    // frame rotation.
    last_ = into;
    ref_matches_ = -1;
    track_deg_ = wrapDeg(track_deg_ + gamma_deg);
    last_gamma_deg_ = wrapDeg(last_gamma_deg_ + gamma_deg);
    const double c = std::cos(gamma_deg * M_PI / 180.0), s = std::sin(gamma_deg * M_PI / 180.0);
    const double x = dep_sx_ * c - dep_sy_ * s;
    dep_sy_ = dep_sx_ * s + dep_sy_ * c;
    dep_sx_ = x;
    const double tx = trav_sx_ * c - trav_sy_ * s;
    trav_sy_ = trav_sx_ * s + trav_sy_ * c;
    trav_sx_ = tx;
    step_deg_ = wrapDeg(step_deg_ + gamma_deg);
    for (Heading& h : arrival_) h.gamma_deg = wrapDeg(h.gamma_deg + gamma_deg);
  }
}

void PlaceGraph::restore(std::vector<Node> nodes) {
  nodes_ = std::move(nodes);
  if (nodes_.capacity() < max_nodes_) nodes_.reserve(max_nodes_);
  merged_ = static_cast<size_t>(
      std::count_if(nodes_.begin(), nodes_.end(), [](const Node& n) { return !n.active(); }));
  last_ = nodes_.empty() ? kNoNode : static_cast<uint32_t>(nodes_.size() - 1);
  dep_sx_ = dep_sy_ = 0;
  trav_sx_ = trav_sy_ = 0, trav_n_ = 0;
  step_valid_ = false;
  clearArrival();
  last_gamma_valid_ = track_valid_ = false;
  prev_obs_.clear();
  ref_matches_ = -1;
}

uint32_t PlaceGraph::findMark(const std::string& name) const {
  for (const auto& n : nodes_)
    if (n.active() && n.mark == name) return n.id;
  return kNoNode;
}

const Edge* PlaceGraph::edge(uint32_t from, uint32_t to) const {
  if (from >= nodes_.size()) return nullptr;
  for (const auto& e : nodes_[from].edges)
    if (e.to == to) return &e;
  return nullptr;
}

double PlaceGraph::pathRotation(uint32_t a, uint32_t b, size_t max_hops) const {
  thread_local std::vector<uint32_t> p;
  path(a, b, p);
  if (p.empty() || p.size() - 1 > max_hops) return std::numeric_limits<double>::quiet_NaN();
  double r = 0;
  for (size_t i = 1; i < p.size(); ++i) {
    const Edge* e = edge(p[i - 1], p[i]);
    if (!e || std::isnan(e->frame_rotation_deg)) return std::numeric_limits<double>::quiet_NaN();
    r += e->frame_rotation_deg;
  }
  return wrapDeg(r);
}

std::vector<uint32_t> PlaceGraph::path(uint32_t from, uint32_t to) const {
  std::vector<uint32_t> out;
  path(from, to, out);
  return out;
}

void PlaceGraph::path(uint32_t from, uint32_t to, std::vector<uint32_t>& out) const {
  out.clear();
  if (from >= nodes_.size() || to >= nodes_.size()) return;
  from = resolve(from);
  to = resolve(to);
  // Breadth first, the queue a vector read from its front (each node enters it once).
  thread_local std::vector<uint32_t> prev, queue;
  prev.assign(nodes_.size(), kNoNode);
  queue.clear();
  queue.push_back(from);
  prev[from] = from;
  for (size_t head = 0; head < queue.size(); ++head) {
    const uint32_t v = queue[head];
    if (v == to) break;
    for (const auto& e : nodes_[v].edges)
      if (prev[e.to] == kNoNode) prev[e.to] = v, queue.push_back(e.to);
  }
  if (prev[to] == kNoNode) return;
  for (uint32_t v = to; v != from; v = prev[v]) out.push_back(v);
  out.push_back(from);
  std::reverse(out.begin(), out.end());
}

void PlaceGraph::neighbours(uint32_t a, int limit,
                            std::vector<std::pair<uint32_t, int>>& out) const {
  out.clear();
  if (a >= nodes_.size()) return;
  out.push_back({a, 0});
  for (size_t i = 0; i < out.size(); ++i) {
    const auto [v, d] = out[i];
    if (d >= limit) continue;
    for (const auto& e : nodes_[v].edges) {
      bool seen = false;
      for (const auto& o : out) seen = seen || o.first == e.to;
      if (!seen) out.push_back({e.to, d + 1});
    }
  }
}

double PlaceGraph::neighbourShare(uint32_t a, float ratio, std::vector<Match>& scratch) const {
  double best = 0;
  for (const Edge& e : nodes_[a].edges)
    best = std::max(best, matchedShare(nodes_[e.to].features, nodes_[a].features, ratio, scratch));
  return best;
}

}  // namespace bodynav::core
