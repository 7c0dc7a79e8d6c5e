#pragma once
// GL buffer objects (vertex, index, shader storage, uniform) that count the bytes they upload,
// so the renderer can report `uploadedBytes` per frame.

#include <epoxy/gl.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hds {

class GlBuffer {
 public:
  GlBuffer() = default;
  ~GlBuffer();
  GlBuffer(GlBuffer&& other) noexcept;
  GlBuffer& operator=(GlBuffer&& other) noexcept;
  GlBuffer(const GlBuffer&) = delete;
  GlBuffer& operator=(const GlBuffer&) = delete;

  // Replaces the contents. Same size as before: glNamedBufferSubData into the existing storage;
  // another size: reallocates (glNamedBufferData). Adds `bytes` to this buffer's and the global
  // upload counters. `data` may be null to allocate without uploading (counts nothing).
  void Upload(const void* data, size_t bytes);
  template <class T>
  void Upload(const std::vector<T>& values) {
    Upload(values.data(), values.size() * sizeof(T));
  }
  // Overwrites part of the existing storage; false (nothing written) when out of range.
  bool UploadRange(size_t offset, const void* data, size_t bytes);

  GLuint Id() const { return id_; }
  size_t Size() const { return size_; }
  void Bind(GLenum target) const { glBindBuffer(target, id_); }
  // For GL_SHADER_STORAGE_BUFFER / GL_UNIFORM_BUFFER binding points.
  void BindBase(GLenum target, GLuint index) const { glBindBufferBase(target, index, id_); }

  uint64_t UploadedBytes() const { return uploadedBytes_; }
  uint64_t Reallocations() const { return reallocations_; }

  // Bytes uploaded by every GlBuffer since the last reset (the renderer resets it each frame).
  static uint64_t TotalUploadedBytes();
  static void ResetTotalUploadedBytes();

 private:
  void Release();

  GLuint id_ = 0;
  size_t size_ = 0;
  uint64_t uploadedBytes_ = 0;
  uint64_t reallocations_ = 0;
};

// A vertex array object: core profile draws need one bound, even when vertices come from SSBOs.
class GlVertexArray {
 public:
  GlVertexArray();
  ~GlVertexArray();
  GlVertexArray(GlVertexArray&& other) noexcept;
  GlVertexArray& operator=(GlVertexArray&& other) noexcept;
  GlVertexArray(const GlVertexArray&) = delete;
  GlVertexArray& operator=(const GlVertexArray&) = delete;

  GLuint Id() const { return id_; }
  void Bind() const { glBindVertexArray(id_); }

  // Attribute `location` reads `components` floats at `offset` with `stride` from `buffer`
  // (binding point = location).
  void SetFloatAttribute(GLuint location, const GlBuffer& buffer, int components, size_t stride,
                         size_t offset = 0);
  void SetIndexBuffer(const GlBuffer& buffer);

 private:
  GLuint id_ = 0;
};

}  // namespace hds
