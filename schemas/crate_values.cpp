#include "schemas/crate_values.h"

#include <cmath>
#include <cstring>
#include <set>

#include "base/usda_types.h"

namespace hds::crate {

namespace {

constexpr int kMaxValueNesting = 64;
constexpr size_t kMaxNestedValues = size_t(1) << 22;
// Uncompressed arrays of at least this many numbers (points, normals, texture coordinates:
// USD compresses only scalar int and float arrays) are decoded on first use.
constexpr size_t kDeferredNumbers = 1024;

double HalfToDouble(uint16_t h) {
  const int sign = (h >> 15) & 1;
  const int exponent = (h >> 10) & 0x1F;
  const int mantissa = h & 0x3FF;
  double v;
  if (exponent == 0)
    v = std::ldexp(double(mantissa), -24);
  else if (exponent == 31)
    v = mantissa ? std::nan("") : INFINITY;
  else
    v = std::ldexp(double(mantissa | 0x400), exponent - 25);
  return sign ? -v : v;
}

double LoadScalar(Scalar s, const char* p) {
  switch (s) {
    case Scalar::Bool:
      return *p ? 1.0 : 0.0;
    case Scalar::UChar:
      return double(static_cast<unsigned char>(*p));
    case Scalar::Int: {
      int32_t v;
      std::memcpy(&v, p, 4);
      return double(v);
    }
    case Scalar::UInt: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return double(v);
    }
    case Scalar::Int64: {
      int64_t v;
      std::memcpy(&v, p, 8);
      return double(v);
    }
    case Scalar::UInt64: {
      uint64_t v;
      std::memcpy(&v, p, 8);
      return double(v);
    }
    case Scalar::Half: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return HalfToDouble(v);
    }
    case Scalar::Float: {
      float v;
      std::memcpy(&v, p, 4);
      return double(v);
    }
    case Scalar::Double: {
      double v;
      std::memcpy(&v, p, 8);
      return v;
    }
  }
  return 0.0;
}

// Quaternions are stored imaginary first (GfQuat's member order); ours read "(real, i, j, k)".
void QuaternionRealFirst(double* q) {
  const double real = q[3];
  q[3] = q[2];
  q[2] = q[1];
  q[1] = q[0];
  q[0] = real;
}

std::string ResultName(const std::string& declared, UsdaValueClass cls, const char* stored) {
  if (!declared.empty() && LookupUsdaType(declared).valueClass == cls) return declared;
  return stored;
}

}  // namespace

const NumericType* FindNumeric(int type) {
  static const struct {
    Type type;
    NumericType info;
  } kTable[] = {
      {Type::Bool, {"bool", Scalar::Bool, 1}},
      {Type::UChar, {"uchar", Scalar::UChar, 1}},
      {Type::Int, {"int", Scalar::Int, 1}},
      {Type::UInt, {"uint", Scalar::UInt, 1}},
      {Type::Int64, {"int64", Scalar::Int64, 1}},
      {Type::UInt64, {"uint64", Scalar::UInt64, 1}},
      {Type::Half, {"half", Scalar::Half, 1}},
      {Type::Float, {"float", Scalar::Float, 1}},
      {Type::Double, {"double", Scalar::Double, 1}},
      {Type::TimeCode, {"timecode", Scalar::Double, 1}},
      {Type::Matrix2d, {"matrix2d", Scalar::Double, 4, false, 2}},
      {Type::Matrix3d, {"matrix3d", Scalar::Double, 9, false, 3}},
      {Type::Matrix4d, {"matrix4d", Scalar::Double, 16, false, 4}},
      {Type::Quatd, {"quatd", Scalar::Double, 4, true}},
      {Type::Quatf, {"quatf", Scalar::Float, 4, true}},
      {Type::Quath, {"quath", Scalar::Half, 4, true}},
      {Type::Vec2d, {"double2", Scalar::Double, 2}},
      {Type::Vec2f, {"float2", Scalar::Float, 2}},
      {Type::Vec2h, {"half2", Scalar::Half, 2}},
      {Type::Vec2i, {"int2", Scalar::Int, 2}},
      {Type::Vec3d, {"double3", Scalar::Double, 3}},
      {Type::Vec3f, {"float3", Scalar::Float, 3}},
      {Type::Vec3h, {"half3", Scalar::Half, 3}},
      {Type::Vec3i, {"int3", Scalar::Int, 3}},
      {Type::Vec4d, {"double4", Scalar::Double, 4}},
      {Type::Vec4f, {"float4", Scalar::Float, 4}},
      {Type::Vec4h, {"half4", Scalar::Half, 4}},
      {Type::Vec4i, {"int4", Scalar::Int, 4}},
  };
  for (const auto& e : kTable)
    if (int(e.type) == type) return &e.info;
  return nullptr;
}

