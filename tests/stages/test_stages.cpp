// The project's own stages (stages/*.usda, written by stages/generators/*.py): each one
// parses with no diagnostics, composes with no errors, and holds what its generator promises
// (prims, time ranges, animation, creases, bindings, light directions).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/glm.hpp>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "schemas/camera.h"
#include "schemas/light.h"
#include "schemas/material.h"
#include "schemas/mesh.h"
#include "schemas/render_settings.h"
#include "schemas/stage.h"
#include "schemas/usda_parser.h"
#include "schemas/xformable.h"

namespace hds {
namespace {

namespace fs = std::filesystem;

const std::string kStages = std::string(HDS_SOURCE_DIR) + "/stages/";

std::string Describe(const Diagnostics& diag) {
  std::string text;
  for (const Diagnostic& d : diag.All()) text += d.Format() + "\n";
  return text;
}

std::unique_ptr<Stage> OpenStage(const std::string& name) {
  Diagnostics diag;
  auto stage = Stage::Open(kStages + name, diag);
  EXPECT_NE(stage, nullptr) << name << "\n" << Describe(diag);
  EXPECT_FALSE(diag.HasErrors()) << name << "\n" << Describe(diag);
  return stage;
}

const Prim& GetPrim(const Stage& stage, const std::string& path) {
  const Prim* prim = stage.GetPrim(path);
  if (!prim) {
    ADD_FAILURE() << "missing prim " << path;
    return stage.PseudoRoot();
  }
  return *prim;
}

std::vector<std::string> StageFiles() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kStages))
    if (entry.path().extension() == ".usda") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

double MaxAbsDifference(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  double m = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    m = std::max(m, double(glm::length(a[i] - b[i])));
  return m;
}

// Where a world point lands in the camera's normalized device coordinates at `time`.
glm::dvec3 ProjectToNdc(const Stage& stage, const std::string& cameraPath, glm::dvec3 world,
                        double aspect, double time) {
  CameraData cam = ReadCamera(GetPrim(stage, cameraPath), time);
  glm::dvec4 clip = cam.ProjectionMatrix(aspect) * cam.ViewMatrix() * glm::dvec4(world, 1.0);
  return glm::dvec3(clip) / clip.w;
}

glm::dvec3 BoundsCenter(const std::vector<glm::vec3>& points, const glm::dmat4& toWorld) {
  glm::dvec3 lo(1e30), hi(-1e30);
  for (const glm::vec3& p : points) {
    glm::dvec3 w = glm::dvec3(toWorld * glm::dvec4(glm::dvec3(p), 1.0));
    lo = glm::min(lo, w);
    hi = glm::max(hi, w);
  }
  return 0.5 * (lo + hi);
}

// ---------------------------------------------------------------------------------------------
// Every stage

TEST(Stages, TheExpectedStagesExist) {
  std::set<std::string> names;
  for (const std::string& n : StageFiles()) names.insert(n);
  for (const char* expected :
       {"demo.usda", "sphere_terminator.usda", "edge_cube.usda", "straight_panel.usda",
        "detail_band.usda", "litsphere_lookdev.usda", "offsets_demo.usda", "demo_lighting.usda"})
    EXPECT_TRUE(names.count(expected)) << expected;
}

TEST(Stages, EveryStageParsesWithoutDiagnostics) {
  for (const std::string& name : StageFiles()) {
    Diagnostics diag;
    auto layer = ReadUsdaFile(kStages + name, diag);
    EXPECT_NE(layer, nullptr) << name;
    EXPECT_TRUE(diag.All().empty()) << name << "\n" << Describe(diag);
  }
}

TEST(Stages, EveryStageIsSmallEnoughToReview) {
  for (const std::string& name : StageFiles())
    EXPECT_LT(fs::file_size(kStages + name), 2u * 1024u * 1024u) << name;
}

