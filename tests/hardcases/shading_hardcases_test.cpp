// Numerical hard cases of the shading formulas (shading/glsl/*.glsl through glsl_cpp.h): every
// output finite, documented fallbacks, stated continuity bounds.
#include <gtest/gtest.h>

#include <functional>
#include <glm/gtc/matrix_transform.hpp>

#include "tests/shading/test_util.h"

namespace hds {
namespace {

using test::Finite;
const glm::vec3 Vx(1, 0, 0), Vy(0, 1, 0), Vz(0, 0, 1);

TEST(HardCases, AcosArgumentsJustOutsideTheDomain) {
  float above = 1.0f + 1e-7f;  // rounds to 1 + 2^-23
  float below = -1.0f - 1e-7f;
  EXPECT_GT(above, 1.0f);
  EXPECT_TRUE(std::isnan(std::acos(above)));  // what the raw function would give
  EXPECT_EQ(sl::safeAcos(above), 0.0f);
  EXPECT_FLOAT_EQ(sl::safeAcos(below), sl::HDS_PI);
  // The formulas that take an arccos stay finite with such arguments.
  glm::vec3 longN = glm::vec3(0, 0, above);
  EXPECT_TRUE(std::isfinite(sl::hdsRimOffset(longN, Vz, 1.0f, glm::radians(30.0f))));
  EXPECT_TRUE(std::isfinite(sl::hdsHalfVectorBlend(glm::vec3(0, 0, below), Vz)));
  EXPECT_TRUE(Finite(sl::hdsLitSpherePolar(longN)));
  EXPECT_TRUE(Finite(sl::hdsLitSpherePolar(glm::vec3(0, 0, below))));
  EXPECT_TRUE(std::isfinite(sl::hdsEdgeOffset(above, 0.3f, 0.5f)));
}

TEST(HardCases, SafeNormalizeOfZeroGivesTheFallback) {
  EXPECT_EQ(sl::safeNormalize(glm::vec3(0.0f), Vy), Vy);
  EXPECT_EQ(sl::safeNormalize(glm::vec3(1e-20f), Vy), Vy);
  EXPECT_NEAR(glm::length(sl::safeNormalize(glm::vec3(1e-10f, 0, 0), Vy)), 1.0f, 1e-6f);
}

TEST(HardCases, HermiteWithEqualAndReversedEdges) {
  EXPECT_EQ(sl::hdsHermite(0.5f, 0.5f, 0.5f), 1.0f);
  EXPECT_EQ(sl::hdsHermite(0.49f, 0.5f, 0.5f), 0.0f);
  EXPECT_EQ(sl::hdsHermite(0.0f, 1.0f, 0.0f), 1.0f);  // a > b: falls from 1 to 0
  EXPECT_EQ(sl::hdsHermite(1.0f, 1.0f, 0.0f), 0.0f);
  EXPECT_NEAR(sl::hdsHermite(0.5f, 1.0f, 0.0f), 0.5f, 1e-6f);
}

TEST(HardCases, LitSphereNormalEqualToLightAndOpposite) {
  sl::LitSphereParams p = test::DefaultLitSphere();
  for (glm::vec3 L : {Vz, glm::normalize(glm::vec3(1, 1, 1)), -Vz}) {
    sl::LitSphereCoords same = sl::hdsLitSphereCoords(p, L, Vz, L, Vx, Vy, Vz, Vx, Vy, 0.0f);
    ASSERT_TRUE(Finite(same.diffuseSt) && Finite(same.specularSt));
    EXPECT_NEAR(same.diffuseSt.x, 0.5f, 1e-6f);  // r = 0: the map's center, any θ
    EXPECT_NEAR(same.diffuseSt.y, 0.5f, 1e-6f);
    sl::LitSphereCoords opposite = sl::hdsLitSphereCoords(p, -L, Vz, L, Vx, Vy, Vz, Vx, Vy, 0.0f);
    ASSERT_TRUE(Finite(opposite.diffuseSt) && Finite(opposite.specularSt));
    // r = 1, θ undefined: the rim at θ = 0.
    EXPECT_NEAR(opposite.diffuseSt.x, 1.0f, 1e-6f);
    EXPECT_NEAR(opposite.diffuseSt.y, 0.5f, 1e-6f);
  }
  // Next to N = L the lookup is continuous: within 0.001 rad of L, within 0.001 of the center.
  glm::vec3 nearL = glm::normalize(Vz + glm::vec3(1e-3f, -5e-4f, 0));
  glm::vec2 st = sl::hdsLitSphereCoords(p, nearL, Vz, Vz, Vx, Vy, Vz, Vx, Vy, 0.0f).diffuseSt;
  EXPECT_LT(glm::length(st - glm::vec2(0.5f)), 1e-3f);
}

TEST(HardCases, LightOppositeTheViewHasTheDocumentedFrame) {
  sl::LightSpaceFrame f = sl::hdsLightViewFrame(-Vz, Vx, Vy, Vz);
  // Half turn about the camera's up axis.
  EXPECT_NEAR(glm::dot(f.x, -Vx), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(f.y, Vy), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(f.z, -Vz), 1.0f, 1e-6f);
  sl::LitSphereParams p = test::DefaultLitSphere();
  for (int i = 0; i < 50; ++i) {
    glm::vec3 N = glm::normalize(glm::vec3(std::sin(i * 0.7f), std::cos(i * 1.3f), 0.3f + i % 5));
    for (int model : {sl::HDS_SPECULAR_BLINN, sl::HDS_SPECULAR_PHONG}) {
      p.specularModel = model;
      sl::LitSphereCoords c = sl::hdsLitSphereCoords(p, N, Vz, -Vz, Vx, Vy, Vz, Vx, Vy, 0.0f);
      EXPECT_TRUE(Finite(c.diffuseSt) && Finite(c.specularSt));
    }
  }
}

TEST(HardCases, BlinnHalfVectorWithLightOppositeTheView) {
  glm::vec3 H = sl::hdsHalfVector(-Vz, Vz);
  EXPECT_TRUE(Finite(H));
  EXPECT_EQ(H, -Vz);  // the fallback is L
  glm::vec3 Hp = sl::hdsModifiedHalfVector(-Vz, Vz);
  EXPECT_NEAR(glm::length(Hp - (-Vz)), 0.0f, 1e-6f);  // t = 0 at L·V = -1: H' = L
  float s = sl::hdsSpecularBrightness(-Vz, Vz, Vz, sl::HDS_SPECULAR_BLINN, 0.0f);
  EXPECT_TRUE(std::isfinite(s));
}

TEST(HardCases, HalfVectorBlendAtItsClamps) {
  auto lightAt = [](float deg) {
    return glm::vec3(std::sin(glm::radians(deg)), 0.0f, std::cos(glm::radians(deg)));
  };
  EXPECT_EQ(sl::hdsHalfVectorBlend(Vz, Vz), 1.0f);              // 2π/π = 2, clamped
  EXPECT_EQ(sl::hdsHalfVectorBlend(lightAt(90.0f), Vz), 1.0f);  // L·V = 0: the blend starts
  EXPECT_NEAR(sl::hdsHalfVectorBlend(lightAt(120.0f), Vz), 2.0f / 3.0f, 1e-5f);
  EXPECT_EQ(sl::hdsHalfVectorBlend(-Vz, Vz), 0.0f);  // opposite: fully L
  // H' = H in front, exactly.
  glm::vec3 L = lightAt(60.0f);
  EXPECT_NEAR(glm::length(sl::hdsModifiedHalfVector(L, Vz) - sl::hdsHalfVector(L, Vz)), 0.0f,
              1e-6f);
  // H' moves continuously from H to L between 90° and 180°.
  glm::vec3 prev = sl::hdsModifiedHalfVector(lightAt(90.0f), Vz);
  for (float deg = 90.5f; deg <= 180.0f; deg += 0.5f) {
    glm::vec3 h = sl::hdsModifiedHalfVector(lightAt(deg), Vz);
    ASSERT_TRUE(Finite(h));
    EXPECT_LT(glm::length(h - prev), 0.02f) << deg;
    prev = h;
  }
}

TEST(HardCases, SlerpOfAntipodalAndEqualVectors) {
  EXPECT_TRUE(Finite(sl::hdsSlerp(Vz, -Vz, 0.3f)));
  EXPECT_EQ(sl::hdsSlerp(Vz, Vz, 0.3f), Vz);
  EXPECT_NEAR(glm::length(sl::hdsSlerp(Vx, Vy, 0.5f) - glm::normalize(Vx + Vy)), 0.0f, 1e-6f);
}

// Sweeps the light along a great circle (rotation about `axis` starting at `start`) and checks
// that every visible normal's map coordinates move by at most `bound` per step.
void SweepLight(glm::vec3 start, glm::vec3 axis, float fromDeg, float toDeg, float stepDeg,
                float phaseDeg, int specularModel) {
  sl::LitSphereParams p = test::DefaultLitSphere();
  p.specularModel = specularModel;
  // Normals 45° - 80° away from the view, all around: far from -L for sweeps within 20° of ±V.
  std::vector<glm::vec3> normals;
  for (int a = 0; a < 12; ++a)
    for (float tilt : {45.0f, 60.0f, 80.0f}) {
      float az = glm::radians(30.0f * a + 7.0f), t = glm::radians(tilt);
      normals.push_back(
          glm::vec3(std::sin(t) * std::cos(az), std::sin(t) * std::sin(az), std::cos(t)));
    }
  float step = glm::radians(stepDeg);
  // |Δ(u, v)| <= |Δr| + r|Δθ| <= step / π + step / sin(25°) for these normals; st is (u, v) / 2.
  float bound = 0.5f * (step / sl::HDS_PI + step / std::sin(glm::radians(25.0f))) * 1.05f;
  std::vector<sl::LitSphereCoords> prev(normals.size());
  bool first = true;
  for (float deg = fromDeg + phaseDeg; deg <= toDeg; deg += stepDeg) {
    glm::mat3 R = glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(deg), axis));
    glm::vec3 L = glm::normalize(R * start);
    if (std::abs(deg - 180.0f) < 1e-4f && phaseDeg == 0.0f) L = -Vz;  // hit -V exactly
    for (size_t i = 0; i < normals.size(); ++i) {
      sl::LitSphereCoords c =
          sl::hdsLitSphereCoords(p, normals[i], Vz, L, Vx, Vy, Vz, Vx, Vy, 0.0f);
      ASSERT_TRUE(Finite(c.diffuseSt) && Finite(c.specularSt)) << deg;
      if (!first) {
        EXPECT_LE(glm::length(c.diffuseSt - prev[i].diffuseSt), bound)
            << "diffuse jump at " << deg << "° normal " << i;
        // The highlight half of the map (r <= 1/2): near r = 1 the rim's θ is as ill-defined as
        // at N = -L.
        auto inHighlight = [](const sl::LitSphereCoords& k) {
          return k.specularVisible > 0 && glm::length(k.specularSt - glm::vec2(0.5f)) <= 0.25f;
        };
        if (specularModel != sl::HDS_SPECULAR_NONE && inHighlight(c) && inHighlight(prev[i])) {
          EXPECT_LE(glm::length(c.specularSt - prev[i].specularSt), 3.0f * bound)
              << "specular jump at " << deg << "° normal " << i;
        }
      }
      prev[i] = c;
    }
    first = false;
  }
}

