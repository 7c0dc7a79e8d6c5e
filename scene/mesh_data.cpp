#include "scene/mesh_data.h"

#include <algorithm>

namespace hds {

int MeshTopology::VertexCount() const {
  int largest = -1;
  for (int i : faceVertexIndices) largest = std::max(largest, i);
  return largest + 1;
}

bool MeshTopology::operator==(const MeshTopology& o) const {
  return scheme == o.scheme && leftHanded == o.leftHanded &&
         faceVertexCounts == o.faceVertexCounts && faceVertexIndices == o.faceVertexIndices &&
         interpolateBoundary == o.interpolateBoundary &&
         faceVaryingLinearInterpolation == o.faceVaryingLinearInterpolation &&
         triangleSubdivisionRule == o.triangleSubdivisionRule && creaseIndices == o.creaseIndices &&
         creaseLengths == o.creaseLengths && creaseSharpnesses == o.creaseSharpnesses &&
         cornerIndices == o.cornerIndices && cornerSharpnesses == o.cornerSharpnesses &&
         holeIndices == o.holeIndices;
}

const char* ToString(Interpolation i) {
  switch (i) {
    case Interpolation::Constant:
      return "constant";
    case Interpolation::Uniform:
      return "uniform";
    case Interpolation::Vertex:
      return "vertex";
    case Interpolation::Varying:
      return "varying";
    case Interpolation::FaceVarying:
      return "faceVarying";
  }
  return "constant";
}

std::vector<float> Primvar::FlattenedFloats() const {
  std::vector<float> out;
  const std::vector<double>& n = value.numbers();
  if (indices.empty()) {
    out.assign(n.begin(), n.end());
    return out;
  }
  size_t stride = size_t(std::max(1, TupleSize())) * size_t(std::max(1, elementSize));
  out.reserve(indices.size() * stride);
  for (int index : indices) {
    size_t start = size_t(std::max(0, index)) * stride;
    for (size_t k = 0; k < stride; ++k)
      out.push_back(index >= 0 && start + k < n.size() ? float(n[start + k]) : 0.0f);
  }
  return out;
}

size_t Primvar::ExpectedCount(Interpolation interp, const MeshTopology& topo, int elementSize) {
  size_t count = 1;
  switch (interp) {
    case Interpolation::Constant:
      count = 1;
      break;
    case Interpolation::Uniform:
      count = topo.faceVertexCounts.size();
      break;
    case Interpolation::Vertex:
    case Interpolation::Varying:
      count = size_t(topo.VertexCount());
      break;
    case Interpolation::FaceVarying:
      count = topo.faceVertexIndices.size();
      break;
  }
  return count * size_t(std::max(1, elementSize));
}

}  // namespace hds
