#include "delegate/gl_framebuffer.h"

#include <algorithm>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <sstream>
#include <utility>

namespace hds {
namespace {

int ComponentCount(GLenum format) {
  switch (format) {
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_RED_INTEGER:
    case GL_DEPTH_COMPONENT:
      return 1;
    case GL_RG:
    case GL_RG_INTEGER:
      return 2;
    case GL_RGB:
    case GL_BGR:
    case GL_RGB_INTEGER:
      return 3;
    case GL_RGBA:
    case GL_BGRA:
    case GL_RGBA_INTEGER:
      return 4;
  }
  return 0;
}

int ComponentBytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE:
      return 1;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
    case GL_HALF_FLOAT:
      return 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT:
      return 4;
  }
  return 0;
}

void DrainGlErrors() {
  while (glGetError() != GL_NO_ERROR) {
  }
}

bool gDriverRowInversion = true;  // AllowDriverRowInversion

}  // namespace

std::string GlEnumName(GLenum value) {
  switch (value) {
#define HDS_ENUM(e) \
  case e:           \
    return #e;
    HDS_ENUM(GL_NO_ERROR)
    HDS_ENUM(GL_INVALID_ENUM)
    HDS_ENUM(GL_INVALID_VALUE)
    HDS_ENUM(GL_INVALID_OPERATION)
    HDS_ENUM(GL_INVALID_FRAMEBUFFER_OPERATION)
    HDS_ENUM(GL_OUT_OF_MEMORY)
    HDS_ENUM(GL_FRAMEBUFFER_COMPLETE)
    HDS_ENUM(GL_FRAMEBUFFER_UNDEFINED)
    HDS_ENUM(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT)
    HDS_ENUM(GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT)
    HDS_ENUM(GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER)
    HDS_ENUM(GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER)
    HDS_ENUM(GL_FRAMEBUFFER_UNSUPPORTED)
    HDS_ENUM(GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE)
    HDS_ENUM(GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS)
    HDS_ENUM(GL_RGBA8)
    HDS_ENUM(GL_SRGB8_ALPHA8)
    HDS_ENUM(GL_RGBA16F)
    HDS_ENUM(GL_RGBA32F)
    HDS_ENUM(GL_RGB16F)
    HDS_ENUM(GL_RGB32F)
    HDS_ENUM(GL_RG16F)
    HDS_ENUM(GL_RG32F)
    HDS_ENUM(GL_R16F)
    HDS_ENUM(GL_R32F)
    HDS_ENUM(GL_R8)
    HDS_ENUM(GL_RG8)
    HDS_ENUM(GL_R32UI)
    HDS_ENUM(GL_R32I)
    HDS_ENUM(GL_RG32UI)
    HDS_ENUM(GL_RGBA32UI)
    HDS_ENUM(GL_R11F_G11F_B10F)
    HDS_ENUM(GL_RGB9_E5)
    HDS_ENUM(GL_DEPTH_COMPONENT16)
    HDS_ENUM(GL_DEPTH_COMPONENT24)
    HDS_ENUM(GL_DEPTH_COMPONENT32F)
    HDS_ENUM(GL_DEPTH24_STENCIL8)
    HDS_ENUM(GL_DEPTH32F_STENCIL8)
#undef HDS_ENUM
  }
  std::ostringstream s;
  s << "0x" << std::hex << value;
  return s.str();
}

GlFramebuffer::~GlFramebuffer() { Release(); }

GlFramebuffer::GlFramebuffer(GlFramebuffer&& other) noexcept { *this = std::move(other); }

GlFramebuffer& GlFramebuffer::operator=(GlFramebuffer&& other) noexcept {
  if (this != &other) {
    Release();
    fbo_ = std::exchange(other.fbo_, 0);
    depth_ = std::exchange(other.depth_, 0);
    colors_ = std::move(other.colors_);
    formats_ = std::move(other.formats_);
    width_ = std::exchange(other.width_, 0);
    height_ = std::exchange(other.height_, 0);
    stencil_ = std::exchange(other.stencil_, false);
    other.colors_.clear();
    other.formats_.clear();
  }
  return *this;
}

void GlFramebuffer::Release() {
  if (!colors_.empty()) glDeleteTextures(GLsizei(colors_.size()), colors_.data());
  if (depth_) glDeleteTextures(1, &depth_);
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  fbo_ = depth_ = 0;
  stencil_ = false;
  colors_.clear();
  formats_.clear();
  width_ = height_ = 0;
}

