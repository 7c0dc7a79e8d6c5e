#pragma once
// The mesh rprim: refines its topology with OpenSubdiv once, re-evaluates points and primvars
// through the same stencils only when they are dirty, and keeps the draw data the GPU side
// uploads. Implicit shapes arrive here as meshes too.

#include <glm/glm.hpp>
#include <string>

#include "delegate/dirty_bits.h"
#include "delegate/gpu_mesh.h"
#include "delegate/mesh_draw_data.h"
#include "delegate/mesh_refiner.h"
#include "delegate/render_stats.h"
#include "delegate/scene_delegate.h"

namespace hds {

class MeshPrim {
 public:
  explicit MeshPrim(std::string path) : path_(std::move(path)) {}

  // Reads what `*dirtyBits` says from the delegate, updates the draw data and clears the
  // bits it synced (a mesh that cannot be drawn, its topology invalid, leaves the others set).
  // `level` is the subdivision level this frame asks for (settings/--subdiv; the mesh's
  // stylized:refineLevel wins). `neededPrimvars` holds what the bound materials read (e.g.
  // "st"); offsets, normals, displayColor and displayOpacity are always read. `limitTessellation` >
  // 0 draws by patch/limit evaluation instead (RefinerInput::limitTessellation; level unused).
  void Sync(SceneDelegate& delegate, int level, DirtyBits* dirtyBits, FrameStats& stats,
            int limitTessellation = 0);

  const std::string& path() const { return path_; }
  // Frees the refiner and draw data and marks the mesh invalid (after running out of memory).
  void Release();
  bool IsValid() const { return valid_; }
  // Hidden, or skipped for a NaN or infinite world transform (reported by the delegate).
  bool IsVisible() const { return visible_ && finiteTransform_; }
  bool IsDoubleSided() const { return doubleSided_; }
  const glm::dmat4& worldTransform() const { return world_; }
  // Drawn through instances (SceneDelegate::IsInstanced): one refinement, one upload, one
  // instanced draw per material for all of these; worldTransform() is unused then.
  bool IsInstanced() const { return instanced_; }
  const std::vector<MeshInstance>& instances() const { return instances_; }
  // The world transforms the mesh is drawn with: its own, or each instance's.
  std::vector<glm::dmat4> DrawnTransforms() const;
  const MeshDrawData& drawData() const { return draw_; }
  const MeshRefiner& refiner() const { return refiner_; }
  // Attributes changed by the last Sync (bit i = DrawAttribute i; bit 31 = indices).
  uint32_t changedAttributes() const { return changed_; }
  void ClearChanged() { changed_ = 0; }
  // The prim's GPU buffers (created and filled by the render delegate), owned by the prim as
  // Hydra prims own theirs, so two render indices never share a mesh's buffers.
  GpuMesh* gpu() const { return gpu_.get(); }
  void SetGpu(std::unique_ptr<GpuMesh> gpu) { gpu_ = std::move(gpu); }
  // Grows [lo, hi] by the world-space box of the control points as drawn (each instance's
  // transform of their box, for an instanced mesh); false when it adds nothing.
  bool AddWorldBounds(glm::dvec3* lo, glm::dvec3* hi) const;
  // Object-space bounds of the refined points.
  glm::vec3 boundsMin() const { return boundsMin_; }
  glm::vec3 boundsMax() const { return boundsMax_; }
  // The primvar drawn as DrawAttribute::DetailSt ("st": none, the shaders read st itself). A
  // change takes effect at the next Sync with MeshDirty::Topology (a face-varying primvar needs
  // a refiner channel).
  const std::string& detailPrimvar() const { return detailPrimvar_; }
  void SetDetailPrimvar(const std::string& name) { detailPrimvar_ = name; }
  // A displayOpacity below 1 is authored: a material reading it draws this mesh transparent.
  bool HasTranslucentDisplayOpacity() const { return translucentDisplayOpacity_; }

 private:
  void SyncAtLevel(SceneDelegate& delegate, int level, DirtyBits* dirtyBits, FrameStats& stats,
                   int limitTessellation);
  bool SyncTopology(SceneDelegate& delegate, int level, int limitTessellation, FrameStats& stats);
  void SyncPoints(SceneDelegate& delegate);
  void SyncPrimvars(SceneDelegate& delegate);
  void SyncMaterials(SceneDelegate& delegate);
  // The primvars of kPrimvarAttributes, then detailPrimvar_'s (DetailSt) when it is not st.
  std::vector<std::pair<std::string, DrawAttribute>> DrawnPrimvars() const;
  std::optional<Primvar> BlendOffsetPoses(SceneDelegate& delegate,
                                          const std::optional<Primvar>& authored);
  // One primvar into draw attribute `a`, through the refiner path its interpolation needs.
  void RefinePrimvarInto(const Primvar& pv, DrawAttribute a);
  int ChannelFor(const std::string& primvarName) const;

  std::string path_;
  bool valid_ = false;
  bool visible_ = true;
  bool doubleSided_ = false;
  int refineLevel_ = -1;  // stylized:refineLevel, -1: the frame's level
  glm::dmat4 world_ = glm::dmat4(1.0);
  bool finiteTransform_ = true;
  bool instanced_ = false;
  std::vector<MeshInstance> instances_;
  MeshTopology topology_;
  std::vector<glm::vec3> coarsePoints_;  // as authored: the framing bounds
  int builtLevel_ = -1;
  int builtLimit_ = 0;  // the limitTessellation the refiner was built with
  MeshRefiner refiner_;
  // Primvars refined through face-varying channels (faceVarying and uniform ones), in
  // channel order; fixed when the topology is built.
  std::vector<std::string> channelPrimvars_;
  std::string detailPrimvar_ = "st";
  bool authoredNormals_ = false;  // scheme none with normals: drawn as authored
  bool translucentDisplayOpacity_ = false;
  MeshDrawData draw_;
  std::vector<int> triangleMaterial_;  // per refiner triangle: index into materialPaths_
  std::vector<std::string> materialPaths_;
  // Nothing uploaded yet: every attribute counts as changed, so a GPU mesh the delegate kept
  // under the same path from an earlier render index is rewritten whole (absent ones disabled).
  std::unique_ptr<GpuMesh> gpu_;
  uint32_t changed_ = ~0u;
  glm::vec3 boundsMin_ = glm::vec3(0), boundsMax_ = glm::vec3(0);
};

}  // namespace hds
