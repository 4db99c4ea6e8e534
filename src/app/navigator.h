// The navigator: the mode state machine that runs once per frame on any board — capture, extract,
// then train / record / guide, then cue the belt and audio. `bodynav run` drives it at a bounded
// rate from the board's clock; `bodynav sim run` drives it frame by frame next to a simulated
// person. Capacities are taken at construction; the per-frame path reuses them.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bodynav/common/result.h"
#include "bodynav/hal/board.h"
#include "core/guidance.h"
#include "core/loop_closure.h"
#include "core/map_file.h"
#include "core/place_graph.h"
#include "core/rig_training.h"
#include "core/tuning.h"

namespace bodynav::app {

enum class Mode : uint8_t { Idle, Train, Record, Guide };
const char* modeName(Mode m);

struct FrameResult {
  Mode mode = Mode::Idle;
  core::RecordStep record;               // Mode::Record
  std::vector<core::MergeEvent> merges;  // loop-closure merges this frame (Mode::Record)
  core::GuideStep guide;                 // Mode::Guide
  double process_ms = 0;
};

struct LoadedMapInfo {
  std::string from;                // the file used: the map or its backup
  std::vector<std::string> notes;  // why the backup was used
  size_t nodes = 0;
};

class Navigator {
 public:
  Navigator(hal::Board& board, const core::Tuning& tuning);

  // One frame: capture and process in the current mode, then cue. Errors are the camera's.
  Result<FrameResult> step(double t_s, double dt_s);

  // Mode changes (also reachable through the board's buttons, see handleButtons()).
  void startTraining(double turns);
  Status finishTraining();  // learns the rig from the frames since startTraining()
  void setRig(core::RigModel rig) { rig_ = std::move(rig); }
  Status startRecording();  // needs a rig
  void stopRecording();
  void mark(const std::string& name);
  // Guides to a node; `from` = where the user is known to be, or kNoNode to relocalise.
  Status guideTo(uint32_t goal, uint32_t from);
  Status guideHome();       // to the start of the recording, from its end
  Status guideNextPlace();  // cycles through the marked places
  void stop();

  // The map (graph, rig, capacities) as a file; see map_store.h for how it is kept safe. `truth`
  // (simulation only): the true pose of each node's creation, saved in the map's TRUE section.
  Status saveMap(const std::string& path, std::span<const core::TruePose> truth = {},
                 const std::string& truth_world = "");
  // Loads PATH (or its backup, which `notes` then explains) and restores the graph and its rig;
  // the navigator goes idle and, not knowing where the user is, guides home from a lost start
  // (relocalizing). Refuses a map of another camera count than the board's.
  Result<LoadedMapInfo> loadMap(const std::string& path);
  Status restoreMap(core::MapData map);
  // Whether the graph changed (recorded, marked, loaded) since it was last saved or loaded.
  bool mapDirty() const { return map_revision_ != saved_revision_; }

  // Button events: record (press: start/stop recording), mark (press: mark a place), home (press:
  // guide home; long press: next marked place).
  void handleButtons();

  Mode mode() const { return mode_; }
  const core::RigModel& rig() const { return rig_; }
  const core::PlaceGraph& graph() const { return *graph_; }
  core::PlaceGraph& graph() { return *graph_; }
  const core::Cue& lastCue() const { return last_cue_; }
  size_t framesProcessed() const { return frames_; }
  const core::Guide* guide() const { return guide_.get(); }
  // The last frame's features (for traces).
  const core::FeatureSet& lastObservation() const { return obs_; }
  // Captures a frame and extracts its features, whatever the mode, without acting on them
  // (simulation probes: the view from a pose set by hand). Returns lastObservation().
  Result<const core::FeatureSet*> observe();
  // Guides made from now on measure their diagnostics (core::Guide::setDiagnostics).
  void setGuideDiagnostics(bool on) { guide_diagnostics_ = on; }
  const core::LoopCloser* loopCloser() const { return closer_.get(); }
  // What loop closure did over the last recording (the loop closer is rebuilt from the map when
  // the recording stops, for guidance to relocalize with).
  struct ClosureCounts {
    size_t openings = 0;              // alignments that merged
    size_t openings_unconfirmed = 0;  // dropped: the walk did not follow them
    size_t follows_unconfirmed = 0;   // held follow pairs the next node did not follow
  };
  const ClosureCounts& recordingClosure() const { return closure_counts_; }

 private:
  void cue(const core::Cue& c);
  void rebuildVocabulary();
  // The features of the frames last captured (frames_set_), every camera's, into `into`.
  void extract(core::FeatureExtractor& ex, core::FeatureSet& into);
  hal::Board& board_;
  core::Tuning tuning_;
  std::unique_ptr<core::FeatureExtractor> extractor_, train_extractor_;
  core::FeatureSet obs_, train_obs_;
  hal::FrameSet frames_set_;
  core::RigModel rig_;
  std::unique_ptr<core::RigTrainer> trainer_;
  double train_t0_ = -1;
  std::unique_ptr<core::PlaceGraph> graph_;
  std::unique_ptr<core::Guide> guide_;
  bool guide_diagnostics_ = false;
  std::unique_ptr<core::LoopCloser> closer_;
  ClosureCounts closure_counts_;
  Mode mode_ = Mode::Idle;
  core::Cue last_cue_;
  std::vector<double> belt_az_;
  std::vector<float> intensity_;
  std::vector<int> key_scratch_, shown_key_;  // belt pattern now / last written (empty: none)
  size_t frames_ = 0;
  size_t next_place_ = 0;
  int marks_ = 0;
  uint64_t map_revision_ = 0, saved_revision_ = 0;
  double last_record_t_s_ = 0;  // the time of the recording's last frame
  std::string refused_map_;     // a map file refused at load (its backup was used)
  bool map_loaded_ = false;     // the graph came from a file: where the user is, is unknown
};

// How `bodynav run` keeps its map: loaded at start (the map, else its backup, else empty, each
// said on stderr), saved when recording stops and when guidance starts or stops (if the graph
// changed since the last save), and on exit. An empty path keeps nothing.
class MapKeeper {
 public:
  MapKeeper(Navigator& nav, std::string path, bool quiet)
      : nav_(nav), path_(std::move(path)), quiet_(quiet) {}
  void loadAtStart();
  void onModeChange(Mode from, Mode to);
  Status saveIfChanged();
  const std::string& path() const { return path_; }

 private:
  Navigator& nav_;
  std::string path_;
  bool quiet_;
};

}  // namespace bodynav::app
