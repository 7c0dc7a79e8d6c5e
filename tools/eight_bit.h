#pragma once
// Linear float -> 8 bits exactly as OpenImageIO 2.4 converts a frame for PNG (its built-in
// linear_to_sRGB, then its float -> uint8 rounding), so the PNG writer without OpenImageIO
// (tools/png_writer.h) writes the bytes it wrote. Values below 0 give 0, above 1 give 255.

#include <cstdint>

namespace hds {

// A colour channel, linear (straight, not premultiplied) -> sRGB-encoded byte.
uint8_t LinearToSrgb8(float v);
// An alpha channel: no transfer function, only the rounding.
uint8_t LinearTo8(float v);

}  // namespace hds
