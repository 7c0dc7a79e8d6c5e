#pragma once
// A camera as plain data (UsdGeomCamera's attributes at one time). Lengths follow USD: focal
// length and apertures in tenths of a scene unit ("mm" for a cm scene).

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace hds {

// How the camera's aperture is conformed to an image of another aspect ratio, as OpenUSD's
// CameraUtilConformWindow does: matchVertically keeps the vertical aperture (the width
// follows the image), matchHorizontally keeps the horizontal one, fit grows one of them so the
// whole aperture stays in view, crop shrinks one so the image is filled. usdrecord sizes its
// image from the camera's aspect and leaves the rest to UsdImagingDelegate, whose policy is
// matchVertically: that is the default.
enum class WindowPolicy { MatchVertically, MatchHorizontally, Fit, Crop };
// "matchVertically" ... "crop"; false for other names.
bool ParseWindowPolicy(const std::string& name, WindowPolicy* policy);

struct CameraData {
  std::string path;
  bool orthographic = false;
  double focalLength = 50.0;
  double horizontalAperture = 20.955;
  double verticalAperture = 15.2908;
  double horizontalApertureOffset = 0.0;
  double verticalApertureOffset = 0.0;
  glm::dvec2 clippingRange = glm::dvec2(1.0, 1000000.0);
  glm::dmat4 worldTransform = glm::dmat4(1.0);  // camera looks down its local -Z, +Y up
  // Extra clipping planes in camera space: (a, b, c, d) keeps a·x + b·y + c·z + d >= 0.
  std::vector<glm::dvec4> clippingPlanes;

  glm::dmat4 ViewMatrix() const;  // inverse(worldTransform)
  // OpenGL clip-space projection for an image of `aspect` = width/height, the aperture
  // conformed to that aspect by `policy`.
  glm::dmat4 ProjectionMatrix(double aspect,
                              WindowPolicy policy = WindowPolicy::MatchVertically) const;
};

}  // namespace hds
