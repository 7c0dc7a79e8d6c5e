#pragma once
// Renders stages for tests through the real delegate on the EGL device (llvmpipe in CI): one
// context per test binary, a fresh scene/render index per stage.

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "delegate/render_session.h"

namespace hds::test {

// The process-wide delegate (created on first use; the test fails when no context can be made).
RenderDelegate& SharedDelegate();

struct RenderedFrame {
  RenderResult result;
  FrameStats stats;
};

// A stage being rendered frame after frame through a render session on the shared delegate,
// as `hdstylized render` does.
class StageRender {
 public:
  // From USD text (identifier names it in messages) or a file.
  static std::unique_ptr<StageRender> FromText(const std::string& usda, Diagnostics& diag,
                                               IncludedPurposes purposes = {});
  static std::unique_ptr<StageRender> FromFile(const std::string& path, Diagnostics& diag,
                                               IncludedPurposes purposes = {});

  // Sets the time, syncs and renders. `levelOverride` < 0 uses the settings' level.
  bool Render(double frame, const RenderRequest& request, RenderedFrame* out,
              int levelOverride = -1);
  Diagnostics& diagnostics() { return session_->diagnostics(); }
  double startTime() const { return session_->stage().timeRange().startTimeCode; }
  RenderIndex& index() { return session_->index(); }
  RenderSession& session() { return *session_; }

 private:
  std::unique_ptr<RenderSession> session_;
};

inline glm::vec4 Pixel(const RenderResult& r, int x, int y) {
  const float* p = &r.color[4 * (size_t(y) * r.width + x)];
  return glm::vec4(p[0], p[1], p[2], p[3]);
}

// Pixels with geometry (alpha > 0).
inline int Covered(const RenderResult& r) {
  int n = 0;
  for (size_t i = 3; i < r.color.size(); i += 4) n += r.color[i] > 0.0f;
  return n;
}

// A UV sphere of `radius` at the origin as a USD Mesh prim (scheme none, exact vertex normals);
// `extraBody` is added inside the prim (bindings, primvars).
std::string UvSphereMesh(const std::string& name, int slices, int stacks, double radius = 1.0,
                         const std::string& extraBody = "");

}  // namespace hds::test
