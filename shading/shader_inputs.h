#pragma once
// Reading a shader node's inputs (scene/material_network.h) as the types the materials use: an
// input that is missing, blocked or of the wrong kind gives the fallback. Names are without
// "inputs:".

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "scene/material_network.h"

namespace hds {

// Null when `name` is not authored and has no fallback, or is blocked.
const Value* FindInput(const ShaderNode& node, const std::string& name);
// The shader prim, for diagnostics.
SourceLocation Where(const ShaderNode& node);

bool Bool(const ShaderNode& node, const std::string& name, bool fallback);
float Float(const ShaderNode& node, const std::string& name, float fallback);
glm::vec2 Float2(const ShaderNode& node, const std::string& name, glm::vec2 fallback);
glm::vec3 Color(const ShaderNode& node, const std::string& name, glm::vec3 fallback);
std::vector<float> FloatArray(const ShaderNode& node, const std::string& name,
                              std::vector<float> fallback);
std::vector<glm::vec2> Float2Array(const ShaderNode& node, const std::string& name,
                                   std::vector<glm::vec2> fallback);
std::string Token(const ShaderNode& node, const std::string& name, const std::string& fallback);
// An asset input resolved to a file path ("" for none).
std::string Asset(const ShaderNode& node, const std::string& name);
// A token from `allowed`; anything else is a warning and the first allowed token.
std::string CheckedToken(const ShaderNode& node, const std::string& name,
                         const std::vector<std::string>& allowed, Diagnostics& diag);

}  // namespace hds
