#pragma once
// Copies the shared shading structs (shading/glsl_cpp.h, the C++ side of the GLSL structs)
// into a program's uniforms of the same GLSL struct type.

#include <string>
#include <vector>

#include "delegate/gl_program.h"
#include "scene/light_data.h"
#include "shading/glsl_cpp.h"
#include "shading/reference_shader.h"  // ToShadingLight

namespace hds {

void SetRampUniforms(const GlProgram& p, const std::string& name, const sl::Ramp& ramp);
void SetToneEffectsUniforms(const GlProgram& p, const std::string& name, const sl::ToneEffects& e);
void SetToonUniforms(const GlProgram& p, const std::string& name, const sl::ToonParams& toon);
void SetLitSphereUniforms(const GlProgram& p, const std::string& name,
                          const sl::LitSphereParams& ls);
void SetLightUniforms(const GlProgram& p, const std::string& arrayName,
                      const std::vector<sl::ShadingLight>& lights);

}  // namespace hds
