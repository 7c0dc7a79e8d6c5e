#pragma once
// Shared pieces of the glTF reader (gltf_*.cpp). Not a public header: use gltf_layer.h.

#include <tiny_gltf.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "base/value.h"
#include "schemas/layer.h"

namespace hds::gltf {

// Thrown inside the reader for a problem that makes the file unusable; ReadGltfLayer turns it
// into one Diagnostic naming the file. The message names the glTF object
// ("meshes[2].primitives[0]: accessor 5 reads beyond buffer 0").
struct GltfError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// ---- reading the file (gltf_file_access.cpp, gltf_json_checks.cpp) ----
// A glTF file, and each buffer it reads, is refused above this size.
constexpr size_t kMaxGltfFileBytes = size_t(1) << 30;
// Keeps encoded image bytes as they are (no decoding at load; the texture loader reads them).
bool KeepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void*);
// Reads `path` into *model through tinygltf: only a regular file, JSON nested at most
// kMaxJsonDepth deep (checked on the bytes first), buffers only from inside the file's folder
// or `allowedAssetPaths`. False with tinygltf's (or the check's) message in *err; throws
// GltfError for what CheckGltfJson refuses.
bool LoadGltfModel(const std::string& path, const std::vector<std::string>& allowedAssetPaths,
                   tinygltf::Model* model, std::string* err, std::string* warn);
// Refuses (GltfError) an asset.version other than 2.x and negative byte offsets.
void CheckGltfJson(std::string_view json);

// ---- accessors (gltf_accessors.cpp) ----
// Elements of an accessor as floats, `*components` per element (1 for SCALAR ... 16 for
// MAT4). Every component type; normalized integers are mapped to [0,1] / [-1,1]; byte strides
// and sparse substitution are applied. `user` names who reads it, for messages.
std::vector<float> ReadAccessorFloats(const tinygltf::Model& model, int accessor,
                                      const std::string& user, int* components);
// Index accessors (unsigned byte/short/int scalars).
std::vector<uint32_t> ReadAccessorIndices(const tinygltf::Model& model, int accessor,
                                          const std::string& user);
// Element count of an accessor after validating its index.
size_t AccessorCount(const tinygltf::Model& model, int accessor, const std::string& user);

// ---- node transforms and animation (gltf_animation.cpp) ----
struct NodePose {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 scale{1.0};
  bool hasMatrix = false;  // node authored `matrix` (never animated, per the glTF spec)
  glm::dmat4 matrix{1.0};
  std::vector<double> weights;  // morph weights (node's, else the mesh's default)
  glm::dmat4 LocalMatrix() const;
};

// The rest pose of every node.
std::vector<NodePose> RestPoses(const tinygltf::Model& model);

// Limits of what is sampled ahead of time (beyond them a file is an error, not an
// allocation failure): frames of a clip, node poses (frames × nodes), and vertex samples
// (frames × vertices of one animated mesh).
constexpr double kMaxSampledFrames = 24.0 * 600.0;
constexpr double kMaxSampledPoses = double(1 << 20);
constexpr double kMaxSampledVertices = double(1 << 23);

// One animation clip sampled at integer time codes t = 0 .. frameCount-1 (seconds × 24).
struct SampledAnimation {
  int frameCount = 0;
  std::vector<std::vector<NodePose>> frames;  // [frame][node]
  // Which node properties the clip drives.
  std::vector<bool> translated, rotated, scaled, weighted;
  bool IsAnimated(int node) const {
    return translated[node] || rotated[node] || scaled[node] || weighted[node];
  }
};
constexpr double kTimeCodesPerSecond = 24.0;

// Samples `animation` (STEP, LINEAR with quaternion slerp, CUBICSPLINE). Channels of different
// lengths each hold their last value once they end.
SampledAnimation SampleAnimation(const tinygltf::Model& model, int animation,
                                 const std::vector<NodePose>& rest);

// World matrices of all nodes for one pose set (parents[i] = -1 for roots).
std::vector<glm::dmat4> WorldMatrices(const std::vector<NodePose>& poses,
                                      const std::vector<int>& parents);

