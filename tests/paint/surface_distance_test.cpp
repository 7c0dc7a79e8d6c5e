#include <gtest/gtest.h>
#include <shading/surface_distance.h>

#include <cmath>

#include "paint_test_util.h"

namespace hds {
namespace {

TEST(SurfaceDistance, DistanceFromALineOnAPanel) {
  const OffsetMesh panel = test::FlatPanel(50, 1.0);
  const std::vector<glm::dvec3> centerline = {{0.2, 0.5, 0}, {0.8, 0.5, 0}};
  const SurfaceDistanceField field = ComputeSurfaceDistance(panel, centerline, 0.2);
  int reached = 0;
  for (size_t v = 0; v < panel.VertexCount(); ++v) {
    const glm::dvec3 p = panel.Positions()[v];
    const double dx = std::max({0.2 - p.x, 0.0, p.x - 0.8});
    const double expected = std::sqrt(dx * dx + (p.y - 0.5) * (p.y - 0.5));
    if (expected <= 0.2) {
      ++reached;
      EXPECT_NEAR(field.distance[v], expected, 1e-9) << v;
    } else if (expected > 0.25) {
      EXPECT_FALSE(std::isfinite(field.distance[v])) << v;  // the search stopped
    }
  }
  EXPECT_GT(reached, 200);
}

TEST(SurfaceDistance, DoesNotJumpAcrossAGap) {
  // Two panels 0.01 apart in z, not connected: painting one never reaches the other.
  const OffsetMesh lower = test::FlatPanel(20, 1.0);
  const OffsetMesh upper = test::FlatPanel(20, 1.0, {0, 0, 0.01});
  std::vector<glm::dvec3> positions = lower.Positions();
  positions.insert(positions.end(), upper.Positions().begin(), upper.Positions().end());
  std::vector<int> counts = lower.FaceVertexCounts();
  counts.insert(counts.end(), upper.FaceVertexCounts().begin(), upper.FaceVertexCounts().end());
  std::vector<int> indices = lower.FaceVertexIndices();
  const int shift = static_cast<int>(lower.VertexCount());
  for (int index : upper.FaceVertexIndices()) indices.push_back(index + shift);
  Diagnostics diags;
  const OffsetMesh both = OffsetMesh::FromPolygons(positions, {}, counts, indices, diags);
  ASSERT_FALSE(diags.HasErrors());
  const SurfaceDistanceField field = ComputeSurfaceDistance(both, {{0.5, 0.5, 0.0}}, 0.3);
  for (size_t v = 0; v < both.VertexCount(); ++v)
    if (int(v) >= shift) {
      EXPECT_FALSE(std::isfinite(field.distance[v])) << v;
    }
  EXPECT_GT(field.reached.size(), 50u);
}

TEST(SurfaceDistance, MeshDiagnostics) {
  Diagnostics diags;
  const OffsetMesh mesh = OffsetMesh::FromPolygons({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {}, {3, 3},
                                                   {0, 1, 2, 0, 1, 7}, diags, "/World/Bad");
  ASSERT_EQ(diags.Errors().size(), 1u);
  EXPECT_NE(diags.Errors()[0].Format().find("/World/Bad: face 1"), std::string::npos)
      << diags.Errors()[0].Format();
  EXPECT_EQ(mesh.Edges().size(), 3u);
  EXPECT_NEAR(mesh.Normals()[0].z, 1.0, 1e-12);  // computed, counter-clockwise
  EXPECT_EQ(mesh.NearestVertex({0.9, 0.1, 0.3}), 1);
}

TEST(SurfaceDistance, UvSphereIsClosedAndNearestVertexIsExact) {
  const OffsetMesh sphere = OffsetMesh::UvSphere(16, 32, 2.0);
  EXPECT_EQ(sphere.VertexCount(), 2u + 15u * 32u);
  // Closed surface: V - E + F = 2.
  const int faces = static_cast<int>(sphere.FaceVertexCounts().size());
  EXPECT_EQ(int(sphere.VertexCount()) - int(sphere.Edges().size()) + faces, 2);
  for (const glm::dvec3 probe :
       {glm::dvec3(0.3, 1.9, 0.2), glm::dvec3(-2.0, 0.1, 0.0), glm::dvec3(5.0, -5.0, 1.0)}) {
    int brute = 0;
    for (size_t v = 1; v < sphere.VertexCount(); ++v)
      if (glm::length(sphere.Positions()[v] - probe) <
          glm::length(sphere.Positions()[brute] - probe))
        brute = int(v);
    EXPECT_EQ(sphere.NearestVertex(probe), brute);
  }
}

}  // namespace
}  // namespace hds
