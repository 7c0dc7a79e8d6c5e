#include "schemas/usda_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "base/atomic_file.h"
#include "base/usda_types.h"

namespace hds {

namespace {

bool IsIdentStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
         static_cast<unsigned char>(c) >= 0x80;
}
bool IsIdentChar(char c) { return IsIdentStart(c) || (c >= '0' && c <= '9'); }

// What the parser reads back as one (optionally ':'-namespaced) identifier.
bool IsIdentifier(const std::string& s, bool allowNamespaces) {
  if (s.empty() || !IsIdentStart(s[0])) return false;
  for (size_t i = 1; i < s.size(); ++i) {
    if (IsIdentChar(s[i])) continue;
    if (allowNamespaces && s[i] == ':' && i + 1 < s.size() && IsIdentStart(s[i + 1])) continue;
    return false;
  }
  return true;
}

// Metadata keys this writer emits from dedicated Layer/PrimSpec fields instead.
bool IsPrimFieldKey(const std::string& key) {
  return key == "references" || key == "payload" || key == "inherits" || key == "specializes" ||
         key == "apiSchemas" || key == "variantSets" || key == "variants";
}

// `reorder nameChildren/properties` statements in a prim body are kept by the parser as prim
// metadata of that name holding a token array.
bool IsBodyReorder(const std::string& key, const Value& v) {
  return (key == "reorder nameChildren" || key == "reorder properties") && v.IsText() &&
         v.isArray() && v.typeName() == "token";
}

// Keys the parser stores with their list-op keyword ("prepend foo").
bool IsWritableMetadataKey(const std::string& key) {
  const size_t space = key.find(' ');
  if (space == std::string::npos) return IsIdentifier(key, true);
  const std::string op = key.substr(0, space);
  if (op != "prepend" && op != "append" && op != "delete" && op != "add" && op != "reorder")
    return false;
  return IsIdentifier(key.substr(space + 1), true);
}

class UsdaWriterImpl {
 public:
  std::string Write(const Layer& layer) {
    out_ = "#usda 1.0\n";
    WriteLayerMetadata(layer);
    const auto reorder = layer.pseudoRoot.metadata.find("reorder rootPrims");
    if (reorder != layer.pseudoRoot.metadata.end() && reorder->second.IsText()) {
      out_ += "\nreorder rootPrims = ";
      WriteValue(reorder->second, 0);
      out_ += "\n";
    }
    for (const auto& child : layer.pseudoRoot.children) {
      out_ += "\n";
      WritePrim(*child, 0);
    }
    return std::move(out_);
  }

 private:
  void Indent(int level) { out_.append(size_t(level) * 4, ' '); }

  void WriteNumber(double d) {
    if (std::isnan(d)) {
      out_ += "nan";
      return;
    }
    if (std::isinf(d)) {
      out_ += d < 0 ? "-inf" : "inf";
      return;
    }
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof(buf), d);  // shortest form that reads back exactly
    out_.append(buf, r.ptr);
  }

  void WriteString(const std::string& s) {
    static const char* kHex = "0123456789abcdef";
    out_ += '"';
    for (char c : s) {
      const unsigned char u = static_cast<unsigned char>(c);
      switch (c) {
        case '"':
          out_ += "\\\"";
          break;
        case '\\':
          out_ += "\\\\";
          break;
        case '\n':
          out_ += "\\n";
          break;
        case '\r':
          out_ += "\\r";
          break;
        case '\t':
          out_ += "\\t";
          break;
        default:
          if (u < 0x20 || u == 0x7f) {
            out_ += "\\x";
            out_ += kHex[u >> 4];
            out_ += kHex[u & 15];
          } else {
            out_ += c;
          }
      }
    }
    out_ += '"';
  }

  void WriteAsset(const std::string& s) {
    if (s.find('@') == std::string::npos && s.find('\n') == std::string::npos) {
      out_ += '@';
      out_ += s;
      out_ += '@';
      return;
    }
    out_ += "@@@";
    for (size_t i = 0; i < s.size(); ++i) {
      if (s.compare(i, 3, "@@@") == 0) {
        out_ += "\\@@@";
        i += 2;
      } else {
        out_ += s[i];
      }
    }
    out_ += "@@@";
  }

  void WritePath(const std::string& p) {
    out_ += '<';
    out_ += p;
    out_ += '>';
  }

