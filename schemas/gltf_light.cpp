// KHR_lights_punctual -> UsdLux. All three shine down the node's local -Z, as USD lights do.
//
// directional -> DistantLight; point -> SphereLight (radius 0, treatAsPoint);
// spot -> SphereLight + ShapingAPI: cone angle = outerConeAngle in degrees, softness =
// (outer - inner) / outer (the fraction of the cone that fades).
// Units: glTF intensity is photometric (lux / candela) and Blender exports e.g. 79.6 cd for a
// 1000 W lamp. The stylized model multiplies tones by color × intensity and nothing else (a
// white light of intensity 1 shows the ramp colors exactly), so intensity is clamped to at
// most 1: a typical export shows the ramp colors, a dimmer light (< 1) stays dimmer. The
// authored glTF value is kept in the prim's customData as `gltf:intensity`.

#include <algorithm>
#include <cmath>

#include "schemas/gltf_internal.h"

namespace hds::gltf {

void BuildLightPrim(BuildContext& ctx, int nodeIndex, PrimSpec* nodePrim, SiblingNames* names) {
  const tinygltf::Node& node = ctx.model.nodes[size_t(nodeIndex)];
  auto ext = node.extensions.find("KHR_lights_punctual");
  if (ext == node.extensions.end() || !ext->second.IsObject() || !ext->second.Has("light")) return;
  const tinygltf::Value& index = ext->second.Get("light");
  const int lightIndex = index.IsInt() ? index.Get<int>() : -1;
  if (lightIndex < 0 || size_t(lightIndex) >= ctx.model.lights.size())
    throw GltfError("nodes[" + std::to_string(nodeIndex) + "]: KHR_lights_punctual light " +
                    std::to_string(lightIndex) + " does not exist (the file has " +
                    std::to_string(ctx.model.lights.size()) + ")");
  const tinygltf::Light& light = ctx.model.lights[size_t(lightIndex)];
  const std::string where = "KHR_lights_punctual.lights[" + std::to_string(lightIndex) + "]";
  const bool directional = light.type == "directional";
  if (!directional && light.type != "point" && light.type != "spot") {
    ctx.diag.Warning({ctx.file, 0, 0, ""},
                     where + ": unknown light type '" + light.type + "'; skipped");
    return;
  }
  PrimSpec* prim = AddChildPrim(nodePrim, directional ? "DistantLight" : "SphereLight",
                                names->Claim(SanitizeIdentifier(light.name, "Light")));
  std::vector<double> color = light.color;
  color.resize(3, 1.0);
  AddAttribute(prim, "inputs:color", "color3f", Value::Numbers("color3f", color, false));
  AddAttribute(prim, "inputs:intensity", "float",
               Value::Number("float", std::min(light.intensity, 1.0)));
  Dictionary custom;
  custom["gltf:intensity"] = Value::Number("double", light.intensity);
  prim->metadata["customData"] = Value::Dict(custom);
  if (directional) {
    AddAttribute(prim, "inputs:angle", "float", Value::Number("float", 0.0));
    return;
  }
  AddAttribute(prim, "inputs:radius", "float", Value::Number("float", 0.0));
  AddAttribute(prim, "treatAsPoint", "bool", Value::Number("bool", 1.0));
  if (light.type == "spot") {
    const double outer = light.spot.outerConeAngle;
    const double inner = std::clamp(light.spot.innerConeAngle, 0.0, outer);
    prim->apiSchemas.prepended.push_back("ShapingAPI");
    AddAttribute(prim, "inputs:shaping:cone:angle", "float",
                 Value::Number("float", outer * 180.0 / M_PI));
    AddAttribute(prim, "inputs:shaping:cone:softness", "float",
                 Value::Number("float", outer > 0.0 ? (outer - inner) / outer : 0.0));
  }
}

}  // namespace hds::gltf
