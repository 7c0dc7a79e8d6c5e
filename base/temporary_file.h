#pragma once
// Files written atomically: to a temporary file beside the target, renamed over it only once
// complete, so an interrupted or failed write never leaves a partial file or destroys what was
// there (image outputs: tools/image_writer.h, generated maps: shading/texture.h).

#include <cstddef>
#include <string>

namespace hds {

// <dir>/.<name>.tmp-<pid>-<random>.<ext>: hidden, unique, on the target's file system, and with
// the real extension last so OpenImageIO picks the writer from it.
std::string TemporaryPathBeside(const std::string& path);

// A short random hex string, unique within the process (probe and temporary file names); unlike
// std::random_device it cannot throw.
std::string UniqueSuffix();

// Writes `size` bytes to `path` through a temporary beside it: every write checked to its end,
// the file fsync'd before the rename and the directory after it, so a full disk, a file size
// limit or a crash never leaves a truncated file under `path`. On failure returns false with
// `error` ("cannot write 'out.png': No space left on device"), removes the temporary and leaves
// an existing file at `path` as it was.
bool WriteFileAtomic(const std::string& path, const void* data, size_t size, std::string* error);

// Checks, before any work, that `path` can later be written by WriteFileAtomic: its directory
// exists and accepts new files (probed by creating one: permission bits miss read-only mounts
// and root), and `path` itself is not a directory. `error` names `path`.
bool CheckReplaceable(const std::string& path, std::string* error);

}  // namespace hds
