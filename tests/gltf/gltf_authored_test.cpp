// stages/gltf/shade_offset.gltf (written by stages/gltf/make_shade_offset.py): stylized offsets
// from custom attributes, interleaved and normalized accessors, subdivision tags, lights; and
// tests/delegate/opacity/alpha_modes.gltf's alpha modes.

#include <cmath>

#include "tests/gltf/gltf_test_util.h"

namespace hds::test {
namespace {

std::shared_ptr<Layer> LoadShadeOffset() {
  Diagnostics diag;
  std::shared_ptr<Layer> layer =
      ReadGltfLayer(std::string(HDS_SOURCE_DIR) + "/stages/gltf/shade_offset.gltf", diag);
  EXPECT_TRUE(layer) << DiagText(diag);
  EXPECT_TRUE(diag.All().empty()) << DiagText(diag);
  return layer;
}

void ExpectFloats(const std::vector<double>& got, const std::vector<double>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "element " << i;
}

TEST(GltfAuthored, ShadeOffsetMapsToTheStylizedDiffuseOffsetPrimvar) {
  std::shared_ptr<Layer> layer = LoadShadeOffset();
  ASSERT_TRUE(layer);
  const PrimSpec* mesh = PrimAt(*layer, "/ShadeOffset/Quad/OffsetQuad");
  ASSERT_TRUE(mesh);
  const PropertySpec* diffuse = Prop(mesh, "primvars:stylized:diffuseOffset");
  ASSERT_TRUE(diffuse);
  EXPECT_EQ(diffuse->typeName, "float[]");
  EXPECT_EQ(diffuse->metadata.at("interpolation").AsString(), "vertex");
  ExpectFloats(diffuse->defaultValue->numbers(), {-0.5, 0.0, 0.25, 0.5}, 0.0);
  EXPECT_FALSE(Prop(mesh, "primvars:SHADE_OFFSET"));
  // A normalized SHORT attribute decodes to [-1, 1].
  const PropertySpec* specular = Prop(mesh, "primvars:stylized:specularOffset");
  ASSERT_TRUE(specular);
  ExpectFloats(specular->defaultValue->numbers(), {-1.0, 0.0, 16384.0 / 32767.0, 1.0}, 1e-6);
}

TEST(GltfAuthored, InterleavedAttributesAndFlippedTextureCoordinates) {
  std::shared_ptr<Layer> layer = LoadShadeOffset();
  ASSERT_TRUE(layer);
  const PrimSpec* mesh = PrimAt(*layer, "/ShadeOffset/Quad/OffsetQuad");
  ASSERT_TRUE(mesh);
  ExpectFloats(Prop(mesh, "points")->defaultValue->numbers(),
               {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, 0.0);
  ExpectFloats(Prop(mesh, "normals")->defaultValue->numbers(), {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1},
               0.0);
  // Normalized unsigned bytes, RGB to displayColor and A to displayOpacity.
  ExpectFloats(Prop(mesh, "primvars:displayColor")->defaultValue->numbers(),
               {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1}, 0.0);
  ExpectFloats(Prop(mesh, "primvars:displayOpacity")->defaultValue->numbers(),
               {1, 1, 1, 128.0 / 255.0}, 1e-7);
  // st = (u, 1 - v).
  ExpectFloats(Prop(mesh, "primvars:st")->defaultValue->numbers(), {0, 1, 1, 1, 1, 0, 0, 0}, 0.0);
  EXPECT_EQ(Prop(mesh, "faceVertexIndices")->defaultValue->AsIntArray(),
            (std::vector<int>{0, 1, 2, 0, 2, 3}));
}

TEST(GltfAuthored, SubdivisionSchemeComesFromMeshExtras) {
  std::shared_ptr<Layer> layer = LoadShadeOffset();
  ASSERT_TRUE(layer);
  EXPECT_EQ(Prop(PrimAt(*layer, "/ShadeOffset/Quad/OffsetQuad"), "subdivisionScheme")
                ->defaultValue->AsString(),
            "none");
  // "Smooth Quad" is sanitized to a valid identifier.
  const PrimSpec* smooth = PrimAt(*layer, "/ShadeOffset/Smooth_Quad/OffsetQuad");
  ASSERT_TRUE(smooth);
  EXPECT_EQ(Prop(smooth, "subdivisionScheme")->defaultValue->AsString(), "catmullClark");
}

TEST(GltfAuthored, MaterialBindsAPreviewSurfaceWithTheBaseColor) {
  std::shared_ptr<Layer> layer = LoadShadeOffset();
  ASSERT_TRUE(layer);
  const PrimSpec* mesh = PrimAt(*layer, "/ShadeOffset/Quad/OffsetQuad");
  EXPECT_EQ(Prop(mesh, "material:binding")->targets.explicitItems,
            std::vector<std::string>{"/ShadeOffset/Materials/Ramp"});
  EXPECT_EQ(mesh->apiSchemas.prepended, std::vector<std::string>{"MaterialBindingAPI"});
  const PrimSpec* material = PrimAt(*layer, "/ShadeOffset/Materials/Ramp");
  ASSERT_TRUE(material);
  EXPECT_EQ(Prop(material, "outputs:surface")->connections.explicitItems,
            std::vector<std::string>{"/ShadeOffset/Materials/Ramp/PreviewSurface.outputs:surface"});
  const PrimSpec* surface = PrimAt(*layer, "/ShadeOffset/Materials/Ramp/PreviewSurface");
  ASSERT_TRUE(surface);
  EXPECT_EQ(Prop(surface, "info:id")->defaultValue->AsString(), "UsdPreviewSurface");
  ExpectFloats(Prop(surface, "inputs:diffuseColor")->defaultValue->numbers(), {0.8, 0.4, 0.2}, 0.0);
}

TEST(GltfAuthored, AlphaModesBecomeOpacityAndThreshold) {
  // tests/delegate/opacity/alpha_modes.gltf: OPAQUE with an alpha of 0.25, MASK with a texture,
  // BLEND with an alpha of 0.5.
  Diagnostics diag;
  std::shared_ptr<Layer> layer =
      ReadGltfLayer(std::string(HDS_SOURCE_DIR) + "/tests/delegate/opacity/alpha_modes.gltf", diag);
  ASSERT_TRUE(layer) << DiagText(diag);
  EXPECT_TRUE(diag.All().empty()) << DiagText(diag);
  auto surface = [&](const std::string& material) {
    return PrimAt(*layer, "/alpha_modes/Materials/" + material + "/PreviewSurface");
  };
  ASSERT_TRUE(surface("Ground") && surface("Mask") && surface("Blend"));
  EXPECT_EQ(Prop(surface("Ground"), "inputs:opacity")->defaultValue->AsDouble(), 1.0);
  EXPECT_FALSE(Prop(surface("Ground"), "inputs:opacityThreshold"));
  EXPECT_EQ(Prop(surface("Mask"), "inputs:opacityThreshold")->defaultValue->AsDouble(), 0.5);
  EXPECT_EQ(Prop(surface("Mask"), "inputs:opacity")->connections.explicitItems,
            std::vector<std::string>{"/alpha_modes/Materials/Mask/BaseColorTexture.outputs:a"});
  EXPECT_EQ(Prop(surface("Blend"), "inputs:opacity")->defaultValue->AsDouble(), 0.5);
  EXPECT_FALSE(Prop(surface("Blend"), "inputs:opacityThreshold"));
}

TEST(GltfAuthored, DirectionalAndSpotLights) {
  std::shared_ptr<Layer> layer = LoadShadeOffset();
  ASSERT_TRUE(layer);
  const PrimSpec* sun = PrimAt(*layer, "/ShadeOffset/Sun/Sun");
  ASSERT_TRUE(sun);
  EXPECT_EQ(sun->typeName, "DistantLight");
  EXPECT_EQ(Prop(sun, "inputs:intensity")->defaultValue->AsDouble(), 1.0);  // 683 lux / 683
  ExpectFloats(Prop(sun, "inputs:color")->defaultValue->numbers(), {1.0, 0.9, 0.8}, 0.0);
  // The light shines down its node's -Z: the node's orient (-45° about X) is kept.
  const glm::dquat q =
      Prop(PrimAt(*layer, "/ShadeOffset/Sun"), "xformOp:orient")->defaultValue->AsQuat();
  EXPECT_NEAR(glm::angle(q), M_PI / 4, 1e-6);

  const PrimSpec* spot = PrimAt(*layer, "/ShadeOffset/Spot/Spot");
  ASSERT_TRUE(spot);
  EXPECT_EQ(spot->typeName, "SphereLight");
  EXPECT_EQ(spot->apiSchemas.prepended, std::vector<std::string>{"ShapingAPI"});
  EXPECT_NEAR(Prop(spot, "inputs:shaping:cone:angle")->defaultValue->AsDouble(), 0.6 * 180 / M_PI,
              1e-9);
  EXPECT_NEAR(Prop(spot, "inputs:shaping:cone:softness")->defaultValue->AsDouble(),
              (0.6 - 0.2) / 0.6, 1e-9);
  // 10,870 cd: a 200 W Blender lamp, and 400 W is intensity 1.
  EXPECT_NEAR(Prop(spot, "inputs:intensity")->defaultValue->AsDouble(), 0.5, 1e-6);
}

}  // namespace
}  // namespace hds::test
