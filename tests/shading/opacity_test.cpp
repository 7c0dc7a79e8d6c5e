// Opacity as each surface model authors it (shading/opacity.h, ReadSurfaceLookInputs): constants,
// texture channels, primvar readers, thresholds, and the pass each makes a mesh draw in.
#include "shading/opacity.h"

#include <gtest/gtest.h>

#include "shading/surface_look.h"
#include "shading/toon_material.h"

namespace hds {
namespace {

Value Float(double x) { return Value::Number("float", x); }
Value Color(double r, double g, double b) { return Value::Numbers("color3f", {r, g, b}, false); }

// A network of `surface` and the nodes it connects to.
SurfaceOpacity OpacityOf(const ShaderNode& surface, const std::vector<ShaderNode>& others,
                         Diagnostics& diag) {
  MaterialNetwork net;
  net.path = "/Mat";
  net.nodes[surface.path] = surface;
  for (const ShaderNode& n : others) net.nodes[n.path] = n;
  net.surfaceShader = surface.path;
  const StylizedMaterial m = ReadStylizedMaterial(net, diag);
  EXPECT_EQ(m.kind, StylizedMaterialKind::Toon);
  return m.toon.opacity;
}

ShaderNode Surface(const std::string& id) {
  ShaderNode n;
  n.path = "/Mat/Surface";
  n.id = id;
  return n;
}

TEST(Opacity, PreviewSurfaceConstantAndThreshold) {
  ShaderNode s = Surface("UsdPreviewSurface");
  s.inputs["opacity"] = Float(0.4);
  Diagnostics diag;
  SurfaceOpacity o = OpacityOf(s, {}, diag);
  EXPECT_FLOAT_EQ(o.constant, 0.4f);
  EXPECT_EQ(ModeOf(o, false), OpacityMode::Blend);
  s.inputs["opacityThreshold"] = Float(0.5);
  o = OpacityOf(s, {}, diag);
  EXPECT_FLOAT_EQ(o.threshold, 0.5f);
  EXPECT_EQ(ModeOf(o, false), OpacityMode::Cutout);  // 0.4 < 0.5: everything is cut away
  s.inputs["opacity"] = Float(0.6);
  EXPECT_EQ(ModeOf(OpacityOf(s, {}, diag), false), OpacityMode::Opaque);
  EXPECT_TRUE(diag.All().empty());
}

TEST(Opacity, TextureAlphaTimesItsScaleAndTheChannelRead) {
  ShaderNode s = Surface("UsdPreviewSurface");
  s.connections["opacity"] = "/Mat/Tex.outputs:a";
  s.inputs["opacityThreshold"] = Float(0.5);
  ShaderNode tex;
  tex.path = "/Mat/Tex";
  tex.id = "UsdUVTexture";
  tex.resolvedAssets["file"] = "/t/leaf.png";
  tex.inputs["scale"] = Value::Numbers("float4", {1, 1, 1, 0.8}, false);  // glTF's alpha factor
  Diagnostics diag;
  SurfaceOpacity o = OpacityOf(s, {tex}, diag);
  EXPECT_EQ(o.texture, "/t/leaf.png");
  EXPECT_EQ(o.channel, glm::vec4(0, 0, 0, 1));
  EXPECT_FLOAT_EQ(o.constant, 0.8f);
  EXPECT_EQ(ModeOf(o, false), OpacityMode::Cutout);
  s.connections["opacity"] = "/Mat/Tex.outputs:g";
  o = OpacityOf(s, {tex}, diag);
  EXPECT_EQ(o.channel, glm::vec4(0, 1, 0, 0));
  EXPECT_FLOAT_EQ(o.constant, 1.0f);
  EXPECT_TRUE(diag.All().empty());
}

TEST(Opacity, DisplayOpacityWhereTheColourIsDisplayColor) {
  ShaderNode s = Surface("UsdPreviewSurface");
  s.inputs["opacity"] = Float(1);
  s.fallbackInputs.insert("opacity");
  s.inputs["diffuseColor"] = Color(0.18, 0.18, 0.18);
  s.fallbackInputs.insert("diffuseColor");
  Diagnostics diag;
  SurfaceOpacity o = OpacityOf(s, {}, diag);
  EXPECT_TRUE(o.fromDisplayOpacity);
  EXPECT_EQ(ModeOf(o, false), OpacityMode::Opaque);  // the mesh has no displayOpacity below 1
  EXPECT_EQ(ModeOf(o, true), OpacityMode::Blend);
  // An authored colour: the prim's displayOpacity is not read.
  s.inputs["diffuseColor"] = Color(1, 0, 0);
  s.fallbackInputs.erase("diffuseColor");
  EXPECT_FALSE(OpacityOf(s, {}, diag).fromDisplayOpacity);
  // A primvar reader of displayOpacity.
  ShaderNode reader;
  reader.path = "/Mat/Reader";
  reader.id = "UsdPrimvarReader_float";
  reader.inputs["varname"] = Value::Text("token", "displayOpacity");
  s.connections["opacity"] = "/Mat/Reader.outputs:result";
  EXPECT_TRUE(OpacityOf(s, {reader}, diag).fromDisplayOpacity);
  EXPECT_TRUE(diag.All().empty());
  reader.inputs["varname"] = Value::Text("token", "alpha");
  o = OpacityOf(s, {reader}, diag);
  EXPECT_FALSE(o.fromDisplayOpacity);
  EXPECT_EQ(ModeOf(o, true), OpacityMode::Opaque);
  ASSERT_EQ(diag.Warnings().size(), 1u);
  EXPECT_NE(diag.Warnings()[0].message.find("'alpha'"), std::string::npos);
}

TEST(Opacity, MaterialXStandardSurfaceAveragesItsColourOpenPbrReadsGeometryOpacity) {
  ShaderNode standard = Surface("ND_standard_surface_surfaceshader");
  standard.inputs["opacity"] = Color(0.2, 0.5, 0.8);
  Diagnostics diag;
  SurfaceOpacity o = OpacityOf(standard, {}, diag);
  EXPECT_FLOAT_EQ(o.constant, 0.5f);
  EXPECT_EQ(o.threshold, 0.0f);
  EXPECT_EQ(ModeOf(o, false), OpacityMode::Blend);

  ShaderNode image;
  image.path = "/Mat/NG/mask";
  image.id = "ND_image_float";
  image.resolvedAssets["file"] = "/t/mask.png";
  ShaderNode openPbr = Surface("ND_open_pbr_surface_surfaceshader");
  openPbr.inputs["geometry_opacity"] = Float(0.3);
  EXPECT_FLOAT_EQ(OpacityOf(openPbr, {}, diag).constant, 0.3f);
  openPbr.connections["geometry_opacity"] = "/Mat/NG/mask.outputs:out";
  o = OpacityOf(openPbr, {image}, diag);
  EXPECT_EQ(o.texture, "/t/mask.png");
  EXPECT_EQ(o.channel, glm::vec4(1, 0, 0, 0));
  EXPECT_FLOAT_EQ(o.constant, 1.0f);
  EXPECT_TRUE(diag.All().empty());
}

TEST(Opacity, StylizedToonTakesAnOpacityAndThreshold) {
  ShaderNode toon = Surface("StylizedToon");
  toon.inputs["opacity"] = Float(0.25);
  toon.inputs["opacityThreshold"] = Float(0.1);
  Diagnostics diag;
  const SurfaceOpacity o = OpacityOf(toon, {}, diag);
  EXPECT_FLOAT_EQ(o.constant, 0.25f);
  EXPECT_EQ(ModeOf(o, false), OpacityMode::Opaque);  // 0.25 passes the threshold everywhere
}

TEST(Opacity, OutOfRangeValuesClampWithOneWarningEach) {
  ShaderNode s = Surface("UsdPreviewSurface");
  s.inputs["opacity"] = Float(1.5);
  s.inputs["opacityThreshold"] = Float(-1);
  Diagnostics diag;
  const SurfaceOpacity o = OpacityOf(s, {}, diag);
  EXPECT_EQ(o.constant, 1.0f);
  EXPECT_EQ(o.threshold, 0.0f);
  EXPECT_EQ(ModeOf(o, false), OpacityMode::Opaque);
  ASSERT_EQ(diag.Warnings().size(), 2u);
  EXPECT_NE(diag.Warnings()[0].message.find("clamped"), std::string::npos);
}

TEST(Opacity, OverMixesByTheOpacity) {
  const glm::vec3 c = sl::hdsOver(glm::vec3(1, 0, 0), 0.25f, glm::vec3(0, 0, 1));
  EXPECT_FLOAT_EQ(c.r, 0.25f);
  EXPECT_FLOAT_EQ(c.b, 0.75f);
  EXPECT_FLOAT_EQ(sl::hdsOpacity(0.5f, glm::vec4(1, 1, 1, 0.5f), glm::vec4(0, 0, 0, 1), 0.5f),
                  0.125f);
  EXPECT_TRUE(sl::hdsCutAway(0.49f, 0.5f));
  EXPECT_FALSE(sl::hdsCutAway(0.5f, 0.5f));
}

}  // namespace
}  // namespace hds
