#include "delegate/render_index.h"

#include <atomic>
#include <chrono>

#include "base/interrupt.h"

namespace hds {

namespace {
// Versions are unique over every index of the process, so a renderer shared by several indexes
// never mistakes one index's capture for another's.
uint64_t NewSurfaceVersion() {
  static std::atomic<uint64_t> last{0};
  return ++last;
}
}  // namespace

RenderIndex::RenderIndex(SceneDelegate& delegate)
    : delegate_(delegate),
      fallbackMaterial_(std::make_unique<MaterialPrim>("")),
      surfaceVersion_(NewSurfaceVersion()) {}

void RenderIndex::Populate() {
  for (const PrimEntry& entry : delegate_.Populate()) {
    const DirtyBits timeVarying = delegate_.TimeVaryingBits(entry.path);
    tracker_.Track(entry.path, timeVarying);
    if (entry.kind != PrimKind::Light && timeVarying != Dirty::Clean) onlyLightsVary_ = false;
    switch (entry.kind) {
      case PrimKind::Mesh:
        meshes_[entry.path] = std::make_unique<MeshPrim>(entry.path);
        break;
      case PrimKind::Camera:
        cameras_.emplace(entry.path, CameraPrim(entry.path));
        break;
      case PrimKind::Light:
        lights_.emplace(entry.path, LightPrim(entry.path));
        break;
      case PrimKind::Material:
        materials_[entry.path] = std::make_unique<MaterialPrim>(entry.path);
        break;
    }
  }
  // Render settings vary over time only when one of their attributes is sampled.
  if (std::optional<RenderSettingsData> s = delegate_.GetRenderSettings())
    settingsTimeVarying_ = delegate_.AreRenderSettingsTimeVarying(s->path);
  if (settingsTimeVarying_) onlyLightsVary_ = false;
  upAxis_ = delegate_.GetUpAxis();
}

void RenderIndex::SetTime(double time) {
  if (time == delegate_.time() && settingsSynced_) return;
  delegate_.SetTime(time);
  tracker_.MarkTimeVarying();
  if (settingsTimeVarying_) settingsSynced_ = false;
}

void RenderIndex::Sync(int levelOverride, FrameStats& stats) {
  const auto start = std::chrono::steady_clock::now();
  if (!settingsSynced_) {
    settings_ = delegate_.GetRenderSettings();
    settingsSynced_ = true;
    surfaceVersion_ = NewSurfaceVersion();
  }
  for (auto& [path, material] : materials_) {
    DirtyBits bits = tracker_.GetDirty(path);
    if (bits) {
      material->Sync(delegate_, &bits);
      tracker_.Clean(path, Dirty::AllDirty);
      stats.syncedPrims.push_back(path);
      surfaceVersion_ = NewSurfaceVersion();
    }
  }
  for (auto& [path, camera] : cameras_) {
    DirtyBits bits = tracker_.GetDirty(path);
    if (!bits) continue;
    camera.Sync(delegate_, &bits);
    tracker_.Clean(path, Dirty::AllDirty);
    stats.syncedPrims.push_back(path);
    surfaceVersion_ = NewSurfaceVersion();
  }
  for (auto& [path, light] : lights_) {
    DirtyBits bits = tracker_.GetDirty(path);
    if (!bits) continue;
    light.Sync(delegate_, &bits);
    tracker_.Clean(path, Dirty::AllDirty);
    stats.syncedPrims.push_back(path);
  }
  const int level = levelOverride >= 0 ? levelOverride
                    : settings_        ? settings_->subdivisionLevel
                                       : RenderSettingsData{}.subdivisionLevel;
  if (level != syncedLevel_) surfaceVersion_ = NewSurfaceVersion();
  syncedLevel_ = level;
  for (auto& [path, mesh] : meshes_) {
    ThrowIfInterrupted();  // refining thousands of meshes takes long: act on a signal within it
    DirtyBits bits = tracker_.GetDirty(path);
    if (bits) stats.syncedPrims.push_back(path);
    const bool wasValid = mesh->IsValid();
    // A changed level is a topology change, whatever the tracker says.
    mesh->Sync(delegate_, level, &bits, stats, limitTessellation_);
    // The UV set its materials read for detail lighting or strokes: a material edit can change
    // it without the mesh being dirty. The first material's wins on a mesh whose materials name
    // different ones.
    const std::string detail = DetailPrimvarOf(*mesh);
    if (mesh->IsValid() && detail != mesh->detailPrimvar()) {
      mesh->SetDetailPrimvar(detail);
      DirtyBits again = MeshDirty::Topology;  // a face-varying primvar needs its refiner channel
      mesh->Sync(delegate_, level, &again, stats, limitTessellation_);
      surfaceVersion_ = NewSurfaceVersion();
    }
    // A mesh that stays undrawable changes no surface (its pending bits do not either).
    if (tracker_.GetDirty(path) && (wasValid || mesh->IsValid()))
      surfaceVersion_ = NewSurfaceVersion();
    // What the mesh could not sync yet stays dirty for the frame it becomes drawable.
    tracker_.Clean(path, ~bits);
  }
  stats.AddTime(
      "sync",
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
}

std::string RenderIndex::DetailPrimvarOf(const MeshPrim& mesh) const {
  for (const MaterialRange& range : mesh.drawData().ranges) {
    const std::string& name = MaterialFor(range.materialPath).detailPrimvar();
    if (name != "st") return name;
  }
  return "st";
}

void RenderIndex::SetLimitTessellation(int rate) {
  limitTessellation_ = rate;
  surfaceVersion_ = NewSurfaceVersion();
}

const MaterialPrim& RenderIndex::MaterialFor(const std::string& path) const {
  auto it = materials_.find(path);
  return it == materials_.end() ? *fallbackMaterial_ : *it->second;
}

void RenderIndex::MarkEdited(const std::string& primPath, const std::string& attribute) {
  if (settings_ && settings_->path == primPath) settingsSynced_ = false;
  // Paths the index does not hold (prims not populated) are ignored by the tracker.
  for (const auto& [path, bits] : delegate_.EditedPrims(primPath, attribute))
    tracker_.MarkDirty(path, bits);
}

bool RenderIndex::ComputeBounds(glm::dvec3* lo, glm::dvec3* hi) const {
  *lo = glm::dvec3(1e300);
  *hi = glm::dvec3(-1e300);
  bool any = false;
  for (const auto& [path, mesh] : meshes_)
    if (mesh->IsValid() && mesh->IsVisible()) any = mesh->AddWorldBounds(lo, hi) || any;
  return any;
}

std::string RenderIndex::DescribePrim(const std::string& path, SourceLocation* where) const {
  *where = delegate_.PrimLocation(path);
  return delegate_.DescribePrim(path);
}

}  // namespace hds
