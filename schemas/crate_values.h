#pragma once
// Decoding of crate values (ValueRep -> our Value, list ops, time samples...): inlined values,
// out-of-line values, plain and compressed arrays, dictionaries. Defined by OpenUSD's
// crateFile.cpp (_Reader, _ValueHandler, _ReadPossiblyCompressedArray), crateDataTypes.h
// (the type enumerants) and crateValueInliners.h. Private to schemas/.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "base/value.h"
#include "schemas/crate_file.h"
#include "schemas/layer.h"

namespace hds::crate {

// Value types as stored (crateDataTypes.h).
enum class Type : int {
  Bool = 1,
  UChar,
  Int,
  UInt,
  Int64,
  UInt64,
  Half,
  Float,
  Double,
  String,
  Token,
  AssetPath,
  Matrix2d,
  Matrix3d,
  Matrix4d,
  Quatd,
  Quatf,
  Quath,
  Vec2d,
  Vec2f,
  Vec2h,
  Vec2i,
  Vec3d,
  Vec3f,
  Vec3h,
  Vec3i,
  Vec4d,
  Vec4f,
  Vec4h,
  Vec4i,
  Dictionary,
  TokenListOp,
  StringListOp,
  PathListOp,
  ReferenceListOp,
  IntListOp,
  Int64ListOp,
  UIntListOp,
  UInt64ListOp,
  PathVector,
  TokenVector,
  Specifier,
  Permission,
  Variability,
  VariantSelectionMap,
  TimeSamples,
  Payload,
  DoubleVector,
  LayerOffsetVector,
  StringVector,
  ValueBlock,
  Value,
  UnregisteredValue,
  UnregisteredValueListOp,
  PayloadListOp,
  TimeCode,
  PathExpression,
  Relocates
};

// How a numeric value type is stored: its scalar, numbers per element, and shape.
enum class Scalar { Bool, UChar, Int, UInt, Int64, UInt64, Half, Float, Double };
struct NumericType {
  const char* name;  // "float3", "matrix4d", "quatf", ...
  Scalar scalar;
  int components;
  bool quaternion = false;
  int matrixRows = 0;
};
const NumericType* FindNumeric(int type);  // nullptr for non-numeric types
size_t ScalarBytes(Scalar s);

// The USD type name of a stored value type ("float3", "token", "matrix4d"); "" if it has none.
const char* TypeName(int type);

class ValueReader {
 public:
  explicit ValueReader(const CrateFile& file) : file_(file) {}

  // A value of any scalar, array, text or dictionary type. `declaredType` (an attribute's
  // type without "[]", e.g. "point3f") names the result when it has the same kind; otherwise
  // the stored type does. Returns false for types our Value cannot hold (list ops, ...).
  bool ToValue(ValueRep rep, const std::string& declaredType, Value& out);
  ListOp<std::string> TextListOp(ValueRep rep);       // token, string and path list ops
  ListOp<Reference> ReferenceListOp(ValueRep rep);    // references, payloads, a single payload
  std::vector<std::string> TextVector(ValueRep rep);  // token, string and path vectors
  std::vector<std::pair<double, double>> LayerOffsets(ValueRep rep);
  std::map<std::string, std::string> VariantSelections(ValueRep rep);
  TimeSamples Samples(ValueRep rep, const std::string& declaredType);
  uint32_t Enum(ValueRep rep);  // specifier, permission, variability

 private:
  bool Numeric(ValueRep rep, const std::string& declaredType, Value& out);
  bool Text(ValueRep rep, const std::string& declaredType, Value& out);
  Dictionary ReadDictionary(Cursor& c);
  Value ReadNestedValue(Cursor& c);  // an int64 forward offset, then a ValueRep
  Reference ReadReference(Cursor& c, bool isPayload);
  std::vector<std::string> ReadTextItems(Cursor& c, int type);
  Cursor At(ValueRep rep, const char* what) const;
  [[noreturn]] void Fail(const std::string& what) const { file_.Fail("values", what); }

  const CrateFile& file_;
  int depth_ = 0;
  size_t nestedValues_ = 0;
};

}  // namespace hds::crate
