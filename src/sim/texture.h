// Grey textures for the renderer: power-of-two tiles with a mip chain, made from real photographs
// (Debian's opencv-doc photos) or, where a photo is not installed, from a seeded procedural
// pattern.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bodynav/common/result.h"
#include "world.h"

namespace bodynav::sim {

struct MipLevel {
  int log2_size = 0;  // square, side 1 << log2_size
  std::vector<uint8_t> texels;
};

struct Texture {
  std::string name;
  std::string origin;  // "photo:<file>", "plain", "procedural:<kind>"
  double texels_per_m_u = 256, texels_per_m_v = 256;
  std::vector<MipLevel> mips;  // level 0 = full size
  bool fallback = false;       // the photo was missing
};

std::vector<std::string> textureSearchPath();

// Builds every texture of a world. Missing photos fall back to the procedural pattern (and are
// listed in `missing`); a photo that exists but cannot be read is an error.
Result<std::vector<Texture>> buildTextures(const World& w, std::vector<std::string>* missing);

}  // namespace bodynav::sim
