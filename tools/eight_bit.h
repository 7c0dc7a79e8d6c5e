#pragma once
// Linear float -> 8 bits exactly as OpenImageIO 2.4 converts a frame for PNG (its built-in
// linear_to_sRGB, then its float -> uint8 rounding), so the PNG writer without OpenImageIO
// (tools/png_writer.h) writes the bytes it wrote. Values below 0 give 0, above 1 give 255.

#include <cstdint>
#include <cstring>

namespace hds {

// One conversion: 255 thresholds (byte b is the first whose threshold the value reaches) and,
// so that a lookup is no binary search (20 ns a channel, most of a frame's encoding), the byte
// at the start of each of the 16256 buckets of a float's top 16 bits below 1.0 (1/128 of an
// octave, narrower than the gaps between thresholds, so at most a step or two is walked).
class EightBitCurve {
 public:
  explicit EightBitCurve(const uint32_t* thresholdBits);
  uint8_t operator()(float v) const {
    uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    if (bits >> 31) return 0;      // negative, and -0, which the first threshold exceeds
    if (bits >= kOne) return 255;  // 1 and above, +inf, NaN: as a binary search would give
    uint8_t byte = start_[bits >> 16];
    while (byte < 255 && v >= thresholds_[byte]) ++byte;
    return byte;
  }

 private:
  static constexpr uint32_t kOne = 0x3f800000u;  // 1.0f: every threshold is at most 1
  float thresholds_[255];
  uint8_t start_[kOne >> 16];
};

// A colour channel, linear (straight, not premultiplied) -> sRGB-encoded byte.
const EightBitCurve& SrgbCurve();
// An alpha channel: no transfer function, only the rounding.
const EightBitCurve& LinearCurve();

inline uint8_t LinearToSrgb8(float v) { return SrgbCurve()(v); }
inline uint8_t LinearTo8(float v) { return LinearCurve()(v); }

}  // namespace hds
