// glTF morph targets: displacements blended by the node's (possibly animated) weights.

#include "schemas/gltf_internal.h"

namespace hds::gltf {

void ApplyMorphTargets(const std::vector<std::vector<glm::vec3>>& deltas,
                       const std::vector<double>& weights, std::vector<glm::vec3>* values) {
  for (size_t t = 0; t < deltas.size() && t < weights.size(); ++t) {
    const float w = float(weights[t]);
    if (w == 0.0f || deltas[t].empty()) continue;
    const std::vector<glm::vec3>& d = deltas[t];
    for (size_t i = 0; i < values->size() && i < d.size(); ++i) (*values)[i] += w * d[i];
  }
}

}  // namespace hds::gltf
