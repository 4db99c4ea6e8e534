#include "navigator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "map_store.h"

namespace fs = std::filesystem;

namespace bodynav::app {

const char* modeName(Mode m) {
  switch (m) {
    case Mode::Idle:
      return "idle";
    case Mode::Train:
      return "train";
    case Mode::Record:
      return "record";
    case Mode::Guide:
      return "guide";
  }
  return "?";
}

namespace {
constexpr size_t kTrainFeaturesPerCamera =
    150;  // training matches many frame pairs: fewer features
}

Navigator::Navigator(hal::Board& board, const core::Tuning& tuning)
    : board_(board), tuning_(tuning) {
  const size_t ncam = board.cameras->cameraCount();
  extractor_ = core::makeExtractor(tuning_.features.type, tuning_.features.per_camera);
  const size_t tpc = std::min(kTrainFeaturesPerCamera, tuning_.features.per_camera);
  train_extractor_ = core::makeExtractor(tuning_.features.type, tpc);
  obs_.reset(extractor_->kind(), tuning_.features.per_camera * ncam);
  train_obs_.reset(train_extractor_->kind(), tpc * ncam);
  graph_ = std::make_unique<core::PlaceGraph>(tuning_, extractor_->kind());
  if (board.belt)
    for (size_t m = 0; m < board.belt->motorCount(); ++m)
      belt_az_.push_back(board.belt->motorAzimuthDeg(m));
  key_scratch_.reserve(belt_az_.size() + 1);
  shown_key_.reserve(belt_az_.size() + 1);
}

void Navigator::startTraining(double turns) {
  std::vector<core::CameraBearing> init;
  for (size_t c = 0; c < board_.cameras->cameraCount(); ++c) {
    core::CameraBearing b;
    b.width = board_.cameras->info(c).width;
    b.height = board_.cameras->info(c).height;
    init.push_back(b);
  }
  core::TrainingParams tp;
  tp.turns = turns;
  tp.ratio = static_cast<float>(tuning_.features.ratio);
  trainer_ = std::make_unique<core::RigTrainer>(init, tp);
  train_t0_ = -1;
  mode_ = Mode::Train;
}

Status Navigator::finishTraining() {
  if (!trainer_) return makeError("not training");
  auto rig = trainer_->train();
  trainer_.reset();
  mode_ = Mode::Idle;
  if (!rig) return rig.error();
  rig_ = std::move(rig).value();
  return {};
}

Status Navigator::startRecording() {
  if (!rig_.valid()) return makeError("no rig model: train first (turn in place twice)");
  graph_ = std::make_unique<core::PlaceGraph>(tuning_, extractor_->kind());
  closer_.reset();
  closure_counts_ = {};
  if (tuning_.closure.enabled)
    closer_ = std::make_unique<core::LoopCloser>(tuning_, extractor_->kind());
  guide_.reset();
  marks_ = 0;
  map_loaded_ = false;
  ++map_revision_;
  mode_ = Mode::Record;
  return {};
}

void Navigator::stopRecording() {
  if (mode_ != Mode::Record) return;
  mode_ = Mode::Idle;
  if (const uint32_t end = graph_->finish(last_record_t_s_); end != core::kNoNode) {
    // A node like any other: where the walk ended on a revisit, it closes the loop there too.
    if (closer_) (void)closer_->onNewNode(*graph_, end, last_record_t_s_, rig_);
    ++map_revision_;
  }
  if (closer_)
    closure_counts_ = {closer_->closures(), closer_->unconfirmed(), closer_->followsUnconfirmed()};
  rebuildVocabulary();
}

void Navigator::rebuildVocabulary() {
  // The vocabulary guidance relocalizes with is a function of the nodes' features alone (built in
  // id order), so a map loaded from a file finds the same candidates as the one just recorded.
  closer_.reset();
  if (!tuning_.closure.enabled) return;
  closer_ = std::make_unique<core::LoopCloser>(tuning_, extractor_->kind());
  for (const auto& n : graph_->nodes())
    if (n.active()) closer_->index(*graph_, n.id);
}

void Navigator::mark(const std::string& name) {
  // Names are kept short enough for the map file (core::MapLimits::max_mark_bytes).
  graph_->mark(name.empty() ? "place-" + std::to_string(++marks_) : name.substr(0, 200));
  ++map_revision_;
}

Status Navigator::saveMap(const std::string& path, std::span<const core::TruePose> truth,
                          const std::string& truth_world) {
  core::MapView v;
  v.kind = extractor_->kind();
  v.cameras = static_cast<uint32_t>(board_.cameras->cameraCount());
  v.features_per_node = static_cast<uint32_t>(tuning_.graph.features_per_node);
  v.max_nodes = static_cast<uint32_t>(tuning_.graph.max_nodes);
  v.rig = &rig_;
  v.nodes = graph_->nodes();
  v.merges = graph_->merges();
  if (!truth.empty() && truth.size() != graph_->size())
    return makeError(path + ": " + std::to_string(truth.size()) + " true poses for " +
                     std::to_string(graph_->size()) + " nodes");
  if (truth_world.size() > core::MapLimits{}.max_mark_bytes)
    return makeError(path + ": the world name is too long for the map file");
  v.truth = truth;
  v.truth_world = truth_world;
  const auto bytes = core::encodeMap(v).encode();
  // When the map on disk was refused at load, it must not replace the good backup.
  const bool keep_backup = path == refused_map_;
  if (auto s = saveMapBytes(path, bytes, {}, keep_backup); !s) return s;
  saved_revision_ = map_revision_;
  refused_map_.clear();
  return {};
}

Status Navigator::restoreMap(core::MapData map) {
  const size_t ncam = board_.cameras->cameraCount();
  if (map.cameras != ncam)
    return makeError("the map was made with " + std::to_string(map.cameras) +
                     " cameras, the board has " + std::to_string(ncam));
  if (map.kind != extractor_->kind()) return makeError("the map holds other descriptors");
  stop();
  guide_.reset();
  if (map.rig.valid()) rig_ = std::move(map.rig);
  graph_ = std::make_unique<core::PlaceGraph>(tuning_, extractor_->kind());
  graph_->restore(std::move(map.nodes));
  rebuildVocabulary();
  marks_ = static_cast<int>(std::count_if(graph_->nodes().begin(), graph_->nodes().end(),
                                          [](const core::Node& n) { return !n.mark.empty(); }));
  saved_revision_ = ++map_revision_;
  map_loaded_ = true;
  return {};
}

Result<LoadedMapInfo> Navigator::loadMap(const std::string& path) {
  core::MapLimits limits = core::MapLimits::fromTuning(tuning_);
  limits.max_cameras = board_.cameras->cameraCount();
  auto m = loadMapWithBackup(path, limits);
  if (!m) return m.error();
  LoadedMapInfo info{m->from, m->notes, m->map.nodes.size()};
  if (m->from != path && fs::exists(path)) refused_map_ = path;
  if (auto s = restoreMap(std::move(m->map)); !s) return makeError(m->from + ": " + s.message());
  return info;
}

Status Navigator::guideTo(uint32_t goal, uint32_t from) {
  if (!rig_.valid()) return makeError("no rig model");
  if (goal >= graph_->size()) return makeError("no such place in the map");
  goal = graph_->resolve(goal);
  if (from != core::kNoNode) from = graph_->resolve(from);
  guide_ = std::make_unique<core::Guide>(*graph_, rig_, tuning_);
  guide_->setDiagnostics(guide_diagnostics_);
  if (closer_) guide_->setVocabulary(&closer_->vocabulary());
  if (from == core::kNoNode)
    guide_->startLost(goal);
  else
    guide_->start(from, goal);
  mode_ = Mode::Guide;
  return {};
}

Status Navigator::guideHome() {
  if (graph_->size() == 0) return makeError("nothing recorded yet");
  // After a recording the user stands at its last node; after loading a saved map nobody knows.
  const bool at_last = mode_ == Mode::Record || (mode_ == Mode::Idle && !map_loaded_);
  return guideTo(0, at_last ? graph_->last() : core::kNoNode);
}

Status Navigator::guideNextPlace() {
  std::vector<uint32_t> marked;
  for (const auto& n : graph_->nodes())
    if (!n.mark.empty()) marked.push_back(n.id);
  if (marked.empty()) return makeError("no marked places");
  const uint32_t goal = marked[next_place_++ % marked.size()];
  return guideTo(goal, mode_ == Mode::Record ? graph_->last() : core::kNoNode);
}

void Navigator::stop() {
  mode_ = Mode::Idle;
  if (board_.belt) (void)board_.belt->allOff();
  last_cue_ = {};
  shown_key_.clear();
}

void Navigator::handleButtons() {
  if (!board_.buttons) return;
  hal::ButtonEvent e;
  while (board_.buttons->poll(e)) {
    const std::string& name = board_.buttons->name(e.button);
    const bool lng = e.kind == hal::ButtonEvent::Kind::LongPress;
    if (name == "record") {
      if (mode_ == Mode::Record)
        stopRecording();
      else
        (void)startRecording();
    } else if (name == "mark") {
      if (mode_ == Mode::Record) mark("");
    } else if (name == "home") {
      if (lng)
        (void)guideNextPlace();
      else if (mode_ == Mode::Guide)
        stop();
      else
        (void)guideHome();
    }
  }
}

void Navigator::extract(core::FeatureExtractor& ex, core::FeatureSet& into) {
  into.clear();
  for (size_t c = 0; c < frames_set_.frames.size(); ++c) {
    const auto& f = frames_set_.frames[c];
    ex.extract(f.data, f.width, f.height, f.stride_bytes, static_cast<uint8_t>(c), into);
  }
}

Result<const core::FeatureSet*> Navigator::observe() {
  if (auto s = board_.cameras->capture(frames_set_); !s) return s.error();
  extract(*extractor_, obs_);
  return &obs_;
}

Result<FrameResult> Navigator::step(double t_s, double dt_s) {
  FrameResult r;
  if (auto s = board_.cameras->capture(frames_set_); !s) return s.error();
  const auto t0 = std::chrono::steady_clock::now();
  ++frames_;
  r.mode = mode_;
  switch (mode_) {
    case Mode::Idle:
      break;
    case Mode::Train:
      extract(*train_extractor_, train_obs_);
      if (train_t0_ < 0) train_t0_ = t_s;
      trainer_->add(train_obs_, t_s - train_t0_);
      break;
    case Mode::Record:
      extract(*extractor_, obs_);
      r.record = graph_->observe(obs_, t_s, rig_);
      last_record_t_s_ = t_s;
      if (r.record.created && closer_) {
        r.merges = closer_->onNewNode(*graph_, r.record.node, t_s, rig_);
        r.record.node = graph_->last();
      }
      ++map_revision_;
      break;
    case Mode::Guide:
      extract(*extractor_, obs_);
      r.guide = guide_->step(obs_, dt_s);
      cue(r.guide.cue);
      break;
  }
  r.process_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void Navigator::cue(const core::Cue& c) {
  const bool directional = c.kind == core::CueKind::Go || c.kind == core::CueKind::TurnAround;
  if (directional && board_.belt) {
    core::directionToMotors(c.direction_body_deg, belt_az_, c.strength, intensity_);
    // What the belt shows: the cue kind and each motor's level in tenths; rewritten only when it
    // changes (so a steady cue does not restart its rhythm every frame).
    key_scratch_.assign(1, static_cast<int>(c.kind));
    for (float v : intensity_) key_scratch_.push_back(static_cast<int>(v * 10));
    if (key_scratch_ != shown_key_) {
      (void)board_.belt->allOff();
      // Two pulses a second for "go"; three for "turn around".
      const uint16_t pulses = c.kind == core::CueKind::TurnAround ? 3 : 2;
      for (size_t m = 0; m < intensity_.size(); ++m)
        if (intensity_[m] > 0)
          (void)board_.belt->set(m, hal::MotorPattern{intensity_[m], pulses, 80, 60, 1000});
      if (board_.audio) {
        hal::AudioCue ac;
        ac.pan = static_cast<float>(-std::sin(c.direction_body_deg * M_PI / 180));
        // Front and back differ in pitch, since a stereo pan alone cannot tell them apart.
        ac.frequency_hz = std::fabs(c.direction_body_deg) < 90 ? 880.0f : 440.0f;
        (void)board_.audio->play(ac);
      }
      shown_key_ = key_scratch_;
    }
  } else if (c.kind != last_cue_.kind && board_.belt) {
    (void)board_.belt->allOff();
    if (c.kind == core::CueKind::Arrived || c.kind == core::CueKind::Lost) {
      const bool arrived = c.kind == core::CueKind::Arrived;
      // Arrived: three long pulses on every motor. Lost: one slow pulse every two seconds.
      for (size_t m = 0; m < belt_az_.size(); ++m)
        (void)board_.belt->set(
            m, hal::MotorPattern{arrived ? 1.0f : 0.6f, static_cast<uint16_t>(arrived ? 3 : 1),
                                 static_cast<uint16_t>(arrived ? 300 : 150), 200, 2000});
      if (board_.audio) {
        hal::AudioCue ac;
        ac.kind = hal::AudioCue::Kind::Word;
        ac.word = arrived ? "arrived" : "lost";
        (void)board_.audio->play(ac);
      }
    }
    shown_key_.clear();
  }
  last_cue_ = c;
}

void MapKeeper::loadAtStart() {
  if (path_.empty()) return;
  if (!mapExists(path_)) {
    if (!quiet_)
      std::fprintf(stderr, "bodynav: no saved map at %s: starting empty\n", path_.c_str());
    return;
  }
  auto r = nav_.loadMap(path_);
  if (!r) {
    std::fprintf(stderr, "bodynav: %s; starting with an empty map\n", r.message().c_str());
    return;
  }
  for (const auto& note : r->notes) std::fprintf(stderr, "bodynav: %s\n", note.c_str());
  if (!quiet_ || !r->notes.empty())
    std::fprintf(stderr, "bodynav: map loaded from %s: %zu nodes\n", r->from.c_str(), r->nodes);
}

Status MapKeeper::saveIfChanged() {
  if (path_.empty() || !nav_.mapDirty() || nav_.graph().size() == 0) return {};
  std::error_code ec;
  const auto dir = std::filesystem::path(path_).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  auto s = nav_.saveMap(path_);
  if (!s)
    std::fprintf(stderr, "bodynav: the map was not saved: %s\n", s.message().c_str());
  else if (!quiet_)
    std::fprintf(stderr, "bodynav: map saved to %s: %zu nodes\n", path_.c_str(),
                 nav_.graph().size());
  return s;
}

void MapKeeper::onModeChange(Mode from, Mode to) {
  if (from == Mode::Record || from == Mode::Guide || to == Mode::Guide) (void)saveIfChanged();
}

}  // namespace bodynav::app
