// Scene fidelity: what OpenUSD's reference renderer (Storm, through usdrecord) draws, we draw.
// Camera clipping planes, legacy type names, PointInstancer prototypes, topology that becomes
// valid later, smooth implicit shapes, window policies and purposes, each rendered and
// measured on pixels. The minimal stages are in tests/delegate/stages/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render_fixture.h"
#include "stage_snippets.h"

namespace hds::test {
namespace {

const std::string kStages = HDS_SOURCE_DIR "/tests/delegate/stages/";

float Alpha(const RenderResult& r, int x, int y) { return Pixel(r, x, y).a; }

// Covered pixels in columns [x0, x1).
int CoveredColumns(const RenderResult& r, int x0, int x1) {
  int n = 0;
  for (int y = 0; y < r.height; ++y)
    for (int x = x0; x < x1; ++x) n += Alpha(r, x, y) > 0.0f;
  return n;
}

// Covered pixels of row y.
int CoveredInRow(const RenderResult& r, int y) {
  int n = 0;
  for (int x = 0; x < r.width; ++x) n += Alpha(r, x, y) > 0.0f;
  return n;
}

std::string Messages(const Diagnostics& d) {
  std::string s;
  for (const Diagnostic& x : d.All()) s += x.Format() + "\n";
  return s;
}

RenderRequest Request(int w, int h) {
  RenderRequest r;
  r.resolution = glm::ivec2(w, h);
  return r;
}

// --- Camera clippingPlanes --------------------------------------------------------------------

// Without a camera the frame fits what is drawn (RenderIndex::ComputeBounds): a guide prim
// far away, not drawn by default, does not shrink the drawn sphere to a dot.
TEST(Fidelity, FramingWithoutACameraFitsOnlyTheDrawnPrims) {
  const std::string sphere = UvSphereMesh("Ball", 16, 8);
  const std::string guide =
      "def Xform \"Far\" {\n  uniform token purpose = \"guide\"\n"
      "  double3 xformOp:translate = (50, 0, 0)\n"
      "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n" +
      UvSphereMesh("Helper", 16, 8) + "}\n";
  RenderRequest request;
  request.resolution = glm::ivec2(64, 64);
  int covered[2] = {0, 0};
  for (int withGuide = 0; withGuide < 2; ++withGuide) {
    Diagnostics diag;
    auto stage = StageRender::FromText(
        "#usda 1.0\ndef Xform \"World\" {\n" + sphere + (withGuide ? guide : "") + "}\n", diag);
    ASSERT_TRUE(stage);
    RenderedFrame f;
    ASSERT_TRUE(stage->Render(0, request, &f));
    covered[withGuide] = Covered(f.result);
  }
  EXPECT_GT(covered[0], 64 * 64 / 6);  // the box's bounding sphere fills the view
  EXPECT_EQ(covered[1], covered[0]);
}

TEST(Fidelity, ClippingPlaneKeepsOnlyTheRightHalfOfTheQuad) {
  Diagnostics diag;
  auto stage = StageRender::FromFile(kStages + "clipping_planes.usda", diag);
  ASSERT_TRUE(stage) << Messages(diag);
  RenderRequest request = Request(64, 64);
  request.SetAov("id");  // the id AOV comes from the same pass: it must be clipped too
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(stage->startTime(), request, &f)) << Messages(stage->diagnostics());
  EXPECT_EQ(CoveredColumns(f.result, 0, 32), 0);
  EXPECT_GT(CoveredColumns(f.result, 32, 64), 300);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 32; ++x) ASSERT_EQ(f.result.id[size_t(y) * 64 + x], 0.0f) << x << "," << y;
}

// A camera whose clipping plane flips between frames; the quad's material reads the edge
// field, so the g-buffer pass draws it too.
std::string ClippedQuadStage(const std::string& planes, const std::string& material,
                             const std::string& light) {
  return "#usda 1.0\n(\n  startTimeCode = 1\n  endTimeCode = 2\n)\n"
         "def Xform \"World\" {\n"
         "def Camera \"Cam\" {\n"
         "  token projection = \"orthographic\"\n"
         "  float horizontalAperture = 30\n"
         "  float verticalAperture = 30\n"
         "  float2 clippingRange = (0.1, 100)\n"
         "  float4[] clippingPlanes" +
         planes +
         "\n"
         "  double3 xformOp:translate = (0, 0, 5)\n"
         "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n"
         "}\n"
         "def Mesh \"Quad\" {\n"
         "  uniform bool doubleSided = 1\n"
         "  int[] faceVertexCounts = [4]\n"
         "  int[] faceVertexIndices = [0, 1, 2, 3]\n"
         "  point3f[] points = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]\n"
         "  uniform token subdivisionScheme = \"none\"\n"
         "  rel material:binding = </World/Looks/Toon>\n"
         "}\n" +
         light + "def Scope \"Looks\" {\n" + material + "}\n}\n";
}

