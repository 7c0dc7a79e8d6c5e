#include "scene/light_data.h"

#include <cmath>

namespace hds {

glm::vec3 LightData::Radiance() const { return color * intensity * std::exp2(exposure); }

glm::dvec3 LightData::Direction() const {
  return glm::normalize(glm::dvec3(worldTransform * glm::dvec4(0.0, 0.0, -1.0, 0.0)));
}

glm::dvec3 LightData::Position() const { return glm::dvec3(worldTransform[3]); }

glm::dmat4 LightRotationToward(const glm::dvec3& towardSource) {
  const glm::dvec3 z = glm::normalize(towardSource);
  // Any axis not along z will do for the roll; +Y keeps x horizontal for a Y-up stage.
  const glm::dvec3 helper = std::fabs(z.y) < 0.99 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  const glm::dvec3 x = glm::normalize(glm::cross(helper, z));
  const glm::dvec3 y = glm::cross(z, x);
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(x, 0.0);
  m[1] = glm::dvec4(y, 0.0);
  m[2] = glm::dvec4(z, 0.0);
  return m;
}

}  // namespace hds
