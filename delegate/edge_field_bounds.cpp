#include "delegate/edge_field_bounds.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "delegate/render_index.h"

namespace hds {

PixelRect PixelRect::Grown(int dx, int dy) const {
  if (Empty()) return *this;
  return {x0 - dx, y0 - dy, x1 + dx, y1 + dy};
}

PixelRect PixelRect::ClampedTo(int width, int height) const {
  PixelRect r{std::max(x0, 0), std::max(y0, 0), std::min(x1, width), std::min(y1, height)};
  return r.Empty() ? PixelRect{} : r;
}

PixelRect PixelRect::Union(const PixelRect& a, const PixelRect& b) {
  if (a.Empty()) return b;
  if (b.Empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

PixelRect ProjectedRect(const glm::dvec3& lo, const glm::dvec3& hi,
                        const glm::dmat4& clipFromObject, int width, int height) {
  glm::dvec2 mn(1e300), mx(-1e300);
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
    const glm::dvec4 clip = clipFromObject * glm::dvec4(p, 1.0);
    if (!(clip.w > 1e-9)) return PixelRect::Whole(width, height);
    // NDC to window coordinates, as the viewport maps them.
    const glm::dvec2 win = (glm::dvec2(clip) / clip.w * 0.5 + 0.5) * glm::dvec2(width, height);
    mn = glm::min(mn, win);
    mx = glm::max(mx, win);
  }
  // Very far off screen: clamp before converting to int.
  const glm::dvec2 limit(4.0 * width + 4.0, 4.0 * height + 4.0);
  mn = glm::clamp(mn, -limit, limit);
  mx = glm::clamp(mx, -limit, limit);
  const PixelRect r{int(std::floor(mn.x)) - 1, int(std::floor(mn.y)) - 1, int(std::ceil(mx.x)) + 1,
                    int(std::ceil(mx.y)) + 1};
  return r.ClampedTo(width, height);
}

std::map<std::string, PixelRect> MaterialRects(const RenderIndex& index,
                                               const glm::dmat4& clipFromEyeRelative,
                                               const glm::dvec3& eye, int width, int height) {
  std::map<std::string, PixelRect> rects;
  const glm::dmat4 clipFromWorld = clipFromEyeRelative * glm::translate(glm::dmat4(1.0), -eye);
  for (const auto& [path, mesh] : index.meshes()) {
    if (!mesh->IsValid() || !mesh->IsVisible()) continue;
    PixelRect rect;
    for (const glm::dmat4& world : mesh->DrawnTransforms())
      rect = PixelRect::Union(
          rect, ProjectedRect(glm::dvec3(mesh->boundsMin()), glm::dvec3(mesh->boundsMax()),
                              clipFromWorld * world, width, height));
    for (const MaterialRange& range : mesh->drawData().ranges)
      rects[range.materialPath] = PixelRect::Union(rects[range.materialPath], rect);
  }
  return rects;
}

namespace {
template <class Uses>
PixelRect RectOfMaterials(const RenderIndex& index, const glm::dmat4& clipFromEyeRelative,
                          const glm::dvec3& eye, int width, int height, Uses uses) {
  PixelRect rect;
  for (const auto& [path, materialRect] :
       MaterialRects(index, clipFromEyeRelative, eye, width, height))
    if (uses(index.MaterialFor(path))) rect = PixelRect::Union(rect, materialRect);
  return rect;
}
}  // namespace

PixelRect EdgeMaterialRect(const RenderIndex& index, const glm::dmat4& clipFromEyeRelative,
                           const glm::dvec3& eye, int width, int height) {
  return RectOfMaterials(index, clipFromEyeRelative, eye, width, height,
                         [](const MaterialPrim& m) { return m.usesEdgeField(); });
}

PixelRect LineMaterialRect(const RenderIndex& index, const glm::dmat4& clipFromEyeRelative,
                           const glm::dvec3& eye, int width, int height) {
  return RectOfMaterials(index, clipFromEyeRelative, eye, width, height,
                         [](const MaterialPrim& m) { return m.usesLines(); });
}

}  // namespace hds