TEST(HardCases, LightSweepingThroughTheViewDirection) {
  SweepLight(Vz, Vy, -20.0f, 20.0f, 0.25f, 0.0f, sl::HDS_SPECULAR_BLINN);
  SweepLight(Vz, Vx, -20.0f, 20.0f, 0.25f, 0.0f, sl::HDS_SPECULAR_PHONG);
  SweepLight(Vz, glm::normalize(Vx + Vy), -20.0f, 20.0f, 0.25f, 0.0f, sl::HDS_SPECULAR_BLINN);
}

TEST(HardCases, LightSweepingBehindThroughMinusView) {
  // About the camera's up axis the frame is continuous even at L = -V exactly.
  SweepLight(Vz, Vy, 160.0f, 200.0f, 0.25f, 0.0f, sl::HDS_SPECULAR_BLINN);
  SweepLight(Vz, Vy, 160.0f, 200.0f, 0.25f, 0.0f, sl::HDS_SPECULAR_PHONG);
  // About other axes: continuous along the path; exactly -V is the one documented exception, so
  // the steps straddle it (half-step phase).
  SweepLight(Vz, Vx, 160.0f, 200.0f, 0.25f, 0.125f, sl::HDS_SPECULAR_BLINN);
  SweepLight(Vz, glm::normalize(Vx + 2.0f * Vy), 160.0f, 200.0f, 0.25f, 0.125f,
             sl::HDS_SPECULAR_BLINN);
}

