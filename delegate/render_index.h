#pragma once
// The render index: every prim of the scene by path, with the change tracker that says what
// each must re-read. Sync() brings all prims up to date for the delegate's current time,
// reading only what is dirty.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "delegate/camera_prim.h"
#include "delegate/change_tracker.h"
#include "delegate/light_prim.h"
#include "delegate/material_prim.h"
#include "delegate/mesh_prim.h"
#include "delegate/render_stats.h"
#include "delegate/scene_delegate.h"
#include "scene/render_settings_data.h"

namespace hds {

class RenderIndex {
 public:
  explicit RenderIndex(SceneDelegate& delegate);

  // Inserts every prim the scene delegate populates and tracks its time-varying bits.
  void Populate();
  // Moves to `time`: marks only the time-varying bits of each prim dirty.
  void SetTime(double time);
  // Syncs every dirty prim; `levelOverride` >= 0 replaces the settings' subdivision level.
  // Records its time as the "sync" phase of `stats`, and the prims it synced.
  void Sync(int levelOverride, FrameStats& stats);
  // After a session edit of `attribute` on `primPath` (Stage::SetValue): marks the bits of
  // exactly the prims it changes (SceneDelegate::EditedPrims).
  void MarkEdited(const std::string& primPath, const std::string& attribute);
  // N > 0: meshes drawn by patch/limit evaluation at tessellation rate N instead of uniform
  // levels (RefinerInput::limitTessellation; `bench accuracy`). 0, the default: uniform.
  void SetLimitTessellation(int rate);

  ChangeTracker& changeTracker() { return tracker_; }
  // Changes with every sync of anything but lights (meshes, cameras, materials, render settings,
  // subdivision level): an equal version means only lights changed in between.
  uint64_t surfaceVersion() const { return surfaceVersion_; }
  // No mesh, camera, material or render setting varies over time: the frames of the sequence
  // differ only in their lights.
  bool OnlyLightsVaryOverTime() const { return onlyLightsVary_; }
  // Meshes are handed out mutable to the render delegate, which fills their GPU buffers.
  const std::map<std::string, std::unique_ptr<MeshPrim>>& meshes() const { return meshes_; }
  const std::map<std::string, CameraPrim>& cameras() const { return cameras_; }
  const std::map<std::string, LightPrim>& lights() const { return lights_; }
  const std::map<std::string, std::unique_ptr<MaterialPrim>>& materials() const {
    return materials_;
  }
  const std::optional<RenderSettingsData>& settings() const { return settings_; }
  // A material by path, or the toon fallback for "" and for unknown paths.
  const MaterialPrim& MaterialFor(const std::string& path) const;
  // World-space bounds of the drawn meshes' control points (framing without a camera); false
  // when nothing is drawn.
  bool ComputeBounds(glm::dvec3* lo, glm::dvec3* hi) const;
  char upAxis() const { return upAxis_; }  // 'Y' or 'Z'
  // What `path` is, for an error about a camera that is not one (SceneDelegate::DescribePrim),
  // and where it is authored.
  std::string DescribePrim(const std::string& path, SourceLocation* where) const;

 private:
  // The primvar the mesh's materials read as their detail / stroke UV set ("st": st itself).
  std::string DetailPrimvarOf(const MeshPrim& mesh) const;
  SceneDelegate& delegate_;
  ChangeTracker tracker_;
  std::map<std::string, std::unique_ptr<MeshPrim>> meshes_;
  std::map<std::string, CameraPrim> cameras_;
  std::map<std::string, LightPrim> lights_;
  std::map<std::string, std::unique_ptr<MaterialPrim>> materials_;
  std::unique_ptr<MaterialPrim> fallbackMaterial_;
  std::optional<RenderSettingsData> settings_;
  bool settingsTimeVarying_ = false;
  bool settingsSynced_ = false;
  int limitTessellation_ = 0;
  uint64_t surfaceVersion_ = 0;
  int syncedLevel_ = -1;
  bool onlyLightsVary_ = true;
  char upAxis_ = 'Y';
};

}  // namespace hds