size_t ScalarBytes(Scalar s) {
  switch (s) {
    case Scalar::Bool:
    case Scalar::UChar:
      return 1;
    case Scalar::Half:
      return 2;
    case Scalar::Int:
    case Scalar::UInt:
    case Scalar::Float:
      return 4;
    default:
      return 8;
  }
}

const char* TypeName(int type) {
  if (const NumericType* n = FindNumeric(type)) return n->name;
  switch (Type(type)) {
    case Type::String:
      return "string";
    case Type::Token:
      return "token";
    case Type::AssetPath:
      return "asset";
    case Type::PathExpression:
      return "pathExpression";
    case Type::Dictionary:
      return "dictionary";
    default:
      return "";
  }
}

Cursor ValueReader::At(ValueRep rep, const char* what) const {
  return Cursor(file_, std::string("values (") + what + ")", rep.Payload());
}

bool ValueReader::Numeric(ValueRep rep, const std::string& declaredType, Value& out) {
  const NumericType& t = *FindNumeric(rep.Type());
  const std::string name = ResultName(declaredType, UsdaValueClass::Numeric, t.name);
  const size_t esz = ScalarBytes(t.scalar);
  const int n = t.components;
  if (!rep.IsArray()) {
    std::vector<double> v(size_t(n), 0.0);
    if (rep.IsInlined()) {
      const uint32_t bits = rep.Inline32();
      char raw[4];
      std::memcpy(raw, &bits, 4);
      if (t.quaternion) Fail("a quaternion cannot be inlined");
      if (t.matrixRows) {  // the diagonal as int8s, zeros elsewhere
        for (int i = 0; i < t.matrixRows; ++i)
          v[size_t(i * t.matrixRows + i)] = double(static_cast<int8_t>(raw[i]));
      } else if (n > 1) {  // components as int8s
        for (int i = 0; i < n; ++i) v[size_t(i)] = double(static_cast<int8_t>(raw[i]));
      } else if (t.scalar == Scalar::Double) {  // doubles that fit a float
        float f;
        std::memcpy(&f, raw, 4);
        v[0] = double(f);
      } else if (t.scalar == Scalar::Int64) {
        v[0] = LoadScalar(Scalar::Int, raw);
      } else if (t.scalar == Scalar::UInt64) {
        v[0] = LoadScalar(Scalar::UInt, raw);
      } else {
        v[0] = LoadScalar(t.scalar, raw);
      }
    } else {
      Cursor c = At(rep, name.c_str());
      const char* p = c.Take(esz * size_t(n));
      for (int i = 0; i < n; ++i) v[size_t(i)] = LoadScalar(t.scalar, p + esz * size_t(i));
      if (t.quaternion) QuaternionRealFirst(v.data());
    }
    out = n == 1 ? Value::Number(name, v[0]) : Value::Numbers(name, std::move(v), false);
    return true;
  }
  if (rep.Payload() == 0) {  // empty arrays are not stored
    out = Value::Numbers(name, {}, true);
    return true;
  }
  Cursor c = At(rep, (name + "[]").c_str());
  const Version& ver = file_.version;
  if (!ver.AtLeast(5)) c.Read<uint32_t>();  // rank, always 1
  const bool integral = n == 1 && (t.scalar == Scalar::Int || t.scalar == Scalar::UInt ||
                                   t.scalar == Scalar::Int64 || t.scalar == Scalar::UInt64);
  const bool floating = n == 1 && (t.scalar == Scalar::Half || t.scalar == Scalar::Float ||
                                   t.scalar == Scalar::Double);
  const bool compressed =
      rep.IsCompressed() && ((integral && ver.AtLeast(5)) || (floating && ver.AtLeast(6)));
  const uint64_t count = c.ReadCount(compressed ? 0 : esz * size_t(n), ver.AtLeast(7));
  c.Keep(count * size_t(n) * sizeof(double));
  std::vector<double> v;
  if (!compressed && count * size_t(n) >= kDeferredNumbers) {
    // Read on first use: the bytes are checked now (Take), so decoding later cannot fail.
    const char* p = c.Take(size_t(count) * esz * size_t(n));
    const size_t offset = size_t(p - file_.bytes().data());
    const size_t numbers = size_t(count) * size_t(n);
    auto decode = [bytes = file_.sharedBytes(), offset, numbers, esz, scalar = t.scalar,
                   quaternion = t.quaternion](std::vector<double>& v) {
      const char* q = bytes->data() + offset;
      v.resize(numbers);
      for (size_t i = 0; i < numbers; ++i) v[i] = LoadScalar(scalar, q + esz * i);
      if (quaternion)
        for (size_t i = 0; i + 3 < numbers; i += 4) QuaternionRealFirst(&v[i]);
    };
    out = Value::DeferredArray(name, std::make_shared<DeferredNumbers>(numbers, decode));
    return true;
  }
  if (!compressed || count < 16) {  // arrays under 16 elements are never compressed
    const char* p = c.Take(size_t(count) * esz * size_t(n));
    v.resize(size_t(count) * size_t(n));
    for (size_t i = 0; i < v.size(); ++i) v[i] = LoadScalar(t.scalar, p + esz * i);
    if (t.quaternion)
      for (size_t i = 0; i < count; ++i) QuaternionRealFirst(&v[4 * i]);
  } else if (integral) {
    v.resize(size_t(count));
    if (esz == 4) {
      const std::vector<uint32_t> ints = c.ReadCompressedInts32(count);
      for (size_t i = 0; i < count; ++i)
        v[i] = t.scalar == Scalar::Int ? double(int32_t(ints[i])) : double(ints[i]);
    } else {
      const std::vector<uint64_t> ints = c.ReadCompressedInts64(count);
      for (size_t i = 0; i < count; ++i)
        v[i] = t.scalar == Scalar::Int64 ? double(int64_t(ints[i])) : double(ints[i]);
    }
  } else {
    const char code = c.Read<char>();
    if (code == 'i') {  // floats that are all integers
      const std::vector<uint32_t> ints = c.ReadCompressedInts32(count);
      v.resize(size_t(count));
      for (size_t i = 0; i < count; ++i) v[i] = double(int32_t(ints[i]));
    } else if (code == 't') {  // a lookup table and indices into it
      const uint64_t lutSize = c.ReadCount(esz, false);
      const char* lut = c.Take(size_t(lutSize) * esz);
      const std::vector<uint32_t> idx = c.ReadCompressedInts32(count);
      v.resize(size_t(count));
      for (size_t i = 0; i < count; ++i) {
        if (idx[i] >= lutSize)
          c.Fail("lookup index " + std::to_string(idx[i]) + " out of a table of " +
                 std::to_string(lutSize));
        v[i] = LoadScalar(t.scalar, lut + esz * idx[i]);
      }
    } else {
      c.Fail(std::string("unknown compressed float array code ") +
             std::to_string(int(static_cast<unsigned char>(code))));
    }
  }
  out = Value::Numbers(name, std::move(v), true);
  return true;
}

