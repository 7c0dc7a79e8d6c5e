// glTF assets through the real delegate, as `hdstylized render` draws them: every external
// sample renders, node/morph/skin animation moves what is drawn, both camera types work,
// textures, punctual lights and custom attributes reach the image, and USD stages layered
// over a glTF (blocked offsets, a subdivision scheme) change the render as authored.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "tests/delegate/render_fixture.h"
#include "tests/gltf/gltf_sample_files.h"
#include "tools/image_writer.h"

namespace hds::test {
namespace {

namespace fs = std::filesystem;

std::string Sample(const std::string& relative) {
  return std::string(HDS_EXTERNAL_DIR) + "/gltf/" + relative;
}

std::string Text(const Diagnostics& diag) {
  std::string s;
  for (const Diagnostic& d : diag.All()) s += d.Format() + "\n";
  return s;
}

RenderRequest Request(int w = 96, int h = 96) {
  RenderRequest r;
  r.resolution = glm::ivec2(w, h);
  r.supersample = 1;
  r.SetAov("id");
  r.SetAov("normal");
  return r;
}

// Pixels whose color differs by more than a 8-bit step in any channel.
size_t Differing(const RenderResult& a, const RenderResult& b) {
  if (a.color.size() != b.color.size()) return a.color.size() / 4;
  size_t n = 0;
  for (size_t p = 0; p < a.color.size(); p += 4) {
    bool diff = false;
    for (int c = 0; c < 4; ++c) diff |= std::abs(a.color[p + c] - b.color[p + c]) > 1.0f / 255.0f;
    n += diff;
  }
  return n;
}

// Centroid of the pixels drawing prim `path` (id AOV); (-1,-1) when it is not visible.
glm::dvec2 Centroid(const RenderResult& r, const std::string& path, size_t* count = nullptr) {
  uint32_t id = 0;
  for (size_t i = 0; i < r.primPaths.size(); ++i)
    if (r.primPaths[i] == path) id = uint32_t(i + 1);
  glm::dvec2 sum(0.0);
  size_t n = 0;
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x)
      if (id && uint32_t(r.id[size_t(y) * r.width + x] + 0.5f) == id) {
        sum += glm::dvec2(x, y);
        ++n;
      }
  if (count) *count = n;
  return n ? sum / double(n) : glm::dvec2(-1.0);
}

double MeanLuminance(const RenderResult& r) {
  double sum = 0.0;
  size_t n = 0;
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      glm::vec4 p = Pixel(r, x, y);
      if (p.a <= 0.5f) continue;
      sum += 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
      ++n;
    }
  return n ? sum / n : 0.0;
}

struct Loaded {
  std::unique_ptr<StageRender> stage;
  Diagnostics diag;
};

std::unique_ptr<StageRender> Open(const std::string& path, Diagnostics& diag) {
  auto s = StageRender::FromFile(path, diag);
  EXPECT_TRUE(s) << Text(diag);
  return s;
}

// Renders `frame`, failing the test on any error. HDS_TEST_DUMP=dir writes each image there.
RenderedFrame RenderAt(StageRender& s, double frame, const RenderRequest& request = Request()) {
  RenderedFrame f;
  EXPECT_TRUE(s.Render(frame, request, &f)) << Text(s.diagnostics());
  if (const char* dump = std::getenv("HDS_TEST_DUMP")) {
    static int n = 0;
    ImageLayers layers;
    layers.width = f.result.width;
    layers.height = f.result.height;
    layers.layers.push_back(
        {"color", {"R", "G", "B", "A"}, ChannelStorage::Float, f.result.color, {}});
    std::string error;
    WriteImage(std::string(dump) + "/" + std::to_string(n++) + ".png", layers, &error);
  }
  EXPECT_FALSE(s.diagnostics().HasErrors()) << Text(s.diagnostics());
  return f;
}

