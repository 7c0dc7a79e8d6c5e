// The line passes' per-material LineStyle: column `material id` of uLineStyles, written by
// PackLineStyle (shading/line_style.cpp). The background (id -1) and unknown ids draw no lines.
#ifndef HDS_PASS_LINE_STYLE_GLSL
#define HDS_PASS_LINE_STYLE_GLSL

#include "hds_lines.glsl"

uniform sampler2D uLineStyles;  // RGBA32F, kLineStyleTexels rows × (1 + material slots)

LineStyle lineStyleOf(float materialId) {
  LineStyle s;
  int column = int(materialId);
  if (materialId < 0.0f || column >= textureSize(uLineStyles, 0).x) {
    s.types = 0;  // no lines, and values that draw nothing when used anyway
    s.width = 0.0f;
    s.opacity = 0.0f;
    s.creaseCos = 1.0f;
    s.color = vec3(0.0f);
    s.toneColor = false;
    s.depthCurve.count = 0;
    s.lightCurve.count = 0;
    return s;
  }
  vec4 t0 = texelFetch(uLineStyles, ivec2(column, 0), 0);
  vec4 t1 = texelFetch(uLineStyles, ivec2(column, 1), 0);
  vec4 t2 = texelFetch(uLineStyles, ivec2(column, 2), 0);
  vec4 t3 = texelFetch(uLineStyles, ivec2(column, 3), 0);
  vec4 t4 = texelFetch(uLineStyles, ivec2(column, 4), 0);
  vec4 t5 = texelFetch(uLineStyles, ivec2(column, 5), 0);
  s.types = int(t0.x);
  s.width = t0.y;
  s.opacity = t0.z;
  s.creaseCos = t0.w;
  s.color = t1.rgb;
  s.toneColor = t1.a > 0.5f;
  s.depthCurve.points[0] = t2.xy;
  s.depthCurve.points[1] = t2.zw;
  s.depthCurve.points[2] = t3.xy;
  s.depthCurve.count = int(t3.z);
  s.lightCurve.points[0] = t4.xy;
  s.lightCurve.points[1] = t4.zw;
  s.lightCurve.points[2] = t5.xy;
  s.lightCurve.count = int(t5.z);
  return s;
}

#endif
