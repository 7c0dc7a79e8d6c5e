// Threshold offsets from model features (thesis 5.6): the image-space edge field (Eq. 5.9 /
// 5.10), the edge offset (Eq. 5.11) and the detail offset (Eq. 5.12).
#ifndef HDS_EDGE_GLSL
#define HDS_EDGE_GLSL

#include "hds_math.glsl"
#include "hds_ramp.glsl"

// Thresholds that scale the surface property vector P(x) = (depth, normal, material id), so that
// two samples are dissimilar when d(x, y) > 1. A threshold <= 0 switches that property off.
struct EdgeThresholds {
  float depth;       // view-depth difference (scene units)
  float normalAngle; // radians
  bool materialId;   // a different material id is always dissimilar
};

// d(x, y) = ||P(x) - P(y)|| (Eq. 5.9) of the scaled property vectors: depth / depthThreshold,
// normal / chord(normalThreshold) (the chord of the threshold angle), material id 2 when it
// differs.
HDS_FN float hdsPropertyDistance(float depthA, vec3 normalA, float materialA, float depthB,
                          vec3 normalB, float materialB, EdgeThresholds t) {
  float dz = t.depth > 0.0f ? (depthA - depthB) / t.depth : 0.0f;
  float chord = 2.0f * sin(0.5f * min(t.normalAngle, HDS_PI));
  float dn = chord > 0.0f ? length(normalA - normalB) / chord : 0.0f;
  float dm = (t.materialId && materialA != materialB) ? 2.0f : 0.0f;
  return sqrt(dz * dz + dn * dn + dm * dm);
}

HDS_FN bool hdsIsDissimilar(float propertyDistance) {
  return propertyDistance > 1.0f;
}

// E = max(0, 1 - d_E / w) (Eq. 5.10) for the distance d_E (pixels) to the nearest dissimilar
// sample and the field width w (pixels; the thesis' t = 1 / w). w <= 0: no edge field (E = 0).
HDS_FN float hdsEdgeIntensity(float distanceToEdge, float widthPixels) {
  if (!(widthPixels > 0.0f)) {
    return 0.0f;
  }
  return max(0.0f, 1.0f - distanceToEdge / widthPixels);
}

// The edge field width in pixels for an image `imageHeight` lines high: inputs:edge:thickness is
// given at 1080 lines so a look holds at every resolution.
HDS_FN float hdsEdgeWidthPixels(float thickness, float imageHeight) {
  return thickness * imageHeight / 1080.0f;
}

// o^e(E) = β^w (1 - sin(arccos((E - β^h) / (1 - β^h)))) (Eq. 5.11): a quarter circle rising from
// 0 at E = β^h to β^w at E = 1. E < β^h gives 0 (the argument is clamped to [0, 1], so the arccos
// domain is safe and no offset appears away from edges); β^h >= 1 leaves no room for the curve:
// 0. sin(arccos(x)) is written sqrt(1 - x²).
HDS_FN float hdsEdgeOffset(float E, float width, float height) {
  if (!(height < 1.0f)) {
    return 0.0f;
  }
  float x = clamp((E - height) / (1.0f - height), 0.0f, 1.0f);
  return width * (1.0f - sqrt(max(0.0f, 1.0f - x * x)));
}

// o^d(D) = γ^s sin(γ^f D) (Eq. 5.12); γ^f is an angular frequency (period 2π / γ^f in D).
HDS_FN float hdsDetailOffset(float D, float strength, float frequency) {
  return strength * sin(frequency * D);
}

// Per-tone edge and detail parameters (arrays aligned with a ramp's tones): one set for the diffuse
// ramp, one for the highlight ramp (§5.6 offsets both ramps' thresholds by Eq. 5.11 and 5.12).
struct ToneEffects {
  float edgeWidth[HDS_MAX_TONES];       // β^w_i
  float edgeHeight[HDS_MAX_TONES];      // β^h_i
  float detailStrength[HDS_MAX_TONES];  // γ^s_i
  float detailFrequency[HDS_MAX_TONES]; // γ^f_i
};

// o_i^e(E) + o_i^d(D) for every tone (Eq. 5.8).
HDS_FN ToneOffsets hdsToneOffsets(ToneEffects effects, float E, float D) {
  ToneOffsets o;
  for (int i = 0; i < HDS_MAX_TONES; ++i) {
    o.offsets[i] = hdsEdgeOffset(E, effects.edgeWidth[i], effects.edgeHeight[i]) +
                   hdsDetailOffset(D, effects.detailStrength[i], effects.detailFrequency[i]);
  }
  return o;
}

#endif  // HDS_EDGE_GLSL
