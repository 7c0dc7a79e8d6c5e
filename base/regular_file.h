#pragma once
// Opening a file the user named (a layer, a texture, a glTF buffer or image, a stroke file)
// only when it is a regular file: checked on the descriptor opened with O_NONBLOCK, so a FIFO
// or a device is refused at once instead of blocking in open() or reading forever.

#include <cstddef>
#include <string>

namespace hds {

// "" when `path` is a regular file of at most `maxBytes`; else why not, e.g. "not a regular
// file (a FIFO)", "no such file", "12 GB, over the limit of 1 GB".
std::string CheckRegularFile(const std::string& path, size_t maxBytes = size_t(-1));

// Reads the whole of a regular file of at most `maxBytes`; false with the reason in *error
// (the same words as CheckRegularFile, or the read error).
bool ReadRegularFile(const std::string& path, size_t maxBytes, std::string* bytes,
                     std::string* error);

}  // namespace hds
