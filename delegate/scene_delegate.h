#pragma once
// The scene delegate: the only way stage data reaches the render delegate (Hydra's
// UsdImagingDelegate). It answers queries for a prim path at the current time and knows,
// per prim, which dirty bits vary over time.

#include <glm/glm.hpp>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "delegate/dirty_bits.h"
#include "schemas/camera.h"
#include "schemas/light.h"
#include "schemas/material.h"
#include "schemas/mesh.h"
#include "schemas/render_settings.h"
#include "schemas/stage.h"

namespace hds {

enum class PrimKind { Mesh, Camera, Light, Material };

struct PrimEntry {
  std::string path;
  PrimKind kind;
};

// One drawn copy of an instanced gprim: its world transform and the name its `id` AOV entry
// gets (docs/instancing.md): "/Instancer[id]" for a PointInstancer's instance (nested ones
// "/Outer[i]/Inner[j]", Inner's path relative to Outer's prototype root), the prim path of the
// gprim for a native instance or a prototype that is also drawn where it stands.
struct MeshInstance {
  glm::dmat4 world = glm::dmat4(1.0);
  std::string name;
};

// The UsdGeomImageable purposes drawn besides "default", which always is (usdrecord's
// --purposes). Ours draws render by default, for a final image; usdrecord draws proxy.
struct IncludedPurposes {
  bool render = true, proxy = false, guide = false;
  bool Includes(const std::string& purpose) const;
};

class SceneDelegate {
 public:
  SceneDelegate(const Stage& stage, Diagnostics& diag, IncludedPurposes purposes = {});

  // Every prim the render index should hold: gprims (meshes and implicit shapes) of an
  // included purpose, cameras, supported lights, and the materials bound to gprims. Prim types
  // that are not drawn are reported once each as a warning. Nothing beneath a PointInstancer
  // is drawn by itself: its prototypes appear only through it (UsdImaging prunes the subtree).
  std::vector<PrimEntry> Populate();

  void SetTime(double time) { time_ = time; }
  double time() const { return time_; }
  Diagnostics& diagnostics() { return diag_; }

  // Where `path` is authored (file, line and the path), for diagnostics about the prim; the
  // root layer when there is no such prim.
  SourceLocation PrimLocation(const std::string& path) const;
  // What `path` is, for an error about a prim that was asked for as a camera and is not one:
  // "a Mesh", "a typeless prim", "no prim of the stage".
  std::string DescribePrim(const std::string& path) const;
  // The stage's up axis, 'Y' or 'Z' (framing a stage without a camera).
  char GetUpAxis() const;
  // Any attribute of the render settings prim at `path` is time-sampled.
  bool AreRenderSettingsTimeVarying(const std::string& path) const;

  // The populated prims an edit of `attribute` on `primPath` (already applied to the stage,
  // Stage::SetValue) changes, with the dirty bits of each: the gprim's own bits, transforms
  // and visibility of everything beneath, a light's params and the poses it drives, the
  // material holding an edited shader, the instances of an edited instancer or prototype.
  std::vector<std::pair<std::string, DirtyBits>> EditedPrims(const std::string& primPath,
                                                             const std::string& attribute);

  // The bits of `path` whose data varies over the stage's time range.
  DirtyBits TimeVaryingBits(const std::string& path) const;

  // Mesh queries (implicit shapes answer with their tessellation).
  bool GetMeshTopology(const std::string& path, MeshTopology* topology);
  // Points with a NaN or infinite value are reported and answered as none (the mesh skipped).
  std::vector<glm::vec3> GetPoints(const std::string& path);
  std::optional<Primvar> GetPrimvar(const std::string& path, const std::string& name);
  std::optional<Primvar> GetNormals(const std::string& path);
  std::vector<GeomSubset> GetGeomSubsets(const std::string& path);
  std::string GetMaterialId(const std::string& path);  // bound material path or ""
  std::string GetSubsetMaterialId(const std::string& subsetPath);
  // A NaN or infinite world transform is reported; the caller skips the prim.
  glm::dmat4 GetTransform(const std::string& path);
  bool GetVisible(const std::string& path);
  bool GetDoubleSided(const std::string& path);
  // stylized:refineLevel on the mesh, else -1 (use the render settings' level).
  int GetRefineLevel(const std::string& path);

  // Light-driven offset poses of a mesh (STAGE-SCHEMA: primvars:stylized:diffuseOffset:pose:NAME
  // with stylized:pose:NAME:lightDirection and rel stylized:poseLight). Empty names: none.
  struct OffsetPoses {
    std::vector<std::string> primvarNames;    // "stylized:diffuseOffset:pose:NAME"
    std::vector<glm::dvec3> lightDirections;  // toward the light (L of L.N), object space
    std::string lightPath;
  };
  OffsetPoses GetOffsetPoses(const std::string& meshPath);
  // Direction toward `lightPath` from `meshPath`'s origin, in the mesh's object space.
  std::optional<glm::dvec3> GetLightDirectionInObjectSpace(const std::string& lightPath,
                                                           const std::string& meshPath);

  CameraData GetCamera(const std::string& path);
  LightData GetLight(const std::string& path);
  std::optional<MaterialNetwork> GetMaterialResource(const std::string& path);
  std::optional<RenderSettingsData> GetRenderSettings();

  // Instancing (PointInstancer prototypes and native instances, docs/instancing.md): a gprim
  // drawn through instances is one mesh prim whose copies are these. Non-finite instance
  // transforms are reported and left out.
  bool IsInstanced(const std::string& path);
  std::vector<MeshInstance> GetInstances(const std::string& path);

 private:
  const Prim* Find(const std::string& path) const;
  // Not pruned: of an included purpose and not beneath a PointInstancer.
  bool IsPopulated(const Prim& prim) const;
  // Instances of every instanced gprim at the current time (recomputed when time changes).
  const std::map<std::string, std::vector<MeshInstance>>& Instances();
  std::vector<const Prim*> TraversalWithPrototypes();
  // `hidden`: an invisible instancer or prototype prim above; its gprims get no instances.
  void ExpandPointInstancer(const Prim& instancer, const glm::dmat4& instancerWorld,
                            const std::string& namePrefix, int depth, bool hidden);
  void ExpandPrototype(const Prim& prim, const glm::dmat4& world, const std::string& name,
                       const std::string& protoRoot, int depth, bool hidden);
  void MapNativeInstances();
  // Any instancer attribute or instance transform varies over time.
  bool InstancingVaries() const;
  mutable std::optional<bool> instancingVaries_;
  std::map<std::string, std::vector<MeshInstance>> instances_;
  double instancesTime_ = 0.0;
  bool instancesValid_ = false;
  std::set<std::string> everInstanced_;
  // Gprims under a native instance other than the first of its prototype: drawn through the
  // first one's gprim at the same relative path.
  std::map<std::string, std::string> nativeCopyOf_;
  bool nativeMapped_ = false;
  const Stage& stage_;
  Diagnostics& diag_;
  IncludedPurposes purposes_;
  double time_ = 0.0;
};

}  // namespace hds