TEST(HardCases, StraightLightingWithEqualRadii) {
  EXPECT_EQ(sl::hdsStraightPhi(0.49f, 0.5f, 0.5f), 0.0f);
  EXPECT_EQ(sl::hdsStraightPhi(0.5f, 0.5f, 0.5f), 1.0f);
  EXPECT_EQ(sl::hdsStraightPhi(0.2f, 0.6f, 0.4f), 0.0f);  // r1 > r2: a step at r1
  glm::vec3 axis =
      sl::hdsStraightAxis(glm::normalize(glm::vec3(0.3f, 0.4f, 0.8f)), Vx, Vy, 0.5f, 0.5f);
  EXPECT_TRUE(Finite(axis));
  EXPECT_NEAR(glm::length(axis), 1.0f, 1e-6f);
}

TEST(HardCases, StraightLightingWithNormalParallelToDw) {
  for (glm::vec3 N : {Vz, -Vz}) {
    glm::vec3 axis = sl::hdsStraightAxis(N, Vx, Vy, 0.3f, 0.7f);
    EXPECT_EQ(axis, Vy);  // documented fallback: the constant dv
    glm::vec3 L = sl::hdsStraightLightVector(glm::normalize(glm::vec3(0.2f, 0.5f, 1)), N, Vx, Vy,
                                             1.0f, 0.3f, 0.7f, true);
    EXPECT_TRUE(Finite(L));
    EXPECT_NEAR(glm::dot(L, Vy), 0.0f, 1e-6f);
  }
}

