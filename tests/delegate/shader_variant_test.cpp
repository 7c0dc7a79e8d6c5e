// Shader variants (delegate/shader_variant.h): the compile-time light facts change nothing a
// pixel shows, and the programs of a sequence are compiled once.
#include "delegate/shader_variant.h"

#include <gtest/gtest.h>

#include "shading/reference_shader.h"
#include "shading/toon_material.h"
#include "tests/delegate/render_fixture.h"
#include "tests/shading/test_util.h"

namespace hds {
namespace {

// A point light with a cone and auto-oriented straight lighting: every feature bit set.
sl::ShadingLight SpotStraightLight() {
  sl::ShadingLight l = test::PointLight(glm::vec3(0.3f, 0.2f, 2.0f));
  l.hasCone = true;
  l.coneAngle = 0.4f;
  l.coneSoftness = 0.2f;
  l.straightAmount = 0.8f;
  l.straightR1 = 0.2f;
  l.straightR2 = 0.6f;
  l.straightAutoOrient = true;
  return l;
}

sl::ToonParams FourToneRamp() {
  ToonMaterial m;
  m.diffuseRamp.positions = {-1.0f, -0.2f, 0.3f, 0.7f};
  m.diffuseRamp.colors = {glm::vec3(0.1f), glm::vec3(0.3f), glm::vec3(0.6f), glm::vec3(1.0f)};
  m.diffuseRamp.interpolation = RampInterpolation::Linear;  // any change of L·N shows
  return ToShaderParams(m);
}

// Pixels of a unit sphere seen from +Z.
std::vector<PixelInputs> SpherePixels() {
  std::vector<PixelInputs> pixels;
  for (int y = -8; y <= 8; ++y)
    for (int x = -8; x <= 8; ++x) {
      const glm::vec2 p(x / 8.5f, y / 8.5f);
      if (glm::dot(p, p) >= 1.0f) continue;
      PixelInputs in;
      in.N = glm::vec3(p, std::sqrt(1.0f - glm::dot(p, p)));
      in.P = in.N;
      in.V = glm::vec3(0, 0, 1);
      pixels.push_back(in);
    }
  return pixels;
}

TEST(ShaderVariant, FoldingALightsOwnFeaturesChangesNoPixel) {
  const sl::ToonParams toon = FourToneRamp();
  for (int drop : {0, sl::HDS_LIGHT_FEATURE_CONE, sl::HDS_LIGHT_FEATURE_STRAIGHT}) {
    sl::ShadingLight light = SpotStraightLight();
    light.hasCone = drop != sl::HDS_LIGHT_FEATURE_STRAIGHT;  // the cone would hide the change
    const sl::ShadingLight folded =
        sl::hdsLightWithFeatures(light, sl::hdsLightFeatures(light) & ~drop);
    int differing = 0;
    for (const PixelInputs& in : SpherePixels())
      differing += ShadeToonPixel(toon, in, {light}) != ShadeToonPixel(toon, in, {folded});
    if (drop == 0)
      EXPECT_EQ(differing, 0) << "a light's own features must leave every pixel as it was";
    else  // the folding is real: dropping a feature the light uses changes what it lights
      EXPECT_GT(differing, 0) << "feature bit " << drop;
  }
}

TEST(ShaderVariant, DefinesNameTheLightsAndRamps) {
  sl::ShadingLight distant{};
  distant.type = sl::HDS_LIGHT_DISTANT;
  const std::vector<std::string> lights = LightVariantDefines({SpotStraightLight(), distant});
  ASSERT_EQ(lights.size(), 2u);
  EXPECT_EQ(lights[0], "HDS_LIGHT_COUNT 2");
  EXPECT_EQ(lights[1], "HDS_LIGHT_FEATURES int[](15, 0)");
  EXPECT_EQ(LightVariantDefines({}), std::vector<std::string>{"HDS_LIGHT_COUNT 0"});

  sl::ToonParams toon = FourToneRamp();
  toon.specularModel = sl::HDS_SPECULAR_NONE;
  const std::vector<std::string> ramps = ToonVariantDefines(toon);
  EXPECT_NE(std::find(ramps.begin(), ramps.end(), "HDS_DIFFUSE_TONES 4"), ramps.end());
  EXPECT_NE(std::find(ramps.begin(), ramps.end(), "HDS_SPECULAR_TONES 0"), ramps.end());
}

// A straight-light amount keyed from 0 to 1: frames of an unchanged setup compile nothing, the
// change shows at once, and every frame matches a fresh render of the same time (nothing of the
// previous setup's program is kept).
TEST(ShaderVariant, ASetupChangeCompilesOnceAndRendersLikeAFreshStage) {
  const std::string stage = R"(#usda 1.0
(
    startTimeCode = 1
    endTimeCode = 4
)
)" + test::UvSphereMesh("Ball", 48, 24) +
                            R"(
def SphereLight "Key" (
    prepend apiSchemas = ["StylizedStraightLightAPI"]
)
{
    float inputs:intensity = 1
    float stylized:straight:amount.timeSamples = { 1: 0, 2: 0, 3: 1, 4: 1 }
    double3 xformOp:translate = (0.5, 3, 1)  # high: straight lighting moves the terminator a lot
    uniform token[] xformOpOrder = ["xformOp:translate"]
}
)";
  Diagnostics diag;
  auto sequence = test::StageRender::FromText(stage, diag);
  ASSERT_TRUE(sequence);
  RenderRequest request;
  request.resolution = glm::ivec2(64, 64);
  std::vector<int> compiled;
  std::vector<std::vector<float>> colors;
  for (int frame = 1; frame <= 4; ++frame) {
    test::RenderedFrame seq, fresh;
    ASSERT_TRUE(sequence->Render(frame, request, &seq));
    compiled.push_back(seq.stats.compiledPrograms);
    colors.push_back(seq.result.color);
    Diagnostics freshDiag;
    auto single = test::StageRender::FromText(stage, freshDiag);
    ASSERT_TRUE(single && single->Render(frame, request, &fresh));
    EXPECT_EQ(seq.result.color, fresh.result.color) << "frame " << frame;
  }
  EXPECT_NE(colors[1], colors[2]) << "straight lighting switched on at frame 3";
  EXPECT_EQ(compiled[1], 0) << "same setup as frame 1";
  EXPECT_EQ(compiled[3], 0) << "same setup as frame 3";
}

}  // namespace
}  // namespace hds