  // One element of `tupleSize` numbers starting at `first`; matrices as rows.
  void WriteTuple(const std::vector<double>& n, size_t first, int tupleSize, int rows,
                  bool isBool) {
    const size_t count = std::min(size_t(tupleSize), n.size() - first);
    if (tupleSize == 1) {
      if (isBool && (n[first] == 0.0 || n[first] == 1.0))
        out_ += n[first] != 0.0 ? "true" : "false";
      else
        WriteNumber(n[first]);
      return;
    }
    const size_t perRow = rows > 0 ? size_t(rows) : count;
    if (rows > 0) out_ += '(';
    for (size_t r = 0; r * perRow < count; ++r) {
      if (r > 0) out_ += ", ";
      out_ += '(';
      for (size_t i = r * perRow; i < std::min(count, (r + 1) * perRow); ++i) {
        if (i > r * perRow) out_ += ", ";
        WriteNumber(n[first + i]);
      }
      out_ += ')';
    }
    if (rows > 0) out_ += ')';
  }

  void WriteTextAtom(const Value& v, const std::string& s) {
    if (v.typeName() == "asset")
      WriteAsset(s);
    else
      WriteString(s);
  }

  void WriteValue(const Value& v, int level) {
    switch (v.kind()) {
      case Value::Kind::Empty:
      case Value::Kind::Blocked:
        out_ += "None";
        return;
      case Value::Kind::Dictionary:
        WriteDictionary(v.dictionary(), level);
        return;
      case Value::Kind::Text:
        if (!v.isArray()) {
          WriteTextAtom(v, v.strings().empty() ? std::string() : v.strings()[0]);
          return;
        }
        out_ += '[';
        for (size_t i = 0; i < v.strings().size(); ++i) {
          if (i > 0) out_ += ", ";
          WriteTextAtom(v, v.strings()[i]);
        }
        out_ += ']';
        return;
      case Value::Kind::Number: {
        const UsdaTypeInfo type = LookupUsdaType(v.typeName());
        const int tuple = v.TupleSize();
        const bool isBool = v.typeName() == "bool";
        const std::vector<double>& n = v.numbers();
        if (!v.isArray()) {
          if (n.empty())
            out_ += "None";
          else
            WriteTuple(n, 0, tuple, type.matrixRows, isBool);
          return;
        }
        out_ += '[';
        for (size_t i = 0; i < n.size(); i += size_t(tuple)) {
          if (i > 0) out_ += ", ";
          WriteTuple(n, i, tuple, type.matrixRows, isBool);
        }
        out_ += ']';
        return;
      }
    }
  }

  static std::string DictEntryType(const Value& v) {
    if (v.kind() == Value::Kind::Dictionary) return "dictionary";
    std::string t = v.typeName();
    if (t.empty()) t = v.kind() == Value::Kind::Number ? "double" : "string";
    return v.isArray() ? t + "[]" : t;
  }

  void WriteDictionary(const Dictionary& dict, int level) {
    if (dict.empty()) {
      out_ += "{\n";
      Indent(level);
      out_ += "}";
      return;
    }
    out_ += "{\n";
    for (const auto& [key, v] : dict) {
      if (v.IsEmpty()) continue;
      Indent(level + 1);
      out_ += DictEntryType(v);
      out_ += ' ';
      if (IsIdentifier(key, true))
        out_ += key;
      else
        WriteString(key);
      out_ += " = ";
      WriteValue(v, level + 1);
      out_ += '\n';
    }
    Indent(level);
    out_ += '}';
  }

  // A metadata value. Keys the parser does not know get their type from how the value is
  // written, so tokens of unknown keys are written bare (the parser reads them as tokens).
  void WriteMetadataEntry(const std::string& key, const Value& v, int level) {
    if (v.IsEmpty() || !IsWritableMetadataKey(key)) return;
    Indent(level);
    out_ += key;
    out_ += " = ";
    WriteValue(v, level);
    out_ += '\n';
  }

  void WriteLayerOffset(const Reference& r) {
    if (r.layerOffset == 0.0 && r.layerScale == 1.0) return;
    out_ += " (";
    bool any = false;
    if (r.layerOffset != 0.0) {
      out_ += "offset = ";
      WriteNumber(r.layerOffset);
      any = true;
    }
    if (r.layerScale != 1.0) {
      if (any) out_ += "; ";
      out_ += "scale = ";
      WriteNumber(r.layerScale);
    }
    out_ += ')';
  }

  void WriteReference(const Reference& r) {
    if (!r.assetPath.empty() || r.primPath.empty()) WriteAsset(r.assetPath);
    if (!r.primPath.empty()) WritePath(r.primPath);
    WriteLayerOffset(r);
  }