std::vector<std::string> ValueReader::ReadTextItems(Cursor& c, int type) {
  const uint64_t count = c.ReadCount(4, file_.version.AtLeast(7));
  std::vector<std::string> items;
  items.reserve(size_t(count));
  for (uint64_t i = 0; i < count; ++i) {
    const uint32_t idx = c.Read<uint32_t>();
    // Token arrays hold token indices; string, asset and path expression arrays string ones.
    items.push_back(Type(type) == Type::Token ? file_.Token(idx, "values (token[])")
                                              : file_.String(idx, "values (string[])"));
  }
  return items;
}

bool ValueReader::Text(ValueRep rep, const std::string& declaredType, Value& out) {
  const std::string name = ResultName(declaredType, UsdaValueClass::Text, TypeName(rep.Type()));
  const Type type = Type(rep.Type());
  if (rep.IsArray()) {
    if (rep.Payload() == 0) {
      out = Value::Texts(name, {}, true);
      return true;
    }
    Cursor c = At(rep, (name + "[]").c_str());
    if (!file_.version.AtLeast(5)) c.Read<uint32_t>();
    out = Value::Texts(name, ReadTextItems(c, int(type)), true);
    return true;
  }
  std::string s;
  if (type == Type::PathExpression) {
    Cursor c = At(rep, "pathExpression");
    s = file_.String(c.Read<uint32_t>(), "values (pathExpression)");
  } else if (type == Type::String) {
    s = file_.String(rep.Inline32(), "values (string)");
  } else {  // tokens and asset paths are token indices
    s = file_.Token(rep.Inline32(), "values (token)");
  }
  out = Value::Text(name, std::move(s));
  return true;
}