TEST(Stages, EveryStageComposesWithRenderSettingsAndACamera) {
  for (const std::string& name : StageFiles()) {
    SCOPED_TRACE(name);
    auto stage = OpenStage(name);
    if (!stage) continue;
    EXPECT_EQ(stage->upAxis(), 'Y');
    EXPECT_DOUBLE_EQ(stage->metersPerUnit(), 1.0);
    ASSERT_FALSE(stage->defaultPrim().empty());
    EXPECT_NE(stage->GetPrim("/" + stage->defaultPrim()), nullptr);

    const Prim& settings = GetPrim(*stage, "/Render/Settings");
    EXPECT_EQ(settings.typeName(), "RenderSettings");
    ASSERT_NE(settings.GetAttribute("stylized:subdivisionLevel"), nullptr);
    EXPECT_FALSE(settings.GetAttribute("stylized:subdivisionLevel")->isFallback);
    auto rs = ReadRenderSettings(*stage, 1.0);
    ASSERT_TRUE(rs.has_value());
    EXPECT_GT(rs->resolution.x, 0);
    EXPECT_GT(rs->resolution.y, 0);
    const Prim* cam = stage->GetPrim(rs->cameraPath);
    ASSERT_NE(cam, nullptr) << "camera " << rs->cameraPath;
    EXPECT_EQ(cam->typeName(), "Camera");

    // Every material a prim binds exists and has a surface shader.
    for (const Prim* prim : stage->Traverse()) {
      std::string bound = ComputeBoundMaterial(*stage, *prim);
      if (bound.empty() || !(prim->IsA("Gprim") || prim->typeName() == "GeomSubset")) continue;
      Diagnostics diag;
      auto net = ReadMaterial(*stage, bound, 1.0, diag);
      ASSERT_TRUE(net.has_value()) << prim->path() << " -> " << bound << "\n" << Describe(diag);
      ASSERT_NE(net->Surface(), nullptr) << bound;
      EXPECT_TRUE(net->Surface()->id == "StylizedToon" || net->Surface()->id == "StylizedLitSphere")
          << bound << " " << net->Surface()->id;
    }
  }
}

TEST(Stages, AnimatedStagesDeclareTheirFrameRange) {
  struct Range {
    const char* name;
    double start, end;
  };
  for (Range r : {Range{"demo.usda", 1, 48}, Range{"sphere_terminator.usda", 1, 10},
                  Range{"straight_panel.usda", 1, 24}, Range{"offsets_demo.usda", 1, 21},
                  Range{"litsphere_lookdev.usda", 1, 48}, Range{"demo_lighting.usda", 1, 48}}) {
    auto stage = OpenStage(r.name);
    if (!stage) continue;
    EXPECT_TRUE(stage->timeRange().authored) << r.name;
    EXPECT_DOUBLE_EQ(stage->timeRange().startTimeCode, r.start) << r.name;
    EXPECT_DOUBLE_EQ(stage->timeRange().endTimeCode, r.end) << r.name;
    EXPECT_DOUBLE_EQ(stage->timeRange().timeCodesPerSecond, 24.0) << r.name;
  }
}

// ---------------------------------------------------------------------------------------------
// demo_lighting.usda

TEST(DemoLightingStage, HoldsTheDemoPoseWhileOnlyTheKeyLightMoves) {
  auto lighting = OpenStage("demo_lighting.usda");
  auto demo = OpenStage("demo.usda");
  ASSERT_TRUE(lighting && demo);
  const std::string geom = "/Demo/Creature/Geom";
  const Prim& head = GetPrim(*lighting, geom + "/Head");
  const auto pose = ReadPoints(head, 1.0);
  EXPECT_LT(MaxAbsDifference(pose, ReadPoints(GetPrim(*demo, geom + "/Head"), 1.0)), 1e-4);
  EXPECT_EQ(ReadPoints(head, 23.0), pose);  // held: the demo breathes here
  EXPECT_GT(MaxAbsDifference(ReadPoints(GetPrim(*demo, geom + "/Head"), 23.0), pose), 1e-3);
  std::vector<std::string> varying;
  for (const Prim* prim : lighting->Traverse())
    for (const auto& [name, attr] : prim->attributes())
      if (attr.IsTimeVarying()) varying.push_back(prim->path() + "." + name);
  EXPECT_EQ(varying, std::vector<std::string>{"/Demo/Lights/Key.xformOp:translate"});
}

// ---------------------------------------------------------------------------------------------
// demo.usda

class DemoStage : public ::testing::Test {
 protected:
  void SetUp() override {
    stage_ = OpenStage("demo.usda");
    ASSERT_NE(stage_, nullptr);
  }
  std::unique_ptr<Stage> stage_;
  const std::string geom_ = "/Demo/Creature/Geom";
};

TEST_F(DemoStage, HeadIsASubdividedCageOfCharacterSize) {
  const Prim& head = GetPrim(*stage_, geom_ + "/Head");
  MeshTopology topo;
  Diagnostics diag;
  ASSERT_TRUE(ReadMeshTopology(head, 1.0, &topo, diag)) << Describe(diag);
  EXPECT_EQ(topo.scheme, SubdivisionScheme::CatmullClark);
  EXPECT_GE(topo.VertexCount(), 300);
  EXPECT_LE(topo.VertexCount(), 1500);
  EXPECT_EQ(ReadPoints(head, 1.0).size(), size_t(topo.VertexCount()));
}

