// Ink lines, step 2: each pixel takes the line edge (pass_line_seeds.frag.glsl) within reach that
// covers it most (hdsLineCoverage of its distance to the edge's midpoint) and draws that line's
// colour over the shaded colour: the owner's constant colour, or its colour times the owner's
// shaded colour (inputs:lines:colorMode = "tone"). Writes location 1 (the colour with the ink)
// and, HDS_LINES_AOV, location 2 (the lines AOV: coverage, type). Runs only on the tiles a line
// reaches (the stencil of pass_line_tiles.frag.glsl).
#include "pass_line_style.glsl"

uniform sampler2D uSeeds;
uniform sampler2D uIds;          // r: material id of each pixel
uniform sampler2D uColorSource;  // the shaded colour
uniform int uReach;              // pixels: ceil(half the widest line)

layout(location = 1) out vec4 oColor;
#ifdef HDS_LINES_AOV
layout(location = 2) out vec4 oLines;  // r: coverage, g: line type
#endif

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uSeeds, 0);
  vec2 centre = vec2(p) + 0.5f;
  float best = 0.0f;
  int code = 0;
  ivec2 edgePixel = p;
  ivec2 edgeStep = ivec2(0);
  for (int dy = -uReach; dy <= uReach; ++dy) {
    for (int dx = -uReach; dx <= uReach; ++dx) {
      ivec2 q = p + ivec2(dx, dy);
      if (q.x < 0 || q.y < 0 || q.x >= size.x || q.y >= size.y) continue;
      vec4 s = texelFetch(uSeeds, q, 0);
      if (s.x > 0.0f) {  // the edge between q and q + (1, 0)
        float c = hdsLineCoverage(length(centre - vec2(q) - vec2(1.0f, 0.5f)), s.y);
        if (c > best) {
          best = c;
          code = int(s.x);
          edgePixel = q;
          edgeStep = ivec2(1, 0);
        }
      }
      if (s.z > 0.0f) {  // the edge between q and q + (0, 1)
        float c = hdsLineCoverage(length(centre - vec2(q) - vec2(0.5f, 1.0f)), s.w);
        if (c > best) {
          best = c;
          code = int(s.z);
          edgePixel = q;
          edgeStep = ivec2(0, 1);
        }
      }
    }
  }
  // No discard: llvmpipe tests the stencil before shading only for shaders that cannot discard.
  // A pixel no line covers keeps its colour (best = 0).
  ivec2 owner = code >= 8 ? edgePixel + edgeStep : edgePixel;
  LineStyle style = lineStyleOf(texelFetch(uIds, owner, 0).r);
  vec3 ink = style.toneColor ? style.color * texelFetch(uColorSource, owner, 0).rgb : style.color;
  oColor = mix(texelFetch(uColorSource, p, 0), vec4(ink, 1.0f), best * style.opacity);
#ifdef HDS_LINES_AOV
  oLines = vec4(best, float(code & 7), 0.0f, 0.0f);
#endif
}
