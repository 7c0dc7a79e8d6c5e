#pragma once
// Files written atomically: to a temporary file beside the target, renamed over it only once
// complete, so an interrupted or failed write never leaves a partial file or destroys what was
// there (image outputs: delegate/image_writer.h, generated maps: shading/texture.h).

#include <string>

namespace hds {

// <dir>/.<name>.tmp-<pid>-<random>.<ext>: hidden, unique, on the target's file system, and with
// the real extension last so OpenImageIO picks the writer from it.
std::string TemporaryPathBeside(const std::string& path);

// A short random hex string, unique within the process (probe and temporary file names); unlike
// std::random_device it cannot throw.
std::string UniqueSuffix();

}  // namespace hds
