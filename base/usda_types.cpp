#include "base/usda_types.h"

#include <utility>

namespace hds {

namespace {

bool StartsWith(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}

UsdaTypeInfo Numeric(int tupleSize, bool integral = false) {
  UsdaTypeInfo t;
  t.valueClass = UsdaValueClass::Numeric;
  t.tupleSize = tupleSize;
  t.integral = integral;
  return t;
}

// OpenUSD's pxr/usd/sdf/parserHelpers.cpp, "Backwards compatibility": each legacy name and the
// type Sdf registers it as (its swap of NormalFloat/VectorFloat and Normal/Vector included).
const std::pair<std::string_view, std::string_view> kLegacyTypeNames[] = {
    {"Vec2i", "int2"},         {"Vec2h", "half2"},          {"Vec2f", "float2"},
    {"Vec2d", "double2"},      {"Vec3i", "int3"},           {"Vec3h", "half3"},
    {"Vec3f", "float3"},       {"Vec3d", "double3"},        {"Vec4i", "int4"},
    {"Vec4h", "half4"},        {"Vec4f", "float4"},         {"Vec4d", "double4"},
    {"PointFloat", "point3f"}, {"Point", "point3d"},        {"NormalFloat", "vector3f"},
    {"Normal", "vector3d"},    {"VectorFloat", "normal3f"}, {"Vector", "normal3d"},
    {"ColorFloat", "color3f"}, {"Color", "color3d"},        {"Quath", "quath"},
    {"Quatf", "quatf"},        {"Quatd", "quatd"},          {"Matrix2d", "matrix2d"},
    {"Matrix3d", "matrix3d"},  {"Matrix4d", "matrix4d"},    {"Frame", "frame4d"},
    {"Transform", "matrix4d"}, {"PointIndex", "int"},       {"EdgeIndex", "int"},
    {"FaceIndex", "int"},      {"Schema", "token"},
};

}  // namespace

std::string CurrentUsdaTypeName(std::string_view typeName) {
  std::string_view base = typeName;
  const bool array = base.size() > 2 && base.substr(base.size() - 2) == "[]";
  if (array) base.remove_suffix(2);
  for (const auto& [legacy, current] : kLegacyTypeNames)
    if (base == legacy) return std::string(current) + (array ? "[]" : "");
  return std::string(typeName);
}

UsdaTypeInfo LookupUsdaType(std::string_view n) {
  if (n.size() >= 2 && n.substr(n.size() - 2) == "[]") n.remove_suffix(2);

  if (n == "bool" || n == "uchar" || n == "int" || n == "uint" || n == "int64" || n == "uint64")
    return Numeric(1, true);
  if (n == "half" || n == "float" || n == "double" || n == "timecode") return Numeric(1);
  if (n == "string" || n == "token" || n == "asset" || n == "pathExpression") {
    UsdaTypeInfo t;
    t.valueClass = UsdaValueClass::Text;
    return t;
  }
  if (n == "opaque" || n == "group") {
    UsdaTypeInfo t;
    t.valueClass = UsdaValueClass::Opaque;
    return t;
  }
  if (n == "dictionary") {
    UsdaTypeInfo t;
    t.valueClass = UsdaValueClass::Dictionary;
    return t;
  }
  if (n == "matrix2d" || n == "matrix3d" || n == "matrix4d" || n == "frame4d") {
    const int rows = n[n.size() - 2] - '0';
    UsdaTypeInfo t = Numeric(rows * rows);
    t.matrixRows = rows;
    return t;
  }
  if (n == "quath" || n == "quatf" || n == "quatd") {
    UsdaTypeInfo t = Numeric(4);
    t.quaternion = true;
    return t;
  }
  // half2 .. int4: a base name and a digit.
  for (std::string_view base : {"half", "float", "double", "int"}) {
    if (n.size() == base.size() + 1 && StartsWith(n, base)) {
      const char d = n.back();
      if (d >= '2' && d <= '4') return Numeric(d - '0', base == "int");
    }
  }
  // Roles: point3f, normal3d, vector3h, color3f, color4f, texCoord2f, texCoord3d.
  for (std::string_view role : {"point", "normal", "vector", "color", "texCoord"}) {
    if (n.size() == role.size() + 2 && StartsWith(n, role)) {
      const char d = n[n.size() - 2];
      const char prec = n.back();
      if (d >= '2' && d <= '4' && (prec == 'h' || prec == 'f' || prec == 'd'))
        return Numeric(d - '0');
    }
  }
  // Unknown: guess the shape so that values still group sensibly.
  UsdaTypeInfo t;
  if (!n.empty()) {
    size_t i = n.size() - 1;
    if (!(n[i] >= '0' && n[i] <= '9') && i > 0) --i;
    if (n[i] >= '2' && n[i] <= '4') t.tupleSize = n[i] - '0';
  }
  return t;
}

}  // namespace hds
