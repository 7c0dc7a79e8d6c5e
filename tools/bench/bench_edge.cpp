// Edge field benchmarks (thesis 5.6.1) on the edge cube stage at 1920×1080: the edge field
// pass of the exact separable distance transform and of the sparse M-sample method
// (M = 8 … 64), each beside the shading pass of the same frame (target: edge ≤ shade).
// Counters, medians over the iterations: edge_ms / shade_ms (FrameStats "edgeField" / "shade",
// wall time), edge_cpu_ms / shade_cpu_ms (process CPU time of the same phases, every llvmpipe
// thread included), and the paired per-frame ratios edge_over_shade / cpu_ratio (edge / shade of
// one frame: on a loaded machine the CPU ratio is the steadier figure).
// HDS_BENCH_RES (e.g. 960x540) overrides the resolution.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "delegate/render_session.h"
#include "tools/bench/bench_stats.h"

namespace hds {
namespace {

glm::ivec2 EdgeBenchResolution() {
  int w = 1920, h = 1080;
  if (const char* env = std::getenv("HDS_BENCH_RES")) std::sscanf(env, "%dx%d", &w, &h);
  return glm::ivec2(w, h);
}

struct EdgeBenchScene {
  Diagnostics diag;
  std::unique_ptr<RenderDelegate> renderDelegate;
  std::unique_ptr<RenderSession> session;
  std::string error;

  static EdgeBenchScene& Get() {
    static EdgeBenchScene scene;
    return scene;
  }
  EdgeBenchScene() {
    const std::string path = HDS_SOURCE_DIR "/stages/edge_cube.usda";
    std::shared_ptr<Stage> stage = Stage::Open(path, diag);
    renderDelegate = RenderDelegate::Create(&error);
    if (!stage) error = "cannot open " + path;
    if (stage && renderDelegate) session = std::make_unique<RenderSession>(stage, *renderDelegate);
  }
  bool Ok(benchmark::State& state) {
    if (!session) state.SkipWithError(error.c_str());
    return session != nullptr;
  }
};

// samples 0: the exact method.
void EdgeFrame(benchmark::State& state, int samples) {
  EdgeBenchScene& scene = EdgeBenchScene::Get();
  if (!scene.Ok(state)) return;
  RenderRequest request;
  request.relight = false;  // every frame measured is drawn
  request.resolution = EdgeBenchResolution();
  request.edgeMethod = samples > 0 ? EdgeFieldMethod::Sparse : EdgeFieldMethod::Exact;
  request.edgeSamples = samples;
  RenderResult result;
  auto render = [&](FrameStats& stats) {
    return scene.session->Render(0.0, request, stats, &result);
  };
  FrameStats warm;  // programs compiled, targets allocated, meshes uploaded
  if (!render(warm)) {
    state.SkipWithError("render failed");
    return;
  }
  std::vector<double> gbuffer, edge, shade, edgeCpu, shadeCpu, ratio, cpuRatio;
  for (auto _ : state) {
    FrameStats stats;
    if (!render(stats)) {
      state.SkipWithError("render failed");
      return;
    }
    gbuffer.push_back(stats.PhaseMs("gbuffer"));
    edge.push_back(stats.PhaseMs("edgeField"));
    shade.push_back(stats.PhaseMs("shade"));
    edgeCpu.push_back(stats.PhaseCpuMs("edgeField"));
    shadeCpu.push_back(stats.PhaseCpuMs("shade"));
    ratio.push_back(edge.back() / std::max(1e-9, shade.back()));
    cpuRatio.push_back(edgeCpu.back() / std::max(1e-9, shadeCpu.back()));
  }
  state.counters["gbuffer_ms"] = Median(gbuffer);  // drawn only for the edge field
  state.counters["edge_ms"] = Median(edge);
  state.counters["shade_ms"] = Median(shade);
  state.counters["edge_over_shade"] = Median(ratio);
  state.counters["edge_cpu_ms"] = Median(edgeCpu);
  state.counters["shade_cpu_ms"] = Median(shadeCpu);
  state.counters["cpu_ratio"] = Median(cpuRatio);
}

void EdgeExact(benchmark::State& state) { EdgeFrame(state, 0); }
void EdgeSparse(benchmark::State& state) { EdgeFrame(state, int(state.range(0))); }

// A few iterations: a 1080p frame takes seconds on llvmpipe.
BENCHMARK(EdgeExact)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(EdgeSparse)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->Arg(8)
    ->Arg(16)
    ->Arg(24)
    ->Arg(32)
    ->Arg(64);

}  // namespace
}  // namespace hds
