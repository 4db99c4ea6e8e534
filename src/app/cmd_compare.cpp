// bodynav compare: similarity and horizontal shift (and, with a rig model, rotation) between two
// single images of about the same place.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "args.h"
#include "commands.h"
#include "core/features.h"
#include "core/shift.h"
#include "core/tuning.h"
#include "rig_file.h"

namespace fs = std::filesystem;

namespace bodynav::app {

namespace {

const char* kCompareHelp =
    "usage: bodynav compare A.png B.png [--rig RIG.yaml] [--features orb|sift]\n"
    "                       [--max-features N]\n"
    "Compares two images of (about) the same place and prints one JSON object:\n"
    "  {\"matches\": N, \"similarity\": PSI, \"shift_px\": DX, \"rotation_deg\": DEG,\n"
    "   \"votes\": V, \"shift_matches\": M, \"confidence\": C, \"ms\": T}\n"
    "  matches      ratio-test matches (those PSI is the mean descriptor distance of)\n"
    "  similarity   PSI, lower = more alike (Hamming for orb, L2 for sift); null when fewer\n"
    "               than 12 matches (the views are unrelated)\n"
    "  shift_px     horizontal displacement of B's content relative to A (> 0: moved right),\n"
    "               a histogram vote over mutual matches plus a sub-pixel mean in the peak;\n"
    "               null when fewer than 3 matches agree\n"
    "  rotation_deg null without --rig; with it, camera 0's bearing change over shift_px about\n"
    "               its centre (-k_deg_per_px * shift_px for a linear model; degrees, > 0 =\n"
    "               the wearer turned left), the shift scaled when the image width differs\n"
    "               from camera 0's trained width\n"
    "  votes        matches inside the winning peak; confidence: in [0, 1], near 0 when the\n"
    "               vote has no clear winner; shift_matches: the mutual matches that voted;\n"
    "               ms: time to load, extract, match and vote (process start not included)\n"
    "Images may be of any size, colour or grey (they are converted to grey). Features: upright\n"
    "(no orientation) ORB by default, or upright SIFT (slower); N per image (default 1600).\n";

Result<cv::Mat> loadGrey(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return makeError(path + ": no such file");
  if (fs::is_directory(path, ec)) return makeError(path + ": is a folder, not an image");
  cv::Mat m;
  {
    // The image libraries print their own complaints (libpng, libjpeg) to stderr; keep them out,
    // so that an error stays one line of ours.
    const int saved = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved >= 0 && null >= 0) ::dup2(null, STDERR_FILENO);
    try {
      m = cv::imread(path, cv::IMREAD_GRAYSCALE);
    } catch (const cv::Exception&) {
      m.release();
    }
    if (saved >= 0 && null >= 0) ::dup2(saved, STDERR_FILENO);
    if (null >= 0) ::close(null);
    if (saved >= 0) ::close(saved);
  }
  if (m.empty()) return makeError(path + ": cannot read the image (not an image file?)");
  if (m.cols < 16 || m.rows < 16)
    return makeError(path + ": image too small (" + std::to_string(m.cols) + "x" +
                     std::to_string(m.rows) + ", need at least 16x16)");
  return m;
}

void printNumber(const char* key, bool ok, double v, const char* fmt, bool last = false) {
  std::printf("\"%s\": ", key);
  if (ok && std::isfinite(v))
    std::printf(fmt, v);
  else
    std::printf("null");
  std::printf(last ? "" : ", ");
}

}  // namespace

