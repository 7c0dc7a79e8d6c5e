#include "tests/parser/layer_compare.h"

#include <sstream>

namespace hds::test {

namespace {

bool SameNumber(double a, double b) { return a == b || (a != a && b != b); }

std::string DiffDict(const Dictionary& a, const Dictionary& b, const std::string& where) {
  for (const auto& [k, v] : a) {
    auto it = b.find(k);
    if (it == b.end()) return where + ": key '" + k + "' missing on the right";
    if (v != it->second)
      return where + ": key '" + k + "': " + DescribeValue(v) + " vs " + DescribeValue(it->second);
  }
  for (const auto& [k, v] : b)
    if (!a.count(k)) return where + ": key '" + k + "' missing on the left";
  return "";
}

template <class T>
std::string Join(const std::vector<T>& v);

template <>
std::string Join(const std::vector<std::string>& v) {
  std::string s = "[";
  for (const auto& x : v) s += x + ",";
  return s + "]";
}

template <>
std::string Join(const std::vector<Reference>& v) {
  std::ostringstream s;
  s << "[";
  for (const auto& r : v)
    s << "@" << r.assetPath << "@<" << r.primPath << ">(" << r.layerOffset << "," << r.layerScale
      << "),";
  s << "]";
  return s.str();
}

bool SameItems(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  return a == b;
}

bool SameItems(const std::vector<Reference>& a, const std::vector<Reference>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i]) || !SameNumber(a[i].layerOffset, b[i].layerOffset) ||
        !SameNumber(a[i].layerScale, b[i].layerScale))
      return false;
  return true;
}

template <class T>
std::string DiffListOp(const ListOp<T>& a, const ListOp<T>& b, const std::string& where) {
  if (a.isExplicit != b.isExplicit) return where + ": explicit flag differs";
  const std::pair<const char*, std::pair<const std::vector<T>*, const std::vector<T>*>> parts[] = {
      {"explicit", {&a.explicitItems, &b.explicitItems}},
      {"prepend", {&a.prepended, &b.prepended}},
      {"append", {&a.appended, &b.appended}},
      {"delete", {&a.deleted, &b.deleted}},
      {"add", {&a.added, &b.added}},
      {"reorder", {&a.ordered, &b.ordered}}};
  for (const auto& [name, lists] : parts)
    if (!SameItems(*lists.first, *lists.second))
      return where + " " + name + ": " + Join(*lists.first) + " vs " + Join(*lists.second);
  return "";
}

std::string DiffProperty(const PropertySpec& a, const PropertySpec& b, const std::string& where) {
  const std::string w = where + "." + a.name;
  if (a.name != b.name) return where + ": property '" + a.name + "' vs '" + b.name + "'";
  if (a.isRelationship != b.isRelationship) return w + ": relationship flag differs";
  if (a.custom != b.custom) return w + ": custom differs";
  if (a.variability != b.variability) return w + ": variability differs";
  if (a.typeName != b.typeName) return w + ": type '" + a.typeName + "' vs '" + b.typeName + "'";
  if (a.defaultValue.has_value() != b.defaultValue.has_value())
    return w + ": default authored on one side only";
  if (a.defaultValue && *a.defaultValue != *b.defaultValue)
    return w + ": default " + DescribeValue(*a.defaultValue) + " vs " +
           DescribeValue(*b.defaultValue);
  if (a.timeSamples.size() != b.timeSamples.size()) return w + ": time sample count differs";
  for (auto ia = a.timeSamples.begin(), ib = b.timeSamples.begin(); ia != a.timeSamples.end();
       ++ia, ++ib) {
    if (ia->first != ib->first) return w + ": time sample times differ";
    if (ia->second != ib->second)
      return w + ": sample at " + std::to_string(ia->first) + ": " + DescribeValue(ia->second) +
             " vs " + DescribeValue(ib->second);
  }
  std::string d = DiffListOp(a.connections, b.connections, w + " connections");
  if (d.empty()) d = DiffListOp(a.targets, b.targets, w + " targets");
  if (d.empty()) d = DiffDict(a.metadata, b.metadata, w + " metadata");
  return d;
}

