// Audio cues through libasound: a stereo-panned tone whose pan follows the direction and whose
// timbre tells front from back, and spoken words through espeak-ng when it is installed.
//
// Board file section:
//   audio: {backend: alsa, device: default, rate_hz: 48000, latency_ms: 80,
//           alsa_config: FILE (optional: a config that defines `device`), voice:
//           auto|espeak-ng|none}
// play() only queues the cue; a playback thread synthesises it into a buffer allocated at open()
// and writes it, so the navigation loop never waits for the sound card.
#include <alsa/asoundlib.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

#include "bodynav/common/config_reader.h"
#include "bodynav/hal/board.h"

namespace bodynav::hal {
namespace {

struct AlsaSettings {
  std::string device = "default";
  std::string alsa_config;  // empty: the system's configuration
  int rate_hz = 48000;
  int latency_ms = 80;
  std::string voice = "auto";
};

constexpr size_t kQueueDepth = 4;
constexpr int kMaxToneMs = 3000;

bool onPath(const std::string& exe) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p(path);
  size_t start = 0;
  while (start <= p.size()) {
    const size_t end = p.find(':', start);
    const std::string dir =
        p.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!dir.empty() && access((dir + "/" + exe).c_str(), X_OK) == 0) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

class AlsaAudio final : public AudioSink {
 public:
  explicit AlsaAudio(AlsaSettings s) : s_(std::move(s)) {}
  ~AlsaAudio() override { close(); }

  Status open() override {
    close();
    int err = 0;
    if (!s_.alsa_config.empty()) {
      snd_config_t* top = nullptr;
      snd_input_t* in = nullptr;
      if ((err = snd_config_top(&top)) < 0 ||
          (err = snd_input_stdio_open(&in, s_.alsa_config.c_str(), "r")) < 0)
        return fail("cannot read ALSA config " + s_.alsa_config, err, top);
      err = snd_config_load(top, in);
      snd_input_close(in);
      if (err < 0) return fail("cannot parse ALSA config " + s_.alsa_config, err, top);
      err = snd_pcm_open_lconf(&pcm_, s_.device.c_str(), SND_PCM_STREAM_PLAYBACK, 0, top);
      snd_config_delete(top);
    } else {
      err = snd_pcm_open(&pcm_, s_.device.c_str(), SND_PCM_STREAM_PLAYBACK, 0);
    }
    if (err < 0) {
      pcm_ = nullptr;
      return fail("cannot open PCM '" + s_.device + "'", err);
    }
    err = snd_pcm_set_params(pcm_, SND_PCM_FORMAT_S16_LE, SND_PCM_ACCESS_RW_INTERLEAVED, 2,
                             static_cast<unsigned>(s_.rate_hz), 1,
                             static_cast<unsigned>(s_.latency_ms) * 1000);
    if (err < 0) {
      close();
      return fail(
          "PCM '" + s_.device + "' refuses S16_LE stereo at " + std::to_string(s_.rate_hz) + " Hz",
          err);
    }
    buffer_.assign(static_cast<size_t>(s_.rate_hz) * kMaxToneMs / 1000 * 2, 0);
    speak_ = s_.voice == "espeak-ng" || (s_.voice == "auto" && onPath("espeak-ng"));
    stop_ = false;
    thread_ = std::thread([this] { run(); });
    return {};
  }

  void close() override {
    if (thread_.joinable()) {
      {
        std::lock_guard lk(mu_);
        stop_ = true;
      }
      cv_.notify_all();
      thread_.join();
    }
    if (pcm_) {
      snd_pcm_drain(pcm_);
      snd_pcm_close(pcm_);
    }
    pcm_ = nullptr;
  }

  Status play(const AudioCue& cue) override {
    if (!pcm_) return makeError("alsa audio: play before open");
    std::lock_guard lk(mu_);
    if (!error_.empty()) return makeError("alsa audio: " + error_);
    // A cue is only useful now: when the card falls behind, the oldest waiting cue goes.
    if (queue_.size() >= kQueueDepth) queue_.pop_front();
    queue_.push_back(cue);
    cv_.notify_all();
    return {};
  }