TEST(HardCases, ShadingPointAtTheLightPosition) {
  sl::ShadingLight light = test::PointLight(glm::vec3(1, 2, 3));
  light.straightAmount = 1.0f;
  glm::vec3 N = glm::normalize(glm::vec3(0, 1, 1));
  glm::vec3 L = sl::hdsLightVector(light, light.position, N);
  EXPECT_NEAR(glm::length(L - N), 0.0f, 1e-6f);  // fully lit: the point touches the light
  glm::vec3 Ls = sl::hdsShadingLightVector(light, light.position, N);
  EXPECT_TRUE(Finite(Ls));
  EXPECT_NEAR(glm::length(Ls), 1.0f, 1e-6f);
  // No usable normal either: the light's -dw... its +dw toward the light.
  EXPECT_TRUE(Finite(sl::hdsLightVector(light, light.position, glm::vec3(0.0f))));
}

TEST(HardCases, StraightLightVectorParallelToTheAxis) {
  glm::vec3 L = sl::hdsStraightLightVector(Vy, Vz, Vx, Vy, 1.0f, 0.3f, 0.7f, false);
  EXPECT_EQ(L, Vy);  // f_st(L) = 0: the untransformed L
}

TEST(HardCases, EdgeOffsetWithHeightOneAndBelowHeight) {
  EXPECT_EQ(sl::hdsEdgeOffset(1.0f, 0.4f, 1.0f), 0.0f);
  EXPECT_EQ(sl::hdsEdgeOffset(0.5f, 0.4f, 1.0f), 0.0f);
  EXPECT_EQ(sl::hdsEdgeOffset(1.0f, 0.4f, 1.5f), 0.0f);
  EXPECT_EQ(sl::hdsEdgeOffset(0.2f, 0.4f, 0.6f), 0.0f);  // E < β^h: no offset
  EXPECT_EQ(sl::hdsEdgeOffset(0.0f, 0.4f, 0.9f), 0.0f);  // argument < -1 in the raw formula
  float nearOne = sl::hdsEdgeOffset(1.0f, 0.4f, 0.9999999f);
  EXPECT_TRUE(std::isfinite(nearOne));
  EXPECT_NEAR(nearOne, 0.4f, 1e-6f);
}

