// libFuzzer target: any bytes as a glTF file (JSON, or GLB when they start with the "glTF"
// magic) through ReadGltfLayer: it must return a layer or report an error, never crash.
// tinygltf reads from files (external buffers resolve relative to them), so each input is
// written to a temporary file first.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "schemas/gltf_layer.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const bool binary = size >= 4 && std::string(reinterpret_cast<const char*>(data), 4) == "glTF";
  static const std::string base = "/tmp/hds-fuzz-gltf-" + std::to_string(getpid());
  const std::string path = base + (binary ? ".glb" : ".gltf");
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  hds::Diagnostics diag;
  std::shared_ptr<hds::Layer> layer = hds::ReadGltfLayer(path, diag);
  if (!layer && !diag.HasErrors()) {
    std::fprintf(stderr, "ReadGltfLayer returned no layer and no error\n");
    std::abort();
  }
  std::remove(path.c_str());
  return 0;
}