 private:
  Status fail(const std::string& what, int err, snd_config_t* cfg = nullptr) {
    if (cfg) snd_config_delete(cfg);
    return makeError("alsa audio: " + what + ": " + snd_strerror(err));
  }

  void run() {
    for (;;) {
      AudioCue cue;
      {
        std::unique_lock lk(mu_);
        cv_.wait(lk, [&] { return stop_ || !queue_.empty(); });
        if (queue_.empty()) return;  // stopping, nothing left
        cue = queue_.front();
        queue_.pop_front();
      }
      size_t frames = 0;
      if (cue.kind == AudioCue::Kind::Word && speak_ && speakInto(cue, frames)) {
      } else if (cue.kind == AudioCue::Kind::Word) {
        frames = wordTones(cue);
      } else if (cue.kind == AudioCue::Kind::Silence) {
        frames = silence(0, cue.duration_ms);
      } else {
        frames = tone(cue, 0, cue.duration_ms, cue.frequency_hz, cue.pan);
      }
      write(frames);
    }
  }

  // A tone into buffer_ from frame `at`: constant-power pan, 8 ms fades against clicks. Tones at
  // or above 600 Hz (the navigator's "ahead") are pure; lower ones ("behind") carry odd harmonics,
  // so front and back differ in timbre as well as pitch.
  size_t tone(const AudioCue& cue, size_t at, int duration_ms, float freq, float pan) {
    const size_t cap = buffer_.size() / 2;
    const size_t n =
        std::min(cap - std::min(at, cap),
                 static_cast<size_t>(s_.rate_hz) *
                     static_cast<size_t>(std::clamp(duration_ms, 0, kMaxToneMs)) / 1000);
    const double angle = (std::clamp(pan, -1.0f, 1.0f) + 1.0) * M_PI / 4;
    const double gl = std::cos(angle), gr = std::sin(angle);
    const double vol = std::clamp(cue.volume, 0.0f, 1.0f) * 30000.0;
    const bool rich = freq < 600.0f;
    const size_t fade = static_cast<size_t>(s_.rate_hz) * 8 / 1000;
    for (size_t i = 0; i < n; ++i) {
      const double ph = 2 * M_PI * freq * static_cast<double>(i) / s_.rate_hz;
      double v =
          rich ? (std::sin(ph) + std::sin(3 * ph) / 3 + std::sin(5 * ph) / 5) / 1.2 : std::sin(ph);
      const double env =
          std::min({1.0, static_cast<double>(i) / fade, static_cast<double>(n - i) / fade});
      v *= vol * env;
      buffer_[2 * (at + i)] = static_cast<int16_t>(v * gl);
      buffer_[2 * (at + i) + 1] = static_cast<int16_t>(v * gr);
    }
    return at + n;
  }

  // Without a speech synthesiser each word is a short, distinct melody.
  size_t wordTones(const AudioCue& cue) {
    struct Note {
      float hz;
      int ms;
    };
    std::vector<Note> notes;
    if (cue.word == "arrived")
      notes = {{660, 120}, {880, 120}, {1100, 200}};
    else if (cue.word == "lost")
      notes = {{880, 150}, {440, 300}};
    else if (cue.word == "turn left" || cue.word == "left")
      notes = {{700, 100}, {700, 100}};
    else if (cue.word == "turn right" || cue.word == "right")
      notes = {{900, 100}, {900, 100}};
    else
      notes = {{750, 150}};
    size_t at = 0;
    for (const auto& nt : notes) {
      at = tone(cue, at, nt.ms, nt.hz, cue.pan);
      at = silence(at, 40);
    }
    return at;
  }

  size_t silence(size_t at, int ms) {
    const size_t n = std::min(buffer_.size() / 2 - std::min(at, buffer_.size() / 2),
                              static_cast<size_t>(s_.rate_hz) * static_cast<size_t>(ms) / 1000);
    std::fill(buffer_.begin() + static_cast<long>(2 * at),
              buffer_.begin() + static_cast<long>(2 * (at + n)), 0);
    return at + n;
  }

