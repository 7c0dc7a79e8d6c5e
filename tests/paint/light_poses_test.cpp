#include <gtest/gtest.h>
#include <shading/light_poses.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numeric>

namespace hds {
namespace {

void ExpectPartitionOfUnity(const std::vector<double>& weights) {
  double sum = 0.0;
  for (double w : weights) {
    ASSERT_TRUE(std::isfinite(w));
    EXPECT_GE(w, 0.0);
    sum += w;
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST(LightPoses, OnePoseAlwaysHasWeightOne) {
  const LightPoseBlend blend({{0, 1, 0}});
  for (const glm::dvec3 light : {glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0)})
    EXPECT_EQ(blend.Weights(light), std::vector<double>({1.0}));
}

TEST(LightPoses, ReproducesEachPoseAndBlendsBetween) {
  const std::vector<glm::dvec3> poses = {{1, 0, 0},  {0, 1, 0},  {0, 0, 1},
                                         {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  const LightPoseBlend blend(poses);
  for (size_t i = 0; i < poses.size(); ++i) {
    const std::vector<double> weights = blend.Weights(poses[i] * 3.0);  // length does not matter
    for (size_t j = 0; j < poses.size(); ++j) EXPECT_NEAR(weights[j], i == j ? 1.0 : 0.0, 1e-9);
  }
  const std::vector<double> between = blend.Weights(glm::dvec3(1, 1, 0));
  ExpectPartitionOfUnity(between);
  EXPECT_NEAR(between[0], between[1], 1e-9);  // symmetric between +X and +Y
  EXPECT_GT(between[0], 0.2);
  EXPECT_GT(between[0], between[3]);
}

TEST(LightPoses, TwoPosesBlendAlongTheArc) {
  const LightPoseBlend blend({{1, 0, 0}, {0, 1, 0}});
  const std::vector<double> middle = blend.Weights(glm::dvec3(1, 1, 0));
  ExpectPartitionOfUnity(middle);
  EXPECT_NEAR(middle[0], 0.5, 1e-9);
  const std::vector<double> nearX = blend.Weights(glm::dvec3(1, 0.2, 0));
  ExpectPartitionOfUnity(nearX);
  EXPECT_GT(nearX[0], nearX[1]);
}

TEST(LightPoses, CoincidingPosesShareTheirWeight) {
  const LightPoseBlend blend({{1, 0, 0}, {0, 1, 0}, {2, 0, 0}});
  const std::vector<double> atX = blend.Weights(glm::dvec3(1, 0, 0));
  ExpectPartitionOfUnity(atX);
  EXPECT_NEAR(atX[0], 0.5, 1e-9);
  EXPECT_NEAR(atX[2], 0.5, 1e-9);
  ExpectPartitionOfUnity(blend.Weights(glm::dvec3(0.3, 0.8, 0.1)));
}

TEST(LightPoses, OutsideTheHullAndInvalidInputStayAPartitionOfUnity) {
  const LightPoseBlend blend({{1, 0.1, 0}, {0.9, 0.4, 0.1}, {0.8, 0, 0.5}, {0, 0, 0}});
  for (const glm::dvec3 light : {glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, -1),
                                 glm::dvec3(0.0), glm::dvec3(NAN, 0, 0)}) {
    const std::vector<double> weights = blend.Weights(light);
    ExpectPartitionOfUnity(weights);
    EXPECT_EQ(weights[3], 0.0);  // the zero pose direction is never used
  }
}

TEST(LightPoses, BlendIsTheWeightedSum) {
  const std::vector<std::vector<float>> offsets = {{0.0f, 1.0f, 2.0f}, {1.0f, 1.0f, -2.0f}};
  const std::vector<float> blended = LightPoseBlend::Blend({0.25, 0.75}, offsets);
  ASSERT_EQ(blended.size(), 3u);
  EXPECT_FLOAT_EQ(blended[0], 0.75f);
  EXPECT_FLOAT_EQ(blended[1], 1.0f);
  EXPECT_FLOAT_EQ(blended[2], -1.0f);
}

}  // namespace
}  // namespace hds
