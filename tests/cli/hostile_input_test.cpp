// Hostile inputs from issue 25 that used to crash, hang, read past a buffer or render wrong
// pixels without a word: each is now one clear message and a deterministic result.

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "tests/cli/run_hds.h"
#include "tools/image_writer.h"

namespace fs = std::filesystem;
using hds::test::RunHds;
using hds::test::RunOptions;
using hds::test::RunResult;
using hds::test::TimeLimit;

namespace {

const std::string kHostile = "tests/cli/hostile/";

class HostileInput : public hds::test::ScratchTest {};

hds::LoadedImage ReadOrFail(const std::string& path) {
  hds::LoadedImage img;
  std::string error;
  EXPECT_TRUE(hds::ReadImage(path, &img, &error)) << error;
  return img;
}

size_t CoveredPixels(const hds::LoadedImage& img) {
  const hds::ImageChannel* a = img.Find("A");
  if (!a) return 0;
  size_t n = 0;
  for (float v : a->values) n += v > 0.5f;
  return n;
}

void ExpectSays(const RunResult& r, const std::vector<std::string>& parts) {
  for (const std::string& s : parts)
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
}

// Item 6: a faceVarying st with 1 value on two quads, a uniform displayColor with 1 value on 2
// faces, a vertex primvar with 2 values on 6 points and indices covering 5 of 8 face-vertices:
// each warned about once, naming the primvar and what its interpolation needs, and dropped.
TEST_F(HostileInput, ShortPrimvarsAreReportedAndDropped) {
  const std::string stage = kHostile + "short_primvars.usda";
  RunResult r = RunHds({"render", stage, "-o", Out("out.exr"), "--res", "64x32"});
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  ExpectSays(r, {stage + ":13:", "/World/Strip", "'primvars:st' has 1 value but",
                 "faceVarying interpolation on this mesh needs 8 elements (per face-vertex)"});
  ExpectSays(r, {stage + ":14:", "'primvars:displayColor' has 1 value but",
                 "uniform interpolation on this mesh needs 2 elements (per face)"});
  ExpectSays(r, {stage + ":15:", "'primvars:stylized:diffuseOffset' has 2 values",
                 "vertex interpolation on this mesh needs 6 elements (per vertex)"});
  ExpectSays(r, {stage + ":17:", "'primvars:stylized:specularOffset:indices' has 5 indices",
                 "needs 8 indices"});
  EXPECT_EQ(
      r.output.find("'primvars:st' has 1 value", r.output.find("'primvars:st' has 1 value") + 1),
      std::string::npos)
      << "warned more than once:\n"
      << r.output;
  ASSERT_EQ(Files(), std::set<std::string>{"out.exr"});
  EXPECT_GT(CoveredPixels(ReadOrFail(Out("out.exr"))), 200u);
}

TEST_F(HostileInput, ShortPrimvarCountsElementsOfElementSize) {
  const std::string stage = kHostile + "short_primvars_element_size.usda";
  RunResult r = RunHds({"inspect", stage});
  EXPECT_NO_SIGNAL(r);
  ExpectSays(r, {stage + ":10:", "/Quad", "'primvars:stylized:diffuseOffset' has 6 values",
                 "(3 elements of elementSize 2)", "needs 4 elements (per vertex)"});
  EXPECT_EQ(r.output.find("displayColor"), std::string::npos) << r.output;
}

// The R, G, B and A values of an image that are NaN or infinite.
size_t NonFiniteValues(const hds::LoadedImage& img) {
  size_t n = 0;
  for (const char* name : {"R", "G", "B", "A"})
    if (const hds::ImageChannel* c = img.Find(name))
      for (float v : c->values) n += !std::isfinite(v);
  return n;
}

// Item 10: lights with a NaN intensity, an infinite exposure, a NaN colour and an exposure
// whose radiance overflows are each reported and skipped; no pixel is NaN or infinite.
TEST_F(HostileInput, NonFiniteLightsAreSkipped) {
  const std::string stage = kHostile + "nan_light.usda";
  RunResult r = RunHds({"render", stage, "-o", Out("out.exr"), "--res", "32x32"});
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  ExpectSays(r, {stage + ":20:", "/World/NanIntensity", "light intensity is NaN or infinite",
                 "the light is skipped"});
  ExpectSays(r, {stage + ":24:", "/World/InfExposure", "light exposure is NaN or infinite"});
  ExpectSays(r, {stage + ":30:", "/World/NanColor", "light color is NaN or infinite"});
  ExpectSays(r, {"/World/HugeExposure", "light radiance (color × intensity × 2^exposure)"});
  EXPECT_EQ(r.output.find("/World/Key:"), std::string::npos) << r.output;
  ASSERT_EQ(Files(), std::set<std::string>{"out.exr"});
  const hds::LoadedImage img = ReadOrFail(Out("out.exr"));
  EXPECT_EQ(NonFiniteValues(img), 0u);
  EXPECT_GT(CoveredPixels(img), 200u);
}

// Item 10: a NaN point and an infinite ancestor scale skip their meshes; the framing uses the
// valid quad alone, which fills the frame's middle.
TEST_F(HostileInput, NonFiniteGeometryIsSkippedAndTheRestRenders) {
  const std::string stage = kHostile + "nan_geometry.usda";
  RunResult r = RunHds({"render", stage, "-o", Out("out.exr"), "--res", "32x32"});
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  ExpectSays(
      r, {stage + ":19:", "/World/NanPoint", "points[1] = NaN or infinite", "the mesh is skipped"});
  ExpectSays(r, {"/World/Broken/Ball", "world transform", "NaN or infinite", "skipped"});
  ASSERT_EQ(Files(), std::set<std::string>{"out.exr"});
  const hds::LoadedImage img = ReadOrFail(Out("out.exr"));
  EXPECT_EQ(NonFiniteValues(img), 0u);
  EXPECT_GT(CoveredPixels(img), 200u);
}

// Item 10: NaN shading inputs (a shader input, a displayColor, normals) are reported at sync,
// naming file, line and prim, and left out; a finite colour that overflows under a bright
// light is written as 0 by the shader. No NaN or infinity reaches the image.
TEST_F(HostileInput, NonFiniteShadingInputsNeverReachTheImage) {
  const std::string stage = kHostile + "nan_material.usda";
  RunResult r =
      RunHds({"render", stage, "-o", Out("out.exr"), "--res", "32x32", "--aov", "color,normal"});
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  ExpectSays(r, {stage + ":17:", "/NanLook/Toon", "shader input 'diffuseRamp:colors'[1]",
                 "is NaN or infinite; its fallback is used"});
  ExpectSays(r, {stage + ":31:", "/Quad", "normals[0] is NaN or infinite at time",
                 "the normals are computed from the points instead"});
  ExpectSays(r, {stage + ":49:", "/NanColor", "primvars:displayColor[0] is NaN or infinite",
                 "the primvar is not used"});
  const hds::LoadedImage img = ReadOrFail(Out("out.exr"));
  EXPECT_EQ(NonFiniteValues(img), 0u);
  for (const char* name : {"N.X", "N.Y", "N.Z"}) {
    const hds::ImageChannel* c = img.Find(name);
    ASSERT_TRUE(c) << name;
    for (float v : c->values) ASSERT_TRUE(std::isfinite(v)) << name;
  }
  // All three meshes are drawn (about 160, 160 and 70 pixels): none was dropped for its bad
  // input, and the overflowing one is opaque black, not a hole.
  EXPECT_GT(CoveredPixels(img), 32u * 32u / 3) << r.output;
}

// Items 10 and 15: a camera with a NaN focal length is passed over (and refused when asked
// for); a focal length of 0 is warned about and drawn with 50.
TEST_F(HostileInput, NonFiniteCameraIsPassedOverAndZeroFocalLengthWarned) {
  const std::string stage = kHostile + "nan_camera.usda";
  RunResult r = RunHds({"render", stage, "-o", Out("out.exr"), "--res", "32x32"});
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  ExpectSays(r, {stage + ":10:", "/World/Broken", "camera focalLength is NaN or infinite"});
  ExpectSays(r, {stage + ":25:", "/ZeroFocal", "focalLength 0 is not positive; 50 is used"});
  ASSERT_EQ(Files(), std::set<std::string>{"out.exr"});
  const hds::LoadedImage img = ReadOrFail(Out("out.exr"));
  EXPECT_EQ(NonFiniteValues(img), 0u);
  EXPECT_GT(CoveredPixels(img), 10u);

  RunResult asked =
      RunHds({"render", stage, "--camera", "/World/Broken", "-o", Out("b.exr"), "--res", "32x32"});
  EXPECT_NO_SIGNAL(asked);
  EXPECT_EQ(asked.exitCode, 1) << asked.output;
  ExpectSays(asked, {"camera '/World/Broken' cannot be used: its focalLength is NaN or infinite"});
  EXPECT_FALSE(fs::exists(Out("b.exr")));
}

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A quad of two triangles: 4 float3 positions (48 bytes) and 6 uint16 indices (12 bytes).
std::string QuadBuffer() {
  const float p[12] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const uint16_t i[6] = {0, 1, 2, 0, 2, 3};
  std::string b(reinterpret_cast<const char*>(p), sizeof p);
  b.append(reinterpret_cast<const char*>(i), sizeof i);
  return b;
}

// A glTF quad reading its buffer from `bufferUri`; `extra` is spliced into the top object,
// `version` is asset.version, `imageUri` (when given) a base color texture.
std::string QuadGltf(const std::string& bufferUri, const std::string& version = "2.0",
                     const std::string& extra = "", const std::string& imageUri = "",
                     int indexOffset = 48) {
  std::string material = imageUri.empty() ? "" : R"(, "material": 0)";
  std::string images =
      imageUri.empty()
          ? ""
          : R"(, "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
               "textures": [{"source": 0}], "images": [{"uri": ")" +
                imageUri + R"("}])";
  return R"({"asset": {"version": ")" + version + R"("}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1)" +
         material + R"(}]}],
  "buffers": [{"uri": ")" +
         bufferUri + R"(", "byteLength": 60}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                  {"buffer": 0, "byteOffset": )" +
         std::to_string(indexOffset) +
         R"(, "byteLength": 12}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                 "min": [-1, -1, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}])" +
         images + extra + "}";
}

const char* kQuadUsda = R"(#usda 1.0
def Mesh "Quad"
{
    uniform token subdivisionScheme = "none"
    int[] faceVertexCounts = [4]
    int[] faceVertexIndices = [0, 1, 2, 3]
    point3f[] points = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
}
)";

