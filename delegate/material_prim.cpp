#include "delegate/material_prim.h"

#include "delegate/shader_variant.h"
#include "delegate/shading_uniforms.h"
#include "shading/line_style.h"
#include "shading/surface_look.h"

namespace hds {

MaterialPrim::MaterialPrim(std::string path) : path_(std::move(path)) {
  // Unbound prims (and any material until synced): the default look tinted by displayColor,
  // as Hydra's fallback preview surface shows it.
  SurfaceLookInputs fallback;
  fallback.baseFromDisplayColor = true;
  fallback.opacity.fromDisplayOpacity = true;
  material_.kind = StylizedMaterialKind::Toon;
  material_.toon = ToonLookOf(fallback);
  toonParams_ = ToShaderParams(material_.toon);
}

void MaterialPrim::Sync(SceneDelegate& delegate, DirtyBits* dirtyBits) {
  *dirtyBits = Dirty::Clean;
  if (path_.empty()) return;
  std::optional<MaterialNetwork> network = delegate.GetMaterialResource(path_);
  if (!network) return;
  material_ = ReadStylizedMaterial(*network, delegate.diagnostics());
  if (material_.kind == StylizedMaterialKind::None) {
    SourceLocation where;
    where.prim = path_;
    delegate.diagnostics().Warning(where,
                                   "material has no surface shader; the toon fallback is used");
    SurfaceLookInputs fallback;
    fallback.baseFromDisplayColor = true;
    fallback.opacity.fromDisplayOpacity = true;
    fallback.opacity.fromDisplayOpacity = true;
    material_.kind = StylizedMaterialKind::Toon;
    material_.toon = ToonLookOf(fallback);
  }
  if (material_.kind == StylizedMaterialKind::Toon) {
    toonParams_ = ToShaderParams(material_.toon);
  } else {
    litSphereParams_ = ToShaderParams(material_.litSphere);
  }
}

const char* MaterialPrim::fragmentShader() const {
  return IsLitSphere() ? "pass_litsphere.frag.glsl" : "pass_toon.frag.glsl";
}

const std::string& MaterialPrim::diffuseTexture() const {
  static const std::string none;
  return IsLitSphere() ? none : material_.toon.diffuseTexture;
}

OpacityMode MaterialPrim::OpacityFor(bool translucentDisplayOpacity) const {
  return IsLitSphere() ? OpacityMode::Opaque
                       : ModeOf(material_.toon.opacity, translucentDisplayOpacity);
}

const SurfaceOpacity& MaterialPrim::opacity() const {
  static const SurfaceOpacity opaque;
  return IsLitSphere() ? opaque : material_.toon.opacity;
}

bool MaterialPrim::usesEdgeField() const {
  return IsLitSphere() ? material_.litSphere.UsesEdgeField() : material_.toon.UsesEdgeField();
}

bool MaterialPrim::usesToneEffects() const {
  if (IsLitSphere()) return false;
  const ToonMaterial& t = material_.toon;
  for (const std::vector<float>* v :
       {&t.edgeWidth, &t.edgeSpecularWidth, &t.detailStrength, &t.detailSpecularStrength})
    for (float x : *v)
      if (x != 0.0f) return true;
  return false;
}

const std::string& MaterialPrim::detailPrimvar() const {
  static const std::string st = "st";
  if (IsLitSphere())
    return material_.litSphere.strokeFile.empty() ? st : material_.litSphere.strokePrimvar;
  const ToonMaterial& t = material_.toon;
  for (const std::vector<float>* v : {&t.detailStrength, &t.detailSpecularStrength})
    for (float x : *v)
      if (x != 0.0f) return t.detailPrimvar;
  return st;
}

float MaterialPrim::EdgeWidthPixels(float imageHeight) const {
  const float thickness =
      IsLitSphere() ? material_.litSphere.edgeThickness : material_.toon.edgeThickness;
  return sl::hdsEdgeWidthPixels(thickness, imageHeight);
}

float MaterialPrim::WidestLinePixels(float imageHeight) const {
  if (!usesLines()) return 0.0f;
  return sl::hdsEdgeWidthPixels(material_.lines.width, imageHeight) *
         MaxWidthScale(material_.lines);
}

std::vector<std::string> MaterialPrim::VariantDefines(
    const std::vector<sl::ShadingLight>& lights) const {
  std::vector<std::string> defines = LightVariantDefines(lights);
  for (std::string& d :
       IsLitSphere() ? LitSphereVariantDefines(litSphereParams_) : ToonVariantDefines(toonParams_))
    defines.push_back(std::move(d));
  // The mesh then carries that primvar as DrawAttribute::DetailSt (RenderIndex::Sync).
  if (detailPrimvar() != "st") defines.push_back("HDS_DETAIL_ST");
  return defines;
}

void MaterialPrim::SetUniforms(const GlProgram& program,
                               const std::vector<sl::ShadingLight>& lights) const {
  SetLightUniforms(program, "uLights", lights);
  if (IsLitSphere()) {
    SetLitSphereUniforms(program, "uLitSphere", litSphereParams_);
    program.SetUniform("uStrokeTiling", material_.litSphere.strokeTiling);
  } else {
    SetToonUniforms(program, "uToon", toonParams_);
  }
}

void MaterialPrim::SetOpacityUniforms(const GlProgram& program) const {
  const SurfaceOpacity& o = opacity();
  program.SetUniform("uOpacity", o.constant);
  program.SetUniform("uOpacityChannel", o.channel);
  program.SetUniform("uOpacityPlacement", glm::vec4(o.stScale, o.stOffset));
  program.SetUniform("uOpacityThreshold", o.threshold);
}

}  // namespace hds
