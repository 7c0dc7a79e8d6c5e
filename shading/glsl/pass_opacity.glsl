// The opacity of the drawn surface in the cutout and transparent variants (shading/opacity.h),
// shared by the shading and g-buffer passes: HDS_OPACITY computes it, HDS_OPACITY_TEXTURE
// reads a texture channel, HDS_DISPLAY_OPACITY the prim's displayOpacity, and HDS_ALPHA_CUTOUT
// marks a cutout (the caller discards below uOpacityThreshold); without it the surface blends.
#ifndef HDS_PASS_OPACITY_GLSL
#define HDS_PASS_OPACITY_GLSL

#include "hds_opacity.glsl"
#include "pass_surface_common.glsl"

#ifdef HDS_OPACITY
uniform float uOpacity;          // the constant
uniform vec4 uOpacityChannel;    // weights of the texel's r, g, b, a
uniform vec4 uOpacityPlacement;  // xy scale, zw offset of st
uniform float uOpacityThreshold;
#ifdef HDS_OPACITY_TEXTURE
uniform sampler2D uOpacityTexture;
#endif

float surfaceOpacity() {
  vec4 texel = vec4(1.0f);
#ifdef HDS_OPACITY_TEXTURE
  texel = texture(uOpacityTexture, vSt * uOpacityPlacement.xy + uOpacityPlacement.zw);
#endif
  float displayOpacity = 1.0f;
#ifdef HDS_DISPLAY_OPACITY
  displayOpacity = vDisplayOpacity;
#endif
  return hdsOpacity(uOpacity, texel, uOpacityChannel, displayOpacity);
}
#endif

#endif  // HDS_PASS_OPACITY_GLSL
