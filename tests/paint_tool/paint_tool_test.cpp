// `hdstylized paint` end to end: the binary paints strokes on a lit UV sphere, the output layer
// is opened and rendered through the real delegate, and what the user sees is checked: the
// painted patch, the untouched rest, key-frame interpolation, picking, errors and file safety.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <regex>
#include <set>

#include "schemas/mesh.h"
#include "shading/offset_mesh.h"
#include "tests/paint_tool/paint_tool_fixture.h"

namespace hds::test {
namespace {

namespace fs = std::filesystem;

// Cage edges are about 2 pi / 96 = 0.065 long (quad diagonal 0.092): a pixel more than this
// from a region boundary lies on faces whose vertices are all on the same side of it.
constexpr double kMargin = 0.1;
// A stroke deep in the shadow (L.N about -0.8), facing the camera.
const std::vector<glm::dvec3> kDarkLine = {OnSphere(-0.8, -0.12, 0.6), OnSphere(-0.8, 0.12, 0.6)};
const std::vector<glm::dvec3> kLitLine = {OnSphere(0.8, -0.12, 0.6), OnSphere(0.8, 0.12, 0.6)};
constexpr double kRadius = 0.25, kBand = 0.35;

class PaintToolTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ScratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    stage_ = dir_ + "/stage.usda";
    out_ = dir_ + "/painted.usda";
    WriteFile(stage_, SphereStageText());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // Writes `strokes` as a stroke file and runs the tool from stage_ to out_.
  ToolRun Paint(const std::vector<std::string>& strokes, const std::string& name = "strokes") {
    const std::string file = dir_ + "/" + name + ".json";
    WriteFile(file, StrokeFile(strokes));
    return RunTool("paint " + stage_ + " --strokes " + file + " --out " + out_);
  }

  static std::string Boundary(const std::string& mode, const std::vector<glm::dvec3>& line,
                              const std::string& frame = "1") {
    return ObjectStroke("\"frame\": " + frame + ", \"brush\": \"boundary\", \"mode\": \"" + mode +
                            "\", \"target\": \"diffuse\", \"radius\": " + std::to_string(kRadius) +
                            ", \"bandWidth\": " + std::to_string(kBand),
                        line);
  }

