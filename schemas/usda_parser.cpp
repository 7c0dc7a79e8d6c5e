#include "schemas/usda_parser.h"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <new>
#include <utility>

#include "base/interrupt.h"
#include "base/memory_budget.h"
#include "base/usda_types.h"
#include "schemas/usda_scanner.h"

namespace hds {

namespace {

enum class ListOpKind { None, Explicit, Prepend, Append, Delete, Add, Reorder };

ListOpKind ListOpFromWord(std::string_view w) {
  if (w == "prepend") return ListOpKind::Prepend;
  if (w == "append") return ListOpKind::Append;
  if (w == "delete") return ListOpKind::Delete;
  if (w == "add") return ListOpKind::Add;
  if (w == "reorder") return ListOpKind::Reorder;
  return ListOpKind::None;
}

const char* ListOpWord(ListOpKind k) {
  switch (k) {
    case ListOpKind::Prepend:
      return "prepend";
    case ListOpKind::Append:
      return "append";
    case ListOpKind::Delete:
      return "delete";
    case ListOpKind::Add:
      return "add";
    case ListOpKind::Reorder:
      return "reorder";
    default:
      return "";
  }
}

template <class T>
void AssignListOp(ListOp<T>& op, ListOpKind kind, std::vector<T> items) {
  switch (kind) {
    case ListOpKind::None:
    case ListOpKind::Explicit:
      op.isExplicit = true;
      op.explicitItems = std::move(items);
      break;
    case ListOpKind::Prepend:
      op.prepended = std::move(items);
      break;
    case ListOpKind::Append:
      op.appended = std::move(items);
      break;
    case ListOpKind::Delete:
      op.deleted = std::move(items);
      break;
    case ListOpKind::Add:
      op.added = std::move(items);
      break;
    case ListOpKind::Reorder:
      op.ordered = std::move(items);
      break;
  }
}

// Types of the metadata fields USD defines (prim, property and layer share one table: no key
// means different things in different places). Unlisted keys get a type from their value.
const char* KnownMetadataType(std::string_view key) {
  static const std::pair<const char*, const char*> kTable[] = {
      {"kind", "token"},
      {"active", "bool"},
      {"instanceable", "bool"},
      {"inactiveIds", "int64[]"},
      {"hidden", "bool"},
      {"doc", "string"},
      {"comment", "string"},
      {"documentation", "string"},
      {"customData", "dictionary"},
      {"assetInfo", "dictionary"},
      {"sdrMetadata", "dictionary"},
      {"clips", "dictionary"},
      {"customLayerData", "dictionary"},
      {"expressionVariables", "dictionary"},
      {"displayName", "string"},
      {"displayGroup", "string"},
      {"permission", "token"},
      {"symmetryFunction", "token"},
      {"interpolation", "token"},
      {"elementSize", "int"},
      {"connectability", "token"},
      {"renderType", "token"},
      {"colorSpace", "token"},
      {"allowedTokens", "token[]"},
      {"bindMaterialAs", "token"},
      {"defaultPrim", "token"},
      {"upAxis", "token"},
      {"metersPerUnit", "double"},
      {"kilogramsPerUnit", "double"},
      {"startTimeCode", "double"},
      {"endTimeCode", "double"},
      {"startFrame", "double"},
      {"endFrame", "double"},
      {"timeCodesPerSecond", "double"},
      {"framesPerSecond", "double"},
      {"owner", "string"},
      {"colorConfiguration", "asset"},
      {"colorManagementSystem", "token"},
      {"renderSettingsPrimPath", "string"},
  };
  for (const auto& e : kTable)
    if (key == e.first) return e.second;
  return nullptr;
}

// A value as written, before it is checked against its declared type: numbers and texts
// flattened, with the shape that was seen.
struct RawValue {
  enum class Top { Atom, Tuple, Array, Blocked };
  Top top = Top::Atom;
  std::vector<double> numbers;
  std::vector<std::string> texts;
  bool sawNumber = false;
  bool sawText = false;
  bool sawAsset = false;
  bool sawIdentifier = false;
  bool sawPath = false;
  bool sawBool = false;
  bool mixedElements = false;  // atoms and tuples, or tuples of different sizes
  bool tupleElements = false;  // elements (or the scalar) are tuples
  bool nestedTuples = false;   // tuples of tuples (matrices)
  size_t elements = 0;         // array length
  int numbersPerElement = -1;
  int innerTupleSize = 0;  // rows of a nested tuple

