#include "schemas/crate_reader.h"

#include <new>
#include <unordered_map>
#include <unordered_set>

#include "base/mapped_file.h"
#include "schemas/crate_file.h"
#include "schemas/crate_values.h"

namespace hds {

namespace {

using crate::CrateFile;
using crate::Field;
using crate::Spec;
using crate::SpecType;
using crate::ValueRep;

constexpr int kMaxPrimNesting = 256;

std::string ChildPath(const std::string& parent, const std::string& name) {
  if (parent == "/") return "/" + name;
  if (parent.back() == '}') return parent + name;
  return parent + "/" + name;
}

// Walks the specs from the pseudo-root down, in the order primChildren / properties /
// variantSetChildren give, and fills the same structures the text parser fills.
class LayerBuilder {
 public:
  LayerBuilder(const CrateFile& file, Diagnostics& diag)
      : file_(file), values_(file), diag_(diag) {}

  std::unique_ptr<Layer> Build() {
    specOfPath_.assign(file_.paths.size(), -1);
    for (size_t i = 0; i < file_.specs.size(); ++i) {
      const Spec& s = file_.specs[i];
      if (specOfPath_[s.path] >= 0)
        file_.Fail("SPECS", "two specs for path '" + file_.paths[s.path].text + "'");
      specOfPath_[s.path] = int32_t(i);
    }
    for (size_t i = 0; i < file_.paths.size(); ++i)
      if (file_.paths[i].kind != crate::PathEntry::Kind::Unset)
        pathByText_.emplace(file_.paths[i].text, uint32_t(i));
    const Spec* root = Find("/", SpecType::PseudoRoot);
    if (!root) file_.Fail("SPECS", "no pseudo-root spec for the layer");
    auto layer = std::make_unique<Layer>();
    layer->identifier = file_.identifier();
    layer->format = "usdc " + file_.version.Str();
    FillLayer(*layer, *root);
    return layer;
  }

 private:
  const Spec* Find(const std::string& path, SpecType type) const {
    auto it = pathByText_.find(path);
    if (it == pathByText_.end() || specOfPath_[it->second] < 0) return nullptr;
    const Spec& s = file_.specs[size_t(specOfPath_[it->second])];
    return s.type == type ? &s : nullptr;
  }

  template <class Fn>
  void ForEachField(const Spec& spec, Fn fn) {
    for (size_t i = spec.fieldSet; file_.fieldSets[i] != crate::kFieldSetEnd; ++i) {
      const Field& f = file_.fields[file_.fieldSets[i]];
      fn(file_.Token(f.token, "FIELDS"), f.rep);
    }
  }

  std::string TextOf(ValueRep rep) {
    Value v;
    if (!values_.ToValue(rep, "", v) || !v.IsText()) return {};
    return v.AsString();
  }

  SourceLocation Where(const std::string& path) const {
    SourceLocation w;
    w.file = file_.identifier();
    w.prim = path;
    return w;
  }

  // Metadata nobody models specially, kept under the text parser's keys.
  void StoreMetadata(Dictionary& metadata, const std::string& key, ValueRep rep,
                     const std::string& path) {
    if (key == "documentation") {
      metadata["doc"] = Value::Text("string", TextOf(rep));
      return;
    }
    const auto type = crate::Type(rep.Type());
    if (type == crate::Type::TokenListOp || type == crate::Type::StringListOp ||
        type == crate::Type::PathListOp) {
      // List-op edits of fields without a slot keep their keyword in the key, as in text.
      const ListOp<std::string> op = values_.TextListOp(rep);
      auto put = [&](const char* word, const std::vector<std::string>& items, bool present) {
        if (present) metadata[word + key] = Value::Texts("token", items, true);
      };
      put("", op.explicitItems, op.isExplicit);
      put("prepend ", op.prepended, !op.prepended.empty());
      put("append ", op.appended, !op.appended.empty());
      put("delete ", op.deleted, !op.deleted.empty());
      put("add ", op.added, !op.added.empty());
      put("reorder ", op.ordered, !op.ordered.empty());
      return;
    }
    Value v;
    if (values_.ToValue(rep, "", v)) {
      metadata[key] = std::move(v);
      return;
    }
    diag_.Warning(Where(path), "metadata '" + key + "' holds a crate value of type " +
                                   std::to_string(rep.Type()) +
                                   " that is not supported; it is dropped");
  }

