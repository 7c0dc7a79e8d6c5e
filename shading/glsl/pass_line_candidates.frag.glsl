// Ink lines, step 0: clears the seeds, and sets the stencil to 1 on the pixels that may have a
// line on their right or top edge (0 on those that certainly have none), so that the seeds
// step runs only on those. llvmpipe skips the blocks of a stencil-tested draw where no pixel
// passes: this cheap test spares the seeds step's work on the interior of surfaces and on the
// empty background. The stencil value is the shader's (no discard: llvmpipe runs a discarding
// shader to its end, and the seeds must be cleared everywhere anyway).
#extension GL_ARB_shader_stencil_export : require
#include "hds_lines.glsl"

uniform sampler2D uGeometry;  // xyz: view-space normal, w: view depth (0 = background)
uniform sampler2D uIds;       // r: material id (-1 = background), g: prim id
// The largest cos(creaseAngle) of the materials that draw creases (-2 when none does): a pair on
// one surface whose normals are closer than that is no line for any material.
uniform float uCreaseCos;

layout(location = 0) out vec4 oSeeds;  // no line edges (pass_line_seeds.frag.glsl fills them in)

LineSample sampleAt(ivec2 q) {
  LineSample s;
  ivec2 size = textureSize(uGeometry, 0);
  q = min(q, size - 1);  // past the border: no line (the seeds step says so too)
  vec4 g = texelFetch(uGeometry, q, 0);
  s.depth = g.w;
  s.normal = g.xyz;
  vec2 ids = texelFetch(uIds, q, 0).rg;
  s.material = ids.x;
  s.prim = ids.y;
  return s;
}

// Certainly no line between a and its neighbour b: both background, or one surface with depths
// within the gap and normals closer than any crease angle.
bool plainPair(LineSample a, LineSample b) {
  if (hdsIsBackground(a) && hdsIsBackground(b)) return true;
  return !hdsIsBackground(a) && !hdsIsBackground(b) && hdsSameSurface(a, b) &&
         abs(a.depth - b.depth) <= HDS_LINE_DEPTH_GAP * min(a.depth, b.depth) &&
         dot(a.normal, b.normal) >= uCreaseCos;
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  LineSample s = sampleAt(p);
  bool plain = plainPair(s, sampleAt(p + ivec2(1, 0))) && plainPair(s, sampleAt(p + ivec2(0, 1)));
  oSeeds = vec4(0.0f);
  gl_FragStencilRefARB = plain ? 0 : 1;
}
