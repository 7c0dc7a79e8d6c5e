#pragma once
// The USD value type names the text format knows ("float3", "point3f[]", "matrix4d", ...) and
// what they mean for storage: numbers per element, text, dictionary. Private to schemas/.

#include <string>
#include <string_view>

namespace hds {

enum class UsdaValueClass { Numeric, Text, Opaque, Dictionary, Unknown };

struct UsdaTypeInfo {
  UsdaValueClass valueClass = UsdaValueClass::Unknown;
  int tupleSize = 1;        // numbers per element
  int matrixRows = 0;       // 2, 3 or 4 for matrices, else 0
  bool integral = false;    // bool/int family: held, never interpolated
  bool quaternion = false;  // quath/quatf/quatd: "(real, i, j, k)", slerped
};

// `typeName` may carry a trailing "[]"; unknown names get a tuple size guessed from a trailing
// digit ("foo3" -> 3) and UsdaValueClass::Unknown.
UsdaTypeInfo LookupUsdaType(std::string_view typeName);

// The current name of a legacy type name that Sdf still reads ("PointFloat" -> "point3f",
// "Vec3f[]" -> "float3[]"); any other name is returned as it is.
std::string CurrentUsdaTypeName(std::string_view typeName);

}  // namespace hds
