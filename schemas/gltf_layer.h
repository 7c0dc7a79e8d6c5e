#pragma once
// Reads glTF 2.0 files (.gltf / .glb, through tinygltf) into the same Layer data model the USD
// text parser produces, so composition treats a glTF file as just another layer.
//
// Mapping (see docs/gltf.md for the full table):
// - The default scene (`scene`, else the first scene, else every root node) becomes the prim
//   hierarchy; each node is an `Xform` (name sanitized, unique among siblings). One root node
//   is the layer's defaultPrim; several are wrapped in one Xform named after the file.
// - Each primitive of a mesh is its own `Mesh` prim under the node (a mesh with several
//   primitives gives several Mesh children, each with its own material binding).
// - Animation is sampled at load onto integer time codes (24 per second, starting at time
//   code 0 = animation time 0): node TRS as xformOp time samples, morph weights and skins
//   evaluated to `points`/`normals` time samples. Static content has no time samples.
// - Materials become `Material` + `UsdPreviewSurface` under `<defaultPrim>/Materials`.

#include <memory>
#include <string>

#include "schemas/diagnostics.h"
#include "schemas/layer.h"

namespace hds {

struct GltfReadOptions {
  // Which animation clip to sample: "" plays the first (glTF files such as Fox hold several
  // clips that drive the same joints; only one can play at a time).
  std::string animation;
  // false: ignore animations altogether (the rest pose, no time samples).
  bool sampleAnimation = true;
};

// Returns nullptr and records one error naming the file and the glTF object
// ("meshes[2].primitives[0]: accessor 5 reads beyond buffer 0") when the file cannot be used.
std::shared_ptr<Layer> ReadGltfLayer(const std::string& path, Diagnostics& diag);
std::shared_ptr<Layer> ReadGltfLayer(const std::string& path, Diagnostics& diag,
                                     const GltfReadOptions& options);

// True for the `.gltf` / `.glb` extensions (case-insensitive).
bool IsGltfPath(const std::string& path);

}  // namespace hds
