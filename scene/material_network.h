#pragma once
// A material as plain data: its shader nodes, their input values and connections (UsdShade).

#include <map>
#include <set>
#include <string>

#include "base/value.h"

namespace hds {

struct ShaderNode {
  std::string path;
  std::string id;  // info:id ("StylizedToon", "UsdPreviewSurface", "UsdUVTexture", ...)
  // Input values by name without "inputs:" ("diffuseRamp:colors"); authored values first,
  // then the fallbacks of the shader's definition in schemas/ for that id.
  std::map<std::string, Value> inputs;
  // Inputs whose value is the definition's fallback, not authored.
  std::set<std::string> fallbackInputs;
  // Connected inputs: input name -> source "/path/to/Shader.outputs:rgb".
  std::map<std::string, std::string> connections;
  // Asset inputs resolved to absolute file paths (relative to the authoring layer).
  std::map<std::string, std::string> resolvedAssets;
};

struct MaterialNetwork {
  std::string path;
  std::string surfaceShader;  // path of the node feeding outputs:surface ("" when none)
  std::map<std::string, ShaderNode> nodes;  // by path
  bool timeVarying = false;
  const ShaderNode* Surface() const;
};

}  // namespace hds
