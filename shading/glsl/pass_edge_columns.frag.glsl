// Edge field, exact method, the plain reference step 3: the Euclidean distance to the nearest
// seed is the minimum over the column of sqrt(rowDistance² + dy²) (a separable exact distance
// transform, windowed to the field width). Each material turns d_E into E with its own width
// (Eq. 5.10). pass_edge_column_sweep.comp.glsl is the fast path it checks.
uniform sampler2D uRowDistance;
uniform int uRadius;

layout(location = 0) out float oDistance;  // d_E in pixels, uRadius + 1 = beyond reach

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int height = textureSize(uRowDistance, 0).y;
  float best2 = 1.0e30f;
  for (int dy = -uRadius; dy <= uRadius; ++dy) {
    int y = p.y + dy;
    if (y < 0 || y >= height) continue;
    float h = texelFetch(uRowDistance, ivec2(p.x, y), 0).r;
    best2 = min(best2, h * h + float(dy * dy));
  }
  oDistance = min(sqrt(best2), float(uRadius + 1));
}
