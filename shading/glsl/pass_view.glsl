// The camera as the shading programs see it: positions are eye-relative world space, so the
// eye is at the origin unless a pass says otherwise.
#ifndef HDS_PASS_VIEW_GLSL
#define HDS_PASS_VIEW_GLSL

#include "hds_math.glsl"

uniform vec3 uEye;           // camera position, world space
uniform vec3 uViewForward;   // camera -Z axis, world space
uniform int uOrthographic;
uniform mat4 uView;

// Unit vector from the surface point P toward the eye.
vec3 surfaceViewVectorAt(vec3 P) {
  return uOrthographic != 0 ? -uViewForward : safeNormalize(uEye - P, -uViewForward);
}

#endif
