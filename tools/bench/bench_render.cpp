// Rendering benchmarks on the demo stage at 1920×1080, each pair measured side by side in one
// loop (so machine load hits both alike), reporting medians (ms, from FrameStats) and ratios:
// - DemoFirstVsLightOnly: on stages/demo_lighting.usda (the demo creature held still while the
//   key light sweeps), the first frame of a fresh renderer and render index (refinement,
//   uploads, program compiles, the surface capture) against the next frame, in which only the
//   key light moved (relit; target: ratio ≥ 3);
// - DemoCelVsLambert: the steady frame with full cel shading against a bare Lambert shader
//   over the same geometry (target: cel ≤ 1.3× Lambert), both without the demo's ink lines;
// - DemoLinesVsNone: the demo's steady frame with its ink lines against the same frame with
//   them turned off (targets: the line pass ≤ 0.5× the shading pass, the frame with lines
//   ≤ 1.25× the frame without).
// HDS_BENCH_STAGE overrides the stage, HDS_BENCH_LIGHTING_STAGE the light-only sequence,
// HDS_BENCH_RES (e.g. 960x540) the resolution.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include "delegate/render_session.h"
#include "tools/bench/bench_stats.h"

namespace hds {
namespace {

std::string StagePath(const char* variable, const char* fallback) {
  const char* env = std::getenv(variable);
  return env ? env : std::string(HDS_SOURCE_DIR "/stages/") + fallback;
}

glm::ivec2 BenchResolution() {
  int w = 1920, h = 1080;
  if (const char* env = std::getenv("HDS_BENCH_RES")) std::sscanf(env, "%dx%d", &w, &h);
  return glm::ivec2(w, h);
}

// One stage, one context, shared by the cases.
struct BenchScene {
  Diagnostics diag;
  std::shared_ptr<Stage> stage;
  std::unique_ptr<RenderDelegate> renderDelegate;
  std::string error;

