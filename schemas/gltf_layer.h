#pragma once
// Reads glTF 2.0 files (.gltf / .glb, through tinygltf) into the same Layer data model the USD
// text parser produces, so composition treats a glTF file as just another layer.
//
// Mapping (every prim is `def`; values typed as USD text would author them):
// - Hierarchy: the default scene (`scene`, else the first scene, else every root node). Each
//   node is an `Xform` named after the node (sanitized to an identifier, "Node_<i>" when
//   unnamed, unique among siblings) with `xformOp:transform` (node `matrix`) or
//   translate/orient/scale ops and `xformOpOrder`. One root node is the layer's defaultPrim
//   (so `@file.glb@</NodeName>` and `@file.glb@` name the same prim); several roots, or none,
//   are wrapped in one Xform named after the file stem. Layer metadata: upAxis "Y",
//   metersPerUnit 1, and when animated startTimeCode 0, endTimeCode, timeCodesPerSecond 24.
// - Meshes: each primitive of a mesh is its own `Mesh` child of the node ("<mesh>" for one
//   primitive, "<mesh>_<i>" for several), each with its own material binding, since USD binds
//   one material per prim and glTF primitives may differ in attributes. Triangles, strips and
//   fans become triangles; points and lines are skipped with a warning. POSITION -> points,
//   NORMAL -> normals, TEXCOORD_n -> primvars:st / stN (v flipped), COLOR_0 ->
//   primvars:displayColor (+ displayOpacity), `_SHADE_OFFSET` ->
//   primvars:stylized:diffuseOffset, `_SPECULAR_OFFSET` -> primvars:stylized:specularOffset,
//   other `_NAME` -> primvars:NAME; all `vertex` interpolation (glTF vertices are per corner).
//   subdivisionScheme "none" unless the node's or mesh's extras.subdivisionScheme names one.
// - Animation is sampled at load onto integer time codes: 24 per second, time code 0 = clip
//   time 0, the last frame reaching the clip's end. Node TRS channels become xformOp time
//   samples; morph weights and skins (linear blend skinning) are evaluated to points/normals
//   time samples per frame. Only the first clip plays unless GltfReadOptions names another.
//   Static content has no time samples at all.
// - Cameras -> `Camera` (gltf_camera.cpp), KHR_lights_punctual -> DistantLight / SphereLight
//   (+ ShapingAPI for spots; photometric intensity converted to the unitless one, lux / 683
//   and candela by a rule documented in gltf_light.cpp and docs/lighting.md), materials ->
//   `Material` + UsdPreviewSurface (+ UsdUVTexture) under
//   `<defaultPrim>/Materials`, embedded images cached by content hash under the system temp
//   folder (gltf_materials.cpp).
// - Errors: a file tinygltf refuses, or a bad index/range anywhere, returns nullptr with one
//   error naming the file and the glTF object; a missing texture is a warning.

#include <memory>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "schemas/layer.h"

namespace hds {

struct GltfReadOptions {
  // Which animation clip to sample: "" plays the first (glTF files such as Fox hold several
  // clips that drive the same joints; only one can play at a time).
  std::string animation;
  // false: ignore animations altogether (the rest pose, no time samples).
  bool sampleAnimation = true;
  // Folders besides the glTF file's own that its buffers and images may be read from
  // (--allow-asset-path); anything else outside its folder is refused.
  std::vector<std::string> allowedAssetPaths;
};

// Returns nullptr and records one error naming the file and the glTF object
// ("meshes[2].primitives[0]: accessor 5 reads beyond buffer 0") when the file cannot be used.
std::shared_ptr<Layer> ReadGltfLayer(const std::string& path, Diagnostics& diag);
std::shared_ptr<Layer> ReadGltfLayer(const std::string& path, Diagnostics& diag,
                                     const GltfReadOptions& options);

// True for the `.gltf` / `.glb` extensions (case-insensitive).
bool IsGltfPath(const std::string& path);

}  // namespace hds
