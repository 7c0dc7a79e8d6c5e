// Hard cases of the render path: far from the origin, a camera inside a mesh, a tiny near
// plane, time outside or between nearly equal samples, offsets on a mesh whose topology
// changes. Every pixel finite, the documented fallback taken, nothing thrown away.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/delegate/render_fixture.h"
#include "tests/delegate/stage_snippets.h"

namespace hds::test {
namespace {

RenderedFrame RenderText(const std::string& usda, double frame, glm::ivec2 res = {96, 96}) {
  Diagnostics diag;
  auto stage = StageRender::FromText(usda, diag);
  EXPECT_TRUE(stage) << (diag.All().empty() ? "" : diag.All()[0].Format());
  RenderedFrame f;
  if (!stage) return f;
  RenderRequest request;
  request.resolution = res;
  EXPECT_TRUE(stage->Render(frame, request, &f));
  return f;
}

void ExpectFinite(const RenderResult& r) {
  for (float v : r.color) ASSERT_TRUE(std::isfinite(v));
}

// A sphere and an orthographic camera, both offset by `origin`.
std::string OffsetScene(double origin) {
  const std::string t = "(" + std::to_string(origin) + ", 0, 0)";
  return "#usda 1.0\ndef Xform \"World\" {\n"
         "def Xform \"Ball\" {\n  double3 xformOp:translate = " +
         t +
         "\n"
         "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n" +
         UvSphereMesh("Mesh", 48, 24, 1.0, "  rel material:binding = </World/Looks/Toon>\n") +
         "}\n"
         "def Camera \"Cam\" {\n  token projection = \"orthographic\"\n"
         "  float horizontalAperture = 24\n  float verticalAperture = 24\n"
         "  float2 clippingRange = (0.1, 100)\n"
         "  double3 xformOp:translate = (" +
         std::to_string(origin) +
         ", 0, 5)\n"
         "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n}\n"
         "def DistantLight \"Key\" {\n  float xformOp:rotateY = 60\n"
         "  uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n}\n"
         "def Scope \"Looks\" {\n" +
         TwoToneMaterial("Toon") + "}\n}\n";
}

TEST(RenderHardCases, GeometryAMillionUnitsOutRendersAsAtTheOrigin) {
  const RenderedFrame atOrigin = RenderText(OffsetScene(0.0), 0);
  const RenderedFrame farOut = RenderText(OffsetScene(1.0e6), 0);
  ExpectFinite(farOut.result);
  ASSERT_EQ(atOrigin.result.color.size(), farOut.result.color.size());
  int differing = 0;
  for (size_t i = 0; i < atOrigin.result.color.size(); i += 4)
    differing += std::abs(atOrigin.result.color[i] - farOut.result.color[i]) > 1e-4f;
  // Float positions 1e6 out resolve ~0.06 units; drawing relative to the eye keeps the image.
  EXPECT_LE(differing, 4) << "pixels that changed when the scene moved 1e6 units";
}

TEST(RenderHardCases, CameraInsideAMeshAndATinyNearPlaneStayFinite) {
  const std::string usda =
      "#usda 1.0\ndef Xform \"World\" {\n" +
      UvSphereMesh("Room", 48, 24, 2.0, "  uniform bool doubleSided = true\n") +
      "def Camera \"Cam\" {\n  float2 clippingRange = (0.000001, 1000)\n}\n"
      "def DistantLight \"Key\" {}\n}\n";
  const RenderedFrame f = RenderText(usda, 0);
  ExpectFinite(f.result);
  // Inside a double-sided sphere every pixel sees its inner wall.
  EXPECT_EQ(Covered(f.result), 96 * 96);
}

// A light whose rotation is sampled as given; the sphere is lit on the side it points to.
std::string SampledLight(const std::string& samples) {
  return "#usda 1.0\ndef Xform \"World\" {\n" +
         UvSphereMesh("Ball", 48, 24, 1.0, "  rel material:binding = </World/Looks/Toon>\n") +
         OrthoCamera(2.4) +
         "def DistantLight \"Key\" {\n  float xformOp:rotateY.timeSamples = " + samples +
         "\n"
         "  uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n}\n"
         "def Scope \"Looks\" {\n" +
         TwoToneMaterial("Toon") + "}\n}\n";
}

int LitPixels(const RenderResult& r) {
  int n = 0;
  for (size_t i = 0; i < r.color.size(); i += 4) n += r.color[i] > 0.5f;
  return n;
}

TEST(RenderHardCases, TimesOutsideTheSamplesHoldTheEndValues) {
  const std::string usda = SampledLight("{ 10: 90, 20: 150 }");
  EXPECT_EQ(LitPixels(RenderText(usda, -100).result), LitPixels(RenderText(usda, 10).result));
  EXPECT_EQ(LitPixels(RenderText(usda, 1e9).result), LitPixels(RenderText(usda, 20).result));
  EXPECT_NE(LitPixels(RenderText(usda, 10).result), LitPixels(RenderText(usda, 20).result));
}

TEST(RenderHardCases, OneSampleAndSamplesABillionthApart) {
  EXPECT_EQ(LitPixels(RenderText(SampledLight("{ 5: 90 }"), 0).result),
            LitPixels(RenderText(SampledLight("{ 5: 90 }"), 50).result));
  // Between samples 1e-9 apart the value is interpolated, not divided by ~0 into garbage.
  const RenderedFrame between =
      RenderText(SampledLight("{ 1: 90, 1.000000001: 150 }"), 1.0000000005);
  ExpectFinite(between.result);
  const int lit = LitPixels(between.result);
  EXPECT_LE(lit, LitPixels(RenderText(SampledLight("{ 1: 90 }"), 0).result));
  EXPECT_GE(lit, LitPixels(RenderText(SampledLight("{ 1: 150 }"), 0).result));
}

TEST(RenderHardCases, KeyOffsetsOnAMeshWhoseTopologyChanges) {
  // A quad at frame 1, two triangles (one more point) at frame 2; the offset primvar follows
  // each frame's vertex count.
  const std::string usda =
      "#usda 1.0\ndef Xform \"World\" {\ndef Mesh \"Sheet\" {\n"
      "  uniform token subdivisionScheme = \"none\"\n"
      "  int[] faceVertexCounts.timeSamples = { 1: [4], 2: [3, 3] }\n"
      "  int[] faceVertexIndices.timeSamples = { 1: [0, 1, 2, 3], 2: [0, 1, 4, 4, 2, 3] }\n"
      "  point3f[] points.timeSamples = { 1: [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)],"
      " 2: [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0), (0.9, 0, 0)] }\n"
      "  float[] primvars:stylized:diffuseOffset.timeSamples = { 1: [0, 0, 0, 0], 2: [1, 1, 1, 1, "
      "1] } (\n"
      "    interpolation = \"vertex\"\n  )\n"
      "  rel material:binding = </World/Looks/Toon>\n}\n" +
      OrthoCamera(2.4) +
      "def DistantLight \"Key\" {\n  float xformOp:rotateY = 100\n"
      "  uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n}\n"
      "def Scope \"Looks\" {\n" +
      TwoToneMaterial("Toon") + "}\n}\n";
  Diagnostics diag;
  auto stage = StageRender::FromText(usda, diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(64, 64);
  RenderedFrame f1, f2;
  ASSERT_TRUE(stage->Render(1, request, &f1));
  ASSERT_TRUE(stage->Render(2, request, &f2));
  ExpectFinite(f2.result);
  EXPECT_EQ(f2.stats.refinedMeshes, std::vector<std::string>{"/World/Sheet"});
  // Facing away from the light (L·N < 0) the sheet is dark at frame 1 and lit by the
  // offset of 1 at frame 2.
  EXPECT_EQ(LitPixels(f1.result), 0);
  EXPECT_GT(Covered(f2.result), 1000);
  EXPECT_EQ(LitPixels(f2.result), Covered(f2.result));
}

}  // namespace
}  // namespace hds::test
