// Subdivision in the render: a Catmull-Clark cube cage converges to its limit surface as the
// level rises (measured on the rendered silhouette against OpenSubdiv's limit evaluation), and
// infinitely sharp creases keep the cube's edges where the cage has them.
#include <gtest/gtest.h>

#include <cmath>

#include "delegate/mesh_refiner.h"
#include "render_fixture.h"
#include "stage_snippets.h"

namespace hds::test {
namespace {

constexpr double kViewWidth = 3.0;
constexpr int kRes = 256;

const char* kCubeTopology =
    "  int[] faceVertexCounts = [4, 4, 4, 4, 4, 4]\n"
    "  int[] faceVertexIndices = [0, 1, 3, 2, 2, 3, 5, 4, 4, 5, 7, 6, 6, 7, 1, 0, 1, 7, 5, 3, "
    "6, 0, 2, 4]\n"
    "  point3f[] points = [(-1, -1, 1), (1, -1, 1), (-1, 1, 1), (1, 1, 1), (-1, 1, -1), "
    "(1, 1, -1), (-1, -1, -1), (1, -1, -1)]\n";

std::string CubeStage(const std::string& creases) {
  return "#usda 1.0\ndef Xform \"World\" {\ndef Mesh \"Cube\" {\n"
         "  uniform token subdivisionScheme = \"catmullClark\"\n" +
         std::string(kCubeTopology) + creases + "}\n" + OrthoCamera(kViewWidth) +
         "def DistantLight \"Key\" {}\n}\n";
}

// Half the width of the drawn silhouette along the middle row, in scene units.
double SilhouetteHalfWidth(const RenderResult& r) {
  const int row = r.height / 2;
  int covered = 0;
  for (int col = 0; col < r.width; ++col) covered += Pixel(r, col, row).a > 0.0f;
  return 0.5 * covered * kViewWidth / r.width;
}

// The limit surface's extent along x near y = 0, from OpenSubdiv's limit evaluation.
double LimitHalfWidth() {
  MeshTopology topo;
  topo.faceVertexCounts = {4, 4, 4, 4, 4, 4};
  topo.faceVertexIndices = {0, 1, 3, 2, 2, 3, 5, 4, 4, 5, 7, 6, 6, 7, 1, 0, 1, 7, 5, 3, 6, 0, 2, 4};
  const float cage[] = {-1, -1, 1,  1, -1, 1,  -1, 1,  1,  1, 1,  1,
                        -1, 1,  -1, 1, 1,  -1, -1, -1, -1, 1, -1, -1};
  RefinerInput in;
  in.topology = topo;
  in.level = 6;
  MeshRefiner refiner;
  std::string error;
  EXPECT_TRUE(refiner.Build(in, &error)) << error;
  std::vector<float> limit;
  refiner.LimitPositions(cage, &limit);
  double extent = 0;
  for (size_t i = 0; i + 2 < limit.size(); i += 3)
    if (std::abs(limit[i + 1]) < 0.01) extent = std::max(extent, double(std::abs(limit[i])));
  return extent;
}

TEST(SubdivisionRender, SilhouetteConvergesToTheLimitSurface) {
  Diagnostics diag;
  auto stage = StageRender::FromText(CubeStage(""), diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(kRes, kRes);
  const double limit = LimitHalfWidth();
  const double pixel = kViewWidth / kRes;
  ASSERT_GT(limit, 0.5);
  ASSERT_LT(limit, 1.0);
  double previousError = 1e9;
  for (int level = 0; level <= 4; ++level) {
    RenderedFrame f;
    ASSERT_TRUE(stage->Render(0, request, &f, level));
    const double error = std::abs(SilhouetteHalfWidth(f.result) - limit);
    EXPECT_LE(error, previousError + pixel) << "level " << level;
    previousError = error;
    if (level == 0) {
      EXPECT_NEAR(SilhouetteHalfWidth(f.result), 1.0, pixel) << "level 0 is the cage";
    }
  }
  EXPECT_LE(previousError, 1.5 * pixel) << "level 4 within a pixel and a half of the limit";
}

TEST(SubdivisionRender, InfinitelySharpCreasesKeepTheCubeEdges) {
  // All twelve edges of the cage at sharpness 10 (infinitely sharp).
  const std::string creases =
      "  int[] creaseIndices = [0, 1, 1, 3, 3, 2, 2, 0, 4, 5, 5, 7, 7, 6, 6, 4, 0, 6, 1, 7, 2, 4, "
      "3, 5]\n"
      "  int[] creaseLengths = [2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2, 2]\n"
      "  float[] creaseSharpnesses = [10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10]\n";
  Diagnostics diag;
  auto creased = StageRender::FromText(CubeStage(creases), diag);
  auto smooth = StageRender::FromText(CubeStage(""), diag);
  ASSERT_TRUE(creased && smooth);
  RenderRequest request;
  request.resolution = glm::ivec2(kRes, kRes);
  RenderedFrame c, s;
  ASSERT_TRUE(creased->Render(0, request, &c, 3));
  ASSERT_TRUE(smooth->Render(0, request, &s, 3));
  const double pixel = kViewWidth / kRes;
  EXPECT_NEAR(SilhouetteHalfWidth(c.result), 1.0, pixel);
  EXPECT_LT(SilhouetteHalfWidth(s.result), 1.0 - 10 * pixel);
}

}  // namespace
}  // namespace hds::test
