#pragma once
// Stage::Open with options: which folders a glTF file's buffers and images may come from.

#include <memory>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "schemas/stage.h"

namespace hds {

struct StageOpenOptions {
  // Folders a glTF file's buffers and images may be read from besides its own folder
  // (--allow-asset-path). USD asset paths keep USD's rules (absolute paths allowed).
  std::vector<std::string> allowedAssetPaths;
};

// As Stage::Open, reading under `options`.
std::unique_ptr<Stage> OpenStage(const std::string& path, Diagnostics& diag,
                                 const StageOpenOptions& options);

}  // namespace hds
