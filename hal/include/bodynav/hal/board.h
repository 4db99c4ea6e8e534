// A board: the set of devices a board file describes, built through the backend registry.
//
// Board files are declarative YAML (board/<name>.yaml). Each device section names its backend; the
// backend reads (and validates) the rest of its section itself. Example: board/sim.yaml.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bodynav/common/result.h"
#include "bodynav/hal/audio.h"
#include "bodynav/hal/belt.h"
#include "bodynav/hal/buttons.h"
#include "bodynav/hal/camera.h"
#include "bodynav/hal/clock.h"

namespace bodynav::config {
class Reader;
}

namespace bodynav::hal {

struct Board {
  std::string name;
  std::string file;
  std::unique_ptr<Clock> clock;
  std::unique_ptr<CameraRig> cameras;
  std::unique_ptr<HapticBelt> belt;
  std::unique_ptr<AudioSink> audio;
  std::unique_ptr<Buttons> buttons;
  std::string map_dir;  // where maps are kept
  // State shared between the backends of one board (e.g. the simulated world behind all sim
  // devices), keyed by backend name. Owned here so it outlives every device.
  std::map<std::string, std::shared_ptr<void>> shared;

  Status openAll();
  void closeAll();
};

// What a backend factory gets: its own section of the board file, the whole file (for sections
// shared by several backends, like `sim:`), the board being built.
struct BuildContext {
  config::Reader& root;
  Board& board;
};

template <typename T>
using Factory = std::function<Result<std::unique_ptr<T>>(config::Reader& section, BuildContext&)>;

class Registry {
 public:
  static Registry& instance();

  void addCameraRig(const std::string& backend, Factory<CameraRig> f);
  void addBelt(const std::string& backend, Factory<HapticBelt> f);
  void addAudio(const std::string& backend, Factory<AudioSink> f);
  void addButtons(const std::string& backend, Factory<Buttons> f);

  std::vector<std::string> cameraBackends() const;
  std::vector<std::string> beltBackends() const;
  std::vector<std::string> audioBackends() const;
  std::vector<std::string> buttonBackends() const;

  // Loads a board file, validates it and builds every device (not yet opened). Errors name the
  // file, line and key.
  Result<Board> loadBoard(const std::string& path) const;
  Result<Board> loadBoardFromString(const std::string& yaml, const std::string& name) const;

 private:
  Registry();
  Result<Board> build(config::Reader& root, const std::string& file) const;
  std::map<std::string, Factory<CameraRig>> cameras_;
  std::map<std::string, Factory<HapticBelt>> belts_;
  std::map<std::string, Factory<AudioSink>> audio_;
  std::map<std::string, Factory<Buttons>> buttons_;
};

// Each compiled backend provides one of these; the registry calls those CMake enabled.
void registerNullBackends(Registry& r);
void registerReplayBackends(Registry& r);
void registerSimBackends(Registry& r);
void registerGpiodBackends(Registry& r);
void registerV4l2Backends(Registry& r);
void registerAlsaBackends(Registry& r);
void registerLibcameraBackends(Registry& r);

}  // namespace bodynav::hal
