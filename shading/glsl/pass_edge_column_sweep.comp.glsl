// Edge field, exact method, step 3 (the fast path): d_E = min over |dy| <= R of
// sqrt(rowDistance(y + dy)² + dy²), capped at R + 1, as pass_edge_columns.frag.glsl, but one
// invocation sweeps one column keeping the 2R + 1 squared row distances of its window: one read
// per pixel instead of 2R + 1. Rows outside the image count as R + 1 away (the cap, so the
// same result as skipping them).
layout(local_size_x = 8, local_size_y = 1, local_size_z = 1) in;

#define R HDS_EDGE_RADIUS
#define N (2 * R + 1)

uniform usampler2D uRowDistance;
uniform ivec4 uRect;  // x0, y0, x1, y1: the pixels to write
uniform int uHeight;  // rows of the image
layout(r32f, binding = 0) uniform writeonly image2D uDistance;  // d_E in pixels

float Squared(int x, int y) {
  if (y < 0 || y >= uHeight) return float((R + 1) * (R + 1));
  float h = float(texelFetch(uRowDistance, ivec2(x, y), 0).r);
  return h * h;
}

void main() {
  int x = uRect.x + int(gl_GlobalInvocationID.x);
  if (x >= uRect.z) return;
  float f[N];
#if N <= 31
  // Short windows: a shift register, f[j] is row y - R + j. The loops unroll (constant
  // indices, registers); about twice as fast as the ring below. Longer loops are not unrolled,
  // and Mesa 22.3's llvmpipe then shifts this array wrongly (EdgeFieldSweeps in
  // tests/features/feature5_test.cpp caught it).
  for (int j = 1; j < N; ++j) f[j] = Squared(x, uRect.y - R - 1 + j);
  for (int y = uRect.y; y < uRect.w; ++y) {
    for (int j = 0; j < N - 1; ++j) f[j] = f[j + 1];
    f[N - 1] = Squared(x, y + R);
    float best2 = 1.0e30f;
    for (int j = 0; j < N; ++j) best2 = min(best2, f[j] + float((j - R) * (j - R)));
    imageStore(uDistance, ivec2(x, y), vec4(min(sqrt(best2), float(R + 1))));
  }
#else
  // Long windows: a ring, row y' in slot (y' - uRect.y + R) % N.
  for (int j = 0; j < N - 1; ++j) f[j] = Squared(x, uRect.y - R + j);
  for (int y = uRect.y; y < uRect.w; ++y) {
    int base = (y - uRect.y) % N;  // the slot of row y - R
    f[(base + N - 1) % N] = Squared(x, y + R);
    float best2 = 1.0e30f;
    for (int j = 0; j < N; ++j) best2 = min(best2, f[(base + j) % N] + float((j - R) * (j - R)));
    imageStore(uDistance, ivec2(x, y), vec4(min(sqrt(best2), float(R + 1))));
  }
#endif
}
