// Straight lighting: a lighting transform in the light coordinate system (thesis 5.5,
// Eq. 5.2 - 5.7).
#ifndef HDS_STRAIGHT_GLSL
#define HDS_STRAIGHT_GLSL

#include "hds_math.glsl"

// φ(N_u, N_v) of Eq. 5.7 with rho = ||(N_u, N_v)||. r1 >= r2 (no ramp to divide by) is a step at
// r1; the thesis asks 0 < r1 < r2 < 1.
HDS_FN float hdsStraightPhi(float rho, float r1, float r2) {
  if (!(r2 > r1)) {
    return step(r1, rho);
  }
  return clamp((rho - r1) / (r2 - r1), 0.0f, 1.0f);
}

// dv_new of Eq. 5.6 (Eq. 5.5 when φ = 1): the transform axis perpendicular to N and dw. With N
// parallel to dw (N_u = N_v = 0), or φ = 0 and N_u = 0, the vector is zero: dv is kept. The sign
// of the axis does not matter for Eq. 5.3.
HDS_FN vec3 hdsStraightAxis(vec3 N, vec3 du, vec3 dv, float r1, float r2) {
  float nu = dot(N, du);  // Eq. 5.4
  float nv = dot(N, dv);
  float phi = hdsStraightPhi(length(vec2(nu, nv)), r1, r2);
  return safeNormalize(phi * nv * du - nu * dv, dv);
}

// f_st(L) of Eq. 5.3 for an orthonormal frame (du, axis, dw): L_u du + (1 - α) L_v axis + L_w dw,
// written as L - α L_v axis (Eq. 5.2 projection onto the axis).
HDS_FN vec3 hdsStraightTransform(vec3 L, vec3 axis, float alpha) {
  return L - alpha * dot(L, axis) * axis;
}

// The unit light vector after straight lighting. The transformed vector is renormalized so that
// with α = 1 the brightness no longer depends on the position along the axis (straight bands);
// when it vanishes (α = 1 and L parallel to the axis) the untransformed L is kept.
HDS_FN vec3 hdsStraightLightVector(vec3 L, vec3 N, vec3 du, vec3 dv, float alpha, float r1, float r2,
                            bool autoOrient) {
  if (!(alpha > 0.0f)) {
    return L;
  }
  vec3 axis = autoOrient ? hdsStraightAxis(N, du, dv, r1, r2) : dv;
  return safeNormalize(hdsStraightTransform(L, axis, clamp(alpha, 0.0f, 1.0f)), L);
}

#endif  // HDS_STRAIGHT_GLSL
