#pragma once
// UsdLux lights (DistantLight, SphereLight, ShapingAPI cone) and StylizedStraightLightAPI:
// reads a light prim into scene/light_data.h.

#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "scene/light_data.h"
#include "schemas/stage.h"

namespace hds {

bool IsLight(const Prim& prim);
LightData ReadLight(const Prim& light, double time);
// Anything the light reads (inputs, transform of it or an ancestor) is time-sampled.
bool IsLightTimeVarying(const Prim& light);

}  // namespace hds
