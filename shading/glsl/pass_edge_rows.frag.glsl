// Edge field, exact method, the plain reference step 2: per pixel the horizontal distance to
// the nearest seed in its row, searched only as far as the field is wide (beyond it E = 0
// anyway). pass_edge_row_words.comp.glsl is the fast path it checks.
uniform sampler2D uSeeds;
uniform int uRadius;  // ceil(field width in pixels)

layout(location = 0) out float oRowDistance;  // pixels; uRadius + 1 = none in reach

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int width = textureSize(uSeeds, 0).x;
  float found = float(uRadius + 1);
  for (int dx = 0; dx <= uRadius; ++dx) {
    bool right = p.x + dx < width && texelFetch(uSeeds, ivec2(p.x + dx, p.y), 0).r > 0.5f;
    bool left = p.x - dx >= 0 && texelFetch(uSeeds, ivec2(p.x - dx, p.y), 0).r > 0.5f;
    if (right || left) {
      found = float(dx);
      break;
    }
  }
  oRowDistance = found;
}
