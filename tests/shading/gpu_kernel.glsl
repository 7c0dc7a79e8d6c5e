// Test kernel evaluated both on the GPU (compute shader, glsl_gpu_test.cpp) and on the CPU (the
// same text through glsl_cpp.h): the shared formulas must agree between the two compilers.
#ifndef HDS_TEST_KERNEL_GLSL
#define HDS_TEST_KERNEL_GLSL

// (In C++ glsl_cpp.h has already included them; on the GPU the test prepends them.)
#ifndef HDS_TOON_GLSL
#include "hds_toon.glsl"
#endif
#ifndef HDS_LITSPHERE_GLSL
#include "hds_litsphere.glsl"
#endif

struct KernelOut {
  vec4 a;
  vec4 b;
  vec4 c;
  vec4 d;
};

// N, V, L unit vectors (xyz), P a point; w components carry scalars (E, D, stroke gray, offset).
HDS_FN KernelOut hdsTestKernel(vec4 n, vec4 v, vec4 l, vec4 p) {
  vec3 N = normalize(vec3(n.x, n.y, n.z));
  vec3 V = normalize(vec3(v.x, v.y, v.z));
  vec3 L = normalize(vec3(l.x, l.y, l.z));
  vec3 P = vec3(p.x, p.y, p.z);
  vec3 Vx = vec3(1.0f, 0.0f, 0.0f);
  vec3 Vy = vec3(0.0f, 1.0f, 0.0f);
  vec3 Vz = vec3(0.0f, 0.0f, 1.0f);

  LitSphereParams ls;
  ls.specularModel = HDS_SPECULAR_BLINN;
  ls.orientation = HDS_ORIENT_LIGHT;
  ls.lightViewRoll = 0.4f;
  ls.highlightTranslate = vec2(0.1f, -0.05f);
  ls.highlightRotate = 0.3f;
  ls.highlightScale = vec2(0.8f, 1.2f);
  ls.rimStrength = 0.5f;
  ls.rimSize = 0.6f;
  ls.strokeStrength = 0.4f;
  ls.edgeWidth = 0.3f;
  ls.edgeHeight = 0.2f;
  float h = hdsLitSphereOffset(ls, N, V, p.w, n.w, v.w);
  LitSphereCoords blinn = hdsLitSphereCoords(ls, N, V, L, Vx, Vy, Vz, Vx, Vy, h);
  ls.specularModel = HDS_SPECULAR_PHONG;
  ls.orientation = HDS_ORIENT_TANGENT;
  LitSphereCoords phong = hdsLitSphereCoords(ls, N, V, L, Vx, Vy, Vz, normalize(vec3(1.0f, 0.2f, 0.1f)), Vy, h);

  ToonParams m;
  for (int i = 0; i < HDS_MAX_TONES; ++i) {
    m.diffuseRamp.positions[i] = 0.0f;
    m.diffuseRamp.colors[i] = vec3(0.0f);
    m.diffuseEffects.edgeWidth[i] = 0.1f * float(i);
    m.diffuseEffects.edgeHeight[i] = 0.3f;
    m.diffuseEffects.detailStrength[i] = 0.05f;
    m.diffuseEffects.detailFrequency[i] = 20.0f;
  }
  m.diffuseRamp.positions[0] = -0.5f;
  m.diffuseRamp.positions[1] = 0.5f;
  m.diffuseRamp.colors[0] = vec3(0.1f, 0.2f, 0.3f);
  m.diffuseRamp.colors[1] = vec3(0.9f, 0.8f, 0.7f);
  m.diffuseRamp.count = 2;
  m.diffuseRamp.interpolation = HDS_RAMP_SMOOTH;
  m.specularRamp = m.diffuseRamp;
  m.specularRamp.interpolation = HDS_RAMP_LINEAR;
  m.specularModel = HDS_SPECULAR_BLINN;
  m.lightCombine = HDS_COMBINE_MAX;
  m.diffuseColor = vec3(1.0f);
  m.specularEffects = m.diffuseEffects;

  ShadingLight light;
  light.type = HDS_LIGHT_SPHERE;
  light.position = P + 2.0f * L;
  light.du = Vx;
  light.dv = normalize(vec3(0.0f, 1.0f, 0.3f));
  light.dw = cross(light.du, light.dv);
  light.radiance = vec3(1.0f, 0.9f, 0.8f);
  light.hasCone = true;
  light.coneAngle = 1.2f;
  light.coneSoftness = 0.5f;
  light.straightAmount = 0.7f;
  light.straightR1 = 0.3f;
  light.straightR2 = 0.6f;
  light.straightAutoOrient = true;

  ToonSurface s;
  s.P = P;
  s.N = N;
  s.V = V;
  s.diffuseOffset = n.w * 0.2f;
  s.specularOffset = 0.0f;
  s.E = v.w;
  s.D = l.w;
  ToneOffsets offs = hdsToneOffsets(m.diffuseEffects, s.E, s.D);
  ToonLightResult r = hdsToonLight(m, s, light, offs, offs);
  ToonAccum acc = hdsToonAccumAdd(hdsToonAccumBegin(), r, m.lightCombine);
  vec3 toon = hdsToonResolve(acc, m, vec3(1.0f));
  vec3 straight = hdsShadingLightVector(light, P, N);

  KernelOut o;
  o.a = vec4(blinn.diffuseSt.x, blinn.diffuseSt.y, blinn.specularSt.x, blinn.specularSt.y);
  o.b = vec4(phong.diffuseSt.x, phong.diffuseSt.y, phong.specularSt.x, phong.specularSt.y);
  o.c = vec4(toon.x, toon.y, toon.z, r.diffuseBrightness);
  o.d = vec4(straight.x, straight.y, straight.z, h);
  return o;
}

#endif  // HDS_TEST_KERNEL_GLSL
