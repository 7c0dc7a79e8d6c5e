// The CPU reference of full pixels: toon with texture and straight light, lit sphere with maps.
#include "shading/reference_shader.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "tests/shading/test_util.h"

namespace hds {
namespace {

TEST(ReferenceShader, ToonPixelWithTextureAndLightData) {
  ToonMaterial m;  // default: 0.35 below L·N = 0, 1 above
  m.specularModel = SpecularModel::None;
  m.diffuseColor = glm::vec3(0.5f, 1.0f, 1.0f);
  sl::ToonParams p = ToShaderParams(m);
  LightData light;
  light.type = LightType::Distant;  // shines along its -Z: toward -Z, so L = +Z
  light.color = glm::vec3(1.0f, 0.5f, 1.0f);
  light.intensity = 2.0f;
  light.exposure = -1.0f;
  sl::ShadingLight sl = ToShadingLight(light);
  EXPECT_EQ(sl.dw, glm::vec3(0, 0, 1));
  Texture tex = Texture::FromTexels(2, 1, 3, {1, 1, 1, 0.2f, 0.2f, 0.2f});
  PixelInputs in;
  in.N = glm::vec3(0, 0, 1);
  in.st = glm::vec2(0.25f, 0.5f);  // the white texel
  glm::vec3 c = ShadeToonPixel(p, in, {sl}, &tex);
  EXPECT_NEAR(c.x, 0.5f, 1e-6f);  // lit tone 1 × radiance (1, 0.5, 1) × diffuseColor
  EXPECT_NEAR(c.y, 0.5f, 1e-6f);
  in.N = glm::vec3(0, 0, -1);
  in.st = glm::vec2(0.75f, 0.5f);
  c = ShadeToonPixel(p, in, {sl}, &tex);
  EXPECT_NEAR(c.z, 0.35f * 0.2f, 1e-6f);
}

TEST(ReferenceShader, StraightLightApiReachesTheShader) {
  LightData light;
  light.type = LightType::Sphere;
  light.worldTransform = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 1));
  light.straight = StraightLightParams{1.0f, 0.3f, 0.7f, false};
  sl::ShadingLight s = ToShadingLight(light);
  EXPECT_EQ(s.straightAmount, 1.0f);
  EXPECT_EQ(s.position, glm::vec3(0, 0, 1));
  ToonMaterial m;
  m.specularModel = SpecularModel::None;
  m.diffuseRamp.positions = {-1.0f, 0.8f};
  sl::ToonParams p = ToShaderParams(m);
  // Along dv the lit band does not end (straight), across it ends at 0.75.
  PixelInputs in;
  in.N = glm::vec3(0, 0, 1);
  in.P = glm::vec3(0.0f, 5.0f, 0.0f);
  EXPECT_EQ(ShadeToonPixel(p, in, {s}), glm::vec3(1.0f));
  in.P = glm::vec3(0.8f, 0.0f, 0.0f);
  EXPECT_EQ(ShadeToonPixel(p, in, {s}), glm::vec3(0.35f));
}

TEST(ReferenceShader, LitSphereWithoutLightsShowsTheRim) {
  Texture map = Texture::FromTexels(2, 1, 3, {0.1f, 0.1f, 0.1f, 0.9f, 0.9f, 0.9f});
  LitSphereTextures t;
  t.diffuseMap = &map;
  PixelInputs in;
  glm::vec3 c = ShadeLitSpherePixel(test::DefaultLitSphere(), in, CameraFrame{}, {}, t);
  EXPECT_EQ(c, glm::vec3(0.9f));  // st (1, 0.5): the right edge texel
}

}  // namespace
}  // namespace hds