// A USD layer in the test's temp folder (composition resolves references from the file).
std::string WriteStage(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("hds_gltf_render_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(GltfRender, EverySampleRendersWithoutError) {
  for (const char* sample : kGltfSamples) {
    SCOPED_TRACE(sample);
    Diagnostics diag;
    auto s = Open(Sample(sample), diag);
    ASSERT_TRUE(s);
    EXPECT_FALSE(diag.HasErrors()) << Text(diag);
    RenderedFrame f = RenderAt(*s, s->startTime(), Request(64, 64));
    EXPECT_EQ(f.result.width, 64);
    const size_t covered = Covered(f.result);
    if (s->index().meshes().empty()) {
      EXPECT_EQ(covered, 0u);  // the JSON-only light files: nothing to draw, still an image
    } else {
      // Framed by the stage bounds (or its camera): visible, but not the whole frame.
      EXPECT_GT(covered, 40u);
    }
  }
}

TEST(GltfRender, BoxAnimatedNodeAnimationMovesTheInnerBox) {
  Diagnostics diag;
  auto s = Open(Sample("BoxAnimated/BoxAnimated.gltf"), diag);
  ASSERT_TRUE(s);
  // Framing follows the stage bounds, which the animation changes: measure the moving inner
  // box against the static outer box (at frame 0 the inner box is inside the outer one).
  RenderedFrame a = RenderAt(*s, 12);
  RenderedFrame b = RenderAt(*s, 36);
  const std::string inner = "/BoxAnimated/Node_0/Node_1/Node_2/inner_box";
  const std::string outer = "/BoxAnimated/Node_3/outer_box";
  size_t na = 0, nb = 0;
  const glm::dvec2 ca = Centroid(a.result, inner, &na) - Centroid(a.result, outer);
  const glm::dvec2 cb = Centroid(b.result, inner, &nb) - Centroid(b.result, outer);
  EXPECT_GT(na, 20u);
  EXPECT_GT(nb, 20u);
  EXPECT_GT(glm::length(ca - cb), 2.0) << "inner box did not move relative to the outer box";
  EXPECT_GT(Differing(a.result, b.result), 50u);
}

// Frame `t1` differs from `t0` and the second sync re-evaluated the animated meshes.
void ExpectAnimated(const std::string& sample, double t0, double t1, size_t minDiff = 20) {
  SCOPED_TRACE(sample);
  Diagnostics diag;
  auto s = Open(Sample(sample), diag);
  ASSERT_TRUE(s);
  RenderedFrame a = RenderAt(*s, t0);
  RenderedFrame b = RenderAt(*s, t1);
  EXPECT_GT(Differing(a.result, b.result), minDiff);
  EXPECT_FALSE(b.stats.evaluatedMeshes.empty()) << "points did not change";
  EXPECT_TRUE(b.stats.refinedMeshes.empty()) << "topology is static";
}

TEST(GltfRender, MorphWeightsChangeThePoints) {
  ExpectAnimated("SimpleMorph/SimpleMorph.gltf", 0, 40);
  ExpectAnimated("AnimatedMorphCube/AnimatedMorphCube.gltf", 0, 30);
}

TEST(GltfRender, SkinnedPointsMove) {
  ExpectAnimated("SimpleSkin/SimpleSkin.gltf", 0, 20);  // frame 60 repeats frame 0's pose
  ExpectAnimated("BlenderIO_03_skinned_cylinder/03_skinned_cylinder.gltf", 0, 20);
}

TEST(GltfRender, BothCameraTypesRender) {
  Diagnostics diag;
  auto s = Open(Sample("Cameras/Cameras.gltf"), diag);
  ASSERT_TRUE(s);
  ASSERT_EQ(s->index().cameras().size(), 2u);
  std::vector<RenderResult> images;
  std::set<bool> kinds;
  for (const auto& [path, camera] : s->index().cameras()) {
    SCOPED_TRACE(path);
    kinds.insert(camera.data().orthographic);
    RenderRequest r = Request();
    r.cameraPath = path;
    RenderedFrame f = RenderAt(*s, 0, r);
    EXPECT_GT(Covered(f.result), 40u);
    images.push_back(f.result);
  }
  EXPECT_EQ(kinds.size(), 2u) << "one perspective and one orthographic camera";
  ASSERT_EQ(images.size(), 2u);
  EXPECT_GT(Differing(images[0], images[1]), 40u);  // two different views of the same plane
}

TEST(GltfRender, FoxIsSkinnedAndTextured) {
  Diagnostics diag;
  auto s = Open(Sample("Fox/Fox.glb"), diag);
  ASSERT_TRUE(s);
  RenderedFrame a = RenderAt(*s, 0, Request(128, 128));
  RenderedFrame b = RenderAt(*s, 40, Request(128, 128));
  EXPECT_GT(Differing(a.result, b.result), 30u);
  EXPECT_FALSE(b.stats.evaluatedMeshes.empty());
  // The fox's colors come from its texture: many distinct 8-bit colors, not a few toon tones.
  std::set<uint32_t> colors;
  for (int y = 0; y < a.result.height; ++y)
    for (int x = 0; x < a.result.width; ++x) {
      glm::vec4 p = Pixel(a.result, x, y);
      if (p.a < 0.99f) continue;
      auto q = [](float v) { return uint32_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 63)); };
      colors.insert(q(p.r) << 16 | q(p.g) << 8 | q(p.b));
    }
  EXPECT_GT(colors.size(), 12u);
}

