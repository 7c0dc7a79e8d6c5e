#include "tools/serve/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace hds {

bool Orbit::IsValid() const {
  const double values[] = {target.x, target.y, target.z, yaw, pitch, distance, fovY};
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return distance > 0.0 && pitch > -90.0 && pitch < 90.0 && fovY > 1.0 && fovY < 170.0;
}

CameraData Orbit::Camera(char upAxis) const {
  const double yawRad = glm::radians(yaw), pitchRad = glm::radians(pitch);
  // Y-up: front +Z, right +X. Z-up: front -Y, right +X.
  const glm::dvec3 offset(std::sin(yawRad) * std::cos(pitchRad), std::sin(pitchRad),
                          std::cos(yawRad) * std::cos(pitchRad));
  const bool zUp = upAxis == 'Z';
  const glm::dvec3 toEye = zUp ? glm::dvec3(offset.x, -offset.z, offset.y) : offset;
  const glm::dvec3 up = zUp ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
  const glm::dvec3 eye = target + toEye * distance;
  CameraData c;
  c.path = "";
  c.worldTransform = glm::inverse(glm::lookAt(eye, target, up));
  // Apertures in tenths of a unit, as USD: the vertical one fixes the field of view.
  c.verticalAperture = 15.2908;
  c.horizontalAperture = 20.955;
  c.focalLength = c.verticalAperture / (2.0 * std::tan(glm::radians(fovY) * 0.5));
  c.clippingRange = glm::dvec2(distance * 1e-3, distance * 1e3);
  return c;
}

Orbit FrameBox(const glm::dvec3& lo, const glm::dvec3& hi) {
  Orbit o;
  o.target = (lo + hi) * 0.5;
  const double radius = std::max(1e-6, glm::length(hi - lo) * 0.5);
  o.distance = radius / std::sin(glm::radians(o.fovY) * 0.5) * 1.05;
  return o;
}

}  // namespace hds
