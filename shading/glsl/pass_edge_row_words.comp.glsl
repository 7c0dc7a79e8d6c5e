// Edge field, exact method, step 2 (the fast path): per pixel the horizontal distance to the
// nearest seed in its row within HDS_EDGE_RADIUS, from the seed words by bit search (findLSB /
// findMSB) instead of a texel per step. One invocation sweeps one row, keeping the words within
// reach in registers: a read per 32 pixels.
layout(local_size_x = 8, local_size_y = 1, local_size_z = 1) in;

#define R HDS_EDGE_RADIUS
#define NR ((R + 31) / 32)  // words on each side a seed within R can lie in
#define FAR (R + 1)

uniform usampler2D uSeedWords;
uniform ivec4 uRect;  // x0, y0, x1, y1: the pixels to write
layout(r16ui, binding = 0) uniform writeonly uimage2D uRowDistance;  // FAR = none in reach

uint Word(int w, int y) {
  return w >= 0 && w < textureSize(uSeedWords, 0).x ? texelFetch(uSeedWords, ivec2(w, y), 0).r
                                                     : 0u;
}

void main() {
  int y = uRect.y + int(gl_GlobalInvocationID.x);
  if (y >= uRect.w) return;
  int firstWord = uRect.x / 32, lastWord = (uRect.z - 1) / 32;
  uint words[2 * NR + 1];  // words[NR] holds the pixel's own word
  for (int k = 1; k <= 2 * NR; ++k) words[k] = Word(firstWord - NR - 1 + k, y);
  for (int w = firstWord; w <= lastWord; ++w) {
    for (int k = 0; k < 2 * NR; ++k) words[k] = words[k + 1];
    words[2 * NR] = Word(w + NR, y);
    for (int b = 0; b < 32; ++b) {
      int x = w * 32 + b;  // the same in every invocation
      if (x < uRect.x || x >= uRect.z) continue;
      uint right = words[NR] >> uint(b), left = words[NR] << uint(31 - b);
      int d = FAR;
      if (right != 0u) d = min(d, findLSB(right));
      if (left != 0u) d = min(d, 31 - findMSB(left));
      for (int k = 1; k <= NR; ++k) {
        if (words[NR + k] != 0u) d = min(d, 32 * k - b + findLSB(words[NR + k]));
        if (words[NR - k] != 0u) d = min(d, 32 * k + b - findMSB(words[NR - k]));
      }
      imageStore(uRowDistance, ivec2(x, y), uvec4(uint(d)));
    }
  }
}
