#include "shading/offset_mesh.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace hds {

OffsetMesh OffsetMesh::FromPolygons(std::vector<glm::dvec3> positions,
                                    std::vector<glm::dvec3> normals,
                                    const std::vector<int>& faceVertexCounts,
                                    const std::vector<int>& faceVertexIndices, Diagnostics& diags,
                                    const std::string& prim) {
  OffsetMesh mesh;
  mesh.positions_ = std::move(positions);
  const int vertexCount = static_cast<int>(mesh.positions_.size());
  size_t cursor = 0;
  for (size_t f = 0; f < faceVertexCounts.size(); ++f) {
    const int count = faceVertexCounts[f];
    if (count < 0 || cursor + static_cast<size_t>(count) > faceVertexIndices.size()) {
      diags.Error({"", 0, 0, prim}, "face " + std::to_string(f) +
                                        ": faceVertexCounts runs past faceVertexIndices (" +
                                        std::to_string(faceVertexIndices.size()) + " indices)");
      break;
    }
    bool valid = count >= 3;
    for (int i = 0; i < count && valid; ++i) {
      const int index = faceVertexIndices[cursor + i];
      valid = index >= 0 && index < vertexCount;
    }
    if (valid) {
      mesh.faceVertexCounts_.push_back(count);
      mesh.faceVertexIndices_.insert(mesh.faceVertexIndices_.end(),
                                     faceVertexIndices.begin() + cursor,
                                     faceVertexIndices.begin() + cursor + count);
    } else {
      diags.Error({"", 0, 0, prim}, "face " + std::to_string(f) +
                                        ": expected at least 3 vertex indices in [0, " +
                                        std::to_string(vertexCount) + "), skipped");
    }
    cursor += count;
  }
  mesh.BuildTopology();
  if (normals.size() == mesh.positions_.size()) {
    mesh.normals_ = std::move(normals);
    for (glm::dvec3& n : mesh.normals_) {
      const double length = glm::length(n);
      n = length > 0.0 && std::isfinite(length) ? n / length : glm::dvec3(0.0);
    }
  } else {
    if (!normals.empty()) {
      diags.Warning({"", 0, 0, prim}, "expected one normal per vertex (" +
                                          std::to_string(vertexCount) + "), got " +
                                          std::to_string(normals.size()) + "; computing normals");
    }
    mesh.ComputeNormals();
  }
  mesh.BuildGrid();
  return mesh;
}

OffsetMesh OffsetMesh::UvSphere(int rings, int segments, double radius) {
  rings = std::max(rings, 2);
  segments = std::max(segments, 3);
  std::vector<glm::dvec3> positions;
  std::vector<glm::dvec3> normals;
  const double pi = 3.14159265358979323846;
  positions.push_back({0.0, radius, 0.0});
  normals.push_back({0.0, 1.0, 0.0});
  for (int r = 1; r < rings; ++r) {
    const double theta = pi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * pi * s / segments;
      const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                         -std::sin(theta) * std::sin(phi));
      normals.push_back(n);
      positions.push_back(n * radius);
    }
  }
  positions.push_back({0.0, -radius, 0.0});
  normals.push_back({0.0, -1.0, 0.0});
  const int south = static_cast<int>(positions.size()) - 1;
  auto ringVertex = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  std::vector<int> counts, indices;
  for (int s = 0; s < segments; ++s) {  // counter-clockwise seen from outside
    counts.push_back(3);
    indices.insert(indices.end(), {0, ringVertex(1, s), ringVertex(1, s + 1)});
  }
  for (int r = 1; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      counts.push_back(4);
      indices.insert(indices.end(), {ringVertex(r, s), ringVertex(r + 1, s),
                                     ringVertex(r + 1, s + 1), ringVertex(r, s + 1)});
    }
  }
  for (int s = 0; s < segments; ++s) {
    counts.push_back(3);
    indices.insert(indices.end(), {south, ringVertex(rings - 1, s + 1), ringVertex(rings - 1, s)});
  }
  Diagnostics ignored;
  return FromPolygons(std::move(positions), std::move(normals), counts, indices, ignored);
}

