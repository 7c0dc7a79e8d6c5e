// hdstylized paint: applies lighting-offset brush strokes (chapter 4) to meshes of a stage and
// writes a layer that sublayers the stage and holds the painted offsets as time samples.
// The input is never rewritten; the output is replaced only once every stroke succeeded.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "base/interrupt.h"
#include "schemas/layer_file.h"
#include "schemas/stage.h"
#include "schemas/stage_open.h"
#include "shading/brushes.h"
#include "shading/stroke.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/paint_session.h"

namespace hds {

namespace {

const char* kPaintUsage =
    "usage: hdstylized paint STAGE --strokes STROKES.json --out OFFSETS.usda|.usdc\n"
    "                        [--allow-asset-path DIR] [--memory-limit SIZE]\n"
    "\n"
    "Applies the strokes in order (each from the offsets the previous ones left) and writes\n"
    "OFFSETS.usda: a layer that sublayers STAGE and holds primvars:stylized:diffuseOffset /\n"
    "specularOffset as time samples at the strokes' frames. Strokes pick the light of their\n"
    "\"light\" field (default: the stage's first light) and paint against the threshold of\n"
    "their \"threshold\" field (default: the brightest tone of the mesh's bound ramp).\n"
    "OFFSETS.usdc and .usd are written as crate (binary USD, as OpenUSD writes .usd), .usda\n"
    "as text.\n"
    "--allow-asset-path DIR names a folder glTF buffers and images may also be read from\n"
    "(default: only the glTF file's own folder; repeatable).\n"
    "--memory-limit SIZE bounds what layers, textures and refined meshes may take (2G, 512M;\n"
    "default: half the memory available at start).\n"
    "See docs/paint.md for the stroke file format.\n";

void PrintReport(int index, const Stroke& s, const PaintReport& r) {
  static const char* kBrush[] = {"boundary", "intensity", "smooth"};
  std::printf(
      "stroke %d (%s @%s, %s%s %s): C %d, D %d vertices, %d changed; constraints %d (+%d), "
      "solve %.2f ms, evaluate %.2f ms, condition %.3g, stabilization %s, wrong side %d\n",
      index, s.mesh.c_str(), s.frame ? NumberText(*s.frame).c_str() : "default",
      kBrush[int(s.brush)],
      s.brush == BrushKind::Smooth ? ""
      : s.mode == PaintMode::Light ? " light"
                                   : " dark",
      s.target == OffsetTarget::Diffuse ? "diffuse" : "specular", r.verticesInC, r.verticesInD,
      r.changedVertices, r.constraints, r.vertexConstraints, r.solveMs, r.evaluateMs,
      r.conditionEstimate, r.stabilization.c_str(), r.wrongSideVertices);
}

namespace fs = std::filesystem;

bool SameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

}  // namespace

int RunPaint(int argc, char** argv) {
  std::string stagePath, strokesPath, outPath;
  StageOpenOptions open;
  ArgReader args(argc, argv, "paint");
  while (args.Next()) {
    const std::string& a = args.flag();
    bool ok = true;
    if (a == "--strokes")
      ok = args.Value(&strokesPath);
    else if (a == "--out" || a == "-o")
      ok = args.Value(&outPath);
    else if (a == "--allow-asset-path")
      ok = args.DirectoryValue(&open.allowedAssetPaths);
    else if (a == "--memory-limit")
      ok = args.MemoryLimitValue();
    else if (a == "-h" || a == "--help") {
      std::fputs(kPaintUsage, stdout);
      return 0;
    } else if (!a.empty() && a[0] == '-')
      ok = args.Fail("unknown option '" + a + "'");
    else if (stagePath.empty())
      stagePath = a;
    else
      ok = args.Fail("unexpected argument '" + a + "'");
    if (!ok) {
      std::fputs(kPaintUsage, stderr);
      return 2;
    }
  }
  if (stagePath.empty() || strokesPath.empty() || outPath.empty()) {
    std::fputs(kPaintUsage, stderr);
    return 2;
  }
  if (!IsWritableLayerPath(outPath)) {
    std::fprintf(stderr,
                 "hdstylized paint: --out '%s' must end in .usda, .usd (text) or .usdc (crate)\n",
                 outPath.c_str());
    return 2;
  }
  if (SameFile(stagePath, outPath))
    return ReportError(
        "paint", "--out names the input stage '" + stagePath + "'; the input is never rewritten");

  Diagnostics diag;
  std::shared_ptr<Stage> stage = OpenStage(stagePath, diag, open);
  std::vector<Stroke> strokes = ReadStrokeFile(strokesPath, diag);
  PrintDiagnostics(diag);
  if (!stage || diag.HasErrors()) return 1;
  // Nor any layer the stage is composed from (a sublayer or reference of it).
  for (const std::shared_ptr<const Layer>& layer : stage->usedLayers())
    if (SameFile(layer->identifier, outPath))
      return ReportError("paint", "--out names '" + layer->identifier +
                                      "', a layer of the input stage; inputs are never rewritten");
  if (SameFile(strokesPath, outPath))
    return ReportError("paint", "--out names the stroke file '" + strokesPath + "'");

  PaintSession painting(stage, stagePath);
  for (size_t i = 0; i < strokes.size(); ++i) {
    ThrowIfInterrupted();  // a signal between strokes ends the run before anything is written
    PaintReport report;
    std::string error, warning;
    if (!painting.Apply(strokes[i], &report, &error, &warning)) return ReportError("paint", error);
    if (!warning.empty()) std::fprintf(stderr, "hdstylized paint: warning: %s\n", warning.c_str());
    PrintReport(int(i), strokes[i], report);
  }
  const Layer layer = painting.BuildLayer(outPath);
  ThrowIfInterrupted();
  if (!WriteLayerFile(layer, outPath, diag)) {  // .usdc: crate; .usda/.usd: text
    PrintDiagnostics(diag);
    return 1;
  }
  std::printf("wrote %s (%zu strokes)\n", outPath.c_str(), strokes.size());
  return 0;
}

}  // namespace hds