// ---- deformation (gltf_morph.cpp, gltf_skinning.cpp) ----
struct MorphTargets {
  std::vector<std::vector<glm::vec3>> positionDeltas;  // [target][vertex], may be empty
  std::vector<std::vector<glm::vec3>> normalDeltas;
};
// base + Σ w_i · delta_i (the glTF morph equation).
void ApplyMorphTargets(const std::vector<std::vector<glm::vec3>>& deltas,
                       const std::vector<double>& weights, std::vector<glm::vec3>* values);

struct SkinWeights {
  std::vector<glm::uvec4> joints;  // per vertex, indices into skin.joints (JOINTS_0)
  std::vector<glm::vec4> weights;  // WEIGHTS_0
};
// Joint matrices in the mesh node's space: inverse(meshWorld) × jointWorld × inverseBind.
std::vector<glm::mat4> JointMatrices(const tinygltf::Skin& skin,
                                     const std::vector<glm::dmat4>& inverseBind,
                                     const std::vector<glm::dmat4>& worlds,
                                     const glm::dmat4& meshWorld);
// Linear blend skinning of points (and normals when non-empty), in place.
void SkinVertices(const SkinWeights& skin, const std::vector<glm::mat4>& jointMatrices,
                  std::vector<glm::vec3>* points, std::vector<glm::vec3>* normals);

// ---- spec authoring (gltf_specs.cpp) ----
// A valid USD identifier from a glTF name ("Cube.001" -> "Cube_001"); `fallback` when empty.
std::string SanitizeIdentifier(const std::string& name, const std::string& fallback);
// Hands out names unique among the children of one prim ("Cube", "Cube_1", ...).
class SiblingNames {
 public:
  std::string Claim(const std::string& identifier);

 private:
  std::set<std::string> used_;
};

PrimSpec* AddChildPrim(PrimSpec* parent, const std::string& typeName, const std::string& name);
PropertySpec* AddRelationship(PrimSpec* prim, const std::string& name,
                              const std::vector<std::string>& targets);
void AddConnection(PropertySpec* attribute, const std::string& sourcePath);
void SetInterpolation(PropertySpec* attribute, const std::string& interpolation);
Value Vec3ArrayValue(const std::string& typeName, const std::vector<glm::vec3>& v);
Value FloatsValue(const std::string& typeName, const std::vector<float>& v, bool isArray);
Value TokenValue(const std::string& token);

// ---- the prims the reader makes ----
struct BuildContext {
  BuildContext(const tinygltf::Model& m, std::string f, std::string dir, Diagnostics& d)
      : model(m), file(std::move(f)), directory(std::move(dir)), diag(d) {}
  const tinygltf::Model& model;
  std::string file;       // the glTF path, for messages
  std::string directory;  // where relative URIs resolve
  Diagnostics& diag;
  std::vector<std::string> allowedAssetPaths;        // besides `directory` (--allow-asset-path)
  std::vector<int> parents;                          // per node
  std::vector<NodePose> rest;                        // per node
  std::vector<glm::dmat4> restWorld;                 // per node
  const SampledAnimation* animation = nullptr;       // nullptr when static
  std::vector<std::vector<glm::dmat4>> frameWorlds;  // [frame][node] when animated
  std::vector<bool> worldAnimated;                   // node or an ancestor is driven by the clip
  std::vector<std::string> materialPaths;            // per glTF material, "" when not made
};

// Materials under `scope` (gltf_materials.cpp); fills ctx.materialPaths.
void BuildMaterials(BuildContext& ctx, PrimSpec* scope, const std::string& scopePath);
// The Mesh prims of node `node` (gltf_mesh.cpp).
void BuildMeshPrims(BuildContext& ctx, int node, PrimSpec* nodePrim, SiblingNames* names);
// Camera / light prims (gltf_camera.cpp, gltf_light.cpp).
void BuildCameraPrim(BuildContext& ctx, int node, PrimSpec* nodePrim, SiblingNames* names);
void BuildLightPrim(BuildContext& ctx, int node, PrimSpec* nodePrim, SiblingNames* names);
// A URI's %XX escapes decoded ("my%20image.png" -> "my image.png"), as file names are.
std::string PercentDecode(const std::string& uri);

}  // namespace hds::gltf