  std::string Describe() const {
    if (top == Top::Blocked) return "None";
    auto atom = [&](bool plural) -> std::string {
      if (sawText || sawAsset || sawPath || sawIdentifier) {
        if (sawNumber) return plural ? "mixed values" : "a mixed value";
        if (sawAsset) return plural ? "asset paths" : "an asset path";
        if (sawPath) return plural ? "paths" : "a path";
        return plural ? "strings" : "a string";
      }
      if (tupleElements) {
        if (mixedElements) return plural ? "tuples of different sizes" : "a ragged tuple";
        std::string n = std::to_string(numbersPerElement);
        if (nestedTuples)
          n = std::to_string(innerTupleSize) + "x" +
              std::to_string(innerTupleSize ? numbersPerElement / innerTupleSize : 0);
        return plural ? n + "-tuples" : "a " + n + "-tuple";
      }
      return sawBool ? (plural ? "bools" : "a bool") : (plural ? "numbers" : "a number");
    };
    if (top == Top::Array) return elements == 0 ? "an empty array" : "an array of " + atom(true);
    return atom(false);
  }
};

std::string DescribeType(const std::string& typeName, bool isArray) {
  const UsdaTypeInfo t = LookupUsdaType(typeName);
  std::string what;
  if (t.valueClass == UsdaValueClass::Text) {
    what = isArray ? "an array of strings" : (typeName == "asset" ? "an asset path" : "a string");
  } else if (t.valueClass == UsdaValueClass::Opaque) {
    what = "no value";
  } else if (t.tupleSize == 1) {
    what = isArray ? "an array of numbers" : "a number";
  } else {
    const std::string n = std::to_string(t.tupleSize);
    what = isArray ? "an array of " + n + "-tuples" : "a " + n + "-tuple";
  }
  return typeName + (isArray ? "[]" : "") + " (" + what + ")";
}

// Checks a raw value against its declared type and moves it into `out`.
// Moves the contents out only on success, so that a refused `raw` can still be described.
bool ConvertRaw(RawValue& raw, const std::string& typeName, bool isArray, Value& out) {
  if (raw.top == RawValue::Top::Blocked) {
    out = Value::Blocked();
    return true;
  }
  const UsdaTypeInfo type = LookupUsdaType(typeName);
  UsdaValueClass cls = type.valueClass;
  const bool anyText = raw.sawText || raw.sawAsset || raw.sawPath || raw.sawIdentifier;
  if (cls == UsdaValueClass::Unknown)
    cls = anyText ? UsdaValueClass::Text : UsdaValueClass::Numeric;
  if (cls == UsdaValueClass::Opaque || cls == UsdaValueClass::Dictionary) return false;
  if (isArray != (raw.top == RawValue::Top::Array)) return false;
  if (cls == UsdaValueClass::Text) {
    if (raw.sawNumber || raw.tupleElements) return false;
    if (isArray)
      out = Value::Texts(typeName, std::move(raw.texts), true);
    else if (raw.texts.size() == 1)
      out = Value::Text(typeName, std::move(raw.texts[0]));
    else
      return false;
    return true;
  }
  // Numeric.
  if (anyText || raw.mixedElements) return false;
  if (isArray) {
    if (raw.elements > 0) {
      if (raw.numbersPerElement != type.tupleSize) return false;
      if (type.tupleSize > 1 && !raw.tupleElements) return false;
    }
  } else {
    if (type.tupleSize == 1 ? raw.top != RawValue::Top::Atom : !raw.tupleElements) return false;
    if (raw.numbers.size() != size_t(type.tupleSize)) return false;
  }
  if (isArray)
    out = Value::Numbers(typeName, std::move(raw.numbers), true);
  else if (type.tupleSize == 1)
    out = Value::Number(typeName, raw.numbers[0]);
  else
    out = Value::Numbers(typeName, std::move(raw.numbers), false);
  return true;
}

// The range of an integer type's values ("int", "int3", "uint64"...); false for other types.
bool IntegerRange(std::string_view typeName, double* lo, double* hi) {
  if (typeName == "uchar") return *lo = 0, *hi = 255, true;
  if (typeName == "uint") return *lo = 0, *hi = 4294967295.0, true;
  if (typeName == "int64") return *lo = -9223372036854775808.0, *hi = 9223372036854775807.0, true;
  if (typeName == "uint64") return *lo = 0, *hi = 18446744073709551615.0, true;
  if (typeName == "int" || typeName == "int2" || typeName == "int3" || typeName == "int4")
    return *lo = -2147483648.0, *hi = 2147483647.0, true;
  return false;
}

std::string PreciseNumberText(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", v);
  return text;
}

// A type for a metadata value nobody declared: from what was written.
std::string InferTypeName(const RawValue& raw) {
  // Quoted or bare, text of an unknown key is a token: the writer quotes it and it reads back
  // the same.
  if (raw.sawAsset) return "asset";
  if (raw.sawText || raw.sawPath || raw.sawIdentifier) return "token";
  if (raw.sawBool && !raw.tupleElements) return "bool";
  if (raw.tupleElements && !raw.mixedElements) {
    if (raw.nestedTuples && raw.innerTupleSize >= 2 && raw.innerTupleSize <= 4 &&
        raw.numbersPerElement == raw.innerTupleSize * raw.innerTupleSize)
      return "matrix" + std::to_string(raw.innerTupleSize) + "d";
    if (!raw.nestedTuples && raw.numbersPerElement >= 2 && raw.numbersPerElement <= 4)
      return "double" + std::to_string(raw.numbersPerElement);
  }
  return "double";
}

// Text for messages, assembled only when a message is actually produced.
struct Context {
  const char* prefix = "";
  std::string_view name;
  const char* suffix = "";
  std::string str() const { return prefix + std::string(name) + suffix; }
};

class UsdaParser {
 public:
  UsdaParser(std::string_view text, const std::string& identifier, Diagnostics& diag,
             const ParseLimits& limits)
      : s_(text, identifier), diag_(diag), limits_(limits), identifier_(identifier) {}

  std::unique_ptr<Layer> Parse() {
    auto layer = std::make_unique<Layer>();
    layer->identifier = identifier_;
    ParseHeader();
    s_.Skip();
    if (s_.Peek() == '(') ParseLayerMetadata(*layer);
    for (;;) {
      s_.Skip();
      if (s_.AtEnd()) break;
      if (s_.Peek() == ';') {
        s_.Advance();
        continue;
      }
      ThrowIfInterrupted();
      const char* at = s_.pos();
      const std::string_view word = s_.PeekIdentifier();
      if (word == "def" || word == "over" || word == "class") {
        s_.ReadIdentifier(false);
        ParsePrim(layer->pseudoRoot, "/", SpecifierFrom(word), at);
      } else if (word == "reorder") {
        s_.ReadIdentifier(false);
        ParseReorderStatement(layer->pseudoRoot, "rootPrims");
      } else {
        s_.Fail(at, "expected 'def', 'over' or 'class' at the top level of the layer, found " +
                        s_.Describe(at));
      }
    }
    return layer;
  }

 private:
  static Specifier SpecifierFrom(std::string_view w) {
    return w == "def" ? Specifier::Def : w == "class" ? Specifier::Class : Specifier::Over;
  }

  // Nesting guard for prims, variants, dictionaries, tuples and time samples.
  struct Nest {
    Nest(UsdaParser& p, const char* at) : p_(p) {
      if (++p_.depth_ > p_.limits_.maxNesting)
        p_.s_.Fail(at, "nesting deeper than the limit of " + std::to_string(p_.limits_.maxNesting) +
                           " levels");
    }
    ~Nest() { --p_.depth_; }
    UsdaParser& p_;
  };

  void ParseHeader() {
    const char* at = s_.pos();
    std::string_view rest(at, size_t(s_.end() - at));
    if (rest.size() >= 3 && static_cast<unsigned char>(rest[0]) == 0xEF &&
        static_cast<unsigned char>(rest[1]) == 0xBB &&
        static_cast<unsigned char>(rest[2]) == 0xBF) {
      s_.Advance(3);  // UTF-8 byte order mark
      rest.remove_prefix(3);
    }
    if (rest.substr(0, 8) == "PXR-USDC")
      s_.Fail(s_.pos(),
              "binary USD (crate) bytes are not USD text; ReadLayerFile opens them as crate");
    if (rest.substr(0, 5) != "#usda")
      s_.Fail(s_.pos(), "expected the '#usda 1.0' header at the start of the file, found " +
                            s_.Describe(s_.pos()));
    s_.Advance(5);
    // The rest of the header line is the version ("1.0"); anything there is accepted.
    while (!s_.AtEnd() && s_.Peek() != '\n') s_.Advance();
  }

  void Expect(char c, const Context& context) {
    s_.Skip();
    if (!s_.TryConsume(c))
      s_.Fail(s_.pos(), std::string("expected '") + c + "' " + context.str() + ", found " +
                            s_.Describe(s_.pos()));
  }

  // ---- values ----------------------------------------------------------------------------