TEST(HardCases, HighlightScaleZeroMakesTheHighlightVanish) {
  sl::LitSphereParams p = test::DefaultLitSphere();
  glm::vec3 L = glm::normalize(glm::vec3(1, 0, 1)), H = glm::normalize(L + Vz);
  for (glm::vec2 scale : {glm::vec2(0.0f, 1.0f), glm::vec2(1.0f, 0.0f), glm::vec2(0.0f)}) {
    p.highlightScale = scale;
    EXPECT_TRUE(Finite(sl::hdsHighlightTransform(glm::vec2(0.1f), glm::vec2(0.0f), 0.0f, scale)));
    sl::LitSphereCoords c = sl::hdsLitSphereCoords(p, H, Vz, L, Vx, Vy, Vz, Vx, Vy, 0.0f);
    EXPECT_EQ(c.specularVisible, 0.0f);
    EXPECT_TRUE(Finite(c.specularSt));
  }
  p.highlightScale = glm::vec2(1e-3f);  // tiny but not zero: a tiny highlight at its center
  EXPECT_EQ(sl::hdsLitSphereCoords(p, H, Vz, L, Vx, Vy, Vz, Vx, Vy, 0.0f).specularVisible, 1.0f);
}

TEST(HardCases, RimSizeZeroAndHundredEighty) {
  glm::vec3 silhouette(1, 0, 0), facing = Vz, behind(0, 0, -1);
  for (glm::vec3 N : {silhouette, facing, behind}) {
    EXPECT_EQ(sl::hdsRimOffset(N, Vz, 1.0f, 0.0f), 0.0f);  // size 0: no rim at all
  }
  float eta = glm::radians(180.0f);
  EXPECT_NEAR(sl::hdsRimOffset(silhouette, Vz, 0.6f, eta), 0.6f, 1e-6f);
  EXPECT_NEAR(sl::hdsRimOffset(facing, Vz, 0.6f, eta), 0.3f, 1e-6f);
  EXPECT_NEAR(sl::hdsRimOffset(behind, Vz, 0.6f, eta), 0.6f, 1e-6f);
  EXPECT_TRUE(std::isfinite(sl::hdsRimOffset(glm::vec3(0, 0, 1.0f + 1e-7f), Vz, 0.6f, eta)));
  EXPECT_TRUE(std::isfinite(sl::hdsRimOffset(silhouette, Vz, 0.6f, glm::radians(400.0f))));
}

TEST(HardCases, LayerBlendWithAllWeightsZero) {
  sl::LayerBlend b = sl::hdsLayerBlendBegin();
  b = sl::hdsLayerBlendAdd(b, glm::vec3(1.0f), 0.0f);
  b = sl::hdsLayerBlendAdd(b, glm::vec3(0.0f), 0.0f);
  EXPECT_EQ(sl::hdsLayerBlendResolve(b), glm::vec3(0.5f));
  EXPECT_EQ(sl::hdsLayerBlendResolve(sl::hdsLayerBlendBegin()), glm::vec3(0.0f));
}

}  // namespace
}  // namespace hds
