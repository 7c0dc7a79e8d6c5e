#pragma once
// Runs a fullscreen fragment program into a framebuffer: the shape of every image-space pass
// (edge field steps, resolve).

#include <epoxy/gl.h>

#include "delegate/gl_framebuffer.h"
#include "delegate/gl_program.h"

namespace hds {

class ImagePass {
 public:
  ImagePass();
  ~ImagePass();
  ImagePass(const ImagePass&) = delete;
  ImagePass& operator=(const ImagePass&) = delete;

  // Replace: the program's output replaces the target's pixels. Add: it is added to them (each
  // pixel's sum of one value and zeros is that value exactly).
  enum class Output { Replace, Add };
  // Binds `target`, disables depth testing, draws one covering triangle.
  void Run(const GlProgram& program, const GlFramebuffer& target,
           Output output = Output::Replace) const;
  // Binds `texture` to `unit` and points the program's sampler `name` at it.
  static void BindTexture(const GlProgram& program, const char* name, int unit, GLuint texture);

 private:
  GLuint emptyVao_ = 0;
};

}  // namespace hds
