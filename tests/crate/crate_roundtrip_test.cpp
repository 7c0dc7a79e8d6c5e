// Text -> crate -> Layer: every text layer we have (tests/data/external/usda, stages/) written
// by the crate writer reads back value by value as crate stores it (floats and halves at their
// precision, role names kept only where an attribute declares them, as in USD).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "base/usda_types.h"
#include "schemas/crate_reader.h"
#include "schemas/crate_writer.h"
#include "schemas/usda_parser.h"
#include "tests/parser/layer_compare.h"

namespace fs = std::filesystem;
using namespace hds;

namespace {

std::string Messages(const Diagnostics& d) {
  std::string s;
  for (const Diagnostic& x : d.All()) s += x.Format() + "\n";
  return s;
}

std::vector<std::string> TextLayers() {
  std::vector<std::string> out;
  for (const std::string& root : {std::string(HDS_EXTERNAL_DIR) + "/usda", std::string("stages")})
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      const std::string ext = e.path().extension().string();
      if (e.is_regular_file() && (ext == ".usda" || ext == ".usd"))
        out.push_back(e.path().string());
    }
  std::sort(out.begin(), out.end());
  return out;
}

double AsHalf(double v) {
  // Rounds through IEEE half the way the writer does (nearest even), via float.
  if (!std::isfinite(v)) return v;
  const double a = std::fabs(v);
  if (a >= 65520.0) return std::copysign(INFINITY, v);
  int e;
  std::frexp(a, &e);
  const double quantum = std::ldexp(1.0, std::max(e - 11, -24));
  return std::copysign(std::nearbyint(float(a) / quantum) * quantum, v);
}

// The stored type name of a role or alias type ("color3f" -> "float3", "frame4d" -> "matrix4d").
std::string StoredName(const std::string& name) {
  for (const char* role : {"point", "normal", "vector", "color", "texCoord"}) {
    const std::string r = role;
    if (name.size() == r.size() + 2 && name.compare(0, r.size(), r) == 0) {
      const char p = name.back();
      return std::string(p == 'd' ? "double" : p == 'f' ? "float" : "half") + name[name.size() - 2];
    }
  }
  if (name == "frame4d") return "matrix4d";
  return name;
}

Value AsStored(const Value& v, bool keepName);

Dictionary AsStored(const Dictionary& d) {
  Dictionary out;
  for (const auto& [k, v] : d) out[k] = AsStored(v, false);
  return out;
}

Value AsStored(const Value& v, bool keepName) {
  const std::string name = keepName ? v.typeName() : StoredName(v.typeName());
  if (v.kind() == Value::Kind::Dictionary) return Value::Dict(AsStored(v.dictionary()));
  if (v.kind() == Value::Kind::Text) {
    const std::string& t = v.typeName();
    const std::string stored =
        keepName || t == "string" || t == "asset" || t == "pathExpression" ? t : "token";
    return v.isArray() ? Value::Texts(stored, v.strings(), true)
                       : Value::Text(stored, v.AsString());
  }
  if (v.kind() != Value::Kind::Number) return v;
  const std::string base = StoredName(v.typeName());
  const bool isFloat = base.rfind("float", 0) == 0 || base == "quatf";
  const bool isHalf = base.rfind("half", 0) == 0 || base == "quath";
  std::vector<double> n = v.numbers();
  for (double& x : n) x = isFloat ? double(float(x)) : isHalf ? AsHalf(x) : x;
  if (!v.isArray() && n.size() == 1) return Value::Number(name, n[0]);
  return Value::Numbers(name, n, v.isArray());
}

void AsStored(PrimSpec& prim) {
  prim.metadata = AsStored(prim.metadata);
  for (PropertySpec& p : prim.properties) {
    p.metadata = AsStored(p.metadata);
    if (p.defaultValue) p.defaultValue = AsStored(*p.defaultValue, true);
    for (auto& [t, v] : p.timeSamples) v = AsStored(v, true);
  }
  for (auto& [set, variants] : prim.variantSets)
    for (auto& [name, spec] : variants) AsStored(*spec);
  for (auto& c : prim.children) AsStored(*c);
}

}  // namespace