TEST_F(DemoStage, CreasesAndCornersAreAuthoredConsistently) {
  for (const char* name : {"/Head", "/HornL", "/HornR"}) {
    SCOPED_TRACE(name);
    MeshTopology topo;
    Diagnostics diag;
    ASSERT_TRUE(ReadMeshTopology(GetPrim(*stage_, geom_ + name), 1.0, &topo, diag));
    ASSERT_FALSE(topo.creaseLengths.empty());
    int total = 0;
    for (int n : topo.creaseLengths) {
      EXPECT_GE(n, 2);
      total += n;
    }
    EXPECT_EQ(total, int(topo.creaseIndices.size()));
    EXPECT_EQ(topo.creaseSharpnesses.size(), topo.creaseLengths.size());
    for (float s : topo.creaseSharpnesses) EXPECT_GT(s, 0.0f);
    EXPECT_FALSE(topo.cornerIndices.empty());
    EXPECT_EQ(topo.cornerIndices.size(), topo.cornerSharpnesses.size());
    // Every crease is a chain of real edges: consecutive vertices share a face edge.
    std::set<std::pair<int, int>> edges;
    size_t at = 0;
    for (int n : topo.faceVertexCounts) {
      for (int k = 0; k < n; ++k) {
        int a = topo.faceVertexIndices[at + k], b = topo.faceVertexIndices[at + (k + 1) % n];
        edges.insert({std::min(a, b), std::max(a, b)});
      }
      at += n;
    }
    at = 0;
    for (int n : topo.creaseLengths) {
      for (int k = 0; k + 1 < n; ++k) {
        int a = topo.creaseIndices[at + k], b = topo.creaseIndices[at + k + 1];
        EXPECT_TRUE(edges.count({std::min(a, b), std::max(a, b)})) << a << "-" << b;
      }
      at += n;
    }
  }
}

TEST_F(DemoStage, HeadDeformsOverTime) {
  const Prim& head = GetPrim(*stage_, geom_ + "/Head");
  EXPECT_TRUE(ArePointsTimeVarying(head));
  auto p1 = ReadPoints(head, 1.0);
  auto p25 = ReadPoints(head, 25.0);
  auto p23 = ReadPoints(head, 23.0);  // between the samples at 21 and 25
  ASSERT_EQ(p1.size(), p25.size());
  double moved = MaxAbsDifference(p1, p25);
  EXPECT_GT(moved, 0.01);  // visible (the jaw drops at frame 25)...
  EXPECT_LT(moved, 0.25);  // ...but gentle
  EXPECT_GT(MaxAbsDifference(p23, p25), 0.0);
  // The loop closes: frame 49 (a sample past the end) equals frame 1.
  EXPECT_LT(MaxAbsDifference(p1, ReadPoints(head, 49.0)), 1e-4);
  EXPECT_FALSE(IsTopologyTimeVarying(head));
}

TEST_F(DemoStage, HeadHasFaceVaryingTextureCoordinates) {
  const Prim& head = GetPrim(*stage_, geom_ + "/Head");
  auto st = ReadPrimvar(head, "st", 1.0);
  ASSERT_TRUE(st.has_value());
  EXPECT_EQ(st->interpolation, Interpolation::FaceVarying);
  MeshTopology topo;
  Diagnostics diag;
  ASSERT_TRUE(ReadMeshTopology(head, 1.0, &topo, diag));
  EXPECT_EQ(st->value.Count(), topo.faceVertexIndices.size());
  EXPECT_EQ(st->TupleSize(), 2);
}

TEST_F(DemoStage, KeyLightMovesAndRimLightHolds) {
  const Prim& key = GetPrim(*stage_, "/Demo/Lights/Key");
  const Prim& rim = GetPrim(*stage_, "/Demo/Lights/Rim");
  EXPECT_EQ(key.typeName(), "SphereLight");
  EXPECT_EQ(rim.typeName(), "DistantLight");
  EXPECT_TRUE(IsLightTimeVarying(key));
  EXPECT_FALSE(IsLightTimeVarying(rim));
  LightData k1 = ReadLight(key, 1.0), k48 = ReadLight(key, 48.0);
  EXPECT_GT(glm::length(k1.Position() - k48.Position()), 1.0);
  // Left of the creature at the start, right of it at the end, in front of it throughout.
  EXPECT_LT(k1.Position().x, 0.0);
  EXPECT_GT(k48.Position().x, 0.0);
  EXPECT_GT(ReadLight(key, 24.0).Position().z, 0.0);
  // The rim light comes from behind: it travels toward the camera (+Z).
  EXPECT_GT(ReadLight(rim, 1.0).Direction().z, 0.5);
}

