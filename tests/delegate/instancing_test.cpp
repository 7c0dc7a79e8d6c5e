// Instancing (docs/instancing.md): PointInstancer and native instances render pixel for pixel
// as the same scene written as plain meshes, prototypes are refined and uploaded once, and the
// id AOV names each instance. Stages: tests/delegate/stages/ (instancing_gen.py writes them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "delegate/gpu_mesh.h"
#include "tests/delegate/render_fixture.h"

namespace hds::test {
namespace {

const std::string kStages = HDS_SOURCE_DIR "/tests/delegate/stages/";

std::string Messages(const Diagnostics& d) {
  std::string s;
  for (const Diagnostic& m : d.All()) s += m.Format() + "\n";
  return s;
}

RenderRequest Request(int supersample = 1) {
  RenderRequest r;
  r.resolution = glm::ivec2(160, 96);
  r.supersample = supersample;
  r.SetAov("depth");
  r.SetAov("normal");
  r.SetAov("id");
  r.SetAov("position");
  return r;
}

struct Rendered {
  RenderedFrame frame;
  std::string messages;
};

Rendered RenderFile(const std::string& file, const RenderRequest& request) {
  Diagnostics diag;
  auto stage = StageRender::FromFile(kStages + file, diag);
  Rendered out;
  EXPECT_TRUE(stage) << Messages(diag);
  if (!stage) return out;
  EXPECT_TRUE(stage->Render(stage->startTime(), request, &out.frame)) << file;
  out.messages = Messages(diag) + Messages(stage->diagnostics());
  return out;
}

// Names of the ids the id AOV shows.
std::set<std::string> ShownIds(const RenderResult& r) {
  std::set<std::string> shown;
  for (float id : r.id)
    if (id >= 1 && id <= float(r.primPaths.size())) shown.insert(r.primPaths[size_t(id) - 1]);
  return shown;
}

// `a`: the instanced stage, `b`: the plain one.
void ExpectSameImages(const RenderResult& a, const RenderResult& b) {
  ASSERT_EQ(a.color.size(), b.color.size());
  size_t differing = 0;
  for (size_t i = 0; i < a.color.size(); ++i) differing += a.color[i] != b.color[i];
  EXPECT_EQ(differing, 0u) << "color values differ";
  EXPECT_TRUE(a.normal == b.normal) << "normal AOV differs";
  EXPECT_TRUE(a.depth == b.depth) << "depth AOV differs";
  EXPECT_TRUE(a.position == b.position) << "position AOV differs";
  EXPECT_TRUE(a.edgeDistance == b.edgeDistance) << "edge field differs";
  // The id AOV numbers prims differently, and an instance of a subtree is one id where the
  // plain stage has one per gprim: each plain prim's pixels lie in one instance's.
  ASSERT_EQ(a.id.size(), b.id.size());
  std::map<float, float> plainToInstance;
  size_t mismatched = 0;
  for (size_t i = 0; i < a.id.size(); ++i)
    mismatched += plainToInstance.emplace(b.id[i], a.id[i]).first->second != a.id[i];
  EXPECT_EQ(mismatched, 0u) << "a plain prim's pixels show more than one instance id";
  EXPECT_EQ(a.id.empty(), b.id.empty());
}

class PointInstancerRender : public ::testing::TestWithParam<int> {};  // supersampling

TEST_P(PointInstancerRender, MatchesThePlainMeshesPixelForPixel) {
  const Rendered inst = RenderFile("point_instancer.usda", Request(GetParam()));
  const Rendered plain = RenderFile("point_instancer_plain.usda", Request(GetParam()));
  EXPECT_EQ(inst.messages, "");
  EXPECT_EQ(plain.messages, "");
  ASSERT_GT(Covered(plain.frame.result), 1000);
  ExpectSameImages(inst.frame.result, plain.frame.result);
  // Every pass ran on the instances: g-buffer and edge field (the cage's material), shading.
  EXPECT_EQ(inst.frame.stats.passes, plain.frame.stats.passes);
  EXPECT_NE(std::find(inst.frame.stats.passes.begin(), inst.frame.stats.passes.end(), "edgeField"),
            inst.frame.stats.passes.end());
  // Each id names an instance; 13 is invisible, 15 inactive; 12's nested instancer gives two.
  const std::set<std::string> expected = {"/World/Inst[10]",    "/World/Inst[11]",
                                          "/World/Inst[12][0]", "/World/Inst[12][1]",
                                          "/World/Inst[14]",    "/World/Inst[16]"};
  EXPECT_EQ(ShownIds(inst.frame.result), expected);
  // One refinement and one instanced draw per prototype gprim: Cage, Top, Base, Pip.
  EXPECT_EQ(inst.frame.stats.instancedMeshes, 4);
  EXPECT_EQ(inst.frame.stats.instances, 8);
  EXPECT_EQ(inst.frame.stats.refinedMeshes.size(), 4u);
  EXPECT_EQ(plain.frame.stats.refinedMeshes.size(), 8u);
}

INSTANTIATE_TEST_SUITE_P(Supersample, PointInstancerRender, ::testing::Values(1, 2),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "x" + std::to_string(info.param);
                         });

TEST(NativeInstancing, MatchesThePlainReferencesPixelForPixel) {
  const Rendered inst = RenderFile("native_instances.usda", Request());
  const Rendered plain = RenderFile("native_plain.usda", Request());
  EXPECT_EQ(inst.messages, "");
  EXPECT_EQ(plain.messages, "");
  ASSERT_GT(Covered(plain.frame.result), 1000);
  ExpectSameImages(inst.frame.result, plain.frame.result);
  // /World/T0's three gprims are the prototype of T1 and T2 (T3 is hidden).
  EXPECT_EQ(inst.frame.stats.instancedMeshes, 3);
  EXPECT_EQ(inst.frame.stats.instances, 9);
  EXPECT_EQ(inst.frame.stats.refinedMeshes.size(), 3u);
  EXPECT_EQ(plain.frame.stats.instancedMeshes, 0);
  const std::set<std::string> shown = ShownIds(inst.frame.result);
  EXPECT_TRUE(shown.count("/World/T1/Cage") && shown.count("/World/T2/Group/Top"))
      << "native instances keep their own prim paths in the id AOV";
}

// A stage of `n` instances of one subdivided cube on a grid.
std::string GridStage(int n) {
  std::ostringstream s;
  s << "#usda 1.0\n"
       "def Camera \"Cam\" { double3 xformOp:translate = (0, 0, 100)\n"
       "  uniform token[] xformOpOrder = [\"xformOp:translate\"] }\n"
       "def PointInstancer \"Grid\" {\n  int[] protoIndices = [";
  for (int i = 0; i < n; ++i) s << (i ? ", 0" : "0");
  s << "]\n  point3f[] positions = [";
  for (int i = 0; i < n; ++i)
    s << (i ? ", " : "") << "(" << (i % 40) - 20 << ", " << (i / 40) - 12 << ", 0)";
  s << "]\n  rel prototypes = [</Grid/Cube>]\n"
       "  def Mesh \"Cube\" {\n"
       "    int[] faceVertexCounts = [4, 4, 4, 4, 4, 4]\n"
       "    int[] faceVertexIndices = [4, 5, 7, 6, 1, 0, 2, 3, 5, 1, 3, 7, 0, 4, 6, 2, 6, 7, 3, 2, "
       "0, 1, 5, 4]\n"
       "    point3f[] points = [(-0.4, -0.4, -0.4), (0.4, -0.4, -0.4), (-0.4, 0.4, -0.4), (0.4, "
       "0.4, -0.4),"
       " (-0.4, -0.4, 0.4), (0.4, -0.4, 0.4), (-0.4, 0.4, 0.4), (0.4, 0.4, 0.4)]\n"
       "  }\n}\n";
  return s.str();
}

TEST(InstancingStats, ThousandInstancesRefineOnceAndUploadOnlyTheirTransforms) {
  RenderRequest request;
  request.resolution = glm::ivec2(64, 64);
  std::map<int, FrameStats> stats;
  for (int n : {10, 1000}) {
    Diagnostics diag;
    auto stage = StageRender::FromText(GridStage(n), diag);
    ASSERT_TRUE(stage) << Messages(diag);
    RenderedFrame f;
    ASSERT_TRUE(stage->Render(0, request, &f));
    EXPECT_EQ(Messages(stage->diagnostics()), "");
    EXPECT_EQ(f.stats.refinedMeshes.size(), 1u) << n << " instances";
    EXPECT_EQ(f.stats.instances, n);
    EXPECT_EQ(f.stats.instancedMeshes, 1);
    EXPECT_GT(Covered(f.result), 0);
    stats[n] = f.stats;
  }
  EXPECT_EQ(stats[1000].uploadedBytes - stats[10].uploadedBytes, 990 * sizeof(GpuInstance));
}

TEST(InstancingStats, AnUnchangedFrameUploadsNoInstanceAgain) {
  Diagnostics diag;
  auto stage = StageRender::FromText(GridStage(50), diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(32, 32);
  RenderedFrame first, second;
  ASSERT_TRUE(stage->Render(0, request, &first));
  ASSERT_TRUE(stage->Render(0, request, &second));
  EXPECT_GE(first.stats.uploadedBytes, 50 * sizeof(GpuInstance));
  EXPECT_EQ(second.stats.uploadedBytes, 0u);
  EXPECT_EQ(second.stats.refinedMeshes.size(), 0u);
  EXPECT_EQ(second.result.color, first.result.color);
}

// Sampled positions interpolate like any attribute, and a sequence re-reads them each frame.
TEST(PointInstancerTime, SampledPositionsInterpolate) {
  auto stage = [](const std::string& positions) {
    return "#usda 1.0\n(\n startTimeCode = 0\n endTimeCode = 10\n)\n"
           "def Camera \"Cam\" { double3 xformOp:translate = (0, 0, 12)\n"
           "  uniform token[] xformOpOrder = [\"xformOp:translate\"] }\n"
           "def PointInstancer \"P\" {\n  int[] protoIndices = [0, 0]\n" +
           positions +
           "\n  rel prototypes = [</P/Box>]\n  def Cube \"Box\" { double size = 1 }\n}\n";
  };
  Diagnostics diag;
  auto moving = StageRender::FromText(
      stage("  point3f[] positions.timeSamples = { 0: [(-3, 0, 0), (0, 2, 0)], "
            "10: [(1, 0, 0), (0, -2, 0)] }"),
      diag);
  auto still =
      StageRender::FromText(stage("  point3f[] positions = [(-1, 0, 0), (0, 0, 0)]"), diag);
  ASSERT_TRUE(moving && still) << Messages(diag);
  RenderRequest request;
  request.resolution = glm::ivec2(64, 48);
  RenderedFrame first, middle, expected;
  ASSERT_TRUE(moving->Render(0, request, &first));
  ASSERT_TRUE(moving->Render(5, request, &middle));
  ASSERT_TRUE(still->Render(0, request, &expected));
  EXPECT_GT(Covered(expected.result), 50);
  EXPECT_NE(first.result.color, expected.result.color);
  EXPECT_EQ(middle.result.color, expected.result.color);
}

// An instancer hidden at a later time draws nothing then, and its prototype is not drawn in
// place instead; visible again, its instances come back.
TEST(PointInstancerTime, HiddenInstancerDrawsNothing) {
  std::string text = GridStage(20);
  text.replace(text.find("def PointInstancer \"Grid\" {"), 27,
               "def PointInstancer \"Grid\" {\n  token visibility.timeSamples = { 0: "
               "\"inherited\", 1: \"invisible\", 2: \"inherited\" }");
  Diagnostics diag;
  auto stage = StageRender::FromText(text, diag);
  ASSERT_TRUE(stage) << Messages(diag);
  RenderRequest request;
  request.resolution = glm::ivec2(64, 64);
  RenderedFrame shown, hidden, again;
  ASSERT_TRUE(stage->Render(0, request, &shown));
  ASSERT_TRUE(stage->Render(1, request, &hidden));
  ASSERT_TRUE(stage->Render(2, request, &again));
  EXPECT_GT(Covered(shown.result), 0);
  EXPECT_EQ(Covered(hidden.result), 0);
  EXPECT_EQ(again.result.color, shown.result.color);
}

// A light-only frame of instances is relit from the surface capture (the relight pass's
// material rectangles cover every instance) and matches the frame drawn in full.
TEST(PointInstancerRelight, LightOnlyFrameMatchesTheDrawnFrame) {
  std::string text = GridStage(60);
  text +=
      "def DistantLight \"Key\" {\n  float3 xformOp:rotateXYZ.timeSamples = "
      "{ 0: (-30, -40, 0), 1: (-10, 50, 0) }\n"
      "  uniform token[] xformOpOrder = [\"xformOp:rotateXYZ\"]\n}\n";
  Diagnostics diag;
  auto relit = StageRender::FromText(text, diag);
  auto drawn = StageRender::FromText(text, diag);
  ASSERT_TRUE(relit && drawn) << Messages(diag);
  RenderRequest request;
  request.resolution = glm::ivec2(160, 96);
  RenderedFrame first, second, reference;
  ASSERT_TRUE(relit->Render(0, request, &first));
  ASSERT_TRUE(relit->Render(1, request, &second));
  request.relight = false;
  ASSERT_TRUE(drawn->Render(1, request, &reference));
  EXPECT_EQ(second.stats.passes, std::vector<std::string>{"relight"});
  EXPECT_GT(Covered(reference.result), 150);
  ASSERT_EQ(second.result.color.size(), reference.result.color.size());
  float worst = 0;
  for (size_t i = 0; i < second.result.color.size(); ++i)
    worst = std::max(worst, std::abs(second.result.color[i] - reference.result.color[i]));
  EXPECT_LE(worst, 1e-6f);
  EXPECT_NE(first.result.color, second.result.color);
}

}  // namespace
}  // namespace hds::test