TEST(GltfRender, CubesPointLightLightsTheScene) {
  const std::string cubes = Sample("Cubes_KHR_lights_punctual/Cubes.glb");
  auto stageText = [&](const std::string& lightOpinion) {
    return "#usda 1.0\n(\n  defaultPrim = \"Scene\"\n)\n\ndef Xform \"Scene\" (\n  references = @" +
           cubes + "@\n)\n{\n  over \"Point\"\n  {\n    over \"Point\"\n    {\n" + lightOpinion +
           "    }\n  }\n}\n";
  };
  // Same file, same framing; only the light's intensity differs (0 = the light removed). The
  // file's 79.6 cd (Blender's non-physical export of 1000 W) converts to a dim 0.004, so the lit
  // stage sets 1: what is tested is that the light where the file puts it lights the cubes.
  const std::string lit =
      WriteStage("cubes_lit.usda", stageText("      float inputs:intensity = 1\n"));
  const std::string dark =
      WriteStage("cubes_dark.usda", stageText("      float inputs:intensity = 0\n"));
  Diagnostics d1, d2;
  auto sl = Open(lit, d1);
  auto sd = Open(dark, d2);
  ASSERT_TRUE(sl && sd);
  ASSERT_EQ(sl->index().lights().size(), 1u);
  RenderedFrame fl = RenderAt(*sl, 0);
  RenderedFrame fd = RenderAt(*sd, 0);
  EXPECT_GT(Covered(fl.result), 200u);
  EXPECT_EQ(Covered(fl.result), Covered(fd.result));
  EXPECT_GT(MeanLuminance(fl.result), MeanLuminance(fd.result) + 0.05);
  EXPECT_GT(Differing(fl.result, fd.result), Covered(fl.result) / 4);
}

TEST(GltfRender, CustomPressureAttributeArrivesAsAPrimvar) {
  Diagnostics diag;
  std::unique_ptr<Stage> stage = Stage::Open(
      Sample("BlenderIO_23_multi_prim_vertex_attribute/23_multi_prim_vertex_attribute.gltf"), diag);
  ASSERT_TRUE(stage) << Text(diag);
  SceneDelegate delegate(*stage, diag);
  RenderIndex index(delegate);
  index.Populate();
  ASSERT_EQ(index.meshes().size(), 2u);
  for (const auto& [path, mesh] : index.meshes()) {
    SCOPED_TRACE(path);
    std::optional<Primvar> pressure = delegate.GetPrimvar(path, "PRESSURE");
    ASSERT_TRUE(pressure);
    EXPECT_EQ(pressure->interpolation, Interpolation::Vertex);
    const std::vector<float> values = pressure->FlattenedFloats();
    EXPECT_EQ(values.size(), delegate.GetPoints(path).size());
    EXPECT_GT(*std::max_element(values.begin(), values.end()),
              *std::min_element(values.begin(), values.end()));  // real per-vertex data
  }
  EXPECT_FALSE(diag.HasErrors()) << Text(diag);
}

// The file's sun lights the quad at N.L = 0.71, far above the default ramp's threshold (0), so
// offsets of -0.5 .. 0.5 keep every pixel lit. The stage turns the sun to graze the quad
// (N.L = cos 80 deg = 0.17) and switches the spot off, so negative offsets cross into the dark
// tone.
const char* kGrazingSun =
    "  over \"Sun\"\n  {\n    quatf xformOp:orient = (0.766044, -0.642788, 0, 0)\n  }\n"
    "  over \"Spot\" (\n    active = false\n  )\n  {\n  }\n";

