#pragma once
// A mesh as plain data: topology with its subdivision tags, primvars, GeomSubsets.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "base/value.h"

namespace hds {

enum class SubdivisionScheme { CatmullClark, Loop, Bilinear, None };

struct MeshTopology {
  SubdivisionScheme scheme = SubdivisionScheme::CatmullClark;
  bool leftHanded = false;  // orientation = "leftHanded"
  std::vector<int> faceVertexCounts;
  std::vector<int> faceVertexIndices;
  std::string interpolateBoundary = "edgeAndCorner";  // none | edgeOnly | edgeAndCorner
  std::string faceVaryingLinearInterpolation =
      "cornersPlus1";  // none|cornersOnly|cornersPlus1|cornersPlus2|boundaries|all
  std::string triangleSubdivisionRule = "catmullClark";  // catmullClark | smooth
  std::vector<int> creaseIndices;
  std::vector<int> creaseLengths;
  std::vector<float> creaseSharpnesses;
  std::vector<int> cornerIndices;
  std::vector<float> cornerSharpnesses;
  std::vector<int> holeIndices;

  int VertexCount() const;  // 1 + the largest index (0 when empty)
  bool operator==(const MeshTopology& o) const;
  bool operator!=(const MeshTopology& o) const { return !(*this == o); }
};

enum class Interpolation { Constant, Uniform, Vertex, Varying, FaceVarying };
const char* ToString(Interpolation i);

struct Primvar {
  std::string
      name;  // without the "primvars:" prefix: "st", "displayColor", "stylized:diffuseOffset"
  std::string typeName;  // "texCoord2f[]", "color3f[]", "float[]", ...
  Interpolation interpolation = Interpolation::Constant;
  int elementSize = 1;
  Value value;               // values as authored (indexed primvars: the value table)
  std::vector<int> indices;  // `primvars:NAME:indices`; empty when not indexed
  bool timeVarying = false;  // values or indices vary over time

  // Values with indices applied, as floats: Count() * TupleSize() numbers.
  std::vector<float> FlattenedFloats() const;
  int TupleSize() const { return value.TupleSize(); }
  // Element count the interpolation expects for a mesh of this topology (constant: 1,
  // uniform: faces, vertex/varying: points, faceVarying: face-vertices), times elementSize.
  static size_t ExpectedCount(Interpolation interp, const MeshTopology& topo, int elementSize);
};

struct GeomSubset {
  std::string path;
  std::string elementType = "face";
  std::string familyName;
  std::vector<int> indices;
};

}  // namespace hds
