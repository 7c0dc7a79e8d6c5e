#pragma once
// UsdGeomCamera: reads a camera prim into scene/camera_data.h.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "scene/camera_data.h"
#include "schemas/stage.h"

namespace hds {

CameraData ReadCamera(const Prim& camera, double time);
bool IsCameraTimeVarying(const Prim& camera);

}  // namespace hds
