#include "shading/toon_material.h"

#include <algorithm>
#include <cmath>

#include "shading/line_style.h"
#include "shading/shader_inputs.h"
#include "shading/surface_look.h"

namespace hds {
namespace {

SpecularModel ReadSpecularModel(const ShaderNode& node, Diagnostics& diag) {
  std::string t = CheckedToken(node, "specularModel", {"blinn", "phong", "none"}, diag);
  return t == "phong"  ? SpecularModel::Phong
         : t == "none" ? SpecularModel::None
                       : SpecularModel::Blinn;
}

RampData ReadRamp(const ShaderNode& node, const std::string& prefix, const RampData& fallback,
                  Diagnostics& diag) {
  RampData ramp;
  const Value* colors = FindInput(node, prefix + ":colors");
  const Value* positions = FindInput(node, prefix + ":positions");
  ramp.colors = colors ? colors->AsVec3Array() : fallback.colors;
  ramp.positions = positions ? positions->AsFloatArray() : fallback.positions;
  if (ramp.colors.size() != ramp.positions.size()) {
    size_t n = std::min(ramp.colors.size(), ramp.positions.size());
    diag.Warning(Where(node),
                 "inputs:" + prefix + ":colors has " + std::to_string(ramp.colors.size()) +
                     " entries but :positions " + std::to_string(ramp.positions.size()) +
                     " (expected one position per color); using the first " + std::to_string(n));
    ramp.colors.resize(n);
    ramp.positions.resize(n);
  }
  if (ramp.colors.size() > HDS_MAX_TONES) {
    diag.Warning(Where(node), "inputs:" + prefix + " has " + std::to_string(ramp.colors.size()) +
                                  " tones; at most " + std::to_string(HDS_MAX_TONES) +
                                  " are rendered");
    ramp.colors.resize(HDS_MAX_TONES);
    ramp.positions.resize(HDS_MAX_TONES);
  }
  for (float p : ramp.positions) {
    if (!std::isfinite(p)) {
      diag.Warning(Where(node), "inputs:" + prefix + ":positions holds a non-finite value");
      break;
    }
  }
  std::string interp =
      CheckedToken(node, prefix + ":interpolation", {"constant", "linear", "smooth"}, diag);
  ramp.interpolation = interp == "linear"   ? RampInterpolation::Linear
                       : interp == "smooth" ? RampInterpolation::Smooth
                                            : RampInterpolation::Constant;
  return ramp;
}

bool AnyNonZero(const std::vector<float>& v) {
  return std::any_of(v.begin(), v.end(), [](float x) { return x != 0.0f; });
}

float At(const std::vector<float>& v, int i) {
  return i < static_cast<int>(v.size()) && std::isfinite(v[i]) ? v[i] : 0.0f;
}

sl::ToneEffects ToShaderEffects(const std::vector<float>& width, const std::vector<float>& height,
                                const std::vector<float>& strength,
                                const std::vector<float>& frequency) {
  sl::ToneEffects e;
  for (int i = 0; i < HDS_MAX_TONES; ++i) {
    e.edgeWidth[i] = At(width, i);
    e.edgeHeight[i] = At(height, i);
    e.detailStrength[i] = At(strength, i);
    e.detailFrequency[i] = At(frequency, i);
  }
  return e;
}

int ToShaderSpecular(SpecularModel m) {
  return m == SpecularModel::Phong  ? sl::HDS_SPECULAR_PHONG
         : m == SpecularModel::None ? sl::HDS_SPECULAR_NONE
                                    : sl::HDS_SPECULAR_BLINN;
}

}  // namespace

bool ToonMaterial::UsesEdgeField() const {
  return AnyNonZero(edgeWidth) || AnyNonZero(edgeSpecularWidth);
}

ToonMaterial ReadToonMaterial(const ShaderNode& node, Diagnostics& diag) {
  ToonMaterial m;
  m.diffuseRamp = ReadRamp(node, "diffuseRamp", m.diffuseRamp, diag);
  m.specularRamp = ReadRamp(node, "specularRamp", m.specularRamp, diag);
  m.specularModel = ReadSpecularModel(node, diag);
  m.lightCombine = CheckedToken(node, "lightCombine", {"max", "add"}, diag) == "add"
                       ? LightCombine::Add
                       : LightCombine::Max;
  m.diffuseColor = Color(node, "diffuseColor", m.diffuseColor);
  m.diffuseTexture = Asset(node, "diffuseTexture");
  m.edgeWidth = FloatArray(node, "edge:width", {});
  m.edgeHeight = FloatArray(node, "edge:height", {});
  m.edgeSpecularWidth = FloatArray(node, "edge:specularWidth", {});
  m.edgeSpecularHeight = FloatArray(node, "edge:specularHeight", {});
  m.edgeThickness = Float(node, "edge:thickness", m.edgeThickness);
  m.detailStrength = FloatArray(node, "detail:strength", {});
  m.detailFrequency = FloatArray(node, "detail:frequency", {});
  m.detailSpecularStrength = FloatArray(node, "detail:specularStrength", {});
  m.detailSpecularFrequency = FloatArray(node, "detail:specularFrequency", {});
  m.detailPrimvar = Token(node, "detail:primvar", m.detailPrimvar);
  m.opacity.constant = ReadUnitInput(node, "opacity", 1.0f, diag);
  m.opacity.threshold = ReadUnitInput(node, "opacityThreshold", 0.0f, diag);
  return m;
}

LitSphereMaterial ReadLitSphereMaterial(const ShaderNode& node, Diagnostics& diag) {
  LitSphereMaterial m;
  m.diffuseMap = Asset(node, "diffuseMap");
  m.specularMap = Asset(node, "specularMap");
  m.specularModel = ReadSpecularModel(node, diag);
  std::string o = CheckedToken(node, "orientation", {"light", "tangent", "view"}, diag);
  m.orientation = o == "tangent" ? LitSphereOrientation::Tangent
                  : o == "view"  ? LitSphereOrientation::View
                                 : LitSphereOrientation::Light;
  m.orientationRoll = Float(node, "orientation:roll", m.orientationRoll);
  if (!std::isfinite(m.orientationRoll)) {
    diag.Warning(Where(node), "inputs:orientation:roll is not finite; using 0");
    m.orientationRoll = 0.0f;
  }
  m.highlightTranslate = Float2(node, "highlight:translate", m.highlightTranslate);
  m.highlightRotate = Float(node, "highlight:rotate", m.highlightRotate);
  m.highlightScale = Float2(node, "highlight:scale", m.highlightScale);
  m.rimStrength = Float(node, "rim:strength", m.rimStrength);
  m.rimSize = Float(node, "rim:size", m.rimSize);
  if (m.rimStrength < -1.0f || m.rimStrength > 1.0f || m.rimSize < 0.0f || m.rimSize > 180.0f) {
    diag.Warning(Where(node),
                 "inputs:rim:strength must lie in [-1, 1] and inputs:rim:size in "
                 "[0, 180] degrees; clamping");
    m.rimStrength = std::clamp(m.rimStrength, -1.0f, 1.0f);
    m.rimSize = std::clamp(m.rimSize, 0.0f, 180.0f);
  }
  m.strokeFile = Asset(node, "stroke:file");
  m.strokeStrength = Float(node, "stroke:strength", m.strokeStrength);
  m.strokeTiling = Float2(node, "stroke:tiling", m.strokeTiling);
  m.strokePrimvar = Token(node, "stroke:primvar", m.strokePrimvar);
  m.edgeWidth = Float(node, "edge:width", m.edgeWidth);
  m.edgeHeight = Float(node, "edge:height", m.edgeHeight);
  m.edgeThickness = Float(node, "edge:thickness", m.edgeThickness);
  if (m.diffuseMap.empty()) {
    diag.Warning(Where(node), "StylizedLitSphere has no inputs:diffuseMap; it renders black");
  }
  return m;
}

StylizedMaterial ReadStylizedMaterial(const MaterialNetwork& network, Diagnostics& diag) {
  StylizedMaterial out;
  auto it = network.nodes.find(network.surfaceShader);
  if (network.surfaceShader.empty() || it == network.nodes.end()) return out;
  const ShaderNode& node = it->second;
  if (node.id == "StylizedLitSphere") {
    out.kind = StylizedMaterialKind::LitSphere;
    out.litSphere = ReadLitSphereMaterial(node, diag);
    out.lines = ReadLineStyle(node, diag);
  } else if (node.id == "StylizedToon") {
    out.kind = StylizedMaterialKind::Toon;
    out.toon = ReadToonMaterial(node, diag);
    out.lines = ReadLineStyle(node, diag);
  } else if (std::optional<SurfaceLookInputs> look = ReadSurfaceLookInputs(node, &network, diag)) {
    out.kind = StylizedMaterialKind::Toon;
    out.toon = ToonLookOf(*look);
  } else {
    out.kind = StylizedMaterialKind::Toon;
    out.toon = ToonLookOf(SurfaceLookInputs{});
    diag.Warning(Where(node), "surface shader info:id \"" + node.id +
                                  "\" is not StylizedToon, StylizedLitSphere, UsdPreviewSurface, "
                                  "standard_surface or open_pbr_surface; rendering the default "
                                  "look");
  }
  return out;
}

sl::Ramp ToShaderRamp(const RampData& ramp) {
  sl::Ramp r;
  int n = std::min<int>(std::min(ramp.colors.size(), ramp.positions.size()), HDS_MAX_TONES);
  for (int i = 0; i < HDS_MAX_TONES; ++i) {
    r.positions[i] = i < n && std::isfinite(ramp.positions[i]) ? ramp.positions[i] : 0.0f;
    r.colors[i] = i < n ? ramp.colors[i] : glm::vec3(0.0f);
  }
  r.count = n;
  r.interpolation = ramp.interpolation == RampInterpolation::Linear   ? sl::HDS_RAMP_LINEAR
                    : ramp.interpolation == RampInterpolation::Smooth ? sl::HDS_RAMP_SMOOTH
                                                                      : sl::HDS_RAMP_CONSTANT;
  return r;
}

sl::ToonParams ToShaderParams(const ToonMaterial& m) {
  sl::ToonParams p;
  p.diffuseRamp = ToShaderRamp(m.diffuseRamp);
  p.specularRamp = ToShaderRamp(m.specularRamp);
  p.specularModel = ToShaderSpecular(m.specularModel);
  p.lightCombine = m.lightCombine == LightCombine::Add ? sl::HDS_COMBINE_ADD : sl::HDS_COMBINE_MAX;
  p.diffuseColor = m.diffuseColor;
  p.diffuseStPlacement = glm::vec4(m.diffuseStScale, m.diffuseStOffset);
  p.diffuseEffects =
      ToShaderEffects(m.edgeWidth, m.edgeHeight, m.detailStrength, m.detailFrequency);
  p.specularEffects = ToShaderEffects(m.edgeSpecularWidth, m.edgeSpecularHeight,
                                      m.detailSpecularStrength, m.detailSpecularFrequency);
  return p;
}

sl::LitSphereParams ToShaderParams(const LitSphereMaterial& m) {
  sl::LitSphereParams p;
  p.specularModel = ToShaderSpecular(m.specularModel);
  p.orientation = m.orientation == LitSphereOrientation::Tangent ? sl::HDS_ORIENT_TANGENT
                  : m.orientation == LitSphereOrientation::View  ? sl::HDS_ORIENT_VIEW
                                                                 : sl::HDS_ORIENT_LIGHT;
  p.lightViewRoll = glm::radians(m.orientationRoll);
  p.highlightTranslate = m.highlightTranslate;
  p.highlightRotate = glm::radians(m.highlightRotate);
  p.highlightScale = m.highlightScale;
  p.rimStrength = m.rimStrength;
  p.rimSize = glm::radians(m.rimSize);
  p.strokeStrength = m.strokeFile.empty() ? 0.0f : m.strokeStrength;
  p.edgeWidth = m.edgeWidth;
  p.edgeHeight = m.edgeHeight;
  return p;
}

}  // namespace hds
