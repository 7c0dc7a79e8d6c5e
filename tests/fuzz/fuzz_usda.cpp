// libFuzzer target: any bytes through ParseUsda; whatever parses must write and read back
// to an equal layer.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "schemas/usda_parser.h"
#include "schemas/usda_writer.h"
#include "tests/parser/layer_compare.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  hds::ParseLimits limits;
  limits.maxArrayElements = 1 << 20;
  limits.maxNesting = 64;
  hds::Diagnostics diag;
  auto layer = hds::ParseUsda(text, "fuzz.usda", diag, limits);
  if (!layer) {
    if (diag.Errors().size() != 1) {
      std::fprintf(stderr, "a failed parse must give exactly one error, got %zu\n",
                   diag.Errors().size());
      std::abort();
    }
    return 0;
  }
  const std::string written = hds::WriteUsdaString(*layer);
  hds::Diagnostics again;
  auto reparsed = hds::ParseUsda(written, "fuzz.usda", again, limits);
  if (!reparsed) {
    std::fprintf(stderr, "written layer does not parse: %s\n--- written ---\n%s\n",
                 again.Errors()[0].Format().c_str(), written.c_str());
    std::abort();
  }
  const std::string diff = hds::test::DiffLayers(*layer, *reparsed);
  if (!diff.empty()) {
    std::fprintf(stderr, "round trip differs: %s\n--- written ---\n%s\n", diff.c_str(),
                 written.c_str());
    std::abort();
  }
  return 0;
}
