// Edge field and threshold offsets (5.6, Eq. 5.9 - 5.12).
#include <gtest/gtest.h>

#include "tests/shading/test_util.h"

namespace hds {
namespace {

sl::EdgeThresholds Thresholds(float depth, float normalDeg, bool materialId) {
  sl::EdgeThresholds t;
  t.depth = depth;
  t.normalAngle = glm::radians(normalDeg);
  t.materialId = materialId;
  return t;
}

TEST(EdgeField, PropertyDistanceSeparatesDepthNormalAndMaterial) {
  glm::vec3 n(0, 0, 1);
  glm::vec3 n20 = glm::vec3(std::sin(glm::radians(20.0f)), 0, std::cos(glm::radians(20.0f)));
  glm::vec3 n40 = glm::vec3(std::sin(glm::radians(40.0f)), 0, std::cos(glm::radians(40.0f)));
  sl::EdgeThresholds t = Thresholds(0.1f, 30.0f, true);
  EXPECT_FALSE(sl::hdsIsDissimilar(sl::hdsPropertyDistance(1.0f, n, 0, 1.05f, n, 0, t)));
  EXPECT_TRUE(sl::hdsIsDissimilar(sl::hdsPropertyDistance(1.0f, n, 0, 1.2f, n, 0, t)));
  EXPECT_FALSE(sl::hdsIsDissimilar(sl::hdsPropertyDistance(1.0f, n, 0, 1.0f, n20, 0, t)));
  EXPECT_TRUE(sl::hdsIsDissimilar(sl::hdsPropertyDistance(1.0f, n, 0, 1.0f, n40, 0, t)));
  EXPECT_TRUE(sl::hdsIsDissimilar(sl::hdsPropertyDistance(1.0f, n, 0, 1.0f, n, 1, t)));
  // Switched-off properties never separate.
  sl::EdgeThresholds off = Thresholds(0.0f, 0.0f, false);
  EXPECT_FALSE(sl::hdsIsDissimilar(sl::hdsPropertyDistance(1.0f, n, 0, 9.0f, -n, 3, off)));
}

TEST(EdgeField, IntensityFallsLinearlyOverTheWidth) {
  EXPECT_EQ(sl::hdsEdgeIntensity(0.0f, 4.0f), 1.0f);
  EXPECT_NEAR(sl::hdsEdgeIntensity(1.0f, 4.0f), 0.75f, 1e-6f);
  EXPECT_EQ(sl::hdsEdgeIntensity(4.0f, 4.0f), 0.0f);
  EXPECT_EQ(sl::hdsEdgeIntensity(10.0f, 4.0f), 0.0f);
  EXPECT_EQ(sl::hdsEdgeIntensity(0.0f, 0.0f), 0.0f);  // no field, no NaN
  EXPECT_NEAR(sl::hdsEdgeWidthPixels(4.0f, 2160.0f), 8.0f, 1e-6f);
}

TEST(EdgeOffset, QuarterCircleFromHeightToOne) {
  float w = 0.4f, h = 0.5f;
  EXPECT_EQ(sl::hdsEdgeOffset(0.5f, w, h), 0.0f);
  EXPECT_NEAR(sl::hdsEdgeOffset(1.0f, w, h), w, 1e-6f);
  // E = 0.75: x = 0.5, 1 - sin(acos(0.5)) = 1 - sqrt(0.75).
  EXPECT_NEAR(sl::hdsEdgeOffset(0.75f, w, h), w * (1.0f - std::sqrt(0.75f)), 1e-6f);
  // Monotonic between.
  float prev = -1.0f;
  for (int i = 0; i <= 100; ++i) {
    float o = sl::hdsEdgeOffset(i / 100.0f, w, h);
    EXPECT_GE(o, prev);
    prev = o;
  }
}

TEST(DetailOffset, OscillatesWithTheRequestedFrequencyInV) {
  float strength = 0.2f, frequency = 40.0f;  // period 2π / 40 in v
  float period = 2.0f * sl::HDS_PI / frequency;
  int crossings = 0;
  float prev = sl::hdsDetailOffset(0.001f, strength, frequency);
  float maxAbs = 0;
  for (int i = 1; i <= 10000; ++i) {
    float v = 0.001f + i * 1e-4f;  // v in (0, 1]
    float o = sl::hdsDetailOffset(v, strength, frequency);
    if ((o > 0) != (prev > 0)) ++crossings;
    maxAbs = std::max(maxAbs, std::abs(o));
    prev = o;
    EXPECT_NEAR(sl::hdsDetailOffset(v + period, strength, frequency), o, 1e-4f);
  }
  EXPECT_EQ(crossings, static_cast<int>(std::floor(1.0f / (period / 2.0f))));  // 12 half periods
  EXPECT_NEAR(maxAbs, strength, 1e-4f);
}

TEST(ToneOffsets, CombineEdgeAndDetailPerTone) {
  sl::ToneEffects e;
  for (int i = 0; i < HDS_MAX_TONES; ++i) {
    e.edgeWidth[i] = e.edgeHeight[i] = e.detailStrength[i] = e.detailFrequency[i] = 0.0f;
  }
  e.edgeWidth[1] = 0.3f;
  e.detailStrength[2] = 0.1f;
  e.detailFrequency[2] = 10.0f;
  sl::ToneOffsets o = sl::hdsToneOffsets(e, 1.0f, 0.1f);
  EXPECT_EQ(o.offsets[0], 0.0f);
  EXPECT_NEAR(o.offsets[1], 0.3f, 1e-6f);
  EXPECT_NEAR(o.offsets[2], 0.1f * std::sin(1.0f), 1e-6f);
}

}  // namespace
}  // namespace hds
