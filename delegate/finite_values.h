#pragma once
// Which value of a camera, a light, a transform or a point list is NaN or infinite, checked
// at sync so that no such value reaches the GPU (where one NaN empties a frame or fills its
// pixels with NaN). Each returns the value's name for a message, or "" when all are finite.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "scene/camera_data.h"
#include "scene/light_data.h"

namespace hds {

std::string FirstNonFinite(const CameraData& camera);  // "focalLength", "transform", ...
// Includes the radiance (color × intensity × 2^exposure), which overflows for a huge exposure.
std::string FirstNonFinite(const LightData& light);
std::string FirstNonFinite(const glm::dmat4& transform);           // "transform"
std::string FirstNonFinite(const std::vector<glm::vec3>& points);  // "points[3]"

}  // namespace hds