  void WriteLayerMetadata(const Layer& layer) {
    bool any = !layer.subLayers.empty();
    for (const auto& [key, v] : layer.metadata)
      if (!v.IsEmpty() && key != "subLayers" && IsWritableMetadataKey(key)) any = true;
    if (!any) return;
    out_ += "(\n";
    for (const auto& [key, v] : layer.metadata)
      if (key != "subLayers") WriteMetadataEntry(key, v, 1);
    if (!layer.subLayers.empty()) {
      out_ += "    subLayers = [\n";
      for (size_t i = 0; i < layer.subLayers.size(); ++i) {
        out_ += "        ";
        Reference r;
        if (i < layer.subLayerOffsets.size()) r = layer.subLayerOffsets[i];
        WriteAsset(layer.subLayers[i]);
        WriteLayerOffset(r);
        out_ += i + 1 < layer.subLayers.size() ? ",\n" : "\n";
      }
      out_ += "    ]\n";
    }
    out_ += ")\n";
  }

  template <class T, class WriteItem>
  void WriteListOp(const std::string& key, const ListOp<T>& op, int level, WriteItem&& item,
                   const char* explicitEmpty = "[]") {
    auto list = [&](const char* keyword, const std::vector<T>& items, bool always) {
      if (items.empty() && !always) return;
      Indent(level);
      if (*keyword) {
        out_ += keyword;
        out_ += ' ';
      }
      out_ += key;
      out_ += " = ";
      if (items.empty()) {
        out_ += explicitEmpty;
      } else {
        out_ += '[';
        for (size_t i = 0; i < items.size(); ++i) {
          if (i > 0) out_ += ", ";
          item(items[i]);
        }
        out_ += ']';
      }
      out_ += '\n';
    };
    if (op.isExplicit) list("", op.explicitItems, true);
    list("delete", op.deleted, false);
    list("add", op.added, false);
    list("prepend", op.prepended, false);
    list("append", op.appended, false);
    list("reorder", op.ordered, false);
  }

  bool HasPrimMetadata(const PrimSpec& p) const {
    for (const auto& [key, v] : p.metadata)
      if (!v.IsEmpty() && !IsPrimFieldKey(key) && !IsBodyReorder(key, v) &&
          IsWritableMetadataKey(key))
        return true;
    return !p.references.IsEmpty() || !p.payloads.IsEmpty() || !p.inherits.IsEmpty() ||
           !p.specializes.IsEmpty() || !p.apiSchemas.IsEmpty() || !p.variantSetNames.IsEmpty() ||
           !p.variantSelections.empty();
  }

  void WritePrimMetadata(const PrimSpec& p, int level) {
    out_ += " (\n";
    for (const auto& [key, v] : p.metadata)
      if (!IsPrimFieldKey(key) && !IsBodyReorder(key, v)) WriteMetadataEntry(key, v, level + 1);
    auto ref = [&](const Reference& r) { WriteReference(r); };
    auto path = [&](const std::string& s) { WritePath(s); };
    auto str = [&](const std::string& s) { WriteString(s); };
    WriteListOp("references", p.references, level + 1, ref);
    WriteListOp("payload", p.payloads, level + 1, ref);
    WriteListOp("inherits", p.inherits, level + 1, path);
    WriteListOp("specializes", p.specializes, level + 1, path);
    WriteListOp("apiSchemas", p.apiSchemas, level + 1, str);
    WriteListOp("variantSets", p.variantSetNames, level + 1, str);
    if (!p.variantSelections.empty()) {
      Indent(level + 1);
      out_ += "variants = {\n";
      for (const auto& [set, sel] : p.variantSelections) {
        Indent(level + 2);
        out_ += "string ";
        if (IsIdentifier(set, true))
          out_ += set;
        else
          WriteString(set);
        out_ += " = ";
        WriteString(sel);
        out_ += '\n';
      }
      Indent(level + 1);
      out_ += "}\n";
    }
    Indent(level);
    out_ += ')';
  }

  void WritePropertyMetadata(const PropertySpec& prop, int level) {
    bool any = false;
    for (const auto& [key, v] : prop.metadata)
      if (!v.IsEmpty() && IsWritableMetadataKey(key)) any = true;
    if (!any) return;
    out_ += " (\n";
    for (const auto& [key, v] : prop.metadata) WriteMetadataEntry(key, v, level + 1);
    Indent(level);
    out_ += ')';
  }

  void WriteQualifiers(const PropertySpec& prop, const char* listOp) {
    if (*listOp) {
      out_ += listOp;
      out_ += ' ';
    }
    if (prop.custom) out_ += "custom ";
    if (prop.variability == Variability::Uniform) out_ += "uniform ";
  }

