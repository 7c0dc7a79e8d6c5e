// `hdstylized inspect STAGE`: the composed prim tree with each gprim's bound material, the
// time-varying attributes and their sample ranges, stage metadata, the layers used, and every
// warning that composition and the typed readers report.
#include <cstdio>
#include <sstream>
#include <string>

#include "base/usdz_package.h"
#include "schemas/material.h"
#include "schemas/mesh.h"
#include "schemas/point_instancer.h"
#include "schemas/stage.h"
#include "schemas/stage_open.h"
#include "schemas/xformable.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace hds {

namespace {

const char* kInspectUsage =
    "usage: hdstylized inspect STAGE [--time T] [--allow-asset-path DIR] [--memory-limit SIZE]\n"
    "  Prints the composed prim tree, bound materials, animation ranges, stage metadata,\n"
    "  the layers used and all warnings. Errors go to stderr (exit 1).\n"
    "  --time T   time code at which topology and transforms are validated (default: start)\n"
    "  --allow-asset-path DIR  a folder glTF buffers and images may also be read from\n"
    "             (default: only the glTF file's own folder); repeatable\n"
    "  --memory-limit SIZE  what layers and textures may take, e.g. 2G, 512M\n"
    "             (default: half the memory available at start)\n";

const char* SpecifierWord(Specifier s) {
  switch (s) {
    case Specifier::Def:
      return "def";
    case Specifier::Class:
      return "class";
    default:
      return "over";
  }
}

std::string FormatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

bool IsDrawnType(const Prim& prim) { return prim.typeName() == "Mesh" || IsImplicitShape(prim); }

void PrintPrim(const Stage& stage, const Prim& prim, int depth, double time, Diagnostics& diag,
               std::string& out) {
  std::string indent(size_t(depth) * 4, ' ');
  out += indent + SpecifierWord(prim.specifier()) + " ";
  if (!prim.typeName().empty()) out += prim.typeName() + " ";
  out += "\"" + prim.name() + "\"";
  if (!prim.IsActive()) out += "  (inactive)";
  if (prim.IsInstanceable()) out += "  (instanceable)";
  bool defined = prim.specifier() == Specifier::Def;
  if (defined && (prim.IsA("Gprim") || prim.typeName() == "GeomSubset")) {
    std::string material = ComputeBoundMaterial(stage, prim, &diag);
    if (!material.empty())
      out += "  material <" + material + ">";
    else if (prim.typeName() != "GeomSubset")
      out += "  (no material)";
  }
  out += "\n";
  for (const auto& [name, attr] : prim.attributes()) {
    if (!attr.IsTimeVarying()) continue;
    out += indent + "    ~ " + name + ": " + std::to_string(attr.timeSamples.size()) +
           " samples, " + FormatNumber(attr.timeSamples.begin()->first) + " .. " +
           FormatNumber(attr.timeSamples.rbegin()->first) + "\n";
  }
  // Validation through the typed readers, for their warnings.
  if (defined && prim.IsActive()) {
    ComputeLocalTransform(prim, time, nullptr, &diag);
    if (prim.typeName() == "Mesh") {
      MeshTopology topo;
      ReadMeshTopology(prim, time, &topo, diag);
      ReadNormals(prim, time, &diag);
      for (const std::string& pv : PrimvarNames(prim)) ReadPrimvar(prim, pv, time, &diag);
    } else if (prim.IsA("Gprim") && !IsDrawnType(prim)) {
      diag.Warning(prim.where(), "prim type '" + prim.typeName() + "' is not drawn; skipped");
    } else if (prim.IsA("PointInstancer")) {
      ReadPointInstancer(stage, prim, time, diag);
    }
    if (!prim.typeName().empty() && !prim.IsA("Typed"))
      diag.Warning(prim.where(), "unknown prim type '" + prim.typeName() + "'");
    if (prim.IsA("Material")) {
      Diagnostics materialDiag;
      ReadMaterial(stage, prim.path(), time, materialDiag);
      diag.Append(materialDiag);
    }
  }
  if (!prim.IsActive()) return;
  for (const Prim* child : prim.children()) PrintPrim(stage, *child, depth + 1, time, diag, out);
}

}  // namespace