  // One atom or tuple element; `numbersInElement` counts the numbers it added.
  void ParseRawElement(RawValue& raw, bool inTuple, int& numbersInElement, int& innerRows) {
    const char c = s_.Peek();
    if (c == '(') {
      Nest nest(*this, s_.pos());
      const char* open = s_.pos();
      s_.Advance();
      if (inTuple) raw.nestedTuples = true;
      int count = 0;
      int rows = 0;
      int rowSize = -1;
      for (;;) {
        s_.Skip();
        if (s_.TryConsume(')')) break;
        const bool isRow = s_.Peek() == '(';
        int inner = 0;
        int innerRowsUnused = 0;
        ParseRawElement(raw, true, inner, innerRowsUnused);
        if (isRow) {
          ++rows;
          if (rowSize >= 0 && rowSize != inner) raw.mixedElements = true;
          rowSize = inner;
        }
        count += inner;
        s_.Skip();
        if (s_.TryConsume(',')) continue;
        if (s_.TryConsume(')')) break;
        if (s_.AtEnd())
          s_.Fail(s_.pos(), "expected ')' to close the tuple opened at line " +
                                std::to_string(s_.Line(open)) + ", found end of file");
        s_.Fail(s_.pos(), "expected ',' or ')' in tuple, found " + s_.Describe(s_.pos()));
      }
      numbersInElement += count;
      innerRows = rows;
      if (!inTuple) raw.tupleElements = true;
      return;
    }
    if (s_.AtNumberStart()) {
      raw.numbers.push_back(s_.ReadNumber());
      raw.sawNumber = true;
      ++numbersInElement;
      return;
    }
    if (c == '"' || c == '\'') {
      raw.texts.push_back(s_.ReadString());
      raw.sawText = true;
      return;
    }
    if (c == '@') {
      raw.texts.push_back(s_.ReadAsset());
      raw.sawAsset = true;
      return;
    }
    if (c == '<') {
      raw.texts.push_back(s_.ReadPath());
      raw.sawPath = true;
      return;
    }
    if (UsdaScanner::IsIdentStart(c)) {
      const char* at = s_.pos();
      const std::string_view w = s_.ReadIdentifier(true);
      if (w == "true" || w == "false") {
        raw.numbers.push_back(w == "true" ? 1.0 : 0.0);
        raw.sawNumber = raw.sawBool = true;
        ++numbersInElement;
      } else if (w == "inf" || w == "nan") {
        s_.SetPos(at);
        raw.numbers.push_back(s_.ReadNumber());
        raw.sawNumber = true;
        ++numbersInElement;
      } else if (w == "None") {
        s_.Fail(at, "'None' is only allowed as a whole value");
      } else {
        raw.texts.emplace_back(w);
        raw.sawIdentifier = true;
      }
      return;
    }
    s_.Fail(s_.pos(), "expected a value, found " + s_.Describe(s_.pos()));
  }

  void NoteElementShape(RawValue& raw, bool wasTuple, int numbers, int rows) {
    if (raw.numbersPerElement == -1) {
      raw.numbersPerElement = numbers;
      raw.innerTupleSize = rows;
      raw.tupleElements = wasTuple;
    } else if (raw.numbersPerElement != numbers || raw.tupleElements != wasTuple) {
      raw.mixedElements = true;
    }
  }

  // Any value: None, atom, tuple or [array]. Fast paths keep big number arrays cheap.
  RawValue ParseRaw() {
    RawValue raw;
    s_.Skip();
    const char c = s_.Peek();
    if (c == '[') {
      raw.top = RawValue::Top::Array;
      const char* open = s_.pos();
      Nest nest(*this, open);
      s_.Advance();
      for (;;) {
        s_.Skip();
        if (s_.TryConsume(']')) break;
        if (raw.elements >= limits_.maxArrayElements)
          s_.Fail(s_.pos(), "array has more than the limit of " +
                                std::to_string(limits_.maxArrayElements) + " elements");
        const char e = s_.Peek();
        if (e == '[') s_.Fail(s_.pos(), "nested arrays are not supported");
        int numbers = 0, rows = 0;
        if (s_.AtNumberStart()) {  // fast path: a scalar number element
          raw.numbers.push_back(s_.ReadNumber());
          raw.sawNumber = true;
          numbers = 1;
        } else {
          ParseRawElement(raw, false, numbers, rows);
        }
        NoteElementShape(raw, e == '(', numbers, rows);
        // A 100 MB array takes seconds: an interrupt is acted on within it.
        if ((++raw.elements & 0xffff) == 0) ThrowIfInterrupted();
        s_.Skip();
        if (s_.TryConsume(',')) continue;
        if (s_.TryConsume(']')) break;
        if (s_.AtEnd())
          s_.Fail(s_.pos(), "expected ']' to close the array opened at line " +
                                std::to_string(s_.Line(open)) + ", found end of file");
        s_.Fail(s_.pos(), "expected ',' or ']' in array, found " + s_.Describe(s_.pos()));
      }
      return raw;
    }
    if (s_.PeekIdentifier() == "None") {
      s_.ReadIdentifier(false);
      raw.top = RawValue::Top::Blocked;
      return raw;
    }
    if (c == '\0' && s_.AtEnd()) s_.Fail(s_.pos(), "expected a value, found end of file");
    int numbers = 0, rows = 0;
    ParseRawElement(raw, false, numbers, rows);
    raw.top = c == '(' ? RawValue::Top::Tuple : RawValue::Top::Atom;
    raw.numbersPerElement = numbers;
    raw.innerTupleSize = rows;
    raw.elements = 1;
    return raw;
  }

  // An integer literal outside its type's range is an error (Sdf's too): clamping it would
  // silently change what the file says.
  void CheckIntegerRange(const std::string& typeName, bool isArray, const Value& value,
                         const char* at, const Context& what) {
    double lo = 0, hi = 0;
    if (!IntegerRange(typeName, &lo, &hi)) return;
    const std::vector<double>& numbers = value.numbers();
    for (size_t i = 0; i < numbers.size(); ++i) {
      if (numbers[i] >= lo && numbers[i] <= hi) continue;
      const size_t tuple = size_t(std::max(1, value.TupleSize()));
      s_.Fail(at, what.str() + ": " +
                      (isArray ? "element " + std::to_string(i / tuple) + ": " : std::string()) +
                      "integer " + PreciseNumberText(numbers[i]) + " is out of range for " +
                      typeName + " (" + PreciseNumberText(lo) + " to " + PreciseNumberText(hi) +
                      ")");
    }
  }

  // A value of a declared type; a mismatch is a warning and yields false.
  bool ParseTypedValue(const std::string& typeName, bool isArray, Value& out, const char* at,
                       const Context& what) {
    if (typeName == "dictionary" && !isArray) {
      s_.Skip();
      if (s_.Peek() == '{') {
        out = Value::Dict(ParseDictionary());
        return true;
      }
    }
    RawValue raw = ParseRaw();
    if (ConvertRaw(raw, typeName, isArray, out)) {
      CheckIntegerRange(typeName, isArray, out, at, what);
      return true;
    }
    diag_.Warning(s_.Where(at, primPath_), what.str() + ": expected " +
                                               DescribeType(typeName, isArray) + ", found " +
                                               raw.Describe() + "; the value is dropped");
    return false;
  }

