// Opacity on pixels (shading/opacity.h): a cutout card shows the ground through its cut part in
// the color and every AOV, a blended quad is its toon colour "over" what is behind it, blended
// quads composite back to front, MaterialX surfaces and glTF's MASK and BLEND do as
// UsdPreviewSurface does, and a stage without a transparent material runs the passes it ran
// before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render_fixture.h"
#include "shading/glsl_cpp.h"
#include "shading/surface_look.h"
#include "stage_snippets.h"

namespace hds::test {
namespace {

const std::string kDir = std::string(HDS_SOURCE_DIR) + "/tests/delegate/opacity";
constexpr int kRes = 64;
using Passes = std::vector<std::string>;

// An axis-aligned quad facing +Z over [x0, x1] × [y0, y1] at depth z, st across it.
std::string Quad(const std::string& name, double x0, double x1, double y0, double y1, double z,
                 const std::string& body) {
  auto p = [&](double x, double y) {
    return "(" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) + ")";
  };
  return "def Mesh \"" + name +
         "\" {\n  int[] faceVertexCounts = [4]\n  int[] faceVertexIndices = [0, 1, 2, 3]\n"
         "  point3f[] points = [" +
         p(x0, y0) + ", " + p(x1, y0) + ", " + p(x1, y1) + ", " + p(x0, y1) +
         "]\n  texCoord2f[] primvars:st = [(0, 0), (1, 0), (1, 1), (0, 1)] (\n"
         "    interpolation = \"vertex\"\n  )\n  uniform token subdivisionScheme = \"none\"\n" +
         body + "}\n";
}

std::string Bound(const std::string& material) {
  return "  rel material:binding = </World/Looks/" + material + ">\n";
}

// A UsdPreviewSurface material; `inputs` and `shaders` (siblings of the surface) as authored.
std::string Preview(const std::string& name, const std::string& inputs,
                    const std::string& shaders = "") {
  return "def Material \"" + name + "\" {\n  token outputs:surface.connect = </World/Looks/" +
         name +
         "/Surface.outputs:surface>\n  def Shader \"Surface\" {\n"
         "    uniform token info:id = \"UsdPreviewSurface\"\n    float inputs:roughness = 1\n" +
         inputs + "    token outputs:surface\n  }\n" + shaders + "}\n";
}

// A blue ground plane filling the view at z = -1 under `meshes`, seen by an orthographic camera
// two units wide, with no lights: every surface shows its first tone, 0.3 × its base colour.
std::string Stage(const std::string& meshes, const std::string& looks) {
  return "#usda 1.0\n(\n  upAxis = \"Y\"\n)\ndef Xform \"World\" {\n" + OrthoCamera(2.0) +
         Quad("Ground", -1.5, 1.5, -1.5, 1.5, -1.0, Bound("Ground")) + meshes +
         "def Scope \"Looks\" {\n" +
         Preview("Ground", "    color3f inputs:diffuseColor = (0, 0, 1)\n") + looks + "}\n}\n";
}

const glm::vec3 kGround = kLookShadowTone * glm::vec3(0, 0, 1);
const glm::vec3 kRed = kLookShadowTone * glm::vec3(1, 0, 0);
const glm::vec3 kGreen = kLookShadowTone * glm::vec3(0, 1, 0);

RenderRequest Request(bool aovs = false) {
  RenderRequest r;
  r.resolution = glm::ivec2(kRes);
  r.supersample = 1;
  r.defaultLights = DefaultLightsMode::Off;
  r.SetAov("id", aovs);
  r.SetAov("depth", aovs);
  return r;
}

RenderedFrame Render(const std::string& usda, const RenderRequest& request,
                     Diagnostics* warnings = nullptr) {
  Diagnostics diag;
  auto stage = StageRender::FromText(usda, diag);
  EXPECT_TRUE(stage);
  RenderedFrame frame;
  if (!stage) return frame;
  EXPECT_TRUE(stage->Render(0.0, request, &frame));
  EXPECT_FALSE(stage->diagnostics().HasErrors());
  if (warnings) *warnings = stage->diagnostics();
  return frame;
}

void ExpectColor(const RenderResult& r, int x, int y, glm::vec3 expected, const char* what) {
  const glm::vec3 got(Pixel(r, x, y));
  EXPECT_LT(glm::length(got - expected), 2e-3f)
      << what << " at (" << x << ", " << y << "): got (" << got.r << ", " << got.g << ", " << got.b
      << "), expected (" << expected.r << ", " << expected.g << ", " << expected.b << ")";
}

float IdAt(const RenderResult& r, int x, int y) { return r.id[size_t(y) * r.width + x]; }
float DepthAt(const RenderResult& r, int x, int y) { return r.depth[size_t(y) * r.width + x]; }

// The prim a pixel's id names.
std::string PrimAt(const RenderResult& r, int x, int y) {
  const int id = int(std::lround(IdAt(r, x, y)));
  return id > 0 && size_t(id) <= r.primPaths.size() ? r.primPaths[size_t(id - 1)] : "";
}

// A red card with half_cutout.png's alpha (left half 0, right half 1) as its opacity.
std::string CutoutLook(const std::string& threshold) {
  return Preview("Card",
                 "    color3f inputs:diffuseColor.connect = </World/Looks/Card/Tex.outputs:rgb>\n"
                 "    float inputs:opacity.connect = </World/Looks/Card/Tex.outputs:a>\n"
                 "    float inputs:opacityThreshold = " +
                     threshold + "\n",
                 "  def Shader \"Tex\" {\n    uniform token info:id = \"UsdUVTexture\"\n"
                 "    asset inputs:file = @" +
                     kDir +
                     "/half_cutout.png@\n    float3 outputs:rgb\n    float outputs:a\n  }\n");
}

TEST(Opacity, CutoutCardShowsTheGroundThroughItsCutPartInColorAndAovs) {
  const std::string usda = Stage(Quad("Card", -1, 1, -1, 1, 0.0, Bound("Card")), CutoutLook("0.5"));
  const RenderedFrame f = Render(usda, Request(true));
  EXPECT_EQ(f.stats.passes, Passes{"shade"});  // a cutout needs no pass of its own
  for (int y : {8, 32, 56}) {
    ExpectColor(f.result, 8, y, kGround, "cut part");
    ExpectColor(f.result, 24, y, kGround, "cut part");
    ExpectColor(f.result, 40, y, kRed, "kept part");
    ExpectColor(f.result, 56, y, kRed, "kept part");
    EXPECT_EQ(PrimAt(f.result, 8, y), "/World/Ground");
    EXPECT_EQ(PrimAt(f.result, 56, y), "/World/Card");
    EXPECT_NEAR(DepthAt(f.result, 8, y), 6.0f, 1e-3f);  // the camera is at z = 5
    EXPECT_NEAR(DepthAt(f.result, 56, y), 5.0f, 1e-3f);
  }
}

TEST(Opacity, CutoutIsDiscardedInTheGeometryBufferToo) {
  // An edge-enhanced ground makes the frame draw the g-buffer and edge field; the card's cut
  // part shows the ground's tone there as elsewhere.
  const std::string edgeGround =
      "#usda 1.0\n(\n  upAxis = \"Y\"\n)\ndef Xform \"World\" {\n" + OrthoCamera(2.0) +
      Quad("Ground", -1.5, 1.5, -1.5, 1.5, -1.0, Bound("Ground")) +
      Quad("Card", -1, 1, -1, 1, 0.0, Bound("Card")) + "def Scope \"Looks\" {\n" +
      TwoToneMaterial("Ground", "    float[] inputs:edge:width = [0.5, 0.5]\n") +
      CutoutLook("0.5") + "}\n}\n";
  const RenderedFrame f = Render(edgeGround, Request(true));
  EXPECT_EQ(f.stats.passes, (Passes{"gbuffer", "edgeField", "shade"}));
  ExpectColor(f.result, 24, 32, kDarkTone, "cut part");
  ExpectColor(f.result, 40, 32, kRed, "kept part");
  EXPECT_EQ(PrimAt(f.result, 24, 32), "/World/Ground");
  // The field's edge is where the kept part begins (x = 0, pixel 32), not at the card's border.
  ASSERT_EQ(f.result.edgeDistance.size(), size_t(kRes * kRes));
  auto distance = [&](int x) { return f.result.edgeDistance[size_t(32) * kRes + x]; };
  EXPECT_LT(std::min(distance(31), distance(32)), 0.5f);
  EXPECT_GT(distance(8), 1.5f);
}

TEST(Opacity, HalfOpaqueQuadIsItsToneOverTheGround) {
  const std::string usda = Stage(Quad("Card", -0.5, 0.5, -0.5, 0.5, 0.0, Bound("Card")),
                                 Preview("Card",
                                         "    color3f inputs:diffuseColor = (1, 0, 0)\n"
                                         "    float inputs:opacity = 0.5\n"));
  RenderRequest supersampled = Request();
  supersampled.supersample = 2;
  const RenderedFrame s = Render(usda, supersampled);
  EXPECT_EQ(s.stats.passes, (Passes{"shade", "transparent", "resolve"}));
  ExpectColor(s.result, 32, 32, sl::hdsOver(kRed, 0.5f, kGround), "blended, supersampled");

  const RenderedFrame f = Render(usda, Request(true));
  EXPECT_EQ(f.stats.passes, (Passes{"shade", "transparent"}));
  ExpectColor(f.result, 32, 32, sl::hdsOver(kRed, 0.5f, kGround), "blended");
  ExpectColor(f.result, 4, 32, kGround, "ground beside the quad");
  EXPECT_NEAR(Pixel(f.result, 32, 32).a, 1.0f, 1e-5f);
  // The AOVs are the opaque surface's.
  EXPECT_EQ(PrimAt(f.result, 32, 32), "/World/Ground");
  EXPECT_NEAR(DepthAt(f.result, 32, 32), 6.0f, 1e-3f);
}

TEST(Opacity, BlendedQuadsCompositeBackToFront) {
  // "Near" comes first in the index's order; sorting draws "Far" first anyway.
  const std::string usda = Stage(Quad("Near", -0.5, 0.5, -0.5, 0.5, 0.5, Bound("Green")) +
                                     Quad("Far", -0.75, 0.75, -0.75, 0.75, 0.0, Bound("Red")),
                                 Preview("Green",
                                         "    color3f inputs:diffuseColor = (0, 1, 0)\n"
                                         "    float inputs:opacity = 0.5\n") +
                                     Preview("Red",
                                             "    color3f inputs:diffuseColor = (1, 0, 0)\n"
                                             "    float inputs:opacity = 0.5\n"));
  const RenderedFrame f = Render(usda, Request());
  const glm::vec3 far = sl::hdsOver(kRed, 0.5f, kGround);
  ExpectColor(f.result, 32, 32, sl::hdsOver(kGreen, 0.5f, far), "both quads");
  ExpectColor(f.result, 32, 10, far, "the far quad alone");
}

TEST(Opacity, OverTheBackgroundTheAlphaIsTheOpacity) {
  const std::string usda =
      "#usda 1.0\n(\n  upAxis = \"Y\"\n)\ndef Xform \"World\" {\n" + OrthoCamera(2.0) +
      Quad("Card", -0.5, 0.5, -0.5, 0.5, 0.0, Bound("Card")) + "def Scope \"Looks\" {\n" +
      Preview("Card",
              "    color3f inputs:diffuseColor = (1, 0, 0)\n"
              "    float inputs:opacity = 0.25\n") +
      "}\n}\n";
  const glm::vec4 p = Pixel(Render(usda, Request()).result, 32, 32);
  EXPECT_NEAR(p.a, 0.25f, 1e-3f);
  EXPECT_NEAR(p.r, 0.25f * kRed.r, 1e-3f);  // associated alpha, as the image writer expects
}

TEST(Opacity, MaterialXSurfacesBlendByTheirOpacity) {
  const std::string usda =
      "#usda 1.0\n(\n  upAxis = \"Y\"\n)\ndef Xform \"World\" {\n" + OrthoCamera(2.0) +
      Quad("Ground", -1.5, 1.5, -1.5, 1.5, -1.0, Bound("Ground")) +
      Quad("A", -1, 0, -1, 1, 0.0, Bound("Red")) + Quad("B", 0, 1, -1, 1, 0.0, Bound("Green")) +
      "def Scope \"Looks\" (\n  references = @" + kDir +
      "/looks.mtlx@</MaterialX/Materials>\n) {\n" +
      Preview("Ground", "    color3f inputs:diffuseColor = (0, 0, 1)\n") + "}\n}\n";
  const RenderedFrame f = Render(usda, Request());
  EXPECT_EQ(f.stats.passes, (Passes{"shade", "transparent"}));
  ExpectColor(f.result, 16, 32, sl::hdsOver(kRed, 0.5f, kGround), "standard_surface");
  ExpectColor(f.result, 48, 32, sl::hdsOver(kGreen, 0.5f, kGround), "open_pbr_surface");
}

TEST(Opacity, DisplayOpacityOfAnUnboundPrimBlends) {
  const std::string usda = Stage(Quad("Card", -0.5, 0.5, -0.5, 0.5, 0.0,
                                      "  color3f[] primvars:displayColor = [(1, 0, 0)]\n"
                                      "  float[] primvars:displayOpacity = [0.5]\n"),
                                 "");
  const RenderedFrame f = Render(usda, Request());
  EXPECT_EQ(f.stats.passes, (Passes{"shade", "transparent"}));
  ExpectColor(f.result, 32, 32, sl::hdsOver(kRed, 0.5f, kGround), "displayOpacity 0.5");
}

TEST(Opacity, OpaqueValuesKeepThePassesOfAnOpaqueStage) {
  // Opacity 1, a threshold every fragment passes, displayOpacity 1: nothing is transparent.
  const std::string usda =
      Stage(Quad("A", -1, 0, -1, 1, 0.0, Bound("A")) +
                Quad("B", 0, 1, -1, 1, 0.0,
                     "  color3f[] primvars:displayColor = [(1, 0, 0)]\n"
                     "  float[] primvars:displayOpacity = [1]\n"),
            Preview("A",
                    "    color3f inputs:diffuseColor = (1, 0, 0)\n    float inputs:opacity = 0.8\n"
                    "    float inputs:opacityThreshold = 0.5\n"));
  const RenderedFrame f = Render(usda, Request());
  EXPECT_EQ(f.stats.passes, Passes{"shade"});
  ExpectColor(f.result, 16, 32, kRed, "threshold below the opacity");
  ExpectColor(f.result, 48, 32, kRed, "displayOpacity 1");
}

TEST(Opacity, OutOfRangeOpacityClampsWithAWarningAndNanFallsBack) {
  // -0.5 clamps to 0: the quad vanishes; 1.5 clamps to 1: opaque; NaN: the fallback, 1.
  const std::string usda = Stage(
      Quad("A", -1, -0.34, -1, 1, 0.0, Bound("A")) +
          Quad("B", -0.33, 0.33, -1, 1, 0.0, Bound("B")) +
          Quad("C", 0.34, 1, -1, 1, 0.0, Bound("C")),
      Preview("A",
              "    color3f inputs:diffuseColor = (1, 0, 0)\n    float inputs:opacity = -0.5\n") +
          Preview("B",
                  "    color3f inputs:diffuseColor = (1, 0, 0)\n    float inputs:opacity = 1.5\n") +
          Preview("C",
                  "    color3f inputs:diffuseColor = (1, 0, 0)\n    float inputs:opacity = nan\n"));
  Diagnostics warnings;
  const RenderedFrame f = Render(usda, Request(), &warnings);
  ExpectColor(f.result, 8, 32, kGround, "opacity -0.5");
  ExpectColor(f.result, 32, 32, kRed, "opacity 1.5");
  ExpectColor(f.result, 56, 32, kRed, "opacity NaN");
  std::string text;
  for (const Diagnostic& d : warnings.All()) text += d.Format() + "\n";
  EXPECT_NE(text.find("inputs:opacity = -0.5"), std::string::npos) << text;
  EXPECT_NE(text.find("inputs:opacity = 1.5"), std::string::npos) << text;
  EXPECT_NE(text.find("'opacity' is NaN or infinite"), std::string::npos) << text;
}

TEST(Opacity, BlendedFramesAreNeverRelitCutoutFramesAreAndMatchDrawnOnes) {
  // Only the light moves: a frame without blending is relit from the kept surface.
  const std::string light =
      "def DistantLight \"Key\" {\n  float xformOp:rotateY.timeSamples = {1: 20, 2: 60}\n"
      "  uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n}\n";
  const std::string blended = Stage(light + Quad("Card", -0.5, 0.5, -0.5, 0.5, 0.0, Bound("Card")),
                                    Preview("Card",
                                            "    color3f inputs:diffuseColor = (1, 0, 0)\n"
                                            "    float inputs:opacity = 0.5\n"));
  const std::string cutout =
      Stage(light + Quad("Card", -1, 1, -1, 1, 0.0, Bound("Card")), CutoutLook("0.5"));
  auto frames = [](const std::string& usda, bool relight) {
    Diagnostics diag;
    auto stage = StageRender::FromText(usda, diag);
    std::vector<RenderedFrame> out(2);
    RenderRequest request = Request();
    request.relight = relight;
    for (int i = 0; i < 2; ++i) EXPECT_TRUE(stage->Render(1.0 + i, request, &out[size_t(i)]));
    return out;
  };
  EXPECT_EQ(frames(blended, true)[1].stats.passes, (Passes{"shade", "transparent"}));
  const std::vector<RenderedFrame> relit = frames(cutout, true), drawn = frames(cutout, false);
  EXPECT_EQ(relit[1].stats.passes, Passes{"relight"});
  ASSERT_EQ(relit[1].result.color.size(), drawn[1].result.color.size());
  float worst = 0.0f;
  for (size_t i = 0; i < drawn[1].result.color.size(); ++i)
    worst = std::max(worst, std::abs(relit[1].result.color[i] - drawn[1].result.color[i]));
  EXPECT_LT(worst, 1e-5f);
  ExpectColor(relit[1].result, 8, 32, glm::vec3(Pixel(drawn[1].result, 8, 32)), "cut part");
}

TEST(Opacity, GltfMaskAndBlendRenderAsTheirAlphaModesSay) {
  Diagnostics diag;
  auto stage = StageRender::FromFile(kDir + "/alpha_modes.gltf", diag);
  ASSERT_TRUE(stage);
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(stage->startTime(), Request(true), &f));
  EXPECT_FALSE(stage->diagnostics().HasErrors());
  EXPECT_EQ(f.stats.passes, (Passes{"shade", "transparent"}));
  // OPAQUE ignores the ground's alpha of 0.25.
  ExpectColor(f.result, 32, 2, kGround, "OPAQUE ground");
  EXPECT_NEAR(Pixel(f.result, 32, 2).a, 1.0f, 1e-5f);
  // MASK: the left half of the mask quad (x in [-1, -0.5]) is cut out, its right half is red.
  ExpectColor(f.result, 6, 32, kGround, "MASK, alpha 0");
  ExpectColor(f.result, 26, 32, kRed, "MASK, alpha 1");
  EXPECT_EQ(PrimAt(f.result, 6, 32).find("Ground") != std::string::npos, true)
      << PrimAt(f.result, 6, 32);
  // BLEND: half green over the ground.
  ExpectColor(f.result, 48, 32, sl::hdsOver(kGreen, 0.5f, kGround), "BLEND");
}

}  // namespace
}  // namespace hds::test
