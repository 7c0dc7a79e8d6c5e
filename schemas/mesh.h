#pragma once
// UsdGeomMesh, primvars, GeomSubsets and implicit shapes: reads them into scene/mesh_data.h.

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "base/value.h"
#include "scene/mesh_data.h"
#include "schemas/stage.h"

namespace hds {

// Topology at `time` (faceVertexCounts/Indices may be time-sampled, as in OpenUSD's
// varying.usda). Invalid topology (index out of range, counts not summing to the indices)
// is an error naming the prim; returns false then.
bool ReadMeshTopology(const Prim& mesh, double time, MeshTopology* out, Diagnostics& diag);
std::vector<glm::vec3> ReadPoints(const Prim& mesh, double time);
bool IsTopologyTimeVarying(const Prim& mesh);
bool ArePointsTimeVarying(const Prim& mesh);

// Authored primvar names (without prefix), including `normals` when `primvars:normals` is
// authored. The plain `normals` attribute is read by ReadNormals.
std::vector<std::string> PrimvarNames(const Prim& prim);
// A primvar whose value type does not fit (e.g. normals authored as int) is reported in
// `diag` (when given) naming the prim and attribute, and std::nullopt is returned.
std::optional<Primvar> ReadPrimvar(const Prim& prim, const std::string& name, double time,
                                   Diagnostics* diag = nullptr);
// `primvars:normals` if authored, else the `normals` attribute (default interpolation vertex).
std::optional<Primvar> ReadNormals(const Prim& mesh, double time, Diagnostics* diag = nullptr);

std::vector<GeomSubset> ReadGeomSubsets(const Prim& mesh, double time);

// Sphere, Cube, Cylinder, Cone, Capsule become meshes sized by their attributes (radius, size,
// height, axis) like OpenUSD's geomUtil generators: 10 radial segments, catmullClark for the
// round shapes (their caps separate pieces with boundary edges), bilinear for the cube.
bool IsImplicitShape(const Prim& prim);
// A Mesh or an implicit shape: a gprim this renderer draws.
bool IsDrawnGprim(const Prim& prim);
bool TessellateImplicitShape(const Prim& prim, double time, MeshTopology* topology,
                             std::vector<glm::vec3>* points);

}  // namespace hds
