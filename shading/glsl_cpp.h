#pragma once
// The shared shading functions of shading/glsl/*.glsl compiled as C++ (with GLM), for the CPU
// reference evaluator and the tests. The same text is included into the GPU shaders through
// hds::GlslSource() (glsl_library.h).
//
// Everything lands in namespace hds::sl. HDS_FN (empty in GLSL) makes every shared function
// `inline`, so the header can be included into several translation units.

#include <glm/glm.hpp>

namespace hds {
namespace sl {

using glm::mat3;
using glm::vec2;
using glm::vec3;
using glm::vec4;

using glm::abs;
using glm::acos;
using glm::atan;
using glm::clamp;
using glm::cos;
using glm::cross;
using glm::dot;
using glm::exp2;
using glm::floor;
using glm::fract;
using glm::inversesqrt;
using glm::length;
using glm::max;
using glm::min;
using glm::mix;
using glm::normalize;
using glm::pow;
using glm::reflect;
using glm::sign;
using glm::sin;
using glm::smoothstep;
using glm::sqrt;
using glm::step;

#define HDS_FN inline
#include "shading/glsl/hds_edge.glsl"
#include "shading/glsl/hds_lighting.glsl"
#include "shading/glsl/hds_lines.glsl"
#include "shading/glsl/hds_litsphere.glsl"
#include "shading/glsl/hds_math.glsl"
#include "shading/glsl/hds_opacity.glsl"
#include "shading/glsl/hds_ramp.glsl"
#include "shading/glsl/hds_straight.glsl"
#include "shading/glsl/hds_toon.glsl"

}  // namespace sl
}  // namespace hds
