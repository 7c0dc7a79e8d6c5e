#pragma once
// UsdShade: reads Material / Shader networks into scene/material_network.h, and resolves
// material:binding.

#include <map>
#include <optional>
#include <set>
#include <string>

#include "base/diagnostics.h"
#include "base/value.h"
#include "scene/material_network.h"
#include "schemas/stage.h"

namespace hds {

// Reads the network under `materialPath` at `time` (nodes reachable from outputs:surface).
std::optional<MaterialNetwork> ReadMaterial(const Stage& stage, const std::string& materialPath,
                                            double time, Diagnostics& diag);

// The material bound to `prim` (direct `material:binding`, inherited down the hierarchy,
// with `bindMaterialAs = "strongerThanDescendants"` on an ancestor winning). "" when none.
// Collection bindings are skipped with one warning.
std::string ComputeBoundMaterial(const Stage& stage, const Prim& prim, Diagnostics* diag = nullptr);

}  // namespace hds