  // espeak-ng writes a WAV (mono, 16 bit, its own rate) to stdout; resampled into buffer_.
  bool speakInto(const AudioCue& cue, size_t& frames) {
    std::string word;
    for (char c : cue.word)
      if (std::isalnum(static_cast<unsigned char>(c)) || c == ' ')
        word += c;  // no shell quoting issues
    if (word.empty()) return false;
    FILE* p = popen(("espeak-ng --stdout -s 170 '" + word + "' 2>/dev/null").c_str(), "r");
    if (!p) return false;
    std::vector<uint8_t> wav;
    uint8_t chunk[4096];
    size_t got;
    while ((got = fread(chunk, 1, sizeof chunk, p)) > 0) wav.insert(wav.end(), chunk, chunk + got);
    if (pclose(p) != 0 || wav.size() < 44 || std::memcmp(wav.data(), "RIFF", 4) != 0) return false;
    uint32_t rate = 0;
    uint16_t channels = 0, bits = 0;
    std::memcpy(&channels, &wav[22], 2);
    std::memcpy(&rate, &wav[24], 4);
    std::memcpy(&bits, &wav[34], 2);
    if (bits != 16 || channels != 1 || rate == 0) return false;
    const size_t n_in = (wav.size() - 44) / 2;
    const auto* in = reinterpret_cast<const int16_t*>(wav.data() + 44);
    const size_t n_out =
        std::min(buffer_.size() / 2, n_in * static_cast<size_t>(s_.rate_hz) / rate);
    const double gain = std::clamp(cue.volume, 0.0f, 1.0f) / 0.7;
    for (size_t i = 0; i < n_out; ++i) {
      const size_t j = std::min(n_in - 1, i * rate / static_cast<size_t>(s_.rate_hz));
      const auto v = static_cast<int16_t>(std::clamp(in[j] * gain, -32767.0, 32767.0));
      buffer_[2 * i] = buffer_[2 * i + 1] = v;
    }
    frames = n_out;
    return true;
  }

  void write(size_t frames) {
    size_t done = 0;
    while (done < frames) {
      snd_pcm_sframes_t w = snd_pcm_writei(pcm_, &buffer_[2 * done], frames - done);
      if (w < 0) w = snd_pcm_recover(pcm_, static_cast<int>(w), 1);
      if (w < 0) {
        std::lock_guard lk(mu_);
        error_ = std::string("write failed: ") + snd_strerror(static_cast<int>(w));
        return;
      }
      done += static_cast<size_t>(w);
    }
  }

  AlsaSettings s_;
  snd_pcm_t* pcm_ = nullptr;
  std::vector<int16_t> buffer_;  // interleaved stereo, allocated at open()
  bool speak_ = false;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<AudioCue> queue_;
  bool stop_ = false;
  std::string error_;
  std::thread thread_;
};

}  // namespace

void registerAlsaBackends(Registry& r) {
  r.addAudio("alsa", [](config::Reader& s, BuildContext&) -> Result<std::unique_ptr<AudioSink>> {
    AlsaSettings a;
    a.device = s.string("device", "default");
    a.alsa_config = s.string("alsa_config", "");
    a.rate_hz = static_cast<int>(s.integer("rate_hz", 8000, 192000, 48000));
    a.latency_ms = static_cast<int>(s.integer("latency_ms", 5, 1000, 80));
    a.voice = s.choice("voice", {"auto", "espeak-ng", "none"}, "auto");
    if (!a.alsa_config.empty() && access(a.alsa_config.c_str(), R_OK) != 0)
      s.fail("alsa_config", "cannot read '" + a.alsa_config + "'");
    return std::unique_ptr<AudioSink>(std::make_unique<AlsaAudio>(std::move(a)));
  });
}

}  // namespace bodynav::hal
