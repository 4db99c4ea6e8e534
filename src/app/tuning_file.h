// Loading and validating tuning files (config/*.yaml) into core::Tuning.
#pragma once

#include <string>

#include "bodynav/common/result.h"
#include "core/tuning.h"

namespace bodynav::app {

Result<core::Tuning> loadTuning(const std::string& path);
Result<core::Tuning> loadTuningFromString(const std::string& yaml, const std::string& name);

// Finds a shipped file (board/NAME.yaml, config/NAME.yaml) by name or takes a path.
Result<std::string> findShipped(const std::string& kind, const std::string& name_or_path);

}  // namespace bodynav::app
