// The light-space Lit-Sphere (6.5 - 6.6): frames, lookups, specular, transforms and offsets.
#include <gtest/gtest.h>

#include "shading/reference_shader.h"
#include "tests/shading/test_util.h"

namespace hds {
namespace {

const glm::vec3 Vx(1, 0, 0), Vy(0, 1, 0), Vz(0, 0, 1);

// A map whose disk is split in four sectors around θ = 0 (red), 90° (green), 180° (blue),
// 270° (white); st (0, 0) is the bottom-left texel.
Texture SectorMap(int size = 64) {
  std::vector<float> texels;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      glm::vec2 uv((x + 0.5f) / size * 2.0f - 1.0f, (y + 0.5f) / size * 2.0f - 1.0f);
      float theta = std::atan2(uv.y, uv.x);
      int sector = static_cast<int>(std::floor((theta + sl::HDS_PI / 4) / (sl::HDS_PI / 2))) & 3;
      glm::vec3 c = sector == 0   ? glm::vec3(1, 0, 0)
                    : sector == 1 ? glm::vec3(0, 1, 0)
                    : sector == 2 ? glm::vec3(0, 0, 1)
                                  : glm::vec3(1, 1, 1);
      texels.insert(texels.end(), {c.x, c.y, c.z});
    }
  }
  return Texture::FromTexels(size, size, 3, texels);
}

glm::vec3 ShadeWithMap(const Texture& map, glm::vec3 N, glm::vec3 L) {
  PixelInputs in;
  in.N = glm::normalize(N);
  in.V = Vz;
  LitSphereTextures tex;
  tex.diffuseMap = &map;
  sl::LitSphereParams p = test::DefaultLitSphere();
  p.specularModel = sl::HDS_SPECULAR_NONE;
  return ShadeLitSpherePixel(p, in, CameraFrame{}, {test::DistantLight(L)}, tex);
}

TEST(LitSphere, SectorMapLandsInTheExpectedDirectionAroundTheLightsProjection) {
  Texture map = SectorMap();
  // Frontal light: the light view is the camera view; screen up reads the map's top.
  glm::vec3 L = Vz;
  EXPECT_EQ(ShadeWithMap(map, L + 0.5f * Vy, L), glm::vec3(0, 1, 0));
  EXPECT_EQ(ShadeWithMap(map, L + 0.5f * Vx, L), glm::vec3(1, 0, 0));
  EXPECT_EQ(ShadeWithMap(map, L - 0.5f * Vx, L), glm::vec3(0, 0, 1));
  EXPECT_EQ(ShadeWithMap(map, L - 0.5f * Vy, L), glm::vec3(1, 1, 1));
  // Light from the upper right: the minimum rotation keeps screen up as the map's up around the
  // light's spot, and "away from the screen center" (the rotated Vx) as the map's right.
  L = glm::normalize(glm::vec3(1, 0, 1));
  sl::LightSpaceFrame f = sl::hdsLightViewFrame(L, Vx, Vy, Vz);
  EXPECT_NEAR(glm::dot(f.y, Vy), 1.0f, 1e-6f);
  EXPECT_EQ(ShadeWithMap(map, L + 0.5f * Vy, L), glm::vec3(0, 1, 0));
  EXPECT_EQ(ShadeWithMap(map, L + 0.5f * f.x, L), glm::vec3(1, 0, 0));
}

TEST(LitSphere, PolarLookupFollowsEq63) {
  sl::LightSpaceFrame f = sl::hdsLightViewFrame(Vz, Vx, Vy, Vz);
  // N at 60° from L toward Vy: r = 60/180, θ = 90°.
  glm::vec3 N(0, std::sin(glm::radians(60.0f)), std::cos(glm::radians(60.0f)));
  glm::vec2 polar = sl::hdsLitSpherePolar(sl::hdsToLightSpace(N, f));
  EXPECT_NEAR(polar.x, 1.0f / 3.0f, 1e-6f);
  EXPECT_NEAR(polar.y, sl::HDS_PI / 2, 1e-6f);
  // The terminator (N ⊥ L) is r = 1/2.
  EXPECT_NEAR(sl::hdsLitSpherePolar(sl::hdsToLightSpace(Vx, f)).x, 0.5f, 1e-6f);
}

