#pragma once
// How much of a surface covers what lies behind it: UsdPreviewSurface's opacity and
// opacityThreshold (glTF's alphaMode and alpha imported as those), MaterialX standard_surface's
// opacity and open_pbr_surface's geometry_opacity, StylizedToon's opacity. A surface is cut out
// (mask: fragments below the threshold are discarded in every pass) when it has a threshold,
// else blended over what is behind it in the transparent pass (docs/architecture.md).

#include <glm/glm.hpp>
#include <string>

#include "base/diagnostics.h"
#include "scene/material_network.h"

namespace hds {

struct SurfaceOpacity {
  float constant = 1.0f;  // in [0, 1]
  // A texture channel multiplying the constant ("" none), read with st × scale + offset like
  // the base colour: `channel` weighs the texel's r, g, b, a (alpha by default).
  std::string texture;
  glm::vec4 channel = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  glm::vec2 stScale = glm::vec2(1.0f), stOffset = glm::vec2(0.0f);
  bool fromDisplayOpacity = false;  // the prim's displayOpacity multiplies it
  float threshold = 0.0f;           // in [0, 1]; > 0: cutout below it, 0: blended
};

enum class OpacityMode { Opaque, Cutout, Blend };

// How a surface of `opacity` is drawn on a mesh that authors a displayOpacity below 1 or not.
// Only what can make a fragment transparent counts: an opaque constant without a texture (or a
// displayOpacity the mesh lacks) is drawn as today.
inline OpacityMode ModeOf(const SurfaceOpacity& opacity, bool meshHasDisplayOpacity) {
  const bool varies =
      !opacity.texture.empty() || (opacity.fromDisplayOpacity && meshHasDisplayOpacity);
  if (opacity.threshold > 0.0f)
    return varies || opacity.constant < opacity.threshold ? OpacityMode::Cutout
                                                          : OpacityMode::Opaque;
  return varies || opacity.constant < 1.0f ? OpacityMode::Blend : OpacityMode::Opaque;
}

// Input `name` of `node` as an opacity or threshold: a float, or a colour's average (MaterialX's
// color3 opacity). A value outside [0, 1] is clamped, with one warning naming the shader; NaN
// never gets here (ReadMaterial drops it for the fallback).
float ReadUnitInput(const ShaderNode& node, const std::string& name, float fallback,
                    Diagnostics& diag);

}  // namespace hds
