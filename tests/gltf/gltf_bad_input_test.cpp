// Malformed glTF files give one clear error naming the file and the glTF object, and never
// crash; recoverable problems (missing texture, lines) are warnings and the layer loads.

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "tests/gltf/gltf_test_util.h"

namespace hds::test {
namespace {

// A scratch folder holding one triangle's buffer (tri.bin: 3 float3 positions, then three
// uint16 indices) and whatever glTF JSON a test writes beside it.
class GltfBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("hds-gltf-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "-" +
            std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint16_t indices[4] = {0, 1, 7, 0};  // 7 is out of range, used by one test
    std::ofstream bin(dir_ / "tri.bin", std::ios::binary);
    bin.write(reinterpret_cast<const char*>(positions), sizeof positions);
    bin.write(reinterpret_cast<const char*>(indices), sizeof indices);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  // A one-triangle file; `accessors`, `views`, `primitive` and `extra` replace the defaults.
  std::string Triangle(const std::string& accessors, const std::string& views = "",
                       const std::string& primitive = R"({"attributes": {"POSITION": 0}})",
                       const std::string& extra = "") {
    return Write(
        "bad.gltf", std::string(R"({"asset": {"version": "2.0"},
      "buffers": [{"uri": "tri.bin", "byteLength": 44}],
      "bufferViews": )") +
                        (views.empty() ? R"([{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                      {"buffer": 0, "byteOffset": 36, "byteLength": 8}])"
                                       : views) +
                        R"(,
      "accessors": )" + accessors +
                        R"(,
      "meshes": [{"primitives": [)" +
                        primitive + R"(]}],
      "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}])" +
                        extra + "}");
  }
  // Reads `path`, expects failure and returns the single error.
  Diagnostic ExpectOneError(const std::string& path) {
    Diagnostics diag;
    EXPECT_EQ(ReadGltfLayer(path, diag), nullptr);
    EXPECT_EQ(diag.Errors().size(), 1u) << DiagText(diag);
    if (diag.Errors().empty()) return {};
    EXPECT_EQ(diag.Errors()[0].where.file, path);
    return diag.Errors()[0];
  }

  std::filesystem::path dir_;
};

const char* kPositions =
    R"([{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"}])";

// Found by fuzz_gltf: a key time of 1e22 s overflowed the sampled frame count (UB) and would
// have allocated ~1e23 frames. Clips longer than 24 h are refused with an error.
TEST_F(GltfBadInput, AnAnimationEndingAbsurdlyLateIsAnError) {
  const std::string path = Write("late.gltf", R"({"asset": {"version": "2.0"},
    "buffers": [{"uri": "data:application/octet-stream;base64,AAAAAHiGB2QAAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAA=",
                 "byteLength": 32}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 8},
                    {"buffer": 0, "byteOffset": 8, "byteLength": 24}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "SCALAR",
                   "min": [0], "max": [1e22]},
                  {"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC3"}],
    "nodes": [{"name": "Mover"}], "scenes": [{"nodes": [0]}],
    "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
                    "samplers": [{"input": 0, "output": 1}]}]})");
  const Diagnostic error = ExpectOneError(path);
  EXPECT_NE(error.message.find("animations[0]"), std::string::npos) << error.message;
  EXPECT_NE(error.message.find("longer than"), std::string::npos) << error.message;
}

TEST_F(GltfBadInput, TheValidTriangleLoads) {
  Diagnostics diag;
  std::shared_ptr<Layer> layer = ReadGltfLayer(Triangle(kPositions), diag);
  ASSERT_TRUE(layer) << DiagText(diag);
  EXPECT_TRUE(diag.All().empty()) << DiagText(diag);
  EXPECT_EQ(PrimsOfType(*layer, "Mesh").size(), 1u);
}

TEST_F(GltfBadInput, SparseAccessorsSubstituteValues) {
  // Sparse index 0 (the first uint16 of view 1) takes the value at byte 24 of view 0, (0, 1, 0);
  // without a bufferView the base is zeros.
  for (const char* base : {R"("bufferView": 0, )", ""}) {
    SCOPED_TRACE(base);
    Diagnostics diag;
    std::shared_ptr<Layer> layer = ReadGltfLayer(
        Triangle(std::string(R"([{)") + base + R"("componentType": 5126, "count": 3, "type": "VEC3",
                  "sparse": {"count": 1, "indices": {"bufferView": 1, "componentType": 5123},
                             "values": {"bufferView": 0, "byteOffset": 24}}}])"),
        diag);
    ASSERT_TRUE(layer) << DiagText(diag);
    const std::vector<double> points =
        Prop(PrimsOfType(*layer, "Mesh").at(0).second, "points")->defaultValue->numbers();
    const std::vector<double> expected = *base ? std::vector<double>{0, 1, 0, 1, 0, 0, 0, 1, 0}
                                               : std::vector<double>{0, 1, 0, 0, 0, 0, 0, 0, 0};
    EXPECT_EQ(points, expected);
  }
}

