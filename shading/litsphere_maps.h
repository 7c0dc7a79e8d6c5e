#pragma once
// Procedurally "painted" lit-sphere maps and brush-stroke textures in the styles of thesis
// Fig. 6.19 - 6.22 (minimal, illustrative, metallic), shipped in stages/maps/. A map's center
// (r = 0) faces the light, its rim (r = 1) faces away; θ is the angle in the light view (Eq. 6.3).

#include <string>
#include <vector>

#include "base/diagnostics.h"

namespace hds {

struct GeneratedImage {
  std::string fileName;  // "litsphere_minimal.png", ...
  int width = 0;
  int height = 0;
  int channels = 0;           // 3 (diffuse, RGB), 4 (specular, straight alpha) or 1 (strokes)
  std::vector<float> pixels;  // image rows top-down, display (sRGB-encoded) values in [0, 1]
};

// Every shipped map at `size` × `size`: litsphere_{minimal,illustrative,metallic}.png (diffuse),
// litsphere_{illustrative,metallic}_specular.png (RGBA), stroke_hatch.png and
// stroke_crosshatch.png (gray; 0.5 = no offset). Deterministic.
std::vector<GeneratedImage> GenerateShippedMaps(int size = 256);

// Writes GenerateShippedMaps(size) as 8-bit PNGs into `dir` (which must exist).
bool WriteShippedMaps(const std::string& dir, int size, Diagnostics& diag);

}  // namespace hds
