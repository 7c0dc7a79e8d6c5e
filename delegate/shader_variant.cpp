#include "delegate/shader_variant.h"

namespace hds {

std::vector<std::string> LightVariantDefines(const std::vector<sl::ShadingLight>& lights) {
  std::vector<std::string> defines = {"HDS_LIGHT_COUNT " + std::to_string(lights.size())};
  if (lights.empty()) return defines;
  std::string features = "HDS_LIGHT_FEATURES int[](";
  for (size_t i = 0; i < lights.size(); ++i)
    features += (i ? ", " : "") + std::to_string(sl::hdsLightFeatures(lights[i]));
  defines.push_back(features + ")");
  return defines;
}

std::vector<std::string> ToonVariantDefines(const sl::ToonParams& toon) {
  const bool specular = toon.specularModel != sl::HDS_SPECULAR_NONE;
  return {
      "HDS_DIFFUSE_TONES " + std::to_string(toon.diffuseRamp.count),
      "HDS_DIFFUSE_INTERPOLATION " + std::to_string(toon.diffuseRamp.interpolation),
      "HDS_SPECULAR_TONES " + std::to_string(specular ? toon.specularRamp.count : 0),
      "HDS_SPECULAR_INTERPOLATION " + std::to_string(toon.specularRamp.interpolation),
      "HDS_SPECULAR_MODEL " + std::to_string(toon.specularModel),
      "HDS_LIGHT_COMBINE " + std::to_string(toon.lightCombine),
  };
}

}  // namespace hds
