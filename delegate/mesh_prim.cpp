#include "delegate/mesh_prim.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <numeric>

#include "base/memory_budget.h"
#include "delegate/finite_values.h"
#include "shading/light_poses.h"

namespace hds {

namespace {

// The primvars a draw vertex carries, besides points and normals.
const DrawAttribute kPrimvarAttributes[] = {
    DrawAttribute::St, DrawAttribute::DiffuseOffset, DrawAttribute::SpecularOffset,
    DrawAttribute::DisplayColor, DrawAttribute::DisplayOpacity};

bool NeedsChannel(Interpolation i) {
  return i == Interpolation::FaceVarying || i == Interpolation::Uniform;
}

// Face-varying value index per face-vertex for a primvar refined through a channel.
std::vector<int> ChannelIndices(const Primvar& pv, const MeshTopology& topo) {
  std::vector<int> indices;
  if (pv.interpolation == Interpolation::Uniform) {
    for (size_t f = 0; f < topo.faceVertexCounts.size(); ++f)
      indices.insert(indices.end(), topo.faceVertexCounts[f], int(f));
  } else if (!pv.indices.empty()) {
    indices = pv.indices;  // indexed face-varying: the channel refines the value table
  } else {
    indices.resize(topo.faceVertexIndices.size());
    std::iota(indices.begin(), indices.end(), 0);
  }
  return indices;
}

// Peak memory per refined face of a uniformly refined mesh (refiner levels, draw data, its
// GPU copy): 577 and 503 bytes measured at levels 3 and 4 of a 10k-quad grid
// (docs/input-validation.md); rounded up.
constexpr double kBytesPerRefinedFace = 600.0;

// Faces after `level` uniform refinements: an n-gon becomes n quads, then each quad 4.
double RefinedBytes(const MeshTopology& topology, int level) {
  double faces = 0;
  const bool loop = topology.scheme == SubdivisionScheme::Loop;
  for (int n : topology.faceVertexCounts)
    faces += level == 0 ? 1.0 : (n == 4 || (loop && n == 3) ? 4.0 : double(n));
  faces *= std::pow(4.0, std::max(0, level - 1));
  return faces * kBytesPerRefinedFace;
}

// The highest level up to `level` whose refinement fits `budget` (at least 0).
int LevelWithinBudget(const MeshTopology& topology, int level, size_t budget) {
  while (level > 0 && RefinedBytes(topology, level) > double(budget)) --level;
  return level;
}

SourceLocation PrimLocation(const std::string& path) {
  SourceLocation where;
  where.prim = path;
  return where;
}

}  // namespace

std::vector<glm::dmat4> MeshPrim::DrawnTransforms() const {
  if (!instanced_) return {world_};
  std::vector<glm::dmat4> out;
  out.reserve(instances_.size());
  for (const MeshInstance& i : instances_) out.push_back(i.world);
  return out;
}

bool MeshPrim::AddWorldBounds(glm::dvec3* lo, glm::dvec3* hi) const {
  bool any = false;
  auto add = [&](const glm::dmat4& world, const std::vector<glm::vec3>& points) {
    for (const glm::vec3& p : points) {
      const glm::dvec3 w = glm::dvec3(world * glm::dvec4(glm::dvec3(p), 1.0));
      if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z)) continue;
      *lo = glm::min(*lo, w);
      *hi = glm::max(*hi, w);
      any = true;
    }
  };
  if (!instanced_) {
    add(world_, coarsePoints_);
    return any;
  }
  // The points' box in each instance: exact enough for framing, cheap for thousands.
  glm::vec3 plo(1e30f), phi(-1e30f);
  for (const glm::vec3& p : coarsePoints_) plo = glm::min(plo, p), phi = glm::max(phi, p);
  if (plo.x > phi.x) return false;
  std::vector<glm::vec3> corners;
  for (int c = 0; c < 8; ++c)
    corners.emplace_back(c & 1 ? phi.x : plo.x, c & 2 ? phi.y : plo.y, c & 4 ? phi.z : plo.z);
  for (const MeshInstance& inst : instances_) add(inst.world, corners);
  return any;
}

