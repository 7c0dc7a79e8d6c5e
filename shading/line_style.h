#pragma once
// A stylized material's ink lines: the inputs:lines:* of a StylizedToon or StylizedLitSphere node
// (docs/stage-vocabulary.md) as the line passes' LineStyle (shading/glsl/hds_lines.glsl), and
// that style as the texels the passes read it from.

#include <glm/glm.hpp>

#include "base/diagnostics.h"
#include "scene/material_network.h"
#include "shading/glsl_cpp.h"

namespace hds {

// Out-of-range values (a negative width, an opacity outside [0, 1], a curve of more than three
// points, unsorted or not finite) are warnings naming the shader prim; the reader keeps what
// it can.
sl::LineStyle ReadLineStyle(const ShaderNode& node, Diagnostics& diag);

// The largest width scale the style's curves can give: how far its lines reach.
float MaxWidthScale(const sl::LineStyle& style);

// The texels of one material's column of the style texture, decoded by
// shading/glsl/pass_line_style.glsl.
constexpr int kLineStyleTexels = 6;
void PackLineStyle(const sl::LineStyle& style, glm::vec4 texels[kLineStyleTexels]);

}  // namespace hds
