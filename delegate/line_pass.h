#pragma once
// Ink lines (docs/lines.md): from the g-buffer's depth, normal, material and prim ids, the lines
// every material draws (outlines, creases, material, object and intersection lines), drawn over
// the shaded colour, anti-aliased at one sample per pixel. Two fullscreen steps inside the
// rectangle the line materials can reach: the seeds (each pixel's right and top pixel edge: the
// line on it, if any, and its owner's width) and the lines (each pixel takes the seed edge that
// covers it most). Runs only when a drawn material has lines.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "delegate/edge_field_bounds.h"
#include "delegate/gl_framebuffer.h"
#include "delegate/image_pass.h"
#include "delegate/shader_cache.h"
#include "shading/glsl_cpp.h"

namespace hds {

struct LinePassInputs {
  GLuint geometry = 0, material = 0, prim = 0;  // the g-buffer's attachments
  // Each material slot's style; slot i is the g-buffer's material id i (0: no material).
  std::vector<sl::LineStyle> styles;
  glm::mat4 projection = glm::mat4(1.0f);
  glm::mat4 viewRotation = glm::mat4(1.0f);
  bool orthographic = false;
  std::vector<sl::ShadingLight> lights;  // eye-relative
  float widestLine = 0.0f;               // pixels at the target's resolution
  PixelRect rect;                        // the pixels lines can cover (window coordinates)
  int linesLocation = -1;                // the target's lines AOV attachment, -1: none
};

class LinePass {
 public:
  // Draws the lines into color attachment 0 of `target` (and the lines AOV: coverage, type),
  // inside inputs.rect. Background pixels there are rewritten (a relit frame keeps no ink of
  // the last one). False with `error` when a program fails.
  bool Run(ShaderCache& shaders, const ImagePass& image, const GlFramebuffer& target,
           const LinePassInputs& inputs, std::string* error);

 private:
  bool Ensure(GlFramebuffer& fb, int width, int height, GLenum format, std::string* error);
  void UploadStyles(const std::vector<sl::LineStyle>& styles);

  GlFramebuffer seeds_;        // RGBA32F: right edge (code, width), top edge (code, width)
  GlFramebuffer colorSource_;  // the shaded colour the lines are drawn over
  GlFramebuffer styles_;       // RGBA32F kLineStyleTexels × slots (a texture, never drawn)
  PixelRect lastRect_;
};

}  // namespace hds
