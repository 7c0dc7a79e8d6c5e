#include "shading/opacity.h"

#include <algorithm>

namespace hds {

float ReadUnitInput(const ShaderNode& node, const std::string& name, float fallback,
                    Diagnostics& diag) {
  auto it = node.inputs.find(name);
  if (it == node.inputs.end() || !it->second.IsNumeric()) return fallback;
  const Value& v = it->second;
  const float x = v.TupleSize() >= 3 ? float(glm::dot(v.AsVec3(), glm::dvec3(1.0 / 3.0)))
                                     : float(v.AsDouble(fallback));
  if (x >= 0.0f && x <= 1.0f) return x;
  diag.Warning({"", 0, 0, node.path},
               "inputs:" + name + " = " + std::to_string(x) + " lies outside [0, 1]; clamped");
  return std::clamp(x, 0.0f, 1.0f);
}

}  // namespace hds
