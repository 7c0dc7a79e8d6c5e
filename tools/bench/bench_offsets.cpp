// Rendering with lighting offsets against the same frame without them (chapter 4; target: the
// offsets cost ≤ 5 % more). stages/offsets_demo.usda at frame 6 (between its key offsets, the
// light-driven poses blended) against a layer over it that blocks every offset primvar; both
// rendered alternately in one loop at 1920×1080 (HDS_BENCH_RES overrides), medians reported.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "delegate/render_session.h"
#include "schemas/stage.h"
#include "tools/bench/bench_stats.h"

namespace hds {
namespace {

struct OffsetScene {
  Diagnostics diag;
  std::unique_ptr<RenderSession> session;
  OffsetScene(const std::string& path, RenderDelegate& rd) {
    std::shared_ptr<Stage> stage = Stage::Open(path, diag);
    if (stage) session = std::make_unique<RenderSession>(stage, rd);
  }
  // Whole-frame ms (sync + render) of `time`.
  double Frame(double time, const RenderRequest& request) {
    FrameStats stats;
    RenderResult result;
    session->Render(time, request, stats, &result);
    return stats.TotalMs();
  }
};

void OffsetsVsNone(benchmark::State& state) {
  std::string error;
  static std::unique_ptr<RenderDelegate> rd = RenderDelegate::Create(&error);
  if (!rd) return state.SkipWithError(error.c_str());
  const std::string source = HDS_SOURCE_DIR "/stages/offsets_demo.usda";
  // The same stage with every offset primvar blocked.
  const std::string blocked =
      (std::filesystem::temp_directory_path() / "hds_bench_offsets_blocked.usda").string();
  std::ofstream(blocked)
      << "#usda 1.0\n(\n  subLayers = [@" << source << "@]\n)\n"
      << "over \"World\" {\n"
      << "  over \"Keyed\" { float[] primvars:stylized:diffuseOffset = None\n"
      << "    float[] primvars:stylized:diffuseOffset.timeSamples = { 1: None } }\n"
      << "  over \"Posed\" { rel stylized:poseLight = None }\n}\n";
  OffsetScene with(source, *rd), without(blocked, *rd);
  if (!with.session || !without.session) return state.SkipWithError("cannot open offsets_demo");
  RenderRequest request;
  request.relight = false;  // every frame measured is drawn
  request.resolution = glm::ivec2(1920, 1080);
  if (const char* env = std::getenv("HDS_BENCH_RES"))
    std::sscanf(env, "%dx%d", &request.resolution.x, &request.resolution.y);
  // Frames 6 and 7 alternate so the offsets are re-evaluated every frame, as in playback.
  with.Frame(6, request);
  without.Frame(6, request);
  std::vector<double> a, b;
  double time = 6;
  for (auto _ : state) {
    time = time == 6 ? 7 : 6;
    a.push_back(with.Frame(time, request));
    b.push_back(without.Frame(time, request));
  }
  state.counters["with_offsets_ms"] = Median(a);
  state.counters["without_ms"] = Median(b);
  state.counters["ratio"] = Median(a) / std::max(1e-9, Median(b));
}

BENCHMARK(OffsetsVsNone)->Unit(benchmark::kMillisecond)->Iterations(9);

}  // namespace
}  // namespace hds
