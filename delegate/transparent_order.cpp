#include "delegate/transparent_order.h"

#include <algorithm>
#include <map>

#include "delegate/mesh_prim.h"

namespace hds {

double EyeDistance(const MeshPrim& mesh, const glm::dvec3& eye) {
  const glm::dvec4 centre(glm::dvec3(mesh.boundsMin() + mesh.boundsMax()) * 0.5, 1.0);
  glm::dvec3 sum(0.0);
  int n = 0;
  for (const glm::dmat4& world : mesh.DrawnTransforms()) {
    sum += glm::dvec3(world * centre);
    ++n;
  }
  return n == 0 ? 0.0 : glm::length(sum / double(n) - eye);
}

void SortBackToFront(std::vector<TransparentDraw>* draws, const glm::dvec3& eye) {
  std::map<const MeshPrim*, double> distance;
  for (const TransparentDraw& d : *draws)
    if (!distance.count(d.mesh)) distance[d.mesh] = EyeDistance(*d.mesh, eye);
  std::stable_sort(draws->begin(), draws->end(),
                   [&](const TransparentDraw& a, const TransparentDraw& b) {
                     return distance.at(a.mesh) > distance.at(b.mesh);
                   });
}

}  // namespace hds
