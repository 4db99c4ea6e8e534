#include "rig_file.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>

#include "bodynav/common/config_reader.h"

namespace bodynav::app {

Result<core::RigModel> loadRigFile(const std::string& path) {
  core::RigModel rig;
  try {
    auto r = config::Reader::fromFile(path);
    r.choice("format", {"bodynav-rig-1"});
    rig.antisymmetry_error_deg = r.number("antisymmetry_error_deg", -1, 360, 0);
    rig.circular_error_deg = r.number("circular_error_deg", -1, 360, 0);
    rig.matches_used =
        static_cast<size_t>(r.integer("matches_used", 0, std::numeric_limits<long>::max(), 0));
    for (auto& c : r.sequence("cameras")) {
      core::CameraBearing b;
      b.theta_deg = c.number("theta_deg", -360, 360);
      b.k_deg_per_px = c.number("k_deg_per_px", -10, -1e-5);
      b.cx_px = c.number("cx_px", 0, 10000);
      b.width = static_cast<int>(c.integer("width", 16, 8192));
      b.height = static_cast<int>(c.integer("height", 16, 8192));
      if (c.has("lens_deg")) {  // absent: a linear model (rig files before the lens terms)
        const auto l = c.numbers("lens_deg", 4, -core::CameraBearing::kMaxLensDeg,
                                 core::CameraBearing::kMaxLensDeg);
        std::copy(l.begin(), l.end(), b.lens_deg);
      }
      rig.cameras.push_back(b);
    }
    if (rig.cameras.empty()) r.fail("cameras", "the list is empty");
    auto h = r.sequence("H_deg");
    if (h.size() != rig.cameras.size())
      r.fail("H_deg", "needs " + std::to_string(rig.cameras.size()) + " rows, has " +
                          std::to_string(h.size()));
    for (auto& row : h) {
      if (row.size() != rig.cameras.size())
        row.fail("", "row length differs from the camera count");
      std::vector<double> v;
      for (size_t j = 0; j < row.size(); ++j) v.push_back(row.element(j).asNumber(-1000, 360));
      rig.H.push_back(v);
    }
    r.finish();
  } catch (const config::ConfigError& e) {
    return makeError(e.what());
  }
  return rig;
}

Status saveRigFile(const std::string& path, const core::RigModel& rig) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) return makeError(tmp + ": cannot write");
    char buf[256];
    f << "# bodynav rig model, learned by `bodynav train` from turning in place.\n";
    f << "format: bodynav-rig-1\n";
    std::snprintf(buf, sizeof buf,
                  "antisymmetry_error_deg: %.3f\ncircular_error_deg: %.3f\nmatches_used: %zu\n",
                  rig.antisymmetry_error_deg, rig.circular_error_deg, rig.matches_used);
    f << buf << "cameras:\n";
    for (const auto& c : rig.cameras) {
      std::snprintf(buf, sizeof buf,
                    "  - {theta_deg: %.4f, k_deg_per_px: %.7f, cx_px: %.2f, width: %d, height: %d, "
                    "lens_deg: [%.4f, %.4f, %.4f, %.4f]}\n",
                    c.theta_deg, c.k_deg_per_px, c.cx_px, c.width, c.height, c.lens_deg[0],
                    c.lens_deg[1], c.lens_deg[2], c.lens_deg[3]);
      f << buf;
    }
    f << "H_deg:   # H[i][j]: rotation when a feature now on camera i matches one before on camera "
         "j\n";
    for (const auto& row : rig.H) {
      f << "  - [";
      for (size_t j = 0; j < row.size(); ++j) {
        std::snprintf(buf, sizeof buf, "%s%.2f", j ? ", " : "", row[j]);
        f << buf;
      }
      f << "]\n";
    }
    if (!f.flush()) return makeError(tmp + ": write failed (disk full?)");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) return makeError(path + ": cannot replace");
  return {};
}

}  // namespace bodynav::app
