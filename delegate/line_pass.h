#pragma once
// Ink lines (docs/lines.md): from the g-buffer's depth, normal, material and prim ids, the lines
// every material draws (outlines, creases, material, object and intersection lines), drawn over
// the shaded colour, anti-aliased at one sample per pixel. Fullscreen steps inside the rectangle
// the line materials can reach: candidates (pixels that may have a line on an edge), seeds (each
// candidate's right and top pixel edge: the line on it, if any, and its owner's width), tiles (a
// seed within reach) and lines (each pixel takes the seed edge that covers it most). Each step
// shades only where it can find something, selected by the stencil (see Run). Runs only when a
// drawn material has lines.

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
  GLuint geometry = 0;  // the g-buffer: view normal and depth
  GLuint ids = 0;       // material id, prim id
  // Each material slot's style; slot i is the g-buffer's material id i (0: no material).
  std::vector<sl::LineStyle> styles;
  glm::mat4 projection = glm::mat4(1.0f);
  glm::mat4 viewRotation = glm::mat4(1.0f);
  bool orthographic = false;
  std::vector<sl::ShadingLight> lights;  // eye-relative
  float widestLine = 0.0f;               // pixels at the target's resolution
  float creaseCos = -2.0f;  // the largest cos(creaseAngle) of the styles drawing creases
  PixelRect rect;           // the pixels lines can cover (window coordinates)
  int linesLocation = -1;   // the target's lines AOV attachment, -1: none
  // A relit frame: the target's background (stencil 0) still holds the last frame's ink.
  bool relit = false;
};

class LinePass {
 public:
  // Draws the lines into color attachment 0 of `target` (and the lines AOV: coverage, type),
  // inside inputs.rect. False with `error` when a program fails.
  bool Run(ShaderCache& shaders, const ImagePass& image, const GlFramebuffer& target,
           const LinePassInputs& inputs, std::string* error);

 private:
  static void BindGeometry(const GlProgram& program, const LinePassInputs& in);
  void UploadStyles(const std::vector<sl::LineStyle>& styles);

  // The steps' target: seeds (RGBA16F: right edge code and width, top edge code and width), the
  // colour with the ink, the lines AOV; its stencil selects the pixels each step shades.
  GlFramebuffer work_;
  GlFramebuffer tiles_;   // R8: a line reaches the tile
  GlFramebuffer styles_;  // RGBA32F kLineStyleTexels × slots (a texture, never drawn)
  PixelRect lastRect_;
};

}  // namespace hds
