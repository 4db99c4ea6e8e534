// The simulated rig is uncalibrated: each run draws the true mounting of every camera around the
// board file's nominal one. Only the simulator and the evaluation read the true values; nothing in
// src/core may (they are written to a file marked as ground truth).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bodynav/common/result.h"
#include "renderer.h"

namespace bodynav::sim {

struct RigPerturbation {
  double yaw_deg = 4.0;     // uniform ±
  double pitch_deg = 3.0;   // uniform ±
  double roll_deg = 2.0;    // uniform ±
  double hfov_frac = 0.05;  // uniform ± fraction of the nominal FOV
  double height_m = 0.04;   // uniform ±
};

std::vector<CameraModel> drawRig(const std::vector<CameraModel>& nominal, uint64_t seed,
                                 const RigPerturbation& p = {});

Status writeRigTruth(const std::string& path, const std::vector<CameraModel>& truth,
                     const std::vector<CameraModel>& nominal, uint64_t seed);

}  // namespace bodynav::sim
