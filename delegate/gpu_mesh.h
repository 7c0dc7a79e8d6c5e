#pragma once
// GPU buffers of one mesh's draw data: a VAO with one buffer per vertex attribute and an index
// buffer. Update() uploads only the arrays the last Sync changed.

#include <epoxy/gl.h>

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "delegate/gl_buffer.h"
#include "delegate/mesh_draw_data.h"

namespace hds {

// One instance of an instanced draw: per-instance vertex attributes (divisor 1) from
// kInstanceAttribute on, pass_mesh.vert.glsl's aInstance*. Attributes, not a storage buffer:
// llvmpipe fetches them in its vertex path, measured faster than SSBO loads per vertex.
struct GpuInstance {
  glm::mat4 model;         // eye-relative world from object space
  glm::mat4 normalMatrix;  // inverse transpose of model's upper 3×3 (columns 0-2 used)
  glm::vec4 id;            // x: the id AOV value
};
static_assert(sizeof(GpuInstance) == 144, "GpuInstance is tightly packed");
// After DrawAttribute's: model 8-11, normal 12-14, id 15.
constexpr int kInstanceAttribute = int(DrawAttribute::Count);

class GpuMesh {
 public:
  GpuMesh() = default;
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  // Uploads the arrays whose bit is set in `changed` (bit i = DrawAttribute i, bit 31 =
  // indices); returns the bytes uploaded.
  size_t Update(const MeshDrawData& data, uint32_t changed);
  // Draws `count` indices from `first` (triangles) with the VAO bound.
  void Draw(uint32_t first, uint32_t count) const;
  // The instance buffer; returns the bytes uploaded, 0 when the instances are the ones
  // already there.
  size_t UpdateInstances(const std::vector<GpuInstance>& instances);
  // Draws instances [baseInstance, baseInstance + instanceCount) of the instance buffer.
  void DrawInstanced(uint32_t first, uint32_t count, uint32_t baseInstance,
                     uint32_t instanceCount) const;

 private:
  GlVertexArray vao_;
  GlBuffer buffers_[int(DrawAttribute::Count)];
  GlBuffer indexBuffer_;
  GlBuffer instanceBuffer_;
  bool instancesBound_ = false;         // the instance attributes are set up
  std::vector<GpuInstance> instances_;  // as uploaded
};

}  // namespace hds
