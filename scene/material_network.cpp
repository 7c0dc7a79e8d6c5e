#include "scene/material_network.h"

namespace hds {

const ShaderNode* MaterialNetwork::Surface() const {
  // "/Mat/Shader.outputs:surface": the node is the prim part.
  const size_t slash = surfaceShader.rfind('/');
  const size_t dot = surfaceShader.find('.', slash == std::string::npos ? 0 : slash);
  auto it = nodes.find(surfaceShader.substr(0, dot));
  if (it == nodes.end()) it = nodes.find(surfaceShader);
  return it == nodes.end() ? nullptr : &it->second;
}

}  // namespace hds
