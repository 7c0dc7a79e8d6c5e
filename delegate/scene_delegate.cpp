#include "delegate/scene_delegate.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "delegate/finite_values.h"
#include "schemas/point_instancer.h"
#include "schemas/xformable.h"

namespace hds {

namespace {

// Prim types a renderer meets in real files that this one does not draw.
bool IsUndrawnGeometry(const Prim& prim) {
  static const char* kTypes[] = {"Points", "BasisCurves",   "NurbsCurves", "NurbsPatch",
                                 "Volume", "HermiteCurves", "TetMesh"};
  for (const char* t : kTypes)
    if (prim.typeName() == t) return true;
  return false;
}

bool IsBeneathPointInstancer(const Prim& prim) {
  for (const Prim* p = prim.parent(); p; p = p->parent())
    if (p->typeName() == "PointInstancer") return true;
  return false;
}

bool AnyAttributeVaries(const Prim& prim, std::initializer_list<const char*> names) {
  for (const char* name : names) {
    const Attribute* a = prim.GetAttribute(name);
    if (a && !a->isFallback && a->IsTimeVarying()) return true;
  }
  return false;
}

// Any attribute of the prim's own but its transform's varies over time.
bool ParamsVary(const Prim& prim) {
  for (const auto& [name, attr] : prim.attributes())
    if (!IsTransformAttribute(name) && attr.IsTimeVarying()) return true;
  return false;
}

// The prim, and the line of its attribute `name` when authored.
SourceLocation At(const Prim& prim, const char* name) {
  SourceLocation where = prim.where();
  const Attribute* a = prim.GetAttribute(name);
  if (a && !a->isFallback) where.file = a->where.file, where.line = a->where.line;
  where.prim = prim.path();
  return where;
}

// A NaN or infinite primvar value would reach the pixels it shades: the primvar is reported
// (once: bounds and sync both ask) and dropped, so the mesh renders as if it were not authored.
std::optional<Primvar> FiniteOrNothing(const Prim& prim, std::optional<Primvar> primvar,
                                       const char* attribute, const char* instead, double time,
                                       Diagnostics& diag) {
  if (!primvar) return primvar;
  const long bad = primvar->value.FirstNonFiniteElement();
  if (bad < 0) return primvar;
  diag.Warning(At(prim, attribute), std::string(attribute) + "[" + std::to_string(bad) +
                                        "] is NaN or infinite at time " + NumberText(time) + "; " +
                                        instead);
  return std::nullopt;
}

}  // namespace

bool IncludedPurposes::Includes(const std::string& purpose) const {
  return purpose == "render"  ? render
         : purpose == "proxy" ? proxy
         : purpose == "guide" ? guide
                              : true;  // default
}

SceneDelegate::SceneDelegate(const Stage& stage, Diagnostics& diag, IncludedPurposes purposes)
    : stage_(stage), diag_(diag), purposes_(purposes) {}

bool SceneDelegate::IsPopulated(const Prim& prim) const {
  return purposes_.Includes(ComputePurpose(prim)) && !IsBeneathPointInstancer(prim) &&
         !nativeCopyOf_.count(prim.path());
}

// Nested instancers deeper than this are taken for a cycle (a prototype containing its own
// instancer) and not expanded.
constexpr int kMaxInstancerDepth = 8;

void SceneDelegate::ExpandPointInstancer(const Prim& instancer, const glm::dmat4& instancerWorld,
                                         const std::string& namePrefix, int depth, bool hidden) {
  if (depth >= kMaxInstancerDepth) {
    diag_.Warning(At(instancer, "prototypes"),
                  "PointInstancers nested more than " + std::to_string(kMaxInstancerDepth) +
                      " deep (a prototype that instances itself?); the deeper ones are skipped");
    return;
  }
  const PointInstancerData data = ReadPointInstancer(stage_, instancer, time_, diag_);
  for (const PointInstance& inst : data.instances) {
    const Prim* proto = Find(data.prototypes[inst.protoIndex]);
    const std::string name = namePrefix + "[" + std::to_string(inst.id) + "]";
    // USD: the prototype root's own local transform, then the instance's, then the
    // instancer's world transform; the prototype root's ancestors do not take part.
    ExpandPrototype(*proto, instancerWorld * inst.transform * ComputeLocalTransform(*proto, time_),
                    name, proto->path(), depth, hidden);
  }
}

void SceneDelegate::ExpandPrototype(const Prim& prim, const glm::dmat4& world,
                                    const std::string& name, const std::string& protoRoot,
                                    int depth, bool hidden) {
  if (!prim.IsActive()) return;
  // Hidden prims still make their gprims instanced (with no instance): drawn in place, they
  // would show the prototype, and visibility may change over time.
  hidden = hidden || prim.Get("visibility", time_).AsString() == "invisible";
  if (IsDrawnGprim(prim)) {
    std::vector<MeshInstance>& list = instances_[prim.path()];
    if (!hidden && purposes_.Includes(ComputePurpose(prim))) list.push_back({world, name});
  } else if (prim.typeName() == "PointInstancer" && prim.path() != protoRoot) {
    // A nested instancer's instances are named inside the outer instance.
    ExpandPointInstancer(prim, world, name + prim.path().substr(protoRoot.size()), depth + 1,
                         hidden);
    return;
  } else if (prim.typeName() == "PointInstancer") {
    ExpandPointInstancer(prim, world, name, depth + 1, hidden);
    return;
  }
  for (const Prim* child : prim.children()) {
    if (child->specifier() != Specifier::Def) continue;
    ExpandPrototype(*child, world * ComputeLocalTransform(*child, time_), name, protoRoot, depth,
                    hidden);
  }
}

void SceneDelegate::MapNativeInstances() {
  if (nativeMapped_) return;
  nativeMapped_ = true;
  std::map<std::string, const Prim*> firstOfKey;
  for (const Prim* prim : stage_.Traverse()) {
    if (prim->instanceKey().empty() || IsBeneathPointInstancer(*prim)) continue;
    auto [it, first] = firstOfKey.emplace(prim->instanceKey(), prim);
    if (first) continue;
    const Prim& proto = *it->second;
    // Every gprim of the copy maps to the prototype's gprim at the same relative path; one
    // whose material differs (bound above the instance root) stays drawn as itself.
    std::vector<const Prim*> stack = {prim};
    while (!stack.empty()) {
      const Prim* p = stack.back();
      stack.pop_back();
      for (const Prim* c : p->children()) stack.push_back(c);
      if (!IsDrawnGprim(*p)) continue;
      const Prim* target = Find(proto.path() + p->path().substr(prim->path().size()));
      if (target && IsDrawnGprim(*target) && target->typeName() == p->typeName() &&
          ComputeBoundMaterial(stage_, *p, nullptr) ==
              ComputeBoundMaterial(stage_, *target, nullptr))
        nativeCopyOf_[p->path()] = target->path();
    }
  }
}

const std::map<std::string, std::vector<MeshInstance>>& SceneDelegate::Instances() {
  MapNativeInstances();
  if (instancesValid_ && instancesTime_ == time_) return instances_;
  instances_.clear();
  for (const Prim* prim : stage_.Traverse()) {
    if (prim->typeName() != "PointInstancer" || IsBeneathPointInstancer(*prim) ||
        !purposes_.Includes(ComputePurpose(*prim)))
      continue;
    ExpandPointInstancer(*prim, ComputeWorldTransform(*prim, time_), prim->path(), 0,
                         !IsVisible(*prim, time_));
  }
  // Native copies: the prototype's gprim draws each copy at the copy's own world transform.
  for (const auto& [copy, proto] : nativeCopyOf_) {
    const Prim* c = Find(copy);
    std::vector<MeshInstance>& list = instances_[proto];
    if (c && IsVisible(*c, time_)) list.push_back({ComputeWorldTransform(*c, time_), copy});
  }
  // Once instanced, always: at a time without instances a gprim draws nothing, not itself.
  for (const std::string& path : everInstanced_) instances_[path];
  for (const auto& [path, list] : instances_) everInstanced_.insert(path);
  // An instanced gprim that is also drawn where it stands is one more instance of itself.
  for (auto& [path, list] : instances_) {
    const Prim* prim = Find(path);
    if (prim && IsPopulated(*prim) && IsVisible(*prim, time_))
      list.insert(list.begin(), {ComputeWorldTransform(*prim, time_), path});
  }
  for (auto& [path, list] : instances_) {
    size_t bad = 0;
    for (auto it = list.begin(); it != list.end();)
      if (!FirstNonFinite(it->world).empty())
        it = list.erase(it), ++bad;
      else
        ++it;
    if (bad)
      diag_.Warning(At(*Find(path), "xformOpOrder"),
                    std::to_string(bad) + " instance transform(s) NaN or infinite at time " +
                        NumberText(time_) + "; those instances are skipped");
  }
  instancesTime_ = time_;
  instancesValid_ = true;
  return instances_;
}

bool SceneDelegate::IsInstanced(const std::string& path) { return Instances().count(path) > 0; }

std::vector<MeshInstance> SceneDelegate::GetInstances(const std::string& path) {
  auto it = Instances().find(path);
  return it == instances_.end() ? std::vector<MeshInstance>{} : it->second;
}

bool SceneDelegate::InstancingVaries() const {
  if (instancingVaries_) return *instancingVaries_;  // memoized: asked per instanced mesh
  instancingVaries_ = false;
  for (const Prim* prim : stage_.Traverse()) {
    if (prim->typeName() == "PointInstancer" &&
        (IsPointInstancerTimeVarying(*prim) || IsTransformTimeVarying(*prim) ||
         AnyAttributeVaries(*prim, {"visibility"})))
      return *(instancingVaries_ = true);
  }
  for (const auto& [copy, proto] : nativeCopyOf_)
    if (const Prim* c = Find(copy); c && IsTransformTimeVarying(*c))
      return *(instancingVaries_ = true);
  return false;
}

const Prim* SceneDelegate::Find(const std::string& path) const { return stage_.GetPrim(path); }

// The traversal, then the instanced prototypes outside it (under a class, say): those are
// drawn through their instances.
std::vector<const Prim*> SceneDelegate::TraversalWithPrototypes() {
  std::vector<const Prim*> prims = stage_.Traverse();
  std::set<std::string> traversed;
  for (const Prim* prim : prims) traversed.insert(prim->path());
  for (const auto& [path, list] : Instances())
    if (!traversed.count(path))
      if (const Prim* prim = Find(path)) prims.push_back(prim);
  return prims;
}

std::vector<PrimEntry> SceneDelegate::Populate() {
  std::vector<PrimEntry> entries;
  std::set<std::string> materials;
  std::set<std::string> skippedTypes;
  // Instanced gprims are mesh prims too, wherever they stand (beneath an instancer mostly).
  const auto& instanced = Instances();
  const std::vector<const Prim*> prims = TraversalWithPrototypes();
  for (const Prim* prim : prims) {
    const bool isInstanced = instanced.count(prim->path()) > 0;
    if (!IsPopulated(*prim) && !isInstanced) continue;
    if (IsDrawnGprim(*prim)) {
      entries.push_back({prim->path(), PrimKind::Mesh});
      std::string bound = ComputeBoundMaterial(stage_, *prim, &diag_);
      if (!bound.empty()) materials.insert(bound);
      if (prim->IsA("Mesh")) {
        for (const GeomSubset& subset : ReadGeomSubsets(*prim, time_)) {
          if (const Prim* sp = Find(subset.path)) {
            std::string sb = ComputeBoundMaterial(stage_, *sp, &diag_);
            if (!sb.empty()) materials.insert(sb);
          }
        }
      }
    } else if (prim->IsA("Camera")) {
      entries.push_back({prim->path(), PrimKind::Camera});
    } else if (IsLight(*prim)) {
      if (ReadLight(*prim, time_).type == LightType::Unsupported) {
        diag_.Warning(prim->where(),
                      "light type '" + prim->typeName() +
                          "' is not supported (DistantLight, SphereLight are); skipped");
        continue;
      }
      entries.push_back({prim->path(), PrimKind::Light});
    } else if (IsUndrawnGeometry(*prim) && skippedTypes.insert(prim->typeName()).second) {
      diag_.Warning(prim->where(), "prim type '" + prim->typeName() + "' is not drawn; skipped");
    }
  }
  for (const std::string& m : materials) {
    if (const Prim* mp = Find(m); mp && mp->IsA("Material")) {
      entries.push_back({m, PrimKind::Material});
    } else {
      diag_.Warning({}, "bound material '" + m + "' does not exist; the toon fallback is used",
                    StrictClass::MissingMaterial);
    }
  }
  return entries;
}

DirtyBits SceneDelegate::TimeVaryingBits(const std::string& path) const {
  const Prim* prim = Find(path);
  if (!prim) return Dirty::Clean;
  DirtyBits bits = Dirty::Clean;
  if (IsDrawnGprim(*prim)) {
    if (IsTransformTimeVarying(*prim)) bits |= MeshDirty::Transform;
    if (const_cast<SceneDelegate*>(this)->IsInstanced(path) && InstancingVaries())
      bits |= MeshDirty::Transform | MeshDirty::Visibility;
    if (AnyAttributeVaries(*prim, {"visibility"})) bits |= MeshDirty::Visibility;
    if (prim->IsA("Mesh")) {
      if (IsTopologyTimeVarying(*prim))
        bits |= MeshDirty::Topology | MeshDirty::Points | MeshDirty::Primvar;
      if (ArePointsTimeVarying(*prim)) bits |= MeshDirty::Points;
      if (AnyAttributeVaries(*prim, {"normals"})) bits |= MeshDirty::Primvar;
      for (const std::string& name : PrimvarNames(*prim)) {
        std::optional<Primvar> pv = ReadPrimvar(*prim, name, 0.0);
        if (pv && pv->timeVarying) bits |= MeshDirty::Primvar;
      }
      // Light-driven poses are re-blended whenever their light or the mesh moves.
      if (const Relationship* rel = prim->GetRelationship("stylized:poseLight")) {
        for (const std::string& target : rel->targets) {
          const Prim* light = Find(target);
          if ((light && IsLightTimeVarying(*light)) || IsTransformTimeVarying(*prim))
            bits |= MeshDirty::Primvar;
        }
      }
    } else if (AnyAttributeVaries(*prim, {"radius", "size", "height", "axis"})) {
      bits |= MeshDirty::Points;
    }
  } else if (prim->IsA("Camera")) {
    if (IsTransformTimeVarying(*prim)) bits |= CameraDirty::Transform;
    if (ParamsVary(*prim)) bits |= CameraDirty::Params;
  } else if (IsLight(*prim)) {
    if (IsTransformTimeVarying(*prim)) bits |= LightDirty::Transform;
    if (ParamsVary(*prim)) bits |= LightDirty::Params;
  } else if (prim->IsA("Material")) {
    Diagnostics quiet;
    std::optional<MaterialNetwork> net = ReadMaterial(stage_, path, 0.0, quiet);
    if (net && net->timeVarying) bits |= MaterialDirty::Params;
  }
  return bits;
}

bool SceneDelegate::GetMeshTopology(const std::string& path, MeshTopology* topology) {
  const Prim* prim = Find(path);
  if (!prim) return false;
  if (IsImplicitShape(*prim)) {
    std::vector<glm::vec3> points;
    return TessellateImplicitShape(*prim, time_, topology, &points);
  }
  return ReadMeshTopology(*prim, time_, topology, diag_);
}

std::vector<glm::vec3> SceneDelegate::GetPoints(const std::string& path) {
  const Prim* prim = Find(path);
  if (!prim) return {};
  std::vector<glm::vec3> points;
  if (IsImplicitShape(*prim)) {
    MeshTopology topology;
    TessellateImplicitShape(*prim, time_, &topology, &points);
  } else {
    points = ReadPoints(*prim, time_);
  }
  const std::string bad = FirstNonFinite(points);
  if (bad.empty()) return points;
  // A warning (kept once) because bounds and sync both ask; the mesh is skipped, the rest
  // of the stage renders.
  diag_.Warning(At(*prim, IsImplicitShape(*prim) ? "radius" : "points"),
                (IsImplicitShape(*prim) ? "the shape's size gives " : "") + bad +
                    " = NaN or infinite at time " + NumberText(time_) + "; the mesh is skipped");
  return {};
}

std::optional<Primvar> SceneDelegate::GetPrimvar(const std::string& path, const std::string& name) {
  const Prim* prim = Find(path);
  if (!prim) return std::nullopt;
  return FiniteOrNothing(*prim, ReadPrimvar(*prim, name, time_, &diag_),
                         ("primvars:" + name).c_str(), "the primvar is not used", time_, diag_);
}

std::optional<Primvar> SceneDelegate::GetNormals(const std::string& path) {
  const Prim* prim = Find(path);
  if (!prim || !prim->IsA("Mesh")) return std::nullopt;
  return FiniteOrNothing(*prim, ReadNormals(*prim, time_, &diag_), "normals",
                         "the normals are computed from the points instead", time_, diag_);
}

std::vector<GeomSubset> SceneDelegate::GetGeomSubsets(const std::string& path) {
  const Prim* prim = Find(path);
  if (!prim || !prim->IsA("Mesh")) return {};
  return ReadGeomSubsets(*prim, time_);
}

std::string SceneDelegate::GetMaterialId(const std::string& path) {
  const Prim* prim = Find(path);
  return prim ? ComputeBoundMaterial(stage_, *prim, &diag_) : std::string();
}

std::string SceneDelegate::GetSubsetMaterialId(const std::string& subsetPath) {
  return GetMaterialId(subsetPath);
}

glm::dmat4 SceneDelegate::GetTransform(const std::string& path) {
  const Prim* prim = Find(path);
  if (!prim) return glm::dmat4(1.0);
  const glm::dmat4 world = ComputeWorldTransform(*prim, time_);
  if (!FirstNonFinite(world).empty())
    diag_.Warning(At(*prim, "xformOpOrder"),
                  "the world transform (of the prim or an ancestor) is NaN or infinite at time " +
                      NumberText(time_) + "; the prim is skipped");
  return world;
}

bool SceneDelegate::GetVisible(const std::string& path) {
  const Prim* prim = Find(path);
  return prim && IsVisible(*prim, time_);
}

bool SceneDelegate::GetDoubleSided(const std::string& path) {
  const Prim* prim = Find(path);
  return prim && prim->Get("doubleSided", time_).AsBool(false);
}

int SceneDelegate::GetRefineLevel(const std::string& path) {
  const Prim* prim = Find(path);
  if (!prim) return -1;
  const Attribute* a = prim->GetAttribute("stylized:refineLevel");
  if (!a || a->isFallback) return -1;
  return a->Get(time_).AsInt(-1);
}

SceneDelegate::OffsetPoses SceneDelegate::GetOffsetPoses(const std::string& meshPath) {
  OffsetPoses poses;
  const Prim* prim = Find(meshPath);
  if (!prim) return poses;
  const std::string prefix = "stylized:diffuseOffset:pose:";
  for (const std::string& name : PrimvarNames(*prim)) {
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string pose = name.substr(prefix.size());
    const Attribute* dir = prim->GetAttribute("stylized:pose:" + pose + ":lightDirection");
    if (!dir || !dir->Get(time_).HasValue()) {
      diag_.Warning(prim->where(), "offset pose '" + pose + "' has no stylized:pose:" + pose +
                                       ":lightDirection; the pose is ignored");
      continue;
    }
    poses.primvarNames.push_back(name);
    poses.lightDirections.push_back(dir->Get(time_).AsVec3());
  }
  if (const Relationship* rel = prim->GetRelationship("stylized:poseLight"))
    if (!rel->targets.empty()) poses.lightPath = rel->targets.front();
  if (!poses.primvarNames.empty() && poses.lightPath.empty()) {
    diag_.Warning(prim->where(),
                  "offset poses without rel stylized:poseLight; the poses are ignored");
    poses.primvarNames.clear();
  }
  return poses;
}

std::optional<glm::dvec3> SceneDelegate::GetLightDirectionInObjectSpace(
    const std::string& lightPath, const std::string& meshPath) {
  const Prim* light = Find(lightPath);
  const Prim* mesh = Find(meshPath);
  if (!light || !mesh || !IsLight(*light)) return std::nullopt;
  const LightData data = ReadLight(*light, time_);
  if (!FirstNonFinite(data).empty()) return std::nullopt;  // GetLight reports it
  const glm::dmat4 toObject = glm::inverse(ComputeWorldTransform(*mesh, time_));
  if (data.type == LightType::Distant)  // toward the light: against its direction of travel
    return glm::normalize(glm::dvec3(toObject * glm::dvec4(-data.Direction(), 0.0)));
  const glm::dvec3 p = glm::dvec3(toObject * glm::dvec4(data.Position(), 1.0));
  return glm::length(p) > 0 ? std::optional<glm::dvec3>(glm::normalize(p)) : std::nullopt;
}

CameraData SceneDelegate::GetCamera(const std::string& path) {
  const Prim* prim = Find(path);
  if (!prim) return CameraData{};
  CameraData camera = ReadCamera(*prim, time_);
  const std::string bad = FirstNonFinite(camera);
  if (!bad.empty()) {
    diag_.Warning(At(*prim, bad.c_str()), "camera " + bad + " is NaN or infinite at time " +
                                              NumberText(time_) + "; the camera is skipped");
  } else if (!camera.orthographic && camera.focalLength <= 0.0) {
    diag_.Warning(At(*prim, "focalLength"),
                  "focalLength " + NumberText(camera.focalLength) + " is not positive; 50 is used");
  }
  return camera;
}

LightData SceneDelegate::GetLight(const std::string& path) {
  const Prim* prim = Find(path);
  if (!prim) return LightData{};
  LightData light = ReadLight(*prim, time_);
  const std::string bad = FirstNonFinite(light);
  if (!bad.empty())
    diag_.Warning(At(*prim, ("inputs:" + bad).c_str()),
                  "light " + bad + " is NaN or infinite at time " + NumberText(time_) +
                      "; the light is skipped");
  return light;
}

std::optional<MaterialNetwork> SceneDelegate::GetMaterialResource(const std::string& path) {
  return ReadMaterial(stage_, path, time_, diag_);
}

std::optional<RenderSettingsData> SceneDelegate::GetRenderSettings() {
  return ReadRenderSettings(stage_, time_);
}

SourceLocation SceneDelegate::PrimLocation(const std::string& path) const {
  const Prim* prim = Find(path);
  SourceLocation where;
  if (!prim) {
    where.file = stage_.rootLayer().identifier;
    return where;
  }
  where = prim->where();
  where.prim = path;
  return where;
}

std::string SceneDelegate::DescribePrim(const std::string& path) const {
  const Prim* prim = Find(path);
  if (!prim) return "no prim of the stage";
  return "a " + (prim->typeName().empty() ? std::string("typeless prim") : prim->typeName());
}

char SceneDelegate::GetUpAxis() const { return stage_.upAxis(); }

bool SceneDelegate::AreRenderSettingsTimeVarying(const std::string& path) const {
  if (const Prim* p = Find(path))
    for (const auto& [name, attr] : p->attributes())
      if (attr.IsTimeVarying()) return true;
  return false;
}

}  // namespace hds