TEST_F(GltfBadInput, SparseIndexOutOfRange) {
  // The sparse indices view holds 0, 1, 7: index 7 of a 3-element accessor.
  const Diagnostic e = ExpectOneError(
      Triangle(R"([{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
      "sparse": {"count": 3, "indices": {"bufferView": 1, "componentType": 5123},
                 "values": {"bufferView": 0}}}])"));
  EXPECT_EQ(
      e.message,
      "meshes[0].primitives[0].POSITION: accessor 0: sparse index 7 is out of range (count 3)");
}

TEST_F(GltfBadInput, MissingFile) {
  EXPECT_EQ(ExpectOneError((dir_ / "nothing.glb").string()).message,
            "cannot open glTF file: no such file");
}

TEST_F(GltfBadInput, NotJson) {
  const Diagnostic e = ExpectOneError(Write("bad.gltf", "{ this is not json"));
  EXPECT_EQ(e.message.rfind("not a readable glTF file: ", 0), 0u) << e.message;
}

TEST_F(GltfBadInput, MissingBuffer) {
  std::filesystem::remove(dir_ / "tri.bin");
  const Diagnostic e = ExpectOneError(Triangle(kPositions));
  EXPECT_EQ(e.message.rfind("not a readable glTF file: ", 0), 0u) << e.message;
  EXPECT_NE(e.message.find("tri.bin"), std::string::npos) << e.message;
}

TEST_F(GltfBadInput, AccessorReadsBeyondItsBufferView) {
  const Diagnostic e = ExpectOneError(
      Triangle(R"([{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"}])"));
  EXPECT_EQ(e.message,
            "meshes[0].primitives[0].POSITION: accessor 0 reads beyond buffer 0 (4 elements of 12 "
            "bytes, stride 12, from offset 0 need 48 bytes; bufferView 0 has 36)");
  EXPECT_EQ(e.Format().rfind(dir_.string() + "/bad.gltf: error: meshes[0]", 0), 0u) << e.Format();
}

TEST_F(GltfBadInput, BufferViewBeyondItsBuffer) {
  const Diagnostic e =
      ExpectOneError(Triangle(kPositions, R"([{"buffer": 0, "byteOffset": 8, "byteLength": 40}])"));
  EXPECT_EQ(
      e.message,
      "meshes[0].primitives[0].POSITION: accessor 0 reads beyond buffer 0 (bufferView 0 spans "
      "bytes 8+40 of a 44-byte buffer)");
}

TEST_F(GltfBadInput, CountTimesStrideOverflows) {
  const Diagnostic e = ExpectOneError(Triangle(
      R"([{"bufferView": 0, "componentType": 5126, "count": 4611686018427387904, "type": "VEC3"}])"));
  EXPECT_EQ(e.message,
            "meshes[0].primitives[0].POSITION: accessor 0 reads beyond buffer 0 (count "
            "4611686018427387904 x stride 12 overflows)");
}

TEST_F(GltfBadInput, AccessorThatDoesNotExist) {
  const Diagnostic e =
      ExpectOneError(Triangle(kPositions, "", R"({"attributes": {"POSITION": 5}})"));
  EXPECT_EQ(e.message,
            "meshes[0].primitives[0].POSITION: accessor 5 does not exist (the file has 1)");
}

TEST_F(GltfBadInput, IndexOutOfRange) {
  const Diagnostic e = ExpectOneError(Triangle(
      R"([{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
          {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}])",
      "", R"({"attributes": {"POSITION": 0}, "indices": 1})"));
  EXPECT_EQ(
      e.message,
      "meshes[0].primitives[0]: index 7 at position 2 is out of range (POSITION has 3 vertices)");
}

TEST_F(GltfBadInput, NodeCycle) {
  const Diagnostic e = ExpectOneError(Write("bad.gltf", R"({"asset": {"version": "2.0"},
      "nodes": [{"children": [1]}, {"children": [0]}]})"));
  EXPECT_EQ(e.message, "nodes[0] is part of a cycle");
}

TEST_F(GltfBadInput, NodeWithTwoParents) {
  const Diagnostic e = ExpectOneError(Write("bad.gltf", R"({"asset": {"version": "2.0"},
      "nodes": [{"children": [2]}, {"children": [2]}, {}]})"));
  EXPECT_EQ(e.message,
            "nodes[2] has more than one parent (nodes[0] and nodes[1]); the node hierarchy must be "
            "a tree");
}

