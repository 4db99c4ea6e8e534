#include "rig.h"

#include <fstream>
#include <random>

namespace bodynav::sim {

std::vector<CameraModel> drawRig(const std::vector<CameraModel>& nominal, uint64_t seed,
                                 const RigPerturbation& p) {
  std::mt19937_64 rng(seed ^ 0xB0D7A11ull);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<CameraModel> out;
  for (const auto& n : nominal) {
    CameraModel c = n;
    c.yaw_deg += p.yaw_deg * U(rng);
    c.pitch_deg += p.pitch_deg * U(rng);
    c.roll_deg += p.roll_deg * U(rng);
    c.hfov_deg *= 1.0 + p.hfov_frac * U(rng);
    c.height_m += p.height_m * U(rng);
    out.push_back(c);
  }
  return out;
}

Status writeRigTruth(const std::string& path, const std::vector<CameraModel>& truth,
                     const std::vector<CameraModel>& nominal, uint64_t seed) {
  std::ofstream f(path);
  if (!f) return makeError(path + ": cannot write");
  f << "# GROUND TRUTH of the simulated rig: evaluation only. The navigator never reads this "
       "file.\n";
  f << "ground_truth: true\n";
  f << "seed: " << seed << "\n";
  f << "cameras:\n";
  for (size_t i = 0; i < truth.size(); ++i) {
    const auto& c = truth[i];
    f << "  - {index: " << i << ", width: " << c.width << ", height: " << c.height
      << ", yaw_deg: " << c.yaw_deg << ", pitch_deg: " << c.pitch_deg
      << ", roll_deg: " << c.roll_deg << ", hfov_deg: " << c.hfov_deg
      << ", height_m: " << c.height_m << ", nominal_yaw_deg: " << nominal[i].yaw_deg
      << ", nominal_hfov_deg: " << nominal[i].hfov_deg << "}\n";
  }
  if (!f.flush()) return makeError(path + ": write failed");
  return {};
}

}  // namespace bodynav::sim