bool GlFramebuffer::Create(int width, int height, const std::vector<GLenum>& colorFormats,
                           bool withDepth, std::string* error, bool withStencil) {
  Release();
  auto fail = [&](const std::string& message) {
    if (error)
      *error =
          "framebuffer " + std::to_string(width) + "x" + std::to_string(height) + ": " + message;
    Release();
    return false;
  };
  GLint maxSize = 0, maxAttachments = 0, maxDrawBuffers = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &maxAttachments);
  glGetIntegerv(GL_MAX_DRAW_BUFFERS, &maxDrawBuffers);
  if (width <= 0 || height <= 0 || width > maxSize || height > maxSize)
    return fail("size must be 1.." + std::to_string(maxSize) + " in each dimension");
  const int maxColors = std::min(maxAttachments, maxDrawBuffers);
  if (int(colorFormats.size()) > maxColors)
    return fail(std::to_string(colorFormats.size()) + " color attachments requested, this GL has " +
                std::to_string(maxColors));
  if (colorFormats.empty() && !withDepth) return fail("no attachment requested");

  DrainGlErrors();
  width_ = width;
  height_ = height;
  glCreateFramebuffers(1, &fbo_);
  std::string textureError;
  auto makeTexture = [&](GLenum format, const std::string& what, GLuint* texture) {
    glCreateTextures(GL_TEXTURE_2D, 1, texture);
    glTextureStorage2D(*texture, 1, format, width, height);
    glTextureParameteri(*texture, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(*texture, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(*texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(*texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    const GLenum glError = glGetError();
    if (glError == GL_NO_ERROR) return true;
    textureError = "glTextureStorage2D(" + what + ", " + GlEnumName(format) +
                   ") failed: " + GlEnumName(glError);
    return false;
  };
  std::vector<GLenum> drawBuffers;
  for (size_t i = 0; i < colorFormats.size(); ++i) {
    GLuint texture = 0;
    const bool ok = makeTexture(colorFormats[i], "color " + std::to_string(i), &texture);
    colors_.push_back(texture);
    formats_.push_back(colorFormats[i]);
    if (!ok) return fail(textureError);
    glNamedFramebufferTexture(fbo_, GLenum(GL_COLOR_ATTACHMENT0 + i), texture, 0);
    drawBuffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
  }
  if (withDepth) {
    stencil_ = withStencil;
    if (!makeTexture(DepthFormat(), "depth", &depth_)) return fail(textureError);
    glNamedFramebufferTexture(fbo_, stencil_ ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                              depth_, 0);
  }
  if (drawBuffers.empty()) {
    glNamedFramebufferDrawBuffer(fbo_, GL_NONE);
    glNamedFramebufferReadBuffer(fbo_, GL_NONE);
  } else {
    glNamedFramebufferDrawBuffers(fbo_, GLsizei(drawBuffers.size()), drawBuffers.data());
  }
  const GLenum status = glCheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    std::string formats;
    for (size_t i = 0; i < colorFormats.size(); ++i)
      formats += (i ? ", " : "") + std::string("color ") + std::to_string(i) + " " +
                 GlEnumName(colorFormats[i]);
    if (withDepth)
      formats += std::string(formats.empty() ? "" : ", ") + "depth " + GlEnumName(DepthFormat());
    return fail("incomplete (" + GlEnumName(status) + ") with attachments: " + formats);
  }
  return true;
}

bool GlFramebuffer::Ensure(int width, int height, const std::vector<GLenum>& colorFormats,
                           bool withDepth, std::string* error, bool withStencil) {
  if (IsValid() && width_ == width && height_ == height && formats_ == colorFormats &&
      (depth_ != 0) == withDepth && stencil_ == withStencil)
    return true;
  return Create(width, height, colorFormats, withDepth, error, withStencil);
}

void GlFramebuffer::Bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void GlFramebuffer::DrawOnly(const std::vector<bool>& written) const {
  std::vector<GLenum> buffers;
  for (int i = 0; i < ColorCount(); ++i)
    buffers.push_back(i < int(written.size()) && written[i] ? GLenum(GL_COLOR_ATTACHMENT0 + i)
                                                            : GLenum(GL_NONE));
  glNamedFramebufferDrawBuffers(fbo_, GLsizei(buffers.size()), buffers.data());
}

void GlFramebuffer::ClearColor(int index, const glm::vec4& value) const {
  glClearNamedFramebufferfv(fbo_, GL_COLOR, index, glm::value_ptr(value));
}

void GlFramebuffer::ClearColorUint(int index, const glm::uvec4& value) const {
  glClearNamedFramebufferuiv(fbo_, GL_COLOR, index, glm::value_ptr(value));
}

void GlFramebuffer::ClearColorInt(int index, const glm::ivec4& value) const {
  glClearNamedFramebufferiv(fbo_, GL_COLOR, index, glm::value_ptr(value));
}

void GlFramebuffer::ClearStencil(int value) const {
  GLint mask = 0xFF;
  glGetIntegerv(GL_STENCIL_WRITEMASK, &mask);
  glStencilMask(0xFF);
  glClearNamedFramebufferiv(fbo_, GL_STENCIL, 0, &value);
  glStencilMask(GLuint(mask));
}

void GlFramebuffer::ClearDepth(float depth) const {
  // Depth writes must be on for the clear to happen; restore the caller's mask afterwards.
  GLboolean depthMask = GL_TRUE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
  glDepthMask(GL_TRUE);
  glClearNamedFramebufferfv(fbo_, GL_DEPTH, 0, &depth);
  glDepthMask(depthMask);
}

bool GlFramebuffer::Fail(std::string* error, const std::string& message) {
  if (error) *error = "ReadPixels: " + message;
  return false;
}

size_t GlFramebuffer::ReadSize(int attachment, GLenum format, GLenum type,
                               std::string* error) const {
  if (!fbo_) return Fail(error, "framebuffer not created"), 0;
  const bool depth = attachment == kDepthAttachment;
  if (depth ? !depth_ : (attachment < 0 || attachment >= ColorCount()))
    return Fail(error, "no attachment " + std::to_string(attachment) + " (framebuffer has " +
                           std::to_string(ColorCount()) + " color attachments" +
                           (depth_ ? " and depth)" : ")")),
           0;
  if (depth != (format == GL_DEPTH_COMPONENT))
    return Fail(error, "format " + GlEnumName(format) + " does not match the attachment"), 0;
  const int pixelBytes = ComponentCount(format) * ComponentBytes(type);
  if (pixelBytes == 0)
    return Fail(error, "unsupported format/type " + GlEnumName(format) + "/" + GlEnumName(type)), 0;
  return size_t(width_) * height_ * pixelBytes;
}

void GlFramebuffer::AllowDriverRowInversion(bool allow) { gDriverRowInversion = allow; }

bool GlFramebuffer::ReadInto(int attachment, GLenum format, GLenum type, void* data, size_t bytes,
                             std::string* error) const {
  const bool depth = attachment == kDepthAttachment;
  GLint previousRead = 0, previousPackBuffer = 0, previousAlignment = 4;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);
  glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &previousPackBuffer);
  glGetIntegerv(GL_PACK_ALIGNMENT, &previousAlignment);
  DrainGlErrors();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // GL returns the bottom row first; callers and image files want the top row first. Mesa
  // inverts while it copies (MESA_pack_invert); elsewhere the rows are swapped below.
  static const bool driverInverts = epoxy_has_gl_extension("GL_MESA_pack_invert");
  const bool packInvert = driverInverts && gDriverRowInversion;
  if (packInvert) glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
  if (!depth) glNamedFramebufferReadBuffer(fbo_, GLenum(GL_COLOR_ATTACHMENT0 + attachment));
  glReadnPixels(0, 0, width_, height_, format, type, GLsizei(bytes), data);
  const GLenum glError = glGetError();
  if (packInvert) glPixelStorei(GL_PACK_INVERT_MESA, GL_FALSE);
  glPixelStorei(GL_PACK_ALIGNMENT, previousAlignment);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, previousPackBuffer);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, previousRead);
  if (glError != GL_NO_ERROR)
    return Fail(error, "glReadPixels(" + GlEnumName(format) + ", " + GlEnumName(type) + ") of " +
                           (depth ? std::string("depth") : GlEnumName(formats_[attachment])) +
                           " failed: " + GlEnumName(glError));
  if (packInvert) return true;
  const size_t rowBytes = bytes / size_t(height_);
  std::vector<uint8_t> row(rowBytes);
  uint8_t* pixels = static_cast<uint8_t*>(data);
  for (int top = 0, bottom = height_ - 1; top < bottom; ++top, --bottom) {
    uint8_t* a = pixels + size_t(top) * rowBytes;
    uint8_t* b = pixels + size_t(bottom) * rowBytes;
    std::memcpy(row.data(), a, rowBytes);
    std::memcpy(a, b, rowBytes);
    std::memcpy(b, row.data(), rowBytes);
  }
  return true;
}

}  // namespace hds
