#include "schemas/stage_files.h"

#include <set>

#include "base/path_util.h"

namespace hds {
namespace {

void AddAssets(const Attribute& attr, const std::string& property, std::set<std::string>* seen,
               std::vector<StageFile>* files) {
  auto add = [&](const Value& v) {
    if (!v.HasValue() || v.typeName() != "asset") return;
    for (const std::string& asset : v.strings()) {
      if (asset.empty()) continue;
      const std::string path = ResolveAssetPath(asset, attr.where.file);
      if (seen->insert(path).second) files->push_back({path, "the asset <" + property + ">"});
    }
  };
  if (attr.defaultValue) add(*attr.defaultValue);
  for (const auto& [time, value] : attr.timeSamples) add(value);
}

}  // namespace

std::vector<StageFile> FilesReadByStage(const Stage& stage) {
  std::vector<StageFile> files;
  std::set<std::string> seen;
  for (const std::shared_ptr<const Layer>& layer : stage.usedLayers()) {
    if (seen.insert(layer->identifier).second)
      files.push_back({layer->identifier, files.empty() ? "the stage" : "a layer of the stage"});
    for (const std::string& file : layer->externalFiles)
      if (seen.insert(file).second)
        files.push_back({file, "a buffer of '" + layer->identifier + "'"});
  }
  for (const Prim* prim : stage.Traverse())
    for (const auto& [name, attr] : prim->attributes())
      AddAssets(attr, prim->path() + "." + name, &seen, &files);
  return files;
}

}  // namespace hds
