// Bad input in the render: a binding to a material that does not exist falls back with one
// warning; a mesh with bad topology is reported by path and skipped while the rest renders.
#include <gtest/gtest.h>

#include "render_fixture.h"
#include "stage_snippets.h"

namespace hds::test {
namespace {

TEST(RenderRobustness, UnknownMaterialFallsBackWithOneWarning) {
  const std::string usda =
      "#usda 1.0\ndef Xform \"World\" {\n" +
      UvSphereMesh("Ball", 32, 16, 1.0, "  rel material:binding = </World/Looks/Missing>\n") +
      OrthoCamera(2.4) + "def DistantLight \"Key\" {}\n}\n";
  Diagnostics diag;
  auto stage = StageRender::FromText(usda, diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(64, 64);
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(0, request, &f));
  EXPECT_GT(Covered(f.result), 1000);
  int warnings = 0;
  for (const Diagnostic& d : stage->diagnostics().Warnings())
    warnings += d.message.find("/World/Looks/Missing") != std::string::npos;
  EXPECT_EQ(warnings, 1);
}

TEST(RenderRobustness, BadTopologyIsReportedAndSkippedWhileTheRestRenders) {
  const std::string usda =
      "#usda 1.0\ndef Xform \"World\" {\n" + UvSphereMesh("Ball", 32, 16, 0.5) +
      "def Mesh \"Broken\" {\n"
      "  int[] faceVertexCounts = [4]\n"
      "  int[] faceVertexIndices = [0, 1, 2, 9]\n"
      "  point3f[] points = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]\n}\n" +
      OrthoCamera(2.4) + "def DistantLight \"Key\" {}\n}\n";
  Diagnostics diag;
  auto stage = StageRender::FromText(usda, diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(64, 64);
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(0, request, &f));
  EXPECT_GT(Covered(f.result), 200);
  bool named = false;
  for (const Diagnostic& d : stage->diagnostics().Errors())
    named |=
        d.where.prim == "/World/Broken" || d.message.find("/World/Broken") != std::string::npos;
  EXPECT_TRUE(named) << "the broken mesh is reported by path";
}

}  // namespace
}  // namespace hds::test
