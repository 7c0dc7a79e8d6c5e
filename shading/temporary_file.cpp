#include "shading/temporary_file.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace hds {

std::string UniqueSuffix() {
  static std::atomic<unsigned> counter{0};
  const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
  char text[16];
  std::snprintf(text, sizeof text, "%08x", unsigned(now * 2654435761u) ^ (counter++ << 20));
  return text;
}

std::string TemporaryPathBeside(const std::string& path) {
  const std::filesystem::path target(path);
  const std::filesystem::path parent = target.parent_path();
  const std::string name = "." + target.stem().string() + ".tmp-" + std::to_string(getpid()) + "-" +
                           UniqueSuffix() + target.extension().string();
  return ((parent.empty() ? std::filesystem::path(".") : parent) / name).string();
}

}  // namespace hds