  void WriteAttribute(const PropertySpec& prop, int level) {
    const std::string type = prop.typeName.empty() ? "token" : prop.typeName;
    auto head = [&](const char* listOp, const char* suffix) {
      Indent(level);
      WriteQualifiers(prop, listOp);
      out_ += type;
      out_ += ' ';
      out_ += prop.name;
      out_ += suffix;
    };
    head("", "");
    if (prop.defaultValue && !prop.defaultValue->IsEmpty()) {
      out_ += " = ";
      WriteValue(*prop.defaultValue, level);
    }
    WritePropertyMetadata(prop, level);
    out_ += '\n';
    if (!prop.timeSamples.empty()) {
      head("", ".timeSamples = {\n");
      for (const auto& [t, v] : prop.timeSamples) {
        Indent(level + 1);
        WriteNumber(t);
        out_ += ": ";
        WriteValue(v, level + 1);
        out_ += ",\n";
      }
      Indent(level);
      out_ += "}\n";
    }
    const ListOp<std::string>& c = prop.connections;
    auto connect = [&](const char* listOp, const std::vector<std::string>& items, bool always) {
      if (items.empty() && !always) return;
      head(listOp, ".connect = ");
      WritePathList(items, "None");
      out_ += '\n';
    };
    if (c.isExplicit) connect("", c.explicitItems, true);
    connect("delete", c.deleted, false);
    connect("add", c.added, false);
    connect("prepend", c.prepended, false);
    connect("append", c.appended, false);
    connect("reorder", c.ordered, false);
  }

  void WritePathList(const std::vector<std::string>& items, const char* empty) {
    if (items.empty()) {
      out_ += empty;
    } else if (items.size() == 1) {
      WritePath(items[0]);
    } else {
      out_ += '[';
      for (size_t i = 0; i < items.size(); ++i) {
        if (i > 0) out_ += ", ";
        WritePath(items[i]);
      }
      out_ += ']';
    }
  }

  void WriteRelationship(const PropertySpec& prop, int level) {
    const ListOp<std::string>& t = prop.targets;
    Indent(level);
    WriteQualifiers(prop, "");
    out_ += "rel ";
    out_ += prop.name;
    if (t.isExplicit) {
      out_ += " = ";
      WritePathList(t.explicitItems, "None");
    }
    WritePropertyMetadata(prop, level);
    out_ += '\n';
    auto edit = [&](const char* listOp, const std::vector<std::string>& items) {
      if (items.empty()) return;
      Indent(level);
      WriteQualifiers(prop, listOp);
      out_ += "rel ";
      out_ += prop.name;
      out_ += " = ";
      WritePathList(items, "None");
      out_ += '\n';
    };
    edit("delete", t.deleted);
    edit("add", t.added);
    edit("prepend", t.prepended);
    edit("append", t.appended);
    edit("reorder", t.ordered);
  }

  void WriteBody(const PrimSpec& p, int level) {
    for (const auto& [key, v] : p.metadata) {
      if (!IsBodyReorder(key, v)) continue;
      Indent(level);
      out_ += key;
      out_ += " = ";
      WriteValue(v, level);
      out_ += '\n';
    }
    for (const PropertySpec& prop : p.properties) {
      if (prop.isRelationship)
        WriteRelationship(prop, level);
      else
        WriteAttribute(prop, level);
    }
    for (size_t i = 0; i < p.children.size(); ++i) {
      if (i > 0 || !p.properties.empty()) out_ += '\n';
      WritePrim(*p.children[i], level);
    }
    for (const auto& [set, variants] : p.variantSets) {
      out_ += '\n';
      Indent(level);
      out_ += "variantSet ";
      WriteString(set);
      out_ += " = {\n";
      for (const auto& [name, spec] : variants) {
        Indent(level + 1);
        WriteString(name);
        if (spec && HasPrimMetadata(*spec)) WritePrimMetadata(*spec, level + 1);
        out_ += " {\n";
        if (spec) WriteBody(*spec, level + 2);
        Indent(level + 1);
        out_ += "}\n";
      }
      Indent(level);
      out_ += "}\n";
    }
  }

  void WritePrim(const PrimSpec& p, int level) {
    Indent(level);
    out_ += p.specifier == Specifier::Def     ? "def"
            : p.specifier == Specifier::Class ? "class"
                                              : "over";
    if (!p.typeName.empty()) {
      out_ += ' ';
      out_ += p.typeName;
    }
    out_ += ' ';
    WriteString(p.name);
    if (HasPrimMetadata(p)) WritePrimMetadata(p, level);
    out_ += '\n';
    Indent(level);
    out_ += "{\n";
    WriteBody(p, level + 1);
    Indent(level);
    out_ += "}\n";
  }

  std::string out_;
};

}  // namespace

std::string WriteUsdaString(const Layer& layer) {
  UsdaWriterImpl writer;
  return writer.Write(layer);
}

bool WriteUsdaFile(const Layer& layer, const std::string& path, Diagnostics& diag) {
  SourceLocation where;
  where.file = path;
  std::string text;
  try {
    text = WriteUsdaString(layer);
  } catch (const std::exception& e) {
    diag.Error(where, std::string("cannot write layer: ") + e.what());
    return false;
  }

  return WriteFileAtomically(path, text, diag);
}

}  // namespace hds
