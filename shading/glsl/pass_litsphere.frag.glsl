// The StylizedLitSphere shading pass (Eq. 3.5, 6.1 - 6.10): per light, the light-space normal's
// polar coordinates (offset by rim, strokes, the diffuse offset primvar and the edge field)
// look up the painted diffuse map, the specular map goes over it by alpha, and the lights'
// layers are blended by their brightness terms.
// Variant defines: HDS_SPECULAR_MAP, HDS_STROKES, HDS_EDGE_FIELD, HDS_AOVS, and always the
// compile-time shape of the lights and material (delegate/shader_variant.h): HDS_LIGHT_COUNT,
// HDS_LIGHT_FEATURES, HDS_LITSPHERE_ORIENTATION, HDS_SPECULAR_MODEL. The uniforms keep every
// value; the defines only drop code that no pixel of the draw reaches.
#include "pass_surface_common.glsl"
#include "hds_litsphere.glsl"

#define HDS_MAX_LIGHTS 8
uniform LitSphereParams uLitSphere;
uniform ShadingLight uLights[HDS_MAX_LIGHTS];
#if HDS_LIGHT_COUNT > 0
const int kLightFeatures[HDS_LIGHT_COUNT] = HDS_LIGHT_FEATURES;
#endif
uniform mat3 uCameraAxes;  // columns: camera right (Vx), up (Vy), backward (Vz), world space
flat in float vPrimId;  // AOV id (pass_mesh.vert.glsl)
uniform sampler2D uDiffuseMap;
#ifdef HDS_SPECULAR_MAP
uniform sampler2D uSpecularMap;
#endif
#ifdef HDS_STROKES
uniform sampler2D uStrokeMap;
uniform vec2 uStrokeTiling;
#endif
#ifdef HDS_EDGE_FIELD
uniform sampler2D uEdgeDistance;
uniform float uEdgeWidthPixels;
#endif

layout(location = 0) out vec4 oColor;
#ifdef HDS_AOVS
layout(location = 1) out vec4 oNormal;
layout(location = 2) out vec4 oPosition;
layout(location = 3) out float oId;
#endif

void main() {
  LitSphereParams litSphere = uLitSphere;
  litSphere.orientation = HDS_LITSPHERE_ORIENTATION;
  litSphere.specularModel = HDS_SPECULAR_MODEL;
  vec3 N = surfaceNormal();
  vec3 V = surfaceViewVector();
  // The static tangent frame of the `tangent` orientation, from the st parameterization.
  vec3 dpdx = dFdx(vPosition), dpdy = dFdy(vPosition);
  vec2 dstdx = dFdx(vSt), dstdy = dFdy(vSt);
  float det = dstdx.x * dstdy.y - dstdx.y * dstdy.x;
  vec3 T = safeNormalize((dpdx * dstdy.y - dpdy * dstdx.y) * sign(det), uCameraAxes[0]);
  vec3 B = safeNormalize(cross(N, T), uCameraAxes[1]);

  float strokeGray = 0.5f;
#ifdef HDS_STROKES
  strokeGray = texture(uStrokeMap, detailSt() * uStrokeTiling).r;
#endif
  float E = 0.0f;
#ifdef HDS_EDGE_FIELD
  E = hdsEdgeIntensity(texelFetch(uEdgeDistance, ivec2(gl_FragCoord.xy), 0).r, uEdgeWidthPixels);
#endif
  float h = hdsLitSphereOffset(litSphere, N, V, strokeGray, vDiffuseOffset, E);

  LayerBlend blend = hdsLayerBlendBegin();
#if HDS_LIGHT_COUNT > 0
  for (int i = 0; i < HDS_LIGHT_COUNT; ++i) {  // unrolled: constant indices, folded features
    ShadingLight light = hdsLightWithFeatures(uLights[i], kLightFeatures[i]);
    // The plain light vector, as ShadeLitSpherePixel: straight lighting (Eq. 5.3) belongs to the
    // toon ramps, the lit sphere's own light frame is built from L itself.
    vec3 L = hdsLightVector(light, vPosition, N);
    LitSphereCoords c = hdsLitSphereCoords(litSphere, N, V, L, uCameraAxes[0], uCameraAxes[1],
                                           uCameraAxes[2], T, B, h);
    vec4 diffuse = texture(uDiffuseMap, c.diffuseSt);
    vec4 specular = vec4(0.0f);
#ifdef HDS_SPECULAR_MAP
    specular = texture(uSpecularMap, c.specularSt);
#endif
    vec3 radiance = hdsLitSphereRadiance(light, L);
    blend = hdsLayerBlendAdd(blend, hdsLitSphereLayer(diffuse, specular, c.specularVisible, radiance),
                             hdsLitSphereLightWeight(N, L, radiance));
  }
  vec3 color = hdsLayerBlendResolve(blend);
#else
  vec3 color = texture(uDiffuseMap, hdsLitSphereUnlitSt()).rgb;
#endif
  oColor = finiteOrZero(vec4(color, 1.0f));
#ifdef HDS_AOVS
  oNormal = finiteOrZero(vec4(N, 0.0f));
  oPosition = finiteOrZero(vec4(vPosition, -(uView * vec4(vPosition, 1.0f)).z));
  oId = vPrimId;
#endif
}
