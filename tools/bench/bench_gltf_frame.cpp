// glTF frames through the render delegate: Fox.glb (24-joint skin, textured) at 1920×1080.
// - GltfFoxStageOpen: Stage::Open of the .glb (parse, accessors, skinning sampled onto time
//   samples, the embedded texture cached); bench_gltf.cpp splits the layer read further.
// - GltfFoxAnimationFrame: steps through the Survey clip, one frame per iteration, and reports
//   the median `sync` (scene evaluation: reading the frame's skinned points, normals and
//   transforms into the draw data) against the median render (upload, passes, readback).
//   Target: evaluation ≤ 10% of the frame's render time.
// HDS_BENCH_RES (e.g. 960x540) overrides the resolution.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "delegate/render_session.h"
#include "tools/bench/bench_stats.h"

#ifndef HDS_EXTERNAL_DIR
#define HDS_EXTERNAL_DIR HDS_SOURCE_DIR "/tests/data/external"
#endif

namespace hds {
namespace {

const std::string kFoxGlb = std::string(HDS_EXTERNAL_DIR) + "/gltf/Fox/Fox.glb";

using Clock = std::chrono::steady_clock;
double MsSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

void GltfFoxStageOpen(benchmark::State& state) {
  for (auto _ : state) {
    Diagnostics diag;
    std::unique_ptr<Stage> stage = Stage::Open(kFoxGlb, diag);
    if (!stage) {
      state.SkipWithError(("cannot open " + kFoxGlb).c_str());
      return;
    }
    benchmark::DoNotOptimize(stage);
  }
}
BENCHMARK(GltfFoxStageOpen)->Unit(benchmark::kMillisecond)->Iterations(5);

void GltfFoxAnimationFrame(benchmark::State& state) {
  Diagnostics diag;
  std::shared_ptr<Stage> stage = Stage::Open(kFoxGlb, diag);
  std::string error;
  std::unique_ptr<RenderDelegate> rd = RenderDelegate::Create(&error);
  if (!stage || !rd) {
    state.SkipWithError(stage ? error.c_str() : "cannot open Fox.glb");
    return;
  }
  RenderRequest request;
  request.resolution = glm::ivec2(1920, 1080);
  if (const char* env = std::getenv("HDS_BENCH_RES"))
    std::sscanf(env, "%dx%d", &request.resolution.x, &request.resolution.y);
  RenderSession session(stage, *rd);
  const double start = stage->timeRange().startTimeCode, end = stage->timeRange().endTimeCode;

  auto renderFrame = [&](double t, double* syncMs, double* renderMs) {
    FrameStats stats;
    RenderResult result;
    auto t0 = Clock::now();
    session.Sync(t, stats);
    *syncMs = MsSince(t0);
    t0 = Clock::now();
    const bool ok = session.Draw(request, stats, &result);
    *renderMs = MsSince(t0);
    return ok && !stats.evaluatedMeshes.empty();
  };
  // The first frame refines and uploads everything: not a steady animation frame.
  double s0, r0;
  renderFrame(start, &s0, &r0);
  std::vector<double> sync, render;
  double t = start;
  for (auto _ : state) {
    t = t + 1.0 > end ? start + 1.0 : t + 1.0;  // never repeat a frame: each one evaluates
    double s, r;
    if (!renderFrame(t, &s, &r)) {
      state.SkipWithError("frame failed or evaluated nothing");
      return;
    }
    sync.push_back(s);
    render.push_back(r);
  }
  state.counters["first_frame_ms"] = s0 + r0;
  state.counters["sync_ms"] = Median(sync);
  state.counters["render_ms"] = Median(render);
  state.counters["sync_share"] = Median(sync) / std::max(1e-9, Median(render));
  state.counters["frames"] = double(sync.size());
}
BENCHMARK(GltfFoxAnimationFrame)->Unit(benchmark::kMillisecond)->Iterations(40);

}  // namespace
}  // namespace hds