  // A metadata value: typed by the known-field table, else by what was written.
  bool ParseMetadataValue(std::string_view key, Value& out, const char* at) {
    s_.Skip();
    const char* known = KnownMetadataType(key);
    if (s_.Peek() == '{') {
      if (known && std::string_view(known) != "dictionary") {
        diag_.Warning(s_.Where(at, primPath_), "metadata '" + std::string(key) + "': expected " +
                                                   known +
                                                   ", found a dictionary; the value is dropped");
        ParseDictionary();
        return false;
      }
      out = Value::Dict(ParseDictionary());
      return true;
    }
    if (known) {
      std::string type = known;
      const bool isArray = type.size() > 2 && type.compare(type.size() - 2, 2, "[]") == 0;
      if (isArray) type.resize(type.size() - 2);
      return ParseTypedValue(type, isArray, out, at, {"metadata '", key, "'"});
    }
    RawValue raw = ParseRaw();
    const bool isArray = raw.top == RawValue::Top::Array;
    const std::string type = InferTypeName(raw);
    if (ConvertRaw(raw, type, isArray, out)) return true;
    diag_.Warning(s_.Where(at, primPath_),
                  "metadata '" + std::string(key) + "' has a value of mixed types; dropped");
    return false;
  }

  // { type name = value ... } with `dictionary` entries nesting.
  Dictionary ParseDictionary() {
    const char* open = s_.pos();
    Nest nest(*this, open);
    s_.Advance();  // '{'
    Dictionary dict;
    for (;;) {
      s_.Skip();
      if (s_.TryConsume('}')) break;
      if (s_.TryConsume(';') || s_.TryConsume(',')) continue;
      if (s_.AtEnd())
        s_.Fail(s_.pos(), "expected '}' to close the dictionary opened at line " +
                              std::to_string(s_.Line(open)) + ", found end of file");
      const char* at = s_.pos();
      if (!UsdaScanner::IsIdentStart(s_.Peek()))
        s_.Fail(at,
                "expected a type name (e.g. 'string', 'double3', 'dictionary') or '}' in "
                "dictionary, found " +
                    s_.Describe(at));
      std::string type(s_.ReadIdentifier(false));
      bool isArray = false;
      if (s_.Peek() == '[' && s_.Peek(1) == ']') {
        s_.Advance(2);
        isArray = true;
      }
      s_.Skip();
      std::string key;
      if (s_.Peek() == '"' || s_.Peek() == '\'')
        key = s_.ReadString();
      else if (UsdaScanner::IsIdentStart(s_.Peek()))
        key = std::string(s_.ReadIdentifier(true));
      else
        s_.Fail(s_.pos(), "expected a dictionary key after type '" + type + "', found " +
                              s_.Describe(s_.pos()));
      Expect('=', {"after dictionary key '", key, "'"});
      s_.Skip();
      Value v;
      if (type == "dictionary" && !isArray) {
        if (s_.Peek() != '{')
          s_.Fail(s_.pos(),
                  "expected '{' to open dictionary '" + key + "', found " + s_.Describe(s_.pos()));
        dict[key] = Value::Dict(ParseDictionary());
      } else if (ParseTypedValue(type, isArray, v, at, {"dictionary entry '", key, "'"})) {
        dict[key] = std::move(v);
      }
    }
    return dict;
  }

  std::vector<std::string> ParseTextList(bool& none, bool paths, const Context& what) {
    s_.Skip();
    const char* at = s_.pos();
    RawValue raw = ParseRaw();
    none = raw.top == RawValue::Top::Blocked;
    if (none) return {};
    const bool ok = paths ? (raw.sawPath && !raw.sawText && !raw.sawAsset)
                          : ((raw.sawText || raw.sawIdentifier) && !raw.sawPath && !raw.sawAsset);
    if ((!ok && !raw.texts.empty()) || raw.sawNumber || raw.top == RawValue::Top::Tuple)
      s_.Fail(at, "expected " + std::string(paths ? "a path '</...>'" : "a string") +
                      " or a list of them for " + what.str());
    return std::move(raw.texts);
  }

  // (offset = 10; scale = 2) after a reference or sub-layer.
  void ParseLayerOffset(Reference& ref) {
    const char* open = s_.pos();
    Nest nest(*this, open);
    s_.Advance();
    for (;;) {
      s_.Skip();
      if (s_.TryConsume(')')) break;
      if (s_.TryConsume(';')) continue;
      if (s_.AtEnd())
        s_.Fail(s_.pos(), "expected ')' to close the layer offset opened at line " +
                              std::to_string(s_.Line(open)) + ", found end of file");
      const char* at = s_.pos();
      if (!UsdaScanner::IsIdentStart(s_.Peek()))
        s_.Fail(at, "expected 'offset', 'scale' or ')' , found " + s_.Describe(at));
      const std::string key(s_.ReadIdentifier(false));
      Expect('=', {"after '", key, "'"});
      s_.Skip();
      if (key == "offset" || key == "scale") {
        if (!s_.AtNumberStart() && s_.PeekIdentifier() != "inf" && s_.PeekIdentifier() != "nan")
          s_.Fail(s_.pos(), "expected a number for '" + key + "', found " + s_.Describe(s_.pos()));
        (key == "offset" ? ref.layerOffset : ref.layerScale) = s_.ReadNumber();
      } else {
        Value ignored;
        ParseMetadataValue(key, ignored, at);
        diag_.Warning(s_.Where(at, primPath_), "'" + key +
                                                   "' on a reference or sub-layer is not "
                                                   "supported and is ignored");
      }
    }
  }

  Reference ParseReferenceItem(bool allowPrimPath, const Context& what) {
    Reference ref;
    const char* at = s_.pos();
    if (s_.Peek() == '@') {
      ref.assetPath = s_.ReadAsset();
      if (allowPrimPath && s_.Peek() == '<') ref.primPath = s_.ReadPath();
    } else if (allowPrimPath && s_.Peek() == '<') {
      ref.primPath = s_.ReadPath();
    } else {
      s_.Fail(at, "expected " +
                      std::string(allowPrimPath ? "'@asset@' or '</path>'" : "'@asset@'") + " in " +
                      what.str() + ", found " + s_.Describe(at));
    }
    const char* afterItem = s_.pos();
    s_.Skip();
    if (s_.Peek() == '(')
      ParseLayerOffset(ref);
    else
      s_.SetPos(afterItem);  // keep the line break for the statement separator
    return ref;
  }