void OffsetMesh::BuildTopology() {
  const int vertexCount = static_cast<int>(positions_.size());
  std::vector<Edge> all;
  all.reserve(faceVertexIndices_.size());
  size_t cursor = 0;
  for (int count : faceVertexCounts_) {
    for (int i = 0; i < count; ++i) {
      const int a = faceVertexIndices_[cursor + i];
      const int b = faceVertexIndices_[cursor + (i + 1) % count];
      if (a != b) all.push_back({std::min(a, b), std::max(a, b)});
    }
    cursor += count;
  }
  std::sort(all.begin(), all.end(),
            [](const Edge& x, const Edge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  all.erase(std::unique(all.begin(), all.end(),
                        [](const Edge& x, const Edge& y) { return x.a == y.a && x.b == y.b; }),
            all.end());
  edges_ = std::move(all);

  neighborStart_.assign(vertexCount + 1, 0);
  for (const Edge& e : edges_) {
    ++neighborStart_[e.a + 1];
    ++neighborStart_[e.b + 1];
  }
  for (int v = 0; v < vertexCount; ++v) neighborStart_[v + 1] += neighborStart_[v];
  neighbors_.assign(neighborStart_[vertexCount], 0);
  std::vector<int> fill(neighborStart_.begin(), neighborStart_.end() - 1);
  double lengthSum = 0.0;
  for (const Edge& e : edges_) {
    neighbors_[fill[e.a]++] = e.b;
    neighbors_[fill[e.b]++] = e.a;
    lengthSum += glm::length(positions_[e.a] - positions_[e.b]);
  }
  meanEdgeLength_ = edges_.empty() ? 0.0 : lengthSum / static_cast<double>(edges_.size());
}

void OffsetMesh::ComputeNormals() {
  normals_.assign(positions_.size(), glm::dvec3(0.0));
  size_t cursor = 0;
  for (int count : faceVertexCounts_) {
    // Newell's normal: area-weighted and well defined for non-planar polygons.
    glm::dvec3 faceNormal(0.0);
    for (int i = 0; i < count; ++i) {
      const glm::dvec3& p = positions_[faceVertexIndices_[cursor + i]];
      const glm::dvec3& q = positions_[faceVertexIndices_[cursor + (i + 1) % count]];
      faceNormal += glm::cross(p, q);
    }
    for (int i = 0; i < count; ++i) normals_[faceVertexIndices_[cursor + i]] += faceNormal;
    cursor += count;
  }
  for (glm::dvec3& n : normals_) {
    const double length = glm::length(n);
    n = length > 0.0 && std::isfinite(length) ? n / length : glm::dvec3(0.0);
  }
}

void OffsetMesh::BuildGrid() {
  cellStart_.clear();
  cellVertices_.clear();
  if (positions_.empty()) return;
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  for (const glm::dvec3& p : positions_) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::dvec3 extent = hi - lo;
  const double largest = std::max({extent.x, extent.y, extent.z});
  // About two vertices per occupied cell on a surface, at most ~4 cells per vertex in total.
  double cell = meanEdgeLength_ > 0.0 ? 2.0 * meanEdgeLength_ : largest;
  if (!(cell > 0.0) || !std::isfinite(cell)) cell = 1.0;
  const double maxCells = 4.0 * static_cast<double>(positions_.size()) + 8.0;
  while ((std::floor(extent.x / cell) + 1) * (std::floor(extent.y / cell) + 1) *
             (std::floor(extent.z / cell) + 1) >
         maxCells)
    cell *= 1.5;
  gridOrigin_ = lo;
  gridCell_ = cell;
  for (int axis = 0; axis < 3; ++axis)
    gridDim_[axis] = static_cast<int>(std::floor(extent[axis] / cell)) + 1;
  const size_t cellCount = static_cast<size_t>(gridDim_[0]) * gridDim_[1] * gridDim_[2];
  std::vector<int> cellOf(positions_.size());
  cellStart_.assign(cellCount + 1, 0);
  for (size_t v = 0; v < positions_.size(); ++v) {
    int c[3];
    for (int axis = 0; axis < 3; ++axis)
      c[axis] = std::clamp(static_cast<int>((positions_[v][axis] - lo[axis]) / cell), 0,
                           gridDim_[axis] - 1);
    cellOf[v] = (c[2] * gridDim_[1] + c[1]) * gridDim_[0] + c[0];
    ++cellStart_[cellOf[v] + 1];
  }
  for (size_t c = 0; c < cellCount; ++c) cellStart_[c + 1] += cellStart_[c];
  cellVertices_.assign(positions_.size(), 0);
  std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (size_t v = 0; v < positions_.size(); ++v) cellVertices_[fill[cellOf[v]]++] = int(v);
}

int OffsetMesh::NearestVertex(const glm::dvec3& p) const {
  if (positions_.empty()) return -1;
  int center[3];
  for (int axis = 0; axis < 3; ++axis) {
    const double cell = std::floor((p[axis] - gridOrigin_[axis]) / gridCell_);
    center[axis] = static_cast<int>(std::clamp(cell, 0.0, double(gridDim_[axis] - 1)));
  }
  // Distance from p to the grid box: shells only bound distances for points inside it.
  glm::dvec3 boxHi = gridOrigin_ + glm::dvec3(gridDim_[0], gridDim_[1], gridDim_[2]) * gridCell_;
  const double outside =
      glm::length(glm::max(glm::dvec3(0.0), glm::max(gridOrigin_ - p, p - boxHi)));
  const int maxShell = std::max({gridDim_[0], gridDim_[1], gridDim_[2]});
  int best = -1;
  double bestDistance2 = std::numeric_limits<double>::max();
  for (int shell = 0; shell <= maxShell; ++shell) {
    for (int z = center[2] - shell; z <= center[2] + shell; ++z) {
      if (z < 0 || z >= gridDim_[2]) continue;
      for (int y = center[1] - shell; y <= center[1] + shell; ++y) {
        if (y < 0 || y >= gridDim_[1]) continue;
        for (int x = center[0] - shell; x <= center[0] + shell; ++x) {
          if (x < 0 || x >= gridDim_[0]) continue;
          const bool onShell = std::abs(x - center[0]) == shell ||
                               std::abs(y - center[1]) == shell || std::abs(z - center[2]) == shell;
          if (!onShell) continue;
          const int c = (z * gridDim_[1] + y) * gridDim_[0] + x;
          for (int i = cellStart_[c]; i < cellStart_[c + 1]; ++i) {
            const glm::dvec3 d = positions_[cellVertices_[i]] - p;
            const double distance2 = glm::dot(d, d);
            if (distance2 < bestDistance2) {
              bestDistance2 = distance2;
              best = cellVertices_[i];
            }
          }
        }
      }
    }
    // Every vertex within shell * cell of p (p inside the grid) has been visited.
    const double covered = shell * gridCell_ - outside;
    if (best >= 0 && covered > 0.0 && bestDistance2 <= covered * covered) break;
  }
  return best;
}

}  // namespace hds
