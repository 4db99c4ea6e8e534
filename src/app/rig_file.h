// The trained rig file (RIG.yaml): what `bodynav train` learns and the navigator loads.
#pragma once

#include <string>

#include "bodynav/common/result.h"
#include "core/rig_model.h"

namespace bodynav::app {

Result<core::RigModel> loadRigFile(const std::string& path);
Status saveRigFile(const std::string& path, const core::RigModel& rig);

}  // namespace bodynav::app
