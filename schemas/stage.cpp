#include "schemas/stage.h"

#include <iterator>

#include "schemas/composition.h"
#include "schemas/schema_registry.h"

namespace hds {

namespace {
Value Unblocked(const Value& v) { return v.IsBlocked() ? Value() : v; }
}  // namespace

Value Attribute::Get(double time) const {
  if (!timeSamples.empty()) {
    auto hi = timeSamples.lower_bound(time);
    if (hi == timeSamples.end()) return Unblocked(std::prev(hi)->second);  // held after the last
    if (hi->first == time || hi == timeSamples.begin()) return Unblocked(hi->second);
    auto lo = std::prev(hi);
    if (!lo->second.HasValue() || !hi->second.HasValue()) return Unblocked(lo->second);
    double t = (time - lo->first) / (hi->first - lo->first);
    return Value::Lerp(lo->second, hi->second, t);
  }
  if (defaultValue) return Unblocked(*defaultValue);
  return Value();
}

bool Attribute::IsTimeVarying() const {
  if (timeSamples.size() < 2) return false;
  const Value& first = timeSamples.begin()->second;
  for (const auto& [t, v] : timeSamples)
    if (v != first) return true;
  return false;
}

std::string Attribute::Interpolation() const {
  auto it = metadata.find("interpolation");
  return it == metadata.end() ? "" : it->second.AsString();
}

int Attribute::ElementSize() const {
  auto it = metadata.find("elementSize");
  if (it == metadata.end()) return 1;
  int size = it->second.AsInt(1);
  return size > 0 ? size : 1;
}

bool Prim::HasAPI(const std::string& api) const {
  for (const std::string& a : apiSchemas_) {
    if (a == api) return true;
    // Multiple-apply instances ("CollectionAPI:lights") count as the API itself.
    if (a.size() > api.size() && a.compare(0, api.size(), api) == 0 && a[api.size()] == ':')
      return true;
  }
  return false;
}

bool Prim::IsA(const std::string& schemaType) const {
  return SchemaRegistry::Get().IsA(typeName_, schemaType);
}

const Attribute* Prim::GetAttribute(const std::string& name) const {
  auto it = attributes_.find(name);
  if (it != attributes_.end()) return &it->second;
  return SchemaRegistry::Get().FindFallback(typeName_, apiSchemas_, name);
}

const Relationship* Prim::GetRelationship(const std::string& name) const {
  auto it = relationships_.find(name);
  return it == relationships_.end() ? nullptr : &it->second;
}

Value Prim::Get(const std::string& name, double time) const {
  auto it = attributes_.find(name);
  if (it != attributes_.end()) {
    Value v = it->second.Get(time);
    // A blocked value stays blocked; a declaration without a value falls back.
    if (v.HasValue()) return v;
    bool blocked = (it->second.defaultValue && it->second.defaultValue->IsBlocked()) ||
                   !it->second.timeSamples.empty();
    if (blocked) return v;
  }
  if (const Attribute* fallback = SchemaRegistry::Get().FindFallback(typeName_, apiSchemas_, name))
    return fallback->Get(time);
  return Value();
}

std::unique_ptr<Stage> Stage::Open(const std::string& path, Diagnostics& diag) {
  StageBuilder builder(diag);
  return builder.Open(path);
}

std::unique_ptr<Stage> OpenStage(const std::string& path, Diagnostics& diag,
                                 const StageOpenOptions& options) {
  StageBuilder builder(diag, options);
  return builder.Open(path);
}

std::unique_ptr<Stage> Stage::FromLayer(std::shared_ptr<const Layer> root, Diagnostics& diag) {
  StageBuilder builder(diag);
  return builder.Compose(std::move(root));
}

const Prim& Stage::PseudoRoot() const { return *prims_.front(); }

const Prim* Stage::GetPrim(const std::string& path) const {
  auto it = byPath_.find(path);
  return it == byPath_.end() ? nullptr : it->second;
}

namespace {
void TraverseDefined(const Prim& prim, std::vector<const Prim*>& out) {
  for (const Prim* child : prim.children()) {
    if (child->specifier() != Specifier::Def || !child->IsActive()) continue;
    out.push_back(child);
    TraverseDefined(*child, out);
  }
}
}  // namespace

std::vector<const Prim*> Stage::Traverse() const {
  std::vector<const Prim*> out;
  TraverseDefined(PseudoRoot(), out);
  return out;
}

bool Stage::SetValue(const std::string& primPath, const std::string& attribute, const Value& value,
                     std::string* error) {
  auto found = byPath_.find(primPath);
  if (found == byPath_.end()) {
    *error = "no prim <" + primPath + ">";
    return false;
  }
  Prim& prim = const_cast<Prim&>(*found->second);  // prims_ owns it; the map only views it
  const Attribute* current = prim.GetAttribute(attribute);
  if (!current) {
    *error = "<" + primPath + "> has no attribute '" + attribute + "'";
    return false;
  }
  const Value shape = current->Get(0.0);
  const bool arrayType = current->typeName.size() > 2 &&
                         current->typeName.compare(current->typeName.size() - 2, 2, "[]") == 0;
  const bool fits =
      value.HasValue() && value.isArray() == arrayType &&
      (shape.HasValue() ? value.kind() == shape.kind() && value.TupleSize() == shape.TupleSize()
                        : true);
  if (!fits) {
    *error = "<" + primPath + ">." + attribute + " is " + current->typeName +
             "; the value given has another type (" + value.typeName() +
             (value.isArray() ? "[]" : "") + ")";
    return false;
  }
  Attribute edited = *current;  // a schema fallback becomes an authored opinion
  edited.isFallback = false;
  edited.timeSamples.clear();
  edited.defaultValue = value;
  prim.attributes_[attribute] = std::move(edited);
  return true;
}

bool Stage::SetAttribute(const std::string& primPath, const Attribute& attribute,
                         std::string* error) {
  auto found = byPath_.find(primPath);
  if (found == byPath_.end()) {
    *error = "no prim <" + primPath + ">";
    return false;
  }
  Prim& prim = const_cast<Prim&>(*found->second);  // prims_ owns it; the map only views it
  const Attribute* current = prim.GetAttribute(attribute.name);
  if (current && current->typeName != attribute.typeName) {
    *error = "<" + primPath + ">." + attribute.name + " is " + current->typeName + ", not " +
             attribute.typeName;
    return false;
  }
  prim.attributes_[attribute.name] = attribute;
  return true;
}

}  // namespace hds