// A quad whose material reads the texture at `file`.
std::string TexturedQuadUsda(const std::string& file) {
  return R"(#usda 1.0
def Mesh "Quad"
{
    uniform token subdivisionScheme = "none"
    int[] faceVertexCounts = [4]
    int[] faceVertexIndices = [0, 1, 2, 3]
    point3f[] points = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    texCoord2f[] primvars:st = [(0, 0), (1, 0), (1, 1), (0, 1)] (interpolation = "vertex")
    rel material:binding = </Tex>
}
def Material "Tex"
{
    token outputs:surface.connect = </Tex/Surface.outputs:surface>
    def Shader "Surface"
    {
        uniform token info:id = "UsdPreviewSurface"
        color3f inputs:diffuseColor.connect = </Tex/Image.outputs:rgb>
        token outputs:surface
    }
    def Shader "Image"
    {
        uniform token info:id = "UsdUVTexture"
        asset inputs:file = @)" +
         file + R"(@
        float3 outputs:rgb
    }
}
)";
}

std::string Nested(size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// Item 5: JSON nesting far past any real file is refused from the bytes, before a recursive
// parser sees it; the message quotes none of it.
TEST_F(HostileInput, DeeplyNestedJsonIsRefusedBeforeParsing) {
  WriteFile(Out("deep.gltf"), R"({"asset": {"version": "2.0"}, "extras": )" + Nested(20000) + "}");
  for (const char* command : {"inspect", "render"}) {
    SCOPED_TRACE(command);
    RunResult r =
        std::string(command) == "inspect"
            ? RunHds({"inspect", Out("deep.gltf")})
            : RunHds({"render", Out("deep.gltf"), "-o", Out("out.png"), "--res", "16x16"});
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ExpectSays(r, {Out("deep.gltf"), "nests arrays and objects more than 512 deep"});
    EXPECT_LT(r.output.size(), 2000u) << r.output.substr(0, 2000);
    EXPECT_FALSE(fs::exists(Out("out.png")));
  }
  WriteFile(Out("deep.json"), R"({"strokes": )" + Nested(100000) + "}");
  RunResult p = RunHds({"paint", "tests/cli/malformed/index_out_of_range.usda", "--strokes",
                        Out("deep.json"), "--out", Out("offsets.usda")});
  EXPECT_NO_SIGNAL(p);
  EXPECT_EQ(p.exitCode, 1) << p.output.substr(0, 2000);
  ExpectSays(p, {Out("deep.json"), "stroke file nests arrays and objects more than 512 deep"});
  EXPECT_LT(p.output.size(), 4000u) << p.output.substr(0, 4000);
  EXPECT_FALSE(fs::exists(Out("offsets.usda")));

  // A huge value in a bad field is described, not printed.
  WriteFile(Out("big.json"), R"([{"brush": )" + Nested(400) + "}]");
  RunResult b = RunHds({"paint", "tests/cli/malformed/index_out_of_range.usda", "--strokes",
                        Out("big.json"), "--out", Out("offsets.usda")});
  EXPECT_NO_SIGNAL(b);
  EXPECT_EQ(b.exitCode, 1) << b.output;
  EXPECT_EQ(b.output.find("[[[[[[[["), std::string::npos) << b.output;
}

// Item 7: a FIFO (no writer: a plain open() blocks forever) or /dev/zero (endless bytes) as a
// texture, a glTF buffer or image, the stage, a referenced layer or the stroke file: one
// clear error each, at once.
TEST_F(HostileInput, FifosAndDevicesAreRefusedWithoutBlocking) {
  ASSERT_EQ(::mkfifo(Out("fifo").c_str(), 0600), 0);
  const RunOptions kLimit = TimeLimit(30);  // each case takes well under a second

  for (const std::string& texture : {Out("fifo"), std::string("/dev/zero")}) {
    SCOPED_TRACE(texture);
    WriteFile(Out("tex.usda"), TexturedQuadUsda(texture));
    RunResult r = RunHds({"render", Out("tex.usda"), "-o", Out("t.png"), "--res", "16x16"}, kLimit);
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    ExpectSays(r, {texture, "cannot read texture: not a regular file"});
  }
  {
    WriteFile(Out("buffer.gltf"), QuadGltf("fifo"));
    RunResult r = RunHds({"inspect", Out("buffer.gltf")}, kLimit);
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ExpectSays(r, {"not a regular file (a FIFO)"});
  }
  {
    WriteFile(Out("quad.bin"), QuadBuffer());
    WriteFile(Out("image.gltf"), QuadGltf("quad.bin", "2.0", "", "fifo"));
    RunResult r =
        RunHds({"render", Out("image.gltf"), "-o", Out("i.png"), "--res", "16x16"}, kLimit);
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    ExpectSays(r, {"images[0]: texture file 'fifo': not a regular file (a FIFO)"});
  }
  for (const std::string& stage : {Out("fifo"), std::string("/dev/zero")}) {
    SCOPED_TRACE(stage);
    RunResult r = RunHds({"inspect", stage}, kLimit);
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ExpectSays(r, {stage, "not a regular file"});
  }
  {
    WriteFile(Out("ref.usda"),
              "#usda 1.0\ndef Xform \"A\" (\n    references = @./fifo@\n)\n{\n}\n");
    RunResult r = RunHds({"inspect", Out("ref.usda")}, kLimit);
    EXPECT_NO_SIGNAL(r);
    ExpectSays(r, {"ref.usda:2:", "not a regular file (a FIFO)"});
  }
  for (const std::string& strokes : {Out("fifo"), std::string("/dev/zero")}) {
    SCOPED_TRACE(strokes);
    RunResult r = RunHds({"paint", "tests/cli/malformed/index_out_of_range.usda", "--strokes",
                          strokes, "--out", Out("offsets.usda")},
                         kLimit);
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ExpectSays(r, {strokes, "cannot open the stroke file: not a regular file"});
    EXPECT_FALSE(fs::exists(Out("offsets.usda")));
  }
}

// Item 16: a glTF file reads buffers and images only from its own folder; a path outside is
// refused without saying whether it exists or how big it is. --allow-asset-path allows more.
TEST_F(HostileInput, GltfUrisOutsideTheirFolderAreRefused) {
  fs::create_directories(dir_ / "asset");
  fs::create_directories(dir_ / "outside");
  WriteFile(Out("outside/quad.bin"), QuadBuffer());
  for (const std::string& uri :
       {std::string("../../../../../../../../etc/passwd"), std::string("/etc/shadow"),
        std::string("../outside/quad.bin"), std::string("../asset/../outside/quad.bin")}) {
    SCOPED_TRACE(uri);
    WriteFile(Out("asset/scene.gltf"), QuadGltf(uri));
    RunResult r = RunHds({"inspect", Out("asset/scene.gltf")});
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ExpectSays(r, {"outside the glTF file's folder; refused", "--allow-asset-path"});
    EXPECT_EQ(r.output.find("requestedBytes"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("but got"), std::string::npos) << r.output;
  }
  // A symbolic link inside the folder pointing outside is outside.
  fs::create_symlink(dir_ / "outside" / "quad.bin", dir_ / "asset" / "link.bin");
  WriteFile(Out("asset/scene.gltf"), QuadGltf("link.bin"));
  RunResult link = RunHds({"inspect", Out("asset/scene.gltf")});
  EXPECT_EQ(link.exitCode, 1) << link.output;
  ExpectSays(link, {"outside the glTF file's folder; refused"});

  WriteFile(Out("asset/scene.gltf"), QuadGltf("../outside/quad.bin"));
  for (const char* command : {"inspect", "render"}) {
    SCOPED_TRACE(command);
    std::vector<std::string> args = {command, Out("asset/scene.gltf"), "--allow-asset-path",
                                     Out("outside")};
    if (std::string(command) == "render")
      args.insert(args.end(), {"-o", Out("allowed.exr"), "--res", "32x32"});
    RunResult r = RunHds(args);
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 0) << r.output;
  }
  EXPECT_GT(CoveredPixels(ReadOrFail(Out("allowed.exr"))), 100u);

  // Images: refused the same way (the material renders without the texture).
  WriteFile(Out("asset/quad.bin"), QuadBuffer());
  WriteFile(Out("asset/scene.gltf"), QuadGltf("quad.bin", "2.0", "", "../../../etc/passwd"));
  RunResult image = RunHds({"inspect", Out("asset/scene.gltf")});
  EXPECT_NO_SIGNAL(image);
  ExpectSays(image, {"images[0]: uri is outside the glTF file's folder; refused"});

  RunResult usage = RunHds({"inspect", Out("asset/scene.gltf"), "--allow-asset-path", Out("no")});
  EXPECT_EQ(usage.exitCode, 2) << usage.output;
  ExpectSays(usage, {"--allow-asset-path expects an existing directory"});
}

// Item 15: glTF files tinygltf accepts that are wrong: another major version, a negative
// byte offset (read as 0 before, i.e. the wrong bytes).
TEST_F(HostileInput, GltfVersionAndNegativeOffsetsAreErrors) {
  WriteFile(Out("quad.bin"), QuadBuffer());
  WriteFile(Out("v3.gltf"), QuadGltf("quad.bin", "3.0"));
  RunResult v3 = RunHds({"inspect", Out("v3.gltf")});
  EXPECT_NO_SIGNAL(v3);
  EXPECT_EQ(v3.exitCode, 1) << v3.output;
  ExpectSays(v3, {Out("v3.gltf"), "asset.version is \"3.0\": only glTF 2.x files can be read"});

  WriteFile(Out("negative.gltf"), QuadGltf("quad.bin", "2.0", "", "", -12));
  RunResult negative = RunHds({"inspect", Out("negative.gltf")});
  EXPECT_NO_SIGNAL(negative);
  EXPECT_EQ(negative.exitCode, 1) << negative.output;
  ExpectSays(negative, {"bufferViews[1].byteOffset is -12: a byte offset cannot be negative"});

  WriteFile(Out("v21.gltf"), QuadGltf("quad.bin", "2.1"));
  RunResult v21 = RunHds({"inspect", Out("v21.gltf")});
  EXPECT_EQ(v21.exitCode, 0) << v21.output;
}

// Item 12: a NUL byte in a prim name (raw or escaped) or an asset path is a syntax error with
// the file and line; before, inspect stopped printing mid-line and exited 0.
TEST_F(HostileInput, NulBytesAreRefusedWithTheLine) {
  static const char kRawName[] = "#usda 1.0\n\ndef Xform \"Wo\0rld\"\n{\n}\n";
  static const char kRawAsset[] =
      "#usda 1.0\n\ndef Xform \"A\" (\n    references = @a\0.usda@\n)\n{\n}\n";
  const std::string cases[] = {std::string(kRawName, sizeof kRawName - 1),
                               "#usda 1.0\n\ndef Xform \"Wo\\x00rld\"\n{\n}\n",
                               std::string(kRawAsset, sizeof kRawAsset - 1)};
  int n = 0;
  for (const std::string& text : cases) {
    SCOPED_TRACE(n);
    const std::string path = Out("nul" + std::to_string(n++) + ".usda");
    WriteFile(path, text);
    RunResult r = RunHds({"inspect", path});
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    ExpectSays(r, {path + ":", "NUL byte in"});
    EXPECT_EQ(r.output.find('\0'), std::string::npos);
  }
}

// Item 14: the indices message says what is wrong; an integer literal out of range is an
// error (not clamped to 2147483647).
TEST_F(HostileInput, ParserMessagesSayWhatIsWrong) {
  WriteFile(Out("indices.usda"), R"(#usda 1.0
def Mesh "Quad"
{
    uniform token subdivisionScheme = "none"
    int[] faceVertexCounts = [4]
    int[] faceVertexIndices = [0, 1, 2, 3]
    point3f[] points = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    texCoord2f[] primvars:st = [(0, 0), (1, 0), (1, 1)] (interpolation = "faceVarying")
    int[] primvars:st:indices = [0, 1, 5, 2]
}
)");
  RunResult indices = RunHds({"inspect", Out("indices.usda")});
  EXPECT_NO_SIGNAL(indices);
  ExpectSays(indices, {"indices.usda:9:", "/Quad",
                       "'primvars:st:indices'[2] = 5 is not an element of 'primvars:st', which "
                       "has 3 (valid indices: 0 to 2); ignored"});

  WriteFile(Out("range.usda"), R"(#usda 1.0
def Mesh "Quad"
{
    int[] faceVertexCounts = [99999999999999999999999]
}
)");
  RunResult range = RunHds({"inspect", Out("range.usda")});
  EXPECT_NO_SIGNAL(range);
  EXPECT_EQ(range.exitCode, 1) << range.output;
  ExpectSays(range, {"range.usda:4:", "element 0: integer 1e+23 is out of range for int",
                     "-2147483648 to 2147483647"});
  EXPECT_EQ(range.output.find("prims:"), std::string::npos) << range.output;
}

// Item 14: CR-only line endings are line ends (as in Sdf): the stage renders as its LF twin.
TEST_F(HostileInput, CrOnlyLineEndingsRenderLikeLf) {
  std::string cr = kQuadUsda;
  for (char& c : cr)
    if (c == '\n') c = '\r';
  WriteFile(Out("lf.usda"), kQuadUsda);
  WriteFile(Out("cr.usda"), cr);
  RunResult lf = RunHds({"render", Out("lf.usda"), "-o", Out("lf.exr"), "--res", "32x32"});
  RunResult crr = RunHds({"render", Out("cr.usda"), "-o", Out("cr.exr"), "--res", "32x32"});
  EXPECT_EQ(lf.exitCode, 0) << lf.output;
  EXPECT_EQ(crr.exitCode, 0) << crr.output;
  const hds::LoadedImage a = ReadOrFail(Out("lf.exr")), b = ReadOrFail(Out("cr.exr"));
  EXPECT_GT(CoveredPixels(a), 200u);
  ASSERT_TRUE(a.Find("R") && b.Find("R"));
  EXPECT_EQ(a.Find("R")->values, b.Find("R")->values);
  EXPECT_EQ(a.Find("A")->values, b.Find("A")->values);
}

// Item 15: a variant selection naming no variant of its set is warned about.
TEST_F(HostileInput, MissingVariantSelectionIsWarned) {
  WriteFile(Out("variants.usda"), R"(#usda 1.0
def Xform "A" (
    variants = {
        string look = "blue"
    }
    prepend variantSets = "look"
)
{
    variantSet "look" = {
        "red" {
        }
        "green" {
        }
    }
}
)");
  RunResult r = RunHds({"inspect", Out("variants.usda")});
  EXPECT_NO_SIGNAL(r);
  ExpectSays(r, {"variants.usda:2:", "/A",
                 "variant selection 'look = blue' names no variant of the set (it has: green, "
                 "red)"});
}

// Item 9: a texture whose header asks for more than the memory budget is averaged down while
// it is read (a warning names the file and both sizes); a mesh refined past the budget is
// refined to the highest level that fits.
TEST_F(HostileInput, MemoryLimitDownsamplesTexturesAndLowersSubdivision) {
  const int size = 1024;
  {
    std::vector<unsigned char> texels(size_t(size) * size * 3, 200);
    auto out = OIIO::ImageOutput::create(Out("big.png"));
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(Out("big.png"), OIIO::ImageSpec(size, size, 3, OIIO::TypeDesc::UINT8)));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, texels.data()));
    out->close();
  }
  WriteFile(Out("tex.usda"), TexturedQuadUsda(Out("big.png")));
  RunResult r = RunHds(
      {"render", Out("tex.usda"), "-o", Out("t.exr"), "--res", "32x32", "--memory-limit", "16M"});
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  ExpectSays(r, {Out("big.png"), "texture is 1024x1024", "over the memory limit of 16.0 MB",
                 "downsampled by 2 to 512x512"});
  EXPECT_GT(CoveredPixels(ReadOrFail(Out("t.exr"))), 200u);

  RunResult whole = RunHds({"render", Out("tex.usda"), "-o", Out("w.exr"), "--res", "32x32"});
  EXPECT_EQ(whole.exitCode, 0) << whole.output;
  EXPECT_EQ(whole.output.find("downsampled"), std::string::npos) << whole.output;

  std::string smooth = kQuadUsda;
  smooth.erase(smooth.find("    uniform token subdivisionScheme"), 45);
  WriteFile(Out("smooth.usda"), smooth);
  RunResult mesh = RunHds({"render", Out("smooth.usda"), "-o", Out("m.exr"), "--res", "32x32",
                           "--subdiv", "6", "--memory-limit", "8K"});
  EXPECT_NO_SIGNAL(mesh);
  EXPECT_EQ(mesh.exitCode, 0) << mesh.output;
  ExpectSays(mesh, {"/Quad", "refining the mesh at subdivision level 6 needs about",
                    "over the memory limit of 8.0 KB", "refined to level"});

  std::string nodes = R"({"asset": {"version": "2.0"}, "nodes": [)";
  for (int i = 0; i < 20000; ++i) nodes += std::string(i ? "," : "") + R"({"name": "n"})";
  WriteFile(Out("nodes.gltf"), nodes + "]}");
  RunResult many = RunHds(
      {"render", Out("nodes.gltf"), "-o", Out("n.exr"), "--res", "16x16", "--memory-limit", "10M"});
  EXPECT_NO_SIGNAL(many);
  EXPECT_EQ(many.exitCode, 1) << many.output;
  ExpectSays(many, {Out("nodes.gltf"), "the file has 20000 nodes and 0 mesh primitives",
                    "over the memory limit of 10.0 MB"});
  EXPECT_FALSE(fs::exists(Out("n.exr")));

  std::string array = "#usda 1.0\ndef Mesh \"M\"\n{\n    float[] primvars:x = [0";
  for (int i = 0; i < 200000; ++i) array += ", 0.125";
  WriteFile(Out("array.usda"), array + "]\n}\n");
  RunResult text = RunHds(
      {"render", Out("array.usda"), "-o", Out("a.exr"), "--res", "16x16", "--memory-limit", "2M"});
  EXPECT_NO_SIGNAL(text);
  EXPECT_EQ(text.exitCode, 1) << text.output;
  ExpectSays(text,
             {Out("array.usda"), "parsing it needs about", "over the memory limit of 2.0 MB"});
  EXPECT_FALSE(fs::exists(Out("a.exr")));

  RunResult bad = RunHds({"render", Out("tex.usda"), "-o", Out("b.exr"), "--memory-limit", "lots"});
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  ExpectSays(bad, {"--memory-limit expects a size such as 2G"});
}

