#include "schemas/xformable.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace hds {

namespace {

constexpr const char* kResetXformStack = "!resetXformStack!";
constexpr const char* kInvertPrefix = "!invert!";

glm::dmat4 Rotation(char axis, double degrees) {
  glm::dvec3 a(axis == 'X', axis == 'Y', axis == 'Z');
  return glm::rotate(glm::dmat4(1.0), glm::radians(degrees), a);
}

// The matrix of one op (column-vector form); false when the op type is unknown.
bool OpMatrix(const std::string& opType, const Value& v, glm::dmat4* m) {
  if (opType == "translate") {
    *m = glm::translate(glm::dmat4(1.0), v.AsVec3());
  } else if (opType == "scale") {
    // A scalar scale is authored by some exporters; USD itself wants a 3-vector.
    glm::dvec3 s = v.TupleSize() == 1 ? glm::dvec3(v.AsDouble(1.0)) : v.AsVec3(glm::dvec3(1.0));
    *m = glm::scale(glm::dmat4(1.0), s);
  } else if (opType == "rotateX" || opType == "rotateY" || opType == "rotateZ") {
    *m = Rotation(opType.back(), v.AsDouble());
  } else if (opType.size() == 9 && opType.compare(0, 6, "rotate") == 0) {
    // rotateXYZ: X is applied first, so (column vectors) M = Rz * Ry * Rx.
    glm::dvec3 angles = v.AsVec3();
    glm::dmat4 r(1.0);
    for (int i = 0; i < 3; ++i) {
      char axis = opType[6 + i];
      if (axis < 'X' || axis > 'Z') return false;
      r = Rotation(axis, angles[axis - 'X']) * r;
    }
    *m = r;
  } else if (opType == "orient") {
    *m = glm::mat4_cast(glm::normalize(v.AsQuat()));
  } else if (opType == "transform") {
    *m = v.AsMatrix4();
  } else {
    return false;
  }
  return true;
}

std::vector<std::string> OpOrder(const Prim& prim, double time) {
  const Attribute* order = prim.GetAttribute("xformOpOrder");
  if (!order || order->isFallback) return {};
  return order->Get(time).AsStringArray();
}

}  // namespace

glm::dmat4 ComputeLocalTransform(const Prim& prim, double time, bool* resetsXformStack,
                                 Diagnostics* diag) {
  if (resetsXformStack) *resetsXformStack = false;
  glm::dmat4 local(1.0);
  for (const std::string& entry : OpOrder(prim, time)) {
    if (entry == kResetXformStack) {
      if (resetsXformStack) *resetsXformStack = true;
      local = glm::dmat4(1.0);  // ops before it (if any) are discarded too
      continue;
    }
    bool invert = entry.compare(0, 8, kInvertPrefix) == 0;
    std::string name = invert ? entry.substr(8) : entry;
    // "xformOp:<type>[:suffix]"
    std::string opType;
    if (name.compare(0, 8, "xformOp:") == 0) {
      size_t end = name.find(':', 8);
      opType = name.substr(8, end == std::string::npos ? std::string::npos : end - 8);
    }
    const Attribute* attr = prim.GetAttribute(name);
    Value v = attr ? attr->Get(time) : Value();
    glm::dmat4 m;
    if (!v.HasValue()) {
      if (diag)
        diag->Warning({prim.where().file, prim.where().line, 0, prim.path()},
                      "xformOpOrder names '" + name + "' but it has no value; treated as identity");
      continue;
    }
    if (!OpMatrix(opType, v, &m)) {
      if (diag)
        diag->Warning({prim.where().file, attr->where.line, 0, prim.path()},
                      "unknown xformOp '" + name + "'; treated as identity");
      continue;
    }
    local = local * (invert ? glm::inverse(m) : m);
  }
  return local;
}

glm::dmat4 ComputeWorldTransform(const Prim& prim, double time) {
  bool resets = false;
  glm::dmat4 local = ComputeLocalTransform(prim, time, &resets);
  if (resets || !prim.parent()) return local;
  return ComputeWorldTransform(*prim.parent(), time) * local;
}

bool IsTransformTimeVarying(const Prim& prim) {
  for (const Prim* p = &prim; p; p = p->parent()) {
    const Attribute* order = p->GetAttribute("xformOpOrder");
    if (!order || order->isFallback) continue;
    if (order->IsTimeVarying()) return true;
    bool resets = false;
    for (const std::string& entry : order->Get(0.0).AsStringArray()) {
      if (entry == kResetXformStack) {
        resets = true;
        continue;
      }
      std::string name = entry.compare(0, 8, kInvertPrefix) == 0 ? entry.substr(8) : entry;
      const Attribute* attr = p->GetAttribute(name);
      if (attr && attr->IsTimeVarying()) return true;
    }
    if (resets) return false;  // ancestors above a reset do not move this prim
  }
  return false;
}

bool IsVisible(const Prim& prim, double time) {
  for (const Prim* p = &prim; p; p = p->parent())
    if (p->Get("visibility", time).AsString() == "invisible") return false;
  return true;
}

std::string ComputePurpose(const Prim& prim) {
  std::vector<const Prim*> chain;
  for (const Prim* p = &prim; p; p = p->parent()) chain.push_back(p);
  // The outermost non-default purpose wins (USD's purpose inheritance).
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Attribute* a = (*it)->GetAttribute("purpose");
    if (!a || a->isFallback) continue;
    std::string purpose = a->Get(0.0).AsString();
    if (!purpose.empty() && purpose != "default") return purpose;
  }
  return "default";
}

bool IsTransformAttribute(const std::string& name) { return name.rfind("xformOp", 0) == 0; }

}  // namespace hds
