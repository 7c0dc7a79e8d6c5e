// Edge field, the thesis's sparse method (5.6.1): M samples on a golden-angle spiral inside the
// field width; d_E is the distance of the nearest sample dissimilar to this pixel (Eq. 5.9).
// Each material turns d_E into E with its own width (Eq. 5.10).
#include "hds_edge.glsl"

uniform sampler2D uGeometry;
uniform sampler2D uMaterial;
uniform EdgeThresholds uThresholds;
uniform int uSamples;
uniform float uWidthPixels;

layout(location = 0) out float oDistance;  // d_E in pixels, width + 1 = none found

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(uGeometry, 0);
  vec4 g = texelFetch(uGeometry, p, 0);
  float m = texelFetch(uMaterial, p, 0).r;
  float nearest = uWidthPixels + 1.0f;
  // Only drawn pixels read d_E: background pixels take no samples (most of a frame).
  if (m < 0.0f) {
    oDistance = nearest;
    return;
  }
  float depthA = g.w > 0.0f ? g.w : 1.0e30f;
  const float goldenAngle = 2.39996323f;
  for (int i = 0; i < uSamples; ++i) {
    // Radii sqrt-spaced from 1 pixel to the width: uniform area density.
    float r = max(1.0f, uWidthPixels * sqrt((float(i) + 0.5f) / float(uSamples)));
    float a = goldenAngle * float(i);
    ivec2 q = p + ivec2(round(r * vec2(cos(a), sin(a))));
    if (q.x < 0 || q.y < 0 || q.x >= size.x || q.y >= size.y) continue;
    vec4 gq = texelFetch(uGeometry, q, 0);
    float mq = texelFetch(uMaterial, q, 0).r;
    float depthB = gq.w > 0.0f ? gq.w : 1.0e30f;
    if (hdsIsDissimilar(hdsPropertyDistance(depthA, g.xyz, m, depthB, gq.xyz, mq, uThresholds)))
      nearest = min(nearest, length(vec2(q - p)));
  }
  oDistance = nearest;
}