  void FillLayer(Layer& layer, const Spec& root) {
    std::vector<std::string> children;
    std::vector<std::pair<double, double>> offsets;
    ForEachField(root, [&](const std::string& name, ValueRep rep) {
      if (name == "primChildren")
        children = values_.TextVector(rep);
      else if (name == "subLayers")
        layer.subLayers = values_.TextVector(rep);
      else if (name == "subLayerOffsets")
        offsets = values_.LayerOffsets(rep);
      else if (name == "primOrder")
        layer.pseudoRoot.metadata["reorder rootPrims"] =
            Value::Texts("token", values_.TextVector(rep), true);
      else
        StoreMetadata(layer.metadata, name, rep, "/");
    });
    for (size_t i = 0; i < layer.subLayers.size(); ++i) {
      Reference r;
      r.assetPath = layer.subLayers[i];
      if (i < offsets.size()) {
        r.layerOffset = offsets[i].first;
        r.layerScale = offsets[i].second;
      }
      layer.subLayerOffsets.push_back(r);
    }
    AddChildren(layer.pseudoRoot, "/", children, 0);
  }

  void AddChildren(PrimSpec& parent, const std::string& parentPath,
                   const std::vector<std::string>& names, int depth) {
    for (const std::string& name : names) {
      const std::string path = ChildPath(parentPath, name);
      const Spec* spec = Find(path, SpecType::Prim);
      if (!spec) {
        diag_.Warning(Where(parentPath), "child prim '" + name + "' has no prim spec; skipped");
        continue;
      }
      if (parent.FindChild(name)) continue;  // listed twice
      auto child = std::make_unique<PrimSpec>();
      child->name = name;
      PrimSpec& ref = *child;
      parent.children.push_back(std::move(child));
      FillPrim(ref, path, *spec, depth + 1);
    }
  }

  void FillPrim(PrimSpec& prim, const std::string& path, const Spec& spec, int depth) {
    if (depth > kMaxPrimNesting)
      file_.Fail("SPECS", "prims nest deeper than " + std::to_string(kMaxPrimNesting) +
                              " levels at '" + path.substr(0, 200) + "'");
    std::vector<std::string> children, properties, variantSets;
    const bool isVariant = spec.type == SpecType::Variant;
    ForEachField(spec, [&](const std::string& name, ValueRep rep) {
      if (name == "specifier") {
        if (!isVariant) {
          const uint32_t s = values_.Enum(rep);
          prim.specifier = s == 0 ? Specifier::Def : s == 2 ? Specifier::Class : Specifier::Over;
        }
      } else if (name == "typeName") {
        prim.typeName = TextOf(rep);
      } else if (name == "primChildren") {
        children = values_.TextVector(rep);
      } else if (name == "properties") {
        properties = values_.TextVector(rep);
      } else if (name == "variantSetChildren") {
        variantSets = values_.TextVector(rep);
      } else if (name == "references") {
        prim.references = values_.ReferenceListOp(rep);
      } else if (name == "payload") {
        prim.payloads = values_.ReferenceListOp(rep);
      } else if (name == "inherits") {
        prim.inherits = values_.TextListOp(rep);
      } else if (name == "specializes") {
        prim.specializes = values_.TextListOp(rep);
      } else if (name == "apiSchemas") {
        prim.apiSchemas = values_.TextListOp(rep);
      } else if (name == "variantSetNames") {
        prim.variantSetNames = values_.TextListOp(rep);
      } else if (name == "variantSelection") {
        prim.variantSelections = values_.VariantSelections(rep);
      } else if (name == "primOrder") {
        prim.metadata["reorder nameChildren"] =
            Value::Texts("token", values_.TextVector(rep), true);
      } else if (name == "propertyOrder") {
        prim.metadata["reorder properties"] = Value::Texts("token", values_.TextVector(rep), true);
      } else {
        StoreMetadata(prim.metadata, name, rep, path);
      }
    });
    for (const std::string& name : properties) AddProperty(prim, path, name);
    for (const std::string& set : variantSets) {
      const Spec* setSpec = Find(path + "{" + set + "=}", SpecType::VariantSet);
      if (!setSpec) {
        diag_.Warning(Where(path), "variant set '" + set + "' has no spec; skipped");
        continue;
      }
      std::vector<std::string> variants;
      ForEachField(*setSpec, [&](const std::string& name, ValueRep rep) {
        if (name == "variantChildren") variants = values_.TextVector(rep);
      });
      auto& slot = prim.variantSets[set];
      for (const std::string& v : variants) {
        const std::string variantPath = path + "{" + set + "=" + v + "}";
        const Spec* vSpec = Find(variantPath, SpecType::Variant);
        if (!vSpec || slot.count(v)) continue;
        auto variant = std::make_unique<PrimSpec>();
        variant->specifier = Specifier::Over;
        variant->name = prim.name;
        PrimSpec& ref = *variant;
        slot[v] = std::move(variant);
        FillPrim(ref, variantPath, *vSpec, depth + 1);
      }
    }
    AddChildren(prim, path, children, depth);
  }

