// ParseUsda(WriteUsdaString(L)) == L for every external layer and for synthetic layers holding
// every value type; WriteUsdaFile replaces files atomically.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "schemas/usda_parser.h"
#include "schemas/usda_writer.h"
#include "tests/parser/layer_compare.h"

namespace fs = std::filesystem;
using namespace hds;

namespace {

std::vector<std::string> ExternalLayers() {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(std::string(HDS_EXTERNAL_DIR) + "/usda")) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".usda" || ext == ".usd")) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string ErrorsOf(const Diagnostics& d) {
  std::string s;
  for (const Diagnostic& x : d.All()) s += x.Format() + "\n";
  return s;
}

// Writes, reparses and compares; returns the reparsed layer.
std::unique_ptr<Layer> RoundTrip(const Layer& layer) {
  const std::string text = WriteUsdaString(layer);
  Diagnostics diag;
  auto again = ParseUsda(text, layer.identifier, diag);
  EXPECT_TRUE(again) << ErrorsOf(diag) << "\n--- written text ---\n" << text.substr(0, 4000);
  if (!again) return nullptr;
  EXPECT_EQ(test::DiffLayers(layer, *again), "") << text.substr(0, 4000);
  EXPECT_TRUE(diag.Warnings().empty()) << ErrorsOf(diag);
  return again;
}

}  // namespace

TEST(UsdaRoundTrip, EveryExternalLayerWritesAndReadsBackIdentically) {
  const auto files = ExternalLayers();
  ASSERT_GE(files.size(), 85u);
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    Diagnostics diag;
    auto layer = ReadUsdaFile(f, diag);
    ASSERT_TRUE(layer) << ErrorsOf(diag);
    auto again = RoundTrip(*layer);
    // Writing the reparsed layer again gives the same bytes: the writer is deterministic.
    if (again) {
      EXPECT_EQ(WriteUsdaString(*layer), WriteUsdaString(*again));
    }
  }
}