void MeshPrim::Release() {
  valid_ = false;
  refiner_ = MeshRefiner();
  draw_ = MeshDrawData();
  topology_ = MeshTopology();
  coarsePoints_.clear();
  channelPrimvars_.clear();
  changed_ = ~0u;
}

int MeshPrim::ChannelFor(const std::string& primvarName) const {
  auto it = std::find(channelPrimvars_.begin(), channelPrimvars_.end(), primvarName);
  return it == channelPrimvars_.end() ? -1 : int(it - channelPrimvars_.begin());
}

void MeshPrim::Sync(SceneDelegate& delegate, int level, DirtyBits* dirtyBits, FrameStats& stats,
                    int limitTessellation) {
  if (*dirtyBits & MeshDirty::RefineLevel) refineLevel_ = delegate.GetRefineLevel(path_);
  if (refineLevel_ >= 0) level = refineLevel_;
  try {
    SyncAtLevel(delegate, level, dirtyBits, stats, limitTessellation);
  } catch (const std::bad_alloc&) {
    // Refinement grows 4x per level: name the mesh and the level instead of aborting, and do
    // not retry the same level every frame.
    Release();
    builtLevel_ = level;
    builtLimit_ = limitTessellation;
    *dirtyBits = Dirty::Clean;
    delegate.diagnostics().Error(PrimLocation(path_),
                                 "out of memory refining the mesh at subdivision level " +
                                     std::to_string(level) + "; the mesh is skipped");
  }
}

void MeshPrim::SyncAtLevel(SceneDelegate& delegate, int level, DirtyBits* dirtyBits,
                           FrameStats& stats, int limitTessellation) {
  DirtyBits bits = *dirtyBits;
  if (level != builtLevel_ || limitTessellation != builtLimit_) bits |= MeshDirty::Topology;

  // A mesh that cannot be drawn syncs nothing else: the other dirty bits stay set, so the
  // frame in which its topology becomes valid reads its transform, visibility, ... too.
  if (bits & MeshDirty::Topology) {
    if (!SyncTopology(delegate, level, limitTessellation, stats)) {
      *dirtyBits = bits & ~MeshDirty::Topology;
      return;
    }
    bits |= MeshDirty::Points | MeshDirty::Primvar | MeshDirty::MaterialId;
  }
  if (!valid_) {
    *dirtyBits = bits & ~MeshDirty::Topology;
    return;
  }
  if (bits & (MeshDirty::Points | MeshDirty::Primvar)) {
    if (bits & MeshDirty::Points) SyncPoints(delegate);
    SyncPrimvars(delegate);
    stats.evaluatedMeshes.push_back(path_);
  }
  if (bits & MeshDirty::MaterialId) SyncMaterials(delegate);
  if (bits & MeshDirty::DoubleSided) doubleSided_ = delegate.GetDoubleSided(path_);
  instanced_ = delegate.IsInstanced(path_);
  if (instanced_) {
    // Visibility and finiteness are per instance: the delegate leaves out hidden and bad ones.
    if (bits & (MeshDirty::Transform | MeshDirty::Visibility))
      instances_ = delegate.GetInstances(path_);
    visible_ = !instances_.empty();
    finiteTransform_ = true;
  } else {
    if (bits & MeshDirty::Transform) {
      world_ = delegate.GetTransform(path_);
      finiteTransform_ = FirstNonFinite(world_).empty();
    }
    if (bits & MeshDirty::Visibility) visible_ = delegate.GetVisible(path_);
  }
  *dirtyBits = Dirty::Clean;
}

