// Change tracking: a frame does only the work its changes call for. A light that moves
// re-shades without re-refining; a deforming mesh is re-evaluated every frame but refined once.
#include <gtest/gtest.h>

#include <algorithm>

#include "render_fixture.h"
#include "stage_snippets.h"

namespace hds::test {
namespace {

const char* kCube =
    "  int[] faceVertexCounts = [4, 4, 4, 4, 4, 4]\n"
    "  int[] faceVertexIndices = [0, 1, 3, 2, 2, 3, 5, 4, 4, 5, 7, 6, 6, 7, 1, 0, 1, 7, 5, 3, "
    "6, 0, 2, 4]\n";
const char* kCubePoints =
    "[(-0.5, -0.5, 0.5), (0.5, -0.5, 0.5), (-0.5, 0.5, 0.5), (0.5, 0.5, 0.5), (-0.5, 0.5, -0.5), "
    "(0.5, 0.5, -0.5), (-0.5, -0.5, -0.5), (0.5, -0.5, -0.5)]";

std::string Stage(bool deforming) {
  std::string s =
      "#usda 1.0\n(\n  startTimeCode = 1\n  endTimeCode = 10\n)\n"
      "def Xform \"World\" {\n"
      "def Mesh \"Static\" {\n" +
      std::string(kCube) + "  point3f[] points = " + kCubePoints +
      "\n"
      "  double3 xformOp:translate = (-0.8, 0, 0)\n"
      "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n"
      "  rel material:binding = </World/Looks/Toon>\n}\n";
  if (deforming) {
    s += "def Mesh \"Deforming\" {\n" + std::string(kCube) +
         "  point3f[] points.timeSamples = { 1: " + kCubePoints +
         ", 10: [(-0.5, -0.5, 0.5), (0.5, -0.5, 0.5), (-0.5, 0.9, 0.5), (0.5, 0.9, 0.5), "
         "(-0.5, 0.9, -0.5), (0.5, 0.9, -0.5), (-0.5, -0.5, -0.5), (0.5, -0.5, -0.5)] }\n"
         "  double3 xformOp:translate = (0.8, 0, 0)\n"
         "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n}\n";
  }
  s += OrthoCamera(3.0) +
       "def DistantLight \"Key\" {\n"
       "  float xformOp:rotateY.timeSamples = { 1: 20, 10: 160 }\n"
       "  uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n}\n"
       "def Scope \"Looks\" {\n" +
       TwoToneMaterial("Toon") + "}\n}\n";
  return s;
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(ChangeTracking, OnlyALightMovesSoTheMeshIsRefinedOnceAndNeverReEvaluated) {
  Diagnostics diag;
  auto stage = StageRender::FromText(Stage(false), diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(64, 64);
  std::vector<float> previousColor;
  for (int frame = 1; frame <= 10; ++frame) {
    RenderedFrame f;
    ASSERT_TRUE(stage->Render(frame, request, &f));
    if (frame == 1) {
      EXPECT_EQ(f.stats.refinedMeshes, std::vector<std::string>{"/World/Static"});
      EXPECT_EQ(f.stats.evaluatedMeshes, std::vector<std::string>{"/World/Static"});
      EXPECT_GT(f.stats.uploadedBytes, 0u);
    } else {
      EXPECT_TRUE(f.stats.refinedMeshes.empty()) << "frame " << frame;
      EXPECT_TRUE(f.stats.evaluatedMeshes.empty()) << "frame " << frame;
      EXPECT_EQ(f.stats.uploadedBytes, 0u) << "frame " << frame;
      EXPECT_NE(f.result.color, previousColor) << "the moving light must re-shade frame " << frame;
    }
    // No edge material: the shading pass alone; later frames re-shade the surface it kept.
    EXPECT_EQ(f.stats.passes, std::vector<std::string>{frame == 1 ? "shade" : "relight"});
    previousColor = f.result.color;
  }
}

TEST(ChangeTracking, ADeformingMeshIsEvaluatedEveryFrameAndRefinedOnce) {
  Diagnostics diag;
  auto stage = StageRender::FromText(Stage(true), diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(64, 64);
  for (int frame = 1; frame <= 10; ++frame) {
    RenderedFrame f;
    ASSERT_TRUE(stage->Render(frame, request, &f));
    EXPECT_TRUE(Contains(f.stats.evaluatedMeshes, "/World/Deforming")) << "frame " << frame;
    if (frame == 1) {
      EXPECT_EQ(f.stats.refinedMeshes.size(), 2u);
    } else {
      EXPECT_TRUE(f.stats.refinedMeshes.empty()) << "frame " << frame;
      EXPECT_FALSE(Contains(f.stats.evaluatedMeshes, "/World/Static")) << "frame " << frame;
      EXPECT_GT(f.stats.uploadedBytes, 0u);
    }
  }
}

TEST(ChangeTracking, ChangingTheSubdivisionLevelRefinesAgain) {
  Diagnostics diag;
  auto stage = StageRender::FromText(Stage(false), diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(32, 32);
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(1, request, &f, 1));
  ASSERT_TRUE(stage->Render(1, request, &f, 1));
  EXPECT_TRUE(f.stats.refinedMeshes.empty());
  ASSERT_TRUE(stage->Render(1, request, &f, 3));
  EXPECT_EQ(f.stats.refinedMeshes, std::vector<std::string>{"/World/Static"});
}

}  // namespace
}  // namespace hds::test