Value ValueReader::ReadNestedValue(Cursor& c) {
  const uint64_t start = c.pos();
  const int64_t offset = c.Read<int64_t>();
  c.Seek(start + uint64_t(offset));
  ValueRep rep{c.Read<uint64_t>()};
  if (++depth_ > kMaxValueNesting) c.Fail("values nest deeper than 64 levels (a cycle?)");
  // Shared nested values could fan out exponentially; the total work is bounded instead.
  if (++nestedValues_ > kMaxNestedValues)
    c.Fail("more than 2^22 nested values (values that refer to each other?)");
  Value v;
  if (!ToValue(rep, "", v)) v = Value();  // list ops and the like inside a dictionary
  --depth_;
  return v;
}

Dictionary ValueReader::ReadDictionary(Cursor& c) {
  const uint64_t count = c.ReadCount(20);  // key index, value offset, value rep
  Dictionary dict;
  for (uint64_t i = 0; i < count; ++i) {
    std::string key = file_.String(c.Read<uint32_t>(), "values (dictionary key)");
    Value v = ReadNestedValue(c);
    if (!v.IsEmpty()) dict[std::move(key)] = std::move(v);
  }
  return dict;
}

bool ValueReader::ToValue(ValueRep rep, const std::string& declaredType, Value& out) {
  const int type = rep.Type();
  if (FindNumeric(type)) return Numeric(rep, declaredType, out);
  switch (Type(type)) {
    case Type::String:
    case Type::Token:
    case Type::AssetPath:
    case Type::PathExpression:
      return Text(rep, declaredType, out);
    case Type::Dictionary: {
      if (rep.IsInlined()) {  // only the empty dictionary is inlined
        out = Value::Dict({});
        return true;
      }
      Cursor c = At(rep, "dictionary");
      out = Value::Dict(ReadDictionary(c));
      return true;
    }
    case Type::ValueBlock:
      out = Value::Blocked();
      return true;
    case Type::TokenVector:
    case Type::StringVector:
    case Type::PathVector:
      out = Value::Texts("token", TextVector(rep), true);
      return true;
    case Type::DoubleVector: {
      Cursor c = At(rep, "double vector");
      const uint64_t count = c.ReadCount(8);
      c.Keep(count * sizeof(double));
      std::vector<double> v(static_cast<size_t>(count));
      const char* p = c.Take(size_t(count) * 8);
      for (size_t i = 0; i < count; ++i) v[i] = LoadScalar(Scalar::Double, p + 8 * i);
      out = Value::Numbers("double", std::move(v), true);
      return true;
    }
    case Type::Specifier:
      out = Value::Text("token", Enum(rep) == 0 ? "def" : Enum(rep) == 1 ? "over" : "class");
      return true;
    case Type::Permission:
      out = Value::Text("token", Enum(rep) == 0 ? "public" : "private");
      return true;
    case Type::Variability:
      out = Value::Text("token", Enum(rep) == 0 ? "varying" : "uniform");
      return true;
    case Type::Value:
    case Type::UnregisteredValue: {
      Cursor c = At(rep, "value");
      out = ReadNestedValue(c);
      return !out.IsEmpty();
    }
    case Type::Relocates: {
      Cursor c = At(rep, "relocates");
      const uint64_t count = c.ReadCount(8);
      Dictionary d;
      for (uint64_t i = 0; i < count; ++i) {
        std::string from = file_.Path(c.Read<uint32_t>(), "values (relocates)").text;
        std::string to = file_.Path(c.Read<uint32_t>(), "values (relocates)").text;
        d[from] = Value::Text("string", to);
      }
      out = Value::Dict(std::move(d));
      return true;
    }
    default:
      return false;
  }
}

