// Ramps (Eq. 3.1 / 3.3 / 5.1 / 5.8): the tone at and around each threshold.
#include <gtest/gtest.h>

#include "tests/shading/test_util.h"

namespace hds {
namespace {

using test::MakeRamp;
const glm::vec3 kDark(0.1f), kMid(0.5f), kLit(1.0f);

TEST(Ramp, ConstantBandsAndExactThresholdsBelongToTheUpperTone) {
  sl::Ramp r = MakeRamp({{-1.0f, kDark}, {0.0f, kMid}, {0.5f, kLit}}, sl::HDS_RAMP_CONSTANT);
  sl::ToneOffsets z = sl::hdsZeroToneOffsets();
  EXPECT_EQ(sl::hdsRampEvaluate(r, -0.3f, z), kDark);
  EXPECT_EQ(sl::hdsRampEvaluate(r, 0.0f, z), kMid);  // x == δ_1: tone 1 (Eq. 5.1)
  EXPECT_EQ(sl::hdsRampEvaluate(r, std::nextafter(0.0f, -1.0f), z), kDark);
  EXPECT_EQ(sl::hdsRampEvaluate(r, 0.5f, z), kLit);
  EXPECT_EQ(sl::hdsRampEvaluate(r, std::nextafter(0.5f, 0.0f), z), kMid);
  EXPECT_EQ(sl::hdsRampToneIndex(r, 0.5f, z), 2);
  EXPECT_EQ(sl::hdsRampToneIndex(r, 0.49f, z), 1);
}

TEST(Ramp, BelowTheFirstThresholdTheFirstColorHolds) {
  for (int interp : {sl::HDS_RAMP_CONSTANT, sl::HDS_RAMP_LINEAR, sl::HDS_RAMP_SMOOTH}) {
    sl::Ramp r = MakeRamp({{0.2f, kDark}, {0.6f, kLit}}, interp);
    EXPECT_EQ(sl::hdsRampEvaluate(r, -5.0f, sl::hdsZeroToneOffsets()), kDark) << interp;
    EXPECT_EQ(sl::hdsRampEvaluate(r, 0.2f, sl::hdsZeroToneOffsets()), kDark) << interp;
    EXPECT_EQ(sl::hdsRampEvaluate(r, 5.0f, sl::hdsZeroToneOffsets()), kLit) << interp;
  }
}

TEST(Ramp, LinearAndSmoothInterpolateBetweenThresholds) {
  sl::Ramp lin = MakeRamp({{0.0f, glm::vec3(0.0f)}, {1.0f, glm::vec3(1.0f)}}, sl::HDS_RAMP_LINEAR);
  sl::Ramp smo = MakeRamp({{0.0f, glm::vec3(0.0f)}, {1.0f, glm::vec3(1.0f)}}, sl::HDS_RAMP_SMOOTH);
  sl::ToneOffsets z = sl::hdsZeroToneOffsets();
  EXPECT_NEAR(sl::hdsRampEvaluate(lin, 0.25f, z).x, 0.25f, 1e-6f);
  EXPECT_NEAR(sl::hdsRampEvaluate(smo, 0.25f, z).x, 0.25f * 0.25f * (3.0f - 0.5f), 1e-6f);
  EXPECT_NEAR(sl::hdsRampEvaluate(smo, 0.5f, z).x, 0.5f, 1e-6f);
}

TEST(Ramp, CoincidingThresholdsStepInsteadOfDividingByZero) {
  sl::Ramp r = MakeRamp({{0.3f, kDark}, {0.3f, kLit}}, sl::HDS_RAMP_LINEAR);
  sl::ToneOffsets z = sl::hdsZeroToneOffsets();
  EXPECT_EQ(sl::hdsRampEvaluate(r, 0.3f, z), kLit);
  EXPECT_EQ(sl::hdsRampEvaluate(r, 0.2999f, z), kDark);
  EXPECT_TRUE(test::Finite(sl::hdsRampEvaluate(r, 0.3f, z)));
}

TEST(Ramp, ThresholdOffsetsMoveEachToneBoundary) {
  sl::Ramp r = MakeRamp({{-1.0f, kDark}, {0.0f, kMid}, {0.5f, kLit}}, sl::HDS_RAMP_CONSTANT);
  sl::ToneOffsets o = sl::hdsZeroToneOffsets();
  o.offsets[1] = 0.2f;  // δ_1^new = 0.2 (Eq. 5.8)
  EXPECT_EQ(sl::hdsRampEvaluate(r, 0.1f, o), kDark);
  EXPECT_EQ(sl::hdsRampEvaluate(r, 0.2f, o), kMid);
  EXPECT_EQ(sl::hdsRampEvaluate(r, 0.5f, o), kLit);
  // Crossed thresholds (δ_1^new above δ_2): the highest tone reached wins, nothing undefined.
  o.offsets[1] = 0.8f;
  EXPECT_EQ(sl::hdsRampEvaluate(r, 0.6f, o), kLit);
  EXPECT_EQ(sl::hdsRampEvaluate(r, 0.4f, o), kDark);
}

TEST(Ramp, EmptyRampIsBlack) {
  sl::Ramp r = MakeRamp({}, sl::HDS_RAMP_CONSTANT);
  EXPECT_EQ(sl::hdsRampEvaluate(r, 0.5f, sl::hdsZeroToneOffsets()), glm::vec3(0.0f));
}

}  // namespace
}  // namespace hds
