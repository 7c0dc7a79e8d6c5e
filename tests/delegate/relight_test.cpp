// Light-only frames re-shade the surface kept from the last drawn frame
// (delegate/surface_capture.h): the relit pixels are the drawn ones, the meshes, g-buffer and
// edge field are not drawn again, and any change but lights draws again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/delegate/render_fixture.h"

namespace hds::test {
namespace {

RenderRequest Request(bool relight, glm::ivec2 resolution = glm::ivec2(192, 108)) {
  RenderRequest r;
  r.resolution = resolution;
  r.relight = relight;
  return r;
}

float MaxDifference(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  float d = 0.0f;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

int DifferingPixels(const RenderResult& a, const RenderResult& b) {
  int n = 0;
  for (size_t i = 0; i + 3 < a.color.size(); i += 4)
    n += std::abs(a.color[i] - b.color[i]) + std::abs(a.color[i + 1] - b.color[i + 1]) +
             std::abs(a.color[i + 2] - b.color[i + 2]) >
         1e-3f;
  return n;
}

std::unique_ptr<StageRender> Open(const std::string& stage) {
  Diagnostics diag;
  auto render = StageRender::FromFile(HDS_SOURCE_DIR "/stages/" + stage, diag);
  EXPECT_TRUE(render) << stage;
  return render;
}

using Passes = std::vector<std::string>;
// The demo's passes: it draws ink lines (docs/lines.md), again on relit frames.
const Passes kDrawn = {"gbuffer", "shade", "lines"};
const Passes kRelit = {"relight", "lines"};

TEST(Relight, LightOnlyFramesAreRelitAndMatchDrawnFrames) {
  // The demo creature held still while the key light sweeps: only lights vary over time. Its
  // ink lines are drawn again on relit frames (their widths follow the light).
  const std::vector<double> frames = {1, 9, 17, 25};
  std::vector<RenderedFrame> relit(frames.size()), drawn(frames.size());
  auto a = Open("demo_lighting.usda");
  for (size_t i = 0; i < frames.size(); ++i)
    ASSERT_TRUE(a->Render(frames[i], Request(true), &relit[i]));
  auto b = Open("demo_lighting.usda");
  for (size_t i = 0; i < frames.size(); ++i)
    ASSERT_TRUE(b->Render(frames[i], Request(false), &drawn[i]));

  EXPECT_EQ(relit[0].stats.passes, kDrawn);
  for (size_t i = 0; i < frames.size(); ++i) {
    SCOPED_TRACE(frames[i]);
    if (i > 0) {
      EXPECT_EQ(relit[i].stats.passes, kRelit);
      EXPECT_EQ(relit[i].stats.compiledPrograms, 0);  // compiled with the capture
    }
    EXPECT_EQ(drawn[i].stats.passes, kDrawn);
    EXPECT_GT(Covered(relit[i].result), 192 * 108 / 10);
    EXPECT_LE(MaxDifference(relit[i].result.color, drawn[i].result.color), 1e-6f);
  }
  // The key light really moved: the comparison above is not of one image with itself.
  EXPECT_GT(DifferingPixels(relit[1].result, relit[3].result), 500);
}

TEST(Relight, AovsSupersamplingAndEdgeFieldMatchDrawnFrames) {
  // edge_cube: an edge-enhanced toon cube, nothing time-varying. A second frame at another time
  // changes nothing but is still a frame to render: relit, without g-buffer and edge field.
  RenderRequest request = Request(true, glm::ivec2(96, 64));
  request.supersample = 2;
  request.SetAov("depth");
  request.SetAov("normal");
  request.SetAov("id");
  RenderRequest reference = request;
  reference.relight = false;
  RenderedFrame relit1, relit2, drawn;
  auto a = Open("edge_cube.usda");
  ASSERT_TRUE(a->Render(1, request, &relit1));
  ASSERT_TRUE(a->Render(2, request, &relit2));
  auto b = Open("edge_cube.usda");
  ASSERT_TRUE(b->Render(2, reference, &drawn));
  EXPECT_EQ(relit1.stats.passes, (Passes{"gbuffer", "edgeField", "shade", "resolve"}));
  EXPECT_EQ(relit2.stats.passes, (Passes{"relight", "resolve"}));
  EXPECT_EQ(drawn.stats.passes, (Passes{"gbuffer", "edgeField", "shade", "resolve"}));
  EXPECT_LE(MaxDifference(relit2.result.color, drawn.result.color), 1e-6f);
  EXPECT_EQ(relit2.result.depth, drawn.result.depth);
  EXPECT_EQ(relit2.result.normal, drawn.result.normal);
  EXPECT_EQ(relit2.result.id, drawn.result.id);
}

TEST(Relight, DetailOffsetsMatchDrawnFrames) {
  RenderedFrame first, relit, drawn;
  auto a = Open("detail_band.usda");
  ASSERT_TRUE(a->Render(1, Request(true), &first));
  ASSERT_TRUE(a->Render(1, Request(true), &relit));
  auto b = Open("detail_band.usda");
  ASSERT_TRUE(b->Render(1, Request(false), &drawn));
  EXPECT_EQ(relit.stats.passes, Passes{"relight"});
  EXPECT_LE(MaxDifference(relit.result.color, drawn.result.color), 1e-6f);
}

TEST(Relight, AnyChangeButLightsDrawsAgain) {
  auto a = Open("demo_lighting.usda");
  RenderedFrame f;
  ASSERT_TRUE(a->Render(1, Request(true), &f));
  ASSERT_TRUE(a->Render(2, Request(true), &f));
  EXPECT_EQ(f.stats.passes, kRelit);
  // A mesh changed (as an edit of its points would mark it): drawn, and kept again.
  a->index().changeTracker().MarkDirty("/Demo/Creature/Geom/Head", MeshDirty::Points);
  ASSERT_TRUE(a->Render(3, Request(true), &f));
  EXPECT_EQ(f.stats.passes, kDrawn);
  ASSERT_TRUE(a->Render(4, Request(true), &f));
  EXPECT_EQ(f.stats.passes, kRelit);
  // Another resolution, another camera framing, or the bare Lambert baseline: drawn.
  ASSERT_TRUE(a->Render(5, Request(true, glm::ivec2(96, 54)), &f));
  EXPECT_EQ(f.stats.passes, kDrawn);
  RenderRequest lambert = Request(true, glm::ivec2(96, 54));
  lambert.bareLambert = true;
  ASSERT_TRUE(a->Render(6, lambert, &f));
  EXPECT_EQ(f.stats.passes, Passes{"lambert"});
  ASSERT_TRUE(a->Render(7, Request(true, glm::ivec2(96, 54)), &f));
  EXPECT_EQ(f.stats.passes, kDrawn);  // the Lambert frame replaced the capture
  // Another set of AOVs: drawn (only the requested AOV targets were drawn and kept).
  RenderRequest depth = Request(true, glm::ivec2(96, 54));
  depth.SetAov("depth");
  ASSERT_TRUE(a->Render(8, depth, &f));
  EXPECT_EQ(f.stats.passes, kDrawn);
  ASSERT_TRUE(a->Render(9, depth, &f));
  EXPECT_EQ(f.stats.passes, kRelit);
  RenderRequest id = Request(true, glm::ivec2(96, 54));
  id.SetAov("id");
  ASSERT_TRUE(a->Render(10, id, &f));
  EXPECT_EQ(f.stats.passes, kDrawn);
}

TEST(Relight, StagesWhoseMeshesMoveKeepNoCapture) {
  // The demo breathes: every frame draws its meshes, and none pays for keeping a capture.
  auto a = Open("demo.usda");
  RenderRequest request = Request(true);
  request.supersample = 1;  // the demo's own 2x2 would add a resolve pass
  RenderedFrame f;
  ASSERT_TRUE(a->Render(1, request, &f));
  ASSERT_TRUE(a->Render(1, request, &f));  // same time, nothing dirty: still drawn
  EXPECT_EQ(f.stats.passes, kDrawn);
}

}  // namespace
}  // namespace hds::test
