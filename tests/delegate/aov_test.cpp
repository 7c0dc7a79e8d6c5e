// AOVs: each requested alone is drawn and read back exactly as when all are requested, and
// what was not requested comes back empty (the shading pass draws only the requested targets).
#include "delegate/aov.h"

#include <gtest/gtest.h>

#include "tests/delegate/render_fixture.h"

namespace hds::test {
namespace {

struct AovCase {
  const char* name;
  bool depth, normal, id, position;
};

class AovAlone : public ::testing::TestWithParam<int> {};  // the supersampling factor

RenderRequest Request(int supersample, const AovCase& c) {
  RenderRequest r;
  r.resolution = glm::ivec2(96, 54);
  r.supersample = supersample;
  r.SetAov("depth", c.depth);
  r.SetAov("normal", c.normal);
  r.SetAov("id", c.id);
  r.SetAov("position", c.position);
  return r;
}

// AOVs are asked for by name (delegate/aov.h); a name that is none is an error, not an empty
// buffer.
TEST(Aov, AnUnknownNameIsAnErrorNamingTheKnownOnes) {
  Diagnostics diag;
  auto stage = StageRender::FromFile(HDS_SOURCE_DIR "/stages/edge_cube.usda", diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(32, 32);
  request.SetAov("albedo");
  RenderedFrame f;
  EXPECT_FALSE(stage->Render(stage->startTime(), request, &f));
  ASSERT_TRUE(stage->diagnostics().HasErrors());
  EXPECT_EQ(stage->diagnostics().Errors().back().message,
            "unknown AOV 'albedo' (color, depth, normal, id, position, lines)");
  EXPECT_EQ(FindAov("id")->storage, AovStorage::Uint);
  EXPECT_EQ(FindAov("normal")->channels, (std::vector<std::string>{"N.X", "N.Y", "N.Z"}));
}

TEST_P(AovAlone, MatchesTheFullSetAndLeavesTheOthersEmpty) {
  Diagnostics diag;
  auto stage = StageRender::FromFile(HDS_SOURCE_DIR "/stages/edge_cube.usda", diag);
  ASSERT_TRUE(stage);
  RenderedFrame all;
  ASSERT_TRUE(stage->Render(stage->startTime(),
                            Request(GetParam(), {"all", true, true, true, true}), &all));
  ASSERT_GT(Covered(all.result), 0);
  // Before each case another stage fills every target, so that a target the case should have
  // drawn but did not cannot pass with the values of the frame before.
  auto other = StageRender::FromFile(HDS_SOURCE_DIR "/stages/demo.usda", diag);
  ASSERT_TRUE(other);
  for (const AovCase& c :
       {AovCase{"depth", true, false, false, false}, AovCase{"normal", false, true, false, false},
        AovCase{"id", false, false, true, false}, AovCase{"position", false, false, false, true}}) {
    SCOPED_TRACE(c.name);
    RenderedFrame one;
    ASSERT_TRUE(other->Render(other->startTime(),
                              Request(GetParam(), {"all", true, true, true, true}), &one));
    ASSERT_TRUE(stage->Render(stage->startTime(), Request(GetParam(), c), &one));
    EXPECT_EQ(one.result.color, all.result.color);
    EXPECT_EQ(one.result.depth, c.depth || c.position ? all.result.depth : std::vector<float>());
    EXPECT_EQ(one.result.normal, c.normal ? all.result.normal : std::vector<float>());
    EXPECT_EQ(one.result.id, c.id ? all.result.id : std::vector<float>());
    EXPECT_EQ(one.result.position, c.position ? all.result.position : std::vector<float>());
  }
}

INSTANTIATE_TEST_SUITE_P(Supersample, AovAlone, ::testing::Values(1, 2),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "x" + std::to_string(info.param);
                         });

}  // namespace
}  // namespace hds::test
