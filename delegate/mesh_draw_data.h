#pragma once
// A mesh as the GPU draws it: per draw vertex attributes and triangles grouped by material.
// Built on the CPU by MeshPrim from the refiner's output; uploaded by the GPU side.

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace hds {

// Vertex attributes the shaders read, in attribute-location order.
enum class DrawAttribute {
  Position,
  Normal,
  St,
  DiffuseOffset,
  SpecularOffset,
  DisplayColor,
  DisplayOpacity,
  // The UV set the material names for detail lighting (toon inputs:detail:primvar) or strokes
  // (lit sphere inputs:stroke:primvar) when that is not st; empty otherwise.
  DetailSt,
  Count
};
int AttributeWidth(DrawAttribute a);
const char* AttributeName(DrawAttribute a);

struct MaterialRange {
  std::string materialPath;  // "" = the toon fallback
  uint32_t firstIndex = 0;   // into indices
  uint32_t indexCount = 0;
};

struct MeshDrawData {
  // Per draw vertex, AttributeWidth floats each; an empty array means "not authored": the
  // shader then sees `constant[a]` instead.
  std::vector<float> attributes[int(DrawAttribute::Count)];
  glm::vec4 constant[int(DrawAttribute::Count)] = {
      glm::vec4(0), glm::vec4(0, 0, 1, 0), glm::vec4(0), glm::vec4(0),
      glm::vec4(0), glm::vec4(1),          glm::vec4(1), glm::vec4(0)};
  std::vector<uint32_t> indices;  // triangles, sorted by material range
  std::vector<MaterialRange> ranges;
  int drawVertexCount = 0;
};

}  // namespace hds