std::string DiffPrim(const PrimSpec& a, const PrimSpec& b, const std::string& path) {
  if (a.specifier != b.specifier) return path + ": specifier differs";
  if (a.typeName != b.typeName) return path + ": type '" + a.typeName + "' vs '" + b.typeName + "'";
  if (a.name != b.name) return path + ": name '" + a.name + "' vs '" + b.name + "'";
  std::string d = DiffDict(a.metadata, b.metadata, path + " metadata");
  if (d.empty()) d = DiffListOp(a.references, b.references, path + " references");
  if (d.empty()) d = DiffListOp(a.payloads, b.payloads, path + " payload");
  if (d.empty()) d = DiffListOp(a.inherits, b.inherits, path + " inherits");
  if (d.empty()) d = DiffListOp(a.specializes, b.specializes, path + " specializes");
  if (d.empty()) d = DiffListOp(a.apiSchemas, b.apiSchemas, path + " apiSchemas");
  if (d.empty()) d = DiffListOp(a.variantSetNames, b.variantSetNames, path + " variantSets");
  if (!d.empty()) return d;
  if (a.variantSelections != b.variantSelections) return path + ": variant selections differ";
  if (a.properties.size() != b.properties.size())
    return path + ": " + std::to_string(a.properties.size()) + " vs " +
           std::to_string(b.properties.size()) + " properties";
  for (size_t i = 0; i < a.properties.size(); ++i)
    if (std::string p = DiffProperty(a.properties[i], b.properties[i], path); !p.empty()) return p;
  if (a.children.size() != b.children.size())
    return path + ": " + std::to_string(a.children.size()) + " vs " +
           std::to_string(b.children.size()) + " children";
  for (size_t i = 0; i < a.children.size(); ++i) {
    const std::string child = (path == "/" ? "/" : path + "/") + a.children[i]->name;
    if (std::string c = DiffPrim(*a.children[i], *b.children[i], child); !c.empty()) return c;
  }
  if (a.variantSets.size() != b.variantSets.size()) return path + ": variant set count differs";
  for (auto sa = a.variantSets.begin(), sb = b.variantSets.begin(); sa != a.variantSets.end();
       ++sa, ++sb) {
    if (sa->first != sb->first || sa->second.size() != sb->second.size())
      return path + ": variant set '" + sa->first + "' differs";
    for (auto va = sa->second.begin(), vb = sb->second.begin(); va != sa->second.end();
         ++va, ++vb) {
      if (va->first != vb->first || !va->second || !vb->second)
        return path + ": variants of '" + sa->first + "' differ";
      const std::string vp = path + "{" + sa->first + "=" + va->first + "}";
      if (std::string v = DiffPrim(*va->second, *vb->second, vp); !v.empty()) return v;
    }
  }
  return "";
}

}  // namespace

std::string DescribeValue(const Value& v) {
  std::ostringstream s;
  s.precision(17);
  switch (v.kind()) {
    case Value::Kind::Empty:
      return "<empty>";
    case Value::Kind::Blocked:
      return "None";
    case Value::Kind::Dictionary:
      s << "dictionary(" << v.dictionary().size() << ")";
      break;
    case Value::Kind::Number:
      s << v.typeName() << (v.isArray() ? "[]" : "") << "{";
      for (size_t i = 0; i < v.numbers().size() && i < 8; ++i) s << v.numbers()[i] << " ";
      if (v.numbers().size() > 8) s << "... (" << v.numbers().size() << ")";
      s << "}";
      break;
    case Value::Kind::Text:
      s << v.typeName() << (v.isArray() ? "[]" : "") << "{";
      for (size_t i = 0; i < v.strings().size() && i < 8; ++i) s << "'" << v.strings()[i] << "' ";
      s << "}";
      break;
  }
  return s.str();
}

std::string DiffLayers(const Layer& a, const Layer& b) {
  std::string d = DiffDict(a.metadata, b.metadata, "layer metadata");
  if (!d.empty()) return d;
  if (a.subLayers != b.subLayers) return "subLayers differ";
  for (size_t i = 0; i < a.subLayers.size(); ++i) {
    const Reference ra = i < a.subLayerOffsets.size() ? a.subLayerOffsets[i] : Reference{};
    const Reference rb = i < b.subLayerOffsets.size() ? b.subLayerOffsets[i] : Reference{};
    if (!SameNumber(ra.layerOffset, rb.layerOffset) || !SameNumber(ra.layerScale, rb.layerScale))
      return "subLayer offset of '" + a.subLayers[i] + "' differs";
  }
  return DiffPrim(a.pseudoRoot, b.pseudoRoot, "/");
}

}  // namespace hds::test
