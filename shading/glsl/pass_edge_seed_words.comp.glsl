// Edge field, exact method, step 1 (the fast path): the dissimilarity seeds (pixels with a
// dissimilar 4-neighbour, Eq. 5.9) of 32 pixels of a row as the bits of one word, HDS_SEED_ROWS
// rows per invocation. Each neighbour pair is compared once (a horizontal pair serves both its
// pixels, a vertical pair the rows on both sides) and each texel is read once per invocation,
// plus the rows just above and below the block and the columns just left and right of the
// word: about 1.6 reads and 2 comparisons per pixel instead of 5 and 4. The property distance
// is symmetric, bit for bit, so a pair compared once is what each of its pixels would compute.
#include "hds_edge.glsl"

// HDS_SEED_ROWS: the rows per invocation, defined by EdgeFieldPass.

layout(local_size_x = 8, local_size_y = 1, local_size_z = 1) in;

uniform sampler2D uGeometry;  // xyz: view-space normal, w: view depth (0 = background)
uniform sampler2D uMaterial;  // r: material id (-1 = background)
uniform EdgeThresholds uThresholds;
uniform ivec2 uFirst;  // first word column, first row
uniform ivec2 uCount;  // words per row, blocks of HDS_SEED_ROWS rows
layout(r32ui, binding = 0) uniform writeonly uimage2D uSeedWords;  // bit b of word w: x = 32 w + b

// A pair with a pixel outside the image is not dissimilar (no neighbour there).
bool PairDissimilar(vec4 ga, float ma, bool insideA, vec4 gb, float mb, bool insideB) {
  float depthA = ga.w > 0.0f ? ga.w : 1.0e30f;
  float depthB = gb.w > 0.0f ? gb.w : 1.0e30f;
  return insideA && insideB &&
         hdsIsDissimilar(hdsPropertyDistance(depthA, ga.xyz, ma, depthB, gb.xyz, mb, uThresholds));
}

void main() {
  ivec2 id = ivec2(gl_GlobalInvocationID.xy);
  if (id.x >= uCount.x || id.y >= uCount.y) return;
  ivec2 size = textureSize(uGeometry, 0);
  int x0 = (uFirst.x + id.x) * 32;
  int y0 = uFirst.y + id.y * HDS_SEED_ROWS;
  const int n = HDS_SEED_ROWS + 2;  // the block's rows and one on each side: y0 - 1 + j
  vec4 g[n], gl[n];                 // this column and the one to its left
  float m[n], ml[n];
  bool inside[n], insideL[n];
  bool vertical[n - 1], verticalL[n - 1];  // pair (row j, row j + 1) of this / the left column
  bool horizontal[n], horizontalL[n];      // pair (x - 1, x) / (x - 2, x - 1) in row j
  uint bits[HDS_SEED_ROWS];
  for (int j = 0; j < n; ++j) {
    g[j] = vec4(0.0f);
    m[j] = -1.0f;
    inside[j] = false;
    horizontal[j] = false;
  }
  for (int j = 0; j < n - 1; ++j) vertical[j] = false;
  for (int i = 0; i < HDS_SEED_ROWS; ++i) bits[i] = 0u;
  // Column x = x0 - 1 + k; pixel x - 1 is complete once column x is read (k is the same in
  // every invocation: no divergence).
  for (int k = 0; k < 34; ++k) {
    int x = x0 - 1 + k;
    for (int j = 0; j < n; ++j) {
      gl[j] = g[j];
      ml[j] = m[j];
      insideL[j] = inside[j];
      horizontalL[j] = horizontal[j];
      ivec2 q = ivec2(x, y0 - 1 + j);
      inside[j] = q.x >= 0 && q.y >= 0 && q.x < size.x && q.y < size.y;
      q = clamp(q, ivec2(0), size - 1);
      g[j] = texelFetch(uGeometry, q, 0);
      m[j] = texelFetch(uMaterial, q, 0).r;
    }
    for (int j = 0; j < n - 1; ++j) verticalL[j] = vertical[j];
    if (k >= 1) {
      for (int j = 1; j < n - 1; ++j)
        horizontal[j] = PairDissimilar(gl[j], ml[j], insideL[j], g[j], m[j], inside[j]);
    }
    if (k >= 1 && k <= 32) {
      for (int j = 0; j < n - 1; ++j)
        vertical[j] = PairDissimilar(g[j], m[j], inside[j], g[j + 1], m[j + 1], inside[j + 1]);
    }
    if (k >= 2) {  // pixel x - 1: its left and right pairs, the pairs above and below
      for (int i = 0; i < HDS_SEED_ROWS; ++i) {
        bool seed = horizontalL[i + 1] || horizontal[i + 1] || verticalL[i] || verticalL[i + 1];
        bits[i] |= seed ? 1u << uint(k - 2) : 0u;
      }
    }
  }
  for (int i = 0; i < HDS_SEED_ROWS; ++i)
    if (y0 + i < size.y) imageStore(uSeedWords, ivec2(x0 / 32, y0 + i), uvec4(bits[i]));
}
