// The toon look of non-stylized surfaces, on pixels: a UsdPreviewSurface, a MaterialX
// standard_surface, a textured surface, a primvar reader of displayColor and an unbound prim all
// show the default ramp's shadow, mid and lit tones tinted by their base colour, with a specular
// band set by roughness (none when fully rough).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "look_test_util.h"
#include "tools/image_writer.h"

namespace hds::test {
namespace {

using namespace look;

std::string Material(const std::string& name, const std::string& shaders) {
  return "def Material \"" + name + "\" {\n  token outputs:surface.connect = </World/Looks/" +
         name + "/Surface.outputs:surface>\n" + shaders + "}\n";
}

const char* kBound = "  rel material:binding = </World/Looks/Look>\n";

TEST(SurfaceLook, PreviewSurfaceShowsThreeTonesAndABandFromRoughness) {
  const std::string look = Material(
      "Look",
      "  def Shader \"Surface\" {\n    uniform token info:id = \"UsdPreviewSurface\"\n"
      "    color3f inputs:diffuseColor = (0.8, 0.3, 0.1)\n    float inputs:roughness = 0.25\n"
      "    token outputs:surface\n  }\n");
  ExpectLook(Render(SphereStage(kBound, look)), glm::vec3(0.8f, 0.3f, 0.1f), 0.25f, true);
}

TEST(SurfaceLook, FullyRoughSurfaceHasNoBand) {
  const std::string look =
      Material("Look",
               "  def Shader \"Surface\" {\n    uniform token info:id = \"UsdPreviewSurface\"\n"
               "    color3f inputs:diffuseColor = (0.2, 0.5, 0.7)\n    float inputs:roughness = 1\n"
               "    token outputs:surface\n  }\n");
  ExpectLook(Render(SphereStage(kBound, look)), glm::vec3(0.2f, 0.5f, 0.7f), 1.0f, false);
}

TEST(SurfaceLook, StandardSurfaceBaseColorTimesBase) {
  const std::string look =
      Material("Look",
               "  def Shader \"Surface\" {\n"
               "    uniform token info:id = \"ND_standard_surface_surfaceshader\"\n"
               "    color3f inputs:base_color = (0.4, 0.8, 0.6)\n    float inputs:base = 0.5\n"
               "    float inputs:specular_roughness = 0.4\n    token outputs:surface\n  }\n");
  ExpectLook(Render(SphereStage(kBound, look)), glm::vec3(0.2f, 0.4f, 0.3f), 0.4f, true);
}

TEST(SurfaceLook, UnboundPrimAndDisplayColorReaderTintByDisplayColor) {
  const std::string displayColor = "  color3f[] primvars:displayColor = [(0.9, 0.6, 0.2)]\n";
  // Unbound: Hydra's fallback, a default preview surface (roughness 0.5) showing displayColor.
  ExpectLook(Render(SphereStage(displayColor, "")), glm::vec3(0.9f, 0.6f, 0.2f), 0.5f, true);
  const std::string reader = Material(
      "Look",
      "  def Shader \"Surface\" {\n    uniform token info:id = \"UsdPreviewSurface\"\n"
      "    color3f inputs:diffuseColor.connect = </World/Looks/Look/Color.outputs:result>\n"
      "    float inputs:roughness = 0.3\n    token outputs:surface\n  }\n"
      "  def Shader \"Color\" {\n    uniform token info:id = \"UsdPrimvarReader_float3\"\n"
      "    token inputs:varname = \"displayColor\"\n    float3 outputs:result\n  }\n");
  ExpectLook(Render(SphereStage(displayColor + kBound, reader)), glm::vec3(0.9f, 0.6f, 0.2f), 0.3f,
             true);
}

TEST(SurfaceLook, TextureIsTheBaseColor) {
  // A one-colour texture: sRGB 255/0 are linear 1/0, so the tones are exact.
  const std::string file =
      (std::filesystem::temp_directory_path() / ("hds_look_" + std::to_string(::getpid()) + ".png"))
          .string();
  ImageLayers image;
  image.width = image.height = 4;
  ImageLayer color;
  color.name = "color";
  color.channels = {"R", "G", "B", "A"};
  for (int i = 0; i < 16; ++i) color.values.insert(color.values.end(), {0.0f, 1.0f, 1.0f, 1.0f});
  image.layers.push_back(color);
  std::string error;
  ASSERT_TRUE(WriteImage(file, image, &error)) << error;
  const std::string look =
      Material("Look",
               "  def Shader \"Surface\" {\n    uniform token info:id = \"UsdPreviewSurface\"\n"
               "    color3f inputs:diffuseColor.connect = </World/Looks/Look/Tex.outputs:rgb>\n"
               "    float inputs:roughness = 0.5\n    token outputs:surface\n  }\n"
               "  def Shader \"Tex\" {\n    uniform token info:id = \"UsdUVTexture\"\n"
               "    asset inputs:file = @" +
                   file + "@\n    float3 outputs:rgb\n  }\n");
  const std::string st =
      "  texCoord2f[] primvars:st = [(0.5, 0.5)] (\n    interpolation = \"constant\"\n  )\n";
  ExpectLook(Render(SphereStage(st + kBound, look)), glm::vec3(0.0f, 1.0f, 1.0f), 0.5f, true);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace hds::test
