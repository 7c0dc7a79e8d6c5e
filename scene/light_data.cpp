#include "scene/light_data.h"

#include <cmath>

namespace hds {

glm::vec3 LightData::Radiance() const { return color * intensity * std::exp2(exposure); }

glm::dvec3 LightData::Direction() const {
  return glm::normalize(glm::dvec3(worldTransform * glm::dvec4(0.0, 0.0, -1.0, 0.0)));
}

glm::dvec3 LightData::Position() const { return glm::dvec3(worldTransform[3]); }

}  // namespace hds
