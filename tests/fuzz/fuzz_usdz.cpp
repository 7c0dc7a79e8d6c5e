// libFuzzer target: any bytes opened as a .usdz package (libzip reads from a file, so each
// input is written to a scratch file first): the root layer and every member are read. A
// package that does not open gives exactly one error; nothing crashes or leaks.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "base/usdz_package.h"
#include "schemas/layer_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = [] {
    static std::string p = "/tmp/fuzz_usdz_" + std::to_string(::getpid()) + ".usdz";
    std::atexit([] { std::remove(p.c_str()); });
    return p;
  }();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  hds::Diagnostics diag;
  auto layer = hds::ReadLayerFile(path, diag);
  if (!layer && diag.Errors().size() != 1) {
    std::fprintf(stderr, "a failed open must give exactly one error, got %zu\n",
                 diag.Errors().size());
    std::abort();
  }
  std::vector<std::string> names;
  std::string error;
  if (hds::ListPackage(path, names, error)) {
    for (size_t i = 0; i < names.size() && i < 16; ++i) {
      std::string bytes;
      const std::string member = hds::JoinPackagePath(path, names[i]);
      if (hds::ReadAssetBytes(member, bytes, error) && hds::LooksLikeZip(bytes)) {
        hds::Diagnostics nested;
        hds::ReadLayerFile(member, nested);  // a nested package
      }
    }
  }
  return 0;
}
