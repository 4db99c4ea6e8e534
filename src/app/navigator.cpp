#include "navigator.h"

#include <chrono>
#include <cmath>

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
  if (tuning_.closure.enabled)
    closer_ = std::make_unique<core::LoopCloser>(tuning_, extractor_->kind());
  guide_.reset();
  marks_ = 0;
  mode_ = Mode::Record;
  return {};
}

void Navigator::stopRecording() {
  if (mode_ == Mode::Record) mode_ = Mode::Idle;
}

void Navigator::mark(const std::string& name) {
  graph_->mark(name.empty() ? "place-" + std::to_string(++marks_) : name);
}

Status Navigator::guideTo(uint32_t goal, uint32_t from) {
  if (!rig_.valid()) return makeError("no rig model");
  if (goal >= graph_->size()) return makeError("no such place in the map");
  goal = graph_->resolve(goal);
  if (from != core::kNoNode) from = graph_->resolve(from);
  guide_ = std::make_unique<core::Guide>(*graph_, rig_, tuning_);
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
  return guideTo(0, mode_ == Mode::Record || mode_ == Mode::Idle ? graph_->last() : core::kNoNode);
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
  last_motor_key_ = -1;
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

Result<FrameResult> Navigator::step(double t_s, double dt_s) {
  FrameResult r;
  if (auto s = board_.cameras->capture(frames_set_); !s) return s.error();
  const auto t0 = std::chrono::steady_clock::now();
  ++frames_;
  auto extract = [&](core::FeatureExtractor& ex, core::FeatureSet& into) {
    into.clear();
    for (size_t c = 0; c < frames_set_.frames.size(); ++c) {
      const auto& f = frames_set_.frames[c];
      ex.extract(f.data, f.width, f.height, f.stride_bytes, static_cast<uint8_t>(c), into);
    }
  };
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
      if (r.record.created && closer_) {
        r.merges = closer_->onNewNode(*graph_, r.record.node, t_s, rig_);
        r.record.node = graph_->last();
      }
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
    int key = static_cast<int>(c.kind);
    for (float v : intensity_) key = key * 31 + static_cast<int>(v * 10);
    if (key != last_motor_key_) {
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
      last_motor_key_ = key;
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
    last_motor_key_ = -1;
  }
  last_cue_ = c;
}

}  // namespace bodynav::app
