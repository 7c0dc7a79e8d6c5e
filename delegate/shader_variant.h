#pragma once
// The compile-time shape of a shading program: #defines that say how many lights there are and
// which code paths each needs (cone, point light, straight lighting), and the tone counts and
// interpolations of the material's ramps. llvmpipe runs both sides of every branch and cannot
// unroll loops over uniform counts, so a generic program pays for every feature on every
// pixel; a program compiled for the frame's facts runs only the code its pixels reach. The
// uniforms still carry every value, so the result is the generic formula's.

#include <string>
#include <vector>

#include "shading/glsl_cpp.h"

namespace hds {

// HDS_LIGHT_COUNT and HDS_LIGHT_FEATURES (an int[] of sl::hdsLightFeatures per light).
std::vector<std::string> LightVariantDefines(const std::vector<sl::ShadingLight>& lights);

// HDS_DIFFUSE_TONES / _INTERPOLATION, HDS_SPECULAR_TONES / _INTERPOLATION (0 tones when the
// specular model is none), HDS_SPECULAR_MODEL, HDS_LIGHT_COMBINE.
std::vector<std::string> ToonVariantDefines(const sl::ToonParams& toon);

}  // namespace hds
