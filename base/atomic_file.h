#pragma once
// Replaces a file atomically: the bytes go to `path`.tmp-XXXX beside it (same file system),
// are flushed, then renamed over the target. On failure the previous file is untouched, one
// error is recorded and false is returned. Used by the text and crate writers.

#include <string>

#include "base/diagnostics.h"

namespace hds {

bool WriteFileAtomically(const std::string& path, const std::string& bytes, Diagnostics& diag);

}  // namespace hds