// Item 9: inspect and paint read the same files, so they take the same --memory-limit.
TEST_F(HostileInput, InspectAndPaintTakeTheMemoryLimit) {
  std::string array = "#usda 1.0\ndef Mesh \"M\"\n{\n    float[] primvars:x = [0";
  for (int i = 0; i < 200000; ++i) array += ", 0.125";
  WriteFile(Out("array.usda"), array + "]\n}\n");
  WriteFile(Out("strokes.json"), "[]");

  RunResult fits = RunHds({"inspect", Out("array.usda")});
  EXPECT_EQ(fits.exitCode, 0) << fits.output;
  RunResult inspect = RunHds({"inspect", Out("array.usda"), "--memory-limit", "2M"});
  EXPECT_NO_SIGNAL(inspect);
  EXPECT_EQ(inspect.exitCode, 1) << inspect.output;
  ExpectSays(inspect,
             {Out("array.usda"), "parsing it needs about", "over the memory limit of 2.0 MB"});

  RunResult paint = RunHds({"paint", Out("array.usda"), "--strokes", Out("strokes.json"), "--out",
                            Out("o.usda"), "--memory-limit", "2M"});
  EXPECT_NO_SIGNAL(paint);
  EXPECT_EQ(paint.exitCode, 1) << paint.output;
  ExpectSays(paint, {"over the memory limit of 2.0 MB"});
  EXPECT_FALSE(fs::exists(Out("o.usda")));

  for (const char* command : {"inspect", "paint"}) {
    RunResult bad = RunHds({command, Out("array.usda"), "--memory-limit", "lots"});
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    ExpectSays(bad, {"--memory-limit expects a size such as 2G"});
  }
}

}  // namespace