bool MeshPrim::SyncTopology(SceneDelegate& delegate, int level, int limitTessellation,
                            FrameStats& stats) {
  MeshTopology topology;
  if (!delegate.GetMeshTopology(path_, &topology)) {
    valid_ = false;
    return false;
  }
  // Which primvars need a face-varying channel is part of the topology build.
  std::vector<std::string> channels;
  std::vector<std::vector<int>> channelIndices;
  std::optional<Primvar> normals = delegate.GetNormals(path_);
  authoredNormals_ = topology.scheme == SubdivisionScheme::None && normals.has_value();
  for (const auto& [name, a] : DrawnPrimvars()) {
    std::optional<Primvar> pv = delegate.GetPrimvar(path_, name);
    if (pv && NeedsChannel(pv->interpolation) &&
        std::find(channels.begin(), channels.end(), pv->name) == channels.end()) {
      channels.push_back(pv->name);
      channelIndices.push_back(ChannelIndices(*pv, topology));
    }
  }
  if (authoredNormals_ && NeedsChannel(normals->interpolation)) {
    channels.push_back("normals");
    channelIndices.push_back(ChannelIndices(*normals, topology));
  }

  int effectiveLevel = topology.scheme == SubdivisionScheme::None ? 0 : level;
  if (limitTessellation == 0 && effectiveLevel > 0) {
    // Estimated before refining: each level quadruples the faces.
    const int fitting = LevelWithinBudget(topology, effectiveLevel, MemoryBudgetBytes());
    if (fitting < effectiveLevel)
      delegate.diagnostics().Warning(
          PrimLocation(path_),
          "refining the mesh at subdivision level " + std::to_string(effectiveLevel) +
              " needs about " + MemoryText(RefinedBytes(topology, effectiveLevel)) +
              ", over the memory limit of " + MemoryText(double(MemoryBudgetBytes())) +
              " (--memory-limit); refined to level " + std::to_string(fitting) + " instead");
    effectiveLevel = fitting;
  }
  if (refiner_.IsBuilt() && topology == topology_ && limitTessellation == builtLimit_ &&
      (limitTessellation > 0 || effectiveLevel == refiner_.Level()) &&
      channels == channelPrimvars_) {
    builtLevel_ = level;
    return true;  // time-varying topology that did not actually change: keep the refiner
  }

  RefinerInput input;
  input.topology = topology;
  input.level = effectiveLevel;
  input.limitTessellation = limitTessellation;
  input.faceVaryingIndices = std::move(channelIndices);
  std::string error;
  MeshRefiner refiner;
  if (!refiner.Build(input, &error)) {
    delegate.diagnostics().Error(PrimLocation(path_), "mesh skipped: " + error,
                                 StrictClass::SkippedMesh);
    valid_ = false;
    return false;
  }
  refiner_ = std::move(refiner);
  topology_ = std::move(topology);
  channelPrimvars_ = std::move(channels);
  builtLevel_ = level;
  builtLimit_ = limitTessellation;
  valid_ = true;
  draw_.indices = refiner_.Triangles();
  draw_.drawVertexCount = refiner_.DrawVertexCount();
  changed_ |= 1u << 31;
  stats.refinedMeshes.push_back(path_);
  return true;
}

void MeshPrim::SyncPoints(SceneDelegate& delegate) {
  std::vector<glm::vec3> points = delegate.GetPoints(path_);
  if (points.empty() && refiner_.CoarseVertexCount() > 0) {
    valid_ = false;  // NaN or infinite points: GetPoints said so
    return;
  }
  if (int(points.size()) < refiner_.CoarseVertexCount()) {
    delegate.diagnostics().Error(PrimLocation(path_),
                                 "points has " + std::to_string(points.size()) +
                                     " elements, the topology needs " +
                                     std::to_string(refiner_.CoarseVertexCount()) + "; skipped",
                                 StrictClass::SkippedMesh);
    valid_ = false;
    return;
  }
  coarsePoints_ = points;
  std::vector<float> refined;
  refiner_.RefineVertex(&points[0].x, 3, &refined);
  refiner_.GatherVertexToDraw(refined, 3, &draw_.attributes[int(DrawAttribute::Position)]);
  changed_ |= 1u << int(DrawAttribute::Position);

  boundsMin_ = glm::vec3(1e30f);
  boundsMax_ = glm::vec3(-1e30f);
  for (size_t i = 0; i + 2 < refined.size(); i += 3) {
    const glm::vec3 p(refined[i], refined[i + 1], refined[i + 2]);
    boundsMin_ = glm::min(boundsMin_, p);
    boundsMax_ = glm::max(boundsMax_, p);
  }
  if (!authoredNormals_) {
    std::vector<float> normals;
    if (refiner_.LimitTessellation() > 0)
      refiner_.LimitNormals(&points[0].x, &normals);  // patch derivatives, not the samples
    else
      refiner_.ComputeNormals(refined, &normals);
    refiner_.GatherVertexToDraw(normals, 3, &draw_.attributes[int(DrawAttribute::Normal)]);
    changed_ |= 1u << int(DrawAttribute::Normal);
  }
}