uint32_t ValueReader::Enum(ValueRep rep) {
  uint32_t v = rep.Inline32();
  if (Type(rep.Type()) == Type::Variability && v == 2) v = 1;  // legacy "config" is uniform
  return v;
}

std::vector<std::string> ValueReader::TextVector(ValueRep rep) {
  const Type type = Type(rep.Type());
  if (type != Type::TokenVector && type != Type::StringVector && type != Type::PathVector)
    Fail("expected a token, string or path vector, found value type " + std::to_string(rep.Type()));
  Cursor c = At(rep, "vector");
  const uint64_t count = c.ReadCount(4);
  std::vector<std::string> out;
  out.reserve(size_t(count));
  for (uint64_t i = 0; i < count; ++i) {
    const uint32_t idx = c.Read<uint32_t>();
    out.push_back(type == Type::TokenVector    ? file_.Token(idx, "values (token vector)")
                  : type == Type::StringVector ? file_.String(idx, "values (string vector)")
                                               : file_.Path(idx, "values (path vector)").text);
  }
  return out;
}

template <class T, class ReadItem>
static ListOp<T> ReadListOp(Cursor& c, ReadItem readItem) {
  ListOp<T> op;
  const uint8_t bits = c.Read<uint8_t>();
  op.isExplicit = bits & 1;
  std::vector<T>* lists[] = {&op.explicitItems, &op.added,     &op.deleted,
                             &op.ordered,       &op.prepended, &op.appended};
  const int bit[] = {1, 2, 3, 4, 5, 6};
  // Stored in the order explicit, added, prepended, appended, deleted, ordered.
  const int order[] = {0, 1, 4, 5, 2, 3};
  for (int k : order) {
    if (!(bits & (1 << bit[k]))) continue;
    const uint64_t count = c.ReadCount(4);
    lists[k]->reserve(size_t(count));
    for (uint64_t i = 0; i < count; ++i) lists[k]->push_back(readItem(c));
  }
  return op;
}

ListOp<std::string> ValueReader::TextListOp(ValueRep rep) {
  const Type type = Type(rep.Type());
  if (type != Type::TokenListOp && type != Type::StringListOp && type != Type::PathListOp)
    Fail("expected a token, string or path list op, found value type " +
         std::to_string(rep.Type()));
  Cursor c = At(rep, "list op");
  return ReadListOp<std::string>(c, [&](Cursor& cc) -> std::string {
    const uint32_t idx = cc.Read<uint32_t>();
    if (type == Type::TokenListOp) return file_.Token(idx, "values (token list op)");
    if (type == Type::StringListOp) return file_.String(idx, "values (string list op)");
    return file_.Path(idx, "values (path list op)").text;
  });
}