TEST_F(DemoStage, CameraFramesTheHeadAtEveryFrame) {
  auto rs = ReadRenderSettings(*stage_, 1.0);
  ASSERT_TRUE(rs.has_value());
  EXPECT_EQ(rs->cameraPath, "/Demo/Camera");
  double aspect = double(rs->resolution.x) / rs->resolution.y;
  const Prim& head = GetPrim(*stage_, geom_ + "/Head");
  for (double t : {1.0, 25.0, 48.0}) {
    auto points = ReadPoints(head, t);
    glm::dmat4 world = ComputeWorldTransform(head, t);
    glm::dvec3 center =
        ProjectToNdc(*stage_, "/Demo/Camera", BoundsCenter(points, world), aspect, t);
    EXPECT_LT(std::abs(center.x), 0.3) << t;
    EXPECT_LT(std::abs(center.y), 0.3) << t;
    // The whole head is inside the frame.
    for (const glm::vec3& p : points) {
      glm::dvec3 ndc = ProjectToNdc(*stage_, "/Demo/Camera",
                                    glm::dvec3(world * glm::dvec4(glm::dvec3(p), 1.0)), aspect, t);
      ASSERT_LT(std::abs(ndc.x), 1.0);
      ASSERT_LT(std::abs(ndc.y), 1.0);
      ASSERT_GT(ndc.z, -1.0);
      ASSERT_LT(ndc.z, 1.0);
    }
  }
}

TEST_F(DemoStage, MaterialsAreBoundPerPart) {
  const std::string looks = "/Demo/Creature/Looks/";
  EXPECT_EQ(ComputeBoundMaterial(*stage_, GetPrim(*stage_, geom_ + "/Head")), looks + "Skin");
  EXPECT_EQ(ComputeBoundMaterial(*stage_, GetPrim(*stage_, geom_ + "/EarL")), looks + "Skin");
  EXPECT_EQ(ComputeBoundMaterial(*stage_, GetPrim(*stage_, geom_ + "/HornR")), looks + "Horn");
  EXPECT_EQ(ComputeBoundMaterial(*stage_, GetPrim(*stage_, geom_ + "/EyeL/Pupil")),
            looks + "Pupil");
  EXPECT_EQ(ComputeBoundMaterial(*stage_, GetPrim(*stage_, geom_ + "/EyeL/White")),
            looks + "EyeWhite");

  // The eye's subsets partition its faces.
  const Prim& eye = GetPrim(*stage_, geom_ + "/EyeL");
  MeshTopology topo;
  Diagnostics diag;
  ASSERT_TRUE(ReadMeshTopology(eye, 1.0, &topo, diag));
  std::vector<int> covered(topo.faceVertexCounts.size(), 0);
  auto subsets = ReadGeomSubsets(eye, 1.0);
  ASSERT_EQ(subsets.size(), 2u);
  for (const GeomSubset& s : subsets) {
    EXPECT_EQ(s.familyName, "materialBind");
    for (int f : s.indices) covered.at(f) += 1;
  }
  for (int c : covered) EXPECT_EQ(c, 1);
}

// The README's first image: round pupils (their border a ring of the eyeball, not the outline
// of coarse cage faces, which subdivides into a rounded square) and anti-aliasing by default.
TEST_F(DemoStage, PupilsAreRoundAndTheFirstImageIsAntiAliased) {
  for (const char* name : {"/EyeL", "/EyeR"}) {
    SCOPED_TRACE(name);
    const Prim& eye = GetPrim(*stage_, geom_ + name);
    MeshTopology topo;
    Diagnostics diag;
    ASSERT_TRUE(ReadMeshTopology(eye, 1.0, &topo, diag));
    const std::vector<glm::vec3> points = ReadPoints(eye, 1.0);
    std::vector<std::vector<int>> faces;
    for (size_t f = 0, at = 0; f < topo.faceVertexCounts.size(); at += topo.faceVertexCounts[f++])
      faces.emplace_back(topo.faceVertexIndices.begin() + at,
                         topo.faceVertexIndices.begin() + at + topo.faceVertexCounts[f]);
    std::set<int> pupilVertices, whiteVertices;
    for (const GeomSubset& s : ReadGeomSubsets(eye, 1.0))
      for (int f : s.indices)
        for (int v : faces.at(f))
          (s.path == eye.path() + "/Pupil" ? pupilVertices : whiteVertices).insert(v);
    glm::dvec3 center(0.0), pupilCenter(0.0);
    for (const glm::vec3& p : points) center += glm::dvec3(p) / double(points.size());
    for (int v : pupilVertices) pupilCenter += glm::dvec3(points[v]) / double(pupilVertices.size());
    const glm::dvec3 gaze = glm::normalize(pupilCenter - center);
    // The border: vertices of both subsets. Round: all at one distance from the gaze axis.
    double lo = 1e9, hi = 0.0;
    int border = 0;
    for (int v : pupilVertices) {
      if (!whiteVertices.count(v)) continue;
      const glm::dvec3 d = glm::dvec3(points[v]) - center;
      const double radius = glm::length(d - glm::dot(d, gaze) * gaze);
      lo = std::min(lo, radius), hi = std::max(hi, radius), ++border;
    }
    EXPECT_GE(border, 16);  // a ring fine enough to subdivide into a circle
    EXPECT_LT(hi - lo, 0.12 * hi) << "border radii " << lo << " .. " << hi;
  }
  auto settings = ReadRenderSettings(*stage_, 1.0);
  ASSERT_TRUE(settings.has_value());
  EXPECT_GE(settings->supersample, 2);
}

