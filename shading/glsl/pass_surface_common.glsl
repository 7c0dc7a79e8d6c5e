// What the shading and g-buffer fragment programs share: inputs from pass_mesh.vert.glsl, the
// view, and the shading normal (flipped toward the viewer on back faces of double-sided prims).
#ifndef HDS_PASS_SURFACE_COMMON_GLSL
#define HDS_PASS_SURFACE_COMMON_GLSL

#include "pass_view.glsl"

in vec3 vPosition;
in vec3 vNormal;
in vec2 vSt;
in float vDiffuseOffset;
in float vSpecularOffset;
in vec3 vDisplayColor;
in float vDisplayOpacity;
#ifdef HDS_DETAIL_ST
in vec2 vDetailSt;
#endif

// The UV set detail lighting (D = its v) and strokes read: the material's primvar, st by default.
vec2 detailSt() {
#ifdef HDS_DETAIL_ST
  return vDetailSt;
#else
  return vSt;
#endif
}

vec3 surfaceViewVector() { return surfaceViewVectorAt(vPosition); }

vec3 surfaceNormal() {
  vec3 N = safeNormalize(vNormal, -uViewForward);
  return gl_FrontFacing ? N : -N;
}

#endif
