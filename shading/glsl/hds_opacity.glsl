// Opacity of a toon-look surface (shading/opacity.h) and the "over" composite of the
// transparent pass, which GL's blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) computes on the GPU.
#ifndef HDS_OPACITY_GLSL
#define HDS_OPACITY_GLSL

#include "hds_math.glsl"

// constant × the texel's channel (weights of r, g, b, a) × displayOpacity, in [0, 1].
HDS_FN float hdsOpacity(float constant, vec4 texel, vec4 channel, float displayOpacity) {
  return clamp(constant * dot(texel, channel) * displayOpacity, 0.0f, 1.0f);
}

// A cutout surface keeps the fragments at or above its threshold (UsdPreviewSurface).
HDS_FN bool hdsCutAway(float opacity, float threshold) { return opacity < threshold; }

// `color` of `opacity` over `behind`.
HDS_FN vec3 hdsOver(vec3 color, float opacity, vec3 behind) {
  return color * opacity + behind * (1.0f - opacity);
}

#endif  // HDS_OPACITY_GLSL
