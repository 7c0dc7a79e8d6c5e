#pragma once
// Distance over the surface from a brush stroke's centerline (thesis 4.6, "Paint-brush
// Metaphor"): seeds at the vertices nearest to the centerline, then a Dijkstra-ordered search
// over mesh edges. Each vertex carries the centerline segment it was reached from and its
// distance is the Euclidean distance to that segment, as the thesis's search from seed points
// does: exact for radii small against the surface curvature, and a region only grows through
// mesh edges, so it never leaks across a gap to a part of the mesh that is merely close in space.

#include <shading/offset_mesh.h>

#include <glm/vec3.hpp>
#include <limits>
#include <vector>

namespace hds {

struct SurfaceDistanceField {
  static constexpr double kUnreached = std::numeric_limits<double>::infinity();
  // Per vertex: the distance to the centerline, kUnreached beyond the search. Vertices up to
  // `limit` are complete; their neighbours just beyond it carry a distance too, so every edge
  // that crosses the limit has both ends (needed to place boundary points on edges).
  std::vector<double> distance;
  std::vector<int> reached;  // vertices with a finite distance, in increasing index order
  double limit = 0.0;
};

// The centerline is a polyline of object-space points on (or near) the surface; one point is a
// dab. An empty centerline or an empty mesh gives a field that reaches nothing.
SurfaceDistanceField ComputeSurfaceDistance(const OffsetMesh& mesh,
                                            const std::vector<glm::dvec3>& centerline,
                                            double limit);

}  // namespace hds
