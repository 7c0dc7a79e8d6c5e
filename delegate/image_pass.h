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

  // Binds `target`, disables depth testing and blending, draws one covering triangle.
  void Run(const GlProgram& program, const GlFramebuffer& target) const;
  // Binds `texture` to `unit` and points the program's sampler `name` at it.
  static void BindTexture(const GlProgram& program, const char* name, int unit, GLuint texture);

 private:
  GLuint emptyVao_ = 0;
};

}  // namespace hds
