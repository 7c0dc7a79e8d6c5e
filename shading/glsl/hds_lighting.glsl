// Lights of the stylized model: radiance scaling, light vectors, spot cones and the brightness
// terms fed to the color maps (Eq. 3.1 / 3.3).
#ifndef HDS_LIGHTING_GLSL
#define HDS_LIGHTING_GLSL

#include "hds_math.glsl"
#include "hds_straight.glsl"

const int HDS_LIGHT_DISTANT = 0;
const int HDS_LIGHT_SPHERE = 1;  // a point light at `position`

const int HDS_SPECULAR_NONE = 0;
const int HDS_SPECULAR_BLINN = 1;
const int HDS_SPECULAR_PHONG = 2;

// One light as the shaders see it, in world space.
struct ShadingLight {
  int type;            // HDS_LIGHT_*
  vec3 position;       // sphere light: its origin
  vec3 du;             // light coordinate system: the light's local +X, +Y, +Z axes (unit)
  vec3 dv;
  vec3 dw;             // a distant light shines along -dw; a spot cone's axis is -dw too
  vec3 radiance;       // hdsLightRadiance(color, intensity, exposure)
  bool hasCone;        // UsdLux ShapingAPI cone authored
  float coneAngle;     // cone half angle, radians
  float coneSoftness;  // [0, 1]
  float straightAmount;  // StylizedStraightLightAPI α (0 = off)
  float straightR1;
  float straightR2;
  bool straightAutoOrient;
};

// The code paths a light needs, as bits: a shading program compiled for a set of lights
// (delegate/shader_variant.h) keeps only those, so a software rasterizer, which runs both sides
// of every branch, does not pay for cones, point lights or straight lighting nobody uses.
const int HDS_LIGHT_FEATURE_SPHERE = 1;
const int HDS_LIGHT_FEATURE_CONE = 2;
const int HDS_LIGHT_FEATURE_STRAIGHT = 4;
const int HDS_LIGHT_FEATURE_AUTO_ORIENT = 8;

HDS_FN int hdsLightFeatures(ShadingLight light) {
  int features = 0;
  if (light.type == HDS_LIGHT_SPHERE) {
    features |= HDS_LIGHT_FEATURE_SPHERE;
  }
  if (light.hasCone) {
    features |= HDS_LIGHT_FEATURE_CONE;
  }
  if (light.straightAmount > 0.0f) {
    features |= HDS_LIGHT_FEATURE_STRAIGHT;
    if (light.straightAutoOrient) {
      features |= HDS_LIGHT_FEATURE_AUTO_ORIENT;
    }
  }
  return features;
}

// `light` with the facts `features` states taken from them: with features =
// hdsLightFeatures(light) the light is unchanged, and with a compile-time constant the compiler
// folds every branch on them.
HDS_FN ShadingLight hdsLightWithFeatures(ShadingLight light, int features) {
  light.type = (features & HDS_LIGHT_FEATURE_SPHERE) != 0 ? HDS_LIGHT_SPHERE : HDS_LIGHT_DISTANT;
  light.hasCone = (features & HDS_LIGHT_FEATURE_CONE) != 0;
  if ((features & HDS_LIGHT_FEATURE_STRAIGHT) == 0) {
    light.straightAmount = 0.0f;
  }
  light.straightAutoOrient = (features & HDS_LIGHT_FEATURE_AUTO_ORIENT) != 0;
  return light;
}

// color × intensity × 2^exposure: no π, no distance falloff (a white light of intensity 1 shows
// the ramp colors exactly).
HDS_FN vec3 hdsLightRadiance(vec3 color, float intensity, float exposure) {
  return color * (intensity * exp2(exposure));
}

// Unit vector from P toward the light. A shading point at the light's position has no direction:
// it takes N (the point touches the light, so it is fully lit) and, without a usable N, -dw.
HDS_FN vec3 hdsLightVector(ShadingLight light, vec3 P, vec3 N) {
  if (light.type == HDS_LIGHT_DISTANT) {
    return light.dw;
  }
  return safeNormalize(light.position - P, safeNormalize(N, light.dw));
}

// UsdLux cone shaping: 1 inside coneAngle·(1 - softness) of the axis, smoothly 0 at coneAngle
// (softness 0: a hard edge). L points from the surface toward the light.
HDS_FN float hdsConeWeight(ShadingLight light, vec3 L) {
  if (!light.hasCone) {
    return 1.0f;
  }
  float angle = safeAcos(dot(-L, -light.dw));
  float softness = clamp(light.coneSoftness, 0.0f, 1.0f);
  return 1.0f - hdsHermite(angle, light.coneAngle * (1.0f - softness), light.coneAngle);
}

// The light vector the color maps see: straight lighting applied (Eq. 5.3 / 5.6).
HDS_FN vec3 hdsShadingLightVector(ShadingLight light, vec3 P, vec3 N) {
  vec3 L = hdsLightVector(light, P, N);
  return hdsStraightLightVector(L, N, light.du, light.dv, light.straightAmount, light.straightR1,
                                light.straightR2, light.straightAutoOrient);
}

// Diffuse brightness L·N + o_d (Eq. 3.3).
HDS_FN float hdsDiffuseBrightness(vec3 L, vec3 N, float diffuseOffset) {
  return dot(L, N) + diffuseOffset;
}

// Blinn half vector H = (L + V) / ||L + V|| (Eq. 3.1); with L = -V it is undefined and L is used
// (the same limit Eq. 6.4 reaches there).
HDS_FN vec3 hdsHalfVector(vec3 L, vec3 V) {
  return safeNormalize(L + V, L);
}

// Specular brightness (Eq. 3.3): H·N + o_s (Blinn) or R·V + o_s (Phong, R = reflect(-L, N));
// -1 (nothing) for HDS_SPECULAR_NONE.
HDS_FN float hdsSpecularBrightness(vec3 L, vec3 N, vec3 V, int model, float specularOffset) {
  if (model == HDS_SPECULAR_BLINN) {
    return dot(hdsHalfVector(L, V), N) + specularOffset;
  }
  if (model == HDS_SPECULAR_PHONG) {
    return dot(reflect(-L, N), V) + specularOffset;
  }
  return -1.0f;
}

#endif  // HDS_LIGHTING_GLSL
