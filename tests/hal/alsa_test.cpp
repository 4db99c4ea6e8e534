// The ALSA backend plays into ALSA's `file` PCM (over the `null` PCM): no sound card needed. The
// written samples are checked for pan, duration and timbre.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "bodynav/hal/board.h"

namespace bodynav::hal {
namespace {

namespace fs = std::filesystem;
constexpr int kRate = 48000;

struct Segment {
  size_t begin = 0, end = 0;
};

class AlsaFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bodynav-alsa-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    raw_ = dir_ / "out.raw";
    std::ofstream(dir_ / "asound.conf")
        << "pcm.bodynav_test {\n  type file\n  slave.pcm { type null }\n  file \"" << raw_.string()
        << "\"\n  format \"raw\"\n}\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  Board board(const std::string& voice) {
    auto b = Registry::instance().loadBoardFromString(
        "name: t\ncameras: {backend: null, devices: [{width: 64, height: 48}]}\n"
        "audio: {backend: alsa, device: bodynav_test, rate_hz: 48000, voice: " +
            voice + ", alsa_config: " + (dir_ / "asound.conf").string() + "}\n",
        "alsa-test");
    EXPECT_TRUE(b) << b.message();
    return std::move(b).value();
  }

  // Interleaved stereo samples written by the file plugin.
  std::vector<int16_t> samples() const {
    std::ifstream f(raw_, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    std::vector<int16_t> s(bytes.size() / 2);
    std::memcpy(s.data(), bytes.data(), s.size() * 2);
    return s;
  }

  // Sounding parts: separated by at least 20 ms of silence.
  static std::vector<Segment> segments(const std::vector<int16_t>& s) {
    std::vector<Segment> out;
    const size_t n = s.size() / 2, gap = kRate / 50;
    size_t quiet = gap;
    for (size_t i = 0; i < n; ++i) {
      const bool loud = std::abs(s[2 * i]) > 2 || std::abs(s[2 * i + 1]) > 2;
      if (loud) {
        if (quiet >= gap) out.push_back({i, i + 1});
        out.back().end = i + 1;
        quiet = 0;
      } else {
        ++quiet;
      }
    }
    return out;
  }

  static double rms(const std::vector<int16_t>& s, const Segment& g, int ch) {
    double acc = 0;
    for (size_t i = g.begin; i < g.end; ++i)
      acc += static_cast<double>(s[2 * i + ch]) * s[2 * i + ch];
    return std::sqrt(acc / static_cast<double>(g.end - g.begin));
  }

  // Amplitude of one frequency in the left+right mix (Goertzel).
  static double power(const std::vector<int16_t>& s, const Segment& g, double hz) {
    const double w = 2 * M_PI * hz / kRate, c = 2 * std::cos(w);
    double s1 = 0, s2 = 0;
    for (size_t i = g.begin; i < g.end; ++i) {
      const double x = static_cast<double>(s[2 * i]) + s[2 * i + 1];
      const double s0 = x + c * s1 - s2;
      s2 = s1;
      s1 = s0;
    }
    return std::sqrt(s1 * s1 + s2 * s2 - c * s1 * s2) / static_cast<double>(g.end - g.begin);
  }

  static double ms(const Segment& g) {
    return static_cast<double>(g.end - g.begin) * 1000.0 / kRate;
  }

  fs::path dir_, raw_;
};

AudioCue tone(float pan, float hz, uint16_t ms) {
  AudioCue c;
  c.pan = pan;
  c.frequency_hz = hz;
  c.duration_ms = ms;
  return c;
}

AudioCue gap(uint16_t ms) {
  AudioCue c;
  c.kind = AudioCue::Kind::Silence;
  c.duration_ms = ms;
  return c;
}

TEST_F(AlsaFileTest, TonesArePannedTimedAndFrontDiffersFromBack) {
  Board b = board("none");
  ASSERT_TRUE(b.audio->open());
  // Ahead and to the right, behind and to the left, straight ahead (navigator: 880 Hz ahead,
  // 440 Hz behind).
  for (const AudioCue& c : {tone(1.0f, 880, 200), gap(100), tone(-1.0f, 440, 300), gap(100),
                            tone(0.0f, 880, 100), gap(50)}) {
    ASSERT_TRUE(b.audio->play(c));
    // The queue keeps the four newest cues: give each time to play.
    std::this_thread::sleep_for(std::chrono::milliseconds(c.duration_ms + 30));
  }
  b.audio->close();
  const auto s = samples();
  const auto seg = segments(s);
  ASSERT_EQ(seg.size(), 3u) << s.size() / 2 << " frames written";
  EXPECT_NEAR(ms(seg[0]), 200, 2);
  EXPECT_NEAR(ms(seg[1]), 300, 2);
  EXPECT_NEAR(ms(seg[2]), 100, 2);
  // Pan: full right, full left, centre.
  EXPECT_LT(rms(s, seg[0], 0), 0.02 * rms(s, seg[0], 1));
  EXPECT_GT(rms(s, seg[0], 1), 10000);
  EXPECT_LT(rms(s, seg[1], 1), 0.02 * rms(s, seg[1], 0));
  EXPECT_NEAR(rms(s, seg[2], 0) / rms(s, seg[2], 1), 1.0, 0.02);
  // Timbre: ahead is a pure tone, behind carries its third harmonic.
  EXPECT_LT(power(s, seg[0], 3 * 880) / power(s, seg[0], 880), 0.02);
  EXPECT_GT(power(s, seg[1], 3 * 440) / power(s, seg[1], 440), 0.25);
}

TEST_F(AlsaFileTest, WordsWithoutSpeechAreDistinctMelodies) {
  Board b = board("none");
  ASSERT_TRUE(b.audio->open());
  AudioCue w;
  w.kind = AudioCue::Kind::Word;
  w.word = "arrived";
  ASSERT_TRUE(b.audio->play(w));
  b.audio->close();
  const auto s = samples();
  const auto seg = segments(s);
  ASSERT_EQ(seg.size(), 3u);  // three rising notes
  EXPECT_NEAR(ms(seg[2]), 200, 2);
  EXPECT_GT(power(s, seg[2], 1100), 5 * power(s, seg[0], 1100));
}

TEST_F(AlsaFileTest, WordsAreSpokenWithEspeakNg) {
  if (std::system("command -v espeak-ng >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "espeak-ng is not installed";
  Board b = board("espeak-ng");
  ASSERT_TRUE(b.audio->open());
  AudioCue w;
  w.kind = AudioCue::Kind::Word;
  w.word = "arrived";
  ASSERT_TRUE(b.audio->play(w));
  b.audio->close();
  const auto s = samples();
  const auto seg = segments(s);
  ASSERT_FALSE(seg.empty());
  const double total_ms = ms(Segment{seg.front().begin, seg.back().end});
  EXPECT_GT(total_ms, 250);  // a spoken word, not a beep
  EXPECT_LT(total_ms, 2000);
  EXPECT_NEAR(rms(s, Segment{seg.front().begin, seg.back().end}, 0),
              rms(s, Segment{seg.front().begin, seg.back().end}, 1), 1.0);  // centred
}

TEST_F(AlsaFileTest, MissingDeviceIsAClearError) {
  auto b = Registry::instance().loadBoardFromString(
      "name: t\ncameras: {backend: null, devices: [{width: 64, height: 48}]}\n"
      "audio: {backend: alsa, device: no_such_pcm, alsa_config: " +
          (dir_ / "asound.conf").string() + "}\n",
      "alsa-test");
  ASSERT_TRUE(b) << b.message();
  auto st = b->audio->open();
  ASSERT_FALSE(st);
  EXPECT_NE(st.message().find("cannot open PCM 'no_such_pcm'"), std::string::npos) << st.message();
}

}  // namespace
}  // namespace bodynav::hal
