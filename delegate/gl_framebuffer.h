#pragma once
// An offscreen framebuffer: N color textures of chosen internal formats plus an optional
// DEPTH_COMPONENT32F (or DEPTH32F_STENCIL8) texture. A surfaceless EGL context has no default
// framebuffer, so every pass draws into one of these.

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace hds {

class GlFramebuffer {
 public:
  // Pass as `attachment` to ReadPixels for the depth texture.
  static constexpr int kDepthAttachment = -1;

  GlFramebuffer() = default;
  ~GlFramebuffer();
  GlFramebuffer(GlFramebuffer&& other) noexcept;
  GlFramebuffer& operator=(GlFramebuffer&& other) noexcept;
  GlFramebuffer(const GlFramebuffer&) = delete;
  GlFramebuffer& operator=(const GlFramebuffer&) = delete;

  // Color attachment i gets colorFormats[i] (GL_RGBA8, GL_RGBA16F, GL_RGBA32F, GL_R32F, GL_RG16F,
  // GL_R32UI, GL_R32I, ...). Textures use NEAREST filtering and clamp-to-edge so later passes
  // can sample them texel-exactly. Replaces what this object held. On failure (bad size, too
  // many attachments, incomplete framebuffer) returns false, holds nothing and fills `error`.
  // `withStencil` makes the depth texture DEPTH32F_STENCIL8.
  bool Create(int width, int height, const std::vector<GLenum>& colorFormats, bool withDepth,
              std::string* error, bool withStencil = false);
  // Create, unless this already holds exactly that (then its contents are kept): the targets a
  // pass keeps from frame to frame.
  bool Ensure(int width, int height, const std::vector<GLenum>& colorFormats, bool withDepth,
              std::string* error, bool withStencil = false);

  bool IsValid() const { return fbo_ != 0; }
  int Width() const { return width_; }
  int Height() const { return height_; }
  GLuint Id() const { return fbo_; }
  int ColorCount() const { return int(colors_.size()); }
  GLuint ColorTexture(int index) const { return colors_.at(index); }
  GLenum ColorFormat(int index) const { return formats_.at(index); }
  GLuint DepthTexture() const { return depth_; }
  bool HasStencil() const { return stencil_; }

  // Binds as GL_FRAMEBUFFER and sets the viewport. Every color attachment is drawn unless
  // DrawOnly limited them.
  void Bind() const;
  // Draws into the color attachments i with written[i] only (missing entries: not drawn); the
  // others keep their contents and may be sampled meanwhile.
  void DrawOnly(const std::vector<bool>& written) const;

  // Clears one color attachment; use the overload that matches the format's kind
  // (float/normalized, unsigned integer, signed integer).
  void ClearColor(int index, const glm::vec4& value) const;
  void ClearColorUint(int index, const glm::uvec4& value) const;
  void ClearColorInt(int index, const glm::ivec4& value) const;
  void ClearDepth(float depth = 1.0f) const;
  void ClearStencil(int value) const;

  // Reads an attachment (or kDepthAttachment) as `format`/`type` (e.g. GL_RGBA/GL_FLOAT,
  // GL_RED_INTEGER/GL_UNSIGNED_INT, GL_DEPTH_COMPONENT/GL_FLOAT) into `out`, tightly packed,
  // rows top-down (row 0 is the top of the image, unlike glReadPixels). False with `error` for
  // an unknown attachment, a format/type this does not size, a GL error, or a `T` that does not
  // divide the pixel size. A vector that already has the frame's size is reused as it is: no
  // allocation, no zero-fill (a 1080p RGBA32F frame is 33 MB).
  template <class T>
  bool ReadPixels(int attachment, GLenum format, GLenum type, std::vector<T>* out,
                  std::string* error) const {
    const size_t bytes = ReadSize(attachment, format, type, error);
    if (bytes == 0) return false;
    if (bytes % sizeof(T) != 0) return Fail(error, "pixel size is not a multiple of the element");
    out->resize(bytes / sizeof(T));
    return ReadInto(attachment, format, type, out->data(), bytes, error);
  }

  // Where the driver offers GL_MESA_pack_invert it returns the rows top-down; elsewhere they are
  // swapped after reading. AllowDriverRowInversion(false) takes the swap everywhere, so tests on
  // Mesa cover the path other drivers take.
  static void AllowDriverRowInversion(bool allow);

 private:
  // The byte size of a read of `attachment` as `format`/`type`; 0 with `error` when it cannot be.
  size_t ReadSize(int attachment, GLenum format, GLenum type, std::string* error) const;
  bool ReadInto(int attachment, GLenum format, GLenum type, void* data, size_t bytes,
                std::string* error) const;
  static bool Fail(std::string* error, const std::string& message);
  GLenum DepthFormat() const { return stencil_ ? GL_DEPTH32F_STENCIL8 : GL_DEPTH_COMPONENT32F; }
  void Release();

  GLuint fbo_ = 0;
  GLuint depth_ = 0;
  bool stencil_ = false;
  std::vector<GLuint> colors_;
  std::vector<GLenum> formats_;
  int width_ = 0;
  int height_ = 0;
};

// "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT", "GL_RGBA32F", "GL_INVALID_ENUM"...: GL enums by name
// for error messages; hex for values this does not know.
std::string GlEnumName(GLenum value);

}  // namespace hds
