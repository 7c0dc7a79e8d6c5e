#pragma once
// Textures read through OpenImageIO, with the mip chain and the CPU sampling of the reference
// evaluator. Conventions shared with the GPU path (upload `level(i).texels` as they are):
// - rows are stored bottom-up, so st = (0, 0) is the bottom-left corner (as primvars:st and GL);
// - values are linear floats; color maps stored as 8/16-bit integers are decoded from sRGB;
// - alpha is associated (premultiplied), as OpenImageIO reads it;
// - non-finite texels (NaN, Inf) are replaced by 0, with one warning per file.

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"

namespace hds {

// GL_NEAREST / GL_LINEAR sample level 0; Trilinear is GL_LINEAR_MIPMAP_LINEAR at `lod`.
enum class TextureFilter { Nearest, Bilinear, Trilinear };
// Repeat: st wraps (st = 1 is st = 0); Clamp: clamp to the edge texels.
enum class TextureWrap { Repeat, Clamp };
// Color: 8/16-bit integer files are decoded from sRGB (unless the file says it is linear),
// half/float files are taken as linear. Data: values as stored (strokes, offsets, masks).
enum class TextureRole { Color, Data };

struct TextureLevel {
  int width = 0;
  int height = 0;
  std::vector<float> texels;  // width * height * channels, rows bottom-up
};

class Texture {
 public:
  // Reads `path` (any format OpenImageIO reads: PNG, JPEG, TIFF, EXR, ...). A missing or
  // unreadable file is a warning of the strict class unreadable-texture in `diag` (the render
  // goes on without it; --strict fails) and nullopt.
  static std::optional<Texture> Load(const std::string& path, TextureRole role, Diagnostics& diag);
  // A texture from linear texels (rows bottom-up); builds the mip chain. Non-finite texels are
  // replaced by 0 (with a warning naming `name`).
  static Texture FromTexels(int width, int height, int channels, std::vector<float> texels,
                            Diagnostics* diag = nullptr, const std::string& name = "");

  int width() const { return levels_.empty() ? 0 : levels_[0].width; }
  int height() const { return levels_.empty() ? 0 : levels_[0].height; }
  int channels() const { return channels_; }
  int levelCount() const { return static_cast<int>(levels_.size()); }
  const TextureLevel& level(int i) const { return levels_[i]; }
  const std::string& path() const { return path_; }

  // Texel (x, y) of a level (y = 0 the bottom row) as RGBA: gray -> (g, g, g, 1), gray+alpha ->
  // (g, g, g, a), RGB -> (r, g, b, 1). Indices are clamped to the level.
  glm::vec4 Fetch(int level, int x, int y) const;
  // Texel centers lie at ((i + 0.5) / width, (j + 0.5) / height).
  glm::vec4 Sample(glm::vec2 st, TextureFilter filter, TextureWrap wrap, float lod = 0.0f) const;

 private:
  glm::vec4 SampleBilinear(int level, glm::vec2 st, TextureWrap wrap) const;
  void BuildMipChain();

  std::string path_;
  int channels_ = 0;
  std::vector<TextureLevel> levels_;
};

// Writes an image through OpenImageIO: `texels` linear-agnostic values stored as given, rows
// top-down (image order), `channels` 1-4 (4: unassociated alpha). The file format follows the
// extension; 8-bit for .png, half for .exr. Returns false and fills `diag` on failure.
bool WriteTextureImage(const std::string& path, int width, int height, int channels,
                       const std::vector<float>& texels, Diagnostics& diag);

}  // namespace hds
