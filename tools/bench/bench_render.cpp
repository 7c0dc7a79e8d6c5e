// Rendering benchmarks on the demo stage at 1920×1080, measured side by side in one run:
// - DemoFirstFrame: a fresh render index's first frame (refinement, stencils, uploads, shading);
// - DemoCelFrame / DemoLambertFrame: the same steady frame with full cel shading and with a
//   bare Lambert shader over the same geometry (target: cel ≤ 1.3× Lambert);
// - DemoLightOnlyFrame: a frame in which only the key light changed (target: ≥ 3× cheaper than
//   the first frame).
// - DemoCelVsLambert: cel and Lambert frames alternated in one loop (so machine load hits both
//   alike), reporting the median shading-pass and whole-frame ms of each and their ratios.
// HDS_BENCH_STAGE overrides the stage, HDS_BENCH_RES (e.g. 960x540) the resolution.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "delegate/render_delegate.h"
#include "delegate/render_index.h"
#include "delegate/scene_delegate.h"
#include "schemas/stage.h"

namespace hds {
namespace {

std::string BenchStagePath() {
  const char* env = std::getenv("HDS_BENCH_STAGE");
  return env ? env : HDS_SOURCE_DIR "/stages/demo.usda";
}

glm::ivec2 BenchResolution() {
  int w = 1920, h = 1080;
  if (const char* env = std::getenv("HDS_BENCH_RES")) std::sscanf(env, "%dx%d", &w, &h);
  return glm::ivec2(w, h);
}

// One stage, one context, shared by the cases.
struct BenchScene {
  Diagnostics diag;
  std::unique_ptr<Stage> stage;
  std::unique_ptr<RenderDelegate> renderDelegate;
  std::string error;

  static BenchScene& Get() {
    static BenchScene scene;
    return scene;
  }
  BenchScene() {
    stage = Stage::Open(BenchStagePath(), diag);
    renderDelegate = RenderDelegate::Create(&error);
    if (!stage) error = "cannot open " + BenchStagePath();
  }
  bool Ok(benchmark::State& state) {
    if (!stage || !renderDelegate) state.SkipWithError(error.c_str());
    return stage && renderDelegate;
  }
};

struct Frame {
  Diagnostics diag;
  SceneDelegate sceneDelegate;
  RenderIndex index;
  explicit Frame(const Stage& stage) : sceneDelegate(stage, diag), index(sceneDelegate) {
    index.Populate();
  }
  bool Render(RenderDelegate& rd, double time, const RenderRequest& request,
              FrameStats* out = nullptr) {
    FrameStats stats;
    RenderResult result;
    index.SetTime(time);
    index.Sync(-1, stats);
    const bool ok = rd.Render(index, sceneDelegate, request, stats, &result, diag);
    if (out) *out = stats;
    return ok;
  }
};

RenderRequest Request(bool lambert) {
  RenderRequest r;
  r.resolution = BenchResolution();
  r.bareLambert = lambert;
  return r;
}

void DemoFirstFrame(benchmark::State& state) {
  BenchScene& scene = BenchScene::Get();
  if (!scene.Ok(state)) return;
  const double start = scene.stage->timeRange().startTimeCode;
  for (auto _ : state) {
    Frame frame(*scene.stage);
    if (!frame.Render(*scene.renderDelegate, start, Request(false)))
      state.SkipWithError("render failed");
  }
}

void SteadyFrame(benchmark::State& state, bool lambert) {
  BenchScene& scene = BenchScene::Get();
  if (!scene.Ok(state)) return;
  Frame frame(*scene.stage);
  const double start = scene.stage->timeRange().startTimeCode;
  frame.Render(*scene.renderDelegate, start, Request(lambert));
  for (auto _ : state) frame.Render(*scene.renderDelegate, start, Request(lambert));
}
void DemoCelFrame(benchmark::State& state) { SteadyFrame(state, false); }
void DemoLambertFrame(benchmark::State& state) { SteadyFrame(state, true); }

void DemoLightOnlyFrame(benchmark::State& state) {
  BenchScene& scene = BenchScene::Get();
  if (!scene.Ok(state)) return;
  Frame frame(*scene.stage);
  const double start = scene.stage->timeRange().startTimeCode;
  frame.Render(*scene.renderDelegate, start, Request(false));
  for (auto _ : state) {
    for (const auto& [path, light] : frame.index.lights())
      frame.index.changeTracker().MarkDirty(path, Dirty::Params);
    frame.Render(*scene.renderDelegate, start, Request(false));
  }
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double PhaseMs(const FrameStats& s, const std::string& phase) {
  for (const auto& [name, ms] : s.ms)
    if (name == phase) return ms;
  return 0.0;
}

void DemoCelVsLambert(benchmark::State& state) {
  BenchScene& scene = BenchScene::Get();
  if (!scene.Ok(state)) return;
  Frame frame(*scene.stage);
  const double start = scene.stage->timeRange().startTimeCode;
  frame.Render(*scene.renderDelegate, start, Request(false));
  frame.Render(*scene.renderDelegate, start, Request(true));
  std::vector<double> celPass, lambertPass, celFrame, lambertFrame;
  for (auto _ : state) {
    for (bool lambert : {false, true}) {
      FrameStats stats;
      frame.Render(*scene.renderDelegate, start, Request(lambert), &stats);
      (lambert ? lambertPass : celPass).push_back(PhaseMs(stats, lambert ? "lambert" : "shade"));
      (lambert ? lambertFrame : celFrame).push_back(stats.TotalMs());
    }
  }
  state.counters["cel_pass_ms"] = Median(celPass);
  state.counters["lambert_pass_ms"] = Median(lambertPass);
  state.counters["pass_ratio"] = Median(celPass) / std::max(1e-9, Median(lambertPass));
  state.counters["cel_frame_ms"] = Median(celFrame);
  state.counters["lambert_frame_ms"] = Median(lambertFrame);
  state.counters["frame_ratio"] = Median(celFrame) / std::max(1e-9, Median(lambertFrame));
}

BENCHMARK(DemoFirstFrame)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(DemoCelFrame)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(DemoLambertFrame)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(DemoLightOnlyFrame)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(DemoCelVsLambert)->Unit(benchmark::kMillisecond)->Iterations(9);

}  // namespace
}  // namespace hds