TEST_F(GltfBadInput, UnsupportedRequiredExtension) {
  const Diagnostic e =
      ExpectOneError(Triangle(kPositions, "", R"({"attributes": {"POSITION": 0}})",
                              R"(, "extensionsUsed": ["KHR_draco_mesh_compression"],
                                                 "extensionsRequired": ["KHR_draco_mesh_compression"])"));
  EXPECT_EQ(e.message, "extensionsRequired: KHR_draco_mesh_compression is not supported");
}

TEST_F(GltfBadInput, MissingTextureIsAWarningAndTheMaterialStays) {
  Diagnostics diag;
  std::shared_ptr<Layer> layer = ReadGltfLayer(
      Triangle(
          kPositions, "", R"({"attributes": {"POSITION": 0}, "material": 0})",
          R"(, "materials": [{"name": "Painted", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
                 "textures": [{"source": 0}], "images": [{"uri": "no%20such.png"}])"),
      diag);
  ASSERT_TRUE(layer) << DiagText(diag);
  EXPECT_FALSE(diag.HasErrors()) << DiagText(diag);
  bool named = false;
  for (const Diagnostic& w : diag.Warnings())
    named = named ||
            w.message ==
                "images[0]: texture file 'no such.png' not found; the material renders without it";
  EXPECT_TRUE(named) << DiagText(diag);
  EXPECT_TRUE(PrimAt(*layer, "/Node_0/Materials/Painted/PreviewSurface"));
  EXPECT_FALSE(PrimAt(*layer, "/Node_0/Materials/Painted/BaseColorTexture"));
}

TEST_F(GltfBadInput, LinesAreSkippedWithAWarning) {
  Diagnostics diag;
  std::shared_ptr<Layer> layer = ReadGltfLayer(
      Triangle(kPositions, "", R"({"attributes": {"POSITION": 0}, "mode": 1})"), diag);
  ASSERT_TRUE(layer) << DiagText(diag);
  ASSERT_EQ(diag.Warnings().size(), 1u) << DiagText(diag);
  EXPECT_EQ(diag.Warnings()[0].message,
            "meshes[0].primitives[0]: mode 1 (points or lines) is not drawn; primitive skipped");
  EXPECT_TRUE(PrimsOfType(*layer, "Mesh").empty());
}

TEST_F(GltfBadInput, StripsAndFansBecomeTriangles) {
  // 4 vertices (reusing the 36-byte view twice is not possible, so a 48-byte buffer).
  const float quad[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  std::ofstream(dir_ / "quad.bin", std::ios::binary)
      .write(reinterpret_cast<const char*>(quad), sizeof quad);
  for (int mode : {5, 6}) {
    SCOPED_TRACE(mode);
    Diagnostics diag;
    std::shared_ptr<Layer> layer =
        ReadGltfLayer(Write("strip.gltf", R"({"asset": {"version": "2.0"},
          "buffers": [{"uri": "quad.bin", "byteLength": 48}],
          "bufferViews": [{"buffer": 0, "byteLength": 48}],
          "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3"}],
          "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": )" +
                                              std::to_string(mode) + R"(}]}],
          "nodes": [{"mesh": 0}]})"),
                      diag);
    ASSERT_TRUE(layer) << DiagText(diag);
    const PrimSpec* mesh = PrimsOfType(*layer, "Mesh").at(0).second;
    const std::vector<int> expected = mode == 5 ? std::vector<int>{0, 1, 2, 1, 3, 2}
                                                // strip (glTF §3.7.2.1)
                                                : std::vector<int>{1, 2, 0, 2, 3, 0};  // fan
    EXPECT_EQ(Prop(mesh, "faceVertexIndices")->defaultValue->AsIntArray(), expected);
    EXPECT_EQ(Prop(mesh, "faceVertexCounts")->defaultValue->AsIntArray(), (std::vector<int>{3, 3}));
  }
}

TEST_F(GltfBadInput, MutatedNumbersNeverCrash) {
  // Cubes.glb with digits of its JSON chunk replaced: the JSON stays valid but indices, counts,
  // offsets and strides point anywhere. Every variant either loads or gives errors.
  std::ifstream in(SamplePath("Cubes_KHR_lights_punctual/Cubes.glb"), std::ios::binary);
  const std::string original((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
  uint32_t jsonLength = 0;
  std::memcpy(&jsonLength, original.data() + 12, 4);
  std::vector<size_t> digits;
  for (size_t i = 20; i < 20 + jsonLength && i < original.size(); ++i)
    if (original[i] >= '0' && original[i] <= '9') digits.push_back(i);
  ASSERT_GT(digits.size(), 100u);
  std::mt19937 random(7);
  int loaded = 0, refused = 0;
  for (int variant = 0; variant < 150; ++variant) {
    std::string bytes = original;
    for (int k = 0; k < 3; ++k) bytes[digits[random() % digits.size()]] = char('0' + random() % 10);
    const std::string path = (dir_ / "mutated.glb").string();
    std::ofstream(path, std::ios::binary) << bytes;
    Diagnostics diag;
    std::shared_ptr<Layer> layer = ReadGltfLayer(path, diag);
    if (layer) {
      ++loaded;
    } else {
      ++refused;
      EXPECT_TRUE(diag.HasErrors()) << "variant " << variant;
    }
  }
  EXPECT_GT(loaded, 0);
  EXPECT_GT(refused, 0);
}

}  // namespace
}  // namespace hds::test
