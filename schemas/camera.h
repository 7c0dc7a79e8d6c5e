#pragma once
// UsdGeomCamera as plain data. Lengths follow USD: focal length and apertures in tenths of a
// scene unit ("mm" for a cm scene).

#include <glm/glm.hpp>

#include "schemas/stage.h"

namespace hds {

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

  glm::dmat4 ViewMatrix() const;  // inverse(worldTransform)
  // OpenGL clip-space projection for an image of `aspect` = width/height; the aperture is
  // fitted to the image like usdrecord does (horizontal aperture kept, vertical from aspect).
  glm::dmat4 ProjectionMatrix(double aspect) const;
};

CameraData ReadCamera(const Prim& camera, double time);
bool IsCameraTimeVarying(const Prim& camera);

}  // namespace hds
