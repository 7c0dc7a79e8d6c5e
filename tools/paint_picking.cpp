#include "tools/paint_picking.h"

#include <cmath>
#include <cstdio>
#include <memory>

#include "delegate/render_session.h"
#include "schemas/xformable.h"

namespace hds {
bool PickCenterline(const std::shared_ptr<Stage>& stage, const Stroke& stroke, int index,
                    double time, std::vector<glm::dvec3>* out, std::string* error) {
  const std::string label = "stroke " + std::to_string(index);
  // One GL context for the whole run: creating one costs far more than a small render.
  static std::unique_ptr<RenderDelegate> renderDelegate;
  std::string contextError;
  if (!renderDelegate && !(renderDelegate = RenderDelegate::Create(&contextError))) {
    *error = label + ": no GL context to pick the screen-space centerline: " + contextError;
    return false;
  }
  RenderSession session(stage, *renderDelegate);
  FrameStats stats;
  RenderRequest request;
  request.resolution = glm::ivec2(stroke.screen.width, stroke.screen.height);
  request.cameraPath = stroke.screen.camera;
  request.supersample = 1;  // the AOVs of the pixel itself, not of a sub-sample
  request.SetAov("id");
  request.SetAov("position");
  RenderResult result;
  if (!session.Render(time, request, stats, &result)) {
    const Diagnostics& diag = session.diagnostics();
    *error = label + ": picking render through camera " + stroke.screen.camera + " failed" +
             (diag.Errors().empty() ? "" : ": " + diag.Errors()[0].message);
    return false;
  }
  const Prim* mesh = stage->GetPrim(stroke.mesh);
  const glm::dmat4 toObject = glm::inverse(ComputeWorldTransform(*mesh, time));
  for (const glm::dvec2& p : stroke.screen.points) {
    // Pixel (x, y) covers [x, x + 1) x [y, y + 1), origin top-left, rows top-down as read back.
    const double fx = std::floor(p.x), fy = std::floor(p.y);
    const bool inside = fx >= 0 && fy >= 0 && fx < result.width && fy < result.height;
    const size_t pixel = inside ? size_t(fy) * result.width + size_t(fx) : 0;
    const int id = inside ? int(result.id[pixel] + 0.5f) : 0;
    if (!inside || id < 1 || id > int(result.primPaths.size()) ||
        result.primPaths[id - 1] != stroke.mesh) {
      const std::string hit = !inside ? "lies outside the " + std::to_string(result.width) + "x" +
                                            std::to_string(result.height) + " image"
                              : id < 1 || id > int(result.primPaths.size())
                                  ? "shows the background"
                                  : "shows " + result.primPaths[id - 1];
      *error = label + ": centerline pixel (" + NumberText(p.x) + ", " + NumberText(p.y) +
               ") of camera " + stroke.screen.camera + " " + hit + ", not mesh " + stroke.mesh;
      return false;
    }
    const glm::dvec3 world(result.position[3 * pixel], result.position[3 * pixel + 1],
                           result.position[3 * pixel + 2]);
    out->push_back(glm::dvec3(toObject * glm::dvec4(world, 1.0)));
  }
  return true;
}

}  // namespace hds
