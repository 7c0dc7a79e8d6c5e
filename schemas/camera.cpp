#include "schemas/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include "schemas/xformable.h"

namespace hds {

namespace {
const char* const kCameraAttributes[] = {"projection",
                                         "focalLength",
                                         "horizontalAperture",
                                         "verticalAperture",
                                         "horizontalApertureOffset",
                                         "verticalApertureOffset",
                                         "clippingRange",
                                         "clippingPlanes"};
}  // namespace

CameraData ReadCamera(const Prim& camera, double time) {
  CameraData c;
  c.path = camera.path();
  c.orthographic = camera.Get("projection", time).AsString() == "orthographic";
  c.focalLength = camera.Get("focalLength", time).AsDouble(c.focalLength);
  c.horizontalAperture = camera.Get("horizontalAperture", time).AsDouble(c.horizontalAperture);
  c.verticalAperture = camera.Get("verticalAperture", time).AsDouble(c.verticalAperture);
  c.horizontalApertureOffset =
      camera.Get("horizontalApertureOffset", time).AsDouble(c.horizontalApertureOffset);
  c.verticalApertureOffset =
      camera.Get("verticalApertureOffset", time).AsDouble(c.verticalApertureOffset);
  c.clippingRange = camera.Get("clippingRange", time).AsVec2(c.clippingRange);
  for (const glm::vec4& plane : camera.Get("clippingPlanes", time).AsVec4Array())
    c.clippingPlanes.push_back(glm::dvec4(plane));
  c.worldTransform = ComputeWorldTransform(camera, time);
  return c;
}

bool IsCameraTimeVarying(const Prim& camera) {
  if (IsTransformTimeVarying(camera)) return true;
  for (const char* name : kCameraAttributes) {
    const Attribute* a = camera.GetAttribute(name);
    if (a && a->IsTimeVarying()) return true;
  }
  return false;
}

}  // namespace hds
