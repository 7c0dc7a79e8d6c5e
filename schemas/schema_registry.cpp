#include "schemas/schema_registry.h"

#include <functional>
#include <set>

#include "schemas/usda_parser.h"

namespace hds {

namespace {

Attribute FallbackFromSpec(const PropertySpec& p, const std::string& file,
                           const std::string& prim) {
  Attribute a;
  a.name = p.name;
  a.typeName = p.typeName;
  a.variability = p.variability;
  a.custom = p.custom;
  a.defaultValue = p.defaultValue;
  a.metadata = p.metadata;
  a.where = {file, p.line, 0, prim};
  a.isFallback = true;
  return a;
}

std::string InfoId(const PrimSpec& spec) {
  const PropertySpec* id = spec.FindProperty("info:id");
  if (id && id->defaultValue) return id->defaultValue->AsString();
  return spec.name;
}

}  // namespace

std::unique_ptr<SchemaRegistry> SchemaRegistry::FromTexts(
    const std::map<std::string, std::string>& files, Diagnostics& diag) {
  auto registry = std::make_unique<SchemaRegistry>();
  struct Raw {
    const PrimSpec* spec;
    std::string file;
    std::vector<std::string> bases;     // inherits, strongest first
    std::vector<std::string> builtins;  // built-in applied API schemas
  };
  std::vector<std::unique_ptr<Layer>> layers;
  std::map<std::string, Raw> classes;
  for (const auto& [name, text] : files) {
    auto layer = ParseUsda(text, name, diag);
    if (!layer) continue;
    for (const auto& child : layer->pseudoRoot.children) {
      if (!child) continue;
      if (child->specifier == Specifier::Class) {
        auto names = [](const ListOp<std::string>& op, bool isPath) {
          std::vector<std::string> out = op.explicitItems;
          out.insert(out.end(), op.prepended.begin(), op.prepended.end());
          out.insert(out.end(), op.appended.begin(), op.appended.end());
          if (isPath)
            for (auto& v : out) v = v.substr(v.rfind('/') + 1);
          return out;
        };
        classes[child->name] = {child.get(), name, names(child->inherits, true),
                                names(child->apiSchemas, false)};
      } else if (child->typeName == "Shader") {
        SchemaDefinition def;
        def.name = InfoId(*child);
        def.ancestry = {def.name};
        for (const PropertySpec& p : child->properties)
          if (p.name != "info:id" && p.defaultValue)
            def.fallbacks[p.name] = FallbackFromSpec(p, name, "/" + child->name);
        registry->shaders_[def.name] = std::move(def);
      }
    }
    layers.push_back(std::move(layer));
  }
  // Flatten each class with its bases (the derived class's opinion wins).
  std::function<void(const std::string&, SchemaDefinition&, std::set<std::string>&)> flatten =
      [&](const std::string& name, SchemaDefinition& def, std::set<std::string>& seen) {
        auto it = classes.find(name);
        if (it == classes.end() || !seen.insert(name).second) return;
        def.ancestry.push_back(name);
        for (const PropertySpec& p : it->second.spec->properties)
          def.fallbacks.emplace(p.name, FallbackFromSpec(p, it->second.file, "/" + name));
        // Built-in API schemas, then bases; what is already there is stronger.
        std::vector<std::string> next = it->second.builtins;
        next.insert(next.end(), it->second.bases.begin(), it->second.bases.end());
        for (const std::string& base : next) {
          if (!classes.count(base))
            diag.Error({it->second.file, it->second.spec->line, 0, "/" + name},
                       "schema class '" + base + "' is not defined");
          flatten(base, def, seen);
        }
      };
  for (const auto& [name, raw] : classes) {
    SchemaDefinition def;
    def.name = name;
    def.isApi = name.size() > 3 && name.compare(name.size() - 3, 3, "API") == 0;
    auto doc = raw.spec->metadata.find("doc");
    if (doc != raw.spec->metadata.end()) def.doc = doc->second.AsString();
    std::set<std::string> seen;
    flatten(name, def, seen);
    // Properties declared without a value only describe the type; they are no fallback.
    for (auto f = def.fallbacks.begin(); f != def.fallbacks.end();)
      f = f->second.defaultValue ? std::next(f) : def.fallbacks.erase(f);
    (def.isApi ? registry->apis_ : registry->types_)[name] = std::move(def);
  }
  registry->diag_.Append(diag);
  return registry;
}

const SchemaRegistry& SchemaRegistry::Get() {
  static const std::unique_ptr<SchemaRegistry> registry = [] {
    Diagnostics diag;
    return FromTexts(EmbeddedSchemaFiles(), diag);
  }();
  return *registry;
}

const SchemaDefinition* SchemaRegistry::FindType(const std::string& typeName) const {
  auto it = types_.find(typeName);
  return it == types_.end() ? nullptr : &it->second;
}

const SchemaDefinition* SchemaRegistry::FindApi(const std::string& apiName) const {
  auto it = apis_.find(apiName);
  if (it != apis_.end()) return &it->second;
  size_t colon = apiName.find(':');
  if (colon == std::string::npos) return nullptr;
  it = apis_.find(apiName.substr(0, colon));
  return it == apis_.end() ? nullptr : &it->second;
}

const SchemaDefinition* SchemaRegistry::FindShader(const std::string& infoId) const {
  auto it = shaders_.find(infoId);
  return it == shaders_.end() ? nullptr : &it->second;
}

bool SchemaRegistry::IsA(const std::string& typeName, const std::string& base) const {
  if (typeName == base) return !typeName.empty();
  const SchemaDefinition* def = FindType(typeName);
  if (!def) return false;
  for (const std::string& a : def->ancestry)
    if (a == base) return true;
  return false;
}

const Attribute* SchemaRegistry::FindFallback(const std::string& typeName,
                                              const std::vector<std::string>& apiSchemas,
                                              const std::string& attribute) const {
  for (const std::string& api : apiSchemas) {
    if (const SchemaDefinition* def = FindApi(api)) {
      auto it = def->fallbacks.find(attribute);
      if (it != def->fallbacks.end()) return &it->second;
    }
  }
  if (const SchemaDefinition* def = FindType(typeName)) {
    auto it = def->fallbacks.find(attribute);
    if (it != def->fallbacks.end()) return &it->second;
  }
  return nullptr;
}

std::vector<std::string> SchemaRegistry::TypeNames() const {
  std::vector<std::string> names;
  for (const auto& t : types_) names.push_back(t.first);
  return names;
}

std::vector<std::string> SchemaRegistry::ShaderIds() const {
  std::vector<std::string> ids;
  for (const auto& s : shaders_) ids.push_back(s.first);
  return ids;
}

}  // namespace hds
