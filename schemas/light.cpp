#include "schemas/light.h"

#include <cmath>

#include "schemas/xformable.h"

namespace hds {

namespace {

// `inputs:NAME` if authored, else the old un-prefixed `NAME`, else the schema fallback.
Value LightInput(const Prim& light, const std::string& name, double time) {
  auto authored = [&](const std::string& n) -> const Attribute* {
    auto it = light.attributes().find(n);
    return it == light.attributes().end() ? nullptr : &it->second;
  };
  const Attribute* a = authored("inputs:" + name);
  if (!a) a = authored(name);
  if (a) {
    Value v = a->Get(time);
    if (v.HasValue()) return v;
  }
  return light.Get("inputs:" + name, time);
}

bool Authored(const Prim& light, const std::string& name) {
  return light.attributes().count("inputs:" + name) || light.attributes().count(name);
}

}  // namespace

bool IsLight(const Prim& prim) {
  return prim.IsA("NonboundableLightBase") || prim.IsA("BoundableLightBase") ||
         prim.IsA("PluginLight");
}

LightData ReadLight(const Prim& light, double time) {
  LightData d;
  d.path = light.path();
  if (light.IsA("DistantLight"))
    d.type = LightType::Distant;
  else if (light.IsA("SphereLight"))
    d.type = LightType::Sphere;
  d.color = glm::vec3(LightInput(light, "color", time).AsVec3(glm::dvec3(1.0)));
  d.intensity = float(LightInput(light, "intensity", time).AsDouble(1.0));
  d.exposure = float(LightInput(light, "exposure", time).AsDouble(0.0));
  d.angle = float(LightInput(light, "angle", time).AsDouble(d.angle));
  d.radius = float(LightInput(light, "radius", time).AsDouble(d.radius));
  d.hasCone = Authored(light, "shaping:cone:angle");
  d.coneAngle = float(LightInput(light, "shaping:cone:angle", time).AsDouble(90.0));
  d.coneSoftness = float(LightInput(light, "shaping:cone:softness", time).AsDouble(0.0));
  d.worldTransform = ComputeWorldTransform(light, time);
  if (light.HasAPI("StylizedStraightLightAPI")) {
    StraightLightParams s;
    s.amount = float(light.Get("stylized:straight:amount", time).AsDouble(s.amount));
    s.r1 = float(light.Get("stylized:straight:r1", time).AsDouble(s.r1));
    s.r2 = float(light.Get("stylized:straight:r2", time).AsDouble(s.r2));
    s.autoOrient = light.Get("stylized:straight:autoOrient", time).AsBool(s.autoOrient);
    d.straight = s;
  }
  return d;
}

bool IsLightTimeVarying(const Prim& light) {
  if (IsTransformTimeVarying(light)) return true;
  for (const auto& [name, attr] : light.attributes())
    if (attr.IsTimeVarying()) return true;
  return false;
}

}  // namespace hds
