#include "delegate/gl_buffer.h"

#include <atomic>
#include <utility>

namespace hds {
namespace {
std::atomic<uint64_t> totalUploadedBytes{0};
}  // namespace

GlBuffer::~GlBuffer() { Release(); }

GlBuffer::GlBuffer(GlBuffer&& other) noexcept
    : id_(std::exchange(other.id_, 0)),
      size_(std::exchange(other.size_, 0)),
      uploadedBytes_(std::exchange(other.uploadedBytes_, 0)),
      reallocations_(std::exchange(other.reallocations_, 0)) {}

GlBuffer& GlBuffer::operator=(GlBuffer&& other) noexcept {
  if (this != &other) {
    Release();
    id_ = std::exchange(other.id_, 0);
    size_ = std::exchange(other.size_, 0);
    uploadedBytes_ = std::exchange(other.uploadedBytes_, 0);
    reallocations_ = std::exchange(other.reallocations_, 0);
  }
  return *this;
}

void GlBuffer::Release() {
  if (id_) glDeleteBuffers(1, &id_);
  id_ = 0;
  size_ = 0;
}

void GlBuffer::Upload(const void* data, size_t bytes) {
  // A fresh buffer allocates even for zero bytes, so Id() always names storage afterwards.
  const bool allocate = !id_ || bytes != size_;
  if (!id_) glCreateBuffers(1, &id_);
  if (allocate) {
    glNamedBufferData(id_, GLsizeiptr(bytes), data, GL_DYNAMIC_DRAW);
    size_ = bytes;
    ++reallocations_;
  } else if (data && bytes) {
    glNamedBufferSubData(id_, 0, GLsizeiptr(bytes), data);
  }
  if (data) {
    uploadedBytes_ += bytes;
    totalUploadedBytes += bytes;
  }
}

bool GlBuffer::UploadRange(size_t offset, const void* data, size_t bytes) {
  if (!id_ || offset > size_ || bytes > size_ - offset || !data) return false;
  if (bytes) glNamedBufferSubData(id_, GLintptr(offset), GLsizeiptr(bytes), data);
  uploadedBytes_ += bytes;
  totalUploadedBytes += bytes;
  return true;
}

uint64_t GlBuffer::TotalUploadedBytes() { return totalUploadedBytes.load(); }

void GlBuffer::ResetTotalUploadedBytes() { totalUploadedBytes = 0; }

GlVertexArray::GlVertexArray() { glCreateVertexArrays(1, &id_); }

GlVertexArray::~GlVertexArray() {
  if (id_) glDeleteVertexArrays(1, &id_);
}

GlVertexArray::GlVertexArray(GlVertexArray&& other) noexcept : id_(std::exchange(other.id_, 0)) {}

GlVertexArray& GlVertexArray::operator=(GlVertexArray&& other) noexcept {
  if (this != &other) {
    if (id_) glDeleteVertexArrays(1, &id_);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

void GlVertexArray::SetFloatAttribute(GLuint location, const GlBuffer& buffer, int components,
                                      size_t stride, size_t offset) {
  glVertexArrayVertexBuffer(id_, location, buffer.Id(), GLintptr(offset), GLsizei(stride));
  glVertexArrayAttribFormat(id_, location, components, GL_FLOAT, GL_FALSE, 0);
  glVertexArrayAttribBinding(id_, location, location);
  glEnableVertexArrayAttrib(id_, location);
}

void GlVertexArray::SetIndexBuffer(const GlBuffer& buffer) {
  glVertexArrayElementBuffer(id_, buffer.Id());
}

}  // namespace hds
