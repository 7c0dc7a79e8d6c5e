#include "schemas/material.h"

#include <set>

#include "base/path_util.h"
#include "schemas/schema_registry.h"

namespace hds {

namespace {

// "/Mat/Tex.outputs:rgb" -> ("/Mat/Tex", "outputs:rgb").
std::pair<std::string, std::string> SplitProperty(const std::string& path) {
  size_t slash = path.rfind('/');
  size_t dot = path.find('.', slash == std::string::npos ? 0 : slash);
  if (dot == std::string::npos) return {path, ""};
  return {path.substr(0, dot), path.substr(dot + 1)};
}

class NetworkReader {
 public:
  NetworkReader(const Stage& stage, double time, Diagnostics& diag, MaterialNetwork& net)
      : stage_(stage), time_(time), diag_(diag), net_(net) {}

  // Follows a connection through NodeGraph / Material outputs and interface inputs until it
  // reaches a Shader output. Returns the shader's "path.outputs:x", or "" (then *value may
  // hold an interface input's value).
  std::string ResolveSource(const std::string& source, Value* value, int depth = 0) {
    if (depth > 32) return "";
    auto [primPath, prop] = SplitProperty(source);
    const Prim* prim = stage_.GetPrim(primPath);
    if (!prim) {
      diag_.Warning({"", 0, 0, net_.path}, "connection to <" + source + ">: no such prim");
      return "";
    }
    if (prim->typeName() == "Shader") {
      AddNode(*prim);
      return source;
    }
    // NodeGraph / Material: an output or interface input that is itself connected or valued.
    const Attribute* attr = prim->GetAttribute(prop);
    if (!attr) return "";
    if (!attr->connections.empty())
      return ResolveSource(attr->connections.front(), value, depth + 1);
    if (value) *value = attr->Get(time_);
    return "";
  }

  void AddNode(const Prim& shader) {
    if (net_.nodes.count(shader.path()) || visiting_.count(shader.path())) return;
    visiting_.insert(shader.path());
    ShaderNode node;
    node.path = shader.path();
    node.id = shader.Get("info:id", time_).AsString();
    for (const auto& [name, attr] : shader.attributes()) {
      if (name.compare(0, 7, "inputs:") != 0) continue;
      std::string input = name.substr(7);
      if (attr.IsTimeVarying()) net_.timeVarying = true;
      if (!attr.connections.empty()) {
        Value interfaceValue;
        std::string source = ResolveSource(attr.connections.front(), &interfaceValue);
        if (!source.empty()) {
          node.connections[input] = source;
          continue;
        }
        if (interfaceValue.HasValue()) {
          if (IsFinite(interfaceValue, shader, attr, input)) node.inputs[input] = interfaceValue;
          continue;
        }
      }
      Value v = attr.Get(time_);
      if (!v.HasValue() || !IsFinite(v, shader, attr, input)) continue;
      node.inputs[input] = v;
      if (v.typeName() == "asset" || attr.typeName == "asset") {
        std::string asset = v.AsString();
        if (!asset.empty()) node.resolvedAssets[input] = ResolveAssetPath(asset, attr.where.file);
      }
    }
    if (const SchemaDefinition* def = SchemaRegistry::Get().FindShader(node.id)) {
      for (const auto& [name, fallback] : def->fallbacks) {
        if (name.compare(0, 7, "inputs:") != 0) continue;
        std::string input = name.substr(7);
        if (!node.inputs.count(input) && !node.connections.count(input) && fallback.defaultValue) {
          node.inputs[input] = *fallback.defaultValue;
          node.fallbackInputs.insert(input);
        }
      }
    } else if (!node.id.empty() && node.id.rfind("ND_", 0) != 0) {
      // (MaterialX nodes without a definition are reported once per material by mtlx_layer.)
      diag_.Warning(shader.where(), "shader <" + shader.path() + "> has info:id '" + node.id +
                                        "', which has no definition in schemas/");
    }
    net_.nodes[node.path] = std::move(node);
    visiting_.erase(shader.path());
  }

