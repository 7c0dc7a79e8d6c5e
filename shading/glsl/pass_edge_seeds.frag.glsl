// Edge field, step 1: marks every pixel that has a dissimilar 4-neighbour (Eq. 5.9) as a seed
// of the distance transform. Background pixels (depth 0) carry material id -1, so silhouettes
// are dissimilar by material id, and by depth when ids are off.
#include "hds_edge.glsl"

uniform sampler2D uGeometry;  // xyz: view-space normal, w: view depth (0 = background)
uniform sampler2D uMaterial;  // r: material id (-1 = background)
uniform EdgeThresholds uThresholds;
// One texel per uTileSize² pixels, cleared to 0: a seed marks its tile (the exact method's row
// and column steps search only near marked tiles).
layout(r32f, binding = 0) uniform writeonly image2D uSeedTiles;
uniform int uTileSize;
uniform bool uSkipBackground;  // false: compare every pixel (the reference the skip must match)

layout(location = 0) out float oSeed;  // 1 = seed

float propertyDistanceTo(vec4 g, float m, ivec2 q, float mq) {
  ivec2 size = textureSize(uGeometry, 0);
  if (q.x < 0 || q.y < 0 || q.x >= size.x || q.y >= size.y) return 0.0f;
  vec4 gq = texelFetch(uGeometry, q, 0);
  float depthA = g.w > 0.0f ? g.w : 1.0e30f;
  float depthB = gq.w > 0.0f ? gq.w : 1.0e30f;
  return hdsPropertyDistance(depthA, g.xyz, m, depthB, gq.xyz, mq, uThresholds);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uGeometry, 0);
  const ivec2 neighbours[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
  // Background against background is never dissimilar (same depth, normal and id), so where
  // this pixel and its neighbours are all background the geometry is not read at all (a loop
  // bound, not a branch: llvmpipe leaves a loop once no lane runs it).
  float m = texelFetch(uMaterial, p, 0).r;
  float mq[4];
  bool drawn = m >= 0.0f;
  for (int k = 0; k < 4; ++k) {
    ivec2 q = clamp(p + neighbours[k], ivec2(0), size - 1);
    mq[k] = texelFetch(uMaterial, q, 0).r;
    drawn = drawn || mq[k] >= 0.0f;
  }
  int compared = drawn || !uSkipBackground ? 4 : 0;
  vec4 g = texelFetch(uGeometry, p, 0);
  float d = 0.0f;
  for (int k = 0; k < compared; ++k)
    d = max(d, propertyDistanceTo(g, m, p + neighbours[k], mq[k]));
  bool seed = hdsIsDissimilar(d);
  oSeed = seed ? 1.0f : 0.0f;
  if (seed) imageStore(uSeedTiles, p / uTileSize, vec4(1.0f));
}
