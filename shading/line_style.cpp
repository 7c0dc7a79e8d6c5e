#include "shading/line_style.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "shading/shader_inputs.h"

namespace hds {
namespace {

constexpr const char* kTypeInputs[] = {
    "", "lines:outline", "lines:crease", "lines:material", "lines:object", "lines:intersection"};

sl::LineCurve ReadCurve(const ShaderNode& node, const std::string& name, Diagnostics& diag) {
  std::vector<glm::vec2> points = Float2Array(node, name, {});
  const size_t authored = points.size();
  points.erase(
      std::remove_if(points.begin(), points.end(),
                     [](glm::vec2 p) { return !std::isfinite(p.x) || !std::isfinite(p.y); }),
      points.end());
  if (points.size() != authored)
    diag.Warning(Where(node), "inputs:" + name + " holds a non-finite point; it is dropped");
  if (points.size() > 3) {
    diag.Warning(Where(node), "inputs:" + name + " has " + std::to_string(points.size()) +
                                  " points; a width curve has at most 3, the first 3 are used");
    points.resize(3);
  }
  auto byX = [](glm::vec2 a, glm::vec2 b) { return a.x < b.x; };
  if (!std::is_sorted(points.begin(), points.end(), byX)) {
    diag.Warning(Where(node), "inputs:" + name + " is not sorted by its first value; sorting it");
    std::stable_sort(points.begin(), points.end(), byX);
  }
  sl::LineCurve curve{};
  curve.count = int(points.size());
  for (size_t i = 0; i < points.size(); ++i) curve.points[i] = points[i];
  return curve;
}

float MaxScale(const sl::LineCurve& curve) {
  float scale = curve.count > 0 ? 0.0f : 1.0f;
  for (int i = 0; i < curve.count; ++i) scale = std::max(scale, curve.points[i].y);
  return scale;
}

}  // namespace

sl::LineStyle ReadLineStyle(const ShaderNode& node, Diagnostics& diag) {
  sl::LineStyle style{};
  for (int type = sl::HDS_LINE_OUTLINE; type <= sl::HDS_LINE_INTERSECTION; ++type)
    if (Bool(node, kTypeInputs[type], false)) style.types |= 1 << type;
  style.width = Float(node, "lines:width", 2.0f);
  if (!(style.width >= 0.0f) || !std::isfinite(style.width)) {
    diag.Warning(Where(node), "inputs:lines:width must be a finite width >= 0; drawing none");
    style.width = 0.0f;
  }
  style.opacity = Float(node, "lines:opacity", 1.0f);
  if (!(style.opacity >= 0.0f && style.opacity <= 1.0f)) {
    diag.Warning(Where(node), "inputs:lines:opacity must lie in [0, 1]; clamping");
    style.opacity = std::isfinite(style.opacity) ? std::clamp(style.opacity, 0.0f, 1.0f) : 1.0f;
  }
  float crease = Float(node, "lines:creaseAngle", 45.0f);
  if (!(crease >= 0.0f && crease <= 180.0f)) {
    diag.Warning(Where(node), "inputs:lines:creaseAngle must lie in [0, 180] degrees; clamping");
    crease = std::isfinite(crease) ? std::clamp(crease, 0.0f, 180.0f) : 45.0f;
  }
  style.creaseCos = std::cos(glm::radians(crease));
  style.color = Color(node, "lines:color", glm::vec3(0.0f));
  style.toneColor = CheckedToken(node, "lines:colorMode", {"constant", "tone"}, diag) == "tone";
  style.depthCurve = ReadCurve(node, "lines:widthByDepth", diag);
  style.lightCurve = ReadCurve(node, "lines:widthByLight", diag);
  if (style.width == 0.0f) style.types = 0;
  return style;
}

float MaxWidthScale(const sl::LineStyle& style) {
  return MaxScale(style.depthCurve) * MaxScale(style.lightCurve);
}

void PackLineStyle(const sl::LineStyle& s, glm::vec4 t[kLineStyleTexels]) {
  t[0] = glm::vec4(float(s.types), s.width, s.opacity, s.creaseCos);
  t[1] = glm::vec4(s.color, s.toneColor ? 1.0f : 0.0f);
  t[2] = glm::vec4(s.depthCurve.points[0], s.depthCurve.points[1]);
  t[3] = glm::vec4(s.depthCurve.points[2], float(s.depthCurve.count), 0.0f);
  t[4] = glm::vec4(s.lightCurve.points[0], s.lightCurve.points[1]);
  t[5] = glm::vec4(s.lightCurve.points[2], float(s.lightCurve.count), 0.0f);
}

}  // namespace hds
