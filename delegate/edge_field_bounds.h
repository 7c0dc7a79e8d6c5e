#pragma once
// Where the edge field is needed: only materials that use it read d_E, so the field passes run
// inside the screen rectangle those materials' meshes can cover (grown by the field's reach)
// instead of over the whole frame.

#include <glm/glm.hpp>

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

// The union of ProjectedRect over the visible meshes with a material that uses the edge field.
// `clipFromEyeRelative`: the frame's view-projection of eye-relative world positions.
PixelRect EdgeMaterialRect(const RenderIndex& index, const glm::dmat4& clipFromEyeRelative,
                           const glm::dvec3& eye, int width, int height);

}  // namespace hds
