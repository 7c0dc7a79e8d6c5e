// The StylizedToon shading pass: the mesh's surface shaded by pass_toon_shade.glsl.
// Variant defines besides the shading's own: HDS_EDGE_FIELD (E from the edge pass),
// HDS_DIFFUSE_TEXTURE, HDS_DISPLAY_COLOR (the material is tinted by the prim's displayColor),
// HDS_AOVS, HDS_SURFACE_CAPTURE (keep what the relight pass needs, from color attachment
// HDS_CAPTURE_LOCATION on: delegate/surface_capture.h), and the opacity ones of
// pass_opacity.glsl: a cutout discards what lies below its threshold, a blended surface writes
// its opacity as alpha for the transparent pass's "over".
#include "pass_surface_common.glsl"
#include "pass_opacity.glsl"
#include "pass_toon_shade.glsl"

flat in float vPrimId;  // AOV id (pass_mesh.vert.glsl)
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
#ifdef HDS_SURFACE_CAPTURE
layout(location = HDS_CAPTURE_LOCATION) out vec4 oCapturePosition;    // xyz: P, w: o_d
layout(location = HDS_CAPTURE_LOCATION + 1) out vec4 oCaptureNormal;  // xyz: N, w: o_s
layout(location = HDS_CAPTURE_LOCATION + 2) out vec4 oCaptureTint;    // rgb: tint, a: E
layout(location = HDS_CAPTURE_LOCATION + 3) out float oCaptureDetail;  // D
#endif

void main() {
  float alpha = 1.0f;
#ifdef HDS_OPACITY
#ifdef HDS_ALPHA_CUTOUT
  if (hdsCutAway(surfaceOpacity(), uOpacityThreshold)) discard;
#else
  alpha = surfaceOpacity();
#endif
#endif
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
  s.D = detailSt().y;  // interpolated only where it is read: fewer varyings per triangle
#endif
  vec3 tint = vec3(1.0f);
#ifdef HDS_DISPLAY_COLOR
  tint = vDisplayColor;
#endif
#ifdef HDS_DIFFUSE_TEXTURE
  // Textures are uploaded bottom row first (shading/texture.h), so st samples them directly.
  vec4 texel = texture(uDiffuseTexture, hdsPlacedSt(vSt, uToon.diffuseStPlacement));
#ifdef HDS_OPACITY
  // Texels hold associated alpha (shading/texture.h): what shows of a see-through surface is
  // the colour itself, its coverage is the opacity.
  if (texel.a > 0.0f) texel.rgb /= texel.a;
#endif
  tint *= texel.rgb;
#endif
  oColor = finiteOrZero(vec4(toonShade(s, tint), alpha));
#ifdef HDS_AOVS
  oNormal = finiteOrZero(vec4(s.N, 0.0f));
  oPosition = finiteOrZero(vec4(vPosition, -(uView * vec4(vPosition, 1.0f)).z));
  oId = vPrimId;
#endif
#ifdef HDS_SURFACE_CAPTURE
  oCapturePosition = vec4(s.P, s.diffuseOffset);
  oCaptureNormal = vec4(s.N, s.specularOffset);
  oCaptureTint = vec4(tint, s.E);
  oCaptureDetail = s.D;
#endif
}
