// The StylizedToon shading pass (Eq. 3.3 / 3.4 / 5.8): every light's brightness terms with the
// mesh's offsets and the per-tone edge / detail threshold offsets, through the ramps, combined.
// Variant defines: HDS_TONE_EFFECTS (the material has per-tone edge or detail offsets),
// HDS_EDGE_FIELD (E from the edge pass), HDS_DIFFUSE_TEXTURE, HDS_DISPLAY_COLOR (the material
// is tinted by the prim's displayColor), HDS_AOVS, and always the
// compile-time shape of the material and lights (delegate/shader_variant.h): HDS_LIGHT_COUNT,
// HDS_LIGHT_FEATURES (an int[] of hdsLightFeatures), HDS_DIFFUSE_TONES,
// HDS_DIFFUSE_INTERPOLATION, HDS_SPECULAR_TONES, HDS_SPECULAR_INTERPOLATION, HDS_SPECULAR_MODEL,
// HDS_LIGHT_COMBINE. The uniforms keep every value; the defines only drop code that no pixel of
// the draw reaches.
#include "pass_surface_common.glsl"
#include "hds_toon.glsl"

#define HDS_MAX_LIGHTS 8
uniform ToonParams uToon;
uniform ShadingLight uLights[HDS_MAX_LIGHTS];
#if HDS_LIGHT_COUNT > 0
const int kLightFeatures[HDS_LIGHT_COUNT] = HDS_LIGHT_FEATURES;
#endif
uniform float uPrimId;         // AOV id: 1 + the prim's index
#ifdef HDS_DIFFUSE_TEXTURE
uniform sampler2D uDiffuseTexture;
#endif
#ifdef HDS_EDGE_FIELD
uniform sampler2D uEdgeDistance;  // d_E in pixels at this pass's (supersampled) resolution
uniform float uEdgeWidthPixels;   // this material's field width (Eq. 5.10)
#endif

layout(location = 0) out vec4 oColor;
#ifdef HDS_AOVS
layout(location = 1) out vec4 oNormal;
layout(location = 2) out vec4 oPosition;  // xyz world position, w: view depth
layout(location = 3) out float oId;
#endif

void main() {
  ToonSurface s;
  s.P = vPosition;
  s.N = surfaceNormal();
  s.V = surfaceViewVector();
  s.diffuseOffset = vDiffuseOffset;
  s.specularOffset = vSpecularOffset;
  s.E = 0.0f;
#ifdef HDS_EDGE_FIELD
  s.E = hdsEdgeIntensity(texelFetch(uEdgeDistance, ivec2(gl_FragCoord.xy), 0).r, uEdgeWidthPixels);
#endif
  s.D = 0.0f;
#if defined(HDS_TONE_EFFECTS) || defined(HDS_DIFFUSE_TEXTURE)
  s.D = vSt.y;  // st is interpolated only where it is read: fewer varyings per triangle
#endif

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
  vec3 tint = vec3(1.0f);
#ifdef HDS_DISPLAY_COLOR
  tint = vDisplayColor;
#endif
#ifdef HDS_DIFFUSE_TEXTURE
  // Textures are uploaded bottom row first (shading/texture.h), so st samples them directly.
  tint *= texture(uDiffuseTexture, vSt).rgb;
#endif
  oColor = vec4(hdsToonResolve(accum, toon, tint), 1.0f);
#ifdef HDS_AOVS
  oNormal = vec4(s.N, 0.0f);
  oPosition = vec4(vPosition, -(uView * vec4(vPosition, 1.0f)).z);
  oId = uPrimId;
#endif
}
