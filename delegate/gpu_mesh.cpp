#include "delegate/gpu_mesh.h"

#include <algorithm>
#include <cstring>

namespace hds {

size_t GpuMesh::Update(const MeshDrawData& data, uint32_t changed) {
  size_t bytes = 0;
  for (int a = 0; a < int(DrawAttribute::Count); ++a) {
    if (!(changed & (1u << a))) continue;
    const std::vector<float>& values = data.attributes[a];
    const int width = AttributeWidth(DrawAttribute(a));
    if (values.empty()) {
      // Not authored: the shader reads the constant value.
      glDisableVertexArrayAttrib(vao_.Id(), a);
      continue;
    }
    buffers_[a].Upload(values);
    bytes += values.size() * sizeof(float);
    vao_.SetFloatAttribute(GLuint(a), buffers_[a], width, width * sizeof(float));
  }
  if (changed & (1u << 31)) {
    indexBuffer_.Upload(data.indices);
    vao_.SetIndexBuffer(indexBuffer_);  // the buffer exists from its first upload on
    bytes += data.indices.size() * sizeof(uint32_t);
  }
  return bytes;
}

void GpuMesh::Draw(uint32_t first, uint32_t count) const {
  vao_.Bind();
  glDrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
                 reinterpret_cast<const void*>(uintptr_t(first) * sizeof(uint32_t)));
}

size_t GpuMesh::UpdateInstances(const std::vector<GpuInstance>& instances) {
  const size_t bytes = instances.size() * sizeof(GpuInstance);
  if (instancesBound_ && instances.size() == instances_.size() &&
      (bytes == 0 || std::memcmp(instances.data(), instances_.data(), bytes) == 0))
    return 0;
  const GLuint vao = vao_.Id();
  if (!instancesBound_) {
    instancesBound_ = true;
    const GLuint binding = kInstanceAttribute;
    glVertexArrayBindingDivisor(vao, binding, 1);
    // model: 4 columns, normal matrix: 3 columns of its mat4, id: 1 float.
    for (int i = 0; i < 8; ++i) {
      const GLuint location = GLuint(kInstanceAttribute + i);
      const GLuint offset = GLuint(i < 4 ? 16 * i : i < 7 ? 64 + 16 * (i - 4) : 128);
      glVertexArrayAttribFormat(vao, location, i < 7 ? 4 : 1, GL_FLOAT, GL_FALSE, offset);
      glVertexArrayAttribBinding(vao, location, binding);
      glEnableVertexArrayAttrib(vao, location);
    }
  }
  // Never an empty buffer: a binding to one is invalid.
  if (bytes)
    instanceBuffer_.Upload(instances);
  else
    instanceBuffer_.Upload(nullptr, sizeof(GpuInstance));
  glVertexArrayVertexBuffer(vao, kInstanceAttribute, instanceBuffer_.Id(), 0, sizeof(GpuInstance));
  instances_ = instances;
  return bytes;
}

void GpuMesh::DrawInstanced(uint32_t first, uint32_t count, uint32_t baseInstance,
                            uint32_t instanceCount) const {
  vao_.Bind();
  glDrawElementsInstancedBaseInstance(
      GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
      reinterpret_cast<const void*>(uintptr_t(first) * sizeof(uint32_t)), GLsizei(instanceCount),
      baseInstance);
}

}  // namespace hds
