#include <gtest/gtest.h>
#include <shading/stroke.h>

namespace hds {
namespace {

std::string FirstError(const Diagnostics& diags) {
  return diags.Errors().empty() ? "" : diags.Errors()[0].Format();
}

TEST(StrokeJson, ParsesBothCenterlineKinds) {
  const std::string text = R"({"strokes": [
    {"mesh": "/World/Head", "frame": 12, "brush": "boundary", "mode": "dark", "target": "specular",
     "radius": 0.05, "bandWidth": 0.02,
     "centerline": {"screen": {"camera": "/Cam", "resolution": [640, 480],
                               "points": [[10, 20], [30.5, 40]]}}},
    {"mesh": "/World/Body", "frame": "default", "brush": "intensity", "mode": "light",
     "target": "diffuse", "radius": 1, "magnitude": 0.25,
     "centerline": {"object": [[0, 1, 2]]}},
    {"mesh": "/World/Body", "frame": 3, "brush": "smooth", "target": "diffuse", "radius": 1,
     "magnitude": 0.5, "centerline": {"object": [[0, 1, 2], [1, 1, 2]]}}]})";
  Diagnostics diags;
  const std::vector<Stroke> strokes = ParseStrokes(text, "s.json", diags);
  ASSERT_FALSE(diags.HasErrors()) << FirstError(diags);
  ASSERT_EQ(strokes.size(), 3u);
  EXPECT_EQ(strokes[0].mesh, "/World/Head");
  EXPECT_EQ(*strokes[0].frame, 12.0);
  EXPECT_EQ(strokes[0].brush, BrushKind::Boundary);
  EXPECT_EQ(strokes[0].mode, PaintMode::Dark);
  EXPECT_EQ(strokes[0].target, OffsetTarget::Specular);
  EXPECT_DOUBLE_EQ(strokes[0].bandWidth, 0.02);
  ASSERT_TRUE(strokes[0].inScreenSpace);
  EXPECT_EQ(strokes[0].screen.camera, "/Cam");
  EXPECT_EQ(strokes[0].screen.width, 640);
  EXPECT_EQ(strokes[0].screen.points[1].x, 30.5);
  EXPECT_FALSE(strokes[1].frame.has_value());
  EXPECT_EQ(strokes[1].objectPoints.size(), 1u);
  EXPECT_EQ(strokes[1].objectPoints[0].z, 2.0);
  EXPECT_EQ(strokes[2].brush, BrushKind::Smooth);
  const BrushSettings settings = SettingsFor(strokes[1]);
  EXPECT_EQ(settings.brush, BrushKind::Intensity);
  EXPECT_DOUBLE_EQ(settings.magnitude, 0.25);
}

struct BadCase {
  std::string stroke;  // fields of stroke 1; stroke 0 is valid
  std::string field;
  std::string expected;
};