TEST(UsdaRoundTrip, SyntheticTextWithEveryValueTypeAndTimeSamples) {
  const char* text = R"usda(#usda 1.0
(
    """A layer doc
spanning lines"""
    customLayerData = {
        string note = "tab\there \"quoted\" back\\slash"
        double3 where = (1, 2.5, -3e-7)
        dictionary nested = {
            int[] ints = [1, 2, 3]
            token t = "tok"
            bool flag = true
            asset a = @./a.usda@
        }
    }
    defaultPrim = "World"
    endTimeCode = 48
    framesPerSecond = 24
    metersPerUnit = 0.01
    startTimeCode = -2.5
    subLayers = [
        @./sub_a.usda@ (offset = 10; scale = 2),
        @./sub_b.usda@
    ]
    timeCodesPerSecond = 24
    upAxis = "Z"
    myUnknownKey = someToken
)

def Xform "World" (
    kind = "assembly"
    instanceable = true
    active = false
    hidden = false
    doc = "world doc"
    customData = { int answer = 42 }
    prepend apiSchemas = ["MaterialBindingAPI", "CollectionAPI:lights"]
    prepend references = [@./ref.usda@</Root> (offset = -5), </Internal>]
    append payload = @./payload.usda@
    delete inherits = </OldClass>
    prepend inherits = </_class_World>
    specializes = </Base>
    variants = {
        string shading = "toon"
        string "odd set" = "x"
    }
    prepend variantSets = ["shading", "odd set"]
)
{
    reorder nameChildren = ["B", "A"]
    bool b = true
    bool[] bs = [true, false, true]
    uchar uc = 255
    int i = -7
    int64 i64 = 9007199254740992
    uint ui = 4294967295
    uint64 u64 = 123456789012
    half h = 0.5
    float f = .25
    double d = 0.1
    double tiny = 5e-324
    double big = 1.7976931348623157e308
    double negzero = -0
    double pinf = inf
    double ninf = -inf
    double notanumber = nan
    timecode tc = 12.5
    float2 f2 = (1, 2)
    float3 f3 = (1, 2, 3)
    float4 f4 = (1, 2, 3, 4)
    double2 d2 = (0.1, 0.2)
    double3 d3 = (1e10, -1E-10, 3.)
    double4 d4 = (1, 2, 3, 4)
    half2 h2 = (1, 2)
    half3 h3 = (1, 2, 3)
    half4 h4 = (1, 2, 3, 4)
    int2 i2 = (1, 2)
    int3 i3 = (1, 2, 3)
    int4 i4 = (1, 2, 3, 4)
    point3f p = (1, 2, 3)
    point3d pd = (1, 2, 3)
    normal3f n = (0, 0, 1)
    vector3f v = (1, 0, 0)
    color3f c3 = (0.1, 0.2, 0.3)
    color4f c4 = (0.1, 0.2, 0.3, 1)
    texCoord2f st = (0.5, 0.5)
    texCoord3f stq = (0.5, 0.5, 1)
    matrix2d m2 = ( (1, 2), (3, 4) )
    matrix3d m3 = ( (1, 0, 0), (0, 1, 0), (0, 0, 1) )
    matrix4d m4 = ( (1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (10, 20, 30, 1) )
    matrix4d[] m4s = [( (1, 0, 0, 0), (0, 1, 0, 0), (0, 0, 1, 0), (0, 0, 0, 1) ), ( (2, 0, 0, 0), (0, 2, 0, 0), (0, 0, 2, 0), (0, 0, 0, 1) )]
    quatf qf = (1, 0, 0, 0)
    quatd qd = (0.7071067811865476, 0, 0.7071067811865476, 0)
    quath qh = (1, 0, 0, 0)
    string s = "hello\nworld"
    string triple = '''it's "multi"
line'''
    token tok = "tokenValue"
    asset file = @./textures/a b.png@
    asset weird = @@@odd@name@@@
    opaque op
    string[] ss = ["a", "b", ""]
    token[] toks = ["x", "y"]
    asset[] files = [@a.png@, @b.png@]
    float[] fs = [1, 2.5, -3, 1e-5, .5, -.5]
    int[] is = [1, -2, 3,]
    point3f[] pts = [(0, 0, 0), (1, 1, 1)]
    texCoord2f[] sts = [(0, 1), (1, 0)] (
        interpolation = "faceVarying"
        elementSize = 1
        doc = "st doc"
        customData = { string source = "hand" }
        unknownPropertyMeta = 3
    )
    int[] empty = []
    float blocked = None
    custom uniform token custom:thing = "u"
    double3 xformOp:translate.timeSamples = {
        0: (0, 0, 0),
        2.5: None,
        -1: (1, 2, 3),
        100: (100, 0, 0),
    }
    float[] widths.timeSamples = {
        1: [1, 2],
        2: [3, 4, 5]
    }
    color3f inputs:diffuseColor.connect = </World/Shader.outputs:rgb>
    float inputs:multi.connect = [</A.outputs:x>, </B.outputs:y>]
    rel material:binding = </World/Looks/Mat>
    rel empty:targets = None
    custom rel proxy = [</A>, </B>] (
        doc = "rel doc"
    )
    prepend rel listed = </P>
    delete rel listed = </Q>
    rel declaredOnly

    def Mesh "A"
    {
        int[] faceVertexCounts = [3]
    }

    over "B"
    {
    }

    class "_class_World"
    {
    }

    variantSet "shading" = {
        "toon" (
            prepend references = @./toon.usda@
        ) {
            float ramp = 0.5
            def Scope "InToon"
            {
            }
        }
        "plain" {
        }
    }
}
)usda";
  Diagnostics diag;
  auto layer = ParseUsda(text, "synthetic.usda", diag);
  ASSERT_TRUE(layer) << ErrorsOf(diag);
  EXPECT_TRUE(diag.Warnings().empty()) << ErrorsOf(diag);
  const PrimSpec* world = layer->FindPrim("/World");
  ASSERT_TRUE(world);
  EXPECT_EQ(world->properties.size(), 69u);
  EXPECT_EQ(world->FindProperty("weird")->defaultValue->AsString(), "odd@name");
  EXPECT_EQ(world->FindProperty("triple")->defaultValue->AsString(), "it's \"multi\"\nline");
  EXPECT_EQ(world->FindProperty("i64")->defaultValue->AsDouble(), 9007199254740992.0);
  EXPECT_TRUE(std::signbit(world->FindProperty("negzero")->defaultValue->AsDouble()));
  EXPECT_EQ(world->FindProperty("tiny")->defaultValue->AsDouble(), 5e-324);
  EXPECT_EQ(layer->metadata.at("myUnknownKey"), Value::Text("token", "someToken"));
  EXPECT_EQ(layer->metadata.at("doc").AsString(), "A layer doc\nspanning lines");
  RoundTrip(*layer);
}

