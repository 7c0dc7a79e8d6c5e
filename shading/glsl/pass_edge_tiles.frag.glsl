// Edge field, exact method, step 2: one texel per uTileSize² pixels, 1 where the tile holds a
// seed. The row and column steps skip the pixels with no seed in reach (most of a frame).
uniform sampler2D uSeeds;
uniform int uTileSize;

layout(location = 0) out float oHasSeed;  // 1 = a seed in this tile

void main() {
  ivec2 origin = ivec2(gl_FragCoord.xy) * uTileSize;
  ivec2 size = textureSize(uSeeds, 0);
  float found = 0.0f;
  for (int i = 0; i < uTileSize * uTileSize; ++i) {
    ivec2 q = origin + ivec2(i % uTileSize, i / uTileSize);
    if (q.x < size.x && q.y < size.y && texelFetch(uSeeds, q, 0).r > 0.5f) {
      found = 1.0f;
      break;
    }
  }
  oHasSeed = found;
}
