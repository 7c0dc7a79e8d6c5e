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

// Keeps the line edge between q and q + step (a seed's code and width) when it covers the pixel
// centred at `centre` more than the best so far.
void consider(vec2 centre, ivec2 q, ivec2 step, float code, float width, inout float best,
              inout int bestCode, inout ivec2 edgePixel, inout ivec2 edgeStep) {
  if (!(code > 0.0f)) return;
  // The edge's midpoint: q's centre moved half a pixel along `step`.
  float c = hdsLineCoverage(length(centre - (vec2(q) + 0.5f + 0.5f * vec2(step))), width);
  if (c > best) {
    best = c;
    bestCode = int(code);
    edgePixel = q;
    edgeStep = step;
  }
}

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
      consider(centre, q, ivec2(1, 0), s.x, s.y, best, code, edgePixel, edgeStep);
      consider(centre, q, ivec2(0, 1), s.z, s.w, best, code, edgePixel, edgeStep);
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
