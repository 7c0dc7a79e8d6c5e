#pragma once
// Writes Layer specs as a USD crate file (binary .usdc) that USD and our reader
// (crate_reader.h) read back to the same specs. Version 0.8.0, raised to 0.9.0 / 0.10.0 only
// when timecode / pathExpression values need it; int arrays of 16 or more elements use the
// integer coding, the structural sections are LZ4-compressed, as OpenUSD writes them.

#include <string>

#include "base/diagnostics.h"
#include "schemas/layer.h"

namespace hds {

// The file's bytes; false (with `error` naming the prim and property) for what crate cannot
// hold: relative paths in list ops or connections, numbers of an unknown type.
bool WriteCrateBytes(const Layer& layer, std::string& bytes, std::string& error);

// Atomic (see atomic_file.h): on failure the previous file is untouched and one error is
// recorded.
bool WriteCrateFile(const Layer& layer, const std::string& path, Diagnostics& diag);

}  // namespace hds
