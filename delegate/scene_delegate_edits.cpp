// SceneDelegate::EditedPrims: which prims an edit of one attribute dirties, and which bits
// (UsdImagingDelegate's property-change processing, for the attributes this renderer reads).

#include <set>

#include "base/path_util.h"
#include "delegate/scene_delegate.h"
#include "schemas/light.h"
#include "schemas/mesh.h"
#include "schemas/xformable.h"

namespace hds {

namespace {

const std::set<std::string> kTopologyAttributes = {"faceVertexCounts",
                                                   "faceVertexIndices",
                                                   "subdivisionScheme",
                                                   "interpolateBoundary",
                                                   "faceVaryingLinearInterpolation",
                                                   "triangleSubdivisionRule",
                                                   "creaseIndices",
                                                   "creaseLengths",
                                                   "creaseSharpnesses",
                                                   "cornerIndices",
                                                   "cornerSharpnesses",
                                                   "holeIndices",
                                                   "orientation"};
const std::set<std::string> kShapeAttributes = {"radius", "size", "height", "axis"};

bool StartsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The mesh bits an edit of `attribute` on the gprim itself sets.
DirtyBits MeshBitsFor(const Prim& gprim, const std::string& attribute) {
  if (attribute == "points") return MeshDirty::Points;
  if (kTopologyAttributes.count(attribute)) return MeshDirty::Topology;
  if (attribute == "normals" || StartsWith(attribute, "primvars:") ||
      StartsWith(attribute, "stylized:pose:"))
    return MeshDirty::Primvar;
  if (attribute == "doubleSided") return MeshDirty::DoubleSided;
  if (attribute == "stylized:refineLevel") return MeshDirty::RefineLevel;
  if (IsImplicitShape(gprim) && kShapeAttributes.count(attribute))
    return MeshDirty::Topology | MeshDirty::Points;
  return Dirty::Clean;
}

}  // namespace

std::vector<std::pair<std::string, DirtyBits>> SceneDelegate::EditedPrims(
    const std::string& primPath, const std::string& attribute) {
  std::vector<std::pair<std::string, DirtyBits>> marked;
  const Prim* edited = Find(primPath);
  if (!edited) return marked;
  const bool moves = IsTransformAttribute(attribute);
  const bool hides = attribute == "visibility";
  const bool instancer = edited->typeName() == "PointInstancer";
  std::set<std::string> movedLights;  // lights whose direction changes: their poses re-blend

  const std::vector<const Prim*> prims = TraversalWithPrototypes();
  for (const Prim* prim : prims) {
    const std::string& path = prim->path();
    const bool below = HasPathPrefix(path, primPath);
    if (IsDrawnGprim(*prim)) {
      DirtyBits bits = Dirty::Clean;
      if (path == primPath) bits |= MeshBitsFor(*prim, attribute);
      if (below && moves) bits |= MeshDirty::Transform;
      if (below && hides) bits |= MeshDirty::Visibility;
      if (bits) marked.emplace_back(path, bits);
    } else if (prim->IsA("Camera") && below) {
      if (moves)
        marked.emplace_back(path, CameraDirty::Transform);
      else if (path == primPath)
        marked.emplace_back(path, CameraDirty::Params);
    } else if (IsLight(*prim) && below) {
      if (moves || path == primPath) movedLights.insert(path);
      if (moves)
        marked.emplace_back(path, LightDirty::Transform);
      else if (path == primPath)
        marked.emplace_back(path, LightDirty::Params);
    }
  }
  // Instances: anything that moves, hides or re-lays an instancer or a prototype.
  if (moves || hides || instancer) {
    instancesValid_ = false;
    instancingVaries_.reset();
    for (const auto& [path, list] : Instances())
      marked.emplace_back(path, MeshDirty::Transform | MeshDirty::Visibility);
  }
  // Light-driven offset poses follow their light (and the mesh moving relative to it).
  for (const Prim* prim : prims) {
    if (!prim->IsA("Mesh")) continue;
    const Relationship* rel = prim->GetRelationship("stylized:poseLight");
    if (!rel) continue;
    for (const std::string& target : rel->targets)
      if (movedLights.count(target) || (moves && HasPathPrefix(prim->path(), primPath)))
        marked.emplace_back(prim->path(), MeshDirty::Primvar);
  }
  // A shader input: the material whose network holds the shader.
  for (const Prim* p = edited; p; p = p->parent())
    if (p->IsA("Material")) {
      marked.emplace_back(p->path(), MaterialDirty::Params);
      break;
    }
  // A GeomSubset: its mesh's faces are split anew.
  if (edited->typeName() == "GeomSubset" && edited->parent())
    marked.emplace_back(edited->parent()->path(), MeshDirty::Topology);
  return marked;
}

}  // namespace hds
