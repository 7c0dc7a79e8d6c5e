// A unit sphere under a distant light with a two-tone constant ramp: the rendered lit/unlit
// boundary is the analytic terminator, only the two ramp colors appear, and the terminator
// follows the light over time.
#include <gtest/gtest.h>

#include <cmath>

#include "render_fixture.h"
#include "stage_snippets.h"

namespace hds::test {
namespace {

constexpr double kViewWidth = 2.4;
constexpr int kRes = 256;

std::string SphereStage() {
  return "#usda 1.0\n(\n  startTimeCode = 1\n  endTimeCode = 2\n  upAxis = \"Y\"\n)\n"
         "def Xform \"World\" {\n" +
         UvSphereMesh("Ball", 192, 96, 1.0, "  rel material:binding = </World/Looks/Toon>\n") +
         OrthoCamera(kViewWidth) +
         // A DistantLight shines along its local -Z: rotateY(θ) puts the direction toward the
         // light at (sin θ, 0, cos θ).
         "def DistantLight \"Key\" {\n"
         "  float inputs:intensity = 1\n"
         "  float xformOp:rotateY.timeSamples = { 1: 90, 2: 120 }\n"
         "  uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n"
         "}\n"
         "def Scope \"Looks\" {\n" +
         TwoToneMaterial("Toon") + "}\n}\n";
}

double PixelCenterX(int column) { return -kViewWidth / 2 + (column + 0.5) * kViewWidth / kRes; }
double PixelCenterY(int row) { return kViewWidth / 2 - (row + 0.5) * kViewWidth / kRes; }

bool Near(const glm::vec4& c, const glm::vec3& tone) {
  return std::abs(c.r - tone.r) < 1e-6f && std::abs(c.g - tone.g) < 1e-6f &&
         std::abs(c.b - tone.b) < 1e-6f;
}

// For light angle θ the visible terminator is x = -cos θ · sqrt(1 - y²); lit where x is larger.
void ExpectTerminator(const RenderResult& r, double thetaDegrees) {
  const double pixel = kViewWidth / kRes;
  const double cosTheta = std::cos(thetaDegrees * M_PI / 180.0);
  int rowsChecked = 0;
  for (int row = 0; row < kRes; ++row) {
    const double y = PixelCenterY(row);
    if (std::abs(y) > 0.9) continue;
    const double expected = -cosTheta * std::sqrt(1.0 - y * y);
    // The first lit pixel scanning from the left inside the disk.
    int firstLit = -1;
    for (int col = 0; col < kRes; ++col) {
      const double x = PixelCenterX(col);
      if (x * x + y * y > 0.98) continue;
      if (Near(Pixel(r, col, row), kLightTone)) {
        firstLit = col;
        break;
      }
    }
    ASSERT_GE(firstLit, 0) << "row " << row << " has no lit pixel";
    // The boundary lies between firstLit - 1 and firstLit.
    const double boundary = PixelCenterX(firstLit) - pixel / 2;
    EXPECT_NEAR(boundary, expected, pixel) << "row " << row << " (y = " << y << ")";
    ++rowsChecked;
  }
  EXPECT_GT(rowsChecked, 150);
}

class TerminatorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    stage_ = StageRender::FromText(SphereStage(), diag_);
    ASSERT_TRUE(stage_) << (diag_.All().empty() ? "" : diag_.All()[0].Format());
    request_.resolution = glm::ivec2(kRes, kRes);
  }
  Diagnostics diag_;
  std::unique_ptr<StageRender> stage_;
  RenderRequest request_;
};

TEST_F(TerminatorTest, BoundaryLiesOnTheAnalyticTerminator) {
  RenderedFrame f;
  ASSERT_TRUE(stage_->Render(1, request_, &f));
  ExpectTerminator(f.result, 90.0);
}

TEST_F(TerminatorTest, OnlyTheTwoRampColorsAppearOnTheSphere) {
  RenderedFrame f;
  ASSERT_TRUE(stage_->Render(1, request_, &f));
  int dark = 0, light = 0, background = 0;
  for (int row = 0; row < kRes; ++row)
    for (int col = 0; col < kRes; ++col) {
      const glm::vec4 c = Pixel(f.result, col, row);
      if (c.a == 0.0f) {
        EXPECT_EQ(c, glm::vec4(0.0f)) << "background must be transparent black";
        ++background;
      } else if (Near(c, kDarkTone)) {
        ++dark;
      } else if (Near(c, kLightTone)) {
        ++light;
      } else {
        ADD_FAILURE() << "pixel " << col << "," << row << " is neither tone: " << c.r << " " << c.g
                      << " " << c.b;
        return;
      }
    }
  // Half the disk each side of the terminator (π r² / pixel²).
  const double disk = M_PI / std::pow(kViewWidth / kRes, 2);
  EXPECT_NEAR(dark, disk / 2, disk * 0.02);
  EXPECT_NEAR(light, disk / 2, disk * 0.02);
  EXPECT_GT(background, 0);
}

TEST_F(TerminatorTest, MovingTheLightMovesTheTerminator) {
  RenderedFrame first, second;
  ASSERT_TRUE(stage_->Render(1, request_, &first));
  ASSERT_TRUE(stage_->Render(2, request_, &second));
  ExpectTerminator(second.result, 120.0);
  // The light moved behind-right: fewer pixels are lit.
  int litFirst = 0, litSecond = 0;
  for (int i = 0; i < kRes * kRes; ++i) {
    litFirst += first.result.color[4 * i] > 0.5f;
    litSecond += second.result.color[4 * i] > 0.5f;
  }
  EXPECT_LT(litSecond, litFirst * 0.6);
}

}  // namespace
}  // namespace hds::test