TEST(UsdaRoundTrip, ProgrammaticLayerWithEveryFieldReadsBackEqual) {
  Layer layer;
  layer.identifier = "built.usda";
  layer.metadata["defaultPrim"] = Value::Text("token", "Root");
  layer.metadata["metersPerUnit"] = Value::Number("double", 1.0 / 3.0);
  layer.metadata["doc"] = Value::Text("string", "line1\nline2 \"q\" \x01");
  Dictionary inner;
  inner["pi"] = Value::Number("double", 3.141592653589793);
  inner["v"] = Value::Numbers("float3", {0.1, 0.2, 0.3}, false);
  inner["names"] = Value::Texts("token", {"a", "b"}, true);
  inner["key with space"] = Value::Text("string", "ok");
  Dictionary outer;
  outer["inner"] = Value::Dict(inner);
  outer["blocked"] = Value::Blocked();
  layer.metadata["customLayerData"] = Value::Dict(outer);
  layer.subLayers = {"./a.usda", "./b@odd.usda"};
  Reference off;
  off.layerOffset = 1e-3;
  off.layerScale = 0.5;
  layer.subLayerOffsets = {off, Reference{}};

  PrimSpec* root = layer.FindOrCreateOver("/Root");
  ASSERT_TRUE(root);
  root->specifier = Specifier::Def;
  root->typeName = "Xform";
  root->metadata["kind"] = Value::Text("token", "component");
  root->metadata["active"] = Value::Number("bool", 0);
  Reference ref;
  ref.assetPath = "./model.usda";
  ref.primPath = "/Model";
  ref.layerOffset = 24;
  ref.layerScale = 2;
  root->references.prepended = {ref};
  root->references.deleted = {Reference{"./old.usda", "", 0, 1}};
  root->payloads.isExplicit = true;  // explicit and empty: "payload = []"
  root->inherits.appended = {"/_class"};
  root->specializes.isExplicit = true;
  root->specializes.explicitItems = {"/Base", "/Base2"};
  root->apiSchemas.prepended = {"MaterialBindingAPI"};
  root->variantSetNames.prepended = {"look"};
  root->variantSelections["look"] = "red";

  PropertySpec pts;
  pts.name = "points";
  pts.typeName = "point3f[]";
  std::vector<double> coords;
  for (int i = 0; i < 30; ++i) coords.push_back(std::sqrt(double(i)) * 0.1);
  pts.defaultValue = Value::Numbers("point3f", coords, true);
  pts.timeSamples[0.0] = Value::Numbers("point3f", {0, 0, 0}, true);
  pts.timeSamples[1.0 / 3.0] = Value::Blocked();
  pts.timeSamples[-7.25] = Value::Numbers("point3f", {1, 2, 3}, true);
  pts.metadata["interpolation"] = Value::Text("token", "vertex");
  pts.metadata["elementSize"] = Value::Number("int", 1);
  pts.metadata["customData"] = Value::Dict(inner);
  root->properties.push_back(pts);

  PropertySpec xf;
  xf.name = "xformOp:transform";
  xf.typeName = "matrix4d";
  xf.custom = true;
  std::vector<double> m(16, 0.0);
  for (int i = 0; i < 16; ++i) m[size_t(i)] = i * 1.1;
  xf.defaultValue = Value::Numbers("matrix4d", m, false);
  root->properties.push_back(xf);

  PropertySpec q;
  q.name = "orient";
  q.typeName = "quatf[]";
  q.variability = Variability::Uniform;
  q.defaultValue = Value::Numbers("quatf", {1, 0, 0, 0, 0.5, 0.5, 0.5, 0.5}, true);
  root->properties.push_back(q);

  PropertySpec special;
  special.name = "specials";
  special.typeName = "double[]";
  special.defaultValue = Value::Numbers(
      "double",
      {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
       std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::denorm_min(),
       std::numeric_limits<double>::max(), -0.0, 0.1 + 0.2},
      true);
  root->properties.push_back(special);

  PropertySpec conn;
  conn.name = "inputs:color";
  conn.typeName = "color3f";
  conn.connections.prepended = {"/Root/Shader.outputs:rgb"};
  conn.connections.deleted = {"/Old.outputs:rgb"};
  root->properties.push_back(conn);

  PropertySpec rel;
  rel.name = "material:binding";
  rel.isRelationship = true;
  rel.targets.isExplicit = true;
  rel.targets.explicitItems = {"/Root/Looks/A", "/Root/Looks/B"};
  rel.metadata["bindMaterialAs"] = Value::Text("token", "strongerThanDescendants");
  root->properties.push_back(rel);

  PropertySpec emptyRel;
  emptyRel.name = "proxyPrim";
  emptyRel.isRelationship = true;
  emptyRel.targets.isExplicit = true;  // "= None"
  root->properties.push_back(emptyRel);

  PropertySpec names;
  names.name = "names";
  names.typeName = "string[]";
  names.defaultValue = Value::Texts("string", {"with \"quote\"", "tab\t", "back\\slash"}, true);
  root->properties.push_back(names);

  PrimSpec* child = layer.FindOrCreateOver("/Root/Child");
  child->specifier = Specifier::Class;
  PrimSpec* inVariant = layer.FindOrCreateOver("/Root{look=red}Inside");
  ASSERT_TRUE(inVariant);
  inVariant->specifier = Specifier::Def;
  inVariant->typeName = "Sphere";
  PropertySpec radius;
  radius.name = "radius";
  radius.typeName = "double";
  radius.defaultValue = Value::Number("double", 2);
  inVariant->properties.push_back(radius);
  PrimSpec* blue = layer.FindOrCreateOver("/Root{look=blue}");
  blue->references.appended = {Reference{"./blue.usda", "", 0, 1}};

  auto again = RoundTrip(layer);
  ASSERT_TRUE(again);
  const PropertySpec* sp = again->FindPrim("/Root")->FindProperty("specials");
  ASSERT_TRUE(sp);
  EXPECT_TRUE(std::isnan(sp->defaultValue->numbers()[2]));
  EXPECT_EQ(sp->defaultValue->numbers()[6], 0.1 + 0.2);
}

