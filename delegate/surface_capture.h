#pragma once
// The relight path of light-only frames. When a stage varies only its lights over time, the
// shading pass also keeps, per pixel, what the toon shading reads besides the lights (surface
// point, normal, offsets, tint, edge and detail inputs, which material): the surface capture.
// A later frame in which nothing but lights changed re-shades that capture with the new lights
// (pass_toon_relight.frag.glsl, one fullscreen run per material) instead of drawing the meshes,
// the g-buffer and the edge field again. The pixels are the forward pass's: same inputs, same
// shading code (pass_toon_shade.glsl). A cutout's discarded fragments leave the surface behind
// it in the capture; a frame that draws a blended surface (two surfaces in one pixel) keeps no
// capture and is drawn every time.

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>

#include "delegate/render_request.h"

namespace hds {

// The capture's color attachments, after the shading pass's own: xyz P + o_d, xyz N + o_s,
// rgb tint + E, D (pass_toon.frag.glsl, HDS_SURFACE_CAPTURE). The stencil holds each pixel's
// material slot (1-based; 0: background).
constexpr int kCaptureTargetCount = 4;
constexpr size_t kMaxCaptureSlots = 255;  // 8-bit stencil

// Everything a kept capture depends on besides the render index's surfaceVersion: a frame
// whose key differs draws the meshes again.
struct SurfaceCaptureKey {
  int width = 0, height = 0;  // internal (supersampled) resolution
  int aovTargets = 0;         // FrameSetup::AovTargets(): the AOV attachments drawn
  ColorPrecision precision = ColorPrecision::Float32;
  EdgeFieldMethod edgeMethod = EdgeFieldMethod::Exact;
  int edgeSamples = 0;
  glm::mat4 viewProjection = glm::mat4(1.0f);
  glm::mat4 viewRotation = glm::mat4(1.0f);
  glm::dvec3 eye = glm::dvec3(0.0);
  bool orthographic = false;
  uint64_t surfaceVersion = 0;
  // Lines drawn (1: their g-buffer is kept for the relit frames) and the lines AOV (2).
  int lineTargets = 0;

  bool operator==(const SurfaceCaptureKey& o) const {
    return width == o.width && height == o.height && aovTargets == o.aovTargets &&
           precision == o.precision && edgeMethod == o.edgeMethod && edgeSamples == o.edgeSamples &&
           viewProjection == o.viewProjection && viewRotation == o.viewRotation && eye == o.eye &&
           orthographic == o.orthographic && surfaceVersion == o.surfaceVersion &&
           lineTargets == o.lineTargets;
  }
};

}  // namespace hds