TEST_F(DemoStage, SkinIsAThreeToneToonWithABlinnHighlight) {
  Diagnostics diag;
  auto net = ReadMaterial(*stage_, "/Demo/Creature/Looks/Skin", 1.0, diag);
  ASSERT_TRUE(net.has_value()) << Describe(diag);
  const ShaderNode* toon = net->Surface();
  ASSERT_NE(toon, nullptr);
  EXPECT_EQ(toon->id, "StylizedToon");
  auto positions = toon->inputs.at("diffuseRamp:positions").AsFloatArray();
  EXPECT_EQ(positions.size(), 3u);
  EXPECT_TRUE(std::is_sorted(positions.begin(), positions.end()));
  EXPECT_EQ(toon->inputs.at("diffuseRamp:colors").Count(), 3u);
  EXPECT_EQ(toon->inputs.at("specularModel").AsString(), "blinn");
  EXPECT_EQ(toon->inputs.at("specularRamp:colors").Count(),
            toon->inputs.at("specularRamp:positions").Count());
}

// ---------------------------------------------------------------------------------------------
// sphere_terminator.usda: theta(frame) = 90 - 10 (frame - 1) degrees about Y; the light
// travels along (-sin theta, 0, -cos theta).

TEST(SphereTerminator, LightTurnsTenDegreesPerFrame) {
  auto stage = OpenStage("sphere_terminator.usda");
  ASSERT_NE(stage, nullptr);
  const Prim& sun = GetPrim(*stage, "/World/Sun");
  EXPECT_EQ(sun.typeName(), "DistantLight");
  for (double frame : {1.0, 2.0, 4.0, 5.5, 7.0, 10.0}) {
    double theta = glm::radians(90.0 - 10.0 * (frame - 1.0));
    glm::dvec3 d = ReadLight(sun, frame).Direction();
    EXPECT_NEAR(d.x, -std::sin(theta), 1e-6) << frame;
    EXPECT_NEAR(d.y, 0.0, 1e-6) << frame;
    EXPECT_NEAR(d.z, -std::cos(theta), 1e-6) << frame;
  }
  // Frame 1: toward -X (the +X half is lit); frame 10: from the camera.
  EXPECT_NEAR(ReadLight(sun, 1.0).Direction().x, -1.0, 1e-9);
  EXPECT_NEAR(ReadLight(sun, 10.0).Direction().z, -1.0, 1e-9);
  EXPECT_NEAR(glm::length(ReadLight(sun, 3.0).Radiance() - glm::vec3(1.0f)), 0.0, 1e-6);
}

TEST(SphereTerminator, UnitSphereTwoToneRampAndOrthographicCamera) {
  auto stage = OpenStage("sphere_terminator.usda");
  ASSERT_NE(stage, nullptr);
  const Prim& sphere = GetPrim(*stage, "/World/Sphere");
  EXPECT_EQ(sphere.typeName(), "Sphere");
  EXPECT_DOUBLE_EQ(sphere.Get("radius", 1.0).AsDouble(), 1.0);
  EXPECT_EQ(glm::dvec3(ComputeWorldTransform(sphere, 1.0)[3]), glm::dvec3(0.0));

  std::string bound = ComputeBoundMaterial(*stage, sphere);
  Diagnostics diag;
  auto net = ReadMaterial(*stage, bound, 1.0, diag);
  ASSERT_TRUE(net.has_value());
  const ShaderNode* toon = net->Surface();
  ASSERT_NE(toon, nullptr);
  EXPECT_EQ(toon->inputs.at("diffuseRamp:positions").AsFloatArray(),
            (std::vector<float>{-1.0f, 0.0f}));
  EXPECT_EQ(toon->inputs.at("diffuseRamp:interpolation").AsString(), "constant");
  auto colors = toon->inputs.at("diffuseRamp:colors").AsVec3Array();
  ASSERT_EQ(colors.size(), 2u);
  EXPECT_LT(colors[0].x, colors[1].x);  // dark, then light

  CameraData cam = ReadCamera(GetPrim(*stage, "/World/Camera"), 1.0);
  EXPECT_TRUE(cam.orthographic);
  glm::dvec3 eye = glm::dvec3(cam.worldTransform[3]);
  glm::dvec3 forward = glm::dvec3(cam.worldTransform * glm::dvec4(0, 0, -1, 0));
  EXPECT_GT(eye.z, 1.0);
  EXPECT_NEAR(forward.z, -1.0, 1e-9);
  // The unit sphere fits the frame: its rim at x = +-1 stays inside NDC.
  auto rs = ReadRenderSettings(*stage, 1.0);
  ASSERT_TRUE(rs.has_value());
  double aspect = double(rs->resolution.x) / rs->resolution.y;
  glm::dvec3 rim = ProjectToNdc(*stage, "/World/Camera", glm::dvec3(1, 0, 0), aspect, 1.0);
  EXPECT_GT(rim.x, 0.3);
  EXPECT_LT(rim.x, 1.0);
}

