#include "shading/surface_distance.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <queue>

namespace hds {
namespace {

double DistanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  const double t = length2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

struct QueueEntry {
  double distance;
  int vertex;
  int segment;
  bool operator>(const QueueEntry& other) const { return distance > other.distance; }
};

}  // namespace

SurfaceDistanceField ComputeSurfaceDistance(const OffsetMesh& mesh,
                                            const std::vector<glm::dvec3>& centerline,
                                            double limit) {
  SurfaceDistanceField field;
  field.limit = limit;
  const size_t vertexCount = mesh.VertexCount();
  field.distance.assign(vertexCount, SurfaceDistanceField::kUnreached);
  if (vertexCount == 0 || centerline.empty() || !(limit >= 0.0)) return field;

  // Segment j runs from centerline[j] to centerline[j+1]; a single point is one empty segment.
  const int segmentCount = std::max<int>(1, static_cast<int>(centerline.size()) - 1);
  auto segmentStart = [&](int j) { return centerline[j]; };
  auto segmentEnd = [&](int j) {
    return centerline[std::min<size_t>(j + 1, centerline.size() - 1)];
  };

  std::vector<int> source(vertexCount, -1);
  std::vector<char> settled(vertexCount, 0);
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<QueueEntry>> queue;
  auto offer = [&](int v, int j) {
    const double d = DistanceToSegment(mesh.Positions()[v], segmentStart(j), segmentEnd(j));
    if (d < field.distance[v]) {
      field.distance[v] = d;
      source[v] = j;
      if (d <= limit) queue.push({d, v, j});
    }
  };

  // Seeds: the nearest vertex (and its ring) of samples spaced at most half an edge apart.
  const double spacing = mesh.MeanEdgeLength() > 0.0 ? 0.5 * mesh.MeanEdgeLength() : 1.0;
  for (int j = 0; j < segmentCount; ++j) {
    const glm::dvec3 a = segmentStart(j), b = segmentEnd(j);
    const double length = glm::length(b - a);
    const int samples = std::isfinite(length / spacing)
                            ? 1 + static_cast<int>(std::min(std::ceil(length / spacing), 1e6))
                            : 1;
    for (int s = 0; s < samples; ++s) {
      const double t = samples > 1 ? double(s) / (samples - 1) : 0.0;
      const int nearest = mesh.NearestVertex(a + t * (b - a));
      if (nearest < 0) continue;
      offer(nearest, j);
      for (const int* n = mesh.NeighborBegin(nearest); n != mesh.NeighborEnd(nearest); ++n)
        offer(*n, j);
    }
  }

  while (!queue.empty()) {
    const QueueEntry entry = queue.top();
    queue.pop();
    if (settled[entry.vertex] || entry.distance > field.distance[entry.vertex]) continue;
    settled[entry.vertex] = 1;
    for (const int* n = mesh.NeighborBegin(entry.vertex); n != mesh.NeighborEnd(entry.vertex);
         ++n) {
      if (!settled[*n]) offer(*n, source[entry.vertex]);
    }
  }
  for (size_t v = 0; v < vertexCount; ++v)
    if (std::isfinite(field.distance[v])) field.reached.push_back(static_cast<int>(v));
  return field;
}

}  // namespace hds
