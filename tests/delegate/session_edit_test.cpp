// Live edits through the render session (RenderSession::SetValue): each edit marks exactly the
// prims it changes, so the next frame re-syncs those and nothing else is refined, evaluated or
// uploaded; the image shows the edit.
#include <gtest/gtest.h>

#include <algorithm>

#include "render_fixture.h"
#include "stage_snippets.h"

namespace hds::test {
namespace {

constexpr int kSlices = 16, kStacks = 8;
constexpr int kVertices = (kSlices + 1) * (kStacks + 1);

std::string Sphere(const std::string& name, double x, const std::string& material) {
  std::string offsets;
  for (int i = 0; i < kVertices; ++i) offsets += (i ? ", 0" : "0");
  return UvSphereMesh(name, kSlices, kStacks, 0.6,
                      "  double3 xformOp:translate = (" + std::to_string(x) +
                          ", 0, 0)\n"
                          "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n"
                          "  float[] primvars:stylized:diffuseOffset = [" +
                          offsets +
                          "] (interpolation = \"vertex\")\n"
                          "  rel material:binding = </World/Looks/" +
                          material + ">\n");
}

std::string Stage() {
  return "#usda 1.0\ndef Xform \"World\" {\n"
         "  double3 xformOp:translate = (0, 0, 0)\n"
         "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n" +
         Sphere("A", -0.8, "MatA") + Sphere("B", 0.8, "MatB") + OrthoCamera(3.2) +
         "def DistantLight \"Key\" {\n"
         "  float inputs:intensity = 1\n"
         "  float xformOp:rotateY = 30\n"
         "  uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n}\n"
         "def Scope \"Looks\" {\n" +
         TwoToneMaterial("MatA") + TwoToneMaterial("MatB") + "}\n}\n";
}

using Paths = std::vector<std::string>;

Paths Sorted(Paths v) {
  std::sort(v.begin(), v.end());
  return v;
}

RenderRequest Request() {
  RenderRequest r;
  r.resolution = glm::ivec2(96, 48);
  r.supersample = 1;
  return r;
}

// Pixels of the left (A) and right (B) halves that changed.
struct Changed {
  int left = 0, right = 0;
};
Changed Compare(const RenderResult& a, const RenderResult& b) {
  Changed c;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (glm::length(Pixel(a, x, y) - Pixel(b, x, y)) > 1e-4f)
        ++(x < a.width / 2 ? c.left : c.right);
  return c;
}

class SessionEdit : public ::testing::Test {
 protected:
  void SetUp() override {
    Diagnostics diag;
    stage_ = StageRender::FromText(Stage(), diag);
    ASSERT_TRUE(stage_) << diag.All().size();
    ASSERT_TRUE(stage_->Render(0, Request(), &first_));
    EXPECT_EQ(Sorted(first_.stats.syncedPrims),
              (Paths{"/World/A", "/World/B", "/World/Cam", "/World/Key", "/World/Looks/MatA",
                     "/World/Looks/MatB"}));
    ASSERT_TRUE(stage_->Render(0, Request(), &still_));
    EXPECT_TRUE(still_.stats.syncedPrims.empty()) << "nothing changed, nothing syncs";
  }
  void Edit(const std::string& prim, const std::string& attribute, const Value& value) {
    std::string error;
    ASSERT_TRUE(stage_->session().SetValue(prim, attribute, value, &error)) << error;
    ASSERT_TRUE(stage_->Render(0, Request(), &edited_));
  }
  // Synced exactly `prims`; refined nothing; evaluated `evaluated`; uploaded only when evaluated.
  void ExpectWork(const Paths& prims, const Paths& evaluated) {
    EXPECT_EQ(Sorted(edited_.stats.syncedPrims), prims);
    EXPECT_TRUE(edited_.stats.refinedMeshes.empty());
    EXPECT_EQ(edited_.stats.evaluatedMeshes, evaluated);
    if (evaluated.empty())
      EXPECT_EQ(edited_.stats.uploadedBytes, 0u);
    else
      EXPECT_GT(edited_.stats.uploadedBytes, 0u);
  }
  std::unique_ptr<StageRender> stage_;
  RenderedFrame first_, still_, edited_;
};

TEST_F(SessionEdit, AMaterialInputResyncsOnlyThatMaterial) {
  Edit("/World/Looks/MatA/Shader", "inputs:diffuseRamp:colors",
       Value::Numbers("color3f", {0.1, 0.3, 0.1, 0.2, 0.9, 0.2}, true));
  ExpectWork({"/World/Looks/MatA"}, {});
  const Changed c = Compare(still_.result, edited_.result);
  EXPECT_GT(c.left, 100);
  EXPECT_EQ(c.right, 0) << "MatB's sphere is untouched";
}

TEST_F(SessionEdit, ALightResyncsOnlyTheLightAndRelights) {
  Edit("/World/Key", "inputs:intensity", Value::Number("float", 0.25));
  ExpectWork({"/World/Key"}, {});
  EXPECT_EQ(edited_.stats.passes, std::vector<std::string>{"relight"});
  const Changed c = Compare(still_.result, edited_.result);
  EXPECT_GT(c.left, 100);
  EXPECT_GT(c.right, 100);
}

TEST_F(SessionEdit, ATransformResyncsOnlyThatMesh) {
  Edit("/World/B", "xformOp:translate", Value::Numbers("double3", {0.8, 0.3, 0.0}, false));
  ExpectWork({"/World/B"}, {});
  const Changed c = Compare(still_.result, edited_.result);
  EXPECT_EQ(c.left, 0);
  EXPECT_GT(c.right, 20);
}

TEST_F(SessionEdit, AnOffsetPrimvarReEvaluatesOnlyThatMesh) {
  // A painted offset of -1 everywhere darkens A to its shadow tone (Eq. 3.2: L.N + o_d).
  Edit("/World/A", "primvars:stylized:diffuseOffset",
       Value::Numbers("float", std::vector<double>(kVertices, -1.0), true));
  ExpectWork({"/World/A"}, {"/World/A"});
  EXPECT_LT(edited_.stats.uploadedBytes, first_.stats.uploadedBytes / 2)
      << "only the offset attribute goes to the GPU";
  const Changed c = Compare(still_.result, edited_.result);
  EXPECT_GT(c.left, 100);
  EXPECT_EQ(c.right, 0);
}

TEST_F(SessionEdit, MovingAParentMovesEverythingBeneath) {
  Edit("/World", "xformOp:translate", Value::Numbers("double3", {0.0, 0.2, 0.0}, false));
  ExpectWork({"/World/A", "/World/B", "/World/Cam", "/World/Key"}, {});
  // The camera moved with the spheres, and a distant light's direction does not change.
  EXPECT_EQ(Compare(still_.result, edited_.result).left, 0);
  EXPECT_EQ(Compare(still_.result, edited_.result).right, 0);
}

TEST_F(SessionEdit, BadEditsAreRefusedWithAReason) {
  std::string error;
  RenderSession& session = stage_->session();
  EXPECT_FALSE(session.SetValue("/World/Nope", "points", Value::Number("float", 1), &error));
  EXPECT_EQ(error, "no prim </World/Nope>");
  EXPECT_FALSE(session.SetValue("/World/A", "noSuchAttribute", Value::Number("float", 1), &error));
  EXPECT_EQ(error, "</World/A> has no attribute 'noSuchAttribute'");
  EXPECT_FALSE(
      session.SetValue("/World/A", "xformOp:translate", Value::Number("float", 1), &error));
  EXPECT_NE(error.find("double3"), std::string::npos) << error;
  EXPECT_FALSE(session.SetValue("/World/A", "purpose", Value::Text("token", "guide"), &error));
  EXPECT_NE(error.find("new session"), std::string::npos) << error;
  RenderedFrame after;
  ASSERT_TRUE(stage_->Render(0, Request(), &after));
  EXPECT_TRUE(after.stats.syncedPrims.empty()) << "a refused edit changes nothing";
  EXPECT_EQ(after.result.color, still_.result.color);
}

}  // namespace
}  // namespace hds::test
