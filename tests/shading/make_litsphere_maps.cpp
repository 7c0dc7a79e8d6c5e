// Regenerates the painted lit-sphere maps and stroke textures shipped in stages/maps/:
//   hds_make_litsphere_maps stages/maps
#include <cstdio>

#include "shading/litsphere_maps.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <output folder>\n", argv[0]);
    return 2;
  }
  hds::Diagnostics diag;
  bool ok = hds::WriteShippedMaps(argv[1], 256, diag);
  for (const auto& d : diag.All()) std::fprintf(stderr, "%s\n", d.Format().c_str());
  return ok ? 0 : 1;
}
