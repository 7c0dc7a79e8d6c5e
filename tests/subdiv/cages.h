#pragma once
// Small cage meshes for the refiner tests, generated so expected values follow from geometry.

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "delegate/mesh_refiner.h"

namespace hds::testing {

struct Cage {
  MeshTopology topology;
  std::vector<float> points;  // xyz per vertex
};

// The cube [-0.5, 0.5]^3, faces counter-clockwise seen from outside.
inline Cage UnitCube(SubdivisionScheme scheme = SubdivisionScheme::CatmullClark) {
  Cage c;
  c.topology.scheme = scheme;
  for (int i = 0; i < 8; ++i) {
    c.points.push_back((i & 1) ? 0.5f : -0.5f);
    c.points.push_back((i & 2) ? 0.5f : -0.5f);
    c.points.push_back((i & 4) ? 0.5f : -0.5f);
  }
  c.topology.faceVertexCounts.assign(6, 4);
  c.topology.faceVertexIndices = {0, 2, 3, 1,   // -z
                                  4, 5, 7, 6,   // +z
                                  0, 1, 5, 4,   // -y
                                  2, 6, 7, 3,   // +y
                                  0, 4, 6, 2,   // -x
                                  1, 3, 7, 5};  // +x
  return c;
}

// The same cube authored clockwise, as a leftHanded mesh.
inline Cage LeftHandedCube() {
  Cage c = UnitCube();
  c.topology.leftHanded = true;
  for (size_t f = 0; f < 6; ++f)
    std::reverse(c.topology.faceVertexIndices.begin() + 4 * f,
                 c.topology.faceVertexIndices.begin() + 4 * f + 4);
  return c;
}

// An n x n quad grid over [0, n]^2 in the z = 0 plane, facing +z.
inline Cage Grid(int n) {
  Cage c;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) c.points.insert(c.points.end(), {float(i), float(j), 0.0f});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      int v = j * (n + 1) + i;
      c.topology.faceVertexCounts.push_back(4);
      c.topology.faceVertexIndices.insert(c.topology.faceVertexIndices.end(),
                                          {v, v + 1, v + n + 2, v + n + 1});
    }
  return c;
}

inline glm::vec3 Point(const std::vector<float>& p, size_t i) {
  return {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
}

inline RefinerInput Input(const Cage& c, int level) {
  RefinerInput in;
  in.topology = c.topology;
  in.level = level;
  return in;
}

}  // namespace hds::testing