  std::vector<Reference> ParseReferenceList(bool allowPrimPath, const Context& what) {
    s_.Skip();
    std::vector<Reference> out;
    if (s_.PeekIdentifier() == "None") {
      s_.ReadIdentifier(false);
      return out;
    }
    if (s_.Peek() != '[') {
      out.push_back(ParseReferenceItem(allowPrimPath, what));
      return out;
    }
    const char* open = s_.pos();
    s_.Advance();
    for (;;) {
      s_.Skip();
      if (s_.TryConsume(']')) break;
      if (s_.AtEnd())
        s_.Fail(s_.pos(), "expected ']' to close the list of " + what.str() + " opened at line " +
                              std::to_string(s_.Line(open)) + ", found end of file");
      out.push_back(ParseReferenceItem(allowPrimPath, what));
      s_.Skip();
      if (s_.TryConsume(',')) continue;
      if (s_.TryConsume(']')) break;
      s_.Fail(s_.pos(), "expected ',' or ']' in the list of " + what.str() + ", found " +
                            s_.Describe(s_.pos()));
    }
    return out;
  }

  // ---- metadata blocks -------------------------------------------------------------------

  template <class Entry>
  void ParseMetadataBlock(const Context& owner, Entry&& entry) {
    const char* open = s_.pos();
    Nest nest(*this, open);
    s_.Advance();  // '('
    for (;;) {
      s_.Skip();
      if (s_.TryConsume(')')) break;
      if (s_.TryConsume(';')) continue;
      if (s_.AtEnd())
        s_.Fail(s_.pos(), "expected ')' to close the metadata of " + owner.str() +
                              " opened at line " + std::to_string(s_.Line(open)) +
                              ", found end of file");
      const char* at = s_.pos();
      if (s_.Peek() == '"' || s_.Peek() == '\'') {
        entry(ListOpKind::None, std::string("doc"), at, true);
        continue;
      }
      if (!UsdaScanner::IsIdentStart(s_.Peek()))
        s_.Fail(at, "expected a metadata name or ')' in the metadata of " + owner.str() +
                        ", found " + s_.Describe(at));
      std::string key(s_.ReadIdentifier(true));
      ListOpKind op = ListOpFromWord(key);
      if (op != ListOpKind::None) {
        s_.Skip();
        if (!UsdaScanner::IsIdentStart(s_.Peek()))
          s_.Fail(s_.pos(),
                  "expected a metadata name after '" + key + "', found " + s_.Describe(s_.pos()));
        key = std::string(s_.ReadIdentifier(true));
      }
      Expect('=', {"after metadata '", key, "'"});
      entry(op, key, at, false);
    }
  }

  void ParseDocString(Dictionary& metadata) {
    metadata["doc"] = Value::Text("string", s_.ReadString());
  }

  void StoreMetadata(Dictionary& metadata, ListOpKind op, const std::string& key, const char* at) {
    Value v;
    if (!ParseMetadataValue(key, v, at)) return;
    // List-op edits of fields this model has no slot for keep their keyword in the key.
    const std::string stored =
        op == ListOpKind::None ? key : std::string(ListOpWord(op)) + " " + key;
    metadata[stored] = std::move(v);
  }

  void ParseLayerMetadata(Layer& layer) {
    ParseMetadataBlock({"the layer", {}, ""},
                       [&](ListOpKind op, const std::string& key, const char* at, bool bareString) {
                         if (bareString) return ParseDocString(layer.metadata);
                         if (key == "subLayers") {
                           for (Reference& r : ParseReferenceList(false, {"subLayers", {}, ""})) {
                             layer.subLayers.push_back(r.assetPath);
                             layer.subLayerOffsets.push_back(r);
                           }
                           return;
                         }
                         StoreMetadata(layer.metadata, op, key, at);
                       });
  }

  void ParsePrimMetadata(PrimSpec& prim, const Context& owner) {
    ParseMetadataBlock(owner, [&](ListOpKind op, const std::string& key, const char* at,
                                  bool bareString) {
      if (bareString) return ParseDocString(prim.metadata);
      bool none = false;
      if (key == "references" || key == "payload") {
        std::vector<Reference> refs = ParseReferenceList(true, {"", key});
        AssignListOp(key == "references" ? prim.references : prim.payloads, op, std::move(refs));
      } else if (key == "inherits" || key == "specializes") {
        std::vector<std::string> paths = ParseTextList(none, true, {"", key});
        AssignListOp(key == "inherits" ? prim.inherits : prim.specializes, op, std::move(paths));
      } else if (key == "apiSchemas" || key == "variantSets") {
        std::vector<std::string> names = ParseTextList(none, false, {"", key});
        AssignListOp(key == "apiSchemas" ? prim.apiSchemas : prim.variantSetNames, op,
                     std::move(names));
      } else if (key == "variants") {
        s_.Skip();
        if (s_.Peek() != '{')
          s_.Fail(s_.pos(),
                  "expected '{' to open the variant selections, found " + s_.Describe(s_.pos()));
        for (const auto& [set, v] : ParseDictionary()) {
          if (v.IsText())
            prim.variantSelections[set] = v.AsString();
          else
            diag_.Warning(s_.Where(at, primPath_),
                          "variant selection '" + set + "' is not a string; ignored");
        }
      } else {
        StoreMetadata(prim.metadata, op, key, at);
      }
    });
  }

  void ParsePropertyMetadata(PropertySpec& prop) {
    ParseMetadataBlock({"property '", prop.name, "'"},
                       [&](ListOpKind op, const std::string& key, const char* at, bool bareString) {
                         if (bareString) return ParseDocString(prop.metadata);
                         StoreMetadata(prop.metadata, op, key, at);
                       });
  }

  // ---- prims -----------------------------------------------------------------------------

  static std::string ChildPath(const std::string& parent, const std::string& name) {
    if (parent == "/") return "/" + name;
    if (!parent.empty() && parent.back() == '}') return parent + name;
    return parent + "/" + name;
  }

