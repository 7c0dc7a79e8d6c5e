// Ink lines (docs/lines.md) as rendered: widths as requested at every resolution and under
// supersampling, each line type where its discontinuity is and nowhere else, width curves by depth
// and by light, steady under slow motion, and no line pass for a stage without lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "tests/delegate/render_fixture.h"
#include "tests/delegate/stage_snippets.h"

namespace hds::test {
namespace {

// A material "name" drawing the given lines; `inputs` are extra inputs:lines:* lines.
std::string LineMaterial(const std::string& name, const std::string& inputs) {
  return TwoToneMaterial(name, inputs);
}

// A quad mesh from four corners (counter-clockwise seen from +Z), bound to `material`.
std::string Quad(const std::string& name, const std::string& corners, const std::string& material,
                 bool doubleSided = true) {
  return "def Mesh \"" + name + "\" {\n  point3f[] points = [" + corners +
         "]\n  int[] faceVertexCounts = [4]\n  int[] faceVertexIndices = [0, 1, 2, 3]\n"
         "  uniform token subdivisionScheme = \"none\"\n  uniform bool doubleSided = " +
         (doubleSided ? "1" : "0") + "\n  rel material:binding = </World/Looks/" + material +
         ">\n}\n";
}

std::string Stage(const std::string& looks, const std::string& body, const std::string& camera,
                  const std::string& extra = "") {
  return "#usda 1.0\n(\n  defaultPrim = \"World\"\n  startTimeCode = 1\n  endTimeCode = 12\n)\n"
         "def Xform \"World\" {\n" +
         camera + "def DistantLight \"Sun\" {\n  float inputs:intensity = 1\n" + extra +
         "}\ndef Scope \"Looks\" {\n" + looks + "}\n" + body + "}\n";
}

RenderRequest Request(int width, int height, int supersample = 1) {
  RenderRequest r;
  r.resolution = glm::ivec2(width, height);
  r.supersample = supersample;
  r.SetAov("lines");
  return r;
}

float Coverage(const RenderResult& r, int x, int y) {
  return r.lines[2 * (size_t(y) * r.width + x)];
}
int Type(const RenderResult& r, int x, int y) {
  return int(std::lround(r.lines[2 * (size_t(y) * r.width + x) + 1]));
}

// The summed coverage of row y over columns [x0, x1): a line's width in pixels across it.
float RowWidth(const RenderResult& r, int y, int x0, int x1) {
  float sum = 0.0f;
  for (int x = std::max(x0, 0); x < std::min(x1, r.width); ++x) sum += Coverage(r, x, y);
  return sum;
}

// Pixels of `type` anywhere in columns [x0, x1).
int TypePixels(const RenderResult& r, int type, int x0, int x1) {
  int n = 0;
  for (int y = 0; y < r.height; ++y)
    for (int x = std::max(x0, 0); x < std::min(x1, r.width); ++x)
      n += Coverage(r, x, y) > 0.0f && Type(r, x, y) == type;
  return n;
}

std::string Text(const Diagnostics& diag) {
  std::string text;
  for (const Diagnostic& d : diag.All()) text += d.Format() + "\n";
  return text;
}

RenderedFrame RenderStage(const std::string& usda, const RenderRequest& request,
                          double frame = 1.0) {
  Diagnostics diag;
  auto stage = StageRender::FromText(usda, diag);
  RenderedFrame f;
  EXPECT_TRUE(stage) << Text(diag);
  if (!stage) return f;
  EXPECT_TRUE(stage->Render(frame, request, &f)) << Text(stage->diagnostics());
  EXPECT_TRUE(stage->diagnostics().All().empty()) << Text(stage->diagnostics());
  return f;
}

// A unit square facing the camera in a 2-unit wide orthographic view: its left edge is at a
// quarter of the image width.
std::string OutlinedSquare(float width) {
  return Stage(
      LineMaterial("Ink",
                   "    bool inputs:lines:outline = 1\n"
                   "    float inputs:lines:width = " +
                       std::to_string(width) + "\n"),
      Quad("Square", "(-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0)", "Ink"),
      OrthoCamera(2.0));
}

TEST(Lines, OutlineIsTheRequestedWidthAtEveryResolutionAndUnderSupersampling) {
  const float width = 6.0f;  // pixels at 1080 lines
  const std::string usda = OutlinedSquare(width);
  struct Case {
    int size, supersample;
  };
  for (Case c : {Case{180, 1}, Case{360, 1}, Case{540, 1}, Case{360, 3}}) {
    SCOPED_TRACE("size " + std::to_string(c.size) + " x" + std::to_string(c.supersample));
    RenderedFrame f = RenderStage(usda, Request(c.size, c.size, c.supersample));
    ASSERT_EQ(f.result.lines.size(), size_t(2) * c.size * c.size);
    const float expected = width * float(c.size) / 1080.0f;
    const int edge = c.size / 4;  // the square's left edge, a pixel boundary
    const int row = c.size / 2;
    EXPECT_NEAR(RowWidth(f.result, row, edge - 8, edge + 8), expected, 0.5f);
    EXPECT_EQ(Type(f.result, edge, row), 1);
    // Centred on the silhouette: as much ink outside the square as inside.
    EXPECT_NEAR(RowWidth(f.result, row, edge - 8, edge), RowWidth(f.result, row, edge, edge + 8),
                0.26f);
    // Inside the square and in the background far from it: no ink.
    EXPECT_EQ(Coverage(f.result, c.size / 2, row), 0.0f);
    EXPECT_EQ(Coverage(f.result, 2, row), 0.0f);
  }
}

TEST(Lines, AKeyFramedWidthChangesOverTime) {
  const std::string usda =
      Stage(LineMaterial("Ink",
                         "    bool inputs:lines:outline = 1\n"
                         "    float inputs:lines:width.timeSamples = {1: 6, 12: 12}\n"),
            Quad("Square", "(-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0)", "Ink"),
            OrthoCamera(2.0));
  Diagnostics diag;
  auto stage = StageRender::FromText(usda, diag);
  ASSERT_TRUE(stage) << Text(diag);
  const int size = 360, edge = size / 4, row = size / 2;
  for (double frame : {1.0, 12.0}) {
    RenderedFrame f;
    ASSERT_TRUE(stage->Render(frame, Request(size, size), &f));
    const float width = frame == 1.0 ? 6.0f : 12.0f;
    EXPECT_NEAR(RowWidth(f.result, row, edge - 8, edge + 8), width * size / 1080.0f, 0.5f)
        << "frame " << frame;
  }
}

TEST(Lines, InkIsCompositedIntoColourWithItsOpacity) {
  const std::string usda =
      Stage(LineMaterial("Ink",
                         "    bool inputs:lines:outline = 1\n"
                         "    float inputs:lines:width = 12\n"
                         "    color3f inputs:lines:color = (1, 0, 0)\n"
                         "    float inputs:lines:opacity = 0.5\n"),
            Quad("Square", "(-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0)", "Ink"),
            OrthoCamera(2.0));
  RenderedFrame f = RenderStage(usda, Request(360, 360));
  // Just inside the left edge (fully covered): half red over the lit tone.
  const glm::vec4 inside = Pixel(f.result, 90, 180);
  ASSERT_EQ(Coverage(f.result, 90, 180), 1.0f);
  EXPECT_NEAR(inside.r, 0.5f + 0.5f * kLightTone.r, 1e-3f);
  EXPECT_NEAR(inside.g, 0.5f * kLightTone.g, 1e-3f);
  // Just outside (background, transparent): half red at half alpha, premultiplied.
  const glm::vec4 outside = Pixel(f.result, 89, 180);
  ASSERT_EQ(Coverage(f.result, 89, 180), 1.0f);
  EXPECT_NEAR(outside.r, 0.5f, 1e-3f);
  EXPECT_NEAR(outside.a, 0.5f, 1e-3f);
}

TEST(Lines, NoLineAlongTheImageBorder) {
  // A square larger than the view: its outline is outside the image.
  const std::string usda = Stage(
      LineMaterial("Ink", "    bool inputs:lines:outline = 1\n    float inputs:lines:width = 8\n"),
      Quad("Big", "(-3, -3, 0), (3, -3, 0), (3, 3, 0), (-3, 3, 0)", "Ink"), OrthoCamera(2.0));
  RenderedFrame f = RenderStage(usda, Request(120, 120));
  float total = 0.0f;
  for (size_t i = 0; i < f.result.lines.size(); i += 2) total += f.result.lines[i];
  EXPECT_EQ(total, 0.0f);
}

// One mesh of three panels joined along vertical edges: A faces the camera, B bends 30° away
// from A, C bends back 60° from B. Each panel has its own vertices, so each is flat.
std::string FoldedStrip(float creaseAngle) {
  const std::string looks =
      LineMaterial("Ink",
                   "    bool inputs:lines:crease = 1\n    float inputs:lines:width = 8\n"
                   "    float inputs:lines:creaseAngle = " +
                       std::to_string(creaseAngle) + "\n");
  const std::string a = "(-1.5, -0.6, 0), (-0.5, -0.6, 0), (-0.5, 0.6, 0), (-1.5, 0.6, 0), ";
  const std::string b =
      "(-0.5, -0.6, 0), (0.366025, -0.6, 0.5), (0.366025, 0.6, 0.5), (-0.5, 0.6, 0), ";
  const std::string c =
      "(0.366025, -0.6, 0.5), (1.232051, -0.6, 0), (1.232051, 0.6, 0), (0.366025, 0.6, 0.5)";
  const std::string body =
      "def Mesh \"Strip\" {\n  point3f[] points = [" + a + b + c +
      "]\n  int[] faceVertexCounts = [4, 4, 4]\n"
      "  int[] faceVertexIndices = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]\n"
      "  uniform token subdivisionScheme = \"none\"\n  uniform bool doubleSided = 1\n"
      "  rel material:binding = </World/Looks/Ink>\n}\n";
  return Stage(looks, body, OrthoCamera(3.6));
}

TEST(Lines, CreasesAppearOnlyWhereTheSurfaceBendsMoreThanTheThreshold) {
  const int size = 360;
  auto column = [&](double x) { return int((x + 1.8) / 3.6 * size); };
  {
    RenderedFrame f = RenderStage(FoldedStrip(45.0f), Request(size, size));
    EXPECT_EQ(TypePixels(f.result, 2, column(-0.5) - 6, column(-0.5) + 6), 0)
        << "the 30° bend is below 45°";
    EXPECT_GT(TypePixels(f.result, 2, column(0.366) - 6, column(0.366) + 6), 100)
        << "the 60° bend is above 45°";
  }
  {
    RenderedFrame f = RenderStage(FoldedStrip(20.0f), Request(size, size));
    EXPECT_GT(TypePixels(f.result, 2, column(-0.5) - 6, column(-0.5) + 6), 100);
    EXPECT_GT(TypePixels(f.result, 2, column(0.366) - 6, column(0.366) + 6), 100);
    // Nothing but creases is drawn: no outline around the strip.
    EXPECT_EQ(TypePixels(f.result, 1, 0, size), 0);
  }
}

// Two faces of one mesh, each bound to its own material through a GeomSubset.
std::string TwoMaterialPlane(const std::string& leftLines, const std::string& rightLines) {
  const std::string looks = LineMaterial("Left", leftLines) + LineMaterial("Right", rightLines);
  const std::string body =
      "def Mesh \"Plane\" {\n"
      "  point3f[] points = [(-1, -0.5, 0), (0, -0.5, 0), (0, 0.5, 0), (-1, 0.5, 0), "
      "(1, -0.5, 0), (1, 0.5, 0)]\n"
      "  int[] faceVertexCounts = [4, 4]\n  int[] faceVertexIndices = [0, 1, 2, 3, 1, 4, 5, 2]\n"
      "  uniform token subdivisionScheme = \"none\"\n  uniform bool doubleSided = 1\n"
      "  def GeomSubset \"L\" {\n    uniform token elementType = \"face\"\n"
      "    uniform token familyName = \"materialBind\"\n    int[] indices = [0]\n"
      "    rel material:binding = </World/Looks/Left>\n  }\n"
      "  def GeomSubset \"R\" {\n    uniform token elementType = \"face\"\n"
      "    uniform token familyName = \"materialBind\"\n    int[] indices = [1]\n"
      "    rel material:binding = </World/Looks/Right>\n  }\n}\n";
  return Stage(looks, body, OrthoCamera(3.0));
}

TEST(Lines, AMaterialBoundaryOnOneMeshIsDrawnByASideThatAsksForIt) {
  const int size = 300;
  const int middle = size / 2;  // x = 0: where the materials meet
  const std::string on = "    bool inputs:lines:material = 1\n    float inputs:lines:width = 8\n";
  {
    RenderedFrame f = RenderStage(TwoMaterialPlane("", on), Request(size, size));
    EXPECT_GT(TypePixels(f.result, 3, middle - 4, middle + 4), 100);
    EXPECT_EQ(TypePixels(f.result, 3, 0, middle - 4) + TypePixels(f.result, 3, middle + 4, size),
              0);
    EXPECT_NEAR(RowWidth(f.result, middle, middle - 8, middle + 8), 8.0f * size / 1080.0f, 0.5f);
  }
  {
    RenderedFrame f = RenderStage(TwoMaterialPlane("", ""), Request(size, size));
    EXPECT_EQ(TypePixels(f.result, 3, 0, size), 0);
    EXPECT_EQ(std::count(f.result.lines.begin(), f.result.lines.end(), 0.0f),
              std::ptrdiff_t(f.result.lines.size()));
  }
}

// Two planes through the y axis, tilted ±30° about it: they cross along x = 0, where the one in
// front changes. Or, `touching`: two coplanar squares side by side.
std::string TwoPrims(bool crossing, const std::string& lines) {
  const std::string body =
      crossing ? Quad("P",
                      "(-1, -0.6, -0.57735), (1, -0.6, 0.57735), (1, 0.6, 0.57735), "
                      "(-1, 0.6, -0.57735)",
                      "Ink") +
                     Quad("Q",
                          "(-1, -0.6, 0.57735), (1, -0.6, -0.57735), (1, 0.6, -0.57735), "
                          "(-1, 0.6, 0.57735)",
                          "Ink")
               : Quad("P", "(-1, -0.6, 0), (0, -0.6, 0), (0, 0.6, 0), (-1, 0.6, 0)", "Ink") +
                     Quad("Q", "(0, -0.6, 0), (1, -0.6, 0), (1, 0.6, 0), (0, 0.6, 0)", "Ink");
  return Stage(LineMaterial("Ink", lines + "    float inputs:lines:width = 8\n"), body,
               OrthoCamera(3.0));
}

TEST(Lines, IntersectionsFollowTheCrossingAndTouchingPrimsDrawObjectLines) {
  const int size = 300;
  const int middle = size / 2;
  const std::string both =
      "    bool inputs:lines:intersection = 1\n    bool inputs:lines:object = 1\n";
  {
    RenderedFrame f = RenderStage(TwoPrims(true, both), Request(size, size));
    EXPECT_GT(TypePixels(f.result, 5, middle - 4, middle + 4), 100);
    EXPECT_EQ(TypePixels(f.result, 4, 0, size), 0);
    EXPECT_EQ(TypePixels(f.result, 5, 0, middle - 4) + TypePixels(f.result, 5, middle + 4, size),
              0);
  }
  {
    RenderedFrame f = RenderStage(TwoPrims(false, both), Request(size, size));
    EXPECT_GT(TypePixels(f.result, 4, middle - 4, middle + 4), 100);
    EXPECT_EQ(TypePixels(f.result, 5, 0, size), 0);
  }
  {  // Each type only when asked for.
    RenderedFrame f = RenderStage(TwoPrims(false, "    bool inputs:lines:intersection = 1\n"),
                                  Request(size, size));
    EXPECT_EQ(TypePixels(f.result, 4, 0, size), 0);
  }
}

TEST(Lines, WidthByDepthThinsFarLines) {
  // Two equal squares facing a perspective camera at distances 5 and 10, the far one to the right.
  const std::string camera =
      "def Camera \"Cam\" {\n  float focalLength = 20\n  float horizontalAperture = 36\n"
      "  float verticalAperture = 36\n  float2 clippingRange = (0.1, 100)\n"
      "  double3 xformOp:translate = (0, 0, 5)\n"
      "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n}\n";
  const std::string looks =
      LineMaterial("Ink",
                   "    bool inputs:lines:outline = 1\n    float inputs:lines:width = 12\n"
                   "    float2[] inputs:lines:widthByDepth = [(5, 1), (10, 0.5)]\n");
  const std::string body =
      Quad("Near", "(-2, -0.5, 0), (-1, -0.5, 0), (-1, 0.5, 0), (-2, 0.5, 0)", "Ink") +
      Quad("Far", "(1, -1, -5), (3, -1, -5), (3, 1, -5), (1, 1, -5)", "Ink");
  const int size = 360;
  RenderedFrame f = RenderStage(Stage(looks, body, camera), Request(size, size));
  // Horizontal field of view: 2 atan(18 / 20); x = -2 at distance 5 and x = 1 at 10.
  const double halfWidth = std::tan(std::atan(18.0 / 20.0));
  auto column = [&](double x, double distance) {
    return int(std::lround((x / distance / halfWidth * 0.5 + 0.5) * size));
  };
  const float base = 12.0f * size / 1080.0f;
  const int nearEdge = column(-2.0, 5.0), farEdge = column(1.0, 10.0);
  EXPECT_NEAR(RowWidth(f.result, size / 2, nearEdge - 8, nearEdge + 8), base, 0.5f);
  EXPECT_NEAR(RowWidth(f.result, size / 2, farEdge - 8, farEdge + 8), 0.5f * base, 0.5f);
}

TEST(Lines, WidthByLightThickensLinesInShadow) {
  // A sphere lit from +X: its left silhouette is in shadow (L·N = -1), its right one lit (1).
  const std::string looks =
      LineMaterial("Ink",
                   "    bool inputs:lines:outline = 1\n    float inputs:lines:width = 12\n"
                   "    float2[] inputs:lines:widthByLight = [(-1, 2), (1, 0.5)]\n");
  const std::string sphere =
      UvSphereMesh("Ball", 96, 48, 0.8, "  rel material:binding = </World/Looks/Ink>\n");
  const std::string sun =
      "  float3 xformOp:rotateXYZ = (0, 90, 0)\n"
      "  uniform token[] xformOpOrder = [\"xformOp:rotateXYZ\"]\n";
  const int size = 360;
  RenderedFrame f = RenderStage(Stage(looks, sphere, OrthoCamera(2.0), sun), Request(size, size));
  const float base = 12.0f * size / 1080.0f;
  const int left = int(std::lround((1.0 - 0.8) / 2.0 * size));
  const int right = size - left;
  EXPECT_NEAR(RowWidth(f.result, size / 2, left - 10, left + 10), 2.0f * base, 0.6f);
  EXPECT_NEAR(RowWidth(f.result, size / 2, right - 10, right + 10), 0.5f * base, 0.6f);
}

TEST(Lines, AStageWithoutLinesRunsNoLinePass) {
  const std::string plain = Stage(TwoToneMaterial("Ink"),
                                  Quad("Square",
                                       "(-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), "
                                       "(-0.5, 0.5, 0)",
                                       "Ink"),
                                  OrthoCamera(2.0));
  RenderRequest request = Request(64, 64);
  RenderedFrame without = RenderStage(plain, request);
  EXPECT_EQ(std::count(without.stats.passes.begin(), without.stats.passes.end(), "lines"), 0);
  EXPECT_EQ(std::count(without.stats.passes.begin(), without.stats.passes.end(), "gbuffer"), 0);
  RenderedFrame with = RenderStage(OutlinedSquare(4.0f), request);
  EXPECT_EQ(std::count(with.stats.passes.begin(), with.stats.passes.end(), "lines"), 1);
  EXPECT_EQ(std::count(with.stats.passes.begin(), with.stats.passes.end(), "gbuffer"), 1);
}

// A flat-shaded unit cube (each face its own vertices) turning about Y by `degreesPerFrame`.
std::string TurningCube(double degreesPerFrame) {
  std::string points, indices;
  const int faces[6][4][3] = {{{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
                              {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
                              {{1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}},
                              {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
                              {{-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}},
                              {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}}};
  for (int f = 0; f < 6; ++f)
    for (int v = 0; v < 4; ++v) {
      points += (points.empty() ? "(" : ", (") + std::to_string(0.5 * faces[f][v][0]) + ", " +
                std::to_string(0.5 * faces[f][v][1]) + ", " + std::to_string(0.5 * faces[f][v][2]) +
                ")";
      indices += (indices.empty() ? "" : ", ") + std::to_string(4 * f + v);
    }
  const std::string looks =
      LineMaterial("Ink",
                   "    bool inputs:lines:outline = 1\n    bool inputs:lines:crease = 1\n"
                   "    float inputs:lines:width = 11.25\n");
  const std::string body =
      "def Mesh \"Cube\" {\n  point3f[] points = [" + points +
      "]\n  int[] faceVertexCounts = [4, 4, 4, 4, 4, 4]\n  int[] faceVertexIndices = [" + indices +
      "]\n  uniform token subdivisionScheme = \"none\"\n"
      "  float xformOp:rotateY.timeSamples = {1: 20, 12: " +
      std::to_string(20.0 + 11.0 * degreesPerFrame) +
      "}\n  uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n"
      "  rel material:binding = </World/Looks/Ink>\n}\n";
  const std::string camera =
      "def Camera \"Cam\" {\n  float focalLength = 35\n  float horizontalAperture = 20\n"
      "  float verticalAperture = 20\n  float2 clippingRange = (0.1, 100)\n"
      "  double3 xformOp:translate = (0, 0.8, 4)\n  float xformOp:rotateX = -11\n"
      "  uniform token[] xformOpOrder = [\"xformOp:translate\", \"xformOp:rotateX\"]\n}\n";
  return Stage(looks, body, camera);
}

// The ink across the first line a row meets from the left: its width in that row.
float FirstRunWidth(const RenderResult& r, int y) {
  int x = 0;
  while (x < r.width && Coverage(r, x, y) == 0.0f) ++x;
  float sum = 0.0f;
  while (x < r.width && Coverage(r, x, y) > 0.0f) sum += Coverage(r, x++, y);
  return sum;
}

TEST(Lines, ASlowlyTurningCubeKeepsItsOutlineWidthFromFrameToFrame) {
  Diagnostics diag;
  auto stage = StageRender::FromText(TurningCube(0.3), diag);
  ASSERT_TRUE(stage) << Text(diag);
  const int size = 240;
  const float expected = 11.25f * size / 1080.0f;  // 2.5 px: no whole number of pixels
  const int firstRow = size * 2 / 5, rows = size / 5;
  std::vector<float> lowest(rows, 1e9f), highest(rows, -1e9f);
  float worst = 0.0f;
  for (int frame = 1; frame <= 12; ++frame) {
    RenderedFrame f;
    ASSERT_TRUE(stage->Render(frame, Request(size, size), &f));
    // The rows through the middle of the cube's left silhouette edge.
    for (int i = 0; i < rows; ++i) {
      const float width = FirstRunWidth(f.result, firstRow + i);
      worst = std::max(worst, std::abs(width - expected));
      lowest[i] = std::min(lowest[i], width);
      highest[i] = std::max(highest[i], width);
    }
  }
  float flicker = 0.0f;  // the most one row's width changes over the frames
  for (int i = 0; i < rows; ++i) flicker = std::max(flicker, highest[i] - lowest[i]);
  EXPECT_LT(worst, 0.45f) << "the outline's width is off along it or at some frame";
  EXPECT_LT(flicker, 0.6f) << "a row's outline width jumps from frame to frame";
}

TEST(Lines, RelitFramesWithTheLinesAovMatchDrawnFrames) {
  // demo_lighting: only the key light moves, so frame 9 is relit from frame 1's capture, with
  // the lines AOV after the capture's targets, and a resolve.
  RenderRequest request = Request(96, 54, 2);
  RenderRequest drawnRequest = request;
  drawnRequest.relight = false;
  Diagnostics diag;
  auto a = StageRender::FromFile(HDS_SOURCE_DIR "/stages/demo_lighting.usda", diag);
  auto b = StageRender::FromFile(HDS_SOURCE_DIR "/stages/demo_lighting.usda", diag);
  ASSERT_TRUE(a && b) << Text(diag);
  RenderedFrame first, relit, drawn;
  ASSERT_TRUE(a->Render(1, request, &first)) << Text(a->diagnostics());
  ASSERT_TRUE(a->Render(9, request, &relit));
  ASSERT_TRUE(b->Render(9, drawnRequest, &drawn));
  ASSERT_EQ(relit.stats.passes.front(), "relight");
  EXPECT_EQ(drawn.stats.passes.front(), "gbuffer");
  float colour = 0.0f;
  for (size_t i = 0; i < drawn.result.color.size(); ++i)
    colour = std::max(colour, std::abs(relit.result.color[i] - drawn.result.color[i]));
  EXPECT_LE(colour, 1e-6f);
  EXPECT_EQ(relit.result.lines, drawn.result.lines);
  EXPECT_GT(std::count_if(drawn.result.lines.begin(), drawn.result.lines.end(),
                          [](float v) { return v > 0.0f; }),
            100);
}

TEST(Lines, EveryAovAndTheLinesAovDrawEveryFrameInsteadOfFailing) {
  // Colour, the three AOV targets (all exist when one AOV is asked for), the lines AOV and the
  // capture's four: more than the 8 colour attachments GL guarantees, so the frames are drawn,
  // not relit, and never fail.
  RenderRequest request = Request(96, 54, 2);
  request.SetAov("depth");
  request.SetAov("id");
  Diagnostics diag;
  auto a = StageRender::FromFile(HDS_SOURCE_DIR "/stages/demo_lighting.usda", diag);
  ASSERT_TRUE(a) << Text(diag);
  RenderedFrame f;
  for (double frame : {1.0, 9.0}) {
    ASSERT_TRUE(a->Render(frame, request, &f)) << Text(a->diagnostics());
    EXPECT_EQ(f.stats.passes.front(), "gbuffer");
    EXPECT_FALSE(f.result.lines.empty());
    EXPECT_FALSE(f.result.id.empty());
  }
}

}  // namespace
}  // namespace hds::test
