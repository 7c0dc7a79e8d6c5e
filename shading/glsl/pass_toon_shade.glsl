// The StylizedToon pixel of a shading program (Eq. 3.3 / 3.4 / 5.8): every light's brightness
// terms with the surface's offsets and the per-tone edge / detail threshold offsets, through the
// ramps, combined. Shared by the forward pass (pass_toon.frag.glsl) and the relight pass
// (pass_toon_relight.frag.glsl), so a relit pixel is the forward pixel.
// Variant defines: HDS_TONE_EFFECTS (the material has per-tone edge or detail offsets) and the
// compile-time shape of the material and lights (delegate/shader_variant.h): HDS_LIGHT_COUNT,
// HDS_LIGHT_FEATURES (an int[] of hdsLightFeatures), HDS_DIFFUSE_TONES,
// HDS_DIFFUSE_INTERPOLATION, HDS_SPECULAR_TONES, HDS_SPECULAR_INTERPOLATION, HDS_SPECULAR_MODEL,
// HDS_LIGHT_COMBINE. The uniforms keep every value; the defines only drop code that no pixel of
// the draw reaches.
#ifndef HDS_PASS_TOON_SHADE_GLSL
#define HDS_PASS_TOON_SHADE_GLSL

#include "hds_toon.glsl"

#define HDS_MAX_LIGHTS 8
uniform ToonParams uToon;
uniform ShadingLight uLights[HDS_MAX_LIGHTS];
#if HDS_LIGHT_COUNT > 0
const int kLightFeatures[HDS_LIGHT_COUNT] = HDS_LIGHT_FEATURES;
#endif

// Linear RGB of surface `s`; `tint` (displayColor × diffuse texture) multiplies the diffuse.
vec3 toonShade(ToonSurface s, vec3 tint) {
#ifdef HDS_TONE_EFFECTS
  ToneOffsets diffuseThresholds = hdsToneOffsets(uToon.diffuseEffects, s.E, s.D);
  ToneOffsets specularThresholds = hdsToneOffsets(uToon.specularEffects, s.E, s.D);
#else
  // Without edge or detail offsets the thresholds are the ramp's own: skip 2 × 8 tones of
  // sqrt/sin per pixel.
  ToneOffsets diffuseThresholds = hdsZeroToneOffsets();
  ToneOffsets specularThresholds = diffuseThresholds;
#endif
  ToonParams toon = uToon;
  toon.diffuseRamp.count = HDS_DIFFUSE_TONES;
  toon.diffuseRamp.interpolation = HDS_DIFFUSE_INTERPOLATION;
  toon.specularRamp.count = HDS_SPECULAR_TONES;
  toon.specularRamp.interpolation = HDS_SPECULAR_INTERPOLATION;
  toon.specularModel = HDS_SPECULAR_MODEL;
  toon.lightCombine = HDS_LIGHT_COMBINE;
  ToonAccum accum = hdsToonAccumBegin();
#if HDS_LIGHT_COUNT > 0
  for (int i = 0; i < HDS_LIGHT_COUNT; ++i) {  // unrolled: constant indices, folded features
    ShadingLight light = hdsLightWithFeatures(uLights[i], kLightFeatures[i]);
    ToonLightResult r = hdsToonLight(toon, s, light, diffuseThresholds, specularThresholds);
    accum = hdsToonAccumAdd(accum, r, toon.lightCombine);
  }
#endif
  return hdsToonResolve(accum, toon, tint);
}

#endif  // HDS_PASS_TOON_SHADE_GLSL