TEST(LitSphere, ViewOrientationIsTheClassicMatcap) {
  sl::LitSphereParams p = test::DefaultLitSphere();
  p.orientation = sl::HDS_ORIENT_VIEW;
  glm::vec3 N = glm::normalize(glm::vec3(0.3f, -0.4f, 0.8f));
  // The light does not matter (Eq. 6.1).
  for (glm::vec3 L : {Vz, Vx, -Vz}) {
    sl::LitSphereCoords c = sl::hdsLitSphereCoords(p, N, Vz, L, Vx, Vy, Vz, Vx, Vy, 0.0f);
    EXPECT_NEAR(c.diffuseSt.x, N.x * 0.5f + 0.5f, 1e-6f);
    EXPECT_NEAR(c.diffuseSt.y, N.y * 0.5f + 0.5f, 1e-6f);
  }
}

TEST(LitSphere, TangentOrientationFollowsTheTangent) {
  glm::vec3 T = glm::normalize(glm::vec3(1, 1, 0));
  sl::LightSpaceFrame f = sl::hdsTangentFrame(Vz, T, glm::vec3(-T.y, T.x, 0));
  EXPECT_NEAR(glm::dot(f.x, T), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(f.y, glm::cross(Vz, T)), 1.0f, 1e-6f);
  // T parallel to the light: the bitangent decides, frame stays orthonormal.
  sl::LightSpaceFrame g = sl::hdsTangentFrame(Vz, Vz, Vy);
  EXPECT_NEAR(glm::length(g.x), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(g.x, Vz), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(g.y, Vy), 1.0f, 1e-6f);
}

TEST(LitSphere, BlinnHighlightCentersOnTheHalfVectorPhongOnTheMirrorDirection) {
  glm::vec3 L = glm::normalize(glm::vec3(1, 0, 1));
  glm::vec3 H = glm::normalize(L + Vz);
  sl::LitSphereParams p = test::DefaultLitSphere();
  sl::LitSphereCoords c = sl::hdsLitSphereCoords(p, H, Vz, L, Vx, Vy, Vz, Vx, Vy, 0.0f);
  EXPECT_NEAR(c.specularSt.x, 0.5f, 1e-5f);
  EXPECT_NEAR(c.specularSt.y, 0.5f, 1e-5f);
  EXPECT_EQ(c.specularVisible, 1.0f);
  p.specularModel = sl::HDS_SPECULAR_PHONG;
  c = sl::hdsLitSphereCoords(p, H, Vz, L, Vx, Vy, Vz, Vx, Vy, 0.0f);  // V' = L at N = H
  EXPECT_NEAR(c.specularSt.x, 0.5f, 1e-5f);
  EXPECT_NEAR(c.specularSt.y, 0.5f, 1e-5f);
}

TEST(LitSphere, HighlightTransformsTranslateRotateScale) {
  glm::vec2 t = sl::hdsHighlightTransform(glm::vec2(0.2f, 0.1f), glm::vec2(0.2f, 0.1f), 0.0f,
                                          glm::vec2(1.0f));
  EXPECT_NEAR(glm::length(t), 0.0f, 1e-6f);  // the highlight center moved to (0.2, 0.1)
  glm::vec2 r = sl::hdsHighlightTransform(glm::vec2(0.0f, 0.5f), glm::vec2(0.0f),
                                          glm::radians(90.0f), glm::vec2(1.0f));
  EXPECT_NEAR(r.x, 0.5f, 1e-6f);  // what was painted at θ = 0 now shows at θ = 90°
  EXPECT_NEAR(r.y, 0.0f, 1e-6f);
  glm::vec2 s = sl::hdsHighlightTransform(glm::vec2(0.25f, 0.25f), glm::vec2(0.0f), 0.0f,
                                          glm::vec2(0.5f, 2.0f));
  EXPECT_NEAR(s.x, 0.5f, 1e-6f);
  EXPECT_NEAR(s.y, 0.125f, 1e-6f);
}

TEST(LitSphere, OffsetOnRadiusFollowsEq69) {
  for (float r : {0.0f, 0.3f, 0.7f, 1.0f}) {
    EXPECT_FLOAT_EQ(sl::hdsOffsetRadius(r, 0.0f), r);
    EXPECT_FLOAT_EQ(sl::hdsOffsetRadius(r, 1.0f), 0.0f);
    EXPECT_FLOAT_EQ(sl::hdsOffsetRadius(r, -1.0f), 1.0f);
    EXPECT_FLOAT_EQ(sl::hdsOffsetRadius(r, 3.0f), 0.0f);  // h clamped to [-1, 1]
    EXPECT_NEAR(sl::hdsOffsetRadius(r, 0.5f), 0.5f * r, 1e-6f);
    EXPECT_NEAR(sl::hdsOffsetRadius(r, -0.5f), 0.5f * (r - 1.0f) + 1.0f, 1e-6f);
  }
  float prev = sl::hdsOffsetRadius(0.4f, -1.0f);
  for (int i = -100; i <= 100; ++i) {  // brighter h, smaller r', continuously
    float rp = sl::hdsOffsetRadius(0.4f, i / 100.0f);
    EXPECT_LE(rp, prev);
    EXPECT_LT(prev - rp, 0.03f);
    prev = rp;
  }
}

