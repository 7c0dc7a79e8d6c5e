// Light scaling, cones, brightness terms and light combination of the toon model.
#include <gtest/gtest.h>

#include "tests/shading/test_util.h"

namespace hds {
namespace {

sl::ToonParams TwoTone() {
  sl::ToonParams p;
  p.diffuseRamp =
      test::MakeRamp({{-1.0f, glm::vec3(0.2f)}, {0.0f, glm::vec3(0.9f)}}, sl::HDS_RAMP_CONSTANT);
  p.specularRamp =
      test::MakeRamp({{-1.0f, glm::vec3(0.0f)}, {0.95f, glm::vec3(0.5f)}}, sl::HDS_RAMP_CONSTANT);
  p.specularModel = sl::HDS_SPECULAR_BLINN;
  p.lightCombine = sl::HDS_COMBINE_MAX;
  p.diffuseColor = glm::vec3(1.0f);
  for (int i = 0; i < HDS_MAX_TONES; ++i) {
    p.diffuseEffects.edgeWidth[i] = p.diffuseEffects.edgeHeight[i] = 0.0f;
    p.diffuseEffects.detailStrength[i] = p.diffuseEffects.detailFrequency[i] = 0.0f;
  }
  p.specularEffects = p.diffuseEffects;
  return p;
}

sl::ToonSurface Surface(glm::vec3 N, glm::vec3 V) {
  sl::ToonSurface s;
  s.P = glm::vec3(0.0f);
  s.N = N;
  s.V = V;
  s.diffuseOffset = s.specularOffset = s.E = s.D = 0.0f;
  return s;
}

glm::vec3 Shade(const sl::ToonParams& p, const sl::ToonSurface& s,
                const std::vector<sl::ShadingLight>& lights) {
  sl::ToonAccum a = sl::hdsToonAccumBegin();
  for (const auto& l : lights) {
    a = sl::hdsToonAccumAdd(
        a, sl::hdsToonLight(p, s, l, sl::hdsZeroToneOffsets(), sl::hdsZeroToneOffsets()),
        p.lightCombine);
  }
  return sl::hdsToonResolve(a, p, glm::vec3(1.0f));
}

TEST(Lighting, RadianceIsColorTimesIntensityTimesTwoToTheExposure) {
  EXPECT_EQ(sl::hdsLightRadiance(glm::vec3(1.0f), 1.0f, 0.0f), glm::vec3(1.0f));
  glm::vec3 r = sl::hdsLightRadiance(glm::vec3(1.0f, 0.5f, 0.25f), 3.0f, 2.0f);
  EXPECT_NEAR(r.x, 12.0f, 1e-5f);
  EXPECT_NEAR(r.y, 6.0f, 1e-5f);
  EXPECT_NEAR(r.z, 3.0f, 1e-5f);
}

TEST(Lighting, WhiteUnitLightShowsRampColorsExactlyWithoutFalloff) {
  sl::ToonParams p = TwoTone();
  p.specularModel = sl::HDS_SPECULAR_NONE;
  glm::vec3 N(0, 0, 1);
  // A point light far away and one close: the same tone (no distance falloff).
  for (float d : {0.5f, 50.0f}) {
    glm::vec3 c = Shade(p, Surface(N, N), {test::PointLight(glm::vec3(0, 0, d))});
    EXPECT_EQ(c, glm::vec3(0.9f));
  }
  EXPECT_EQ(Shade(p, Surface(N, N), {test::PointLight(glm::vec3(0, 0, -1))}), glm::vec3(0.2f));
  EXPECT_EQ(Shade(p, Surface(N, N), {}), glm::vec3(0.2f));  // no light: the first tone
}

TEST(Lighting, SpecularIsAddedOverDiffuse) {
  sl::ToonParams p = TwoTone();
  glm::vec3 N(0, 0, 1);
  glm::vec3 c = Shade(p, Surface(N, N), {test::DistantLight(N)});
  EXPECT_NEAR(c.x, 0.9f + 0.5f, 1e-6f);
  p.specularModel = sl::HDS_SPECULAR_PHONG;
  EXPECT_NEAR(Shade(p, Surface(N, N), {test::DistantLight(N)}).x, 1.4f, 1e-6f);
}

TEST(Lighting, MaxCombineKeepsTheBrightestLightsToneAddSums) {
  sl::ToonParams p = TwoTone();
  p.specularModel = sl::HDS_SPECULAR_NONE;
  glm::vec3 N(0, 0, 1);
  sl::ShadingLight red = test::DistantLight(glm::vec3(0.3f, 0, 1));
  red.radiance = glm::vec3(1, 0, 0);
  sl::ShadingLight white = test::DistantLight(glm::vec3(-0.3f, 0, 1));
  glm::vec3 mx = Shade(p, Surface(N, N), {red, white});
  EXPECT_EQ(mx, glm::vec3(0.9f));  // the white light's lit tone, never over-exposed
  p.lightCombine = sl::HDS_COMBINE_ADD;
  glm::vec3 add = Shade(p, Surface(N, N), {red, white});
  EXPECT_NEAR(add.x, 1.8f, 1e-6f);
  EXPECT_NEAR(add.y, 0.9f, 1e-6f);
}

TEST(Lighting, SpotConeHardAndSoftEdges) {
  sl::ShadingLight spot = test::PointLight(glm::vec3(0, 0, 1));  // shines along -dw = -Z
  spot.hasCone = true;
  spot.coneAngle = glm::radians(30.0f);
  spot.coneSoftness = 0.0f;
  auto weightAt = [&](float deg) {
    glm::vec3 P(std::tan(glm::radians(deg)), 0, 0);
    return sl::hdsConeWeight(spot, sl::hdsLightVector(spot, P, glm::vec3(0, 0, 1)));
  };
  EXPECT_EQ(weightAt(29.0f), 1.0f);
  EXPECT_EQ(weightAt(31.0f), 0.0f);
  spot.coneSoftness = 0.5f;  // falls off between 15 and 30 degrees
  EXPECT_EQ(weightAt(14.0f), 1.0f);
  EXPECT_NEAR(weightAt(22.5f), 0.5f, 1e-3f);
  EXPECT_EQ(weightAt(31.0f), 0.0f);
  // Outside the cone the first tone shows.
  sl::ToonParams p = TwoTone();
  p.specularModel = sl::HDS_SPECULAR_NONE;
  spot.coneSoftness = 0.0f;
  sl::ToonSurface s = Surface(glm::vec3(0, 0, 1), glm::vec3(0, 0, 1));
  s.P = glm::vec3(2.0f, 0, 0);
  EXPECT_EQ(Shade(p, s, {spot}), glm::vec3(0.2f));
}

TEST(Lighting, OffsetsAddToBrightnessTerms) {
  glm::vec3 N(0, 0, 1), L = glm::normalize(glm::vec3(1, 0, 1));
  EXPECT_NEAR(sl::hdsDiffuseBrightness(L, N, 0.25f), std::sqrt(0.5f) + 0.25f, 1e-6f);
  glm::vec3 V(0, 0, 1);
  float blinn = sl::hdsSpecularBrightness(L, N, V, sl::HDS_SPECULAR_BLINN, -0.1f);
  EXPECT_NEAR(blinn, std::cos(glm::radians(22.5f)) - 0.1f, 1e-6f);
  float phong = sl::hdsSpecularBrightness(L, N, V, sl::HDS_SPECULAR_PHONG, 0.0f);
  EXPECT_NEAR(phong, std::sqrt(0.5f), 1e-6f);
}

}  // namespace
}  // namespace hds
