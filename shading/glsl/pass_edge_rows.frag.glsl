// Edge field, exact method, step 3: per pixel the horizontal distance to the nearest seed in
// its row, searched only as far as the field is wide (beyond it E = 0 anyway), and not at all
// in tiles no seed is near (the loop bound, not a branch: llvmpipe leaves a loop once no lane
// runs it, but runs both sides of a divergent branch).
uniform sampler2D uSeeds;
uniform sampler2D uNearTiles;  // 1 = a seed within uRadius of this tile's pixels may exist
uniform int uTileSize;         // >= uRadius
uniform int uRadius;           // ceil(field width in pixels)

layout(location = 0) out float oRowDistance;  // pixels; uRadius + 1 = none in reach

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int width = textureSize(uSeeds, 0).x;
  float found = float(uRadius + 1);
  int reach = texelFetch(uNearTiles, p / uTileSize, 0).r > 0.5f ? uRadius : -1;
  for (int dx = 0; dx <= reach; ++dx) {
    bool right = p.x + dx < width && texelFetch(uSeeds, ivec2(p.x + dx, p.y), 0).r > 0.5f;
    bool left = p.x - dx >= 0 && texelFetch(uSeeds, ivec2(p.x - dx, p.y), 0).r > 0.5f;
    if (right || left) {
      found = float(dx);
      break;
    }
  }
  oRowDistance = found;
}