// ---------------------------------------------------------------------------------------------
// edge_cube.usda, straight_panel.usda, detail_band.usda

TEST(EdgeCube, EveryCubeEdgeIsSharpAndEdgeParametersAlignWithTones) {
  auto stage = OpenStage("edge_cube.usda");
  ASSERT_NE(stage, nullptr);
  const Prim& cube = GetPrim(*stage, "/World/Cube");
  MeshTopology topo;
  Diagnostics diag;
  ASSERT_TRUE(ReadMeshTopology(cube, 1.0, &topo, diag));
  std::set<std::pair<int, int>> creased;
  size_t at = 0;
  for (size_t c = 0; c < topo.creaseLengths.size(); ++c) {
    EXPECT_GE(topo.creaseSharpnesses[c], 10.0f);
    for (int k = 0; k + 1 < topo.creaseLengths[c]; ++k) {
      int a = topo.creaseIndices[at + k], b = topo.creaseIndices[at + k + 1];
      creased.insert({std::min(a, b), std::max(a, b)});
    }
    at += topo.creaseLengths[c];
  }
  EXPECT_EQ(creased.size(), 12u);

  auto net = ReadMaterial(*stage, ComputeBoundMaterial(*stage, cube), 1.0, diag);
  ASSERT_TRUE(net.has_value());
  const ShaderNode* toon = net->Surface();
  ASSERT_NE(toon, nullptr);
  size_t tones = toon->inputs.at("diffuseRamp:positions").Count();
  EXPECT_EQ(toon->inputs.at("edge:width").Count(), tones);
  EXPECT_EQ(toon->inputs.at("edge:height").Count(), tones);
  EXPECT_GT(toon->inputs.at("edge:thickness").AsDouble(), 0.0);
  EXPECT_GT(toon->inputs.at("edge:width").AsFloatArray().back(), 0.0f);

  auto rs = ReadRenderSettings(*stage, 1.0);
  ASSERT_TRUE(rs.has_value());
  EXPECT_EQ(rs->edge.samples, 24);
  EXPECT_FLOAT_EQ(rs->edge.normalThreshold, 30.0f);
  EXPECT_TRUE(rs->edge.materialId);
  // The cube and the ball carry different materials, so the material-id edge shows.
  EXPECT_NE(ComputeBoundMaterial(*stage, GetPrim(*stage, "/World/Ball")),
            ComputeBoundMaterial(*stage, cube));
}

TEST(StraightPanel, StraightAmountRampsFromZeroToOne) {
  auto stage = OpenStage("straight_panel.usda");
  ASSERT_NE(stage, nullptr);
  const Prim& light = GetPrim(*stage, "/World/Key");
  EXPECT_EQ(light.typeName(), "SphereLight");
  EXPECT_TRUE(light.HasAPI("StylizedStraightLightAPI"));
  auto at = [&](double t) {
    LightData d = ReadLight(light, t);
    EXPECT_TRUE(d.straight.has_value());
    return d.straight.value_or(StraightLightParams{});
  };
  EXPECT_FLOAT_EQ(at(1.0).amount, 0.0f);
  EXPECT_NEAR(at(12.5).amount, 0.5f, 1e-6);
  EXPECT_FLOAT_EQ(at(24.0).amount, 1.0f);
  StraightLightParams p = at(1.0);
  EXPECT_GT(p.r1, 0.0f);
  EXPECT_LT(p.r1, p.r2);
  EXPECT_LT(p.r2, 1.0f);
  EXPECT_TRUE(p.autoOrient);
  // The light sits in front of the flat panel (which faces +Z), close to it.
  const Prim& panel = GetPrim(*stage, "/World/Panel");
  for (const glm::vec3& q : ReadPoints(panel, 1.0)) ASSERT_FLOAT_EQ(q.z, 0.0f);
  glm::dvec3 pos = ReadLight(light, 1.0).Position();
  EXPECT_GT(pos.z, 0.2);
  EXPECT_LT(pos.z, 2.0);
}

