// Ink lines, between the steps: one texel per uTile × uTile pixels, 1 when a line edge
// (pass_line_seeds.frag.glsl) lies within reach of the tile. HDS_LINE_MARK: the other use, at
// full resolution, setting the stencil the lines step runs under: 2 on the pixels of tiles a line
// reaches, 0 elsewhere.
#ifdef HDS_LINE_MARK
#extension GL_ARB_shader_stencil_export : require
#endif
uniform int uTile;  // pixels per tile side

#ifdef HDS_LINE_MARK
uniform sampler2D uTiles;

void main() {
  gl_FragStencilRefARB = texelFetch(uTiles, ivec2(gl_FragCoord.xy) / uTile, 0).r > 0.0f ? 2 : 0;
}
#else
uniform sampler2D uSeeds;
uniform int uReach;  // pixels

layout(location = 0) out float oNear;

void main() {
  ivec2 size = textureSize(uSeeds, 0);
  ivec2 lo = max(ivec2(gl_FragCoord.xy) * uTile - uReach - 1, ivec2(0));
  ivec2 hi = min(ivec2(gl_FragCoord.xy) * uTile + uTile + uReach, size);
  float near = 0.0f;
  for (int y = lo.y; y < hi.y; ++y)
    for (int x = lo.x; x < hi.x; ++x) {
      vec4 s = texelFetch(uSeeds, ivec2(x, y), 0);
      near = max(near, max(s.x, s.z));
    }
  oNear = near > 0.0f ? 1.0f : 0.0f;
}
#endif
