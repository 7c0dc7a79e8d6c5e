// ReadGltfLayer: loads a glTF 2.0 file with tinygltf and maps its default scene onto Layer
// specs (see gltf_layer.h for the mapping, docs/gltf.md for the details).

#include "schemas/gltf_layer.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "base/memory_budget.h"
#include "schemas/gltf_internal.h"

namespace hds {
namespace gltf {
namespace {

constexpr int kMaxNodeDepth = 1000;  // deeper trees are refused rather than recursed into

std::string Trimmed(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s;
}

// The layer and composed stage a glTF file becomes cost about this per node and per mesh
// primitive: peak RSS of `hdstylized inspect` on a file of 20,000 empty nodes was 42 MB over
// an empty stage's (docs/input-validation.md); rounded up.
constexpr double kBytesPerGltfPrim = 2500.0;

// Refuses, before building anything, a file whose node and primitive counts need more than
// the memory budget (10^6 nodes in a 20 MB file would need gigabytes).
void CheckMemoryEstimate(const tinygltf::Model& model) {
  size_t primitives = 0;
  for (const tinygltf::Mesh& mesh : model.meshes) primitives += mesh.primitives.size();
  const double needed = double(model.nodes.size() + primitives) * kBytesPerGltfPrim;
  if (needed > double(MemoryBudgetBytes()))
    throw GltfError("the file has " + std::to_string(model.nodes.size()) + " nodes and " +
                    std::to_string(primitives) + " mesh primitives: its stage needs about " +
                    MemoryText(needed) + ", over the memory limit of " +
                    MemoryText(double(MemoryBudgetBytes())) + " (--memory-limit); not read");
}

// Parent of every node; refuses out-of-range children, nodes with two parents and cycles.
std::vector<int> NodeParents(const tinygltf::Model& model) {
  const size_t n = model.nodes.size();
  std::vector<int> parents(n, -1);
  for (size_t i = 0; i < n; ++i) {
    for (int c : model.nodes[i].children) {
      if (c < 0 || size_t(c) >= n)
        throw GltfError("nodes[" + std::to_string(i) + "]: child " + std::to_string(c) +
                        " does not exist (the file has " + std::to_string(n) + " nodes)");
      if (parents[size_t(c)] != -1 || size_t(c) == i)
        throw GltfError("nodes[" + std::to_string(c) + "] has more than one parent (nodes[" +
                        std::to_string(parents[size_t(c)] == -1 ? int(i) : parents[size_t(c)]) +
                        "] and nodes[" + std::to_string(i) +
                        "]); the node hierarchy must be a tree");
      parents[size_t(c)] = int(i);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    size_t steps = 0;
    for (int p = parents[i]; p >= 0; p = parents[size_t(p)])
      if (++steps > n) throw GltfError("nodes[" + std::to_string(i) + "] is part of a cycle");
  }
  return parents;
}

std::vector<int> SceneRoots(const tinygltf::Model& model, const std::vector<int>& parents) {
  int scene = model.defaultScene;
  if (scene >= int(model.scenes.size()))
    throw GltfError("scene " + std::to_string(scene) + " does not exist");
  if (scene < 0 && !model.scenes.empty()) scene = 0;  // no `scene`: the first one
  std::vector<int> roots;
  if (scene < 0) {  // no scenes at all: every root node
    for (size_t i = 0; i < parents.size(); ++i)
      if (parents[i] < 0) roots.push_back(int(i));
    return roots;
  }
  for (int r : model.scenes[size_t(scene)].nodes) {
    if (r < 0 || size_t(r) >= parents.size())
      throw GltfError("scenes[" + std::to_string(scene) + "]: node " + std::to_string(r) +
                      " does not exist");
    if (parents[size_t(r)] >= 0)
      throw GltfError("scenes[" + std::to_string(scene) + "]: node " + std::to_string(r) +
                      " is not a root node (its parent is nodes[" +
                      std::to_string(parents[size_t(r)]) + "])");
    roots.push_back(r);
  }
  return roots;
}

template <class Get>
TimeSamples SampleOverFrames(const SampledAnimation& anim, Get get) {
  TimeSamples samples;
  for (int f = 0; f < anim.frameCount; ++f) samples[double(f)] = get(anim.frames[size_t(f)]);
  return samples;
}

Value Translate(const NodePose& p) {
  return Value::Numbers("double3", {p.translation.x, p.translation.y, p.translation.z}, false);
}
Value Orient(const NodePose& p) {  // USD writes quaternions real part first
  return Value::Numbers("quatf", {p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z}, false);
}
Value Scale(const NodePose& p) {
  return Value::Numbers("float3", {p.scale.x, p.scale.y, p.scale.z}, false);
}

void AddXformOps(BuildContext& ctx, int nodeIndex, PrimSpec* prim) {
  const NodePose& rest = ctx.rest[size_t(nodeIndex)];
  const SampledAnimation* anim = ctx.animation;
  const size_t i = size_t(nodeIndex);
  std::vector<std::string> order;
  const bool animatedTrs = anim && (anim->translated[i] || anim->rotated[i] || anim->scaled[i]);
  if (rest.hasMatrix) {
    if (animatedTrs)
      ctx.diag.Warning({ctx.file, 0, 0, ""},
                       "nodes[" + std::to_string(nodeIndex) +
                           "]: a node with `matrix` cannot be animated; its channels are ignored");
    std::vector<double> m(16);
    // glTF's column-major array is USD's row-major, row-vector matrix as written.
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[size_t(4 * c + r)] = rest.matrix[c][r];
    if (rest.matrix != glm::dmat4(1.0)) {
      prim->AddAttribute("xformOp:transform", "matrix4d", Value::Numbers("matrix4d", m, false));
      order.push_back("xformOp:transform");
    }
  } else {
    auto add = [&](bool animated, bool authored, const char* name, const char* type,
                   Value (*get)(const NodePose&)) {
      if (!animated && !authored) return;
      PropertySpec* p =
          prim->AddAttribute(name, type, animated ? std::nullopt : std::optional<Value>(get(rest)));
      if (animated)
        p->timeSamples =
            SampleOverFrames(*anim, [&](const std::vector<NodePose>& f) { return get(f[i]); });
      order.push_back(name);
    };
    add(anim && anim->translated[i], rest.translation != glm::dvec3(0.0), "xformOp:translate",
        "double3", Translate);
    add(anim && anim->rotated[i], rest.rotation != glm::dquat(1, 0, 0, 0), "xformOp:orient",
        "quatf", Orient);
    add(anim && anim->scaled[i], rest.scale != glm::dvec3(1.0), "xformOp:scale", "float3", Scale);
  }
  if (!order.empty())
    prim->AddAttribute("xformOpOrder", "token[]", Value::Texts("token", order, true),
                       Variability::Uniform);
}

// `ownNames`, when given, already holds names reserved among this node's children.
void BuildNode(BuildContext& ctx, int nodeIndex, PrimSpec* parent, SiblingNames* parentNames,
               int depth, SiblingNames* ownNames) {
  if (depth > kMaxNodeDepth)
    throw GltfError("nodes[" + std::to_string(nodeIndex) + "]: the node hierarchy is deeper than " +
                    std::to_string(kMaxNodeDepth));
  const tinygltf::Node& node = ctx.model.nodes[size_t(nodeIndex)];
  PrimSpec* prim = AddChildPrim(
      parent, "Xform",
      parentNames->Claim(SanitizeIdentifier(node.name, "Node_" + std::to_string(nodeIndex))));
  AddXformOps(ctx, nodeIndex, prim);
  SiblingNames localNames;
  SiblingNames& names = ownNames ? *ownNames : localNames;
  BuildMeshPrims(ctx, nodeIndex, prim, &names);
  BuildCameraPrim(ctx, nodeIndex, prim, &names);
  BuildLightPrim(ctx, nodeIndex, prim, &names);
  for (int child : node.children) BuildNode(ctx, child, prim, &names, depth + 1, nullptr);
}

int ChooseAnimation(const tinygltf::Model& model, const GltfReadOptions& options, Diagnostics& diag,
                    const std::string& file) {
  if (!options.sampleAnimation || model.animations.empty()) return -1;
  if (options.animation.empty()) return 0;
  for (size_t i = 0; i < model.animations.size(); ++i)
    if (model.animations[i].name == options.animation) return int(i);
  diag.Warning({file, 0, 0, ""}, "no animation named '" + options.animation +
                                     "'; playing the first ('" + model.animations[0].name + "')");
  return 0;
}

// Extensions a file may require and still be read correctly: lights are mapped, quantized
// attributes are ordinary normalized accessors, the material ones only change looks.
void CheckRequiredExtensions(const tinygltf::Model& model) {
  static const char* kReadable[] = {"KHR_lights_punctual", "KHR_mesh_quantization",
                                    "KHR_materials_unlit", "KHR_materials_emissive_strength",
                                    "KHR_texture_transform"};
  for (const std::string& ext : model.extensionsRequired)
    if (std::none_of(std::begin(kReadable), std::end(kReadable),
                     [&](const char* k) { return ext == k; }))
      throw GltfError("extensionsRequired: " + ext + " is not supported");
}

std::shared_ptr<Layer> BuildLayer(const tinygltf::Model& model, const std::string& path,
                                  Diagnostics& diag, const GltfReadOptions& options) {
  CheckRequiredExtensions(model);
  CheckMemoryEstimate(model);
  BuildContext ctx{model, path, std::filesystem::path(path).parent_path().string(), diag};
  ctx.allowedAssetPaths = options.allowedAssetPaths;
  ctx.parents = NodeParents(model);
  const std::vector<int> roots = SceneRoots(model, ctx.parents);
  ctx.rest = RestPoses(model);
  ctx.restWorld = WorldMatrices(ctx.rest, ctx.parents);

  SampledAnimation animation;
  const int clip = ChooseAnimation(model, options, diag, path);
  if (clip >= 0) animation = SampleAnimation(model, clip, ctx.rest);
  if (animation.frameCount > 0) {
    ctx.animation = &animation;
    for (const std::vector<NodePose>& poses : animation.frames)
      ctx.frameWorlds.push_back(WorldMatrices(poses, ctx.parents));
  }
  ctx.worldAnimated.assign(model.nodes.size(), false);
  if (ctx.animation)
    for (size_t i = 0; i < model.nodes.size(); ++i)
      for (int n = int(i); n >= 0 && !ctx.worldAnimated[i]; n = ctx.parents[size_t(n)])
        ctx.worldAnimated[i] = animation.translated[size_t(n)] || animation.rotated[size_t(n)] ||
                               animation.scaled[size_t(n)];

  auto layer = std::make_shared<Layer>();
  layer->identifier = path;
  layer->metadata["upAxis"] = TokenValue("Y");
  layer->metadata["metersPerUnit"] = Value::Number("double", 1.0);
  if (ctx.animation) {
    layer->metadata["startTimeCode"] = Value::Number("double", 0.0);
    layer->metadata["endTimeCode"] = Value::Number("double", animation.frameCount - 1);
    layer->metadata["timeCodesPerSecond"] = Value::Number("double", kTimeCodesPerSecond);
    layer->metadata["framesPerSecond"] = Value::Number("double", kTimeCodesPerSecond);
    const std::string& name = model.animations[size_t(clip)].name;
    layer->metadata["doc"] =
        Value::Text("string", "glTF animation '" + name + "' (animations[" + std::to_string(clip) +
                                  "]) sampled at 24 fps");
  }
  layer->pseudoRoot.specifier = Specifier::Def;

  // One root node is the default prim itself (so `@file.glb@</NodeName>` names it); several
  // (or none) are wrapped in one Xform named after the file. Materials live under the default
  // prim so a reference to it carries them along; they are built first (meshes bind to them)
  // and placed after the nodes.
  SiblingNames rootNames, defaultNames;
  const std::string materialsName = model.materials.empty() ? "" : defaultNames.Claim("Materials");
  const std::string defaultName =
      roots.size() == 1 ? SanitizeIdentifier(model.nodes[size_t(roots[0])].name,
                                             "Node_" + std::to_string(roots[0]))
                        : SanitizeIdentifier(std::filesystem::path(path).stem().string(), "Root");
  auto materials = std::make_unique<PrimSpec>();
  materials->specifier = Specifier::Def;
  materials->typeName = "Scope";
  materials->name = materialsName;
  BuildMaterials(ctx, materials.get(), "/" + defaultName + "/" + materialsName);
  if (roots.size() == 1) {
    BuildNode(ctx, roots[0], &layer->pseudoRoot, &rootNames, 0, &defaultNames);
  } else {
    PrimSpec* wrapper = AddChildPrim(&layer->pseudoRoot, "Xform", rootNames.Claim(defaultName));
    for (int r : roots) BuildNode(ctx, r, wrapper, &defaultNames, 0, nullptr);
  }
  PrimSpec* defaultPrim = layer->pseudoRoot.children.front().get();
  if (!materialsName.empty()) defaultPrim->children.push_back(std::move(materials));
  layer->metadata["defaultPrim"] = TokenValue(defaultPrim->name);
  return layer;
}

// The files tinygltf read the buffers from (not the `data:` URIs or a .glb's own chunk).
std::vector<std::string> ExternalBufferFiles(const tinygltf::Model& model,
                                             const std::string& path) {
  std::vector<std::string> files;
  const std::filesystem::path directory = std::filesystem::path(path).parent_path();
  for (const tinygltf::Buffer& buffer : model.buffers)
    if (!buffer.uri.empty() && buffer.uri.rfind("data:", 0) != 0)
      files.push_back((directory / PercentDecode(buffer.uri)).lexically_normal().string());
  return files;
}

}  // namespace
}  // namespace gltf

bool IsGltfPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".gltf" || ext == ".glb";
}

std::shared_ptr<Layer> ReadGltfLayer(const std::string& path, Diagnostics& diag) {
  return ReadGltfLayer(path, diag, GltfReadOptions{});
}

std::shared_ptr<Layer> ReadGltfLayer(const std::string& path, Diagnostics& diag,
                                     const GltfReadOptions& options) {
  const SourceLocation where{path, 0, 0, ""};
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  try {
    ok = gltf::LoadGltfModel(path, options.allowedAssetPaths, &model, &err, &warn);
  } catch (const gltf::GltfError& e) {
    diag.Error(where, e.what());
    return nullptr;
  } catch (const std::bad_alloc&) {
    err = "out of memory while reading it";
  } catch (const std::exception& e) {  // nlohmann::json may throw on malformed input
    err = e.what();
  }
  if (!ok && err.rfind("cannot open glTF file: ", 0) == 0) {
    diag.Error(where, err);
    return nullptr;
  }
  // Missing images are reported once, by the material mapping, with the decoded file name.
  std::string kept;
  for (size_t start = 0; start < warn.size();) {
    size_t end = warn.find('\n', start);
    if (end == std::string::npos) end = warn.size();
    const std::string line = warn.substr(start, end - start);
    if (!line.empty() && line.find("for image[") == std::string::npos) kept += line + "\n";
    start = end + 1;
  }
  if (!kept.empty()) diag.Warning(where, "tinygltf: " + gltf::Trimmed(kept));
  if (!ok) {
    diag.Error(where, "not a readable glTF file: " +
                          gltf::Trimmed(err.empty() ? "tinygltf refused it" : err));
    return nullptr;
  }
  try {
    std::shared_ptr<Layer> layer = gltf::BuildLayer(model, path, diag, options);
    if (layer) {
      layer->format = "glTF";
      layer->externalFiles = gltf::ExternalBufferFiles(model, path);
    }
    return layer;
  } catch (const gltf::GltfError& e) {
    diag.Error(where, e.what());
  } catch (const std::exception& e) {  // e.g. std::bad_alloc on absurd sizes
    diag.Error(where, std::string("cannot map the glTF file: ") + e.what());
  }
  return nullptr;
}

}  // namespace hds
