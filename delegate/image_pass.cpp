#include "delegate/image_pass.h"

namespace hds {

ImagePass::ImagePass() { glCreateVertexArrays(1, &emptyVao_); }

ImagePass::~ImagePass() { glDeleteVertexArrays(1, &emptyVao_); }

void ImagePass::Run(const GlProgram& program, const GlFramebuffer& target) const {
  target.Bind();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  program.Use();
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

void ImagePass::BindTexture(const GlProgram& program, const char* name, int unit, GLuint texture) {
  glBindTextureUnit(GLuint(unit), texture);
  program.SetUniform(name, unit);
}

}  // namespace hds
