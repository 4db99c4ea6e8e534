#include <algorithm>

#include "bodynav/common/config_reader.h"
#include "bodynav/hal/board.h"

namespace bodynav::hal {

Status Board::openAll() {
  if (cameras)
    if (auto s = cameras->open(); !s) return makeError("cameras: " + s.message());
  if (belt)
    if (auto s = belt->open(); !s) return makeError("belt: " + s.message());
  if (audio)
    if (auto s = audio->open(); !s) return makeError("audio: " + s.message());
  if (buttons)
    if (auto s = buttons->open(); !s) return makeError("buttons: " + s.message());
  return {};
}

void Board::closeAll() {
  if (belt) belt->close();  // motors off first
  if (audio) audio->close();
  if (buttons) buttons->close();
  if (cameras) cameras->close();
}

Registry::Registry() {
#ifdef BODYNAV_HAVE_NULL
  registerNullBackends(*this);
#endif
#ifdef BODYNAV_HAVE_REPLAY
  registerReplayBackends(*this);
#endif
#ifdef BODYNAV_HAVE_SIM
  registerSimBackends(*this);
#endif
#ifdef BODYNAV_HAVE_GPIOD
  registerGpiodBackends(*this);
#endif
#ifdef BODYNAV_HAVE_V4L2
  registerV4l2Backends(*this);
#endif
#ifdef BODYNAV_HAVE_ALSA
  registerAlsaBackends(*this);
#endif
#ifdef BODYNAV_HAVE_LIBCAMERA
  registerLibcameraBackends(*this);
#endif
}

Registry& Registry::instance() {
  static Registry r;
  return r;
}

void Registry::addCameraRig(const std::string& b, Factory<CameraRig> f) {
  cameras_[b] = std::move(f);
}
void Registry::addBelt(const std::string& b, Factory<HapticBelt> f) {
  belts_[b] = std::move(f);
}
void Registry::addAudio(const std::string& b, Factory<AudioSink> f) {
  audio_[b] = std::move(f);
}
void Registry::addButtons(const std::string& b, Factory<Buttons> f) {
  buttons_[b] = std::move(f);
}

template <typename M>
static std::vector<std::string> keysOf(const M& m) {
  std::vector<std::string> out;
  for (const auto& [k, v] : m) out.push_back(k);
  return out;
}

std::vector<std::string> Registry::cameraBackends() const {
  return keysOf(cameras_);
}
std::vector<std::string> Registry::beltBackends() const {
  return keysOf(belts_);
}
std::vector<std::string> Registry::audioBackends() const {
  return keysOf(audio_);
}
std::vector<std::string> Registry::buttonBackends() const {
  return keysOf(buttons_);
}

namespace {

template <typename T>
Result<std::unique_ptr<T>> buildDevice(const std::map<std::string, Factory<T>>& factories,
                                       const std::vector<std::string>& names, config::Reader& root,
                                       const std::string& key, BuildContext& ctx) {
  auto section = root.optionalChild(key);
  if (!section) return std::unique_ptr<T>();
  const std::string backend = section->choice("backend", names);
  auto made = factories.at(backend)(*section, ctx);
  if (!made) return made.error();
  return std::move(made).value();
}

}  // namespace

Result<Board> Registry::build(config::Reader& root, const std::string& file) const {
  Board board;
  board.file = file;
  try {
    board.name = root.string("name");
    root.string("description", "");
    const std::string clock = root.choice("clock", {"monotonic", "sim"}, "monotonic");
    if (clock == "sim")
      board.clock = std::make_unique<SimClock>();
    else
      board.clock = std::make_unique<MonotonicClock>();
    if (auto storage = root.optionalChild("storage")) {
      board.map_dir = storage->string("map_dir", "");
    }
    BuildContext ctx{root, board};
    auto cams = buildDevice(cameras_, cameraBackends(), root, "cameras", ctx);
    if (!cams) return cams.error();
    board.cameras = std::move(cams).value();
    auto belt = buildDevice(belts_, beltBackends(), root, "belt", ctx);
    if (!belt) return belt.error();
    board.belt = std::move(belt).value();
    auto audio = buildDevice(audio_, audioBackends(), root, "audio", ctx);
    if (!audio) return audio.error();
    board.audio = std::move(audio).value();
    auto buttons = buildDevice(buttons_, buttonBackends(), root, "buttons", ctx);
    if (!buttons) return buttons.error();
    board.buttons = std::move(buttons).value();
    // A `sim:` section is only meaningful when a sim backend read it.
    if (root.has("sim") && !board.shared.count("sim"))
      root.fail("sim", "a sim section needs at least one device with backend: sim");
    root.finish();
  } catch (const config::ConfigError& e) {
    return makeError(e.what());
  }
  if (!board.cameras) return makeError(file + ": a board needs a cameras section");
  return board;
}

Result<Board> Registry::loadBoard(const std::string& path) const {
  try {
    auto root = config::Reader::fromFile(path);
    return build(root, path);
  } catch (const config::ConfigError& e) {
    return makeError(e.what());
  }
}

Result<Board> Registry::loadBoardFromString(const std::string& yaml,
                                            const std::string& name) const {
  try {
    auto root = config::Reader::fromString(yaml, name);
    return build(root, name);
  } catch (const config::ConfigError& e) {
    return makeError(e.what());
  }
}

}  // namespace bodynav::hal
