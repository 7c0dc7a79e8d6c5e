#pragma once
// The page's free camera: orbit (yaw and pitch about a target), pan (the target moves) and
// zoom (the distance), as the page sends them, turned into a camera the renderer draws
// through (RenderRequest::freeCamera).

#include <glm/vec3.hpp>

#include "scene/camera_data.h"

namespace hds {

struct Orbit {
  glm::dvec3 target = glm::dvec3(0.0);
  double yaw = 0.0;    // degrees about the up axis; 0 looks along the stage's front axis
  double pitch = 0.0;  // degrees above the horizon, within (-90, 90)
  double distance = 1.0;
  double fovY = 30.0;  // degrees

  // False when a value is not finite, the distance not positive or the pitch not inside
  // (-90, 90): a camera that could not be drawn.
  bool IsValid() const;
  // A perspective camera at the orbit's eye looking at the target, the stage's up axis up
  // ('Y' or 'Z'), clipping planes around the target.
  CameraData Camera(char upAxis) const;
};

// The orbit that frames the box lo..hi from the stage's front (+Z for Y-up, -Y for Z-up).
Orbit FrameBox(const glm::dvec3& lo, const glm::dvec3& hi);

}  // namespace hds
