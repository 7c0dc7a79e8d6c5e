#pragma once
// The image-space edge field (thesis 5.6.1): from the g-buffer's depth, normal and material
// id, the distance d_E of every pixel to the nearest dissimilar pixel (Eq. 5.9), up to the
// widest field any material asks for; each material's shader turns it into
// E = max(0, 1 - d_E / w) with its own width (Eq. 5.10). Two methods: the thesis's sparse
// sampling with M samples, and an exact separable distance transform over the dissimilarity
// seeds (pixels with a dissimilar 4-neighbour), windowed to the width. The exact method runs as
// three compute sweeps (seeds as bit words, row distances by bit search, columns with the
// window in registers: O(1) reads per pixel); its plain fragment passes (every neighbour, every
// window position) are the reference they must match. Every pass runs only inside the rectangle
// the edge materials can cover, grown by the field's reach; the rest of the field is cleared
// to "nothing in reach".

#include <string>

#include "delegate/edge_field_bounds.h"
#include "delegate/gl_framebuffer.h"
#include "delegate/image_pass.h"
#include "delegate/render_request.h"
#include "delegate/shader_cache.h"
#include "scene/render_settings_data.h"

namespace hds {

class EdgeFieldPass {
 public:
  // geometry: RGBA32F (view normal, view depth); material: R32F (id, -1 = background).
  // Leaves d_E (R32F, pixels; widthPixels + 1 where nothing is in reach, ceil(widthPixels) + 1
  // for the exact method) in distance(). The sparse method skips background pixels (no material
  // reads d_E there): widthPixels + 1. `needed`: the pixels whose d_E is read (window
  // coordinates; EdgeMaterialRect). d_E is the whole-frame field's exactly inside `needed` grown
  // by ceil(widthPixels) + 1 (so every pixel of the band, background included, around what is
  // read), "nothing in reach" outside. `shortcuts` false: the exact method runs its plain passes
  // (the reference the sweeps must match; also taken for fields wider than the sweeps compile
  // for). Returns false with `error` when a program fails.
  bool Run(ShaderCache& shaders, const ImagePass& image, GLuint geometry, GLuint material,
           int width, int height, float widthPixels, const PixelRect& needed, bool shortcuts,
           const EdgeFieldSettings& settings, EdgeFieldMethod method, int samples,
           std::string* error);
  GLuint distance() const { return field_.ColorTexture(0); }
  const GlFramebuffer& distanceTarget() const { return field_; }
  // The rectangle the last Run computed d_E in (window coordinates).
  const PixelRect& fieldRect() const { return fieldRect_; }
  // Names of the GPU passes the last Run executed.
  const std::vector<std::string>& passNames() const { return passNames_; }

 private:
  void ClearField(float value);
  bool RunFast(ShaderCache& shaders, GLuint geometry, GLuint material, int width, int height,
               int radius, const PixelRect& rowRect, const PixelRect& seedRect,
               const EdgeFieldSettings& settings, std::string* error);
  GlFramebuffer seeds_, rows_, field_;  // the plain passes (R32F) and d_E
  GlFramebuffer seedWords_, rowWords_;  // the sweeps: R32UI seed bits, R16UI row distances
  std::vector<std::string> passNames_;
  PixelRect fieldRect_;
  // field_ holds keptValue_ everywhere outside keptRect_ (when fieldValid_).
  bool fieldValid_ = false;
  float keptValue_ = 0.0f;
  PixelRect keptRect_;
};

}  // namespace hds
