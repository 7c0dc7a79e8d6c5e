#include "delegate/frame_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "delegate/finite_values.h"

namespace hds {

namespace {

FrameCamera FromCameraData(const CameraData& data, double aspect, WindowPolicy policy) {
  FrameCamera c;
  c.path = data.path;
  c.view = glm::mat4(data.ViewMatrix());
  c.projection = glm::mat4(data.ProjectionMatrix(aspect, policy));
  // More than GL guarantees were reported when the camera was synced (RenderIndex::Sync).
  for (size_t i = 0; i < data.clippingPlanes.size() && i < size_t(kMaxClipPlanes); ++i)
    c.clipPlanes.push_back(glm::vec4(data.clippingPlanes[i]));
  c.position = glm::vec3(data.worldTransform[3]);
  c.orthographic = data.orthographic;
  c.clipping = glm::vec2(data.clippingRange);
  return c;
}

// A camera on the stage's front axis (+Z for Y-up, -Y for Z-up) fitting the bounds' sphere.
FrameCamera FrameBounds(const RenderIndex& index, double aspect) {
  glm::dvec3 lo, hi;
  if (!index.ComputeBounds(&lo, &hi)) {
    lo = glm::dvec3(-1.0);
    hi = glm::dvec3(1.0);
  }
  const glm::vec3 center = glm::vec3((lo + hi) * 0.5);
  const float radius = std::max(1e-6f, float(glm::length(hi - lo)) * 0.5f);
  const float fovY = glm::radians(30.0f);
  const float fitFov =
      aspect < 1.0 ? 2.0f * std::atan(std::tan(fovY * 0.5f) * float(aspect)) : fovY;
  const float distance = radius / std::sin(fitFov * 0.5f) * 1.05f;
  const bool zUp = index.upAxis() == 'Z';
  const glm::vec3 front = zUp ? glm::vec3(0, -1, 0) : glm::vec3(0, 0, 1);
  const glm::vec3 up = zUp ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  FrameCamera c;
  c.position = center + front * distance;
  c.view = glm::lookAt(c.position, center, up);
  c.clipping =
      glm::vec2(std::max(distance - radius * 1.5f, distance * 1e-3f), distance + radius * 1.5f);
  c.projection = glm::perspective(fovY, float(aspect), c.clipping.x, c.clipping.y);
  return c;
}

}  // namespace

bool ChooseFrameCamera(const RenderIndex& index, const RenderRequest& request, double aspect,
                       FrameCamera* camera, Diagnostics& diag) {
  const std::string& requestedPath = request.cameraPath;
  const WindowPolicy policy = request.windowPolicy;
  if (request.freeCamera) {
    if (const std::string bad = FirstNonFinite(*request.freeCamera); !bad.empty()) {
      diag.Error({}, "the free camera cannot be used: its " + bad + " is NaN or infinite");
      return false;
    }
    *camera = FromCameraData(*request.freeCamera, aspect, policy);
    return true;
  }
  const auto& cameras = index.cameras();
  if (!requestedPath.empty()) {
    auto it = cameras.find(requestedPath);
    if (it == cameras.end()) {
      // Name what the path is, so a typo and a wrong prim read differently; the location is
      // the prim's when there is one, else the stage's root layer.
      SourceLocation where;
      std::string what = index.DescribePrim(requestedPath, &where);
      if (!where.prim.empty()) what += ", not a Camera";
      diag.Error(where, "camera '" + requestedPath + "' is " + what +
                            (cameras.empty() ? " (the stage has no cameras)"
                                             : " (first camera: " + cameras.begin()->first + ")"));
      return false;
    }
    if (const std::string bad = FirstNonFinite(it->second.data()); !bad.empty()) {
      diag.Error(
          {}, "camera '" + requestedPath + "' cannot be used: its " + bad + " is NaN or infinite");
      return false;
    }
    *camera = FromCameraData(it->second.data(), aspect, policy);
    return true;
  }
  // Cameras with NaN or infinite values were reported at sync and are passed over.
  auto usable = [&](const std::string& path) {
    auto it = cameras.find(path);
    return it != cameras.end() && FirstNonFinite(it->second.data()).empty();
  };
  if (index.settings() && !index.settings()->cameraPath.empty()) {
    auto it = cameras.find(index.settings()->cameraPath);
    if (usable(index.settings()->cameraPath)) {
      *camera = FromCameraData(it->second.data(), aspect, policy);
      return true;
    }
    diag.Warning({}, "render settings camera '" + index.settings()->cameraPath +
                         (it == cameras.end() ? "' is not a camera" : "' cannot be used") +
                         "; using another");
  }
  for (const auto& [path, prim] : cameras) {
    if (!usable(path)) continue;
    *camera = FromCameraData(prim.data(), aspect, policy);
    return true;
  }
  *camera = FrameBounds(index, aspect);
  return true;
}

}  // namespace hds