TEST(GltfRender, ShadeOffsetShowsInTheRender) {
  const std::string gltf = std::string(HDS_SOURCE_DIR) + "/stages/gltf/shade_offset.gltf";
  auto stageText = [&](const std::string& meshOpinion) {
    return "#usda 1.0\n(\n  defaultPrim = \"Scene\"\n)\n\ndef Xform \"Scene\" (\n  references = @" +
           gltf + "@\n)\n{\n  over \"Quad\"\n  {\n    over \"OffsetQuad\"\n    {\n" + meshOpinion +
           "    }\n  }\n" + kGrazingSun + "}\n";
  };
  const std::string with = WriteStage("offset_on.usda", stageText(""));
  const std::string without = WriteStage(
      "offset_off.usda", stageText("      float[] primvars:stylized:diffuseOffset = None\n"));
  Diagnostics d1, d2;
  auto son = Open(with, d1);
  auto soff = Open(without, d2);
  ASSERT_TRUE(son && soff);
  RenderedFrame on = RenderAt(*son, 0);
  RenderedFrame off = RenderAt(*soff, 0);
  const std::string quad = "/Scene/Quad/OffsetQuad";
  size_t nOn = 0, nOff = 0;
  Centroid(on.result, quad, &nOn);
  Centroid(off.result, quad, &nOff);
  ASSERT_GT(nOn, 100u);
  EXPECT_EQ(nOn, nOff);  // same geometry, only shading differs
  // The offsets (-0.5 .. 0.5 across the quad) move tone boundaries on the quad.
  uint32_t id = 0;
  for (size_t i = 0; i < on.result.primPaths.size(); ++i)
    if (on.result.primPaths[i] == quad) id = uint32_t(i + 1);
  size_t changedOnQuad = 0;
  for (size_t p = 0; p < on.result.id.size(); ++p) {
    if (uint32_t(on.result.id[p] + 0.5f) != id) continue;
    const float* a = &on.result.color[4 * p];
    const float* b = &off.result.color[4 * p];
    changedOnQuad += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 0.02f;
  }
  EXPECT_GT(changedOnQuad, nOn / 10) << "the diffuse offset did not change the quad's tones";
}

TEST(GltfRender, CatmullClarkOverAGltfMeshRendersSmooth) {
  const std::string gltf = Sample("BlenderIO_02_suzanne/02_suzanne.gltf");
  auto stageText = [&](const std::string& meshOpinion) {
    return "#usda 1.0\n(\n  defaultPrim = \"Scene\"\n)\n\ndef Xform \"Scene\" (\n  references = @" +
           gltf + "@\n)\n{\n  over \"Suzanne\"\n  {\n    over \"Suzanne\"\n    {\n" + meshOpinion +
           "    }\n  }\n}\n";
  };
  const std::string flat = WriteStage("suzanne_flat.usda", stageText(""));
  const std::string smooth =
      WriteStage("suzanne_smooth.usda",
                 stageText("      uniform token subdivisionScheme = \"catmullClark\"\n"));
  Diagnostics d1, d2;
  auto sf = Open(flat, d1);
  auto ss = Open(smooth, d2);
  ASSERT_TRUE(sf && ss);
  ASSERT_EQ(sf->index().meshes().size(), 1u);
  RenderedFrame ff = RenderAt(*sf, 0, Request(128, 128));
  RenderedFrame fs = RenderAt(*ss, 0, Request(128, 128));
  const MeshPrim& flatMesh = *sf->index().meshes().begin()->second;
  const MeshPrim& smoothMesh = *ss->index().meshes().begin()->second;
  EXPECT_GT(smoothMesh.drawData().drawVertexCount, 3 * flatMesh.drawData().drawVertexCount);
  // The silhouette: the cage's polygonal outline becomes the limit surface's (pixels that
  // change coverage); shading alone would not change them.
  size_t silhouetteChanges = 0;
  for (size_t p = 0; p < ff.result.id.size(); ++p)
    silhouetteChanges += (ff.result.id[p] > 0.5f) != (fs.result.id[p] > 0.5f);
  EXPECT_GT(silhouetteChanges, 5u);
  EXPECT_GT(Differing(ff.result, fs.result), 5u);
}

TEST(GltfRender, StaticFileDoesNoEvaluationOnTheSecondFrame) {
  Diagnostics diag;
  auto s = Open(Sample("Box/Box.gltf"), diag);
  ASSERT_TRUE(s);
  RenderedFrame a = RenderAt(*s, 0);
  RenderedFrame b = RenderAt(*s, 1);
  EXPECT_FALSE(a.stats.refinedMeshes.empty());
  EXPECT_TRUE(b.stats.evaluatedMeshes.empty());
  EXPECT_TRUE(b.stats.refinedMeshes.empty());
  EXPECT_EQ(b.stats.uploadedBytes, 0u);
  EXPECT_EQ(Differing(a.result, b.result), 0u);
}

}  // namespace
}  // namespace hds::test
