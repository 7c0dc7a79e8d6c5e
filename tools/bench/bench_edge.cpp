// Edge field benchmarks (thesis 5.6.1) on the edge cube stage at 1920×1080: the edge field
// pass of the exact separable distance transform and of the sparse M-sample method
// (M = 8 … 64), each beside the shading pass of the same frame (target: edge ≤ shade).
// Counters: edge_ms / shade_ms (FrameStats "edgeField" / "shade"), averaged per iteration.
// HDS_BENCH_RES (e.g. 960x540) overrides the resolution.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "delegate/render_delegate.h"
#include "delegate/render_index.h"
#include "delegate/scene_delegate.h"
#include "schemas/stage.h"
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
  std::unique_ptr<Stage> stage;
  std::unique_ptr<RenderDelegate> renderDelegate;
  std::unique_ptr<SceneDelegate> sceneDelegate;
  std::unique_ptr<RenderIndex> index;
  std::string error;

  static EdgeBenchScene& Get() {
    static EdgeBenchScene scene;
    return scene;
  }
  EdgeBenchScene() {
    const std::string path = HDS_SOURCE_DIR "/stages/edge_cube.usda";
    stage = Stage::Open(path, diag);
    renderDelegate = RenderDelegate::Create(&error);
    if (!stage) {
      error = "cannot open " + path;
      return;
    }
    sceneDelegate = std::make_unique<SceneDelegate>(*stage, diag);
    index = std::make_unique<RenderIndex>(*sceneDelegate);
    index->Populate();
  }
  bool Ok(benchmark::State& state) {
    if (!stage || !renderDelegate) state.SkipWithError(error.c_str());
    return stage && renderDelegate;
  }
};

// samples 0: the exact method.
void EdgeFrame(benchmark::State& state, int samples) {
  EdgeBenchScene& scene = EdgeBenchScene::Get();
  if (!scene.Ok(state)) return;
  RenderRequest request;
  request.resolution = EdgeBenchResolution();
  request.edgeMethod = samples > 0 ? EdgeFieldMethod::Sparse : EdgeFieldMethod::Exact;
  request.edgeSamples = samples;
  RenderResult result;
  auto render = [&](FrameStats& stats) {
    scene.index->SetTime(0.0);
    scene.index->Sync(-1, stats);
    return scene.renderDelegate->Render(*scene.index, *scene.sceneDelegate, request, stats, &result,
                                        scene.diag);
  };
  FrameStats warm;  // programs compiled, targets allocated, meshes uploaded
  if (!render(warm)) {
    state.SkipWithError("render failed");
    return;
  }
  double edgeMs = 0, shadeMs = 0;
  for (auto _ : state) {
    FrameStats stats;
    if (!render(stats)) {
      state.SkipWithError("render failed");
      return;
    }
    edgeMs += stats.PhaseMs("edgeField");
    shadeMs += stats.PhaseMs("shade");
  }
  const double n = double(state.iterations());
  state.counters["edge_ms"] = edgeMs / n;
  state.counters["shade_ms"] = shadeMs / n;
  state.counters["edge_over_shade"] = shadeMs > 0 ? edgeMs / shadeMs : 0.0;
}

void EdgeExact(benchmark::State& state) { EdgeFrame(state, 0); }
void EdgeSparse(benchmark::State& state) { EdgeFrame(state, int(state.range(0))); }

// A few iterations: a 1080p frame takes seconds on llvmpipe.
BENCHMARK(EdgeExact)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(EdgeSparse)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->Arg(8)
    ->Arg(16)
    ->Arg(24)
    ->Arg(32)
    ->Arg(64);

}  // namespace
}  // namespace hds
