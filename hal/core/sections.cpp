#include "bodynav/hal/internal/sections.h"

#include <cmath>

#include "bodynav/common/config_reader.h"

namespace bodynav::hal::internal {

std::vector<CameraMount> readCameraMounts(config::Reader& section) {
  return readCameraMounts(section, nullptr);
}

std::vector<CameraMount> readCameraMounts(
    config::Reader& section,
    const std::function<void(config::Reader& device, size_t index)>& extra) {
  std::vector<CameraMount> out;
  auto devices = section.sequence("devices");
  if (devices.empty() || devices.size() > 16)
    section.fail("devices", "needs 1 to 16 cameras, found " + std::to_string(devices.size()));
  for (size_t i = 0; i < devices.size(); ++i) {
    auto& d = devices[i];
    CameraMount m;
    m.info.name = d.string("name", "cam" + std::to_string(i));
    m.info.width = static_cast<int>(d.integer("width", 16, 8192));
    m.info.height = static_cast<int>(d.integer("height", 16, 8192));
    m.info.nominal_yaw_deg = d.number("yaw_deg", -180, 360, 0);
    m.info.nominal_hfov_deg = d.number("hfov_deg", 20, 200, 90);
    m.pitch_deg = d.number("pitch_deg", -60, 60, 0);
    m.roll_deg = d.number("roll_deg", -45, 45, 0);
    m.height_m = d.number("height_m", 0.3, 2.5, 1.4);
    if (extra) extra(d, i);
    out.push_back(m);
  }
  return out;
}

std::vector<double> readMotorAzimuths(config::Reader& section) {
  std::vector<double> az;
  if (section.has("azimuths_deg")) {
    auto list = section.sequence("azimuths_deg");
    if (list.size() < 2 || list.size() > 64)
      section.fail("azimuths_deg", "needs 2 to 64 motors, found " + std::to_string(list.size()));
    for (auto& e : list) az.push_back(e.asNumber(-180, 360));
    section.integer("motors", static_cast<long>(az.size()), static_cast<long>(az.size()), 0);
  } else {
    const long n = section.integer("motors", 2, 64);
    for (long i = 0; i < n; ++i)
      az.push_back(360.0 * static_cast<double>(i) / static_cast<double>(n));
  }
  for (auto& a : az) {
    a = std::fmod(a, 360.0);
    if (a > 180.0) a -= 360.0;
    if (a <= -180.0) a += 360.0;
  }
  return az;
}

std::vector<std::string> readButtonNames(config::Reader& section) {
  std::vector<std::string> names;
  auto list = section.sequence("names");
  if (list.empty() || list.size() > 16)
    section.fail("names", "needs 1 to 16 buttons, found " + std::to_string(list.size()));
  for (auto& e : list) names.push_back(e.asString());
  return names;
}

}  // namespace bodynav::hal::internal
