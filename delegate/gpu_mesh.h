#pragma once
// GPU buffers of one mesh's draw data: a VAO with one buffer per vertex attribute and an index
// buffer. Update() uploads only the arrays the last Sync changed.

#include <epoxy/gl.h>

#include <cstddef>
#include <cstdint>

#include "delegate/mesh_draw_data.h"

namespace hds {

class GpuMesh {
 public:
  GpuMesh();
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  // Uploads the arrays whose bit is set in `changed` (bit i = DrawAttribute i, bit 31 =
  // indices); returns the bytes uploaded.
  size_t Update(const MeshDrawData& data, uint32_t changed);
  // Draws `count` indices from `first` (triangles) with the VAO bound.
  void Draw(uint32_t first, uint32_t count) const;

 private:
  GLuint vao_ = 0;
  GLuint buffers_[int(DrawAttribute::Count)] = {};
  size_t sizes_[int(DrawAttribute::Count)] = {};
  GLuint indexBuffer_ = 0;
  size_t indexSize_ = 0;
};

}  // namespace hds
