#include "delegate/shading_uniforms.h"

#include <glm/gtc/constants.hpp>

namespace hds {

void SetRampUniforms(const GlProgram& p, const std::string& name, const sl::Ramp& ramp) {
  p.SetUniform(name + ".positions",
               std::vector<float>(ramp.positions, ramp.positions + HDS_MAX_TONES));
  p.SetUniform(name + ".colors", std::vector<glm::vec3>(ramp.colors, ramp.colors + HDS_MAX_TONES));
  p.SetUniform(name + ".count", ramp.count);
  p.SetUniform(name + ".interpolation", ramp.interpolation);
}

void SetToneEffectsUniforms(const GlProgram& p, const std::string& name, const sl::ToneEffects& e) {
  auto array = [](const float* v) { return std::vector<float>(v, v + HDS_MAX_TONES); };
  p.SetUniform(name + ".edgeWidth", array(e.edgeWidth));
  p.SetUniform(name + ".edgeHeight", array(e.edgeHeight));
  p.SetUniform(name + ".detailStrength", array(e.detailStrength));
  p.SetUniform(name + ".detailFrequency", array(e.detailFrequency));
}

void SetToonUniforms(const GlProgram& p, const std::string& name, const sl::ToonParams& toon) {
  SetRampUniforms(p, name + ".diffuseRamp", toon.diffuseRamp);
  SetRampUniforms(p, name + ".specularRamp", toon.specularRamp);
  p.SetUniform(name + ".specularModel", toon.specularModel);
  p.SetUniform(name + ".lightCombine", toon.lightCombine);
  p.SetUniform(name + ".diffuseColor", toon.diffuseColor);
  p.SetUniform(name + ".diffuseStPlacement", toon.diffuseStPlacement);
  SetToneEffectsUniforms(p, name + ".diffuseEffects", toon.diffuseEffects);
  SetToneEffectsUniforms(p, name + ".specularEffects", toon.specularEffects);
}

void SetLitSphereUniforms(const GlProgram& p, const std::string& name,
                          const sl::LitSphereParams& ls) {
  p.SetUniform(name + ".specularModel", ls.specularModel);
  p.SetUniform(name + ".orientation", ls.orientation);
  p.SetUniform(name + ".lightViewRoll", ls.lightViewRoll);
  p.SetUniform(name + ".highlightTranslate", ls.highlightTranslate);
  p.SetUniform(name + ".highlightRotate", ls.highlightRotate);
  p.SetUniform(name + ".highlightScale", ls.highlightScale);
  p.SetUniform(name + ".rimStrength", ls.rimStrength);
  p.SetUniform(name + ".rimSize", ls.rimSize);
  p.SetUniform(name + ".strokeStrength", ls.strokeStrength);
  p.SetUniform(name + ".edgeWidth", ls.edgeWidth);
  p.SetUniform(name + ".edgeHeight", ls.edgeHeight);
}

void SetLightUniforms(const GlProgram& p, const std::string& arrayName,
                      const std::vector<sl::ShadingLight>& lights) {
  for (size_t i = 0; i < lights.size(); ++i) {
    const sl::ShadingLight& l = lights[i];
    const std::string n = arrayName + "[" + std::to_string(i) + "]";
    p.SetUniform(n + ".type", l.type);
    p.SetUniform(n + ".position", l.position);
    p.SetUniform(n + ".du", l.du);
    p.SetUniform(n + ".dv", l.dv);
    p.SetUniform(n + ".dw", l.dw);
    p.SetUniform(n + ".radiance", l.radiance);
    p.SetUniform(n + ".hasCone", l.hasCone);
    p.SetUniform(n + ".coneAngle", l.coneAngle);
    p.SetUniform(n + ".coneSoftness", l.coneSoftness);
    p.SetUniform(n + ".straightAmount", l.straightAmount);
    p.SetUniform(n + ".straightR1", l.straightR1);
    p.SetUniform(n + ".straightR2", l.straightR2);
    p.SetUniform(n + ".straightAutoOrient", l.straightAutoOrient);
  }
}

}  // namespace hds
