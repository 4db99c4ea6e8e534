#include <algorithm>
#include <cmath>

#include "bodynav/common/config_reader.h"
#include "bodynav/hal/internal/sections.h"
#include "sim_board.h"

namespace bodynav::hal::sim {

namespace bs = bodynav::sim;

SimState* simState(Board& board) {
  auto it = board.shared.find("sim");
  return it == board.shared.end() ? nullptr : static_cast<SimState*>(it->second.get());
}

namespace {

// The board's `sim:` section, read once by whichever sim device is built first.
SimState& stateFor(BuildContext& ctx) {
  if (auto* s = simState(ctx.board)) return *s;
  auto st = std::make_shared<SimState>();
  st->clock = ctx.board.clock.get();
  if (auto sim = ctx.root.optionalChild("sim")) {
    st->settings.world = sim->string("world", "home");
    st->settings.route = sim->string("route", "");
    st->settings.seed = static_cast<uint64_t>(sim->integer("seed", 0, 1'000'000'000, 1));
    st->rate_hz = sim->number("rate_hz", 0.5, 60, 10);
    st->settings.sensor.noise_sigma = sim->number("noise_sigma", 0, 30, 2.0);
    st->settings.sensor.exposure_drift_per_s = sim->number("exposure_drift_per_s", 0, 1, 0.04);
    st->settings.sensor.motion_blur = sim->boolean("motion_blur", false);
    st->motion = sim->choice("motion", {"none", "route"}, "none");
    if (auto p = sim->optionalChild("rig_perturbation")) {
      auto& q = st->settings.perturbation;
      q.yaw_deg = p->number("yaw_deg", 0, 30, q.yaw_deg);
      q.pitch_deg = p->number("pitch_deg", 0, 20, q.pitch_deg);
      q.roll_deg = p->number("roll_deg", 0, 20, q.roll_deg);
      q.hfov_frac = p->number("hfov_frac", 0, 0.3, q.hfov_frac);
      q.height_m = p->number("height_m", 0, 0.3, q.height_m);
    }
    if (sim->has("script"))
      for (auto& e : sim->sequence("script")) {
        ScriptedPress p;
        p.t_s = e.number("t_s", 0, 1e6);
        p.button = e.string("button");
        p.kind = e.choice("kind", {"press", "long"}, "press") == "long"
                     ? ButtonEvent::Kind::LongPress
                     : ButtonEvent::Kind::Press;
        st->script.push_back(p);
      }
  }
  if (ctx.board.clock && !dynamic_cast<SimClock*>(ctx.board.clock.get()))
    ctx.root.fail("clock", "sim devices need `clock: sim` (deterministic simulated time)");
  ctx.board.shared["sim"] = st;
  return *st;
}

class SimCameraRig final : public CameraRig {
 public:
  SimCameraRig(SimState& st, std::vector<internal::CameraMount> mounts)
      : st_(st), mounts_(std::move(mounts)) {
    for (const auto& m : mounts_) {
      bs::CameraModel c;
      c.width = m.info.width;
      c.height = m.info.height;
      c.hfov_deg = m.info.nominal_hfov_deg;
      c.yaw_deg = m.info.nominal_yaw_deg;
      c.pitch_deg = m.pitch_deg;
      c.roll_deg = m.roll_deg;
      c.height_m = m.height_m;
      st_.nominal.push_back(c);
    }
  }
  Status open() override {
    if (!st_.session) {
      auto s = bs::Session::create(st_.settings, st_.nominal);
      if (!s) return s.error();
      st_.session = std::move(s).value();
    }
    if (st_.motion == "route")
      st_.walker =
          std::make_unique<bs::Walker>(st_.session->route(), bs::WalkerParams{}, st_.settings.seed);
    buffers_.clear();
    for (const auto& m : mounts_)
      buffers_.emplace_back(static_cast<size_t>(m.info.width) * m.info.height, uint8_t{0});
    last_t_ns_ = st_.clock->nowNs();
    count_ = 0;
    return {};
  }
  void close() override { buffers_.clear(); }
  size_t cameraCount() const override { return mounts_.size(); }
  const CameraInfo& info(size_t c) const override { return mounts_[c].info; }
  Status capture(FrameSet& out) override {
    if (!st_.session || buffers_.empty()) return makeError("sim cameras: capture before open");
    auto& ss = *st_.session;
    const int64_t t = st_.clock->nowNs();
    if (st_.walker) {  // walk the route up to the clock's time
      while (!st_.walker->state().done &&
             st_.walker->state().t_s + 0.05 < static_cast<double>(t) * 1e-9)
        st_.walker->step(0.05);
      ss.pose = st_.walker->state().pose;
      ss.yaw_rate_rad_s = st_.walker->state().yaw_rate_rad_s;
    }
    const double dt = count_ == 0 ? 0.0 : static_cast<double>(t - last_t_ns_) * 1e-9;
    out.frames.resize(mounts_.size());
    for (size_t c = 0; c < mounts_.size(); ++c) {
      const auto& cam = ss.trueRig()[c];
      uint8_t* buf = buffers_[c].data();
      const float gain = ss.sensor().nextGain(c, dt);
      ss.renderer().render(static_cast<int>(c), ss.pose, buf, cam.width, gain);
      const double pixel_angle = 2 * std::tan(cam.hfov_deg * M_PI / 360) / cam.width;
      ss.sensor().apply(c, buf, cam.width, cam.height, cam.width, ss.yaw_rate_rad_s, pixel_angle);
      Frame& f = out.frames[c];
      f.data = buf;
      f.width = cam.width;
      f.height = cam.height;
      f.stride_bytes = cam.width;
      f.t_ns = t;
      f.sequence = count_;
    }
    out.t_ns = t;
    out.index = count_++;
    last_t_ns_ = t;
    return {};
  }

 private:
  SimState& st_;
  std::vector<internal::CameraMount> mounts_;
  std::vector<std::vector<uint8_t>> buffers_;
  int64_t last_t_ns_ = 0;
  uint64_t count_ = 0;
};

class SimBelt final : public HapticBelt {
 public:
  SimBelt(SimState& st, std::vector<double> az) : st_(st), az_(std::move(az)) {
    st_.belt_now.assign(az_.size(), MotorPattern{});
  }
  Status open() override { return {}; }
  void close() override { (void)allOff(); }
  size_t motorCount() const override { return az_.size(); }
  double motorAzimuthDeg(size_t m) const override { return az_[m]; }
  Status set(size_t motor, const MotorPattern& p) override {
    if (motor >= az_.size())
      return makeError("sim belt: no motor " + std::to_string(motor) + " (has " +
                       std::to_string(az_.size()) + ")");
    if (!(p.intensity >= 0.0f && p.intensity <= 1.0f))
      return makeError("sim belt: intensity " + std::to_string(p.intensity) + " outside [0, 1]");
    st_.belt_log.push_back({st_.clock->nowNs(), static_cast<int>(motor), p});
    st_.belt_now[motor] = p;
    return {};
  }
  Status allOff() override {
    st_.belt_log.push_back({st_.clock->nowNs(), -1, MotorPattern{}});
    std::fill(st_.belt_now.begin(), st_.belt_now.end(), MotorPattern{});
    return {};
  }

 private:
  SimState& st_;
  std::vector<double> az_;
};

class SimAudio final : public AudioSink {
 public:
  explicit SimAudio(SimState& st) : st_(st) {}
  Status open() override { return {}; }
  void close() override {}
  Status play(const AudioCue& cue) override {
    if (cue.pan < -1.0f || cue.pan > 1.0f) return makeError("sim audio: pan outside [-1, 1]");
    st_.audio_log.push_back({st_.clock->nowNs(), cue});
    return {};
  }

 private:
  SimState& st_;
};

class SimButtons final : public Buttons {
 public:
  explicit SimButtons(SimState& st) : st_(st) {}
  Status open() override {
    for (const auto& p : st_.script)
      if (std::find(st_.button_names.begin(), st_.button_names.end(), p.button) ==
          st_.button_names.end())
        return makeError("sim buttons: script presses unknown button '" + p.button + "'");
    next_ = 0;
    return {};
  }
  void close() override {}
  size_t buttonCount() const override { return st_.button_names.size(); }
  const std::string& name(size_t b) const override { return st_.button_names[b]; }
  bool poll(ButtonEvent& out) override {
    if (!st_.injected.empty()) {
      out = st_.injected.front();
      st_.injected.erase(st_.injected.begin());
      return true;
    }
    const int64_t now = st_.clock->nowNs();
    if (next_ < st_.script.size() && static_cast<int64_t>(st_.script[next_].t_s * 1e9) <= now) {
      const auto& p = st_.script[next_++];
      out.button = static_cast<size_t>(
          std::find(st_.button_names.begin(), st_.button_names.end(), p.button) -
          st_.button_names.begin());
      out.kind = p.kind;
      out.t_ns = now;
      return true;
    }
    return false;
  }

 private:
  SimState& st_;
  size_t next_ = 0;
};

}  // namespace

}  // namespace bodynav::hal::sim

namespace bodynav::hal {

void registerSimBackends(Registry& r) {
  using namespace bodynav::hal::sim;
  r.addCameraRig("sim",
                 [](config::Reader& s, BuildContext& ctx) -> Result<std::unique_ptr<CameraRig>> {
                   auto& st = stateFor(ctx);
                   return std::unique_ptr<CameraRig>(
                       std::make_unique<SimCameraRig>(st, internal::readCameraMounts(s)));
                 });
  r.addBelt("sim", [](config::Reader& s, BuildContext& ctx) -> Result<std::unique_ptr<HapticBelt>> {
    auto& st = stateFor(ctx);
    return std::unique_ptr<HapticBelt>(
        std::make_unique<SimBelt>(st, internal::readMotorAzimuths(s)));
  });
  r.addAudio("sim", [](config::Reader&, BuildContext& ctx) -> Result<std::unique_ptr<AudioSink>> {
    return std::unique_ptr<AudioSink>(std::make_unique<SimAudio>(stateFor(ctx)));
  });
  r.addButtons("sim", [](config::Reader& s, BuildContext& ctx) -> Result<std::unique_ptr<Buttons>> {
    auto& st = stateFor(ctx);
    st.button_names = internal::readButtonNames(s);
    st.long_press_ms = s.number("long_press_ms", 100, 5000, 800);
    return std::unique_ptr<Buttons>(std::make_unique<SimButtons>(st));
  });
}

}  // namespace bodynav::hal
