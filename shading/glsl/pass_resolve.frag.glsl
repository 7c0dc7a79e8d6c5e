// Supersampling resolve: the box filter over each output pixel's N×N color samples; the AOVs
// (HDS_AOVS) take the sample nearest the pixel center, since averaged depths or ids mean nothing;
// the lines AOV (HDS_LINES_AOV) averages its coverage.
#include "hds_math.glsl"

uniform sampler2D uColor;
uniform int uFactor;

layout(location = 0) out vec4 oColor;
#ifdef HDS_AOVS
uniform sampler2D uNormal;
uniform sampler2D uPosition;
uniform sampler2D uId;
layout(location = 1) out vec4 oNormal;
layout(location = 2) out vec4 oPosition;
layout(location = 3) out float oId;
#endif
#ifdef HDS_LINES_AOV
uniform sampler2D uLines;
layout(location = HDS_LINES_LOCATION) out vec4 oLines;
#endif

void main() {
  ivec2 base = ivec2(gl_FragCoord.xy) * uFactor;
  vec4 sum = vec4(0.0f);
  for (int y = 0; y < uFactor; ++y)
    for (int x = 0; x < uFactor; ++x) sum += texelFetch(uColor, base + ivec2(x, y), 0);
  oColor = finiteOrZero(sum / float(uFactor * uFactor));
#ifdef HDS_AOVS
  ivec2 center = base + ivec2(uFactor / 2);
  oNormal = texelFetch(uNormal, center, 0);
  oPosition = texelFetch(uPosition, center, 0);
  oId = texelFetch(uId, center, 0).r;
#endif
#ifdef HDS_LINES_AOV
  // Coverage is averaged like colour; the type is the most covered sample's.
  vec2 lines = vec2(0.0f);
  float most = 0.0f;
  for (int y = 0; y < uFactor; ++y)
    for (int x = 0; x < uFactor; ++x) {
      vec2 s = texelFetch(uLines, base + ivec2(x, y), 0).rg;
      lines.x += s.x;
      if (s.x > most) {
        most = s.x;
        lines.y = s.y;
      }
    }
  oLines = vec4(lines.x / float(uFactor * uFactor), lines.y, 0.0f, 0.0f);
#endif
}