int cmdCompare(int argc, char** argv, int first) {
  auto args = Args::parse(argc, argv, first, {"rig", "features", "max-features"}, {"help"});
  if (!args) return fail(args.message());
  const Args& a = args.value();
  if (a.has("help")) {
    std::fputs(kCompareHelp, stdout);
    return 0;
  }
  if (a.positional().size() != 2)
    return fail("compare needs two images, A and B (see bodynav compare --help)");
  const std::string type = a.get("features", "orb");
  if (type != "orb" && type != "sift")
    return fail("--features: '" + type + "' is not one of orb, sift");
  size_t per_image = 1600;
  if (a.has("max-features")) {
    auto n = parseInteger("--max-features", a.get("max-features"), 16, 100000);
    if (!n) return fail(n.message());
    per_image = static_cast<size_t>(n.value());
  }

  core::RigModel rig;
  if (a.has("rig")) {
    auto r = loadRigFile(a.get("rig"));
    if (!r) return fail(r.message());
    rig = std::move(r).value();
    if (!rig.valid() || rig.cameras[0].k_deg_per_px == 0)
      return fail(a.get("rig") + ": camera 0 has no pixel-to-bearing model");
  }

  const auto t0 = std::chrono::steady_clock::now();
  auto ia = loadGrey(a.positional()[0]);
  if (!ia) return fail(ia.message());
  auto ib = loadGrey(a.positional()[1]);
  if (!ib) return fail(ib.message());
  const cv::Mat& ga = ia.value();
  const cv::Mat& gb = ib.value();

  // Upright features (a worn or driven camera hardly rolls); ORB with a larger patch than the
  // navigator's default: both matter across seasons (see scripts/eval-stromovka.sh).
  core::ExtractorOptions eo;
  eo.upright = true;
  if (type == "orb") {
    eo.patch_px = 48;
    eo.fast_threshold = 20;
  }
  auto extractor = core::makeExtractor(type, per_image, eo);
  core::FeatureSet fa(extractor->kind(), per_image), fb(extractor->kind(), per_image);
  extractor->extract(ga.data, ga.cols, ga.rows, static_cast<int>(ga.step), 0, fa);
  extractor->extract(gb.data, gb.cols, gb.rows, static_cast<int>(gb.step), 0, fb);

  // Ψ as the navigator computes it: ratio-test matches.
  const core::Tuning tuning;
  std::vector<core::Match> ratio_matches;
  core::matchFeatures(fa, fb, static_cast<float>(tuning.features.ratio), ratio_matches);
  const core::Similarity sim = core::similarity(ratio_matches, tuning.features.min_matches);

  // The shift: mutual matches within a vertical band, voted over horizontal offsets.
  const int height = std::max(ga.rows, gb.rows);
  const int width = std::max(ga.cols, gb.cols);
  core::ShiftMatchParams mp;
  mp.max_abs_dy = std::max(8.0f, 0.16f * static_cast<float>(height));
  if (type == "orb") mp.max_distance = 80;
  if (type == "sift") mp.ratio = 0.95f;
  std::vector<core::Match> shift_matches;
  core::matchForShift(fa, fb, mp, shift_matches);
  core::ShiftParams sp;
  sp.bin_px = std::max(4.0f, static_cast<float>(width) / 50.0f);
  sp.max_abs_dy = mp.max_abs_dy;
  const core::ShiftEstimate est = core::estimateShift(fa, fb, shift_matches, sp);

  double rotation = NAN;
  if (rig.valid() && est.valid) {
    const core::CameraBearing& c0 = rig.cameras[0];
    // The content shifted about the image centre: the bearing change across that span there
    // (the lens terms included), scaled when the image is not the rig's size.
    const double scale = c0.width > 0 ? static_cast<double>(c0.width) / ga.cols : 1.0;
    const double half = 0.5 * est.shift_px * scale;
    rotation = c0.bearingDeg(c0.cx_px - half) - c0.bearingDeg(c0.cx_px + half);
  }

  std::printf("{\"matches\": %d, ", sim.matches);
  printNumber("similarity", true, sim.psi, "%.3f");
  printNumber("shift_px", est.valid, est.shift_px, "%.2f");
  printNumber("rotation_deg", rig.valid() && est.valid, rotation, "%.3f");
  std::printf("\"votes\": %d, \"shift_matches\": %zu, ", est.votes, shift_matches.size());
  printNumber("confidence", true, est.confidence, "%.3f");
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  printNumber("ms", true, ms, "%.1f", true);
  std::printf("}\n");
  return 0;
}

}  // namespace bodynav::app
