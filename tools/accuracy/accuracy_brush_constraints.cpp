// Knob: the boundary brush's constraint density (BrushSettings::constraintStride). The first
// boundary stroke of the shipped stroke file is painted on a dense unit sphere (the stroke's
// mesh, /World/Keyed of stages/offsets_demo.usda, is a unit-radius cage) under a distant light
// placed so that the stroke crosses the terminator. Every crossing edge as a constraint is the
// reference; every 2nd, 4th, ... edge is cheaper to solve and may put vertices on the wrong side.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

#include "shading/brushes.h"
#include "shading/offset_mesh.h"
#include "shading/stroke.h"
#include "tools/accuracy/accuracy_metrics.h"
#include "tools/accuracy/accuracy_report.h"

namespace hds {
namespace {

struct BrushRun {
  std::vector<float> offsets;
  PaintReport report;
  double ms = 0;  // median of constraint build + solves + evaluations (distance field excluded)
};

BrushRun Paint(const OffsetMesh& mesh, const std::vector<float>& brightness,
               const std::vector<glm::dvec3>& centerline, const BrushSettings& settings,
               int repeats) {
  BrushRun run;
  const std::vector<float> zero(mesh.VertexCount(), 0.0f);
  ApplyBrush(mesh, brightness, zero, centerline, settings);  // warm-up: caches, allocations
  std::vector<double> ms;
  for (int i = 0; i < std::max(1, repeats); ++i) {
    const auto start = std::chrono::steady_clock::now();
    run.offsets = ApplyBrush(mesh, brightness, zero, centerline, settings, &run.report);
    const double wall =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ms.push_back(wall - run.report.distanceMs);
  }
  run.ms = Median(ms);
  return run;
}

}  // namespace

bool SweepBrushConstraints(RenderDelegate&, const AccuracyOptions& options, KnobTable* table,
                           std::string* error) {
  Diagnostics diag;
  const std::vector<Stroke> strokes = ReadStrokeFile(options.strokeFile, diag);
  auto stroke = std::find_if(strokes.begin(), strokes.end(), [](const Stroke& s) {
    return s.brush == BrushKind::Boundary && !s.inScreenSpace && !s.objectPoints.empty();
  });
  if (stroke == strokes.end()) {
    *error = options.strokeFile + ": no boundary stroke with an object-space centerline";
    return false;
  }
  const int rings = options.quick ? 48 : 160;
  const OffsetMesh mesh = OffsetMesh::UvSphere(rings, 2 * rings, 1.0);
  std::vector<glm::dvec3> centerline;
  glm::dvec3 mean(0.0);
  for (const glm::dvec3& p : stroke->objectPoints) {
    centerline.push_back(glm::normalize(p));  // onto the unit sphere
    mean += centerline.back();
  }
  // The light 65 degrees from the stroke's mean normal: the centerline is dark (L.N = 0.42 <
  // d0 = 0.5), C reaches into the lit side and the band crosses the terminator, so all three
  // constraint kinds of Eq. 4.5 occur.
  const glm::dvec3 n = glm::normalize(mean);
  const glm::dvec3 side = glm::normalize(glm::cross(n, glm::dvec3(0, 1, 0)));
  const double angle = glm::radians(65.0);
  const glm::dvec3 towardLight = std::cos(angle) * n + std::sin(angle) * side;
  const std::vector<float> brightness = DiffuseTerm(mesh, towardLight);

  BrushSettings settings = SettingsFor(*stroke);
  // No grid thinning: the stride is the only thing that removes constraints.
  settings.rbf.maxCenters = 1 << 20;
  BrushSettings raw = settings;  // the first RBF solve as it is: no refinement, no enforcing
  raw.maxRefinements = 0;
  raw.enforceSides = false;

  const std::vector<int> strides =
      options.quick ? std::vector<int>{1, 4} : std::vector<int>{1, 2, 4, 8, 16, 32};
  table->id = "brush_constraints";
  table->title = "Boundary brush constraint density";
  table->stage = options.strokeFile;
  table->reference = "every crossing edge as a constraint (stride 1), first RBF solve";
  table->columns = {"stride",      "constraints",     "wrong_side", "wrong_side_pct",
                    "differs_ref", "differs_ref_pct", "ms",         "refinements",
                    "enforced",    "ms_with_fixes"};
  table->timeColumn = "ms";
  table->errorColumn = "wrong_side_pct";
  char setup[256];
  std::snprintf(setup, sizeof setup,
                "the first boundary stroke of the file (radius %g, band %g) on a UV sphere of "
                "%zu vertices, distant light 65° from the stroke's normal, d0 = %g; "
                "RbfOptions::maxCenters raised so no grid thinning happens",
                stroke->radius, stroke->bandWidth, mesh.VertexCount(), settings.threshold);
  table->notes = {
      setup,
      "stride N: the boundary point of every Nth crossing edge of each kind (dC, dD, the band's "
      "light/dark boundary) is a constraint (BrushSettings::constraintStride)",
      "wrong_side: vertices of D whose side after the first solve (no refinement, no "
      "enforcing) is not the stroke's intended one (C lit, the band D-C unchanged); _pct of D",
      "differs_ref: vertices whose side differs from the stride-1 first solve's",
      "ms: constraint build + RBF solve + evaluation over D (surface distance excluded), median",
      "refinements / enforced / ms_with_fixes: the default brush (up to 3 re-solves with the "
      "wrong vertices as constraints, then the rest set directly) at that stride"};
  std::vector<float> reference;
  for (int stride : strides) {
    raw.constraintStride = settings.constraintStride = stride;
    const BrushRun first = Paint(mesh, brightness, centerline, raw, options.repeats);
    if (!first.report.ok) {
      *error = "brush: " + first.report.error;
      return false;
    }
    if (stride == 1) reference = first.offsets;
    const BrushRun fixed = Paint(mesh, brightness, centerline, settings, options.repeats);
    const size_t differs =
        ToneSideDifferences(brightness, first.offsets, reference, settings.threshold);
    const double inD = std::max(1, first.report.verticesInD);
    if (stride == 1) table->defaultRow = int(table->settings.size());
    table->settings.push_back("every " + std::to_string(stride));
    table->values.push_back(
        {double(stride), double(first.report.constraints), double(first.report.wrongSideVertices),
         100.0 * first.report.wrongSideVertices / inD, double(differs),
         100.0 * double(differs) / inD, first.ms, double(fixed.report.refinements),
         double(fixed.report.enforcedVertices), fixed.ms});
  }
  return true;
}

}  // namespace hds
