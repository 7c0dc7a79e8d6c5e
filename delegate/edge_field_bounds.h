#pragma once
// Screen rectangles of what materials can cover. Only materials that use the edge field read
// d_E, so the field passes run inside those materials' rectangle (grown by the field's reach)
// instead of over the whole frame; the line pass likewise around the line materials; the
// relight pass runs each material inside its own.

#include <glm/glm.hpp>
#include <map>
#include <string>

namespace hds {

class RenderIndex;

// Pixels [x0, x1) × [y0, y1) of a render target in GL window coordinates (origin bottom-left,
// as gl_FragCoord and glScissor count).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  bool Empty() const { return x1 <= x0 || y1 <= y0; }
  int Width() const { return Empty() ? 0 : x1 - x0; }
  int Height() const { return Empty() ? 0 : y1 - y0; }
  PixelRect Grown(int dx, int dy) const;
  PixelRect ClampedTo(int width, int height) const;
  static PixelRect Whole(int width, int height) { return {0, 0, width, height}; }
  static PixelRect Union(const PixelRect& a, const PixelRect& b);
};

// A rectangle holding every pixel the object-space box [lo, hi] can rasterize to through
// `clipFromObject` on a width × height target (a pixel of margin for rounding), clamped to the
// target; the whole target when a corner lies on or behind the eye plane (w <= 0), where the
// projected corners no longer bound the box.
PixelRect ProjectedRect(const glm::dvec3& lo, const glm::dvec3& hi,
                        const glm::dmat4& clipFromObject, int width, int height);

// The screen rectangle each material's visible meshes can cover (ProjectedRect of their bounds,
// united), by material path. `clipFromEyeRelative`: the frame's view-projection of eye-relative
// world positions.
std::map<std::string, PixelRect> MaterialRects(const RenderIndex& index,
                                               const glm::dmat4& clipFromEyeRelative,
                                               const glm::dvec3& eye, int width, int height);

// The union of MaterialRects over the materials that use the edge field.
PixelRect EdgeMaterialRect(const RenderIndex& index, const glm::dmat4& clipFromEyeRelative,
                           const glm::dvec3& eye, int width, int height);
// The same over the materials that draw ink lines.
PixelRect LineMaterialRect(const RenderIndex& index, const glm::dmat4& clipFromEyeRelative,
                           const glm::dvec3& eye, int width, int height);

}  // namespace hds
