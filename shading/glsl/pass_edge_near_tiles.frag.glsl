// Edge field, exact method, step 2: a tile is near a seed when it or one of its 8 neighbours
// holds one. Tiles are at least uRadius wide, so every seed within uRadius of a pixel lies in
// its tile's 3×3 neighbourhood: a pixel of a tile not near any seed is beyond reach.
uniform sampler2D uTiles;

layout(location = 0) out float oNear;  // 1 = a seed within one tile

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uTiles, 0);
  float near = 0.0f;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      ivec2 q = t + ivec2(dx, dy);
      if (q.x >= 0 && q.y >= 0 && q.x < size.x && q.y < size.y)
        near = max(near, texelFetch(uTiles, q, 0).r);
    }
  oNear = near;
}
