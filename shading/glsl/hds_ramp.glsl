// 1D color maps (tone ramps) of the cel shading model, Eq. 3.1 / 3.3 / 5.1 / 5.8.
#ifndef HDS_RAMP_GLSL
#define HDS_RAMP_GLSL

#include "hds_math.glsl"

#define HDS_MAX_TONES 8
const int HDS_RAMP_CONSTANT = 0;  // bands
const int HDS_RAMP_LINEAR = 1;
const int HDS_RAMP_SMOOTH = 2;    // smoothstep between thresholds

// Tone i covers brightness values from positions[i] (its lower threshold δ_i) up to the next
// threshold; below the first threshold the first color holds.
struct Ramp {
  float positions[HDS_MAX_TONES];
  vec3 colors[HDS_MAX_TONES];
  int count;          // tones in use, 0..HDS_MAX_TONES (0: the ramp is black)
  int interpolation;  // HDS_RAMP_*
};

// Per-tone threshold offsets o_i (Eq. 5.8): δ_i^new = δ_i + offsets[i].
struct ToneOffsets {
  float offsets[HDS_MAX_TONES];
};

HDS_FN ToneOffsets hdsZeroToneOffsets() {
  ToneOffsets z;
  for (int i = 0; i < HDS_MAX_TONES; ++i) {
    z.offsets[i] = 0.0f;
  }
  return z;
}

// The weight of tone i over the tones below it at brightness x, with lower threshold lo (tone
// i-1) and hi (tone i). x == hi belongs to tone i (Eq. 5.1: δ_{i-1} <= I < δ_i is tone i-1).
// Coinciding or crossed thresholds (offsets can reorder them) give a step instead of 0/0.
HDS_FN float hdsRampSegmentWeight(float x, float lo, float hi, int interpolation) {
  if (interpolation == HDS_RAMP_CONSTANT || !(hi > lo)) {
    return step(hi, x);
  }
  float t = clamp((x - lo) / (hi - lo), 0.0f, 1.0f);
  if (interpolation == HDS_RAMP_SMOOTH) {
    t = t * t * (3.0f - 2.0f * t);
  }
  return t;
}

// cm^1D(x) with offset thresholds (Eq. 3.3, Eq. 5.8). For sorted thresholds this is exactly the
// piecewise constant / linear / smooth ramp; each tone is blended over the result of the tones
// below it, so out-of-order thresholds stay defined (the highest tone reached wins).
HDS_FN vec3 hdsRampEvaluate(Ramp ramp, float x, ToneOffsets thresholdOffsets) {
  if (ramp.count <= 0) {
    return vec3(0.0f);
  }
  vec3 result = ramp.colors[0];
  float previous = ramp.positions[0] + thresholdOffsets.offsets[0];
  for (int i = 1; i < HDS_MAX_TONES; ++i) {
    if (i >= ramp.count) {
      break;
    }
    float threshold = ramp.positions[i] + thresholdOffsets.offsets[i];
    result = mix(result, ramp.colors[i], hdsRampSegmentWeight(x, previous, threshold,
                                                              ramp.interpolation));
    previous = threshold;
  }
  return result;
}

// The index of the band x falls in (constant interpolation), for tests and debug AOVs.
HDS_FN int hdsRampToneIndex(Ramp ramp, float x, ToneOffsets thresholdOffsets) {
  int tone = 0;
  for (int i = 1; i < HDS_MAX_TONES; ++i) {
    if (i >= ramp.count) {
      break;
    }
    if (x >= ramp.positions[i] + thresholdOffsets.offsets[i]) {
      tone = i;
    }
  }
  return tone;
}

#endif  // HDS_RAMP_GLSL