Reference ValueReader::ReadReference(Cursor& c, bool isPayload) {
  Reference r;
  r.assetPath = file_.String(c.Read<uint32_t>(), "values (reference asset)");
  r.primPath = file_.Path(c.Read<uint32_t>(), "values (reference path)").text;
  if (!isPayload || file_.version.AtLeast(8)) {  // payload offsets came in 0.8.0
    r.layerOffset = c.Read<double>();
    r.layerScale = c.Read<double>();
  }
  if (!isPayload) ReadDictionary(c);  // customData: not kept
  return r;
}

ListOp<Reference> ValueReader::ReferenceListOp(ValueRep rep) {
  const Type type = Type(rep.Type());
  if (type == Type::Payload) {  // before 0.8.0 a prim had at most one payload
    Cursor c = At(rep, "payload");
    Reference r = ReadReference(c, true);
    ListOp<Reference> op;
    op.isExplicit = true;
    if (!r.assetPath.empty() || !r.primPath.empty()) op.explicitItems.push_back(r);
    return op;
  }
  if (type != Type::ReferenceListOp && type != Type::PayloadListOp)
    Fail("expected a reference or payload list op, found value type " + std::to_string(rep.Type()));
  Cursor c = At(rep, "reference list op");
  const bool isPayload = type == Type::PayloadListOp;
  return ReadListOp<Reference>(c, [&](Cursor& cc) { return ReadReference(cc, isPayload); });
}

std::vector<std::pair<double, double>> ValueReader::LayerOffsets(ValueRep rep) {
  if (Type(rep.Type()) != Type::LayerOffsetVector)
    Fail("expected layer offsets, found value type " + std::to_string(rep.Type()));
  Cursor c = At(rep, "layer offsets");
  const uint64_t count = c.ReadCount(16);
  std::vector<std::pair<double, double>> out;
  for (uint64_t i = 0; i < count; ++i) {
    const double offset = c.Read<double>();
    const double scale = c.Read<double>();
    out.emplace_back(offset, scale);
  }
  return out;
}

std::map<std::string, std::string> ValueReader::VariantSelections(ValueRep rep) {
  if (Type(rep.Type()) != Type::VariantSelectionMap)
    Fail("expected variant selections, found value type " + std::to_string(rep.Type()));
  Cursor c = At(rep, "variant selections");
  const uint64_t count = c.ReadCount(8);
  std::map<std::string, std::string> out;
  for (uint64_t i = 0; i < count; ++i) {
    std::string set = file_.String(c.Read<uint32_t>(), "values (variant selection)");
    out[set] = file_.String(c.Read<uint32_t>(), "values (variant selection)");
  }
  return out;
}

TimeSamples ValueReader::Samples(ValueRep rep, const std::string& declaredType) {
  if (Type(rep.Type()) != Type::TimeSamples)
    Fail("expected time samples, found value type " + std::to_string(rep.Type()));
  Cursor c = At(rep, "time samples");
  // An offset to the times' rep, the rep, an offset to the values' reps, then the reps.
  uint64_t start = c.pos();
  c.Seek(start + uint64_t(c.Read<int64_t>()));
  ValueRep timesRep{c.Read<uint64_t>()};
  start = c.pos();
  c.Seek(start + uint64_t(c.Read<int64_t>()));
  const uint64_t count = c.ReadCount(8);
  Value times;
  if (!ToValue(timesRep, "double", times) || !times.IsNumeric() || times.numbers().size() != count)
    c.Fail("time samples have " + std::to_string(count) + " values and " +
           std::to_string(times.numbers().size()) + " times");
  TimeSamples out;
  for (uint64_t i = 0; i < count; ++i) {
    ValueRep valueRep{c.Read<uint64_t>()};
    Value v;
    if (ToValue(valueRep, declaredType, v)) out[times.numbers()[size_t(i)]] = std::move(v);
  }
  return out;
}

}  // namespace hds::crate
