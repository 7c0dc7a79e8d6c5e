#pragma once
// Meshes and lighting shared by the paint tests.

#include <shading/brushes.h>
#include <shading/offset_mesh.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

namespace hds::test {

// A flat n x n grid of quads in z = 0 spanning [0, size]^2, normals +Z, offset by `origin`.
inline OffsetMesh FlatPanel(int n, double size, glm::dvec3 origin = glm::dvec3(0.0)) {
  std::vector<glm::dvec3> positions, normals;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      positions.push_back(origin + glm::dvec3(size * i / n, size * j / n, 0.0));
      normals.push_back({0.0, 0.0, 1.0});
    }
  std::vector<int> counts, indices;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      counts.push_back(4);
      indices.insert(indices.end(), {a, a + 1, a + n + 2, a + n + 1});
    }
  Diagnostics diags;
  return OffsetMesh::FromPolygons(positions, normals, counts, indices, diags);
}

// A point on the unit sphere from spherical angles in degrees (y up, as OffsetMesh::UvSphere).
inline glm::dvec3 SpherePoint(double polarDegrees, double azimuthDegrees, double radius = 1.0) {
  const double theta = polarDegrees * M_PI / 180.0, phi = azimuthDegrees * M_PI / 180.0;
  return radius * glm::dvec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                             -std::sin(theta) * std::sin(phi));
}

inline std::vector<bool> Lit(const std::vector<float>& brightness,
                             const std::vector<float>& offsets, double threshold) {
  std::vector<bool> lit(brightness.size());
  for (size_t v = 0; v < lit.size(); ++v)
    lit[v] = double(brightness[v]) + double(offsets[v]) >= threshold;
  return lit;
}

}  // namespace hds::test
