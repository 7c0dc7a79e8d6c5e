// The key-offset metric of tools/accuracy/key_offsets.h (thesis Tables 7.1, 7.2) on cases
// with a known answer: the renderer's blend is linear between keys, so a truth linear in time
// comes back exactly, a quadratic one with the closed-form midpoint error, and more keys
// never do worse on a smooth motion.
#include "tools/accuracy/key_offsets.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hds {
namespace {

std::vector<double> Frames(int first, int last) {
  std::vector<double> f;
  for (int i = first; i <= last; ++i) f.push_back(i);
  return f;
}

// truth(v, t) = original(v) + g(v, t) over frames 1..48, 3 vertices.
template <typename G>
void Build(const std::vector<double>& frames, G g, FrameBrightness* truth,
           FrameBrightness* original) {
  for (double t : frames) {
    std::vector<float> o = {0.1f, -0.4f, 0.7f}, tr(3);
    for (int v = 0; v < 3; ++v) tr[v] = o[v] + float(g(v, t));
    truth->push_back(tr);
    original->push_back(o);
  }
}

TEST(KeyOffsets, EvenKeyFramesCoverBothEndsWithoutRepeats) {
  EXPECT_EQ(EvenKeyFrames(1, 48, 2), (std::vector<double>{1, 48}));
  EXPECT_EQ(EvenKeyFrames(1, 48, 5), (std::vector<double>{1, 13, 25, 36, 48}));
  const std::vector<double> k40 = EvenKeyFrames(1, 48, 40);
  EXPECT_EQ(k40.size(), 40u);
  EXPECT_EQ(k40.front(), 1);
  EXPECT_EQ(k40.back(), 48);
  for (size_t i = 1; i < k40.size(); ++i) EXPECT_GT(k40[i], k40[i - 1]);
  // More keys than frames: every frame once.
  EXPECT_EQ(EvenKeyFrames(1, 4, 10), (std::vector<double>{1, 2, 3, 4}));
}

TEST(KeyOffsets, BlendIsTheRenderersLinearTimeSampleInterpolation) {
  const Attribute a = KeyOffsetAttribute({1, 11}, {{0.0f, 1.0f}, {0.5f, -1.0f}});
  EXPECT_EQ(BlendKeyOffsets(a, 1), (std::vector<float>{0.0f, 1.0f}));
  const std::vector<float> mid = BlendKeyOffsets(a, 6);
  ASSERT_EQ(mid.size(), 2u);
  EXPECT_FLOAT_EQ(mid[0], 0.25f);
  EXPECT_FLOAT_EQ(mid[1], 0.0f);
  EXPECT_FLOAT_EQ(BlendKeyOffsets(a, 3.5)[0], 0.125f);
  EXPECT_EQ(BlendKeyOffsets(a, 20), (std::vector<float>{0.5f, -1.0f}));  // held after
}

TEST(KeyOffsets, TruthLinearInTimeIsReproducedExactlyWithTwoOrMoreKeys) {
  const std::vector<double> frames = Frames(1, 48);
  FrameBrightness truth, original;
  Build(
      frames, [](int v, double t) { return 0.01 * (v + 1) * (t - 1) - 0.2; }, &truth, &original);
  for (int K : {2, 3, 5, 10}) {
    const KeyOffsetError e =
        KeyOffsetApproximationError(frames, truth, original, EvenKeyFrames(1, 48, K));
    EXPECT_LT(e.max, 1e-5) << K;
    EXPECT_EQ(e.inBetweenFrames, 48 - K) << K;
  }
}

TEST(KeyOffsetError, QuadraticTruthHasTheClosedFormInterpolationError) {
  // g = c (t - 1)²; two keys at 1 and 48: the chord minus the parabola is c (t - 1)(48 - t),
  // largest at t = 24 or 25: c · 23 · 24 = 552 c.
  const double c = 1e-4;
  const std::vector<double> frames = Frames(1, 48);
  FrameBrightness truth, original;
  Build(
      frames, [c](int, double t) { return c * (t - 1) * (t - 1); }, &truth, &original);
  const KeyOffsetError e = KeyOffsetApproximationError(frames, truth, original, {1, 48});
  EXPECT_NEAR(e.max, 552 * c, 1e-5);
  EXPECT_TRUE(e.worstFrame == 24 || e.worstFrame == 25) << e.worstFrame;
  // Mean over frames 2..47 of c (t-1)(48-t), the same for all 3 vertices.
  double sum = 0;
  for (int t = 2; t <= 47; ++t) sum += c * (t - 1) * (48 - t);
  EXPECT_NEAR(e.mean, sum / 46, 1e-5);
  EXPECT_LT(e.maxAtKeys, 1e-6);
}

TEST(KeyOffsetError, KeysReproduceTheTruthAndMoreKeysLowerTheError) {
  // A bump travelling across the vertices (as the straight-lighting difference field does).
  const std::vector<double> frames = Frames(1, 48);
  FrameBrightness truth, original;
  for (double t : frames) {
    std::vector<float> tr, o;
    for (int v = 0; v < 50; ++v) {
      const double x = v / 49.0, center = (t - 1) / 47.0;
      o.push_back(float(0.3 * x));
      tr.push_back(o.back() + float(0.5 * std::exp(-std::pow((x - center) / 0.15, 2))));
    }
    truth.push_back(tr);
    original.push_back(o);
  }
  double previous = 1e9;
  for (int K : {5, 10, 20, 40}) {
    const KeyOffsetError e =
        KeyOffsetApproximationError(frames, truth, original, EvenKeyFrames(1, 48, K));
    EXPECT_LT(e.maxAtKeys, 1e-6) << K;
    EXPECT_GT(e.max, 0.0) << K;
    EXPECT_LT(e.max, previous) << K;
    EXPECT_LE(e.mean, e.max) << K;
    previous = e.max;
  }
  // Every frame a key: nothing in between, nothing measured.
  const KeyOffsetError all =
      KeyOffsetApproximationError(frames, truth, original, EvenKeyFrames(1, 48, 48));
  EXPECT_EQ(all.inBetweenFrames, 0);
  EXPECT_EQ(all.max, 0.0);
}

TEST(KeyOffsetTruths, StraightLightingAndEdgeOffsetThroughTheSharedFunctions) {
  sl::ShadingLight light{};
  light.type = sl::HDS_LIGHT_SPHERE;
  light.position = glm::vec3(0.0f, 0.0f, 1.0f);
  light.du = glm::vec3(1, 0, 0);
  light.dv = glm::vec3(0, 1, 0);
  light.dw = glm::vec3(0, 0, 1);
  light.straightAmount = 1.0f;
  light.straightR1 = 0.3f;
  light.straightR2 = 0.7f;
  light.straightAutoOrient = true;
  // On a +Z panel the axis is dv: with α = 1 brightness depends on x only (straight bands).
  const std::vector<glm::vec3> P = {{0.5f, 0.0f, 0.0f}, {0.5f, 0.8f, 0.0f}, {0.0f, 0.0f, 0.0f}};
  const std::vector<glm::vec3> N(3, glm::vec3(0, 0, 1));
  const std::vector<float> straight = DiffuseBrightness(P, N, light);
  EXPECT_NEAR(straight[0], straight[1], 1e-6);
  EXPECT_NEAR(straight[0], 1.0f / std::sqrt(1.25f), 1e-6);
  light.straightAmount = 0.0f;
  const std::vector<float> plain = DiffuseBrightness(P, N, light);
  EXPECT_NEAR(plain[1], 1.0f / std::sqrt(0.25f + 0.64f + 1.0f), 1e-6);  // round falloff
  EXPECT_NEAR(plain[2], 1.0f, 1e-6);
  // Edge offset as a brightness: on the edge (d = 0, E = 1) the full -β^w; beyond the field
  // (E below β^h) nothing.
  const std::vector<float> edged =
      EdgeEnhancedBrightness({0.5f, 0.5f, 0.5f}, {0.0f, 0.1f, 1.0f}, 0.5f, 0.4f, 0.3f);
  EXPECT_NEAR(edged[0], 0.5f - 0.4f, 1e-6);
  EXPECT_NEAR(edged[2], 0.5f, 1e-6);
  const float E = 1.0f - 0.1f / 0.5f, x = (E - 0.3f) / 0.7f;
  EXPECT_NEAR(edged[1], 0.5f - 0.4f * (1.0f - std::sqrt(1.0f - x * x)), 1e-6);
}

}  // namespace
}  // namespace hds
