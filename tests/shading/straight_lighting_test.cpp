// Straight lighting (5.5, Eq. 5.2 - 5.7): the lit boundary on a flat panel lit by a point light.
#include <gtest/gtest.h>

#include <vector>

#include "tests/shading/test_util.h"

namespace hds {
namespace {

// Points of the panel z = 0 where the diffuse brightness crosses `threshold`, found along rows
// of constant y (a bisection per row between lit and unlit grid neighbors).
std::vector<glm::vec2> Boundary(const sl::ShadingLight& light, glm::vec3 N, float threshold) {
  std::vector<glm::vec2> pts;
  auto bright = [&](glm::vec2 p) {
    glm::vec3 P(p.x, p.y, 0.0f);
    return sl::hdsDiffuseBrightness(sl::hdsShadingLightVector(light, P, N), N, 0.0f);
  };
  for (int j = 0; j <= 40; ++j) {
    float y = -2.0f + 4.0f * j / 40.0f;
    for (int i = 0; i < 400; ++i) {
      glm::vec2 a(-4.0f + 8.0f * i / 400.0f, y), b(-4.0f + 8.0f * (i + 1) / 400.0f, y);
      bool la = bright(a) >= threshold, lb = bright(b) >= threshold;
      if (la == lb) continue;
      for (int k = 0; k < 40; ++k) {
        glm::vec2 m = 0.5f * (a + b);
        ((bright(m) >= threshold) == la ? a : b) = m;
      }
      pts.push_back(0.5f * (a + b));
    }
  }
  return pts;
}

TEST(StraightLighting, FullAmountGivesAStraightBoundaryAlongDv) {
  sl::ShadingLight light = test::PointLight(glm::vec3(0.5f, 0.3f, 1.0f));
  light.straightAmount = 1.0f;  // α = 1, constant dv = +Y
  glm::vec3 N(0, 0, 1);
  std::vector<glm::vec2> pts = Boundary(light, N, 0.8f);
  ASSERT_GT(pts.size(), 40u);
  // Two boundary lines x = const (left and right of the light), each fit by its mean x.
  for (int side = 0; side < 2; ++side) {
    double sum = 0;
    int n = 0;
    for (auto p : pts)
      if ((p.x > 0.5f) == (side == 1)) sum += p.x, ++n;
    ASSERT_GT(n, 20) << side;
    double mean = sum / n, maxResidual = 0;
    for (auto p : pts)
      if ((p.x > 0.5f) == (side == 1)) maxResidual = std::max(maxResidual, std::abs(p.x - mean));
    EXPECT_LT(maxResidual, 1e-4) << "boundary is not a line along dv (side " << side << ")";
    // L·N = 0.8 at horizontal distance d from the light: 1 / sqrt(1 + d²) = 0.8 -> d = 0.75.
    EXPECT_NEAR(std::abs(mean - 0.5), 0.75, 1e-3);
  }
}

TEST(StraightLighting, ZeroAmountGivesTheUsualCircle) {
  sl::ShadingLight light = test::PointLight(glm::vec3(0.5f, 0.3f, 1.0f));
  std::vector<glm::vec2> pts = Boundary(light, glm::vec3(0, 0, 1), 0.8f);
  ASSERT_GT(pts.size(), 20u);
  double maxResidual = 0;
  for (auto p : pts)
    maxResidual = std::max(maxResidual, std::abs(glm::length(p - glm::vec2(0.5f, 0.3f)) - 0.75));
  EXPECT_LT(maxResidual, 1e-3);  // a circle of radius 0.75 around the light's foot point
}

TEST(StraightLighting, PartialAmountStretchesTheCircleAlongDv) {
  sl::ShadingLight light = test::PointLight(glm::vec3(0.0f, 0.0f, 1.0f));
  light.straightAmount = 0.5f;
  std::vector<glm::vec2> pts = Boundary(light, glm::vec3(0, 0, 1), 0.8f);
  float maxX = 0, maxY = 0;
  for (auto p : pts) maxX = std::max(maxX, std::abs(p.x)), maxY = std::max(maxY, std::abs(p.y));
  EXPECT_NEAR(maxX, 0.75f, 2e-3f);  // across dv unchanged
  EXPECT_GT(maxY, 1.0f);            // along dv stretched
}

TEST(StraightLighting, AutoOrientAxisIsPerpendicularToNormalAndDw) {
  glm::vec3 du(1, 0, 0), dv(0, 1, 0), dw(0, 0, 1);
  glm::vec3 N = glm::normalize(glm::vec3(0.6f, 0.3f, 0.5f));
  glm::vec3 axis = sl::hdsStraightAxis(N, du, dv, 0.3f, 0.7f);
  EXPECT_NEAR(glm::length(axis), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(axis, dw), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(axis, N), 0.0f, 1e-6f);  // φ = 1 here: dv_1 of Eq. 5.5
  // Inside r1 the axis is dv again (φ = 0), up to sign.
  glm::vec3 nearDw = glm::normalize(glm::vec3(0.1f, 0.05f, 1.0f));
  EXPECT_NEAR(std::abs(glm::dot(sl::hdsStraightAxis(nearDw, du, dv, 0.3f, 0.7f), dv)), 1.0f, 1e-6f);
}

TEST(StraightLighting, PhiRampsBetweenR1AndR2) {
  EXPECT_EQ(sl::hdsStraightPhi(0.2f, 0.3f, 0.7f), 0.0f);
  EXPECT_NEAR(sl::hdsStraightPhi(0.5f, 0.3f, 0.7f), 0.5f, 1e-6f);
  EXPECT_EQ(sl::hdsStraightPhi(0.9f, 0.3f, 0.7f), 1.0f);
}

}  // namespace
}  // namespace hds