const char* kStillLight =
    "def DistantLight \"Key\" {\n"
    "  float xformOp:rotateY = 20\n"
    "  uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n}\n";

TEST(Fidelity, TimeSampledClippingPlanesClipTheGeometryBufferAndShadingOfEachFrame) {
  Diagnostics diag;
  const std::string edges =
      "    float[] inputs:edge:width = [0, 0.5]\n"
      "    float[] inputs:edge:height = [0, 0.3]\n"
      "    float inputs:edge:thickness = 180\n";  // 10 pixels at 60 rows: the field's reach
  auto stage = StageRender::FromText(
      ClippedQuadStage(".timeSamples = { 1: [(1, 0, 0, 0)], 2: [(-1, 0, 0, 0)] }",
                       TwoToneMaterial("Toon", edges), kStillLight),
      diag);
  ASSERT_TRUE(stage) << Messages(diag);
  RenderRequest request = Request(60, 60);  // 20 pixels per unit: the quad spans 10..50
  for (int frame : {1, 2}) {
    SCOPED_TRACE(frame);
    RenderedFrame f;
    ASSERT_TRUE(stage->Render(frame, request, &f)) << Messages(stage->diagnostics());
    ASSERT_NE(std::find(f.stats.passes.begin(), f.stats.passes.end(), "gbuffer"),
              f.stats.passes.end());
    const int keptFirst = frame == 1 ? 30 : 0;
    const int cutFirst = frame == 1 ? 0 : 30;
    EXPECT_EQ(CoveredColumns(f.result, cutFirst, cutFirst + 30), 0);
    EXPECT_GT(CoveredColumns(f.result, keptFirst, keptFirst + 30), 500);
    // The g-buffer saw the clipped quad: its cut is an edge, so the field is near zero on the
    // image's middle column (the unclipped quad's nearest edge is 20 pixels away, beyond the
    // field's reach: 11).
    ASSERT_EQ(f.result.edgeDistance.size(), size_t(60 * 60));
    EXPECT_LT(f.result.edgeDistance[30 * 60 + 30], 2.5f);
  }
}

TEST(Fidelity, ClippedSurfaceIsRelitWithoutItsCutOffPart) {
  Diagnostics diag;
  const std::string movingLight =
      "def DistantLight \"Key\" {\n"
      "  float xformOp:rotateY.timeSamples = { 1: 20, 2: 60 }\n"
      "  uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n}\n";
  auto stage = StageRender::FromText(
      ClippedQuadStage(" = [(1, 0, 0, 0)]", TwoToneMaterial("Toon"), movingLight), diag);
  ASSERT_TRUE(stage) << Messages(diag);
  RenderRequest request = Request(60, 60);
  RenderedFrame first, relit;
  ASSERT_TRUE(stage->Render(1, request, &first));
  ASSERT_TRUE(stage->Render(2, request, &relit));
  ASSERT_EQ(relit.stats.passes, std::vector<std::string>{"relight"});
  EXPECT_EQ(CoveredColumns(relit.result, 0, 30), 0);
  EXPECT_EQ(CoveredColumns(relit.result, 30, 60), CoveredColumns(first.result, 30, 60));
}

TEST(Fidelity, MoreClippingPlanesThanGlGuaranteesAreOneWarningAndTheFirstEightClip) {
  // Eight planes that keep everything, then one that would cut the right half; time-sampled,
  // so that the camera is read again for the second frame.
  std::string nine = "[";
  for (int i = 0; i < 8; ++i) nine += "(0, 0, 0, 1), ";
  nine += "(-1, 0, 0, 0)]";
  const std::string planes = ".timeSamples = { 1: " + nine + ", 2: " + nine + " }";
  Diagnostics diag;
  auto stage =
      StageRender::FromText(ClippedQuadStage(planes, TwoToneMaterial("Toon"), kStillLight), diag);
  ASSERT_TRUE(stage) << Messages(diag);
  RenderedFrame f;
  for (int frame : {1, 2}) ASSERT_TRUE(stage->Render(frame, Request(60, 60), &f));
  const std::vector<Diagnostic> warnings = stage->diagnostics().Warnings();
  ASSERT_EQ(warnings.size(), 1u) << Messages(stage->diagnostics());
  EXPECT_EQ(warnings[0].where.prim, "/World/Cam");
  EXPECT_NE(warnings[0].message.find("9 clippingPlanes"), std::string::npos) << warnings[0].message;
  EXPECT_GT(CoveredColumns(f.result, 30, 60), 500);  // the ninth plane did not clip
}

// --- Legacy type names ------------------------------------------------------------------------

