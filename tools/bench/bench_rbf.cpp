// The RBF offset solver at the sizes of the thesis's Table 4.1 (2011, 8001, 31921 vertices in
// the stroke region; 68, 114, 311 unknowns = boundary constraints + 4 polynomial terms).
// Thesis, 2.16 GHz Core Duo (2007): solve 0.63 / 3.96 / 27.3 ms, evaluation ("RBF(dist)")
// 5.0 / 19.5 / 88 ms. Target here: at least 10x faster each.

#include <benchmark/benchmark.h>
#include <shading/brushes.h>
#include <shading/rbf.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

namespace hds {
namespace {

constexpr double kPi = 3.14159265358979323846;

// `count` points spread evenly (Fibonacci spiral) over a spherical cap of angular radius `cap`.
std::vector<glm::dvec3> CapPoints(int count, double cap) {
  std::vector<glm::dvec3> points;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (1.0 - std::cos(cap)) * (i + 0.5) / count;
    const double r = std::sqrt(1.0 - z * z);
    points.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
  }
  return points;
}

// Boundary constraints of a stroke: a wavy closed curve inside the cap (not planar), valued
// d0 - L.N as Eq. 4.5 gives them.
void StrokeConstraints(int count, double cap, std::vector<glm::dvec3>& points,
                       std::vector<double>& values) {
  const glm::dvec3 light = glm::normalize(glm::dvec3(1.0, 0.3, 0.2));
  for (int i = 0; i < count; ++i) {
    const double t = 2.0 * kPi * i / count;
    const double polar = cap * (0.6 + 0.1 * std::sin(5.0 * t));
    const glm::dvec3 p(std::sin(polar) * std::cos(t), std::sin(polar) * std::sin(t),
                       std::cos(polar));
    points.push_back(p);
    values.push_back(0.5 - glm::dot(light, p));
  }
}

void BM_RbfSolve(benchmark::State& state) {
  const int unknowns = static_cast<int>(state.range(1));
  std::vector<glm::dvec3> points;
  std::vector<double> values;
  StrokeConstraints(unknowns - 4, 0.5, points, values);
  RbfFitReport report;
  for (auto _ : state) {
    RbfInterpolant rbf = RbfInterpolant::Fit(points, values, 1, {}, &report);
    benchmark::DoNotOptimize(rbf);
  }
  state.counters["unknowns"] = report.centers + report.polynomialRank;
  state.counters["condition"] = report.conditionEstimate;
}

void BM_RbfEvaluate(benchmark::State& state) {
  const int vertices = static_cast<int>(state.range(0));
  const int unknowns = static_cast<int>(state.range(1));
  std::vector<glm::dvec3> points;
  std::vector<double> values;
  StrokeConstraints(unknowns - 4, 0.5, points, values);
  const RbfInterpolant rbf = RbfInterpolant::Fit(points, values, 1);
  const std::vector<glm::dvec3> region = CapPoints(vertices, 0.5);
  std::vector<double> out(region.size());
  for (auto _ : state) {
    rbf.EvaluateMany(region.data(), region.size(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["vertices"] = vertices;
  state.counters["centers"] = rbf.CenterCount();
}

// Table 4.1 rows: {vertices in the stroke region, RBF unknowns}.
BENCHMARK(BM_RbfSolve)
    ->Args({2011, 68})
    ->Args({8001, 114})
    ->Args({31921, 311})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RbfEvaluate)
    ->Args({2011, 68})
    ->Args({8001, 114})
    ->Args({31921, 311})
    ->Unit(benchmark::kMillisecond);

// A whole boundary stroke (distance field, constraints, solve, evaluation, side checks) on an
// 80k-vertex sphere with a stroke region of about 8000 vertices.
void BM_BoundaryStroke(benchmark::State& state) {
  const OffsetMesh mesh = OffsetMesh::UvSphere(200, 400, 1.0);
  const std::vector<float> brightness = DiffuseTerm(mesh, glm::dvec3(1.0, 0.0, 0.0));
  const std::vector<float> offsets(mesh.VertexCount(), 0.0f);
  BrushSettings settings;
  settings.radius = 0.3;
  settings.bandWidth = 0.15;
  settings.threshold = 0.3;
  const std::vector<glm::dvec3> centerline = {{-0.2, 0.2, -0.96}, {-0.2, -0.2, -0.96}};
  PaintReport report;
  for (auto _ : state) {
    std::vector<float> painted =
        ApplyBrush(mesh, brightness, offsets, centerline, settings, &report);
    benchmark::DoNotOptimize(painted.data());
  }
  state.counters["verticesInD"] = report.verticesInD;
  state.counters["constraints"] = report.constraints;
  state.counters["solve_ms"] = report.solveMs;
  state.counters["evaluate_ms"] = report.evaluateMs;
  state.counters["refinements"] = report.refinements;
}
BENCHMARK(BM_BoundaryStroke)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace hds