  void ParsePrim(PrimSpec& parent, const std::string& parentPath, Specifier specifier,
                 const char* keywordAt) {
    Nest nest(*this, keywordAt);
    s_.Skip();
    std::string typeName;
    if (UsdaScanner::IsIdentStart(s_.Peek())) {
      typeName = std::string(s_.ReadIdentifier(true));
      while (s_.Peek() == '.' && UsdaScanner::IsIdentStart(s_.Peek(1))) {  // "Usd.Foo"-style names
        s_.Advance();
        typeName += "." + std::string(s_.ReadIdentifier(true));
      }
      s_.Skip();
    }
    if (s_.Peek() != '"' && s_.Peek() != '\'')
      s_.Fail(s_.pos(), "expected the prim name as a quoted string after '" +
                            std::string(specifier == Specifier::Def     ? "def"
                                        : specifier == Specifier::Class ? "class"
                                                                        : "over") +
                            (typeName.empty() ? "" : " " + typeName) + "', found " +
                            s_.Describe(s_.pos()));
    const char* nameAt = s_.pos();
    std::string name = s_.ReadString();
    if (name.empty() || name.find_first_of("/{}[].<>") != std::string::npos)
      s_.Fail(nameAt, "invalid prim name \"" + name + "\"");
    const std::string path = ChildPath(parentPath, name);

    PrimSpec* prim = parent.FindChild(name);
    if (prim) {
      diag_.Warning(s_.Where(keywordAt, path), "prim '" + path +
                                                   "' is defined twice in this "
                                                   "layer; the definitions are merged");
    } else {
      auto created = std::make_unique<PrimSpec>();
      created->name = name;
      prim = created.get();
      parent.children.push_back(std::move(created));
    }
    prim->specifier = specifier;
    prim->typeName = typeName;
    prim->line = s_.Line(keywordAt);

    const std::string savedPath = primPath_;
    primPath_ = path;
    s_.SetFailPrim(path);
    s_.Skip();
    if (s_.Peek() == '(') ParsePrimMetadata(*prim, {"prim '", name, "'"});
    s_.Skip();
    if (s_.Peek() != '{')
      s_.Fail(s_.pos(), "expected '{' to open the body of prim '" + name + "', found " +
                            s_.Describe(s_.pos()));
    ParsePrimBody(*prim, path, {"prim '", name, "'"}, keywordAt);
    primPath_ = savedPath;
    s_.SetFailPrim(savedPath);
  }

  void ParsePrimBody(PrimSpec& prim, const std::string& path, const Context& owner,
                     const char* openedAt) {
    const char* brace = s_.pos();
    Nest nest(*this, brace);
    s_.Advance();  // '{'
    for (;;) {
      s_.Skip();
      if (s_.AtEnd())
        s_.Fail(s_.pos(), "expected '}' to close " + owner.str() + " opened at line " +
                              std::to_string(s_.Line(openedAt)) + ", found end of file");
      if (s_.TryConsume('}')) return;
      if (s_.TryConsume(';')) continue;
      ThrowIfInterrupted();
      const char* at = s_.pos();
      if (!UsdaScanner::IsIdentStart(s_.Peek()))
        s_.Fail(at, "expected a property, a child prim or '}' in " + owner.str() + ", found " +
                        s_.Describe(at));
      const std::string_view word = s_.PeekIdentifier();
      if (word == "def" || word == "over" || word == "class") {
        s_.ReadIdentifier(false);
        ParsePrim(prim, path, SpecifierFrom(word), at);
        s_.SetFailPrim(path);
      } else if (word == "variantSet") {
        s_.ReadIdentifier(false);
        ParseVariantSet(prim, path, at);
      } else if (word == "reorder" && IsReorderStatement()) {
        s_.ReadIdentifier(false);
        s_.Skip();
        const std::string what(s_.ReadIdentifier(false));
        ParseReorderStatement(prim, what);
      } else {
        ParseProperty(prim, at);
      }
    }
  }

  bool IsReorderStatement() {
    const char* save = s_.pos();
    s_.ReadIdentifier(false);
    s_.Skip();
    const std::string_view next = s_.PeekIdentifier();
    s_.SetPos(save);
    return next == "nameChildren" || next == "properties";
  }

  // `reorder nameChildren = [...]`: kept as prim metadata "reorder nameChildren".
  void ParseReorderStatement(PrimSpec& prim, const std::string& what) {
    if (what == "rootPrims") {
      s_.Skip();
      const std::string word(s_.ReadIdentifier(false));
      if (word != "rootPrims")
        s_.Fail(s_.pos(), "expected 'rootPrims' after 'reorder' at the top level");
    }
    Expect('=', {"after 'reorder ", what, "'"});
    bool none = false;
    std::vector<std::string> names = ParseTextList(none, false, {"reorder ", what});
    prim.metadata["reorder " + what] = Value::Texts("token", std::move(names), true);
  }

  void ParseVariantSet(PrimSpec& prim, const std::string& path, const char* keywordAt) {
    s_.Skip();
    if (s_.Peek() != '"' && s_.Peek() != '\'')
      s_.Fail(s_.pos(),
              "expected the variant set name as a quoted string after 'variantSet', "
              "found " +
                  s_.Describe(s_.pos()));
    const std::string setName = s_.ReadString();
    Expect('=', {"after variantSet \"", setName, "\""});
    Expect('{', {"to open variantSet \"", setName, "\""});
    Nest nest(*this, keywordAt);
    auto& variants = prim.variantSets[setName];
    for (;;) {
      s_.Skip();
      if (s_.AtEnd())
        s_.Fail(s_.pos(), "expected '}' to close variantSet '" + setName + "' opened at line " +
                              std::to_string(s_.Line(keywordAt)) + ", found end of file");
      if (s_.TryConsume('}')) break;
      const char* at = s_.pos();
      if (s_.Peek() != '"' && s_.Peek() != '\'')
        s_.Fail(at, "expected a variant name (a quoted string) or '}' in variantSet '" + setName +
                        "', found " + s_.Describe(at));
      const std::string variantName = s_.ReadString();
      std::unique_ptr<PrimSpec>& spec = variants[variantName];
      if (!spec) {
        spec = std::make_unique<PrimSpec>();
        spec->specifier = Specifier::Over;
        spec->name = prim.name;
      }
      spec->line = s_.Line(at);
      const std::string variantPath = path + "{" + setName + "=" + variantName + "}";
      const std::string savedPath = primPath_;
      primPath_ = variantPath;
      s_.Skip();
      const std::string owner = "variant '" + variantName + "' of variantSet '" + setName + "'";
      if (s_.Peek() == '(') ParsePrimMetadata(*spec, {"", owner});
      s_.Skip();
      if (s_.Peek() != '{')
        s_.Fail(s_.pos(), "expected '{' to open " + owner + ", found " + s_.Describe(s_.pos()));
      ParsePrimBody(*spec, variantPath, {"", owner}, at);
      primPath_ = savedPath;
      s_.SetFailPrim(path);
    }
  }

  // The property a statement adds to. A statement that contradicts an earlier one (another
  // type, or attribute vs relationship) is parsed into a scratch spec and dropped with a warning.
  PropertySpec& FindOrAddProperty(PrimSpec& prim, const std::string& name, const char* at,
                                  bool isRelationship, const std::string& typeName) {
    if (PropertySpec* p = prim.FindProperty(name)) {
      if (p->isRelationship == isRelationship && p->typeName == typeName) return *p;
      const auto kind = [](bool rel, const std::string& t) {
        return rel ? std::string("a relationship") : "type '" + t + "'";
      };
      diag_.Warning(s_.Where(at, primPath_),
                    "property '" + name + "' was declared with " +
                        kind(p->isRelationship, p->typeName) + " at line " +
                        std::to_string(p->line) + " and is declared again with " +
                        kind(isRelationship, typeName) + "; this statement is ignored");
      scratch_ = PropertySpec{};
      return scratch_;
    }
    prim.properties.emplace_back();
    PropertySpec& p = prim.properties.back();
    p.name = name;
    p.isRelationship = isRelationship;
    p.typeName = typeName;
    p.line = s_.Line(at);
    return p;
  }