TEST(DetailBand, DetailParametersAlignWithTonesAndStIsAuthored) {
  auto stage = OpenStage("detail_band.usda");
  ASSERT_NE(stage, nullptr);
  const Prim& sphere = GetPrim(*stage, "/World/Sphere");
  auto st = ReadPrimvar(sphere, "st", 1.0);
  ASSERT_TRUE(st.has_value());
  auto values = st->FlattenedFloats();
  float vmin = 1e9f, vmax = -1e9f;
  for (size_t i = 1; i < values.size(); i += 2) {
    vmin = std::min(vmin, values[i]);
    vmax = std::max(vmax, values[i]);
  }
  EXPECT_FLOAT_EQ(vmin, 0.0f);
  EXPECT_FLOAT_EQ(vmax, 1.0f);

  Diagnostics diag;
  auto net = ReadMaterial(*stage, ComputeBoundMaterial(*stage, sphere), 1.0, diag);
  ASSERT_TRUE(net.has_value());
  const ShaderNode* toon = net->Surface();
  ASSERT_NE(toon, nullptr);
  size_t tones = toon->inputs.at("diffuseRamp:positions").Count();
  EXPECT_EQ(toon->inputs.at("detail:strength").Count(), tones);
  EXPECT_EQ(toon->inputs.at("detail:frequency").Count(), tones);
  EXPECT_EQ(toon->inputs.at("detail:primvar").AsString(), "st");
  auto reference = ReadMaterial(
      *stage, ComputeBoundMaterial(*stage, GetPrim(*stage, "/World/Cylinder")), 1.0, diag);
  ASSERT_TRUE(reference.has_value());
  ASSERT_NE(reference->Surface(), nullptr);
  auto it = reference->Surface()->inputs.find("detail:strength");
  if (it != reference->Surface()->inputs.end()) {
    for (float s : it->second.AsFloatArray()) EXPECT_EQ(s, 0.0f);
  }
}

// ---------------------------------------------------------------------------------------------
// offsets_demo.usda

TEST(OffsetsDemo, KeyedOffsetsPaintALightPatchOnTheDarkSide) {
  auto stage = OpenStage("offsets_demo.usda");
  ASSERT_NE(stage, nullptr);
  const Prim& mesh = GetPrim(*stage, "/World/Keyed");
  auto at = [&](double t) {
    auto pv = ReadPrimvar(mesh, "stylized:diffuseOffset", t);
    EXPECT_TRUE(pv.has_value());
    return pv ? pv->FlattenedFloats() : std::vector<float>{};
  };
  auto o1 = at(1.0), o6 = at(6.0), o11 = at(11.0), o21 = at(21.0);
  auto points = ReadPoints(mesh, 11.0);
  ASSERT_EQ(o1.size(), points.size());
  for (float o : o1) EXPECT_EQ(o, 0.0f);
  size_t peak = std::max_element(o11.begin(), o11.end()) - o11.begin();
  EXPECT_NEAR(o11[peak], 0.8f, 0.05f);
  EXPECT_NEAR(o6[peak], 0.5f * o11[peak], 1e-4);  // linear blend between the keys
  EXPECT_EQ(o21, o11);                            // held after the last key
  auto pv = ReadPrimvar(mesh, "stylized:diffuseOffset", 1.0);
  EXPECT_EQ(pv->interpolation, Interpolation::Vertex);
  EXPECT_TRUE(pv->timeVarying);

  // The patch sits in the shadow at frame 11 and lifts it above the L.N = 0 threshold.
  glm::dvec3 toLight = -ReadLight(GetPrim(*stage, "/World/Key"), 11.0).Direction();
  glm::dvec3 normal = glm::normalize(glm::dvec3(points[peak]));  // a sphere around its center
  double ln = glm::dot(normal, toLight);
  EXPECT_LT(ln, 0.0);
  EXPECT_GT(ln + o11[peak], 0.0);
  EXPECT_GT(normal.z, 0.0);  // facing the camera
}

