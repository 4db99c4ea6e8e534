// Draws a world's floor plan with paths and places to a PNG (for people looking at a run).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bodynav/common/result.h"
#include "world.h"

namespace bodynav::sim {

struct PlanPath {
  std::vector<Vec2> points;
  uint8_t r = 220, g = 40, b = 40;
  int thickness = 2;
  std::string label;
};

struct PlanMarker {
  Vec2 at;
  std::string label;
  uint8_t r = 30, g = 90, b = 200;
};

Status drawPlan(const World& w, const std::vector<PlanPath>& paths,
                const std::vector<PlanMarker>& markers, const std::string& png_path,
                int max_side_px = 1400);

}  // namespace bodynav::sim
