#pragma once
// The stylized materials as plain parameter structs, read from a UsdShade network
// (scene/material_network.h), and their conversion to the shared shader structs (glsl_cpp.h) the
// GPU uniforms and the CPU reference are filled from.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "scene/material_network.h"
#include "shading/glsl_cpp.h"
#include "shading/opacity.h"

namespace hds {

enum class RampInterpolation { Constant, Linear, Smooth };
enum class SpecularModel { None, Blinn, Phong };
enum class LightCombine { Max, Add };
enum class LitSphereOrientation { Light, Tangent, View };

struct RampData {
  std::vector<float> positions;  // lower threshold δ_i of tone i
  std::vector<glm::vec3> colors;
  RampInterpolation interpolation = RampInterpolation::Constant;
};

// info:id = "StylizedToon" (and UsdPreviewSurface rendered as one). Defaults follow
// schemas/shaders.usda.
struct ToonMaterial {
  RampData diffuseRamp{
      {-1.0f, 0.0f}, {glm::vec3(0.35f), glm::vec3(1.0f)}, RampInterpolation::Constant};
  RampData specularRamp;  // empty: no highlight
  SpecularModel specularModel = SpecularModel::Blinn;
  LightCombine lightCombine = LightCombine::Max;
  glm::vec3 diffuseColor = glm::vec3(1.0f);
  std::string diffuseTexture;  // resolved file path, "" for none (read with primvars:st)
  // The texture is read at st × diffuseStScale + diffuseStOffset (a MaterialX tiledimage's
  // tiling and offset; identity otherwise).
  glm::vec2 diffuseStScale = glm::vec2(1.0f), diffuseStOffset = glm::vec2(0.0f);
  // Per tone, aligned with the ramp positions (missing entries are 0).
  std::vector<float> edgeWidth, edgeHeight;                  // β^w, β^h of the diffuse ramp
  std::vector<float> edgeSpecularWidth, edgeSpecularHeight;  // the same for the highlight ramp
  float edgeThickness = 4.0f;                          // edge field width in pixels at 1080 lines
  std::vector<float> detailStrength, detailFrequency;  // γ^s, γ^f of the diffuse ramp
  // γ^s, γ^f of the highlight ramp (§5.6 waves both ramps' boundaries).
  std::vector<float> detailSpecularStrength, detailSpecularFrequency;
  std::string detailPrimvar = "st";
  bool fromPreviewSurface = false;  // a non-stylized surface's look (shading/surface_look.h)
  bool useDisplayColor = false;     // the prim's displayColor multiplies the diffuse tones
  SurfaceOpacity opacity;           // opaque by default

  bool UsesEdgeField() const;  // any non-zero edge width
};

// info:id = "StylizedLitSphere".
struct LitSphereMaterial {
  std::string diffuseMap;  // resolved file paths ("" none)
  std::string specularMap;
  SpecularModel specularModel = SpecularModel::Blinn;
  LitSphereOrientation orientation = LitSphereOrientation::Light;
  float orientationRoll = 0.0f;  // degrees about L, the `light` orientation's light view
  glm::vec2 highlightTranslate = glm::vec2(0.0f);
  float highlightRotate = 0.0f;  // degrees
  glm::vec2 highlightScale = glm::vec2(1.0f);
  float rimStrength = 0.0f;
  float rimSize = 0.0f;  // degrees
  std::string strokeFile;
  float strokeStrength = 1.0f;
  glm::vec2 strokeTiling = glm::vec2(1.0f);
  std::string strokePrimvar = "st";
  float edgeWidth = 0.0f;
  float edgeHeight = 0.0f;
  float edgeThickness = 4.0f;

  bool UsesEdgeField() const { return edgeWidth != 0.0f; }
};

enum class StylizedMaterialKind { None, Toon, LitSphere };

struct StylizedMaterial {
  StylizedMaterialKind kind = StylizedMaterialKind::None;
  ToonMaterial toon;            // kind == Toon (StylizedToon or a non-stylized surface's look)
  LitSphereMaterial litSphere;  // kind == LitSphere
  sl::LineStyle lines{};        // ink lines (StylizedToon and StylizedLitSphere); types 0: none
};

// The surface shader of `network` as a stylized material: StylizedToon, StylizedLitSphere, or a
// non-stylized surface (UsdPreviewSurface, MaterialX standard_surface / open_pbr_surface) as
// its toon look (shading/surface_look.h). An unknown surface id is a warning and renders with
// the default look; no surface shader gives kind None.
StylizedMaterial ReadStylizedMaterial(const MaterialNetwork& network, Diagnostics& diag);

// Node readers. Malformed inputs (mismatched ramp arrays, more than HDS_MAX_TONES tones, unknown
// tokens) are warnings naming the shader prim; the reader keeps what it can.
ToonMaterial ReadToonMaterial(const ShaderNode& node, Diagnostics& diag);
LitSphereMaterial ReadLitSphereMaterial(const ShaderNode& node, Diagnostics& diag);

// The shared shader structs (arrays padded with 0, at most HDS_MAX_TONES tones, angles in
// radians).
sl::Ramp ToShaderRamp(const RampData& ramp);
sl::ToonParams ToShaderParams(const ToonMaterial& material);
sl::LitSphereParams ToShaderParams(const LitSphereMaterial& material);

}  // namespace hds
