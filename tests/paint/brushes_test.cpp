#include <gtest/gtest.h>
#include <shading/brushes.h>
#include <shading/surface_distance.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "paint_test_util.h"

namespace hds {
namespace {

using test::Lit;
using test::SpherePoint;

constexpr double kThreshold = 0.3;

struct Scene {
  OffsetMesh mesh = OffsetMesh::UvSphere(48, 96, 1.0);
  std::vector<float> brightness = DiffuseTerm(mesh, glm::dvec3(1, 0, 0));  // light from +X
  std::vector<float> offsets = std::vector<float>(mesh.VertexCount(), 0.0f);
};

BrushSettings Boundary(PaintMode mode, double radius, double band) {
  BrushSettings settings;
  settings.brush = BrushKind::Boundary;
  settings.mode = mode;
  settings.radius = radius;
  settings.bandWidth = band;
  settings.threshold = kThreshold;
  return settings;
}

// Checks Eq. 4.4 on the result of one boundary stroke: C on the painted side, the band D - C on
// its old side, everything outside D bit-identical.
void ExpectBoundaryStroke(const Scene& scene, const std::vector<float>& before,
                          const std::vector<float>& after,
                          const std::vector<glm::dvec3>& centerline, const BrushSettings& settings,
                          const PaintReport& report) {
  const SurfaceDistanceField field =
      ComputeSurfaceDistance(scene.mesh, centerline, settings.radius + settings.bandWidth);
  const std::vector<bool> litBefore = Lit(scene.brightness, before, kThreshold);
  const std::vector<bool> litAfter = Lit(scene.brightness, after, kThreshold);
  const bool light = settings.mode == PaintMode::Light;
  int inC = 0, inD = 0;
  for (size_t v = 0; v < after.size(); ++v) {
    ASSERT_TRUE(std::isfinite(after[v]));
    const double d = field.distance[v];
    if (d <= settings.radius) {
      ++inC;
      const double term = double(scene.brightness[v]) + after[v];
      if (light)
        EXPECT_GT(term, kThreshold) << "vertex " << v << " in C is not lit";
      else
        EXPECT_LT(term, kThreshold) << "vertex " << v << " in C is not dark";
    } else if (d <= settings.radius + settings.bandWidth) {
      ++inD;
      EXPECT_EQ(litAfter[v], litBefore[v]) << "band vertex " << v << " changed side";
    } else {
      EXPECT_EQ(std::memcmp(&after[v], &before[v], sizeof(float)), 0) << "vertex " << v;
    }
  }
  EXPECT_EQ(report.verticesInC, inC);
  EXPECT_EQ(report.verticesInD, inC + inD);
  EXPECT_EQ(report.wrongSideVertices, 0);
}

TEST(BoundaryBrush, LightStrokeOnTheDarkSide) {
  Scene scene;
  const std::vector<glm::dvec3> centerline = {SpherePoint(75, 140), SpherePoint(90, 150),
                                              SpherePoint(105, 160)};
  for (const glm::dvec3& p : centerline) ASSERT_LT(p.x, kThreshold);  // really in the dark
  const BrushSettings settings = Boundary(PaintMode::Light, 0.15, 0.15);
  PaintReport report;
  const std::vector<float> after =
      ApplyBrush(scene.mesh, scene.brightness, scene.offsets, centerline, settings, &report);
  ASSERT_TRUE(report.ok) << report.error;
  EXPECT_GT(report.verticesInC, 20);
  EXPECT_GT(report.constraints, 20);
  EXPECT_GT(report.changedVertices, report.verticesInC);
  EXPECT_GT(report.solveMs, 0.0);
  // The RBF itself (before any correction) gets nearly every vertex right.
  EXPECT_LE(report.firstSolveWrongSide, report.verticesInD / 10) << report.firstSolveWrongSide;
  ExpectBoundaryStroke(scene, scene.offsets, after, centerline, settings, report);
}

TEST(BoundaryBrush, ReportCountsTheRbfsWrongSideHonestly) {
  Scene scene;
  const std::vector<glm::dvec3> centerline = {SpherePoint(60, 120), SpherePoint(90, 180)};
  BrushSettings settings = Boundary(PaintMode::Light, 0.2, 0.05);
  settings.enforceSides = false;
  settings.maxRefinements = 0;
  PaintReport report;
  const std::vector<float> after =
      ApplyBrush(scene.mesh, scene.brightness, scene.offsets, centerline, settings, &report);
  const SurfaceDistanceField field = ComputeSurfaceDistance(scene.mesh, centerline, 0.25);
  int wrong = 0;
  for (size_t v = 0; v < after.size(); ++v) {
    const bool lit = double(scene.brightness[v]) + after[v] >= kThreshold;
    if (field.distance[v] <= 0.2)
      wrong += lit ? 0 : 1;
    else if (field.distance[v] <= 0.25)
      wrong += lit != (scene.brightness[v] >= kThreshold) ? 1 : 0;
  }
  EXPECT_EQ(report.wrongSideVertices, wrong);
  EXPECT_EQ(report.firstSolveWrongSide, wrong);
  EXPECT_EQ(report.enforcedVertices, 0);
}

TEST(BoundaryBrush, ConstraintStrideKeepsEveryNthCrossingOfEachKind) {
  Scene scene;
  const std::vector<glm::dvec3> centerline = {SpherePoint(60, 40), SpherePoint(60, 110)};
  BrushSettings settings = Boundary(PaintMode::Light, 0.12, 0.1);
  PaintReport every, fourth;
  ApplyBrush(scene.mesh, scene.brightness, scene.offsets, centerline, settings, &every);
  settings.constraintStride = 4;
  const std::vector<float> after =
      ApplyBrush(scene.mesh, scene.brightness, scene.offsets, centerline, settings, &fourth);
  ASSERT_TRUE(fourth.ok) << fourth.error;
  // ceil(n_k / 4) per kind, three kinds: between n/4 and n/4 + 3.
  EXPECT_GT(every.constraints, 40);
  EXPECT_GE(fourth.constraints, every.constraints / 4);
  EXPECT_LE(fourth.constraints, every.constraints / 4 + 3);
  // The refinements and enforcing still give the sides Eq. 4.4 asks for.
  ExpectBoundaryStroke(scene, scene.offsets, after, centerline, settings, fourth);
}

TEST(BoundaryBrush, StrokeAcrossTheTerminatorAndStrokesAccumulate) {
  Scene scene;
  const std::vector<glm::dvec3> first = {SpherePoint(60, 40), SpherePoint(60, 110)};
  const BrushSettings settings = Boundary(PaintMode::Light, 0.12, 0.1);
  PaintReport report1, report2;
  const std::vector<float> o1 =
      ApplyBrush(scene.mesh, scene.brightness, scene.offsets, first, settings, &report1);
  ExpectBoundaryStroke(scene, scene.offsets, o1, first, settings, report1);
  const std::vector<glm::dvec3> second = {SpherePoint(120, 60), SpherePoint(130, 120)};
  const std::vector<float> o2 =
      ApplyBrush(scene.mesh, scene.brightness, o1, second, settings, &report2);
  ExpectBoundaryStroke(scene, o1, o2, second, settings, report2);
  // The first stroke's painted region is still lit (B_{k+1} = B_k u C_k).
  const SurfaceDistanceField field1 = ComputeSurfaceDistance(scene.mesh, first, 0.12);
  for (size_t v = 0; v < o2.size(); ++v)
    if (field1.distance[v] <= 0.12) {
      EXPECT_GE(double(scene.brightness[v]) + o2[v], kThreshold);
    }
}

TEST(BoundaryBrush, DarkModeRemovesALitArea) {
  Scene scene;
  const std::vector<glm::dvec3> centerline = {SpherePoint(70, -10), SpherePoint(100, 15)};
  for (const glm::dvec3& p : centerline) ASSERT_GT(p.x, kThreshold);
  const BrushSettings settings = Boundary(PaintMode::Dark, 0.15, 0.1);
  PaintReport report;
  const std::vector<float> after =
      ApplyBrush(scene.mesh, scene.brightness, scene.offsets, centerline, settings, &report);
  ASSERT_TRUE(report.ok);
  EXPECT_GT(report.verticesInC, 20);
  EXPECT_LE(report.firstSolveWrongSide, report.verticesInD / 10);
  ExpectBoundaryStroke(scene, scene.offsets, after, centerline, settings, report);
  int litBefore = 0, litAfter = 0;
  for (size_t v = 0; v < after.size(); ++v) {
    litBefore += scene.brightness[v] >= kThreshold;
    litAfter += double(scene.brightness[v]) + after[v] >= kThreshold;
  }
  EXPECT_LE(litAfter, litBefore - report.verticesInC);
}

TEST(BoundaryBrush, SpecularTargetPaintsAHighlight) {
  Scene scene;
  const glm::dvec3 light(1, 0, 0), eye(0, 0, 10);
  const std::vector<float> hn = SpecularTerm(scene.mesh, light, eye);
  // H.N is 1 where the normal bisects light and view.
  const glm::dvec3 h = glm::normalize(light + glm::normalize(eye - glm::dvec3(0.7071, 0, 0.7071)));
  const int facing = scene.mesh.NearestVertex(glm::dvec3(0.7071, 0, 0.7071));
  EXPECT_NEAR(hn[facing], glm::dot(h, scene.mesh.Normals()[facing]), 1e-6);
  BrushSettings settings = Boundary(PaintMode::Light, 0.1, 0.1);
  settings.threshold = 0.97;
  const std::vector<glm::dvec3> centerline = {SpherePoint(60, -60)};
  PaintReport report;
  const std::vector<float> after =
      ApplyBrush(scene.mesh, hn, scene.offsets, centerline, settings, &report);
  const SurfaceDistanceField field = ComputeSurfaceDistance(scene.mesh, centerline, 0.1);
  for (size_t v = 0; v < after.size(); ++v)
    if (field.distance[v] <= 0.1) {
      EXPECT_GT(double(hn[v]) + after[v], 0.97);
    }
  EXPECT_EQ(report.wrongSideVertices, 0);
}

TEST(BoundaryBrush, FlatPanelHasCoplanarConstraints) {
  const OffsetMesh panel = test::FlatPanel(40, 1.0);
  const std::vector<float> brightness = DiffuseTerm(panel, glm::dvec3(0.9, 0, 0.2));  // dim, flat
  const std::vector<float> offsets(panel.VertexCount(), 0.0f);
  BrushSettings settings = Boundary(PaintMode::Light, 0.1, 0.1);
  settings.threshold = 0.5;
  const std::vector<glm::dvec3> centerline = {{0.3, 0.3, 0}, {0.7, 0.5, 0}};
  PaintReport report;
  const std::vector<float> after =
      ApplyBrush(panel, brightness, offsets, centerline, settings, &report);
  EXPECT_EQ(report.polynomialRank, 3);
  EXPECT_NE(report.stabilization.find("coplanar"), std::string::npos);
  EXPECT_EQ(report.wrongSideVertices, 0);
  EXPECT_LE(report.firstSolveWrongSide, report.verticesInD / 10);
  for (size_t v = 0; v < after.size(); ++v) {
    ASSERT_TRUE(std::isfinite(after[v]));
    const glm::dvec3 p = panel.Positions()[v];
    const double t =
        glm::clamp(glm::dot(p - centerline[0], centerline[1] - centerline[0]) /
                       glm::dot(centerline[1] - centerline[0], centerline[1] - centerline[0]),
                   0.0, 1.0);
    const double d = glm::length(p - (centerline[0] + t * (centerline[1] - centerline[0])));
    if (d < 0.099) {
      EXPECT_GT(brightness[v] + after[v], 0.5) << v;
    }
    if (d > 0.201) {
      EXPECT_EQ(after[v], 0.0f) << v;
    }
  }
}

TEST(BoundaryBrush, StrokeOfOneVertex) {
  Scene scene;
  const int vertex = scene.mesh.NearestVertex(SpherePoint(90, 180));
  const std::vector<glm::dvec3> centerline = {scene.mesh.Positions()[vertex]};
  const double edge = scene.mesh.MeanEdgeLength();
  const BrushSettings settings = Boundary(PaintMode::Light, 0.3 * edge, 1.5 * edge);
  PaintReport report;
  const std::vector<float> after =
      ApplyBrush(scene.mesh, scene.brightness, scene.offsets, centerline, settings, &report);
  EXPECT_EQ(report.verticesInC, 1);
  EXPECT_GT(double(scene.brightness[vertex]) + after[vertex], kThreshold);
  ExpectBoundaryStroke(scene, scene.offsets, after, centerline, settings, report);
}

TEST(BoundaryBrush, StrokeCoveringTheWholeMesh) {
  Scene scene;
  const BrushSettings settings = Boundary(PaintMode::Light, 10.0, 1.0);
  PaintReport report;
  const std::vector<glm::dvec3> centerline = {SpherePoint(90, 180)};
  const std::vector<float> after =
      ApplyBrush(scene.mesh, scene.brightness, scene.offsets, centerline, settings, &report);
  EXPECT_EQ(report.verticesInC, static_cast<int>(scene.mesh.VertexCount()));
  EXPECT_EQ(report.constraints, 0);  // no boundary at all
  for (size_t v = 0; v < after.size(); ++v) {
    ASSERT_TRUE(std::isfinite(after[v]));
    EXPECT_GT(double(scene.brightness[v]) + after[v], kThreshold);
  }
}

TEST(BoundaryBrush, SameOffsetsAtAnyUnit) {
  Scene reference;
  const std::vector<glm::dvec3> centerline = {SpherePoint(75, 140), SpherePoint(95, 165)};
  const BrushSettings settings = Boundary(PaintMode::Light, 0.15, 0.12);
  PaintReport referenceReport;
  const std::vector<float> expected =
      ApplyBrush(reference.mesh, reference.brightness, reference.offsets, centerline, settings,
                 &referenceReport);
  for (double scale : {1e6, 1e-6}) {
    const OffsetMesh scaled = OffsetMesh::UvSphere(48, 96, scale);
    std::vector<glm::dvec3> scaledCenterline;
    for (const glm::dvec3& p : centerline) scaledCenterline.push_back(p * scale);
    BrushSettings scaledSettings = settings;
    scaledSettings.radius *= scale;
    scaledSettings.bandWidth *= scale;
    PaintReport report;
    const std::vector<float> offsets = ApplyBrush(scaled, reference.brightness, reference.offsets,
                                                  scaledCenterline, scaledSettings, &report);
    EXPECT_EQ(report.verticesInC, referenceReport.verticesInC) << scale;
    EXPECT_EQ(report.verticesInD, referenceReport.verticesInD) << scale;
    EXPECT_EQ(report.constraints, referenceReport.constraints) << scale;
    for (size_t v = 0; v < offsets.size(); ++v) EXPECT_NEAR(offsets[v], expected[v], 1e-5) << v;
  }
}

TEST(BoundaryBrush, InvalidInputLeavesOffsetsAlone) {
  Scene scene;
  PaintReport report;
  const std::vector<float> shortOffsets(10, 0.25f);
  std::vector<float> result =
      ApplyBrush(scene.mesh, scene.brightness, shortOffsets, {SpherePoint(90, 0)},
                 Boundary(PaintMode::Light, 0.1, 0.1), &report);
  EXPECT_FALSE(report.ok);
  EXPECT_NE(report.error.find("one offset per vertex"), std::string::npos) << report.error;
  EXPECT_EQ(result, shortOffsets);
  result = ApplyBrush(scene.mesh, scene.brightness, scene.offsets, {},
                      Boundary(PaintMode::Light, 0.1, 0.1), &report);
  EXPECT_FALSE(report.ok);
  EXPECT_NE(report.error.find("centerline"), std::string::npos);
  result = ApplyBrush(scene.mesh, scene.brightness, scene.offsets, {SpherePoint(90, 0)},
                      Boundary(PaintMode::Light, -1.0, 0.1), &report);
  EXPECT_FALSE(report.ok);
  EXPECT_NE(report.error.find("radius"), std::string::npos);
}

TEST(IntensityBrush, AddsWithSmoothFalloffInsideTheRadiusOnly) {
  Scene scene;
  const int vertex = scene.mesh.NearestVertex(SpherePoint(90, 90));
  const std::vector<glm::dvec3> centerline = {scene.mesh.Positions()[vertex]};
  BrushSettings settings;
  settings.brush = BrushKind::Intensity;
  settings.mode = PaintMode::Light;
  settings.radius = 0.3;
  settings.magnitude = 0.4;
  std::vector<float> before(scene.mesh.VertexCount(), 0.1f);
  PaintReport report;
  const std::vector<float> lighter =
      ApplyBrush(scene.mesh, scene.brightness, before, centerline, settings, &report);
  EXPECT_NEAR(lighter[vertex], 0.5f, 1e-6);  // the full magnitude on the centerline
  const SurfaceDistanceField field = ComputeSurfaceDistance(scene.mesh, centerline, 0.3);
  int inside = 0;
  for (size_t v = 0; v < before.size(); ++v) {
    const double d = field.distance[v];
    if (d < 0.3) {
      ++inside;
      const double s = d / 0.3;
      EXPECT_NEAR(lighter[v] - before[v], 0.4 * (1.0 - s * s * (3.0 - 2.0 * s)), 1e-6);
    } else {
      EXPECT_EQ(lighter[v], before[v]);
    }
  }
  EXPECT_EQ(report.verticesInC, inside);
  settings.mode = PaintMode::Dark;
  const std::vector<float> darker =
      ApplyBrush(scene.mesh, scene.brightness, before, centerline, settings, &report);
  EXPECT_NEAR(darker[vertex], -0.3f, 1e-6);
  for (size_t v = 0; v < before.size(); ++v) EXPECT_LE(darker[v], before[v]);
}

TEST(SmoothingBrush, SmoothsTheOffsetsInsideTheRadiusOnly) {
  Scene scene;
  const int vertex = scene.mesh.NearestVertex(SpherePoint(90, 90));
  const std::vector<glm::dvec3> centerline = {scene.mesh.Positions()[vertex]};
  BrushSettings settings;
  settings.brush = BrushKind::Smooth;
  settings.radius = 0.25;
  settings.magnitude = 1.0;
  // A spike in the offsets is flattened.
  std::vector<float> spiky(scene.mesh.VertexCount(), 0.0f);
  spiky[vertex] = 0.5f;
  const int far = scene.mesh.NearestVertex(SpherePoint(90, 270));
  spiky[far] = 0.5f;
  PaintReport report;
  const std::vector<float> smoothed =
      ApplyBrush(scene.mesh, scene.brightness, spiky, centerline, settings, &report);
  EXPECT_LT(smoothed[vertex], 0.05f);
  EXPECT_EQ(smoothed[far], 0.5f);  // outside the radius
  const SurfaceDistanceField field = ComputeSurfaceDistance(scene.mesh, centerline, 0.25);
  for (size_t v = 0; v < spiky.size(); ++v)
    if (!(field.distance[v] < 0.25)) {
      EXPECT_EQ(smoothed[v], spiky[v]);
    }
  EXPECT_GT(report.verticesInC, 5);
  // It filters o and keeps L.N (§4.5.4): where nothing is painted a stroke changes nothing,
  // and a uniform offset is already smooth.
  for (const float uniform : {0.0f, -0.2f}) {
    const std::vector<float> flat(scene.mesh.VertexCount(), uniform);
    const std::vector<float> kept =
        ApplyBrush(scene.mesh, scene.brightness, flat, centerline, settings, &report);
    for (size_t v = 0; v < kept.size(); ++v) EXPECT_NEAR(kept[v], uniform, 1e-6);
  }
}

// The thesis' Fig. 4.7 situation, measured for docs/paint.md ("Smoothing brush"): a dark
// boundary stroke on the lit side of a sphere, then smoothing strokes along it, with the
// offsets filtered (§4.5.4, ApplyBrush) and, for comparison, L.N + o filtered and L.N taken off
// again (the form this brush had before). Prints the table docs/paint.md quotes.
struct SmoothingMeasure {
  double roughness = 0;  // RMS umbrella Laplacian of L.N + o over the smoothed vertices
  int sideChanges = 0;   // vertices whose lit/dark side (threshold 0.3) changed
  double maxChange = 0;  // max |change of L.N + o|
};

// The other form: L.N + o averaged with the brush's weights and falloff, L.N taken off again.
std::vector<float> SmoothEffectiveTerm(const OffsetMesh& mesh, const std::vector<float>& lightDotN,
                                       const std::vector<float>& offsets,
                                       const SurfaceDistanceField& field, double radius) {
  std::vector<float> out = offsets;
  const std::vector<glm::dvec3>& p = mesh.Positions();
  for (int v : field.reached) {
    const double d = field.distance[v];
    if (!(d < radius)) continue;
    double sum = 0, wsum = 0;
    for (const int* n = mesh.NeighborBegin(v); n != mesh.NeighborEnd(v); ++n) {
      const double w = 1.0 / glm::length(p[*n] - p[v]);
      sum += w * (double(lightDotN[*n]) + offsets[*n]);
      wsum += w;
    }
    const double t = d / radius, alpha = 1.0 - t * t * (3.0 - 2.0 * t);  // the brush's falloff
    const double term = double(lightDotN[v]) + offsets[v];
    out[v] = float((1.0 - alpha) * term + alpha * sum / wsum - lightDotN[v]);
  }
  return out;
}

SmoothingMeasure Measure(const Scene& scene, const SurfaceDistanceField& field, double radius,
                         const std::vector<float>& before, const std::vector<float>& after) {
  SmoothingMeasure m;
  const std::vector<glm::dvec3>& p = scene.mesh.Positions();
  int count = 0;
  for (int v : field.reached) {
    if (!(field.distance[v] < radius)) continue;
    double sum = 0, wsum = 0;
    for (const int* n = scene.mesh.NeighborBegin(v); n != scene.mesh.NeighborEnd(v); ++n) {
      const double w = 1.0 / glm::length(p[*n] - p[v]);
      sum += w * (double(scene.brightness[*n]) + after[*n]);
      wsum += w;
    }
    const double term = double(scene.brightness[v]) + after[v];
    m.roughness += (term - sum / wsum) * (term - sum / wsum);
    ++count;
    m.sideChanges += (term >= kThreshold) != (scene.brightness[v] + before[v] >= kThreshold);
    m.maxChange = std::max(m.maxChange, std::abs(double(after[v]) - before[v]));
  }
  m.roughness = std::sqrt(m.roughness / std::max(1, count));
  return m;
}

// The thesis' Fig. 4.7 situation, measured for docs/paint.md ("Smoothing brush"): a dark
// boundary stroke on the lit side of a sphere, then smoothing strokes along it, with the
// offsets filtered (§4.5.4, ApplyBrush) and, for comparison, L.N + o filtered (the form this
// brush had before). Then the same strokes where nothing is painted, across the light's own
// boundary. Prints the tables docs/paint.md quotes.
TEST(SmoothingBrush, Fig47FilteringTheOffsetsSmoothsAsMuchAndKeepsLDotN) {
  Scene scene;
  const std::vector<glm::dvec3> centerline = {SpherePoint(70, 10), SpherePoint(90, 20),
                                              SpherePoint(110, 30)};
  PaintReport report;
  const std::vector<float> painted =
      ApplyBrush(scene.mesh, scene.brightness, scene.offsets, centerline,
                 Boundary(PaintMode::Dark, 0.15, 0.15), &report);
  ASSERT_TRUE(report.ok) << report.error;
  BrushSettings smooth;
  smooth.brush = BrushKind::Smooth;
  smooth.radius = 0.45;  // over C, the band and unpainted surface beyond it
  smooth.magnitude = 1.0;
  const SurfaceDistanceField field = ComputeSurfaceDistance(scene.mesh, centerline, smooth.radius);
  const double before = Measure(scene, field, smooth.radius, painted, painted).roughness;
  std::printf("Fig. 4.7: RMS Laplacian of L.N + o in the stroke, side changes (threshold %.1f)\n",
              kThreshold);
  std::printf("strokes  offsets filtered   L.N + o filtered\n");
  std::printf("0        %.5f            %.5f\n", before, before);
  std::vector<float> offsets = painted, termForm = painted;
  SmoothingMeasure a, b;
  for (int stroke = 1; stroke <= 5; ++stroke) {
    offsets = ApplyBrush(scene.mesh, scene.brightness, offsets, centerline, smooth, &report);
    termForm = SmoothEffectiveTerm(scene.mesh, scene.brightness, termForm, field, smooth.radius);
    a = Measure(scene, field, smooth.radius, painted, offsets);
    b = Measure(scene, field, smooth.radius, painted, termForm);
    std::printf("%d        %.5f, %2d        %.5f, %2d\n", stroke, a.roughness, a.sideChanges,
                b.roughness, b.sideChanges);
  }
  // Both forms smooth the painted distribution alike (L.N is smooth: they differ by its
  // Laplacian only).
  EXPECT_LT(a.roughness, 0.7 * before);
  EXPECT_LE(a.roughness, 1.02 * b.roughness);

  // Nothing painted, a stroke across the terminator (L.N = 0.3 at azimuth 72.5°).
  const std::vector<glm::dvec3> across = {SpherePoint(80, 60), SpherePoint(90, 72.5),
                                          SpherePoint(100, 85)};
  const SurfaceDistanceField acrossField =
      ComputeSurfaceDistance(scene.mesh, across, smooth.radius);
  std::vector<float> zeroA = scene.offsets, zeroB = scene.offsets;
  for (int stroke = 1; stroke <= 5; ++stroke) {
    zeroA = ApplyBrush(scene.mesh, scene.brightness, zeroA, across, smooth, &report);
    zeroB = SmoothEffectiveTerm(scene.mesh, scene.brightness, zeroB, acrossField, smooth.radius);
  }
  a = Measure(scene, acrossField, smooth.radius, scene.offsets, zeroA);
  b = Measure(scene, acrossField, smooth.radius, scene.offsets, zeroB);
  std::printf("unpainted, 5 strokes: max |change of L.N + o| %.2e vs %.2e, side changes %d vs %d\n",
              a.maxChange, b.maxChange, a.sideChanges, b.sideChanges);
  EXPECT_EQ(a.maxChange, 0.0);   // L.N is kept where nothing was painted
  EXPECT_GT(b.maxChange, 1e-3);  // the term form paints there
}

}  // namespace
}  // namespace hds
