#pragma once
// A rendered frame as the page shows it: the linear, premultiplied RGBA of the color AOV over
// the viewport's grey, in sRGB (IEC 61966-2-1), 8 bits, RGBA rows top-down, as ImageData
// takes them in the browser without any decoding.

#include <cstdint>
#include <vector>

namespace hds {

// Linear grey the background shows (sRGB 0.24).
constexpr float kViewportBackground = 0.0467f;

std::vector<uint8_t> DisplayImage(const std::vector<float>& linearRgba, int width, int height);

}  // namespace hds