TEST(LitSphere, RimGlowsAtTheSilhouetteAndStrokesCenterOnGray) {
  glm::vec3 silhouette(1, 0, 0), facing = Vz;
  float mu = 0.8f, eta = glm::radians(40.0f);
  EXPECT_NEAR(sl::hdsRimOffset(silhouette, Vz, mu, eta), mu, 1e-6f);
  EXPECT_EQ(sl::hdsRimOffset(facing, Vz, mu, eta), 0.0f);
  glm::vec3 at20(std::cos(glm::radians(20.0f)), 0, std::sin(glm::radians(20.0f)));  // ψ = 20°
  EXPECT_NEAR(sl::hdsRimOffset(at20, Vz, mu, eta), mu * 0.5f, 1e-5f);
  EXPECT_NEAR(sl::hdsRimOffset(silhouette, Vz, -mu, eta), -mu, 1e-6f);  // darkening
  EXPECT_EQ(sl::hdsStrokeOffset(0.5f, 1.0f), 0.0f);
  EXPECT_EQ(sl::hdsStrokeOffset(1.0f, 0.7f), 0.7f);
  EXPECT_EQ(sl::hdsStrokeOffset(0.0f, 0.7f), -0.7f);
}

TEST(LitSphere, OneLightIsExactlyTheSingleLightModelAndLayersBlendByBrightness) {
  Texture map = SectorMap();
  PixelInputs in;
  in.N = glm::normalize(glm::vec3(0.2f, 0.5f, 1.0f));
  in.V = Vz;
  LitSphereTextures tex;
  tex.diffuseMap = &map;
  sl::LitSphereParams p = test::DefaultLitSphere();
  sl::ShadingLight a = test::DistantLight(glm::vec3(0.1f, 0.0f, 1.0f));
  a.radiance = glm::vec3(0.7f, 0.8f, 0.9f);
  glm::vec3 one = ShadeLitSpherePixel(p, in, CameraFrame{}, {a}, tex);
  sl::LitSphereCoords c = sl::hdsLitSphereCoords(p, in.N, in.V, a.dw, Vx, Vy, Vz, Vx, Vy, 0.0f);
  glm::vec3 single =
      sl::hdsLitSphereLayer(map.Sample(c.diffuseSt, TextureFilter::Bilinear, TextureWrap::Clamp),
                            glm::vec4(0.0f), 0.0f, a.radiance);
  EXPECT_EQ(one, single);
  // A second, black light changes nothing; a light behind the point weighs less than one in
  // front.
  sl::ShadingLight black = test::DistantLight(glm::vec3(-1, 0, 0.2f));
  black.radiance = glm::vec3(0.0f);
  glm::vec3 two = ShadeLitSpherePixel(p, in, CameraFrame{}, {a, black}, tex);
  EXPECT_NEAR(glm::length(two - one), 0.0f, 1e-6f);
  sl::ShadingLight back = test::DistantLight(-in.N + glm::vec3(0.05f, 0, 0));
  float wFront = sl::hdsLitSphereLightWeight(in.N, a.dw, a.radiance);
  float wBack = sl::hdsLitSphereLightWeight(in.N, back.dw, back.radiance);
  EXPECT_GT(wFront, 5.0f * wBack);
}

TEST(LitSphere, SpecularIsCompositedOverDiffuseByItsAlpha) {
  glm::vec4 diffuse(0.2f, 0.4f, 0.6f, 1.0f);
  glm::vec4 spec(0.5f, 0.5f, 0.5f, 0.5f);  // associated alpha: white at 50 %
  glm::vec3 c = sl::hdsLitSphereLayer(diffuse, spec, 1.0f, glm::vec3(2.0f));
  EXPECT_NEAR(c.x, 2.0f * (0.5f + 0.1f), 1e-6f);
  EXPECT_NEAR(c.z, 2.0f * (0.5f + 0.3f), 1e-6f);
  glm::vec3 hidden = sl::hdsLitSphereLayer(diffuse, spec, 0.0f, glm::vec3(1.0f));
  EXPECT_NEAR(glm::length(hidden - glm::vec3(diffuse)), 0.0f, 1e-6f);
}

}  // namespace
}  // namespace hds
