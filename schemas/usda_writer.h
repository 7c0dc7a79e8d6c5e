#pragma once
// Writes Layer specs back as USD text. What ParseUsda reads back from the output equals the
// Layer written (values, time samples, metadata, arcs).

#include <string>

#include "base/diagnostics.h"
#include "schemas/layer.h"

namespace hds {

std::string WriteUsdaString(const Layer& layer);

// Atomic: writes `path`.tmp-XXXX beside the target, then renames over it. On failure the
// previous file is untouched, an error is recorded and false is returned.
bool WriteUsdaFile(const Layer& layer, const std::string& path, Diagnostics& diag);

}  // namespace hds
