#pragma once
// The camera a frame is seen through: the requested camera, else the render settings'
// camera, else the first camera of the stage, else one that frames the stage's bounds.

#include <glm/glm.hpp>
#include <string>

#include "delegate/render_index.h"
#include "schemas/diagnostics.h"

namespace hds {

struct FrameCamera {
  std::string path;  // "" when framed automatically
  glm::mat4 view = glm::mat4(1.0f);
  glm::mat4 projection = glm::mat4(1.0f);
  glm::vec3 position = glm::vec3(0.0f);
  bool orthographic = false;
  glm::vec2 clipping = glm::vec2(0.1f, 1000.0f);
};

// False (with an error naming the path) when `requestedPath` is not a camera of the stage.
bool ChooseFrameCamera(const RenderIndex& index, SceneDelegate& delegate,
                       const std::string& requestedPath, double aspect, FrameCamera* camera,
                       Diagnostics& diag);

}  // namespace hds