 private:
  // A NaN or infinite input would reach every pixel the material shades: it is reported and
  // left out, so that the definition's fallback applies.
  bool IsFinite(const Value& v, const Prim& shader, const Attribute& attr,
                const std::string& input) {
    const long bad = v.FirstNonFiniteElement();
    if (bad < 0) return true;
    SourceLocation where = attr.where;
    where.prim = shader.path();
    diag_.Warning(where, "shader input '" + input + "'" +
                             (v.isArray() ? "[" + std::to_string(bad) + "]" : "") +
                             " is NaN or infinite; its fallback is used");
    return false;
  }

  const Stage& stage_;
  double time_;
  Diagnostics& diag_;
  MaterialNetwork& net_;
  std::set<std::string> visiting_;
};

struct Binding {
  std::string target;
  bool strongerThanDescendants = false;
};

std::optional<Binding> DirectBinding(const Stage& stage, const Prim& prim, Diagnostics* diag,
                                     bool* warnedCollection) {
  for (const auto& [name, rel] : prim.relationships()) {
    if (name.rfind("material:binding:collection", 0) == 0 && diag && !*warnedCollection) {
      diag->Warning(rel.where, "collection-based material bindings ('" + name +
                                   "') are not supported; skipped");
      *warnedCollection = true;
    }
  }
  // The "full" purpose binding wins over the all-purpose one.
  for (const char* name : {"material:binding:full", "material:binding"}) {
    const Relationship* rel = prim.GetRelationship(name);
    if (!rel || rel->targets.empty()) continue;
    Binding b;
    b.target = rel->targets.front();
    auto strength = rel->metadata.find("bindMaterialAs");
    b.strongerThanDescendants =
        strength != rel->metadata.end() && strength->second.AsString() == "strongerThanDescendants";
    const Prim* material = stage.GetPrim(b.target);
    if (!material || !material->IsA("Material")) {
      if (diag)
        diag->Warning(
            rel->where,
            "material:binding targets <" + b.target + ">, which is not a Material; ignored",
            StrictClass::MissingMaterial);
      continue;
    }
    return b;
  }
  return std::nullopt;
}

}  // namespace

std::optional<MaterialNetwork> ReadMaterial(const Stage& stage, const std::string& materialPath,
                                            double time, Diagnostics& diag) {
  const Prim* material = stage.GetPrim(materialPath);
  if (!material || !material->IsA("Material")) {
    diag.Error({stage.rootLayer().identifier, 0, 0, materialPath},
               "no Material prim at <" + materialPath + ">");
    return std::nullopt;
  }
  MaterialNetwork net;
  net.path = materialPath;
  NetworkReader reader(stage, time, diag, net);
  // The stylized render context first, then the universal one, then MaterialX's (usdMtlx
  // authors only that one).
  for (const char* output :
       {"outputs:stylized:surface", "outputs:surface", "outputs:mtlx:surface"}) {
    const Attribute* attr = material->GetAttribute(output);
    if (!attr || attr->connections.empty()) continue;
    std::string source = reader.ResolveSource(attr->connections.front(), nullptr);
    if (source.empty()) continue;
    net.surfaceShader = SplitProperty(source).first;
    break;
  }
  return net;
}

std::string ComputeBoundMaterial(const Stage& stage, const Prim& prim, Diagnostics* diag) {
  std::vector<const Prim*> chain;
  for (const Prim* p = &prim; p && p->path() != "/"; p = p->parent()) chain.push_back(p);
  // From the root down: a deeper binding replaces a shallower one unless that one is
  // strongerThanDescendants.
  std::optional<Binding> winner;
  bool warnedCollection = false;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    auto b = DirectBinding(stage, **it, diag, &warnedCollection);
    if (!b) continue;
    if (!winner || !winner->strongerThanDescendants) winner = b;
  }
  return winner ? winner->target : "";
}

}  // namespace hds