TEST(CrateRoundTrip, EveryTextLayerReadsBackFromCrateValueByValue) {
  const auto files = TextLayers();
  ASSERT_GE(files.size(), 90u);
  size_t compared = 0;
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    Diagnostics diag;
    auto layer = ReadUsdaFile(f, diag);
    if (!layer) continue;  // the malformed-input stages are covered by the parser tests
    std::string bytes, error;
    ASSERT_TRUE(WriteCrateBytes(*layer, bytes, error)) << error;
    Diagnostics back;
    auto again = ReadCrate(bytes, f, back);
    ASSERT_TRUE(again) << Messages(back);
    EXPECT_TRUE(back.All().empty()) << Messages(back);
    layer->metadata = AsStored(layer->metadata);
    AsStored(layer->pseudoRoot);
    EXPECT_EQ(test::DiffLayers(*layer, *again), "");
    ++compared;
  }
  EXPECT_GE(compared, 80u);  // the rest are malformed on purpose
}

TEST(CrateRoundTrip, EveryValueTypeKeepsItsShape) {
  Layer layer;
  layer.identifier = "synthetic";
  auto prim = std::make_unique<PrimSpec>();
  prim->name = "P";
  prim->specifier = Specifier::Def;
  prim->typeName = "Mesh";
  auto attr = [&](const std::string& type, Value v) {
    PropertySpec p;
    p.name = "a_" + std::to_string(prim->properties.size());
    p.typeName = type + (v.isArray() ? "[]" : "");
    p.defaultValue = std::move(v);
    prim->properties.push_back(std::move(p));
  };
  attr("bool", Value::Number("bool", 1));
  attr("uchar", Value::Number("uchar", 200));
  attr("int", Value::Number("int", -7));
  attr("uint", Value::Number("uint", 4000000000.0));
  attr("int64", Value::Number("int64", -9e15));
  attr("uint64", Value::Number("uint64", 1.8e19));
  attr("half", Value::Number("half", 0.5));
  attr("float", Value::Number("float", 0.25));
  attr("double", Value::Number("double", 0.1));
  attr("timecode", Value::Number("timecode", 12.5));
  attr("double3", Value::Numbers("double3", {1.5, -2, 1e300}, false));
  attr("int2", Value::Numbers("int2", {3, -4}, false));
  attr("half4", Value::Numbers("half4", {1, 2, 3, 4}, false));
  attr("color3f", Value::Numbers("color3f", {0.5, 0.25, 1}, false));
  attr("quatf", Value::Numbers("quatf", {1, 0, 0.5, 0}, false));
  attr("quatd", Value::Numbers("quatd", {0.5, 0.5, 0.5, 0.5}, false));
  attr("matrix2d", Value::Numbers("matrix2d", {1, 2, 3, 4}, false));
  attr("matrix3d", Value::Numbers("matrix3d", {1, 0, 0, 0, 2, 0, 0, 0, 3}, false));
  attr("matrix4d",
       Value::Numbers("matrix4d", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 10, 20, 30, 1}, false));
  std::vector<double> ints, floats;
  for (int i = 0; i < 100; ++i) {
    ints.push_back(i * i - 50);
    floats.push_back(i * 0.125);
  }
  attr("int", Value::Numbers("int", ints, true));  // compressed
  attr("int64", Value::Numbers("int64", ints, true));
  attr("float", Value::Numbers("float", floats, true));
  attr("point3f", Value::Numbers("point3f", {1, 2, 3, 4, 5, 6}, true));
  attr("quath", Value::Numbers("quath", {1, 0, 0, 0, 0, 1, 0, 0}, true));
  attr("float", Value::Numbers("float", {}, true));
  attr("string", Value::Text("string", "text \"quoted\""));
  attr("token", Value::Text("token", "tok"));
  attr("asset", Value::Text("asset", "./tex/a.png"));
  attr("string", Value::Texts("string", {"a", "b"}, true));
  attr("token", Value::Texts("token", {"x", "y", "z"}, true));
  attr("asset", Value::Texts("asset", {"a.png"}, true));
  attr("pathExpression", Value::Text("pathExpression", "/World//*"));
  attr("float", Value::Blocked());
  Dictionary nested;
  nested["deep"] = Value::Number("int", 3);
  Dictionary custom;
  custom["n"] = Value::Number("double", 2.5);
  custom["s"] = Value::Text("string", "v");
  custom["d"] = Value::Dict(nested);
  custom["m"] = Value::Numbers("matrix4d", std::vector<double>(16, 2.0), false);
  prim->metadata["customData"] = Value::Dict(custom);
  prim->metadata["kind"] = Value::Text("token", "component");
  prim->metadata["prepend foo"] = Value::Texts("token", {"f"}, true);
  PropertySpec animated;
  animated.name = "animated";
  animated.typeName = "float3";
  animated.timeSamples[1] = Value::Numbers("float3", {1, 2, 3}, false);
  animated.timeSamples[2.5] = Value::Blocked();
  animated.connections.prepended = {"/Other.outputs:out"};
  prim->properties.push_back(animated);
  PropertySpec rel;
  rel.name = "material:binding";
  rel.isRelationship = true;
  rel.targets.isExplicit = true;
  rel.targets.explicitItems = {"/Looks/M"};
  prim->properties.push_back(rel);
  Reference ref;
  ref.assetPath = "other.usda";
  ref.primPath = "/Root";
  ref.layerOffset = 10;
  ref.layerScale = 2;
  prim->references.prepended = {ref, Reference{"", "/Internal"}};
  prim->payloads.isExplicit = true;
  prim->inherits.appended = {"/_class"};
  prim->apiSchemas.prepended = {"MaterialBindingAPI"};
  prim->variantSetNames.prepended = {"look"};
  prim->variantSelections["look"] = "red";
  auto red = std::make_unique<PrimSpec>();
  red->name = "P";
  auto child = std::make_unique<PrimSpec>();
  child->name = "InVariant";
  child->specifier = Specifier::Def;
  red->children.push_back(std::move(child));
  prim->variantSets["look"]["red"] = std::move(red);
  layer.pseudoRoot.children.push_back(std::move(prim));
  layer.metadata["upAxis"] = Value::Text("token", "Z");
  layer.metadata["doc"] = Value::Text("string", "documented");
  layer.subLayers = {"a.usda", "b.usdc"};
  layer.subLayerOffsets = {Reference{"a.usda", "", 0, 1}, Reference{"b.usdc", "", 5, 0.5}};

  std::string bytes, error;
  ASSERT_TRUE(WriteCrateBytes(layer, bytes, error)) << error;
  EXPECT_EQ(int(bytes[9]), 10);  // pathExpression needs 0.10.0
  Diagnostics diag;
  auto again = ReadCrate(bytes, "synthetic", diag);
  ASSERT_TRUE(again) << Messages(diag);
  EXPECT_TRUE(diag.All().empty()) << Messages(diag);
  layer.metadata = AsStored(layer.metadata);
  AsStored(layer.pseudoRoot);
  EXPECT_EQ(test::DiffLayers(layer, *again), "");
  EXPECT_EQ(again->subLayerOffsets[1].layerOffset, 5);
  EXPECT_EQ(again->pseudoRoot.children[0]->references.prepended[0].layerScale, 2);
}

