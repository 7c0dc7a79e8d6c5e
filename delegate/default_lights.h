#pragma once
// The lights a stage that brings none is rendered with (`--default-lights`): a key light attached
// to the camera, from its upper left like usdview's camera light, and a dim fill from the lower
// right, so an asset without lights shows its form instead of a flat first-tone silhouette.

#include <glm/glm.hpp>
#include <vector>

#include "scene/light_data.h"

namespace hds {

enum class DefaultLightsMode {
  Auto,  // only when the stage has no light that is drawn
  On,    // always, added to the stage's lights
  Off,   // never (a stage without lights shows its first tones, the stylized ambient)
};

// Intensities of the two lights (white, distant).
constexpr float kDefaultKeyIntensity = 1.0f;
constexpr float kDefaultFillIntensity = 0.3f;

bool UseDefaultLights(DefaultLightsMode mode, size_t stageLights);

// Key and fill as distant lights travelling away from the camera, for the camera with world
// transform `cameraToWorld` (the inverse of the view matrix).
std::vector<LightData> DefaultCameraLights(const glm::dmat4& cameraToWorld);

}  // namespace hds
