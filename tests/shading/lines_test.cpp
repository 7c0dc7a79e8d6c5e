// The ink line formulas (shading/glsl/hds_lines.glsl) and the inputs:lines:* reader.
#include <gtest/gtest.h>

#include "shading/glsl_cpp.h"
#include "shading/line_style.h"

namespace hds {
namespace {

using sl::LineSample;

LineSample At(float depth, glm::vec3 normal = glm::vec3(0, 0, 1), float material = 1,
              float prim = 1) {
  return LineSample{depth, normal, material, prim};
}
const LineSample kBackground = At(0.0f, glm::vec3(0, 0, 1), -1, 0);

TEST(LineFormulas, CoverageAcrossAGridLineSumsToItsWidth) {
  for (float width : {0.25f, 0.5f, 1.0f, 1.7f, 2.0f, 3.0f, 6.4f}) {
    float sum = 0.0f;  // pixel centres at half-integer distances on both sides of the line
    for (int i = 0; i < 10; ++i) sum += 2.0f * sl::hdsLineCoverage(i + 0.5f, width);
    EXPECT_NEAR(sum, width, 1e-5f) << width;
  }
  EXPECT_EQ(sl::hdsLineCoverage(0.0f, 0.5f), 0.5f);  // a thin line through a pixel's centre
  EXPECT_EQ(sl::hdsLineCoverage(3.0f, 4.0f), 0.0f);
  EXPECT_EQ(sl::hdsLineCoverage(0.5f, -1.0f), 0.0f);
}

TEST(LineFormulas, WidthCurvesAreLinearBetweenPointsAndFlatBeyond) {
  sl::LineCurve none{};
  EXPECT_EQ(sl::hdsLineCurve(none, 42.0f), 1.0f);
  sl::LineCurve c{};
  c.points[0] = glm::vec2(1, 2);
  c.points[1] = glm::vec2(3, 1);
  c.points[2] = glm::vec2(5, 0);
  c.count = 3;
  EXPECT_EQ(sl::hdsLineCurve(c, 0.0f), 2.0f);
  EXPECT_EQ(sl::hdsLineCurve(c, 2.0f), 1.5f);
  EXPECT_EQ(sl::hdsLineCurve(c, 4.0f), 0.5f);
  EXPECT_EQ(sl::hdsLineCurve(c, 9.0f), 0.0f);
  c.count = 2;
  EXPECT_EQ(sl::hdsLineCurve(c, 9.0f), 1.0f);
}

TEST(LineFormulas, RelationsOfNeighbouringSamples) {
  const bool ortho = false;
  // Nothing between two background pixels; an outline owned by the surface against it.
  EXPECT_EQ(sl::hdsLineRelation(kBackground, kBackground, kBackground, kBackground, ortho).type,
            sl::HDS_LINE_NONE);
  sl::LineRelation r = sl::hdsLineRelation(kBackground, kBackground, At(5), At(5), ortho);
  EXPECT_EQ(r.type, sl::HDS_LINE_OUTLINE);
  EXPECT_TRUE(r.nearB);
  // A surface in front of another far behind it: an outline, owned by the near one.
  r = sl::hdsLineRelation(At(9), At(9), At(5, glm::vec3(0, 0, 1), 1, 2), At(5, {0, 0, 1}, 1, 2),
                          ortho);
  EXPECT_EQ(r.type, sl::HDS_LINE_OUTLINE);
  EXPECT_TRUE(r.nearB);
  // A steep plane: depth grows fast across pixels but the plane continues, so no outline.
  r = sl::hdsLineRelation(At(5.0f), At(5.5f), At(1.0f / (2.0f / 5.5f - 1.0f / 5.0f)), At(20.0f),
                          ortho);
  EXPECT_EQ(r.type, sl::HDS_LINE_CREASE);  // one surface: the crease angle decides
  EXPECT_NEAR(r.normalCos, 1.0f, 1e-6f);
  // One prim, two materials: a material line. Two prims: object or intersection.
  EXPECT_EQ(sl::hdsLineRelation(At(5), At(5), At(5, {0, 0, 1}, 2), At(5, {0, 0, 1}, 2), ortho).type,
            sl::HDS_LINE_MATERIAL);
  EXPECT_EQ(
      sl::hdsLineRelation(At(5), At(5), At(5, {0, 0, 1}, 1, 2), At(5, {0, 0, 1}, 1, 2), ortho).type,
      sl::HDS_LINE_OBJECT);
  // Two prims crossing: a's depth grows to the right, b's falls; each goes on behind the other.
  r = sl::hdsLineRelation(At(4.99f), At(5.0f), At(5.0f, {0, 0, 1}, 1, 2),
                          At(4.99f, {0, 0, 1}, 1, 2), true);
  EXPECT_EQ(r.type, sl::HDS_LINE_INTERSECTION);
}

TEST(LineStyle, ReadsTypesWidthColourAndCurves) {
  ShaderNode n;
  n.path = "/Looks/Ink/Shader";
  n.inputs["lines:outline"] = Value::Numbers("bool", {1}, false);
  n.inputs["lines:intersection"] = Value::Numbers("bool", {1}, false);
  n.inputs["lines:width"] = Value::Numbers("float", {3}, false);
  n.inputs["lines:color"] = Value::Numbers("color3f", {1, 0, 0}, false);
  n.inputs["lines:colorMode"] = Value::Text("token", "tone");
  n.inputs["lines:creaseAngle"] = Value::Numbers("float", {60}, false);
  n.inputs["lines:widthByDepth"] = Value::Numbers("float2", {10, 0.5, 1, 1}, true);
  Diagnostics diag;
  sl::LineStyle s = ReadLineStyle(n, diag);
  ASSERT_EQ(diag.All().size(), 1u);  // the unsorted curve, sorted
  EXPECT_NE(diag.All()[0].message.find("not sorted"), std::string::npos);
  EXPECT_TRUE(sl::hdsDrawsLine(s, sl::HDS_LINE_OUTLINE));
  EXPECT_TRUE(sl::hdsDrawsLine(s, sl::HDS_LINE_INTERSECTION));
  EXPECT_FALSE(sl::hdsDrawsLine(s, sl::HDS_LINE_CREASE));
  EXPECT_EQ(s.width, 3.0f);
  EXPECT_TRUE(s.toneColor);
  EXPECT_NEAR(s.creaseCos, 0.5f, 1e-6f);
  ASSERT_EQ(s.depthCurve.count, 2);
  EXPECT_EQ(s.depthCurve.points[0], glm::vec2(1, 1));
  EXPECT_EQ(MaxWidthScale(s), 1.0f);
  // 1080 lines: the width as given; 540: half, at depth 10 half again.
  EXPECT_EQ(sl::hdsLineWidthPixels(s, 1.0f, 1.0f, 1080.0f), 3.0f);
  EXPECT_EQ(sl::hdsLineWidthPixels(s, 10.0f, 1.0f, 540.0f), 0.75f);
}

TEST(LineStyle, OutOfRangeInputsAreWarningsAndClamped) {
  ShaderNode n;
  n.path = "/Looks/Ink/Shader";
  n.inputs["lines:outline"] = Value::Numbers("bool", {1}, false);
  n.inputs["lines:width"] = Value::Numbers("float", {-2}, false);
  n.inputs["lines:opacity"] = Value::Numbers("float", {3}, false);
  n.inputs["lines:widthByLight"] = Value::Numbers("float2", {0, 1, 1, 1, 2, 1, 3, 1}, true);
  Diagnostics diag;
  sl::LineStyle s = ReadLineStyle(n, diag);
  EXPECT_EQ(diag.All().size(), 3u);
  EXPECT_EQ(s.types, 0) << "a width of 0 draws no lines";
  EXPECT_EQ(s.opacity, 1.0f);
  EXPECT_EQ(s.lightCurve.count, 3);
  for (const auto& d : diag.All()) EXPECT_EQ(d.where.prim, "/Looks/Ink/Shader");
}

}  // namespace
}  // namespace hds