TEST(CrateRoundTrip, WhatCrateCannotHoldIsOneErrorNamingThePrim) {
  Layer layer;
  auto prim = std::make_unique<PrimSpec>();
  prim->name = "P";
  PropertySpec p;
  p.name = "bad";
  p.typeName = "weird3";
  p.defaultValue = Value::Numbers("weird3", {1, 2, 3}, false);
  prim->properties.push_back(p);
  layer.pseudoRoot.children.push_back(std::move(prim));
  std::string bytes, error;
  EXPECT_FALSE(WriteCrateBytes(layer, bytes, error));
  EXPECT_EQ(error, "/P.bad: numbers of type 'weird3' have no crate type");
}

// No strings, no prims: empty sections read without touching their (absent) data (the fuzzer's
// first finding, undefined behaviour under UBSan: tools/sanitize.sh -L crate).
TEST(CrateRoundTrip, AnEmptyLayerReadsBack) {
  Layer layer;
  std::string bytes, error;
  ASSERT_TRUE(WriteCrateBytes(layer, bytes, error)) << error;
  Diagnostics diag;
  auto again = ReadCrate(bytes, "empty", diag);
  ASSERT_TRUE(again) << Messages(diag);
  EXPECT_TRUE(again->pseudoRoot.children.empty());
}
