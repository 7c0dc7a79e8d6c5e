// Ink lines, step 1: for each pixel the lines on its right and top pixel edges (hds_lines.glsl),
// each with the width its owner draws it at. The owner is the nearer surface for outlines and
// creases; for the depth-continuous types it is a side whose material draws that type, the
// nearer one first. Widths are in pixels at the render target's resolution. Runs only on the
// candidates of pass_line_candidates.frag.glsl (the stencil).
#include "hds_lighting.glsl"
#include "pass_line_gbuffer.glsl"
#include "pass_line_style.glsl"

uniform mat4 uProjection;
uniform mat3 uWorldFromView;  // the view's rotation back to eye-relative world space
uniform int uOrthographic;
uniform float uImageHeight;
uniform ShadingLight uLights[8];
uniform int uLightCount;

// x: right edge (type + 8 when the right pixel owns it, 0 = none), y: its width;
// z, w: the same for the top edge.
layout(location = 0) out vec4 oSeeds;

// The view-space point at pixel q seen at view depth `depth`: the pixel's ray through the
// projection (x and y are linear in view z for a perspective camera, constant for an
// orthographic one).
vec3 viewPosition(ivec2 q, float depth) {
  vec2 ndc = (vec2(q) + 0.5f) / vec2(textureSize(uGeometry, 0)) * 2.0f - 1.0f;
  float z = -depth;
  if (uOrthographic != 0) {
    return vec3((ndc.x - uProjection[3][0]) / uProjection[0][0],
                (ndc.y - uProjection[3][1]) / uProjection[1][1], z);
  }
  // clip = P (x, y, z, 1) with clip.w = -z: ndc.x = (P00 x + P20 z) / -z.
  return vec3((ndc.x * -z - uProjection[2][0] * z) / uProjection[0][0],
              (ndc.y * -z - uProjection[2][1] * z) / uProjection[1][1], z);
}

// The brightest light's L·N at pixel q (1 without lights).
float lightTerm(ivec2 q, LineSample s) {
  if (uLightCount == 0) return 1.0f;
  vec3 P = uWorldFromView * viewPosition(q, s.depth);
  vec3 N = safeNormalize(uWorldFromView * s.normal, vec3(0.0f, 0.0f, 1.0f));
  float best = -1.0f;
  for (int i = 0; i < uLightCount; ++i) best = max(best, dot(hdsLightVector(uLights[i], P, N), N));
  return best;
}

// The line between pixel a and its neighbour b = a + step.
vec2 edgeSeed(ivec2 a, ivec2 step) {
  ivec2 size = textureSize(uGeometry, 0);
  ivec2 b = a + step;
  if (b.x >= size.x || b.y >= size.y) return vec2(0.0f);  // no line along the image border
  LineSample sa = lineSampleAt(a);
  LineSample sb = lineSampleAt(a + step);
  LineRelation r =
      hdsLineRelation(lineSampleAt(a - step), sa, sb, lineSampleAt(a + 2 * step), uOrthographic != 0);
  if (r.type == HDS_LINE_NONE) return vec2(0.0f);
  bool ownerB = r.nearB;
  LineStyle style = lineStyleOf(ownerB ? sb.material : sa.material);
  if (r.type == HDS_LINE_CREASE) {
    if (!hdsDrawsLine(style, HDS_LINE_CREASE) || !(r.normalCos < style.creaseCos))
      return vec2(0.0f);
  } else if (!hdsDrawsLine(style, r.type)) {
    if (r.type == HDS_LINE_OUTLINE) return vec2(0.0f);  // the far side owns no outline
    ownerB = !ownerB;
    style = lineStyleOf(ownerB ? sb.material : sa.material);
    if (!hdsDrawsLine(style, r.type)) return vec2(0.0f);
  }
  ivec2 owner = ownerB ? a + step : a;
  LineSample so = ownerB ? sb : sa;
  float width = hdsLineWidthPixels(style, so.depth, lightTerm(owner, so), uImageHeight);
  if (!(width > 0.0f)) return vec2(0.0f);
  return vec2(float(r.type + (ownerB ? 8 : 0)), width);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  oSeeds = vec4(edgeSeed(p, ivec2(1, 0)), edgeSeed(p, ivec2(0, 1)));
}
