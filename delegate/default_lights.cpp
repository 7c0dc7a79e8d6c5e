#include "delegate/default_lights.h"

namespace hds {
namespace {

// A distant light whose local -Z (its direction of travel) is `travel` in camera space.
LightData CameraDistantLight(const char* path, const glm::dmat4& cameraToWorld, glm::dvec3 travel,
                             float intensity) {
  const glm::dmat4 local = LightRotationToward(-travel);
  LightData light;
  light.path = path;
  light.type = LightType::Distant;
  light.intensity = intensity;
  light.angle = 0.0f;
  // The camera's rotation only: a distant light has no position.
  glm::dmat4 rotation = cameraToWorld;
  rotation[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
  light.worldTransform = rotation * local;
  return light;
}

}  // namespace

bool UseDefaultLights(DefaultLightsMode mode, size_t stageLights) {
  return mode == DefaultLightsMode::On || (mode == DefaultLightsMode::Auto && stageLights == 0);
}

std::vector<LightData> DefaultCameraLights(const glm::dmat4& cameraToWorld) {
  // Camera space looks down -Z with +Y up. The key comes from above-left of the camera, the fill
  // from below-right and nearer the view axis, so the key's terminator crosses the subject and
  // the fill keeps its shadow side from going flat.
  return {CameraDistantLight("/__defaultLights/Key", cameraToWorld, {0.5, -0.6, -1.0},
                             kDefaultKeyIntensity),
          CameraDistantLight("/__defaultLights/Fill", cameraToWorld, {-0.4, 0.25, -1.0},
                             kDefaultFillIntensity)};
}

}  // namespace hds
