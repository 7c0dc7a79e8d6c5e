#include "tools/serve/frame_image.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace hds {

namespace {

constexpr int kSteps = 4096;  // linear [0, 1] in steps finer than 8-bit sRGB's darkest step

const std::array<uint8_t, kSteps + 1>& EncodeTable() {
  static const std::array<uint8_t, kSteps + 1> table = [] {
    std::array<uint8_t, kSteps + 1> t{};
    for (int i = 0; i <= kSteps; ++i) {
      const double l = double(i) / kSteps;
      const double s = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
      t[size_t(i)] = uint8_t(std::lround(std::clamp(s, 0.0, 1.0) * 255.0));
    }
    return t;
  }();
  return table;
}

}  // namespace

std::vector<uint8_t> DisplayImage(const std::vector<float>& linearRgba, int width, int height) {
  const auto& table = EncodeTable();
  const size_t pixels = size_t(width) * size_t(height);
  std::vector<uint8_t> out(pixels * 4, 255);
  for (size_t p = 0; p < pixels && 4 * p + 3 < linearRgba.size(); ++p) {
    const float* c = &linearRgba[4 * p];
    const float alpha = std::isfinite(c[3]) ? std::clamp(c[3], 0.0f, 1.0f) : 1.0f;
    for (int k = 0; k < 3; ++k) {
      const float v = (std::isfinite(c[k]) ? c[k] : 0.0f) + (1.0f - alpha) * kViewportBackground;
      out[4 * p + size_t(k)] = table[size_t(std::clamp(v, 0.0f, 1.0f) * kSteps + 0.5f)];
    }
  }
  return out;
}

}  // namespace hds