  void AddProperty(PrimSpec& prim, const std::string& primPath, const std::string& name) {
    const std::string path = primPath + "." + name;
    const Spec* spec = Find(path, SpecType::Attribute);
    if (!spec) spec = Find(path, SpecType::Relationship);
    if (!spec) {
      diag_.Warning(Where(primPath), "property '" + name + "' has no spec; skipped");
      return;
    }
    if (prim.FindProperty(name)) return;
    PropertySpec prop;
    prop.name = name;
    prop.isRelationship = spec->type == SpecType::Relationship;
    // The declared type names values, so it is read first.
    ForEachField(*spec, [&](const std::string& field, ValueRep rep) {
      if (field == "typeName") prop.typeName = TextOf(rep);
    });
    std::string scalarType = prop.typeName;
    if (scalarType.size() > 2 && scalarType.compare(scalarType.size() - 2, 2, "[]") == 0)
      scalarType.resize(scalarType.size() - 2);
    ForEachField(*spec, [&](const std::string& field, ValueRep rep) {
      if (field == "typeName" || field == "targetChildren" || field == "connectionChildren") {
        return;
      } else if (field == "custom") {
        Value v;
        prop.custom = values_.ToValue(rep, "", v) && v.AsBool();
      } else if (field == "variability") {
        prop.variability = values_.Enum(rep) == 0 ? Variability::Varying : Variability::Uniform;
      } else if (field == "default") {
        Value v;
        if (values_.ToValue(rep, scalarType, v))
          prop.defaultValue = std::move(v);
        else
          diag_.Warning(Where(primPath), "attribute '" + name + "': a default of crate type " +
                                             std::to_string(rep.Type()) +
                                             " is not supported; dropped");
      } else if (field == "timeSamples") {
        prop.timeSamples = values_.Samples(rep, scalarType);
      } else if (field == "connectionPaths") {
        prop.connections = values_.TextListOp(rep);
      } else if (field == "targetPaths") {
        prop.targets = values_.TextListOp(rep);
      } else if (field == "spline") {
        diag_.Warning(Where(primPath),
                      "attribute '" + name + "': splines are not supported; the spline is ignored");
      } else {
        StoreMetadata(prop.metadata, field, rep, primPath);
      }
    });
    prim.properties.push_back(std::move(prop));
  }

  const CrateFile& file_;
  crate::ValueReader values_;
  Diagnostics& diag_;
  std::vector<int32_t> specOfPath_;
  std::unordered_map<std::string, uint32_t> pathByText_;
};

}  // namespace

bool LooksLikeCrate(std::string_view head) { return head.substr(0, 8) == "PXR-USDC"; }

std::unique_ptr<Layer> ReadCrate(std::string_view bytes, const std::string& identifier,
                                 Diagnostics& diag) {
  SourceLocation whole;
  whole.file = identifier;
  try {
    CrateFile file(std::make_shared<const std::string>(bytes), identifier);
    return LayerBuilder(file, diag).Build();
  } catch (const ParseError& e) {
    diag.Error(e.where, e.what());
  } catch (const std::bad_alloc&) {
    diag.Error(whole, "out of memory while reading the crate layer");
  } catch (const std::exception& e) {
    diag.Error(whole, std::string("internal error while reading the crate layer: ") + e.what());
  }
  return nullptr;
}

std::unique_ptr<Layer> ReadCrateFile(const std::string& path, Diagnostics& diag) {
  MappedFile map;
  std::string error;
  if (!map.Open(path, error)) {
    SourceLocation where;
    where.file = path;
    diag.Error(where, "cannot open layer: " + error);
    return nullptr;
  }
  return ReadCrate(map.bytes(), path, diag);
}

}  // namespace hds