int RunInspect(int argc, char** argv) {
  std::string stagePath;
  double time = 0.0;
  bool timeGiven = false;
  StageOpenOptions open;
  ArgReader args(argc, argv, "inspect");
  while (args.Next()) {
    const std::string& a = args.flag();
    bool ok = true;
    if (a == "--help" || a == "-h") {
      std::fputs(kInspectUsage, stdout);
      return 0;
    } else if (a == "--time") {
      ok = args.FloatValue(&time);
      timeGiven = true;
    } else if (a == "--allow-asset-path") {
      ok = args.DirectoryValue(&open.allowedAssetPaths);
    } else if (a == "--memory-limit") {
      ok = args.MemoryLimitValue();
    } else if (a.empty() || a[0] == '-' || !stagePath.empty()) {
      ok = args.Fail("unexpected argument '" + a + "'");
    } else {
      stagePath = a;
    }
    if (!ok) {
      std::fputs(kInspectUsage, stderr);
      return 2;
    }
  }
  if (stagePath.empty()) {
    std::fputs(kInspectUsage, stderr);
    return 2;
  }
  Diagnostics diag;
  std::unique_ptr<Stage> stage = OpenStage(stagePath, diag, open);
  if (!stage) {
    for (const Diagnostic& d : diag.All()) std::fprintf(stderr, "%s\n", d.Format().c_str());
    if (diag.All().empty())
      std::fprintf(stderr, "hdstylized inspect: cannot open '%s'\n", stagePath.c_str());
    return 1;
  }
  const StageTimeRange& range = stage->timeRange();
  if (!timeGiven) time = range.startTimeCode;

  std::string out;
  out += "stage: " + stagePath + "\n";
  out += std::string("up axis: ") + stage->upAxis() + "\n";
  out += "meters per unit: " + FormatNumber(stage->metersPerUnit()) + "\n";
  if (range.authored)
    out += "frame range: " + FormatNumber(range.startTimeCode) + " .. " +
           FormatNumber(range.endTimeCode) + " (" + FormatNumber(range.timeCodesPerSecond) +
           " time codes/s, " + FormatNumber(range.framesPerSecond) + " frames/s)\n";
  else
    out +=
        "frame range: not authored (" + FormatNumber(range.timeCodesPerSecond) + " time codes/s)\n";
  if (!stage->defaultPrim().empty()) out += "default prim: " + stage->defaultPrim() + "\n";
  out += "layers (" + std::to_string(stage->usedLayers().size()) + "):\n";
  for (const auto& layer : stage->usedLayers()) {
    // The format as read (a file's extension does not say: .usd may be text or crate).
    std::string format = layer->format.empty() ? "in memory" : layer->format;
    if (IsPackagePath(layer->identifier)) format += ", usdz member";
    out += "    " + layer->identifier + "  (" + format + ")\n";
  }

  out += "prims:\n";
  size_t primCount = 0;
  for (const Prim* child : stage->PseudoRoot().children())
    PrintPrim(*stage, *child, 1, time, diag, out);
  primCount = stage->Traverse().size();
  out += "defined prims: " + std::to_string(primCount) + "\n";

  auto warnings = diag.Warnings();
  out += "warnings (" + std::to_string(warnings.size()) + "):\n";
  for (const Diagnostic& w : warnings) out += "    " + w.Format() + "\n";
  std::fputs(out.c_str(), stdout);

  auto errors = diag.Errors();
  for (const Diagnostic& e : errors) std::fprintf(stderr, "%s\n", e.Format().c_str());
  return errors.empty() ? 0 : 1;
}

}  // namespace hds
