// Edge field, exact method, the plain reference step 1: marks every pixel that has a dissimilar
// 4-neighbour (Eq. 5.9) as a seed of the distance transform, comparing all four. Background
// pixels (depth 0) carry material id -1, so silhouettes are dissimilar by material id, and by
// depth when ids are off. pass_edge_seed_words.comp.glsl is the fast path it checks.
#include "hds_edge.glsl"

uniform sampler2D uGeometry;  // xyz: view-space normal, w: view depth (0 = background)
uniform sampler2D uMaterial;  // r: material id (-1 = background)
uniform EdgeThresholds uThresholds;

layout(location = 0) out float oSeed;  // 1 = seed

float propertyDistanceTo(vec4 g, float m, ivec2 q) {
  ivec2 size = textureSize(uGeometry, 0);
  if (q.x < 0 || q.y < 0 || q.x >= size.x || q.y >= size.y) return 0.0f;
  vec4 gq = texelFetch(uGeometry, q, 0);
  float mq = texelFetch(uMaterial, q, 0).r;
  float depthA = g.w > 0.0f ? g.w : 1.0e30f;
  float depthB = gq.w > 0.0f ? gq.w : 1.0e30f;
  return hdsPropertyDistance(depthA, g.xyz, m, depthB, gq.xyz, mq, uThresholds);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 g = texelFetch(uGeometry, p, 0);
  float m = texelFetch(uMaterial, p, 0).r;
  float d = 0.0f;
  d = max(d, propertyDistanceTo(g, m, p + ivec2(1, 0)));
  d = max(d, propertyDistanceTo(g, m, p + ivec2(-1, 0)));
  d = max(d, propertyDistanceTo(g, m, p + ivec2(0, 1)));
  d = max(d, propertyDistanceTo(g, m, p + ivec2(0, -1)));
  oSeed = hdsIsDissimilar(d) ? 1.0f : 0.0f;
}
