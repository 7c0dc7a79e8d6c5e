#include "schemas/layer_file.h"

#include <algorithm>
#include <fstream>

#include "base/regular_file.h"
#include "base/usdz_package.h"
#include "schemas/crate_reader.h"
#include "schemas/crate_writer.h"
#include "schemas/gltf_layer.h"
#include "schemas/mtlx_layer.h"
#include "schemas/usda_parser.h"
#include "schemas/usda_writer.h"

namespace hds {

namespace {

constexpr int kMaxPackageNesting = 8;

std::string LowerExtension(const std::string& name) {
  const size_t dot = name.rfind('.');
  std::string ext = dot == std::string::npos ? "" : name.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  return ext;
}

std::shared_ptr<Layer> OpenPackageRoot(const std::string& package, Diagnostics& diag, int depth);

// A layer from bytes read out of a package; `identifier` is its package path.
std::shared_ptr<Layer> LayerFromBytes(const std::string& bytes, const std::string& identifier,
                                      Diagnostics& diag, int depth) {
  if (LooksLikeUsdaText(bytes)) return ParseUsda(bytes, identifier, diag);
  if (LooksLikeCrate(bytes)) return ReadCrate(bytes, identifier, diag);
  if (LooksLikeZip(bytes)) return OpenPackageRoot(identifier, diag, depth + 1);
  diag.Error({identifier, 0, 0, ""}, "not a USD layer (neither '#usda' text nor a crate file)");
  return nullptr;
}

// The root layer of a package: its first file (which may itself be a package).
std::shared_ptr<Layer> OpenPackageRoot(const std::string& package, Diagnostics& diag, int depth) {
  SourceLocation where{package, 0, 0, ""};
  if (depth > kMaxPackageNesting) {
    diag.Error(where,
               "packages nest deeper than " + std::to_string(kMaxPackageNesting) + " levels");
    return nullptr;
  }
  std::vector<std::string> names;
  std::string error;
  if (!ListPackage(package, names, error)) {
    diag.Error(where, error);
    return nullptr;
  }
  if (names.empty()) {
    diag.Error(where, "the package is empty (its first file must be the root layer)");
    return nullptr;
  }
  const std::string ext = LowerExtension(names[0]);
  if (ext != ".usda" && ext != ".usdc" && ext != ".usd" && ext != ".usdz") {
    diag.Error(where, "the package's first file '" + names[0] +
                          "' is not a USD layer (.usda, .usdc, .usd or a nested .usdz); "
                          "the first file of a package is its root layer");
    return nullptr;
  }
  const std::string member = JoinPackagePath(package, names[0]);
  std::string bytes;
  if (!ReadAssetBytes(member, bytes, error)) {
    diag.Error(where, error);
    return nullptr;
  }
  return LayerFromBytes(bytes, member, diag, depth);
}

}  // namespace

std::string LayerFileProblem(const std::string& path, size_t maxBytes) {
  return CheckRegularFile(IsPackagePath(path) ? path.substr(0, path.find('[')) : path, maxBytes);
}

std::shared_ptr<Layer> ReadLayerFile(const std::string& path, Diagnostics& diag,
                                     const GltfReadOptions& gltf) {
  // Checked without blocking first: opening a FIFO to probe it would wait for a writer.
  if (const std::string problem = LayerFileProblem(path); !problem.empty()) {
    diag.Error({path, 0, 0, ""}, "cannot open layer: " + problem);
    return nullptr;
  }
  if (IsPackagePath(path)) {
    std::string bytes, error;
    if (!ReadAssetBytes(path, bytes, error)) {
      diag.Error({path, 0, 0, ""}, error);
      return nullptr;
    }
    return LayerFromBytes(bytes, path, diag, 0);
  }
  char head[8] = {};
  std::ifstream probe(path, std::ios::binary);
  probe.read(head, sizeof head);
  const std::string_view magic(head, size_t(probe.gcount()));
  probe.close();
  if (LooksLikeUsdaText(magic)) return ReadUsdaFile(path, diag);
  if (LooksLikeCrate(magic)) return ReadCrateFile(path, diag);
  if (LooksLikeZip(magic)) return OpenPackageRoot(path, diag, 0);
  if (IsGltfPath(path)) return ReadGltfLayer(path, diag, gltf);
  if (IsMtlxPath(path)) return ReadMtlxLayer(path, diag);
  return ReadUsdaFile(path, diag);  // reports what the start of the file holds
}

bool IsWritableLayerPath(const std::string& path) {
  const std::string ext = LowerExtension(path);
  return ext == ".usdc" || ext == ".usda" || ext == ".usd";
}

bool WriteLayerFile(const Layer& layer, const std::string& path, Diagnostics& diag) {
  const std::string ext = LowerExtension(path);
  // `.usd` is crate, as OpenUSD writes it (its default format for .usd; usdcat -o a.usd).
  if (ext == ".usdc" || ext == ".usd") return WriteCrateFile(layer, path, diag);
  if (ext == ".usda") return WriteUsdaFile(layer, path, diag);
  diag.Error({path, 0, 0, ""}, "cannot write a layer named '" + ext +
                                   "': the output must end in .usda (text), .usdc or .usd (crate)");
  return false;
}

}  // namespace hds