TEST(Fidelity, QuadWrittenWithLegacyTypeNamesRenders) {
  Diagnostics diag;
  auto stage = StageRender::FromFile(kStages + "legacy_types.usda", diag);
  ASSERT_TRUE(stage) << Messages(diag);
  EXPECT_TRUE(diag.All().empty()) << Messages(diag);
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(stage->startTime(), Request(64, 64), &f));
  EXPECT_TRUE(stage->diagnostics().All().empty()) << Messages(stage->diagnostics());
  // The unit quad at 10 units fills the middle of the frame: ~42 × 42 pixels.
  EXPECT_GT(Covered(f.result), 1500);
  EXPECT_GT(Alpha(f.result, 32, 32), 0.0f);
}

// --- PointInstancer prototypes ----------------------------------------------------------------

TEST(Fidelity, PointInstancerPrototypeIsNotDrawnInPlace) {
  Diagnostics diag;
  auto stage = StageRender::FromFile(kStages + "pi_prototype.usda", diag);
  ASSERT_TRUE(stage) << Messages(diag);
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(stage->startTime(), Request(64, 64), &f));
  // The prototype would cover the middle ~10 × 10 pixels; the instance (x = 2) lies right of
  // x = 45 (docs/instancing.md).
  EXPECT_EQ(CoveredColumns(f.result, 0, 44), 0);
  EXPECT_GT(CoveredColumns(f.result, 45, 64), 0);
  EXPECT_TRUE(stage->diagnostics().All().empty()) << Messages(stage->diagnostics());
}

// --- Topology that becomes valid later ----------------------------------------------------------

TEST(Fidelity, MeshWhoseTopologyBecomesValidIsDrawnWithItsTransform) {
  Diagnostics diag;
  auto sequence = StageRender::FromFile(kStages + "topology_appears.usda", diag);
  auto alone = StageRender::FromFile(kStages + "topology_appears.usda", diag);
  ASSERT_TRUE(sequence && alone) << Messages(diag);
  RenderedFrame first, second, only;
  ASSERT_TRUE(sequence->Render(1, Request(64, 64), &first));
  EXPECT_EQ(Covered(first.result), 0);
  ASSERT_TRUE(sequence->Render(2, Request(64, 64), &second));
  ASSERT_TRUE(alone->Render(2, Request(64, 64), &only));
  // The quad at x = 1.2 is in the right half, whichever frames came before.
  EXPECT_GT(Covered(only.result), 100);
  EXPECT_EQ(CoveredColumns(only.result, 0, 32), 0);
  EXPECT_EQ(second.result.color, only.result.color);
}

// --- Implicit shapes ----------------------------------------------------------------------------

// Radius of the silhouette along `rays` directions from the image centre, in pixels: where
// coverage first drops below half, sampled every 1/8 pixel.
std::vector<double> SilhouetteRadii(const RenderResult& r, int rays) {
  std::vector<double> radii;
  const double cx = r.width * 0.5, cy = r.height * 0.5;
  for (int i = 0; i < rays; ++i) {
    const double a = 2.0 * M_PI * (i + 0.5) / rays;
    double t = 0.0;
    for (; t < r.width * 0.5; t += 0.125) {
      const int x = int(std::floor(cx + t * std::cos(a)));
      const int y = int(std::floor(cy - t * std::sin(a)));
      if (x < 0 || y < 0 || x >= r.width || y >= r.height || Alpha(r, x, y) < 0.5f) break;
    }
    radii.push_back(t);
  }
  return radii;
}

TEST(Fidelity, ImplicitSphereIsRoundAtTheRefineLevel) {
  Diagnostics diag;
  // Seen along its axis, the 10-segment cage's silhouette is a decagon: its radius varies by
  // 4.9% between corners and edge midpoints. Refined as catmullClark it is a circle.
  auto stage = StageRender::FromText("#usda 1.0\ndef Xform \"World\" {\n" + OrthoCamera(3.0) +
                                         "def Sphere \"Ball\" { double radius = 1 }\n}\n",
                                     diag);
  ASSERT_TRUE(stage) << Messages(diag);
  RenderRequest request = Request(240, 240);  // 80 pixels per unit
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(0, request, &f, /*levelOverride=*/3));
  const std::vector<double> radii = SilhouetteRadii(f.result, 720);
  const double analytic = 80.0;
  double mean = 0.0, worst = 0.0;
  for (double r : radii) mean += r / radii.size();
  for (double r : radii) worst = std::max(worst, std::abs(r - mean));
  RecordProperty("mean_radius_px", std::to_string(mean));
  RecordProperty("max_deviation_px", std::to_string(worst));
  // Round: within 1% of the radius of a circle about the sphere's centre.
  EXPECT_LT(worst / analytic, 0.01) << "mean " << mean << " px";
  // The limit surface of a cage whose points lie on the sphere is inside it, as Storm draws
  // it (OpenUSD issue #1645): 92% of the radius at these 10 segments.
  EXPECT_GT(mean / analytic, 0.90) << "mean " << mean << " px";
  EXPECT_LT(mean / analytic, 0.95) << "mean " << mean << " px";
}

