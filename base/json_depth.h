#pragma once
// The nesting depth of JSON text, counted over the raw bytes before any parser sees them:
// JSON libraries recurse per level (nlohmann::json destroys and prints values recursively),
// so a file nesting 20,000 arrays overflows the stack. Callers refuse text deeper than
// kMaxJsonDepth with one message.

#include <cstddef>
#include <string_view>

namespace hds {

constexpr size_t kMaxJsonDepth = 512;

// The deepest nesting of [ and { outside strings (0 for a scalar); stops counting once it
// passes `limit`, so the scan is one pass whatever the input.
size_t JsonNestingDepth(std::string_view text, size_t limit = kMaxJsonDepth);

}  // namespace hds