void MeshPrim::RefinePrimvarInto(const Primvar& pv, DrawAttribute a) {
  const int width = AttributeWidth(a);
  std::vector<float>& out = draw_.attributes[int(a)];
  changed_ |= 1u << int(a);
  if (pv.TupleSize() * pv.elementSize < width || pv.value.Count() == 0) {
    out.clear();
    return;
  }
  // Values as `width` floats per element (a wider type keeps its first components).
  const std::vector<float> flat = pv.FlattenedFloats();
  const int stride = pv.TupleSize() * pv.elementSize;
  std::vector<float> values;
  if (pv.interpolation == Interpolation::FaceVarying ||
      pv.interpolation == Interpolation::Uniform) {
    // Indexed face-varying data is refined as its value table (the indices went to the
    // refiner); everything else as flattened values.
    const bool valueTable = pv.interpolation == Interpolation::FaceVarying && !pv.indices.empty();
    const std::vector<float> table = valueTable ? pv.value.AsFloatArray() : flat;
    const int tableStride = valueTable ? pv.TupleSize() : stride;
    const size_t n = table.size() / std::max(1, tableStride);
    values.resize(n * width);
    for (size_t i = 0; i < n; ++i)
      for (int c = 0; c < width; ++c) values[i * width + c] = table[i * tableStride + c];
    const int channel = ChannelFor(pv.name);
    if (channel < 0) {
      out.clear();
      return;
    }
    std::vector<float> refined;
    refiner_.RefineFaceVarying(channel, values, width, &refined);
    if (refined.empty()) {
      out.clear();  // too few values: ReadPrimvar warned and dropped it; this guards the refiner
      return;
    }
    refiner_.GatherFaceVaryingToDraw(channel, refined, width, &out);
    return;
  }
  const size_t n = flat.size() / std::max(1, stride);
  values.resize(n * width);
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < width; ++c) values[i * width + c] = flat[i * stride + c];
  if (pv.interpolation == Interpolation::Constant) {
    out.clear();
    for (int c = 0; c < width; ++c) draw_.constant[int(a)][c] = values.empty() ? 0.0f : values[c];
    return;
  }
  if (int(n) < refiner_.CoarseVertexCount()) {
    out.clear();  // too few values: ReadPrimvar warned and dropped it; this guards the refiner
    return;
  }
  std::vector<float> refined;
  if (pv.interpolation == Interpolation::Varying)
    refiner_.RefineVarying(values.data(), width, &refined);
  else
    refiner_.RefineVertex(values.data(), width, &refined);
  refiner_.GatherVertexToDraw(refined, width, &out);
}

// The authored diffuse offset plus the light-driven poses blended for the current light
// direction (Eq. 4.9), per coarse vertex. Nullopt when the mesh has no poses.
std::optional<Primvar> MeshPrim::BlendOffsetPoses(SceneDelegate& delegate,
                                                  const std::optional<Primvar>& authored) {
  const SceneDelegate::OffsetPoses poses = delegate.GetOffsetPoses(path_);
  if (poses.primvarNames.empty()) return std::nullopt;
  const std::optional<glm::dvec3> light =
      delegate.GetLightDirectionInObjectSpace(poses.lightPath, path_);
  if (!light) return std::nullopt;
  std::vector<std::vector<float>> offsets;
  for (const std::string& name : poses.primvarNames) {
    std::optional<Primvar> pv = delegate.GetPrimvar(path_, name);
    offsets.push_back(pv ? pv->FlattenedFloats() : std::vector<float>());
  }
  const LightPoseBlend blend(poses.lightDirections);
  std::vector<float> values = LightPoseBlend::Blend(blend.Weights(*light), offsets);
  values.resize(size_t(refiner_.CoarseVertexCount()), 0.0f);
  if (authored && authored->interpolation == Interpolation::Vertex) {
    const std::vector<float> base = authored->FlattenedFloats();
    for (size_t i = 0; i < values.size() && i < base.size(); ++i) values[i] += base[i];
  }
  Primvar result;
  result.name = AttributeName(DrawAttribute::DiffuseOffset);
  result.typeName = "float[]";
  result.interpolation = Interpolation::Vertex;
  result.value = Value::Numbers("float", std::vector<double>(values.begin(), values.end()), true);
  return result;
}