// --- Window policy ------------------------------------------------------------------------------

TEST(Fidelity, WindowPoliciesConformTheApertureAsCameraUtilDoes) {
  struct Case {
    WindowPolicy policy;
    int width, height;
    int quadPixels;  // pixels per unit: the quad's width in the image
  };
  // A square image: matching vertically keeps the 2 units of height (32 px/unit), horizontally
  // the 4 of width (16); fit keeps the whole aperture (16), crop fills the image (32). An image
  // wider than the aperture (4:1) turns fit and crop around.
  const Case kCases[] = {
      {WindowPolicy::MatchVertically, 64, 64, 32},
      {WindowPolicy::MatchHorizontally, 64, 64, 16},
      {WindowPolicy::Fit, 64, 64, 16},
      {WindowPolicy::Crop, 64, 64, 32},
      {WindowPolicy::MatchVertically, 128, 32, 16},
      {WindowPolicy::MatchHorizontally, 128, 32, 32},
      {WindowPolicy::Fit, 128, 32, 16},
      {WindowPolicy::Crop, 128, 32, 32},
  };
  Diagnostics diag;
  // A unit quad through an orthographic camera whose aperture is 4 × 2 units.
  auto stage = StageRender::FromFile(kStages + "wide_aperture.usda", diag);
  ASSERT_TRUE(stage) << Messages(diag);
  for (const Case& c : kCases) {
    SCOPED_TRACE(std::to_string(int(c.policy)) + " at " + std::to_string(c.width) + "x" +
                 std::to_string(c.height));
    RenderRequest request = Request(c.width, c.height);
    request.windowPolicy = c.policy;
    RenderedFrame f;
    ASSERT_TRUE(stage->Render(0, request, &f));
    EXPECT_NEAR(CoveredInRow(f.result, c.height / 2), c.quadPixels, 1);
  }
  // The default is usdrecord's: matching vertically.
  RenderedFrame byDefault;
  ASSERT_TRUE(stage->Render(0, Request(64, 64), &byDefault));
  EXPECT_NEAR(CoveredInRow(byDefault.result, 32), 32, 1);
}

// --- Purposes -----------------------------------------------------------------------------------

TEST(Fidelity, ProxyAndGuidePrimsDrawOnlyWhenTheirPurposeIsIncluded) {
  struct Case {
    IncludedPurposes purposes;
    bool render, proxy, guide;
  };
  const Case kCases[] = {
      {IncludedPurposes{}, true, false, false},                    // our default: default + render
      {IncludedPurposes{false, true, false}, false, true, false},  // usdrecord's default
      {IncludedPurposes{false, false, true}, false, false, true},
      {IncludedPurposes{true, true, true}, true, true, true},
  };
  for (const Case& c : kCases) {
    SCOPED_TRACE(std::to_string(c.render) + std::to_string(c.proxy) + std::to_string(c.guide));
    Diagnostics diag;
    // Default at the centre, render left, proxy right, guide above; 16 pixels per unit.
    auto stage = StageRender::FromFile(kStages + "purposes.usda", diag, c.purposes);
    ASSERT_TRUE(stage) << Messages(diag);
    RenderedFrame f;
    ASSERT_TRUE(stage->Render(0, Request(64, 64), &f));
    EXPECT_GT(Alpha(f.result, 32, 32), 0.0f);  // default is always drawn
    EXPECT_EQ(Alpha(f.result, 16, 32) > 0.0f, c.render);
    EXPECT_EQ(Alpha(f.result, 48, 32) > 0.0f, c.proxy);
    EXPECT_EQ(Alpha(f.result, 32, 16) > 0.0f, c.guide);
  }
}

// --- Camera by path -----------------------------------------------------------------------------

TEST(Fidelity, CameraPathOfAnotherPrimTypeIsAnErrorNamingIt) {
  Diagnostics diag;
  auto stage = StageRender::FromFile(kStages + "two_cameras.usda", diag);
  ASSERT_TRUE(stage) << Messages(diag);
  RenderRequest request = Request(32, 32);
  request.cameraPath = "/C";
  RenderedFrame f;
  EXPECT_FALSE(stage->Render(stage->startTime(), request, &f));
  ASSERT_TRUE(stage->diagnostics().HasErrors());
  const std::string message = Messages(stage->diagnostics());
  EXPECT_NE(message.find("'/C' is a Cube, not a Camera"), std::string::npos) << message;
}

}  // namespace
}  // namespace hds::test
