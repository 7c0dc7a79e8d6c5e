#pragma once
// A light as plain data (UsdLux DistantLight, SphereLight, ShapingAPI cone and
// StylizedStraightLightAPI at one time).

#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace hds {

enum class LightType { Distant, Sphere, Unsupported };

// StylizedStraightLightAPI (chapter 5.5): the light's local axes are du=+X, dv=+Y, dw=+Z.
struct StraightLightParams {
  float amount = 0.0f;  // α in [0, 1]
  float r1 = 0.3f;
  float r2 = 0.7f;
  bool autoOrient = true;
};

struct LightData {
  std::string path;
  LightType type = LightType::Unsupported;
  glm::vec3 color = glm::vec3(1.0f);
  float intensity = 1.0f;
  float exposure = 0.0f;
  float angle = 0.53f;        // DistantLight inputs:angle (degrees)
  float radius = 0.5f;        // SphereLight inputs:radius
  float coneAngle = 90.0f;    // inputs:shaping:cone:angle (degrees); >= 90 means no cone
  float coneSoftness = 0.0f;  // inputs:shaping:cone:softness
  bool hasCone = false;       // ShapingAPI cone authored
  glm::dmat4 worldTransform = glm::dmat4(1.0);
  std::optional<StraightLightParams> straight;  // present when the API is applied

  // color × intensity × 2^exposure (the only light scaling the stylized model applies).
  glm::vec3 Radiance() const;
  // World-space direction the light travels (distant: its local -Z axis).
  glm::dvec3 Direction() const;
  glm::dvec3 Position() const;
};

// A rotation whose +Z is `towardSource` (normalized here): the orientation of a light that
// travels along -towardSource, since a light shines along its local -Z.
glm::dmat4 LightRotationToward(const glm::dvec3& towardSource);

}  // namespace hds
