#pragma once
// Reads USD crate layers (binary .usdc, also crate files named .usd) into the same Layer specs
// the text parser produces, so composition and everything after it see no difference.
// The structure is read by crate_file.h, values by crate_values.h.

#include <memory>
#include <string>
#include <string_view>

#include "base/diagnostics.h"
#include "schemas/layer.h"

namespace hds {

// True when the bytes start with the crate magic "PXR-USDC" (whatever the file's extension).
bool LooksLikeCrate(std::string_view head);

// Reads a crate layer from bytes the caller keeps alive; `identifier` names it in messages.
// Corrupt or unsupported files: nullptr and one error naming the file and the section.
std::unique_ptr<Layer> ReadCrate(std::string_view bytes, const std::string& identifier,
                                 Diagnostics& diag);

// Memory-maps and reads a crate file.
std::unique_ptr<Layer> ReadCrateFile(const std::string& path, Diagnostics& diag);

}  // namespace hds