  std::string dir_, stage_, out_;
};

// Test 1: light patch in the shadow; outside D nothing changes, inside C it is lit, and the
// band keeps its tone.
TEST_F(PaintToolTest, BoundaryStrokeLightsCAndLeavesTheRestAlone) {
  const ToolRun run = Paint({Boundary("light", kDarkLine)});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const RenderResult before = RenderStage(stage_, 1.0);
  const RenderResult after = RenderStage(out_, 1.0);
  ASSERT_EQ(before.color.size(), after.color.size());
  int inC = 0, outsideD = 0, band = 0;
  for (size_t i = 0; i < size_t(kRes) * kRes; ++i) {
    const double d =
        OnBall(before, i) ? DistanceToPolyline(PixelPosition(before, i), kDarkLine) : 1e9;
    if (d < kRadius - kMargin) {
      ++inC;
      EXPECT_FALSE(IsLit(before, i)) << "pixel " << i << " was lit before the stroke";
      EXPECT_TRUE(IsLit(after, i)) << "pixel " << i << " inside C is not lit";
    } else if (d > kRadius + kBand + kMargin) {
      ++outsideD;
      for (int c = 0; c < 4; ++c)
        ASSERT_EQ(before.color[4 * i + c], after.color[4 * i + c]) << "pixel " << i << " outside D";
    } else if (d > kRadius + kMargin && d < kRadius + kBand - kMargin) {
      ++band;
      EXPECT_EQ(IsLit(before, i), IsLit(after, i)) << "pixel " << i << " in D-C changed tone";
    }
  }
  EXPECT_GT(inC, 30);
  EXPECT_GT(band, 100);
  EXPECT_GT(outsideD, 5000);
}

// Test 2: zero at frame 1 (authored), painted at frame 11, half the offset at frame 6.
TEST_F(PaintToolTest, KeyFramesInterpolateLinearlyBetweenZeroAndThePaintedFrame) {
  const size_t n = size_t(kSlices + 1) * (kStacks + 1);
  std::string zeros;
  for (size_t v = 0; v < n; ++v) zeros += v ? ", 0" : "0";
  WriteFile(stage_, SphereStageText("  float[] primvars:stylized:diffuseOffset (interpolation = "
                                    "\"vertex\")\n  float[] primvars:stylized:diffuseOffset."
                                    "timeSamples = {\n    1: [" +
                                    zeros + "],\n  }\n"));
  // The boundary brush lifts C just to the threshold, so half of it is dark again; the
  // intensity stroke near the terminator leaves a smaller lit patch at half its offset.
  const ToolRun run =
      Paint({Boundary("light", kDarkLine, "11"),
             ObjectStroke("\"frame\": 11, \"brush\": \"intensity\", \"mode\": \"light\", "
                          "\"target\": \"diffuse\", \"radius\": 0.4, \"magnitude\": 1",
                          {OnSphere(-0.3, -0.5, 0.8), OnSphere(-0.3, -0.3, 0.9)})});
  ASSERT_EQ(run.exitCode, 0) << run.output;

  const std::vector<float> at1 = ReadOffsets(out_, 1.0), at6 = ReadOffsets(out_, 6.0),
                           at11 = ReadOffsets(out_, 11.0);
  ASSERT_EQ(at6.size(), n);
  ASSERT_EQ(at11.size(), n);
  int painted = 0;
  for (size_t v = 0; v < n; ++v) {
    EXPECT_EQ(at1[v], 0.0f);
    EXPECT_EQ(at6[v], 0.5f * at11[v]) << "vertex " << v;
    painted += at11[v] != 0.0f;
  }
  EXPECT_GT(painted, 50);

  // The render at frame 6 is the render of a stage whose offsets are half the painted ones.
  std::ostringstream half;
  half.precision(9);
  for (size_t v = 0; v < n; ++v) half << (v ? ", " : "") << 0.5f * at11[v];
  const std::string reference = dir_ + "/half.usda";
  WriteFile(reference, SphereStageText("  float[] primvars:stylized:diffuseOffset = [" +
                                       half.str() + "] (interpolation = \"vertex\")\n"));
  const RenderResult r1 = RenderStage(out_, 1.0), r6 = RenderStage(out_, 6.0),
                     r11 = RenderStage(out_, 11.0), predicted = RenderStage(reference, 1.0);
  int lit1 = 0, lit6 = 0, lit11 = 0, wrong = 0;
  for (size_t i = 0; i < size_t(kRes) * kRes; ++i) {
    lit1 += IsLit(r1, i);
    lit6 += IsLit(r6, i);
    lit11 += IsLit(r11, i);
    wrong += IsLit(r6, i) != IsLit(predicted, i);
  }
  EXPECT_EQ(wrong, 0) << "pixels whose frame-6 tone is not that of half the offset";
  EXPECT_GT(lit6, lit1 + 20);  // the half patch is there, and smaller than the whole one
  EXPECT_GT(lit11, lit6 + 20);
}

// Test 3a: dark mode carves a shadow into the lit side.
TEST_F(PaintToolTest, DarkModeRemovesALitArea) {
  const ToolRun run = Paint({Boundary("dark", kLitLine)});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::vector<glm::dvec3> points = ReadBallPoints(stage_);
  const std::vector<float> offsets = ReadOffsets(out_, 1.0);
  ASSERT_EQ(offsets.size(), points.size());
  int darkened = 0;
  for (size_t v = 0; v < points.size(); ++v) {
    const double d = DistanceToPolyline(points[v], kLitLine);
    const double lightDotN = points[v].x;  // unit sphere: N = P, L = +X
    if (d <= kRadius) {
      EXPECT_LT(lightDotN + offsets[v], 0.0) << "vertex " << v << " in C stays lit";
      ++darkened;
    } else if (d > kRadius + kBand + 1e-6) {
      EXPECT_EQ(offsets[v], 0.0f) << "vertex " << v << " outside D";
    }
  }
  EXPECT_GT(darkened, 20);
  const RenderResult before = RenderStage(stage_, 1.0), after = RenderStage(out_, 1.0);
  int inC = 0;
  for (size_t i = 0; i < size_t(kRes) * kRes; ++i)
    if (OnBall(before, i) &&
        DistanceToPolyline(PixelPosition(before, i), kLitLine) < kRadius - kMargin) {
      ++inC;
      EXPECT_TRUE(IsLit(before, i));
      EXPECT_FALSE(IsLit(after, i)) << "pixel " << i << " inside C is still lit";
    }
  EXPECT_GT(inC, 30);
}

// Test 3b: the intensity brush adds up to `magnitude` inside its radius and nothing outside;
// near the terminator that lights the pixels around the centerline.
TEST_F(PaintToolTest, IntensityBrushChangesOnlyInsideItsRadius) {
  const std::vector<glm::dvec3> line = {OnSphere(-0.2, -0.1, 0.97), OnSphere(-0.2, 0.1, 0.97)};
  const double radius = 0.4, magnitude = 0.6;
  const ToolRun run = Paint({ObjectStroke(
      "\"frame\": 1, \"brush\": \"intensity\", \"mode\": \"light\", \"target\": \"diffuse\", "
      "\"radius\": 0.4, \"magnitude\": 0.6",
      line)});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::vector<glm::dvec3> points = ReadBallPoints(stage_);
  const std::vector<float> offsets = ReadOffsets(out_, 1.0);
  ASSERT_EQ(offsets.size(), points.size());
  float largest = 0.0f;
  for (size_t v = 0; v < points.size(); ++v) {
    const double d = DistanceToPolyline(points[v], line);
    if (d > radius + 1e-6) {
      EXPECT_EQ(offsets[v], 0.0f) << "vertex " << v << " outside the radius";
    }
    if (d < radius - 0.02) {
      EXPECT_GT(offsets[v], 0.0f) << "vertex " << v;
    }
    EXPECT_LE(offsets[v], magnitude + 1e-6);
    largest = std::max(largest, offsets[v]);
  }
  EXPECT_GT(largest, 0.9 * magnitude);

  const RenderResult before = RenderStage(stage_, 1.0), after = RenderStage(out_, 1.0);
  int lit = 0;
  for (size_t i = 0; i < size_t(kRes) * kRes; ++i) {
    const double d = OnBall(before, i) ? DistanceToPolyline(PixelPosition(before, i), line) : 1e9;
    if (d > radius + kMargin) {
      for (int c = 0; c < 4; ++c)
        ASSERT_EQ(before.color[4 * i + c], after.color[4 * i + c])
            << "pixel (" << i % kRes << ", " << i / kRes << ") outside the radius";
    }
    if (d < 0.1) {  // offset >= 0.84 * 0.6 there, L.N >= -0.32
      EXPECT_FALSE(IsLit(before, i));
      EXPECT_TRUE(IsLit(after, i)) << "pixel " << i << " by the centerline is not lit";
      ++lit;
    }
  }
  EXPECT_GT(lit, 10);
}

// Test 3c: the smoothing brush evens the painted offsets out inside its radius and leaves every
// other vertex as the previous stroke left it.
TEST_F(PaintToolTest, SmoothingBrushEvensOutOnlyInsideItsRadius) {
  // A patch with no band, so its boundary is a step of the term across one edge.
  const std::string patchStroke = ObjectStroke(
      "\"frame\": 1, \"brush\": \"boundary\", \"mode\": \"light\", \"target\": \"diffuse\", "
      "\"radius\": 0.25, \"bandWidth\": 0",
      kDarkLine);
  ASSERT_EQ(Paint({patchStroke}, "patch").exitCode, 0);
  const std::vector<float> patch = ReadOffsets(out_, 1.0);
  // Across the patch boundary, where the term changes fastest.
  const std::vector<glm::dvec3> line = {OnSphere(-0.8, 0.25, 0.55), OnSphere(-0.8, 0.35, 0.5)};
  const double radius = 0.2;
  const ToolRun run =
      Paint({patchStroke, ObjectStroke("\"frame\": 1, \"brush\": \"smooth\", \"target\": "
                                       "\"diffuse\", \"radius\": 0.2, \"magnitude\": 1",
                                       line)});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::vector<float> smoothed = ReadOffsets(out_, 1.0);

  Diagnostics diag;
  std::unique_ptr<Stage> stage = Stage::Open(stage_, diag);
  MeshTopology topology;
  ASSERT_TRUE(ReadMeshTopology(*stage->GetPrim("/World/Ball"), 1.0, &topology, diag));
  const std::vector<glm::dvec3> points = ReadBallPoints(stage_);
  const OffsetMesh mesh = OffsetMesh::FromPolygons(points, {}, topology.faceVertexCounts,
                                                   topology.faceVertexIndices, diag);
  ASSERT_EQ(smoothed.size(), points.size());
  ASSERT_EQ(patch.size(), points.size());
  // The steepest step of the term (L.N + offset) across an edge near the smoothing line.
  auto steepest = [&](const std::vector<float>& o) {
    double step = 0.0;
    for (const OffsetMesh::Edge& e : mesh.Edges())
      if (DistanceToPolyline(points[e.a], line) < radius / 2 &&
          DistanceToPolyline(points[e.b], line) < radius / 2)
        step = std::max(step, std::abs(points[e.a].x + o[e.a] - points[e.b].x - o[e.b]));
    return step;
  };
  int changed = 0;
  for (size_t v = 0; v < points.size(); ++v) {
    const double d = DistanceToPolyline(points[v], line);
    if (d > radius + 1e-6) {
      EXPECT_EQ(smoothed[v], patch[v]) << "vertex " << v << " outside";
    }
    changed += d < radius && smoothed[v] != patch[v];
  }
  EXPECT_GT(steepest(patch), 0.3);  // the step is there before
  EXPECT_LT(steepest(smoothed), 0.75 * steepest(patch));
  EXPECT_GT(changed, 5);
}

// Test 4: strokes the tool cannot apply are errors naming the stroke; nothing is written.
TEST_F(PaintToolTest, StrokeMissingTheMeshIsAnErrorAndWritesNothing) {
  const std::string miss =
      "{\"mesh\": \"/World/Ball\", \"frame\": 1, \"brush\": \"boundary\", \"mode\": \"light\", "
      "\"target\": \"diffuse\", \"radius\": 0.2, \"bandWidth\": 0.1, \"centerline\": {\"screen\": "
      "{\"camera\": \"/World/Camera\", \"resolution\": [128, 128], \"points\": [[3, 4], [5, 6]]}}}";
  ToolRun run = Paint({Boundary("light", kDarkLine), miss});
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("stroke 1"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("(3, 4)"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("/World/Camera"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("background"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out_));

  std::string light = Boundary("light", kDarkLine);
  light.replace(light.find("/World/Ball"), 11, "/World/Sun");
  run = Paint({light});
  EXPECT_EQ(run.exitCode, 1) << run.output;
  EXPECT_NE(run.output.find("stroke 0"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("/World/Sun"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("not a Mesh"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out_));
}

// Test 5: a screen-space centerline picked through the camera paints what the same line in
// object space paints.
TEST_F(PaintToolTest, ScreenSpaceStrokePaintsLikeTheObjectSpaceStroke) {
  ASSERT_EQ(Paint({Boundary("light", kDarkLine)}, "object").exitCode, 0);
  const std::vector<float> objectOffsets = ReadOffsets(out_, 1.0);
  std::ostringstream pixels;
  for (int k = 0; k <= 4; ++k) {
    const glm::dvec3 p = OnSphere(-0.8, -0.12 + 0.06 * k, 0.6);  // along kDarkLine, on the surface
    const glm::dvec2 px = ToPixel(p);
    pixels << (k ? ", " : "") << "[" << px.x << ", " << px.y << "]";
  }
  const ToolRun run = Paint(
      {"{\"mesh\": \"/World/Ball\", \"frame\": 1, \"brush\": \"boundary\", \"mode\": \"light\", "
       "\"target\": \"diffuse\", \"radius\": 0.25, \"bandWidth\": 0.35, \"centerline\": "
       "{\"screen\": {\"camera\": \"/World/Camera\", \"resolution\": [128, 128], \"points\": [" +
       pixels.str() + "]}}}"},
      "screen");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::vector<float> screenOffsets = ReadOffsets(out_, 1.0);
  const std::vector<glm::dvec3> points = ReadBallPoints(stage_);
  ASSERT_EQ(objectOffsets.size(), points.size());
  ASSERT_EQ(screenOffsets.size(), points.size());
  int both = 0, either = 0;
  for (size_t v = 0; v < points.size(); ++v) {
    const bool a = points[v].x + objectOffsets[v] >= 0 && points[v].x < 0;
    const bool b = points[v].x + screenOffsets[v] >= 0 && points[v].x < 0;
    both += a && b;
    either += a || b;
  }
  EXPECT_GT(both, 20);
  EXPECT_GT(double(both) / either, 0.8) << both << " of " << either << " painted vertices shared";
}

// Test 6: deterministic output; the input is never written, not even when --out names it.
TEST_F(PaintToolTest, RerunIsByteIdenticalAndTheInputIsNeverModified) {
  struct stat statBefore {};
  ASSERT_EQ(stat(stage_.c_str(), &statBefore), 0);
  const std::string input = ReadFile(stage_);
  ASSERT_EQ(Paint({Boundary("light", kDarkLine)}).exitCode, 0);
  const std::string first = ReadFile(out_);
  ASSERT_EQ(Paint({Boundary("light", kDarkLine)}).exitCode, 0);
  EXPECT_EQ(ReadFile(out_), first);
  EXPECT_FALSE(first.empty());

  for (const std::string& same :
       {stage_, dir_ + "/../" + fs::path(dir_).filename().string() + "/stage.usda"}) {
    WriteFile(dir_ + "/s.json", StrokeFile({Boundary("light", kDarkLine)}));
    const ToolRun run = RunTool("paint " + stage_ + " --strokes " + dir_ + "/s.json --out " + same);
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("never rewritten"), std::string::npos) << run.output;
  }
  struct stat statAfter {};
  ASSERT_EQ(stat(stage_.c_str(), &statAfter), 0);
  EXPECT_EQ(ReadFile(stage_), input);
  EXPECT_EQ(statAfter.st_mtim.tv_sec, statBefore.st_mtim.tv_sec);
  EXPECT_EQ(statAfter.st_mtim.tv_nsec, statBefore.st_mtim.tv_nsec);
}

// Test 7: a run that fails part-way leaves the previous output as it was, and no temporaries.
TEST_F(PaintToolTest, FailureLeavesThePreviousOutputIntact) {
  ASSERT_EQ(Paint({Boundary("light", kDarkLine)}, "good").exitCode, 0);
  const std::string previous = ReadFile(out_);
  const std::string missing = ObjectStroke(
      "\"frame\": 1, \"brush\": \"boundary\", \"mode\": \"light\", \"target\": \"diffuse\", "
      "\"radius\": 0.2, \"bandWidth\": 0.1, \"light\": \"/World/NoSuchLight\"",
      kLitLine);
  const std::string invalid = ObjectStroke(
      "\"frame\": 1, \"brush\": \"boundary\", \"mode\": \"light\", \"target\": \"diffuse\", "
      "\"radius\": -1, \"bandWidth\": 0.1",
      kLitLine);
  for (const std::string& second : {missing, invalid}) {
    const ToolRun run = Paint({Boundary("dark", kLitLine), second}, "bad");
    EXPECT_EQ(run.exitCode, 1) << run.output;
    EXPECT_NE(run.output.find("stroke 1"), std::string::npos) << run.output;
    EXPECT_EQ(ReadFile(out_), previous);
  }
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir_)) names.insert(entry.path().filename());
  EXPECT_EQ(names, (std::set<std::string>{"stage.usda", "painted.usda", "good.json", "bad.json"}));
}

// Test 8: one report line per stroke with counts that match the stroke's geometry.
TEST_F(PaintToolTest, ReportLineNamesCountsAndSolverFigures) {
  const ToolRun run = Paint({Boundary("light", kDarkLine)});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  const std::regex line(
      R"(stroke 0 \(/World/Ball @1, boundary light diffuse\): C (\d+), D (\d+) vertices, (\d+) )"
      R"(changed; constraints (\d+) \(\+(\d+)\), solve ([0-9.]+) ms, evaluate ([0-9.]+) ms, )"
      R"(condition ([0-9.e+]+), stabilization (\S+), wrong side (\d+))");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(run.output, m, line)) << run.output;
  int expectC = 0, expectD = 0;
  for (const glm::dvec3& p : ReadBallPoints(stage_)) {
    const double d = DistanceToPolyline(p, kDarkLine);
    expectC += d <= kRadius;
    expectD += d <= kRadius + kBand;
  }
  const int c = std::stoi(m[1]), d = std::stoi(m[2]);
  EXPECT_NEAR(c, expectC, 0.1 * expectC);
  EXPECT_NEAR(d, expectD, 0.1 * expectD);
  EXPECT_LT(c, d);
  EXPECT_GT(std::stoi(m[3]), c);    // the band changes too
  EXPECT_GT(std::stoi(m[4]), 10);   // boundary points on the edges of C and D
  EXPECT_GE(std::stod(m[8]), 1.0);  // a condition estimate
  EXPECT_EQ(std::stoi(m[10]), 0);   // every vertex on its side
  EXPECT_NE(run.output.find("wrote " + out_), std::string::npos);
}

// The example of docs/paint.md keeps working on the stage it was written for.
TEST_F(PaintToolTest, ExampleStrokeFilePaintsTheOffsetsDemo) {
  const std::string demo = HDS_SOURCE_DIR "/stages/offsets_demo.usda";
  const ToolRun run = RunTool(
      "paint " + demo +
      " --strokes " HDS_SOURCE_DIR "/stages/strokes/offsets_demo_strokes.json --out " + out_);
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("stroke 3 (/World/Posed @1, intensity light specular)"),
            std::string::npos)
      << run.output;
  const std::vector<float> before = ReadOffsets(demo, 21.0, "primvars:stylized:diffuseOffset",
                                                "/World/Keyed"),
                           after = ReadOffsets(out_, 21.0, "primvars:stylized:diffuseOffset",
                                               "/World/Keyed");
  ASSERT_EQ(before.size(), after.size());
  int changed = 0;
  for (size_t v = 0; v < after.size(); ++v) changed += after[v] != before[v];
  EXPECT_GT(changed, 10);
  EXPECT_LT(changed, int(after.size()) / 4);
  // Frame 11's key is carried over untouched.
  EXPECT_EQ(ReadOffsets(out_, 11.0, "primvars:stylized:diffuseOffset", "/World/Keyed"),
            ReadOffsets(demo, 11.0, "primvars:stylized:diffuseOffset", "/World/Keyed"));
  EXPECT_FALSE(ReadOffsets(out_, 1.0, "primvars:stylized:diffuseOffset", "/World/Posed").empty());
  EXPECT_FALSE(ReadOffsets(out_, 1.0, "primvars:stylized:specularOffset", "/World/Posed").empty());
}

}  // namespace
}  // namespace hds::test