  // After a property: the statement ends at a line break, ';' or the closing '}'.
  void EndStatement(const std::string& propName, bool hadValue, const char* statementEnd) {
    if (s_.AtEnd() || s_.Peek() == '}' || std::find(statementEnd, s_.pos(), '\n') != s_.pos())
      return;
    if (s_.TryConsume(';')) return;
    if (hadValue)
      s_.Fail(s_.pos(), "expected a line break after the value of '" + propName + "', found " +
                            s_.Describe(s_.pos()));
    s_.Fail(s_.pos(), "expected '=' or a line break after property '" + propName + "', found " +
                          s_.Describe(s_.pos()));
  }

  void ParseProperty(PrimSpec& prim, const char* at) {
    std::string word(s_.ReadIdentifier(false));
    ListOpKind op = ListOpFromWord(word);
    auto nextWord = [&](const char* after) {
      s_.Skip();
      if (!UsdaScanner::IsIdentStart(s_.Peek()))
        s_.Fail(s_.pos(), std::string("expected a type name or 'rel' after '") + after +
                              "', found " + s_.Describe(s_.pos()));
      word = std::string(s_.ReadIdentifier(false));
    };
    if (op != ListOpKind::None) nextWord(word.c_str());
    bool custom = false;
    Variability variability = Variability::Varying;
    for (;;) {
      if (word == "custom") {
        custom = true;
      } else if (word == "uniform" || word == "config") {
        variability = Variability::Uniform;
      } else if (word == "varying") {
        variability = Variability::Varying;
      } else {
        break;
      }
      const std::string prev = word;
      nextWord(prev.c_str());
    }
    if (word == "rel") return ParseRelationship(prim, at, op, custom, variability);

    // Legacy names (PointFloat, Vec3f, Matrix4d, ...) read as their current types.
    std::string typeName = CurrentUsdaTypeName(word);
    bool isArray = false;
    if (s_.Peek() == '[' && s_.Peek(1) == ']') {
      s_.Advance(2);
      isArray = true;
    }
    s_.Skip();
    if (!UsdaScanner::IsIdentStart(s_.Peek()))
      s_.Fail(s_.pos(), "expected a property name after type '" + typeName + (isArray ? "[]" : "") +
                            "', found " + s_.Describe(s_.pos()));
    const std::string name(s_.ReadIdentifier(true));
    std::string suffix;
    if (s_.Peek() == '.') {
      s_.Advance();
      suffix = std::string(s_.ReadIdentifier(false));
      if (suffix != "timeSamples" && suffix != "connect" && suffix != "spline" &&
          suffix != "default")
        s_.Fail(s_.pos() - suffix.size(), "expected 'timeSamples', 'connect' or 'spline' after '" +
                                              name + ".', found " +
                                              s_.Describe(s_.pos() - suffix.size()));
    }
    if (op != ListOpKind::None && suffix != "connect")
      s_.Fail(at, std::string("'") + ListOpWord(op) +
                      "' applies only to relationships and "
                      "'.connect'; attribute '" +
                      name + "' cannot use it");

    PropertySpec& prop = FindOrAddProperty(prim, name, at, false, typeName + (isArray ? "[]" : ""));
    prop.custom = prop.custom || custom;
    if (variability == Variability::Uniform) prop.variability = variability;
    const Context what{"attribute '", name, "'"};
    const char* statementEnd = s_.pos();
    s_.Skip();
    bool hadValue = false;
    if (suffix == "connect") {
      Expect('=', {"after '", name, ".connect'"});
      bool none = false;
      std::vector<std::string> paths = ParseTextList(none, true, {"", name, ".connect"});
      AssignListOp(prop.connections, op, std::move(paths));
      hadValue = true;
    } else if (suffix == "timeSamples") {
      Expect('=', {"after '", name, ".timeSamples'"});
      ParseTimeSamples(prop, typeName, isArray, what);
      hadValue = true;
    } else if (suffix == "spline") {
      Expect('=', {"after '", name, ".spline'"});
      SkipBracedBlock();
      diag_.Warning(s_.Where(at, primPath_), what.str() +
                                                 ": splines are not supported; the spline is "
                                                 "ignored");
      hadValue = true;
    } else if (s_.Peek() == '=') {
      s_.Advance();
      Value v;
      if (ParseTypedValue(typeName, isArray, v, at, what)) prop.defaultValue = std::move(v);
      hadValue = true;
    }
    if (hadValue) statementEnd = s_.pos();
    s_.Skip();
    if (s_.Peek() == '(') {
      ParsePropertyMetadata(prop);
      statementEnd = s_.pos();
      s_.Skip();
    }
    EndStatement(name, hadValue, statementEnd);
  }

  void ParseRelationship(PrimSpec& prim, const char* at, ListOpKind op, bool custom,
                         Variability variability) {
    s_.Skip();
    if (!UsdaScanner::IsIdentStart(s_.Peek()))
      s_.Fail(s_.pos(), "expected a relationship name after 'rel', found " + s_.Describe(s_.pos()));
    const std::string name(s_.ReadIdentifier(true));
    if (s_.Peek() == '.') {
      s_.Advance();
      const std::string suffix(s_.ReadIdentifier(false));
      if (suffix != "default")
        s_.Fail(s_.pos() - suffix.size(),
                "expected '=' after relationship '" + name + "', found '." + suffix + "'");
    }
    PropertySpec& prop = FindOrAddProperty(prim, name, at, true, "");
    prop.custom = prop.custom || custom;
    if (variability == Variability::Uniform) prop.variability = variability;
    const char* statementEnd = s_.pos();
    s_.Skip();
    bool hadValue = false;
    if (s_.TryConsume('=')) {
      bool none = false;
      std::vector<std::string> targets = ParseTextList(none, true, {"relationship '", name, "'"});
      AssignListOp(prop.targets, op, std::move(targets));
      hadValue = true;
      statementEnd = s_.pos();
    }
    s_.Skip();
    if (s_.Peek() == '(') {
      ParsePropertyMetadata(prop);
      statementEnd = s_.pos();
      s_.Skip();
    }
    EndStatement(name, hadValue, statementEnd);
  }