TEST(UsdaWriteFile, ReplacesTheFileAndLeavesNoTemporary) {
  const fs::path dir = fs::temp_directory_path() / ("hds_writer_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "layer.usda").string();
  { std::ofstream(path) << "old contents"; }
  Layer layer;
  layer.metadata["upAxis"] = Value::Text("token", "Z");
  layer.FindOrCreateOver("/A")->specifier = Specifier::Def;
  Diagnostics diag;
  ASSERT_TRUE(WriteUsdaFile(layer, path, diag)) << ErrorsOf(diag);
  std::ifstream in(path);
  const std::string contents((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(contents, WriteUsdaString(layer));
  size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) (void)e, ++entries;
  EXPECT_EQ(entries, 1u) << "a temporary file was left behind";
  fs::remove_all(dir);
}

TEST(UsdaWriteFile, MissingDirectoryFailsWithAnError) {
  Layer layer;
  Diagnostics diag;
  const std::string path = "/nonexistent-dir-hds/sub/layer.usda";
  EXPECT_FALSE(WriteUsdaFile(layer, path, diag));
  ASSERT_EQ(diag.Errors().size(), 1u);
  EXPECT_EQ(diag.Errors()[0].where.file, path);
  EXPECT_NE(diag.Errors()[0].message.find("No such file"), std::string::npos)
      << diag.Errors()[0].message;
  EXPECT_FALSE(fs::exists(path));
}

TEST(UsdaWriteFile, FailedReplaceLeavesTheOldTargetIntact) {
  // The target is a non-empty directory: the final rename fails after the temporary was
  // written, which must then be removed and the target left as it was. (Works as root too.)
  const fs::path dir = fs::temp_directory_path() / ("hds_writer_dir_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path target = dir / "layer.usda";
  fs::create_directories(target);
  { std::ofstream(target / "keep.txt") << "keep me"; }
  Layer layer;
  Diagnostics diag;
  EXPECT_FALSE(WriteUsdaFile(layer, target.string(), diag));
  EXPECT_EQ(diag.Errors().size(), 1u);
  std::ifstream in(target / "keep.txt");
  const std::string kept((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(kept, "keep me");
  size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) (void)e, ++entries;
  EXPECT_EQ(entries, 1u) << "the temporary file was not cleaned up";
  fs::remove_all(dir);
}

TEST(UsdaWriteFile, ReadOnlyDirectoryFailsAndKeepsTheExistingFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  const fs::path dir = fs::temp_directory_path() / ("hds_writer_ro_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "layer.usda").string();
  { std::ofstream(path) << "original"; }
  ::chmod(dir.c_str(), 0555);
  Layer layer;
  Diagnostics diag;
  EXPECT_FALSE(WriteUsdaFile(layer, path, diag));
  EXPECT_EQ(diag.Errors().size(), 1u);
  ::chmod(dir.c_str(), 0755);
  std::ifstream in(path);
  const std::string kept((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(kept, "original");
  fs::remove_all(dir);
}
