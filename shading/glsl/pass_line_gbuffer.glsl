// The ink line steps' view of the g-buffer: one LineSample per pixel (hds_lines.glsl).
#ifndef HDS_PASS_LINE_GBUFFER_GLSL
#define HDS_PASS_LINE_GBUFFER_GLSL

#include "hds_lines.glsl"

uniform sampler2D uGeometry;  // xyz: view-space normal, w: view depth (0 = background)
uniform sampler2D uIds;       // r: material id (-1 = background), g: prim id

// The sample at pixel q; outside the image, background (no slope to follow; the seeds step
// draws no line along the border).
LineSample lineSampleAt(ivec2 q) {
  LineSample s;
  ivec2 size = textureSize(uGeometry, 0);
  if (q.x < 0 || q.y < 0 || q.x >= size.x || q.y >= size.y) {
    s.depth = 0.0f;
    s.normal = vec3(0.0f, 0.0f, 1.0f);
    s.material = -1.0f;
    s.prim = 0.0f;
    return s;
  }
  vec4 g = texelFetch(uGeometry, q, 0);
  vec2 ids = texelFetch(uIds, q, 0).rg;
  s.depth = g.w;
  s.normal = g.xyz;
  s.material = ids.x;
  s.prim = ids.y;
  return s;
}

#endif
