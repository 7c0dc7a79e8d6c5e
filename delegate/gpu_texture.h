#pragma once
// A texture of the shading library (shading/texture.h) on the GPU, with its mip chain, and
// the filter the material asks for.

#include <epoxy/gl.h>

#include "shading/texture.h"

namespace hds {

enum class GpuFilter { Nearest, Bilinear, Trilinear, Anisotropic };

// The largest GL_TEXTURE_MAX_ANISOTROPY of the current context (core in GL 4.6, else
// GL_ARB/EXT_texture_filter_anisotropic); 1 when it has none (Anisotropic is then trilinear).
float MaxTextureAnisotropy();

class GpuTexture {
 public:
  explicit GpuTexture(const Texture& texture, GpuFilter filter = GpuFilter::Trilinear,
                      bool repeat = true);
  ~GpuTexture();
  GpuTexture(const GpuTexture&) = delete;
  GpuTexture& operator=(const GpuTexture&) = delete;
  GLuint id() const { return id_; }
  size_t bytes() const { return bytes_; }
  void SetFilter(GpuFilter filter);

 private:
  GLuint id_ = 0;
  size_t bytes_ = 0;
};

}  // namespace hds
