#include "scene/camera_data.h"

#include <glm/gtc/matrix_transform.hpp>
#include <utility>

namespace hds {

namespace {
// USD measures apertures and focal length in tenths of a scene unit.
constexpr double kApertureUnit = 0.1;
}  // namespace

bool ParseWindowPolicy(const std::string& name, WindowPolicy* policy) {
  static const std::pair<const char*, WindowPolicy> kNames[] = {
      {"matchVertically", WindowPolicy::MatchVertically},
      {"matchHorizontally", WindowPolicy::MatchHorizontally},
      {"fit", WindowPolicy::Fit},
      {"crop", WindowPolicy::Crop}};
  for (const auto& [n, p] : kNames)
    if (name == n) {
      *policy = p;
      return true;
    }
  return false;
}

glm::dmat4 CameraData::ViewMatrix() const { return glm::inverse(worldTransform); }

glm::dmat4 CameraData::ProjectionMatrix(double aspect, WindowPolicy policy) const {
  if (!(aspect > 0.0)) aspect = 1.0;
  double nearPlane = clippingRange.x, farPlane = clippingRange.y;
  // CameraUtilConformedWindow: fit and crop resolve to one of the match policies by whether
  // the aperture is wider than the image; the window stays centred on the aperture offsets.
  double width = horizontalAperture;
  double height = verticalAperture;
  const double apertureAspect = height > 0.0 ? width / height : 1.0;
  if (policy == WindowPolicy::Fit || policy == WindowPolicy::Crop)
    policy = (policy == WindowPolicy::Fit) != (apertureAspect > aspect)
                 ? WindowPolicy::MatchVertically
                 : WindowPolicy::MatchHorizontally;
  if (policy == WindowPolicy::MatchHorizontally)
    height = width / aspect;
  else
    width = height * aspect;
  if (orthographic) {
    double s = kApertureUnit;
    return glm::ortho((-0.5 * width + horizontalApertureOffset) * s,
                      (0.5 * width + horizontalApertureOffset) * s,
                      (-0.5 * height + verticalApertureOffset) * s,
                      (0.5 * height + verticalApertureOffset) * s, nearPlane, farPlane);
  }
  double k = nearPlane / (focalLength > 0.0 ? focalLength : 50.0);
  return glm::frustum((-0.5 * width + horizontalApertureOffset) * k,
                      (0.5 * width + horizontalApertureOffset) * k,
                      (-0.5 * height + verticalApertureOffset) * k,
                      (0.5 * height + verticalApertureOffset) * k, nearPlane, farPlane);
}

}  // namespace hds