TEST(StrokeJson, EveryMissingOrIllTypedFieldNamesStrokeAndField) {
  const std::string valid =
      R"({"mesh": "/M", "frame": 1, "brush": "boundary", "mode": "light", "target": "diffuse",
          "radius": 0.1, "bandWidth": 0.1, "centerline": {"object": [[0, 0, 0]]}})";
  const std::vector<BadCase> cases = {
      {R"("frame": 1, "brush": "boundary", "mode": "light", "target": "diffuse", "radius": 0.1,
          "bandWidth": 0.1, "centerline": {"object": [[0, 0, 0]]})",
       "mesh", "missing"},
      {R"("mesh": "/M", "brush": "boundary", "mode": "light", "target": "diffuse", "radius": 0.1,
          "bandWidth": 0.1, "centerline": {"object": [[0, 0, 0]]})",
       "frame", "missing"},
      {R"("mesh": "/M", "frame": 1, "brush": "spray", "mode": "light", "target": "diffuse",
          "radius": 0.1, "bandWidth": 0.1, "centerline": {"object": [[0, 0, 0]]})",
       "brush", "\"spray\""},
      {R"("mesh": "/M", "frame": 1, "brush": "boundary", "mode": 3, "target": "diffuse",
          "radius": 0.1, "bandWidth": 0.1, "centerline": {"object": [[0, 0, 0]]})",
       "mode", "number"},
      {R"("mesh": "/M", "frame": 1, "brush": "boundary", "mode": "light", "target": "ambient",
          "radius": 0.1, "bandWidth": 0.1, "centerline": {"object": [[0, 0, 0]]})",
       "target", "ambient"},
      {R"("mesh": "/M", "frame": 1, "brush": "boundary", "mode": "light", "target": "diffuse",
          "radius": "big", "bandWidth": 0.1, "centerline": {"object": [[0, 0, 0]]})",
       "radius", "string"},
      {R"("mesh": "/M", "frame": 1, "brush": "boundary", "mode": "light", "target": "diffuse",
          "radius": -2, "bandWidth": 0.1, "centerline": {"object": [[0, 0, 0]]})",
       "radius", "> 0"},
      {R"("mesh": "/M", "frame": 1, "brush": "boundary", "mode": "light", "target": "diffuse",
          "radius": 0.1, "centerline": {"object": [[0, 0, 0]]})",
       "bandWidth", "missing"},
      {R"("mesh": "/M", "frame": 1, "brush": "intensity", "mode": "light", "target": "diffuse",
          "radius": 0.1, "centerline": {"object": [[0, 0, 0]]})",
       "magnitude", "missing"},
      {R"("mesh": "/M", "frame": 1, "brush": "boundary", "mode": "light", "target": "diffuse",
          "radius": 0.1, "bandWidth": 0.1)",
       "centerline", "missing"},
      {R"("mesh": "/M", "frame": 1, "brush": "boundary", "mode": "light", "target": "diffuse",
          "radius": 0.1, "bandWidth": 0.1, "centerline": {"object": [[0, 0]]})",
       "centerline.object", "[x, y, z]"},
      {R"("mesh": "/M", "frame": 1, "brush": "boundary", "mode": "light", "target": "diffuse",
          "radius": 0.1, "bandWidth": 0.1,
          "centerline": {"screen": {"camera": "/Cam", "resolution": [0, 10], "points": [[1, 2]]}})",
       "centerline.screen.resolution", "positive integers"},
      {R"("mesh": "/M", "frame": 1, "brush": "boundary", "mode": "light", "target": "diffuse",
          "radius": 0.1, "bandWidth": 0.1,
          "centerline": {"screen": {"resolution": [10, 10], "points": [[1, 2]]}})",
       "centerline.screen.camera", "missing"},
      {R"("mesh": "/M", "frame": 1, "brush": "boundary", "mode": "light", "target": "diffuse",
          "radius": 0.1, "bandWidth": 0.1,
          "centerline": {"screen": {"camera": "/C", "resolution": [10, 10], "points": []}})",
       "centerline.screen.points", "non-empty"},
  };
  for (const BadCase& bad : cases) {
    Diagnostics diags;
    const std::vector<Stroke> strokes =
        ParseStrokes("[" + valid + ", {" + bad.stroke + "}]", "bad.json", diags);
    ASSERT_EQ(diags.Errors().size(), 1u) << bad.field << ": " << FirstError(diags);
    const std::string message = FirstError(diags);
    EXPECT_NE(message.find("bad.json: error: stroke 1: field \"" + bad.field + "\""),
              std::string::npos)
        << message;
    EXPECT_NE(message.find(bad.expected), std::string::npos) << message;
    EXPECT_EQ(strokes.size(), 1u);  // the valid stroke is kept
  }
}

TEST(StrokeJson, SyntaxErrorsHaveALineAndUnknownFieldsWarn) {
  Diagnostics diags;
  ParseStrokes("{\"strokes\": [\n  {\"mesh\": \"/M\",,}\n]}", "x.json", diags);
  ASSERT_TRUE(diags.HasErrors());
  EXPECT_NE(FirstError(diags).find("x.json:2:"), std::string::npos) << FirstError(diags);

  Diagnostics wrongTop;
  ParseStrokes(R"({"stroke": []})", "y.json", wrongTop);
  EXPECT_NE(FirstError(wrongTop).find("\"strokes\" array"), std::string::npos);

  Diagnostics typo;
  const std::vector<Stroke> strokes = ParseStrokes(
      R"([{"mesh": "/M", "frame": 1, "brush": "smooth", "target": "diffuse", "radius": 1,
           "magnitude": 1, "radus": 2, "centerline": {"object": [[0, 0, 0]]}}])",
      "z.json", typo);
  EXPECT_FALSE(typo.HasErrors()) << FirstError(typo);
  ASSERT_EQ(typo.Warnings().size(), 1u);
  EXPECT_NE(typo.Warnings()[0].message.find("stroke 0: unknown field \"radus\""),
            std::string::npos);
  EXPECT_EQ(strokes.size(), 1u);

  Diagnostics missing;
  ReadStrokeFile("/nonexistent/strokes.json", missing);
  EXPECT_NE(FirstError(missing).find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace hds