  static BenchScene& Demo() {
    static BenchScene scene(StagePath("HDS_BENCH_STAGE", "demo.usda"));
    return scene;
  }
  static BenchScene& Lighting() {
    static BenchScene scene(StagePath("HDS_BENCH_LIGHTING_STAGE", "demo_lighting.usda"));
    return scene;
  }
  explicit BenchScene(const std::string& path) {
    stage = Stage::Open(path, diag);
    renderDelegate = RenderDelegate::Create(&error);
    if (!stage) error = "cannot open " + path;
  }
  bool Ok(benchmark::State& state) {
    if (!stage || !renderDelegate) state.SkipWithError(error.c_str());
    return stage && renderDelegate;
  }
};

struct Frame {
  RenderSession session;
  RenderResult result;  // reused across frames, as `hdstylized render` does
  Frame(std::shared_ptr<Stage> stage, RenderDelegate& rd) : session(std::move(stage), rd) {}
  bool Render(double time, const RenderRequest& request, FrameStats* out = nullptr) {
    FrameStats stats;
    const bool ok = session.Render(time, request, stats, &result);
    if (!ok)
      for (const Diagnostic& d : session.diagnostics().Errors())
        std::fprintf(stderr, "%s\n", d.Format().c_str());
    if (out) *out = stats;
    return ok;
  }
};

// Turns every material's ink lines off (a session edit: inputs:lines:width = 0 on its surface
// shader), so that a case measures the shading alone. The index must have been synced.
void TurnLinesOff(RenderSession& session) {
  for (const auto& [path, material] : session.index().materials()) {
    if (!material->usesLines()) continue;
    std::optional<MaterialNetwork> network = session.sceneDelegate().GetMaterialResource(path);
    std::string error;
    if (!network || !session.SetValue(network->surfaceShader, "inputs:lines:width",
                                      Value::Numbers("float", {0.0}, false), &error))
      std::fprintf(stderr, "cannot turn the lines of %s off: %s\n", path.c_str(), error.c_str());
  }
}

RenderRequest Request(bool lambert) {
  RenderRequest r;
  r.resolution = BenchResolution();
  r.bareLambert = lambert;
  // One sample per pixel whatever the stage's stylized:supersample (demo.usda asks for 2x2),
  // so the figures stay comparable with docs/performance.md's.
  r.supersample = 1;
  return r;
}

void DemoCelVsLambert(benchmark::State& state) {
  BenchScene& scene = BenchScene::Demo();
  if (!scene.Ok(state)) return;
  Frame frame(scene.stage, *scene.renderDelegate);
  const double start = scene.stage->timeRange().startTimeCode;
  frame.Render(start, Request(false));
  TurnLinesOff(frame.session);
  frame.Render(start, Request(false));
  frame.Render(start, Request(true));
  std::vector<double> celPass, lambertPass, celFrame, lambertFrame, celCpu, lambertCpu;
  for (auto _ : state) {
    for (bool lambert : {false, true}) {
      FrameStats stats;
      const double cpuStart = ProcessCpuMs();
      frame.Render(start, Request(lambert), &stats);
      (lambert ? lambertCpu : celCpu).push_back(ProcessCpuMs() - cpuStart);
      (lambert ? lambertPass : celPass).push_back(stats.PhaseMs(lambert ? "lambert" : "shade"));
      (lambert ? lambertFrame : celFrame).push_back(stats.TotalMs());
    }
  }
  state.counters["cel_pass_ms"] = Median(celPass);
  state.counters["lambert_pass_ms"] = Median(lambertPass);
  state.counters["pass_ratio"] = Median(celPass) / std::max(1e-9, Median(lambertPass));
  state.counters["cel_frame_ms"] = Median(celFrame);
  state.counters["lambert_frame_ms"] = Median(lambertFrame);
  state.counters["frame_ratio"] = Median(celFrame) / std::max(1e-9, Median(lambertFrame));
  // Each iteration's cel / Lambert CPU time, paired: the steadiest figure on a loaded machine.
  std::vector<double> cpuRatio;
  for (size_t i = 0; i < celCpu.size(); ++i)
    cpuRatio.push_back(celCpu[i] / std::max(1e-9, lambertCpu[i]));
  state.counters["frame_cpu_ratio"] = Median(cpuRatio);
  state.counters["cel_cpu_ms"] = Median(celCpu);
  state.counters["lambert_cpu_ms"] = Median(lambertCpu);
}

// Per iteration a fresh renderer (no compiled programs, no textures, no targets) and render
// index render the first frame of the sequence (refinement, uploads, program compiles), then the
// next frame, in which only the key light moved. Creating the GL context is not part of either
// frame.
void DemoFirstVsLightOnly(benchmark::State& state) {
  BenchScene& scene = BenchScene::Lighting();
  if (!scene.Ok(state)) return;
  const double start = scene.stage->timeRange().startTimeCode;
  std::vector<double> first, lightOnly, firstPrep, lightOnlyPrep, firstCpu, lightOnlyCpu;
  for (auto _ : state) {
    std::string error;
    auto renderer = RenderDelegate::Create(&error);
    if (!renderer) return state.SkipWithError(error.c_str());
    Frame frame(scene.stage, *renderer);
    FrameStats stats;
    double cpuStart = ProcessCpuMs();
    frame.Render(start, Request(false), &stats);
    firstCpu.push_back(ProcessCpuMs() - cpuStart);
    first.push_back(stats.TotalMs());
    firstPrep.push_back(stats.PhaseMs("sync") + stats.PhaseMs("upload"));
    cpuStart = ProcessCpuMs();
    frame.Render(start + 1.0, Request(false), &stats);
    if (stats.passes.empty() || stats.passes.front() != "relight")
      return state.SkipWithError("the light-only frame was not relit");
    lightOnlyCpu.push_back(ProcessCpuMs() - cpuStart);
    lightOnly.push_back(stats.TotalMs());
    lightOnlyPrep.push_back(stats.PhaseMs("sync") + stats.PhaseMs("upload"));
  }
  state.counters["first_frame_ms"] = Median(first);
  state.counters["light_only_ms"] = Median(lightOnly);
  state.counters["ratio"] = Median(first) / std::max(1e-9, Median(lightOnly));
  state.counters["first_cpu_ms"] = Median(firstCpu);
  state.counters["light_only_cpu_ms"] = Median(lightOnlyCpu);
  state.counters["cpu_ratio"] = Median(firstCpu) / std::max(1e-9, Median(lightOnlyCpu));
  // What change tracking saves: the scene work before drawing (sync + upload).
  state.counters["first_sync_upload_ms"] = Median(firstPrep);
  state.counters["light_only_sync_upload_ms"] = Median(lightOnlyPrep);
}

// Two sessions on two copies of the stage (a session edit changes its stage), one with the
// lines turned off, rendered alternately.
void DemoLinesVsNone(benchmark::State& state) {
  BenchScene& scene = BenchScene::Demo();
  if (!scene.Ok(state)) return;
  Diagnostics diag;
  std::shared_ptr<Stage> plainStage = Stage::Open(StagePath("HDS_BENCH_STAGE", "demo.usda"), diag);
  if (!plainStage) return state.SkipWithError("cannot open the stage a second time");
  Frame inked(scene.stage, *scene.renderDelegate), plain(plainStage, *scene.renderDelegate);
  const double start = scene.stage->timeRange().startTimeCode;
  FrameStats stats;
  inked.Render(start, Request(false), &stats);
  if (std::find(stats.passes.begin(), stats.passes.end(), "lines") == stats.passes.end())
    return state.SkipWithError("the stage draws no ink lines");
  plain.Render(start, Request(false));
  TurnLinesOff(plain.session);
  std::vector<double> linePass, shadePass, gbufferPass, inkedFrame, plainFrame, ratio;
  for (auto _ : state) {
    inked.Render(start, Request(false), &stats);
    linePass.push_back(stats.PhaseMs("lines"));
    shadePass.push_back(stats.PhaseMs("shade"));
    gbufferPass.push_back(stats.PhaseMs("gbuffer"));
    inkedFrame.push_back(stats.TotalMs());
    ratio.push_back(stats.PhaseMs("lines") / std::max(1e-9, stats.PhaseMs("shade")));
    plain.Render(start, Request(false), &stats);
    plainFrame.push_back(stats.TotalMs());
  }
  state.counters["line_pass_ms"] = Median(linePass);
  state.counters["shade_pass_ms"] = Median(shadePass);
  state.counters["gbuffer_ms"] = Median(gbufferPass);
  state.counters["line_to_shade"] = Median(ratio);
  state.counters["frame_lines_ms"] = Median(inkedFrame);
  state.counters["frame_plain_ms"] = Median(plainFrame);
  state.counters["frame_ratio"] = Median(inkedFrame) / std::max(1e-9, Median(plainFrame));
}

BENCHMARK(DemoLinesVsNone)->Unit(benchmark::kMillisecond)->Iterations(9);
BENCHMARK(DemoFirstVsLightOnly)->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(DemoCelVsLambert)->Unit(benchmark::kMillisecond)->Iterations(15);

}  // namespace
}  // namespace hds
