#include "delegate/gpu_texture.h"

#include <algorithm>

namespace hds {

GpuTexture::GpuTexture(const Texture& texture, GpuFilter filter, bool repeat) {
  glCreateTextures(GL_TEXTURE_2D, 1, &id_);
  const int levels = std::max(1, texture.levelCount());
  glTextureStorage2D(id_, levels, GL_RGBA32F, std::max(1, texture.width()),
                     std::max(1, texture.height()));
  static const GLenum kFormats[] = {GL_RED, GL_RED, GL_RG, GL_RGB, GL_RGBA};
  const int channels = std::clamp(texture.channels(), 1, 4);
  for (int i = 0; i < texture.levelCount(); ++i) {
    const TextureLevel& level = texture.level(i);
    // Gray maps are read as gray: swizzle below makes (g, g, g, 1).
    glTextureSubImage2D(id_, i, 0, 0, level.width, level.height, kFormats[channels], GL_FLOAT,
                        level.texels.data());
    bytes_ += level.texels.size() * sizeof(float);
  }
  if (channels == 1) {
    const GLint swizzle[] = {GL_RED, GL_RED, GL_RED, GL_ONE};
    glTextureParameteriv(id_, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
  } else if (channels == 2) {
    const GLint swizzle[] = {GL_RED, GL_RED, GL_RED, GL_GREEN};
    glTextureParameteriv(id_, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
  }
  const GLint wrap = repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  glTextureParameteri(id_, GL_TEXTURE_WRAP_S, wrap);
  glTextureParameteri(id_, GL_TEXTURE_WRAP_T, wrap);
  SetFilter(filter);
}

GpuTexture::~GpuTexture() { glDeleteTextures(1, &id_); }

void GpuTexture::SetFilter(GpuFilter filter) {
  const bool mip = filter == GpuFilter::Trilinear || filter == GpuFilter::Anisotropic;
  glTextureParameteri(id_, GL_TEXTURE_MIN_FILTER,
                      filter == GpuFilter::Nearest ? GL_NEAREST
                      : mip                        ? GL_LINEAR_MIPMAP_LINEAR
                                                   : GL_LINEAR);
  glTextureParameteri(id_, GL_TEXTURE_MAG_FILTER,
                      filter == GpuFilter::Nearest ? GL_NEAREST : GL_LINEAR);
  // Without the extension the parameter is an invalid enum: leave it (Anisotropic = trilinear).
  const float maxAnisotropy = MaxTextureAnisotropy();
  if (maxAnisotropy > 1.0f)
    glTextureParameterf(id_, GL_TEXTURE_MAX_ANISOTROPY,
                        filter == GpuFilter::Anisotropic ? std::min(16.0f, maxAnisotropy) : 1.0f);
}

float MaxTextureAnisotropy() {
  if (epoxy_gl_version() < 46 && !epoxy_has_gl_extension("GL_ARB_texture_filter_anisotropic") &&
      !epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic"))
    return 1.0f;
  GLfloat value = 1.0f;
  glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY, &value);
  return std::max(1.0f, value);
}

}  // namespace hds
