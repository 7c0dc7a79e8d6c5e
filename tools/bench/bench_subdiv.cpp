// MeshRefiner cost on a 9.6k-vertex torus cage refined to level 3 (614k vertices): the
// once-per-topology Build, and the per-frame work (refine the points, compute normals) for
// both refinement paths, so the cheaper whole-sequence path can be chosen.

#include <benchmark/benchmark.h>

#include <cmath>

#include "delegate/mesh_refiner.h"

namespace hds {
namespace {

constexpr int kRings = 100, kSides = 96, kLevel = 3;

struct TorusCage {
  MeshTopology topology;
  std::vector<float> points;
  std::vector<int> stIndices;  // one uv value per face-vertex corner of the (u, v) grid
};

const TorusCage& Torus() {
  static const TorusCage torus = [] {
    TorusCage t;
    const float pi = 3.14159265f;
    for (int i = 0; i < kRings; ++i)
      for (int j = 0; j < kSides; ++j) {
        float a = 2 * pi * float(i) / kRings, b = 2 * pi * float(j) / kSides;
        float r = 1.0f + 0.3f * std::cos(b);
        t.points.insert(t.points.end(), {r * std::cos(a), r * std::sin(a), 0.3f * std::sin(b)});
      }
    auto vertex = [](int i, int j) { return (i % kRings) * kSides + (j % kSides); };
    auto uvValue = [](int i, int j) { return i * (kSides + 1) + j; };  // seams at i, j = 0
    for (int i = 0; i < kRings; ++i)
      for (int j = 0; j < kSides; ++j) {
        t.topology.faceVertexCounts.push_back(4);
        t.topology.faceVertexIndices.insert(
            t.topology.faceVertexIndices.end(),
            {vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
        t.stIndices.insert(t.stIndices.end(), {uvValue(i, j), uvValue(i + 1, j),
                                               uvValue(i + 1, j + 1), uvValue(i, j + 1)});
      }
    return t;
  }();
  return torus;
}

RefinerInput TorusInput(RefinementPath path, bool withSt) {
  RefinerInput in;
  in.topology = Torus().topology;
  in.level = kLevel;
  in.path = path;
  if (withSt) in.faceVaryingIndices = {Torus().stIndices};
  return in;
}

const MeshRefiner& BuiltRefiner(RefinementPath path) {
  static MeshRefiner stencils, levels;
  MeshRefiner& r = path == RefinementPath::Stencils ? stencils : levels;
  if (!r.IsBuilt()) {
    std::string error;
    r.Build(TorusInput(path, false), &error);
  }
  return r;
}

void BM_SubdivBuild(benchmark::State& state) {
  RefinementPath path = RefinementPath(state.range(0));
  bool withSt = state.range(1) != 0;
  for (auto _ : state) {
    MeshRefiner r;
    std::string error;
    if (!r.Build(TorusInput(path, withSt), &error)) state.SkipWithError(error.c_str());
    benchmark::DoNotOptimize(r.Triangles().data());
    state.counters["refinedVertices"] = r.RefinedVertexCount();
    state.counters["drawVertices"] = r.DrawVertexCount();
  }
  state.SetLabel(std::string(path == RefinementPath::Stencils ? "stencils" : "levelByLevel") +
                 (withSt ? " +st" : ""));
}
BENCHMARK(BM_SubdivBuild)
    ->ArgsProduct({{int(RefinementPath::Stencils), int(RefinementPath::LevelByLevel)}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);  // seconds each: once keeps `hdstylized bench` short

void BM_SubdivRefineVertex(benchmark::State& state) {
  RefinementPath path = RefinementPath(state.range(0));
  const MeshRefiner& r = BuiltRefiner(path);
  std::vector<float> refined;
  for (auto _ : state) {
    r.RefineVertex(Torus().points.data(), 3, &refined);
    benchmark::DoNotOptimize(refined.data());
  }
  state.SetLabel(path == RefinementPath::Stencils ? "stencils" : "levelByLevel");
}
BENCHMARK(BM_SubdivRefineVertex)
    ->Arg(int(RefinementPath::Stencils))
    ->Arg(int(RefinementPath::LevelByLevel))
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

// Arg 1: limit normals (recorded limit-tangent masks); arg 0: area-weighted normals of the
// same refined triangles (what bilinear and none meshes get), for comparison.
void BM_SubdivComputeNormals(benchmark::State& state) {
  const bool limit = state.range(0) != 0;
  static MeshRefiner bilinear;
  if (!limit && !bilinear.IsBuilt()) {
    RefinerInput in = TorusInput(RefinementPath::LevelByLevel, false);
    in.topology.scheme = SubdivisionScheme::Bilinear;
    std::string error;
    bilinear.Build(in, &error);
  }
  const MeshRefiner& smooth = BuiltRefiner(RefinementPath::LevelByLevel);
  const MeshRefiner& r = limit ? smooth : bilinear;
  std::vector<float> refined, normals;
  smooth.RefineVertex(Torus().points.data(), 3, &refined);
  for (auto _ : state) {
    r.ComputeNormals(refined, &normals);
    benchmark::DoNotOptimize(normals.data());
  }
  state.SetLabel(r.HasLimitNormals() ? "limit" : "areaWeighted");
}
BENCHMARK(BM_SubdivComputeNormals)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

// One animated frame: new points refined, then normals.
void BM_SubdivFrame(benchmark::State& state) {
  RefinementPath path = RefinementPath(state.range(0));
  const MeshRefiner& r = BuiltRefiner(path);
  std::vector<float> refined, normals;
  for (auto _ : state) {
    r.RefineVertex(Torus().points.data(), 3, &refined);
    r.ComputeNormals(refined, &normals);
    benchmark::DoNotOptimize(normals.data());
  }
  state.SetLabel(path == RefinementPath::Stencils ? "stencils" : "levelByLevel");
}
BENCHMARK(BM_SubdivFrame)
    ->Arg(int(RefinementPath::Stencils))
    ->Arg(int(RefinementPath::LevelByLevel))
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace
}  // namespace hds
