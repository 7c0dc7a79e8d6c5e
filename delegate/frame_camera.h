#pragma once
// The camera a frame is seen through: the host's free camera, the requested camera, else the render
// settings' camera, else the first camera of the stage, else one that frames the drawn meshes'
// bounds.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "delegate/render_index.h"
#include "delegate/render_request.h"

namespace hds {

struct FrameCamera {
  std::string path;  // "" when framed automatically
  glm::mat4 view = glm::mat4(1.0f);
  glm::mat4 projection = glm::mat4(1.0f);
  glm::vec3 position = glm::vec3(0.0f);
  bool orthographic = false;
  glm::vec2 clipping = glm::vec2(0.1f, 1000.0f);
  // The camera's clippingPlanes in camera space (a·x + b·y + c·z + d >= 0 is kept), at most
  // kMaxClipPlanes.
  std::vector<glm::vec4> clipPlanes;
};

// The gl_ClipDistance count GL 4.5 guarantees (GL_MAX_CLIP_DISTANCES >= 8).
constexpr int kMaxClipPlanes = 8;

// The request's free camera when it has one, else as the file comment says. False (with an
// error naming the path) when the requested path is not a camera of the stage. The request's
// window policy conforms the camera's aperture to `aspect` (the framing camera fits the
// bounds).
bool ChooseFrameCamera(const RenderIndex& index, const RenderRequest& request, double aspect,
                       FrameCamera* camera, Diagnostics& diag);

}  // namespace hds
