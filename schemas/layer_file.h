#pragma once
// Opens any layer by its first bytes, never its extension: USD text ("#usda"), crate
// ("PXR-USDC"), a .usdz package (a zip archive: its first file is the root layer), or glTF
// (by extension, the one format without a magic of its own here). Paths inside packages
// ("/a.usdz[sub/l.usdc]") are read from the archive without extracting anything.

#include <memory>
#include <string>

#include "base/diagnostics.h"
#include "schemas/gltf_layer.h"
#include "schemas/layer.h"

namespace hds {

// nullptr with one error (naming the file, the package member and the cause) when the layer
// cannot be read. `gltf` applies to glTF files (the folders their buffers may come from).
std::shared_ptr<Layer> ReadLayerFile(const std::string& path, Diagnostics& diag,
                                     const GltfReadOptions& gltf = {});

// "" when `path` (for package paths: the outermost archive) is a regular file of at most
// `maxBytes`, checked without blocking; else why not ("no such file", "not a regular file (a
// FIFO)", ...).
std::string LayerFileProblem(const std::string& path, size_t maxBytes = size_t(-1));

// Writes a layer in the format its extension names: ".usdc" crate, ".usda" and ".usd" text.
// Atomic; false with one error (an unknown extension included).
bool WriteLayerFile(const Layer& layer, const std::string& path, Diagnostics& diag);
// True for the extensions WriteLayerFile knows.
bool IsWritableLayerPath(const std::string& path);

}  // namespace hds
