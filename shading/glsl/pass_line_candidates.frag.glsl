// Ink lines, step 0: clears the seeds, and sets the stencil to 1 on the pixels that may have a
// line on their right or top edge (0 on those that certainly have none), so that the seeds
// step runs only on those. llvmpipe skips the blocks of a stencil-tested draw where no pixel
// passes: this cheap test spares the seeds step's work on the interior of surfaces and on the
// empty background. The stencil value is the shader's (no discard: llvmpipe runs a discarding
// shader to its end, and the seeds must be cleared everywhere anyway).
#extension GL_ARB_shader_stencil_export : require
#include "pass_line_gbuffer.glsl"

// The largest cos(creaseAngle) of the materials that draw creases (-2 when none does): a pair on
// one surface whose normals are closer than that is no line for any material.
uniform float uCreaseCos;

layout(location = 0) out vec4 oSeeds;  // no line edges (pass_line_seeds.frag.glsl fills them in)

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
  LineSample s = lineSampleAt(p);
  bool plain = plainPair(s, lineSampleAt(p + ivec2(1, 0))) &&
               plainPair(s, lineSampleAt(p + ivec2(0, 1)));
  oSeeds = vec4(0.0f);
  gl_FragStencilRefARB = plain ? 0 : 1;
}
