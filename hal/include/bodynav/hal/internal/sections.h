// Board-file sections common to several backends (camera lists, motor azimuths, button names).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "bodynav/hal/camera.h"

namespace bodynav::config {
class Reader;
}

namespace bodynav::hal::internal {

struct CameraMount {
  CameraInfo info;
  double pitch_deg = 0;
  double roll_deg = 0;
  double height_m = 1.4;
};

// cameras.devices: [{name, width, height, yaw_deg, hfov_deg, pitch_deg, roll_deg, height_m}, ...]
std::vector<CameraMount> readCameraMounts(config::Reader& section);
// The same, handing each device's reader to `extra` for the backend's own keys (device path, ...).
std::vector<CameraMount> readCameraMounts(
    config::Reader& section,
    const std::function<void(config::Reader& device, size_t index)>& extra);
// belt.motors (count, evenly spaced from 0°) or belt.azimuths_deg (list).
std::vector<double> readMotorAzimuths(config::Reader& section);
// buttons.names: [record, mark, home]
std::vector<std::string> readButtonNames(config::Reader& section);

}  // namespace bodynav::hal::internal
