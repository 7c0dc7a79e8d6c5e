#include "delegate/request_names.h"

#include <utility>

namespace hds {

namespace {
template <class T, size_t N>
bool Find(const std::pair<const char*, T> (&names)[N], const std::string& name, T* out) {
  for (const auto& [n, value] : names)
    if (name == n) {
      *out = value;
      return true;
    }
  return false;
}
}  // namespace

bool ParseEdgeFieldMethod(const std::string& name, EdgeFieldMethod* method) {
  static const std::pair<const char*, EdgeFieldMethod> kNames[] = {
      {"exact", EdgeFieldMethod::Exact}, {"sparse", EdgeFieldMethod::Sparse}};
  return Find(kNames, name, method);
}

bool ParseColorPrecision(const std::string& name, ColorPrecision* precision) {
  static const std::pair<const char*, ColorPrecision> kNames[] = {
      {"float", ColorPrecision::Float32}, {"half", ColorPrecision::Float16}};
  return Find(kNames, name, precision);
}

bool ParseDefaultLights(const std::string& name, DefaultLightsMode* mode) {
  static const std::pair<const char*, DefaultLightsMode> kNames[] = {
      {"auto", DefaultLightsMode::Auto},
      {"on", DefaultLightsMode::On},
      {"off", DefaultLightsMode::Off}};
  return Find(kNames, name, mode);
}

}  // namespace hds
