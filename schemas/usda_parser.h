#pragma once
// Reads USD text layers (`#usda 1.0`) into Layer specs. A hand-written scanner: one pass over
// the bytes, no regular expressions, no per-line allocation.

#include <memory>
#include <string>
#include <string_view>

#include "base/diagnostics.h"
#include "schemas/layer.h"

namespace hds {

struct ParseLimits {
  size_t maxFileBytes = size_t(1) << 30;      // 1 GiB: larger files are refused up front
  size_t maxArrayElements = size_t(1) << 28;  // per array value
  int maxNesting = 256;                       // prim/dictionary nesting depth
};

// Parses `text` as a layer named `identifier` (used in messages and as Layer::identifier).
// Syntax errors: returns nullptr and records one error with line and column and what was
// expected. Values of a type that does not match their declared type (e.g. `point3f[] normals
// = 1.0`) are recorded as warnings on that property and the rest of the layer is kept.
std::unique_ptr<Layer> ParseUsda(std::string_view text, const std::string& identifier,
                                 Diagnostics& diag, const ParseLimits& limits = {});

// Reads and parses a file; missing/unreadable/oversized files are one clear error.
std::unique_ptr<Layer> ReadUsdaFile(const std::string& path, Diagnostics& diag,
                                    const ParseLimits& limits = {});

// True when the bytes start with the `#usda` magic (whatever the file's extension).
bool LooksLikeUsdaText(std::string_view head);

}  // namespace hds
