#pragma once
// The toon look of a surface that is not StylizedToon / StylizedLitSphere: glTF PBR (imported as
// UsdPreviewSurface), UsdPreviewSurface, and MaterialX standard_surface, open_pbr_surface and
// UsdPreviewSurface nodes. Whatever the surface, its base colour (a constant, an image, a primvar
// reader of displayColor, or the prim's displayColor when nothing is authored) tints one default
// ramp, and its roughness sets a specular band (docs/stage-vocabulary.md, "Non-stylized
// materials"), so an imported asset reads as itself, in toon. Its opacity (a constant, an image
// channel, a primvar reader of displayOpacity, or the prim's displayOpacity where the colour is
// its displayColor) cuts it out below an opacityThreshold or blends it (shading/opacity.h).

#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "base/diagnostics.h"
#include "scene/material_network.h"
#include "shading/opacity.h"
#include "shading/toon_material.h"

namespace hds {

// What the toon look takes from a non-stylized surface, whatever its shading model.
struct SurfaceLookInputs {
  glm::vec3 baseColor = glm::vec3(1.0f);    // constant base colour (× base weight)
  std::string baseTexture;                  // resolved image file ("" none), read with st
  glm::vec2 baseStScale = glm::vec2(1.0f);  // read at st × scale + offset
  glm::vec2 baseStOffset = glm::vec2(0.0f);
  bool baseFromDisplayColor = false;  // the prim's displayColor is the base colour
  float roughness = 0.5f;
  float metallic = 0.0f;
  SurfaceOpacity opacity;  // a constant, an image channel or displayOpacity; cutout or blended
};

// The default ramp, tinted by the base colour: shadow, mid and lit tones.
constexpr float kLookShadowTone = 0.3f, kLookMidTone = 0.65f, kLookLitTone = 1.0f;
constexpr float kLookMidThreshold = 0.0f, kLookLitThreshold = 0.45f;  // on L·N

// The one function every non-stylized surface goes through.
ToonMaterial ToonLookOf(const SurfaceLookInputs& surface);

// The look inputs of `surface` when its info:id is one of the non-stylized surfaces above
// (connections looked up in `network`, may be null); nullopt for any other id. Base colour
// connections to nodes it cannot read are warnings naming the shader, once per material.
std::optional<SurfaceLookInputs> ReadSurfaceLookInputs(const ShaderNode& surface,
                                                       const MaterialNetwork* network,
                                                       Diagnostics& diag);

}  // namespace hds
