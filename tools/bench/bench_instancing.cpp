// Instancing benchmark (docs/performance.md, docs/instancing.md): N instances of a UV sphere
// of F quads (subdivisionScheme none, so that both sides draw the same triangles) through a
// PointInstancer, against the same geometry merged into one mesh, at 1920×1080, measured side
// by side in one loop; medians of the steady frame (FrameStats ms) and their ratio
// (target: instanced ≤ 1.2× merged). Args: instances, quads per sphere.
// HDS_BENCH_RES (e.g. 960x540) overrides the resolution.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>

#include "delegate/render_session.h"
#include "schemas/usda_parser.h"
#include "tools/bench/bench_stats.h"

namespace hds {
namespace {

struct Sphere {
  std::vector<glm::dvec3> points;
  std::vector<int> counts, indices;
};

// A UV sphere of radius 0.9 with `slices` × `stacks` quads (the poles' rows degenerate).
Sphere MakeSphere(int quads) {
  const int stacks = std::max(2, int(std::sqrt(quads / 2.0)));
  const int slices = std::max(3, quads / stacks);
  Sphere s;
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const double theta = M_PI * j / stacks, phi = 2 * M_PI * i / slices;
      s.points.emplace_back(0.9 * std::sin(theta) * std::cos(phi), 0.9 * std::cos(theta),
                            0.9 * std::sin(theta) * std::sin(phi));
    }
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const int a = j * slices + i, b = j * slices + (i + 1) % slices;
      s.counts.push_back(4);
      s.indices.insert(s.indices.end(), {a, b, b + slices, a + slices});
    }
  return s;
}

glm::dvec3 GridPosition(int i, int columns) {
  return glm::dvec3(2.0 * (i % columns), 2.0 * (i / columns), 0.0);
}

void WriteMesh(std::ostringstream& s, const std::string& name, const Sphere& sphere, int copies,
               int columns) {
  s << "def Mesh \"" << name << "\" {\n  uniform token subdivisionScheme = \"none\"\n"
    << "  int[] faceVertexCounts = [";
  for (int c = 0; c < copies; ++c)
    for (size_t f = 0; f < sphere.counts.size(); ++f) s << (c || f ? ", " : "") << 4;
  s << "]\n  int[] faceVertexIndices = [";
  const int n = int(sphere.points.size());
  for (int c = 0; c < copies; ++c)
    for (size_t k = 0; k < sphere.indices.size(); ++k)
      s << (c || k ? ", " : "") << sphere.indices[k] + c * n;
  s << "]\n  point3f[] points = [";
  for (int c = 0; c < copies; ++c) {
    const glm::dvec3 at = copies > 1 ? GridPosition(c, columns) : glm::dvec3(0.0);
    for (int k = 0; k < n; ++k) {
      const glm::dvec3 p = sphere.points[k] + at;
      s << (c || k ? ", " : "") << "(" << p.x << ", " << p.y << ", " << p.z << ")";
    }
  }
  s << "]\n}\n";
}

std::string StageText(int instances, int quads, bool merged) {
  const Sphere sphere = MakeSphere(quads);
  const int columns = int(std::ceil(std::sqrt(double(instances))));
  const int rows = (instances + columns - 1) / columns;
  std::ostringstream s;
  s.precision(9);
  // The camera frames the grid: 16:9, 15.29 mm vertical aperture, 50 mm lens.
  const double cx = columns - 1.0, cy = rows - 1.0;
  const double distance = std::max(cy + 2.0, (cx + 2.0) * 9.0 / 16.0) * 50.0 / 15.2908 * 0.55;
  s << "#usda 1.0\ndef Camera \"Cam\" {\n  float verticalAperture = 15.2908\n"
    << "  float horizontalAperture = 27.1836\n  double3 xformOp:translate = (" << cx << ", " << cy
    << ", " << distance << ")\n  float2 clippingRange = (1, " << 2 * distance << ")\n"
    << "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n}\n";
  s << "def DistantLight \"Key\" { float3 xformOp:rotateXYZ = (-30, -20, 0)\n"
    << "  uniform token[] xformOpOrder = [\"xformOp:rotateXYZ\"] }\n";
  if (merged) {
    WriteMesh(s, "Merged", sphere, instances, columns);
    return s.str();
  }
  s << "def PointInstancer \"Grid\" {\n  int[] protoIndices = [";
  for (int i = 0; i < instances; ++i) s << (i ? ", 0" : "0");
  s << "]\n  point3f[] positions = [";
  for (int i = 0; i < instances; ++i) {
    const glm::dvec3 p = GridPosition(i, columns);
    s << (i ? ", " : "") << "(" << p.x << ", " << p.y << ", " << p.z << ")";
  }
  s << "]\n  rel prototypes = [</Grid/Ball>]\n";
  WriteMesh(s, "Ball", sphere, 1, columns);
  s << "}\n";
  return s.str();
}