TEST(OffsetsDemo, PosesNameTheLightDirectionsTheLightPassesThrough) {
  auto stage = OpenStage("offsets_demo.usda");
  ASSERT_NE(stage, nullptr);
  const Prim& mesh = GetPrim(*stage, "/World/Posed");
  const Relationship* rel = mesh.GetRelationship("stylized:poseLight");
  ASSERT_NE(rel, nullptr);
  ASSERT_EQ(rel->targets.size(), 1u);
  const Prim& light = GetPrim(*stage, rel->targets[0]);
  EXPECT_TRUE(IsLight(light));
  size_t count = ReadPoints(mesh, 1.0).size();
  struct Pose {
    const char* name;
    double frame;
  };
  for (Pose pose : {Pose{"Grazing", 1.0}, Pose{"Frontal", 21.0}}) {
    SCOPED_TRACE(pose.name);
    auto offsets = ReadPrimvar(mesh, std::string("stylized:diffuseOffset:pose:") + pose.name, 1.0);
    ASSERT_TRUE(offsets.has_value());
    EXPECT_EQ(offsets->FlattenedFloats().size(), count);
    Value dir = mesh.Get(std::string("stylized:pose:") + pose.name + ":lightDirection", 1.0);
    ASSERT_TRUE(dir.HasValue());
    // Toward the light (L of L.N), as the delegate compares them; the mesh is only
    // translated, so object space directions equal world ones.
    glm::dvec3 expected = -ReadLight(light, pose.frame).Direction();
    EXPECT_NEAR(glm::length(dir.AsVec3() - expected), 0.0, 1e-5);
  }
}

// ---------------------------------------------------------------------------------------------
// litsphere_lookdev.usda

TEST(LitSphereLookdev, ThreeReferencedCreaturesWithTheirOwnStyles) {
  auto stage = OpenStage("litsphere_lookdev.usda");
  ASSERT_NE(stage, nullptr);
  for (const char* style : {"Minimal", "Illustrative", "Metallic"}) {
    SCOPED_TRACE(style);
    std::string root = std::string("/Lookdev/") + style;
    const Prim& head = GetPrim(*stage, root + "/Geom/Head");
    EXPECT_EQ(head.typeName(), "Mesh");
    EXPECT_TRUE(ArePointsTimeVarying(head));  // the reference brings the animation along
    std::string material = "/Lookdev/Looks/" + std::string(style);
    EXPECT_EQ(ComputeBoundMaterial(*stage, head), material);
    Diagnostics diag;
    auto net = ReadMaterial(*stage, material, 1.0, diag);
    ASSERT_TRUE(net.has_value()) << Describe(diag);
    ASSERT_NE(net->Surface(), nullptr);
    EXPECT_EQ(net->Surface()->id, "StylizedLitSphere");
    EXPECT_EQ(net->Surface()->inputs.at("orientation").AsString(), "light");
    // Every painted map the style names is there, next to the stage.
    for (const auto& [input, file] : net->Surface()->resolvedAssets)
      EXPECT_TRUE(fs::exists(file)) << input << " -> " << file;
    EXPECT_TRUE(net->Surface()->resolvedAssets.count("diffuseMap"));
  }
  // Side by side, not on top of each other.
  double xMinimal = ComputeWorldTransform(GetPrim(*stage, "/Lookdev/Minimal/Geom/Head"), 1)[3].x;
  double xMetallic = ComputeWorldTransform(GetPrim(*stage, "/Lookdev/Metallic/Geom/Head"), 1)[3].x;
  EXPECT_GT(xMetallic - xMinimal, 5.0);
}

TEST(LitSphereLookdev, MinimalWinsOverTheAssetsBindingsOthersKeepHornsAndEyes) {
  auto stage = OpenStage("litsphere_lookdev.usda");
  ASSERT_NE(stage, nullptr);
  EXPECT_EQ(ComputeBoundMaterial(*stage, GetPrim(*stage, "/Lookdev/Minimal/Geom/HornL")),
            "/Lookdev/Looks/Minimal");
  EXPECT_EQ(ComputeBoundMaterial(*stage, GetPrim(*stage, "/Lookdev/Minimal/Geom/EyeL/Pupil")),
            "/Lookdev/Looks/Minimal");
  // Relationship targets inside the referenced asset are mapped to where it now lives.
  EXPECT_EQ(ComputeBoundMaterial(*stage, GetPrim(*stage, "/Lookdev/Illustrative/Geom/HornL")),
            "/Lookdev/Illustrative/Looks/Horn");
  EXPECT_EQ(ComputeBoundMaterial(*stage, GetPrim(*stage, "/Lookdev/Metallic/Geom/EyeR/Pupil")),
            "/Lookdev/Metallic/Looks/Pupil");
  const Prim& key = GetPrim(*stage, "/Lookdev/Key");
  EXPECT_TRUE(IsLightTimeVarying(key));
  glm::dvec3 d1 = ReadLight(key, 1.0).Direction(), d48 = ReadLight(key, 48.0).Direction();
  EXPECT_GT(d1.x, 0.3);  // from the upper left, travelling right
  EXPECT_LT(d48.x, -0.3);
}

}  // namespace
}  // namespace hds
