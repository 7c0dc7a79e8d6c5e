// Reading StylizedToon / StylizedLitSphere / UsdPreviewSurface nodes into parameter structs.
#include "shading/toon_material.h"

#include <gtest/gtest.h>

#include "tests/shading/test_util.h"

namespace hds {
namespace {

Value Floats(std::vector<double> v) { return Value::Numbers("float", v, true); }
Value Colors(std::vector<double> v) { return Value::Numbers("color3f", v, true); }
Value Tok(const std::string& s) { return Value::Text("token", s); }

TEST(ToonMaterial, ReadsRampsAndEffectsByInputName) {
  ShaderNode n;
  n.path = "/Mat/Toon";
  n.id = "StylizedToon";
  n.inputs["diffuseRamp:colors"] = Colors({0.1, 0.1, 0.1, 0.5, 0.5, 0.5, 1, 1, 1});
  n.inputs["diffuseRamp:positions"] = Floats({-1, 0, 0.6});
  n.inputs["diffuseRamp:interpolation"] = Tok("smooth");
  n.inputs["specularRamp:colors"] = Colors({0, 0, 0, 1, 1, 1});
  n.inputs["specularRamp:positions"] = Floats({-1, 0.9});
  n.inputs["specularModel"] = Tok("phong");
  n.inputs["lightCombine"] = Tok("add");
  n.inputs["diffuseColor"] = Value::Numbers("color3f", {1, 0.5, 0.25}, false);
  n.inputs["edge:width"] = Floats({0, 0.3});
  n.inputs["edge:height"] = Floats({0, 0.5});
  n.inputs["detail:strength"] = Floats({0, 0.1, 0.2});
  n.inputs["detail:frequency"] = Floats({0, 30, 40});
  n.inputs["detail:specularStrength"] = Floats({0, 0.15});
  n.inputs["detail:specularFrequency"] = Floats({0, 25});
  n.resolvedAssets["diffuseTexture"] = "/abs/wood.png";
  Diagnostics diag;
  ToonMaterial m = ReadToonMaterial(n, diag);
  EXPECT_TRUE(diag.All().empty());
  ASSERT_EQ(m.diffuseRamp.colors.size(), 3u);
  EXPECT_EQ(m.diffuseRamp.positions[2], 0.6f);
  EXPECT_EQ(m.diffuseRamp.interpolation, RampInterpolation::Smooth);
  EXPECT_EQ(m.specularModel, SpecularModel::Phong);
  EXPECT_EQ(m.lightCombine, LightCombine::Add);
  EXPECT_EQ(m.diffuseTexture, "/abs/wood.png");
  EXPECT_TRUE(m.UsesEdgeField());
  sl::ToonParams p = ToShaderParams(m);
  EXPECT_EQ(p.diffuseRamp.count, 3);
  EXPECT_EQ(p.diffuseRamp.interpolation, sl::HDS_RAMP_SMOOTH);
  EXPECT_EQ(p.specularModel, sl::HDS_SPECULAR_PHONG);
  EXPECT_EQ(p.lightCombine, sl::HDS_COMBINE_ADD);
  EXPECT_FLOAT_EQ(p.diffuseEffects.edgeWidth[1], 0.3f);
  EXPECT_EQ(p.diffuseEffects.edgeWidth[2], 0.0f);  // missing entries are 0
  EXPECT_FLOAT_EQ(p.diffuseEffects.detailFrequency[2], 40.0f);
  // The highlight ramp's own detail inputs reach its tones (§5.6 on both ramps).
  EXPECT_FLOAT_EQ(p.specularEffects.detailStrength[1], 0.15f);
  EXPECT_FLOAT_EQ(p.specularEffects.detailFrequency[1], 25.0f);
  EXPECT_EQ(p.specularEffects.detailStrength[0], 0.0f);
  EXPECT_EQ(p.diffuseColor, glm::vec3(1, 0.5f, 0.25f));
}

TEST(ToonMaterial, MismatchedRampAndUnknownTokensWarnAndKeepWhatTheyCan) {
  ShaderNode n;
  n.path = "/Mat/Bad";
  n.id = "StylizedToon";
  n.inputs["diffuseRamp:colors"] = Colors({0.1, 0.1, 0.1, 1, 1, 1});
  n.inputs["diffuseRamp:positions"] = Floats({-1, 0, 0.5});
  n.inputs["specularModel"] = Tok("cook-torrance");
  Diagnostics diag;
  ToonMaterial m = ReadToonMaterial(n, diag);
  EXPECT_EQ(m.diffuseRamp.colors.size(), 2u);
  EXPECT_EQ(m.diffuseRamp.positions.size(), 2u);
  EXPECT_EQ(m.specularModel, SpecularModel::Blinn);
  ASSERT_EQ(diag.Warnings().size(), 2u);
  EXPECT_EQ(diag.Warnings()[0].where.prim, "/Mat/Bad");
  EXPECT_NE(diag.Warnings()[1].message.find("cook-torrance"), std::string::npos);
}

TEST(ToonMaterial, MoreThanMaxTonesAreTruncatedWithAWarning) {
  ShaderNode n;
  n.path = "/Mat/Many";
  std::vector<double> colors, positions;
  for (int i = 0; i < 10; ++i) {
    colors.insert(colors.end(), {i / 10.0, i / 10.0, i / 10.0});
    positions.push_back(-1 + 0.2 * i);
  }
  n.inputs["diffuseRamp:colors"] = Colors(colors);
  n.inputs["diffuseRamp:positions"] = Floats(positions);
  Diagnostics diag;
  ToonMaterial m = ReadToonMaterial(n, diag);
  EXPECT_EQ(m.diffuseRamp.colors.size(), static_cast<size_t>(HDS_MAX_TONES));
  EXPECT_EQ(diag.Warnings().size(), 1u);
}

TEST(ToonMaterial, PreviewSurfaceBecomesTheTintedDefaultLook) {
  MaterialNetwork net;
  net.path = "/Looks/Wood";
  ShaderNode ps;
  ps.path = "/Looks/Wood/PBR";
  ps.id = "UsdPreviewSurface";
  ps.inputs["diffuseColor"] = Value::Numbers("color3f", {0.8, 0.4, 0.2}, false);
  net.nodes[ps.path] = ps;
  net.surfaceShader = ps.path;
  Diagnostics diag;
  StylizedMaterial sm = ReadStylizedMaterial(net, diag);
  ASSERT_EQ(sm.kind, StylizedMaterialKind::Toon);
  EXPECT_TRUE(sm.toon.fromPreviewSurface);
  EXPECT_EQ(sm.toon.diffuseRamp.colors.size(), 3u);  // shadow, mid, lit
  EXPECT_EQ(sm.toon.diffuseColor, glm::vec3(0.8f, 0.4f, 0.2f));
  EXPECT_FALSE(sm.toon.useDisplayColor);
  EXPECT_EQ(sm.toon.specularModel, SpecularModel::Blinn);  // roughness 0.5: a band
  EXPECT_EQ(sm.toon.specularRamp.colors.size(), 2u);
  // A connected UsdUVTexture supplies the texture file.
  ShaderNode tex;
  tex.path = "/Looks/Wood/Tex";
  tex.id = "UsdUVTexture";
  tex.resolvedAssets["file"] = "/abs/wood.png";
  net.nodes[tex.path] = tex;
  net.nodes[ps.path].connections["diffuseColor"] = "/Looks/Wood/Tex.outputs:rgb";
  sm = ReadStylizedMaterial(net, diag);
  EXPECT_EQ(sm.toon.diffuseTexture, "/abs/wood.png");
  EXPECT_TRUE(diag.All().empty());
}

TEST(ToonMaterial, LitSphereInputsAndUnknownSurface) {
  ShaderNode n;
  n.path = "/Mat/LS";
  n.id = "StylizedLitSphere";
  n.resolvedAssets["diffuseMap"] = "/maps/d.png";
  n.resolvedAssets["specularMap"] = "/maps/s.png";
  n.resolvedAssets["stroke:file"] = "/maps/h.png";
  n.inputs["orientation"] = Tok("tangent");
  n.inputs["highlight:rotate"] = Value::Number("float", 90);
  n.inputs["highlight:scale"] = Value::Numbers("float2", {0.5, 2}, false);
  n.inputs["rim:strength"] = Value::Number("float", 0.5);
  n.inputs["rim:size"] = Value::Number("float", 45);
  n.inputs["orientation:roll"] = Value::Number("float", -30);
  Diagnostics diag;
  LitSphereMaterial m = ReadLitSphereMaterial(n, diag);
  EXPECT_TRUE(diag.All().empty());
  EXPECT_EQ(m.orientation, LitSphereOrientation::Tangent);
  EXPECT_EQ(m.strokeFile, "/maps/h.png");
  sl::LitSphereParams p = ToShaderParams(m);
  EXPECT_NEAR(p.highlightRotate, sl::HDS_PI / 2, 1e-6f);
  EXPECT_NEAR(p.rimSize, sl::HDS_PI / 4, 1e-6f);
  EXPECT_NEAR(p.lightViewRoll, -sl::HDS_PI / 6, 1e-6f);
  EXPECT_EQ(p.highlightScale, glm::vec2(0.5f, 2.0f));
  EXPECT_EQ(p.orientation, sl::HDS_ORIENT_TANGENT);
  EXPECT_EQ(p.strokeStrength, 1.0f);

  MaterialNetwork net;
  ShaderNode other;
  other.path = "/Mat/X";
  other.id = "MyCustomShader";
  net.nodes[other.path] = other;
  net.surfaceShader = other.path;
  StylizedMaterial sm = ReadStylizedMaterial(net, diag);
  EXPECT_EQ(sm.kind, StylizedMaterialKind::Toon);
  ASSERT_EQ(diag.Warnings().size(), 1u);
  EXPECT_NE(diag.Warnings()[0].message.find("MyCustomShader"), std::string::npos);
}

}  // namespace
}  // namespace hds
