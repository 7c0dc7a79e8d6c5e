// hdstylized bench accuracy [--stage S] [--res WxH] [--quick] [--out DIR] [--repeats N]:
// every knob that trades quality for speed, measured side by side in one run (error against a
// high-accuracy reference of the same scene, median ms per frame), written as CSV + JSON and
// turned into PNG plots and a markdown report by tools/plot_accuracy.py.
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "tools/accuracy/accuracy_report.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace hds {
namespace {

const char* kUsage =
    "usage: hdstylized bench accuracy [--stage S] [--res WxH] [--quick] [--out DIR]\n"
    "                                 [--repeats N]\n"
    "  --stage S     stage for subdivision, supersampling, precision (default stages/demo.usda;\n"
    "                the edge field always runs on stages/edge_cube.usda, map filtering on\n"
    "                stages/litsphere_lookdev.usda, brush constraints on a sphere)\n"
    "  --res WxH     resolution (default 1280x720; --quick: 320x180)\n"
    "  --quick       two points per knob, small resolution, one timed frame (CI)\n"
    "  --out DIR     CSV/JSON/PNG folder (default docs/accuracy); the report goes to\n"
    "                DIR/../accuracy.md for the default, DIR/accuracy.md otherwise\n"
    "  --repeats N   timed frames per setting, medians reported (default 5)\n";

std::string SourcePath(const std::string& relative) {
  if (std::filesystem::exists(relative)) return relative;
  return std::string(HDS_SOURCE_DIR) + "/" + relative;
}

}  // namespace

int RunBenchAccuracy(int argc, char** argv) {
  AccuracyOptions options;
  std::string out;
  bool resGiven = false, repeatsGiven = false;
  ArgReader args(argc, argv, "bench accuracy");
  while (args.Next()) {
    const std::string& a = args.flag();
    if (a == "--stage") {
      if (!args.Value(&options.stage)) return 2;
    } else if (a == "--res") {
      std::string v;
      if (!args.Value(&v)) return 2;
      int w = 0, h = 0;
      if (std::sscanf(v.c_str(), "%dx%d", &w, &h) != 2 || w < 8 || h < 8 || w > 8192 || h > 8192)
        return args.Fail("--res expects WxH (8..8192), got '" + v + "'"), 2;
      options.resolution = glm::ivec2(w, h);
      resGiven = true;
    } else if (a == "--quick") {
      options.quick = true;
    } else if (a == "--out") {
      if (!args.Value(&out)) return 2;
    } else if (a == "--repeats") {
      if (!args.IntValue(&options.repeats, 1, 100)) return 2;
      repeatsGiven = true;
    } else if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else {
      std::fputs(kUsage, stderr);
      return args.Fail("unknown flag '" + a + "'"), 2;
    }
  }
  if (options.quick && !resGiven) options.resolution = glm::ivec2(320, 180);
  if (options.quick && !repeatsGiven) options.repeats = 1;
  if (options.stage.empty()) options.stage = SourcePath("stages/demo.usda");
  options.edgeStage = SourcePath("stages/edge_cube.usda");
  options.litSphereStage = SourcePath("stages/litsphere_lookdev.usda");
  options.strokeFile = SourcePath("stages/strokes/offsets_demo_strokes.json");
  const bool defaultOut = out.empty();
  if (defaultOut) out = "docs/accuracy";
  const std::string markdown = defaultOut ? "docs/accuracy.md" : out + "/accuracy.md";
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return ReportError("bench accuracy", "cannot create " + out + ": " + ec.message());

  std::string error;
  auto delegate = RenderDelegate::Create(&error);
  if (!delegate) return ReportError("bench accuracy", "no GL context: " + error);
  AccuracyReport report;
  report.cpu = CpuModelName();
  report.renderer = delegate->context().Renderer();
  report.resolution = options.resolution;
  report.quick = options.quick;
  report.repeats = options.repeats;
  using Sweep = bool (*)(RenderDelegate&, const AccuracyOptions&, KnobTable*, std::string*);
  const std::pair<const char*, Sweep> sweeps[] = {{"subdivision", SweepSubdivision},
                                                  {"supersample", SweepSupersample},
                                                  {"edge field", SweepEdgeField},
                                                  {"precision", SweepPrecision},
                                                  {"straight keys", SweepKeyOffsetsStraight},
                                                  {"edge keys", SweepKeyOffsetsEdge},
                                                  {"texture filter", SweepTextureFilter},
                                                  {"ink lines", SweepLines},
                                                  {"brush constraints", SweepBrushConstraints}};
  for (const auto& [name, sweep] : sweeps) {
    std::fprintf(stderr, "bench accuracy: %s ...\n", name);
    KnobTable table;
    if (!sweep(*delegate, options, &table, &error))
      return ReportError("bench accuracy", std::string(name) + ": " + error);
    report.knobs.push_back(std::move(table));
  }
  if (!WriteAccuracyReport(report, out, &error)) return ReportError("bench accuracy", error);
  // The system python (python3-matplotlib), not whatever python3 comes first on PATH.
  const std::string python =
      std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string plot = python + " '" + SourcePath("tools/plot_accuracy.py") + "' '" + out +
                           "/accuracy.json' --out '" + out + "' --md '" + markdown + "'";
  if (std::system(plot.c_str()) != 0)
    return ReportError("bench accuracy", "plotting failed: " + plot);
  std::printf("wrote %s/accuracy.json, CSV and PNG per knob, %s\n", out.c_str(), markdown.c_str());
  return 0;
}

}  // namespace hds
