#include "schemas/crate_writer.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

#include "base/atomic_file.h"
#include "schemas/crate_file.h"
#include "schemas/crate_values.h"
#include "schemas/fast_compression.h"
#include "schemas/integer_coding.h"

namespace hds {

namespace {

using crate::Scalar;
using crate::SpecType;
using crate::Type;
using crate::ValueRep;

struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr uint64_t kArrayBit = uint64_t(1) << 63;
constexpr uint64_t kInlinedBit = uint64_t(1) << 62;
constexpr uint64_t kCompressedBit = uint64_t(1) << 61;

ValueRep Rep(Type t, uint64_t payload, uint64_t flags = 0) {
  return ValueRep{(uint64_t(int(t)) << 48) | (payload & ((uint64_t(1) << 48) - 1)) | flags};
}

uint16_t FloatToHalf(float value) {
  uint32_t f;
  std::memcpy(&f, &value, 4);
  const uint32_t sign = (f >> 16) & 0x8000;
  const uint32_t a = f & 0x7FFFFFFF;
  if (a >= 0x7F800000) return uint16_t(sign | 0x7C00 | (a > 0x7F800000 ? 0x200 : 0));
  if (a >= 0x477FF000) return uint16_t(sign | 0x7C00);  // rounds past the largest half
  if (a < 0x38800000) {                                 // zero and subnormal halves
    float av;
    std::memcpy(&av, &a, 4);
    return uint16_t(sign | uint32_t(std::nearbyint(av * 16777216.0f)));
  }
  uint32_t h = (uint32_t(int(a >> 23) - 127 + 15) << 10) | ((a & 0x7FFFFF) >> 13);
  const uint32_t rest = a & 0x1FFF;
  if (rest > 0x1000 || (rest == 0x1000 && (h & 1))) ++h;  // round to nearest even
  return uint16_t(sign | h);
}

template <class T>
void Append(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

void AppendScalar(std::string& out, Scalar s, double v) {
  switch (s) {
    case Scalar::Bool:
      return Append<uint8_t>(out, v != 0.0);
    case Scalar::UChar:
      return Append<uint8_t>(out, uint8_t(v));
    case Scalar::Int:
      return Append<int32_t>(out, int32_t(v));
    case Scalar::UInt:
      return Append<uint32_t>(out, uint32_t(v));
    case Scalar::Int64:
      return Append<int64_t>(out, int64_t(v));
    case Scalar::UInt64:
      return Append<uint64_t>(out, uint64_t(v));
    case Scalar::Half:
      return Append<uint16_t>(out, FloatToHalf(float(v)));
    case Scalar::Float:
      return Append<float>(out, float(v));
    case Scalar::Double:
      return Append<double>(out, v);
  }
}

// The crate type holding numbers of a USD type name ("point3f" -> Vec3f).
bool NumericTypeFor(const std::string& name, Type& out) {
  static const std::unordered_map<std::string, Type> kScalars = {
      {"bool", Type::Bool},         {"uchar", Type::UChar},       {"int", Type::Int},
      {"uint", Type::UInt},         {"int64", Type::Int64},       {"uint64", Type::UInt64},
      {"half", Type::Half},         {"float", Type::Float},       {"double", Type::Double},
      {"timecode", Type::TimeCode}, {"matrix2d", Type::Matrix2d}, {"matrix3d", Type::Matrix3d},
      {"matrix4d", Type::Matrix4d}, {"frame4d", Type::Matrix4d},  {"quatd", Type::Quatd},
      {"quatf", Type::Quatf},       {"quath", Type::Quath}};
  auto it = kScalars.find(name);
  if (it != kScalars.end()) {
    out = it->second;
    return true;
  }
  // Vectors: Vec2d = 19, then f, h, i; each dimension adds 4.
  auto vec = [&](int n, char precision) {
    const int p = precision == 'd' ? 0 : precision == 'f' ? 1 : precision == 'h' ? 2 : 3;
    out = Type(int(Type::Vec2d) + (n - 2) * 4 + p);
    return true;
  };
  for (const char* base : {"double", "float", "half", "int"}) {
    const std::string b = base;
    if (name.size() == b.size() + 1 && name.compare(0, b.size(), b) == 0 && name.back() >= '2' &&
        name.back() <= '4')
      return vec(name.back() - '0', b == "int" ? 'i' : b[0]);
  }
  for (const char* role : {"point", "normal", "vector", "color", "texCoord"}) {
    const std::string r = role;
    if (name.size() == r.size() + 2 && name.compare(0, r.size(), r) == 0) {
      const char n = name[name.size() - 2], p = name.back();
      if (n >= '2' && n <= '4' && (p == 'd' || p == 'f' || p == 'h')) return vec(n - '0', p);
    }
  }
  return false;
}

class CrateWriter {
 public:
  CrateWriter() {
    out_.assign(88, '\0');  // bootstrap, filled in last
    TokenIndex("");         // token 0: the root's element, never a property name
    paths_.push_back({-1, 0, false, true, {}});
    pathIndex_["/"] = 0;
  }

  std::string Write(const Layer& layer) {
    WritePseudoRoot(layer);
    return Finish();
  }

 private:
  struct PathNode {
    int32_t parent;
    uint32_t token;
    bool property;
    bool inTree;
    std::vector<uint32_t> children;
  };
  using Fields = std::vector<std::pair<std::string, ValueRep>>;

  [[noreturn]] void Fail(const std::string& what) const { throw WriteError(where_ + ": " + what); }

  uint32_t TokenIndex(const std::string& s) {
    auto it = tokenIndex_.find(s);
    if (it != tokenIndex_.end()) return it->second;
    tokens_.push_back(s);
    return tokenIndex_[s] = uint32_t(tokens_.size() - 1);
  }

  uint32_t StringIndex(const std::string& s) {
    auto it = stringIndex_.find(s);
    if (it != stringIndex_.end()) return it->second;
    strings_.push_back(TokenIndex(s));
    return stringIndex_[s] = uint32_t(strings_.size() - 1);
  }

  uint32_t PathIndex(const std::string& text) {
    auto it = pathIndex_.find(text);
    if (it != pathIndex_.end()) return it->second;
    if (text.empty()) {  // the empty path: an index outside the tree
      paths_.push_back({-1, 0, false, false, {}});
      return pathIndex_[text] = uint32_t(paths_.size() - 1);
    }
    if (text[0] != '/') Fail("the relative path '" + text + "' cannot be written to crate");
    std::string parent, element;
    bool property = false;
    if (text.back() == '}') {
      const size_t open = text.rfind('{');
      parent = text.substr(0, open);
      element = text.substr(open);
    } else if (text.back() == ']') {
      Fail("target paths ('" + text + "') cannot be written to crate");
    } else {
      const size_t slash = text.rfind('/');
      const size_t brace = text.rfind('}');
      const size_t sep = brace != std::string::npos && brace > slash ? brace : slash;
      const size_t dot = text.find('.', sep + 1);
      if (dot != std::string::npos) {
        property = true;
        parent = text.substr(0, dot);
        element = text.substr(dot + 1);
      } else {
        parent = sep == 0 ? "/" : text[sep] == '}' ? text.substr(0, sep + 1) : text.substr(0, sep);
        element = text.substr(sep + 1);
      }
    }
    if (element.empty() || parent.empty()) Fail("malformed path '" + text + "'");
    const uint32_t parentIndex = PathIndex(parent);
    const uint32_t index = uint32_t(paths_.size());
    paths_.push_back({int32_t(parentIndex), TokenIndex(element), property, true, {}});
    paths_[parentIndex].children.push_back(index);
    return pathIndex_[text] = index;
  }

  void Align8() { out_.resize((out_.size() + 7) & ~size_t(7), '\0'); }

  // ---- values -----------------------------------------------------------------------------

  ValueRep PackNumbers(const Value& v) {
    Type type;
    if (!NumericTypeFor(v.typeName(), type))
      Fail("numbers of type '" + v.typeName() + "' have no crate type");
    if (type == Type::TimeCode) minor_ = std::max(minor_, 9);
    const crate::NumericType& t = *crate::FindNumeric(int(type));
    const std::vector<double>& nums = v.numbers();
    const size_t n = size_t(t.components);
    auto appendElements = [&](size_t count) {
      for (size_t e = 0; e < count; ++e) {
        const double* x = &nums[e * n];
        if (t.quaternion) {  // ours are real first; GfQuat stores the imaginary part first
          for (int k : {1, 2, 3, 0}) AppendScalar(out_, t.scalar, x[k]);
        } else {
          for (size_t k = 0; k < n; ++k) AppendScalar(out_, t.scalar, x[k]);
        }
      }
    };
    if (!v.isArray()) {
      if (nums.size() != n)
        Fail("a " + v.typeName() + " needs " + std::to_string(n) + " numbers, has " +
             std::to_string(nums.size()));
      if (n == 1 && crate::ScalarBytes(t.scalar) <= 4) {
        std::string bits;
        AppendScalar(bits, t.scalar, nums[0]);
        uint32_t payload = 0;
        std::memcpy(&payload, bits.data(), bits.size());
        return Rep(type, payload, kInlinedBit);
      }
      Align8();
      const uint64_t at = out_.size();
      appendElements(1);
      return Rep(type, at);
    }
    if (nums.size() % n != 0)
      Fail("a " + v.typeName() + "[] holds " + std::to_string(nums.size()) +
           " numbers, not a multiple of " + std::to_string(n));
    const size_t count = nums.size() / n;
    if (count == 0) return Rep(type, 0, kArrayBit);
    Align8();
    const uint64_t at = out_.size();
    Append<uint64_t>(out_, count);
    const bool integral = n == 1 && (t.scalar == Scalar::Int || t.scalar == Scalar::UInt ||
                                     t.scalar == Scalar::Int64 || t.scalar == Scalar::UInt64);
    if (integral && count >= 16) {
      std::string compressed;
      if (crate::ScalarBytes(t.scalar) == 4) {
        std::vector<uint32_t> ints(count);
        for (size_t i = 0; i < count; ++i)
          ints[i] = t.scalar == Scalar::Int ? uint32_t(int32_t(nums[i])) : uint32_t(nums[i]);
        CompressIntegers32(ints.data(), count, compressed);
      } else {
        std::vector<uint64_t> ints(count);
        for (size_t i = 0; i < count; ++i)
          ints[i] = t.scalar == Scalar::Int64 ? uint64_t(int64_t(nums[i])) : uint64_t(nums[i]);
        CompressIntegers64(ints.data(), count, compressed);
      }
      Append<uint64_t>(out_, compressed.size());
      out_ += compressed;
      return Rep(type, at, kArrayBit | kCompressedBit);
    }
    appendElements(count);
    return Rep(type, at, kArrayBit);
  }

  ValueRep PackText(const Value& v) {
    const std::string& name = v.typeName();
    const Type type = name == "string"           ? Type::String
                      : name == "asset"          ? Type::AssetPath
                      : name == "pathExpression" ? Type::PathExpression
                                                 : Type::Token;
    if (type == Type::PathExpression) minor_ = std::max(minor_, 10);
    if (v.isArray()) {
      if (v.strings().empty()) return Rep(type, 0, kArrayBit);
      Align8();
      const uint64_t at = out_.size();
      Append<uint64_t>(out_, v.strings().size());
      // Token arrays hold token indices, the others string indices (as the reader expects).
      for (const std::string& s : v.strings())
        Append<uint32_t>(out_, type == Type::Token ? TokenIndex(s) : StringIndex(s));
      return Rep(type, at, kArrayBit);
    }
    const std::string s = v.strings().empty() ? "" : v.strings()[0];
    if (type == Type::PathExpression) {
      const uint64_t at = out_.size();
      Append<uint32_t>(out_, StringIndex(s));
      return Rep(type, at);
    }
    return Rep(type, type == Type::String ? StringIndex(s) : TokenIndex(s), kInlinedBit);
  }

  // A value embedded in another (dictionary entries): a forward offset past its data, then
  // its rep.
  void AppendNested(const Value& v) {
    const size_t offsetAt = out_.size();
    Append<int64_t>(out_, 0);
    const ValueRep rep = Pack(v);
    const int64_t offset = int64_t(out_.size() - offsetAt);
    std::memcpy(&out_[offsetAt], &offset, 8);
    Append<uint64_t>(out_, rep.bits);
  }

  ValueRep PackDictionary(const Dictionary& d) {
    size_t count = 0;
    for (const auto& [key, v] : d) count += !v.IsEmpty();
    if (count == 0) return Rep(Type::Dictionary, 0, kInlinedBit);
    const uint64_t at = out_.size();
    Append<uint64_t>(out_, count);
    for (const auto& [key, v] : d) {
      if (v.IsEmpty()) continue;
      Append<uint32_t>(out_, StringIndex(key));
      AppendNested(v);
    }
    return Rep(Type::Dictionary, at);
  }

  ValueRep Pack(const Value& v) {
    switch (v.kind()) {
      case Value::Kind::Blocked:
        return Rep(Type::ValueBlock, 0, kInlinedBit);
      case Value::Kind::Number:
        return PackNumbers(v);
      case Value::Kind::Text:
        return PackText(v);
      case Value::Kind::Dictionary:
        return PackDictionary(v.dictionary());
      case Value::Kind::Empty:
        break;
    }
    Fail("an empty value cannot be written");
  }

  template <class T, class Item>
  uint64_t AppendListOp(const ListOp<T>& op, Item item) {
    const uint64_t at = out_.size();
    const std::vector<T>* lists[] = {&op.explicitItems, &op.added,   &op.prepended,
                                     &op.appended,      &op.deleted, &op.ordered};
    const int bits[] = {1, 2, 5, 6, 3, 4};
    uint8_t header = op.isExplicit ? 1 : 0;
    for (int k = 0; k < 6; ++k)
      if (!lists[k]->empty()) header |= uint8_t(1 << bits[k]);
    Append<uint8_t>(out_, header);
    for (const auto* list : lists) {
      if (list->empty()) continue;
      Append<uint64_t>(out_, list->size());
      for (const T& x : *list) item(x);
    }
    return at;
  }

  ValueRep PackTextListOp(const ListOp<std::string>& op, Type type) {
    return Rep(type, AppendListOp(op, [&](const std::string& s) {
                 Append<uint32_t>(out_, type == Type::TokenListOp    ? TokenIndex(s)
                                        : type == Type::StringListOp ? StringIndex(s)
                                                                     : PathIndex(s));
               }));
  }

  ValueRep PackReferences(const ListOp<Reference>& op, bool payloads) {
    return Rep(payloads ? Type::PayloadListOp : Type::ReferenceListOp,
               AppendListOp(op, [&](const Reference& r) {
                 Append<uint32_t>(out_, StringIndex(r.assetPath));
                 Append<uint32_t>(out_, PathIndex(r.primPath));
                 Append<double>(out_, r.layerOffset);
                 Append<double>(out_, r.layerScale);
                 if (!payloads) Append<uint64_t>(out_, 0);  // customData: empty
               }));
  }

  ValueRep PackTokenVector(const std::vector<std::string>& items, Type type = Type::TokenVector) {
    const uint64_t at = out_.size();
    Append<uint64_t>(out_, items.size());
    for (const std::string& s : items)
      Append<uint32_t>(out_, type == Type::TokenVector ? TokenIndex(s) : StringIndex(s));
    return Rep(type, at);
  }

  ValueRep PackTimeSamples(const TimeSamples& samples) {
    const uint64_t at = out_.size();
    // An offset to the times' rep, the rep, an offset to the values' reps, the reps.
    size_t offsetAt = out_.size();
    Append<int64_t>(out_, 0);
    Align8();
    const uint64_t timesAt = out_.size();
    Append<uint64_t>(out_, samples.size());
    for (const auto& [t, v] : samples) Append<double>(out_, t);
    int64_t offset = int64_t(out_.size() - offsetAt);
    std::memcpy(&out_[offsetAt], &offset, 8);
    Append<uint64_t>(out_, Rep(Type::DoubleVector, timesAt).bits);
    offsetAt = out_.size();
    Append<int64_t>(out_, 0);
    std::vector<ValueRep> reps;
    for (const auto& [t, v] : samples) reps.push_back(Pack(v));
    offset = int64_t(out_.size() - offsetAt);
    std::memcpy(&out_[offsetAt], &offset, 8);
    Append<uint64_t>(out_, reps.size());
    for (const ValueRep& r : reps) Append<uint64_t>(out_, r.bits);
    return Rep(Type::TimeSamples, at);
  }

  // ---- specs ------------------------------------------------------------------------------

  // Metadata under the text parser's keys back into crate fields: "doc" is documentation,
  // "prepend key" and friends are the parts of a token list op.
  void AddMetadata(const Dictionary& metadata, Fields& fields) {
    std::map<std::string, ListOp<std::string>> listOps;
    for (const auto& [key, v] : metadata) {
      if (v.IsEmpty()) continue;
      if (key == "doc") {
        fields.emplace_back("documentation", PackText(Value::Text("string", v.AsString())));
        continue;
      }
      const size_t space = key.find(' ');
      if (space != std::string::npos && v.IsText() && v.isArray()) {
        const std::string word = key.substr(0, space), field = key.substr(space + 1);
        ListOp<std::string>& op = listOps[field];
        if (word == "prepend")
          op.prepended = v.strings();
        else if (word == "append")
          op.appended = v.strings();
        else if (word == "delete")
          op.deleted = v.strings();
        else if (word == "add")
          op.added = v.strings();
        else if (word == "reorder")
          op.ordered = v.strings();
        else
          Fail("metadata '" + key + "' cannot be written to crate");
        continue;
      }
      fields.emplace_back(key, Pack(v));
    }
    for (const auto& [field, op] : listOps)
      fields.emplace_back(field, PackTextListOp(op, Type::TokenListOp));
  }

  void AddSpec(const std::string& path, SpecType type, const Fields& fields) {
    crate::Spec spec;
    spec.path = PathIndex(path);
    spec.fieldSet = uint32_t(fieldSets_.size());
    spec.type = type;
    for (const auto& [name, rep] : fields) {
      fieldSets_.push_back(uint32_t(fieldReps_.size()));
      fieldNames_.push_back(TokenIndex(name));
      fieldReps_.push_back(rep.bits);
    }
    fieldSets_.push_back(crate::kFieldSetEnd);
    specs_.push_back(spec);
  }

  static std::vector<std::string> ChildNames(const PrimSpec& prim) {
    std::vector<std::string> names;
    for (const auto& c : prim.children) names.push_back(c->name);
    return names;
  }

  static std::string ChildPath(const std::string& parent, const std::string& name) {
    if (parent == "/") return "/" + name;
    if (parent.back() == '}') return parent + name;
    return parent + "/" + name;
  }

  void WritePseudoRoot(const Layer& layer) {
    where_ = layer.identifier;
    Fields fields;
    AddMetadata(layer.metadata, fields);
    if (!layer.subLayers.empty()) {
      fields.emplace_back("subLayers", PackTokenVector(layer.subLayers, Type::StringVector));
      const uint64_t at = out_.size();
      Append<uint64_t>(out_, layer.subLayers.size());
      for (size_t i = 0; i < layer.subLayers.size(); ++i) {
        const bool has = i < layer.subLayerOffsets.size();
        Append<double>(out_, has ? layer.subLayerOffsets[i].layerOffset : 0.0);
        Append<double>(out_, has ? layer.subLayerOffsets[i].layerScale : 1.0);
      }
      fields.emplace_back("subLayerOffsets", Rep(Type::LayerOffsetVector, at));
    }
    auto order = layer.pseudoRoot.metadata.find("reorder rootPrims");
    if (order != layer.pseudoRoot.metadata.end())
      fields.emplace_back("primOrder", PackTokenVector(order->second.strings()));
    if (!layer.pseudoRoot.children.empty())
      fields.emplace_back("primChildren", PackTokenVector(ChildNames(layer.pseudoRoot)));
    AddSpec("/", SpecType::PseudoRoot, fields);
    for (const auto& child : layer.pseudoRoot.children)
      WritePrim(*child, ChildPath("/", child->name), false);
  }

  void WritePrim(const PrimSpec& prim, const std::string& path, bool isVariant) {
    where_ = path;
    Fields fields;
    if (!isVariant) {
      const uint32_t s = prim.specifier == Specifier::Def    ? 0
                         : prim.specifier == Specifier::Over ? 1
                                                             : 2;
      fields.emplace_back("specifier", Rep(Type::Specifier, s, kInlinedBit));
    }
    if (!prim.typeName.empty())
      fields.emplace_back("typeName", Rep(Type::Token, TokenIndex(prim.typeName), kInlinedBit));
    Dictionary metadata = prim.metadata;
    for (const auto& [key, field] :
         {std::pair<const char*, const char*>{"reorder nameChildren", "primOrder"},
          {"reorder properties", "propertyOrder"}}) {
      auto it = metadata.find(key);
      if (it == metadata.end()) continue;
      fields.emplace_back(field, PackTokenVector(it->second.strings()));
      metadata.erase(it);
    }
    AddMetadata(metadata, fields);
    if (!prim.references.IsEmpty())
      fields.emplace_back("references", PackReferences(prim.references, false));
    if (!prim.payloads.IsEmpty())
      fields.emplace_back("payload", PackReferences(prim.payloads, true));
    if (!prim.inherits.IsEmpty())
      fields.emplace_back("inherits", PackTextListOp(prim.inherits, Type::PathListOp));
    if (!prim.specializes.IsEmpty())
      fields.emplace_back("specializes", PackTextListOp(prim.specializes, Type::PathListOp));
    if (!prim.apiSchemas.IsEmpty())
      fields.emplace_back("apiSchemas", PackTextListOp(prim.apiSchemas, Type::TokenListOp));
    if (!prim.variantSetNames.IsEmpty())
      fields.emplace_back("variantSetNames",
                          PackTextListOp(prim.variantSetNames, Type::StringListOp));
    if (!prim.variantSelections.empty()) {
      const uint64_t at = out_.size();
      Append<uint64_t>(out_, prim.variantSelections.size());
      for (const auto& [set, v] : prim.variantSelections) {
        Append<uint32_t>(out_, StringIndex(set));
        Append<uint32_t>(out_, StringIndex(v));
      }
      fields.emplace_back("variantSelection", Rep(Type::VariantSelectionMap, at));
    }
    std::vector<std::string> propertyNames, setNames;
    for (const PropertySpec& p : prim.properties) propertyNames.push_back(p.name);
    for (const auto& [set, variants] : prim.variantSets) setNames.push_back(set);
    if (!propertyNames.empty()) fields.emplace_back("properties", PackTokenVector(propertyNames));
    if (!setNames.empty()) fields.emplace_back("variantSetChildren", PackTokenVector(setNames));
    if (!prim.children.empty())
      fields.emplace_back("primChildren", PackTokenVector(ChildNames(prim)));
    AddSpec(path, isVariant ? SpecType::Variant : SpecType::Prim, fields);

    for (const PropertySpec& p : prim.properties) WriteProperty(p, path + "." + p.name);
    for (const auto& [set, variants] : prim.variantSets) {
      std::vector<std::string> names;
      for (const auto& [name, spec] : variants) names.push_back(name);
      AddSpec(path + "{" + set + "=}", SpecType::VariantSet,
              {{"variantChildren", PackTokenVector(names)}});
      for (const auto& [name, spec] : variants)
        WritePrim(*spec, path + "{" + set + "=" + name + "}", true);
    }
    for (const auto& child : prim.children) WritePrim(*child, ChildPath(path, child->name), false);
  }

  void WriteProperty(const PropertySpec& p, const std::string& path) {
    where_ = path;
    Fields fields;
    if (!p.isRelationship)
      fields.emplace_back("typeName", Rep(Type::Token, TokenIndex(p.typeName), kInlinedBit));
    if (p.custom) fields.emplace_back("custom", Rep(Type::Bool, 1, kInlinedBit));
    if (p.variability == Variability::Uniform)
      fields.emplace_back("variability", Rep(Type::Variability, 1, kInlinedBit));
    if (p.defaultValue && !p.defaultValue->IsEmpty())
      fields.emplace_back("default", Pack(*p.defaultValue));
    if (!p.timeSamples.empty()) fields.emplace_back("timeSamples", PackTimeSamples(p.timeSamples));
    if (!p.connections.IsEmpty())
      fields.emplace_back("connectionPaths", PackTextListOp(p.connections, Type::PathListOp));
    if (!p.targets.IsEmpty())
      fields.emplace_back("targetPaths", PackTextListOp(p.targets, Type::PathListOp));
    AddMetadata(p.metadata, fields);
    AddSpec(path, p.isRelationship ? SpecType::Relationship : SpecType::Attribute, fields);
  }

  // ---- sections ---------------------------------------------------------------------------

  void AppendInts(const std::vector<uint32_t>& ints) {
    std::string compressed;
    CompressIntegers32(ints.data(), ints.size(), compressed);
    Append<uint64_t>(out_, compressed.size());
    out_ += compressed;
  }

  // Depth first; an entry's jump says where its next sibling is (see CrateFile::ReadPaths).
  void EncodePaths(uint32_t node, std::vector<uint32_t>& indexes, std::vector<uint32_t>& tokens,
                   std::vector<uint32_t>& jumps) {
    const size_t at = indexes.size();
    const PathNode& p = paths_[node];
    indexes.push_back(node);
    tokens.push_back(p.property ? uint32_t(-int32_t(p.token)) : p.token);
    jumps.push_back(p.children.empty() ? uint32_t(-2) : uint32_t(-1));
    for (size_t k = 0; k < p.children.size(); ++k) {
      const size_t childAt = indexes.size();
      EncodePaths(p.children[k], indexes, tokens, jumps);
      if (k + 1 < p.children.size()) {
        const bool hasChild = !paths_[p.children[k]].children.empty();
        jumps[childAt] = hasChild ? uint32_t(indexes.size() - childAt) : 0;
      }
    }
    (void)at;
  }

  std::string Finish() {
    struct Section {
      const char* name;
      uint64_t start, size;
    };
    std::vector<Section> sections;
    auto section = [&](const char* name, auto body) {
      Align8();
      const uint64_t start = out_.size();
      body();
      sections.push_back({name, start, out_.size() - start});
    };
    section("TOKENS", [&] {
      std::string raw;
      for (const std::string& t : tokens_) raw.append(t).push_back('\0');
      std::string compressed;
      FastCompress(raw.data(), raw.size(), compressed);
      Append<uint64_t>(out_, tokens_.size());
      Append<uint64_t>(out_, raw.size());
      Append<uint64_t>(out_, compressed.size());
      out_ += compressed;
    });
    section("STRINGS", [&] {
      Append<uint64_t>(out_, strings_.size());
      for (uint32_t s : strings_) Append<uint32_t>(out_, s);
    });
    section("FIELDS", [&] {
      Append<uint64_t>(out_, fieldNames_.size());
      AppendInts(fieldNames_);
      std::string compressed;
      FastCompress(reinterpret_cast<const char*>(fieldReps_.data()), fieldReps_.size() * 8,
                   compressed);
      Append<uint64_t>(out_, compressed.size());
      out_ += compressed;
    });
    section("FIELDSETS", [&] {
      Append<uint64_t>(out_, fieldSets_.size());
      AppendInts(fieldSets_);
    });
    section("PATHS", [&] {
      std::vector<uint32_t> indexes, tokens, jumps;
      EncodePaths(0, indexes, tokens, jumps);
      Append<uint64_t>(out_, paths_.size());
      Append<uint64_t>(out_, indexes.size());
      AppendInts(indexes);
      AppendInts(tokens);
      AppendInts(jumps);
    });
    section("SPECS", [&] {
      std::vector<uint32_t> paths, sets, types;
      for (const crate::Spec& s : specs_) {
        paths.push_back(s.path);
        sets.push_back(s.fieldSet);
        types.push_back(uint32_t(s.type));
      }
      Append<uint64_t>(out_, specs_.size());
      AppendInts(paths);
      AppendInts(sets);
      AppendInts(types);
    });
    Align8();
    const uint64_t toc = out_.size();
    Append<uint64_t>(out_, sections.size());
    for (const Section& s : sections) {
      char name[16] = {};
      std::strncpy(name, s.name, 15);
      out_.append(name, 16);
      Append<uint64_t>(out_, s.start);
      Append<uint64_t>(out_, s.size);
    }
    std::memcpy(&out_[0], "PXR-USDC", 8);
    out_[8] = 0;
    out_[9] = char(minor_);
    out_[10] = 0;
    std::memcpy(&out_[16], &toc, 8);
    return std::move(out_);
  }

  std::string out_;
  std::string where_;
  int minor_ = 8;  // 0.8.0: payload list ops with layer offsets
  std::vector<std::string> tokens_;
  std::unordered_map<std::string, uint32_t> tokenIndex_;
  std::vector<uint32_t> strings_;
  std::unordered_map<std::string, uint32_t> stringIndex_;
  std::vector<PathNode> paths_;
  std::unordered_map<std::string, uint32_t> pathIndex_;
  std::vector<uint32_t> fieldNames_;
  std::vector<uint64_t> fieldReps_;
  std::vector<uint32_t> fieldSets_;
  std::vector<crate::Spec> specs_;
};

}  // namespace

bool WriteCrateBytes(const Layer& layer, std::string& bytes, std::string& error) {
  try {
    CrateWriter writer;
    bytes = writer.Write(layer);
    return true;
  } catch (const WriteError& e) {
    error = e.what();
  } catch (const std::exception& e) {
    error = std::string("cannot write the crate layer: ") + e.what();
  }
  return false;
}

bool WriteCrateFile(const Layer& layer, const std::string& path, Diagnostics& diag) {
  std::string bytes, error;
  if (!WriteCrateBytes(layer, bytes, error)) {
    diag.Error({path, 0, 0, ""}, "cannot write crate layer: " + error);
    return false;
  }
  return WriteFileAtomically(path, bytes, diag);
}

}  // namespace hds