  void ParseTimeSamples(PropertySpec& prop, const std::string& typeName, bool isArray,
                        const Context& what) {
    s_.Skip();
    const char* open = s_.pos();
    if (!s_.TryConsume('{'))
      s_.Fail(open, "expected '{' to open the time samples of '" + prop.name + "', found " +
                        s_.Describe(open));
    Nest nest(*this, open);
    for (;;) {
      s_.Skip();
      if (s_.TryConsume('}')) break;
      if (s_.AtEnd())
        s_.Fail(s_.pos(), "expected '}' to close the time samples of '" + prop.name +
                              "' opened at line " + std::to_string(s_.Line(open)) +
                              ", found end of file");
      const char* at = s_.pos();
      if (!s_.AtNumberStart() && s_.PeekIdentifier() != "inf")
        s_.Fail(at, "expected a time code (a number) or '}' in the time samples of '" + prop.name +
                        "', found " + s_.Describe(at));
      const double time = s_.ReadNumber();
      if (std::isnan(time)) s_.Fail(at, "a time code cannot be nan");
      Expect(':', {"after time code in the time samples of '", prop.name, "'"});
      Value v;
      if (ParseTypedValue(typeName, isArray, v, at, what)) prop.timeSamples[time] = std::move(v);
      s_.Skip();
      if (s_.TryConsume(',')) continue;
      if (s_.TryConsume('}')) break;
      if (s_.SawNewline()) continue;
      s_.Fail(s_.pos(), "expected ',' or '}' in the time samples of '" + prop.name + "', found " +
                            s_.Describe(s_.pos()));
    }
  }

  // `.spline = { ... }`: skipped with its strings and nested braces.
  void SkipBracedBlock() {
    s_.Skip();
    const char* open = s_.pos();
    if (!s_.TryConsume('{'))
      s_.Fail(open, "expected '{' to open the spline, found " + s_.Describe(open));
    int depth = 1;
    while (depth > 0) {
      s_.Skip();
      if (s_.AtEnd())
        s_.Fail(s_.pos(), "expected '}' to close the spline opened at line " +
                              std::to_string(s_.Line(open)) + ", found end of file");
      const char c = s_.Peek();
      if (c == '"' || c == '\'') {
        s_.ReadString();
      } else {
        if (c == '{') ++depth;
        if (c == '}') --depth;
        if (depth > limits_.maxNesting) s_.Fail(s_.pos(), "spline nesting too deep");
        s_.Advance();
      }
    }
  }

  UsdaScanner s_;
  Diagnostics& diag_;
  ParseLimits limits_;
  std::string identifier_;
  std::string primPath_;
  int depth_ = 0;
  PropertySpec scratch_;
};

}  // namespace

bool LooksLikeUsdaText(std::string_view head) {
  if (head.size() >= 3 && static_cast<unsigned char>(head[0]) == 0xEF &&
      static_cast<unsigned char>(head[1]) == 0xBB && static_cast<unsigned char>(head[2]) == 0xBF)
    head.remove_prefix(3);
  return head.substr(0, 5) == "#usda";
}

namespace {

// Parsing holds the text and its values (numbers as doubles) at once: peak RSS of
// `hdstylized inspect` on an 18.9 MB layer of one 2,000,000-float array was 65 MB above an
// empty stage's, 3.5 times the text (docs/input-validation.md); rounded up to 4. Checked
// before a file is read, and again for text that comes from a package.
bool ParseFitsBudget(size_t textBytes, const SourceLocation& where, Diagnostics& diag) {
  constexpr double kPeakBytesPerTextByte = 4.0;
  const double needed = double(textBytes) * kPeakBytesPerTextByte;
  if (needed <= double(MemoryBudgetBytes())) return true;
  diag.Error(where, "layer is " + MemoryText(double(textBytes)) + ": parsing it needs about " +
                        MemoryText(needed) + ", over the memory limit of " +
                        MemoryText(double(MemoryBudgetBytes())) + " (--memory-limit); not read");
  return false;
}

}  // namespace

std::unique_ptr<Layer> ParseUsda(std::string_view text, const std::string& identifier,
                                 Diagnostics& diag, const ParseLimits& limits) {
  SourceLocation whole;
  whole.file = identifier;
  if (text.size() > limits.maxFileBytes) {
    diag.Error(whole, "layer is " + std::to_string(text.size()) + " bytes, over the limit of " +
                          std::to_string(limits.maxFileBytes) + " bytes; not parsed");
    return nullptr;
  }
  if (!ParseFitsBudget(text.size(), whole, diag)) return nullptr;
  try {
    // Sdf ends a line at CR as well as at LF and CRLF; the scanner knows only LF, so a lone
    // CR (old Mac line endings) becomes LF. Same length: columns and offsets are kept.
    std::string crNormalized;
    for (size_t i = text.find('\r'); i != std::string_view::npos; i = text.find('\r', i + 1)) {
      if (i + 1 < text.size() && text[i + 1] == '\n') continue;
      if (crNormalized.empty()) crNormalized.assign(text);
      crNormalized[i] = '\n';
    }
    if (!crNormalized.empty()) text = crNormalized;
    UsdaParser parser(text, identifier, diag, limits);
    auto layer = parser.Parse();
    layer->format = "usda";
    return layer;
  } catch (const ParseError& e) {
    diag.Error(e.where, e.what());
  } catch (const std::bad_alloc&) {
    diag.Error(whole, "out of memory while parsing the layer");
  } catch (const std::exception& e) {
    diag.Error(whole, std::string("internal error while parsing the layer: ") + e.what());
  }
  return nullptr;
}

std::unique_ptr<Layer> ReadUsdaFile(const std::string& path, Diagnostics& diag,
                                    const ParseLimits& limits) {
  SourceLocation where;
  where.file = path;
  try {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
      diag.Error(where, std::string("cannot open layer: ") + std::strerror(errno));
      return nullptr;
    }
    if (!S_ISREG(st.st_mode)) {
      diag.Error(where, "cannot open layer: not a regular file");
      return nullptr;
    }
    if (size_t(st.st_size) > limits.maxFileBytes) {
      diag.Error(where, "layer is " + std::to_string(st.st_size) + " bytes, over the limit of " +
                            std::to_string(limits.maxFileBytes) + " bytes; not read");
      return nullptr;
    }
    if (!ParseFitsBudget(size_t(st.st_size), where, diag)) return nullptr;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      diag.Error(where, std::string("cannot open layer: ") + std::strerror(errno));
      return nullptr;
    }
    std::string text(size_t(st.st_size), '\0');
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(size_t(in.gcount()));
    if (in.bad()) {
      diag.Error(where, "cannot read layer: I/O error");
      return nullptr;
    }
    return ParseUsda(text, path, diag, limits);
  } catch (const std::bad_alloc&) {
    diag.Error(where, "out of memory while reading the layer");
  } catch (const std::exception& e) {
    diag.Error(where, std::string("cannot read layer: ") + e.what());
  }
  return nullptr;
}

}  // namespace hds
