#pragma once
// USD text pieces the delegate tests assemble stages from.

#include <string>

namespace hds::test {

// A StylizedToon material at `path` with a two-tone constant ramp (dark below L·N = 0).
inline std::string TwoToneMaterial(const std::string& name, const std::string& extraInputs = "") {
  return "def Material \"" + name +
         "\" {\n"
         "  token outputs:surface.connect = </World/Looks/" +
         name +
         "/Shader.outputs:surface>\n"
         "  def Shader \"Shader\" {\n"
         "    uniform token info:id = \"StylizedToon\"\n"
         "    color3f[] inputs:diffuseRamp:colors = [(0.1, 0.1, 0.2), (0.9, 0.8, 0.7)]\n"
         "    float[] inputs:diffuseRamp:positions = [-1, 0]\n"
         "    token inputs:specularModel = \"none\"\n" +
         extraInputs +
         "    token outputs:surface\n"
         "  }\n"
         "}\n";
}

const glm::vec3 kDarkTone(0.1f, 0.1f, 0.2f);
const glm::vec3 kLightTone(0.9f, 0.8f, 0.7f);

// An orthographic camera on +Z looking at the origin, `width` scene units wide and high.
inline std::string OrthoCamera(double width) {
  const std::string aperture = std::to_string(width * 10.0);
  return "def Camera \"Cam\" {\n"
         "  token projection = \"orthographic\"\n"
         "  float horizontalAperture = " +
         aperture +
         "\n"
         "  float verticalAperture = " +
         aperture +
         "\n"
         "  float2 clippingRange = (0.1, 100)\n"
         "  double3 xformOp:translate = (0, 0, 5)\n"
         "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n"
         "}\n";
}

}  // namespace hds::test
