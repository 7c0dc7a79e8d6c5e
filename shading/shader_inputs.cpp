#include "shading/shader_inputs.h"

#include <algorithm>

namespace hds {

const Value* FindInput(const ShaderNode& node, const std::string& name) {
  auto it = node.inputs.find(name);
  if (it == node.inputs.end() || !it->second.HasValue()) return nullptr;
  return &it->second;
}

SourceLocation Where(const ShaderNode& node) { return SourceLocation{"", 0, 0, node.path}; }

bool Bool(const ShaderNode& node, const std::string& name, bool fallback) {
  const Value* v = FindInput(node, name);
  return v && v->IsNumeric() ? v->AsBool(fallback) : fallback;
}

float Float(const ShaderNode& node, const std::string& name, float fallback) {
  const Value* v = FindInput(node, name);
  return v && v->IsNumeric() ? static_cast<float>(v->AsDouble(fallback)) : fallback;
}

glm::vec2 Float2(const ShaderNode& node, const std::string& name, glm::vec2 fallback) {
  const Value* v = FindInput(node, name);
  return v && v->IsNumeric() ? glm::vec2(v->AsVec2(glm::dvec2(fallback))) : fallback;
}

glm::vec3 Color(const ShaderNode& node, const std::string& name, glm::vec3 fallback) {
  const Value* v = FindInput(node, name);
  return v && v->IsNumeric() ? glm::vec3(v->AsVec3(glm::dvec3(fallback))) : fallback;
}

std::vector<float> FloatArray(const ShaderNode& node, const std::string& name,
                              std::vector<float> fallback) {
  const Value* v = FindInput(node, name);
  return v && v->IsNumeric() ? v->AsFloatArray() : fallback;
}

std::vector<glm::vec2> Float2Array(const ShaderNode& node, const std::string& name,
                                   std::vector<glm::vec2> fallback) {
  const Value* v = FindInput(node, name);
  return v && v->IsNumeric() ? v->AsVec2Array() : fallback;
}

std::string Token(const ShaderNode& node, const std::string& name, const std::string& fallback) {
  const Value* v = FindInput(node, name);
  return v && v->IsText() ? v->AsString(fallback) : fallback;
}

std::string Asset(const ShaderNode& node, const std::string& name) {
  auto it = node.resolvedAssets.find(name);
  if (it != node.resolvedAssets.end()) return it->second;
  return Token(node, name, "");
}

std::string CheckedToken(const ShaderNode& node, const std::string& name,
                         const std::vector<std::string>& allowed, Diagnostics& diag) {
  std::string t = Token(node, name, allowed.front());
  if (std::find(allowed.begin(), allowed.end(), t) != allowed.end()) return t;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  diag.Warning(Where(node), "inputs:" + name + " = \"" + t + "\" is not one of " + list +
                                "; using \"" + allowed.front() + "\"");
  return allowed.front();
}

}  // namespace hds