std::vector<std::pair<std::string, DrawAttribute>> MeshPrim::DrawnPrimvars() const {
  std::vector<std::pair<std::string, DrawAttribute>> out;
  for (DrawAttribute a : kPrimvarAttributes) out.emplace_back(AttributeName(a), a);
  if (detailPrimvar_ != "st") out.emplace_back(detailPrimvar_, DrawAttribute::DetailSt);
  return out;
}

void MeshPrim::SyncPrimvars(SceneDelegate& delegate) {
  if (detailPrimvar_ == "st" && !draw_.attributes[int(DrawAttribute::DetailSt)].empty()) {
    draw_.attributes[int(DrawAttribute::DetailSt)].clear();
    changed_ |= 1u << int(DrawAttribute::DetailSt);
  }
  for (const auto& [name, a] : DrawnPrimvars()) {
    std::optional<Primvar> pv = delegate.GetPrimvar(path_, name);
    if (a == DrawAttribute::DiffuseOffset)
      if (std::optional<Primvar> blended = BlendOffsetPoses(delegate, pv)) pv = blended;
    if (pv) {
      RefinePrimvarInto(*pv, a);
    } else if (!draw_.attributes[int(a)].empty()) {
      draw_.attributes[int(a)].clear();
      changed_ |= 1u << int(a);
    }
    if (a == DrawAttribute::DisplayOpacity) {
      const std::vector<float>& values = draw_.attributes[int(a)];
      const float constant = draw_.constant[int(a)].x;
      translucentDisplayOpacity_ =
          pv && (values.empty()
                     ? constant < 1.0f
                     : std::any_of(values.begin(), values.end(), [](float x) { return x < 1.0f; }));
      if (!pv) draw_.constant[int(a)].x = 1.0f;
    }
  }
  if (authoredNormals_) {
    std::optional<Primvar> normals = delegate.GetNormals(path_);
    if (normals) {
      Primvar n = *normals;
      n.name = "normals";
      RefinePrimvarInto(n, DrawAttribute::Normal);
    }
  }
}

void MeshPrim::SyncMaterials(SceneDelegate& delegate) {
  const std::vector<int>& triFace = refiner_.TriangleCoarseFace();
  std::vector<int> faceMaterial(topology_.faceVertexCounts.size(), 0);
  materialPaths_ = {delegate.GetMaterialId(path_)};
  for (const GeomSubset& subset : delegate.GetGeomSubsets(path_)) {
    if (subset.elementType != "face") continue;
    if (!subset.familyName.empty() && subset.familyName != "materialBind") continue;
    const std::string material = delegate.GetSubsetMaterialId(subset.path);
    if (material.empty()) continue;
    int slot = int(std::find(materialPaths_.begin(), materialPaths_.end(), material) -
                   materialPaths_.begin());
    if (slot == int(materialPaths_.size())) materialPaths_.push_back(material);
    for (int f : subset.indices)
      if (f >= 0 && f < int(faceMaterial.size())) faceMaterial[f] = slot;
  }
  // Triangles sorted by material: one draw range each.
  const std::vector<uint32_t>& tris = refiner_.Triangles();
  const size_t triCount = tris.size() / 3;
  std::vector<uint32_t> order(triCount);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return faceMaterial[triFace[a]] < faceMaterial[triFace[b]];
  });
  draw_.indices.resize(tris.size());
  draw_.ranges.clear();
  for (size_t i = 0; i < triCount; ++i) {
    const uint32_t t = order[i];
    for (int k = 0; k < 3; ++k) draw_.indices[3 * i + k] = tris[3 * t + k];
    const int slot = faceMaterial[triFace[t]];
    if (draw_.ranges.empty() || draw_.ranges.back().materialPath != materialPaths_[slot])
      draw_.ranges.push_back({materialPaths_[slot], uint32_t(3 * i), 0});
    draw_.ranges.back().indexCount += 3;
  }
  changed_ |= 1u << 31;
}

}  // namespace hds