struct Scene {
  Diagnostics diag;
  std::unique_ptr<RenderSession> session;
  RenderResult result;
  Scene(const std::string& text, RenderDelegate& rd) {
    std::shared_ptr<Layer> layer = ParseUsda(text, "bench_instancing.usda", diag);
    std::shared_ptr<Stage> stage = layer ? Stage::FromLayer(layer, diag) : nullptr;
    if (stage) session = std::make_unique<RenderSession>(stage, rd);
  }
  bool Render(const RenderRequest& request, FrameStats* stats) {
    return session->Render(0, request, *stats, &result);
  }
};

void InstancedVsMerged(benchmark::State& state) {
  const int instances = int(state.range(0)), quads = int(state.range(1));
  std::string error;
  auto renderer = RenderDelegate::Create(&error);
  if (!renderer) return state.SkipWithError(error.c_str());
  Scene instanced(StageText(instances, quads, false), *renderer);
  Scene merged(StageText(instances, quads, true), *renderer);
  if (!instanced.session || !merged.session) return state.SkipWithError("cannot build the stages");
  RenderRequest request;
  request.resolution = glm::ivec2(1920, 1080);
  if (const char* env = std::getenv("HDS_BENCH_RES"))
    std::sscanf(env, "%dx%d", &request.resolution.x, &request.resolution.y);
  request.supersample = 1;
  request.relight = false;  // every frame draws the geometry
  FrameStats first;
  if (!instanced.Render(request, &first) || first.instances != instances)
    return state.SkipWithError("the instanced frame failed");
  FrameStats mergedFirst;
  if (!merged.Render(request, &mergedFirst) || mergedFirst.refinedMeshes.empty())
    return state.SkipWithError("the merged mesh was not drawn (memory budget?)");
  std::vector<double> inst, merge, instCpu, mergeCpu;
  for (auto _ : state) {
    for (Scene* scene : {&instanced, &merged}) {
      FrameStats stats;
      const double cpu = ProcessCpuMs();
      scene->Render(request, &stats);
      (scene == &instanced ? instCpu : mergeCpu).push_back(ProcessCpuMs() - cpu);
      (scene == &instanced ? inst : merge).push_back(stats.TotalMs());
    }
  }
  state.counters["instanced_ms"] = Median(inst);
  state.counters["merged_ms"] = Median(merge);
  state.counters["ratio"] = Median(inst) / std::max(1e-9, Median(merge));
  // Each iteration's instanced / merged CPU time, paired: the steadiest figure on a loaded
  // machine (llvmpipe's work is CPU work).
  std::vector<double> cpuRatio;
  for (size_t i = 0; i < instCpu.size(); ++i)
    cpuRatio.push_back(instCpu[i] / std::max(1e-9, mergeCpu[i]));
  state.counters["cpu_ratio"] = Median(cpuRatio);
  state.counters["instanced_cpu_ms"] = Median(instCpu);
  state.counters["merged_cpu_ms"] = Median(mergeCpu);
  state.counters["triangles_M"] = 2.0 * instances * MakeSphere(quads).counts.size() * 1e-6;
  state.counters["instanced_upload_MB"] = first.uploadedBytes * 1e-6;
  state.counters["merged_upload_MB"] = mergedFirst.uploadedBytes * 1e-6;
}

// 10,000 spheres of 200 quads and 1,000 of 2,048 (4M triangles each). The 10,000 ×
// 2,048 (41M triangles) is registered only with HDS_BENCH_INSTANCING_FULL=1: its merged mesh
// alone needs ~12 GB to refine (kBytesPerRefinedFace), more than a shared 24 GB machine spares.
BENCHMARK(InstancedVsMerged)
    ->Args({10000, 200})
    ->Args({1000, 2048})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

const bool kFullRegistered = [] {
  if (const char* env = std::getenv("HDS_BENCH_INSTANCING_FULL"); env && env[0] == '1')
    benchmark::RegisterBenchmark("InstancedVsMerged/10000/2048",
                                 [](benchmark::State& state) { InstancedVsMerged(state); })
        ->Args({10000, 2048})
        ->Unit(benchmark::kMillisecond)
        ->Iterations(3);
  return true;
}();

}  // namespace
}  // namespace hds
