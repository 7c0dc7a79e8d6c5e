#pragma once
// The material sprim: the bound UsdShade network read as a stylized material (StylizedToon,
// StylizedLitSphere, or UsdPreviewSurface rendered as toon), holding what the shaders need.
// The path "" is the fallback for unbound prims and unknown materials.

#include <string>
#include <vector>

#include "delegate/dirty_bits.h"
#include "delegate/gl_program.h"
#include "delegate/scene_delegate.h"
#include "shading/toon_material.h"

namespace hds {

class MaterialPrim {
 public:
  explicit MaterialPrim(std::string path);

  void Sync(SceneDelegate& delegate, DirtyBits* dirtyBits);

  const std::string& path() const { return path_; }
  const StylizedMaterial& material() const { return material_; }
  bool IsLitSphere() const { return material_.kind == StylizedMaterialKind::LitSphere; }
  // The fragment program of the shading pass (a file of the GLSL library).
  const char* fragmentShader() const;
  // Unbound prims and non-stylized surfaces without an authored base colour (or one read from
  // displayColor) show their displayColor.
  bool useDisplayColor() const { return !IsLitSphere() && material_.toon.useDisplayColor; }
  const std::string& diffuseTexture() const;
  bool usesEdgeField() const;
  // How a mesh draws this material (shading/opacity.h), given whether it authors a
  // displayOpacity below 1; lit spheres are opaque.
  OpacityMode OpacityFor(bool translucentDisplayOpacity) const;
  const SurfaceOpacity& opacity() const;
  // Per-tone edge or detail threshold offsets (Eq. 5.8) are authored.
  bool usesToneEffects() const;
  // The primvar whose UV set detail lighting (inputs:detail:primvar) or the strokes
  // (inputs:stroke:primvar) read; "st" also when the material reads neither.
  const std::string& detailPrimvar() const;
  // The edge field width in pixels for an image `imageHeight` lines high.
  float EdgeWidthPixels(float imageHeight) const;
  // Ink lines (shading/line_style.h); usesLines: any line type is drawn.
  const sl::LineStyle& lineStyle() const { return material_.lines; }
  bool usesLines() const { return material_.lines.types != 0; }
  // The widest line this material can draw, in pixels for an image `imageHeight` lines high.
  float WidestLinePixels(float imageHeight) const;

  // The #defines of this material's shading program for `lights` (delegate/shader_variant.h).
  std::vector<std::string> VariantDefines(const std::vector<sl::ShadingLight>& lights) const;

  // Material and light uniforms of the shading program.
  void SetUniforms(const GlProgram& program, const std::vector<sl::ShadingLight>& lights) const;
  // pass_opacity.glsl's uniforms (the opacity variants of the shading and g-buffer programs).
  void SetOpacityUniforms(const GlProgram& program) const;

 private:
  std::string path_;
  StylizedMaterial material_;
  sl::ToonParams toonParams_{};
  sl::LitSphereParams litSphereParams_{};
};

}  // namespace hds
