#pragma once
// Row views over float arrays: the primvar types Far::StencilTable, Far::PrimvarRefiner and
// Far::PatchTable's local point stencils interpolate (Clear + AddWithWeight). Internal to
// delegate/mesh_refiner.cpp and delegate/limit_tessellator.cpp.

#include <opensubdiv/far/primvarRefiner.h>

#include <algorithm>

namespace hds {
namespace rows {

// Common widths get fixed-size rows so the weighted sums unroll; measured about twice as fast as
// Osd::CpuEvaluator's generic-width kernel for xyz.
template <int W>
struct FixedRow {
  float v[W];
  void Clear() {
#pragma GCC unroll 4
    for (int i = 0; i < W; ++i) v[i] = 0.0f;
  }
  void AddWithWeight(const FixedRow& src, float weight) {
#pragma GCC unroll 4
    for (int i = 0; i < W; ++i) v[i] += weight * src.v[i];
  }
};
struct FloatRow {
  float* data;
  int width;
  void Clear() { std::fill(data, data + width, 0.0f); }
  void AddWithWeight(const FloatRow& src, float weight) {
    for (int i = 0; i < width; ++i) data[i] += weight * src.data[i];
  }
};
struct FloatRows {
  float* base;
  int width;
  FloatRow operator[](int i) const { return {base + size_t(i) * width, width}; }
};

// Calls fn(srcRows, dstRows) with row views of `width` floats.
template <class Fn>
inline void WithRows(const float* src, float* dst, int width, Fn&& fn) {
  switch (width) {
    case 1:
      return fn(reinterpret_cast<const FixedRow<1>*>(src), reinterpret_cast<FixedRow<1>*>(dst));
    case 2:
      return fn(reinterpret_cast<const FixedRow<2>*>(src), reinterpret_cast<FixedRow<2>*>(dst));
    case 3:
      return fn(reinterpret_cast<const FixedRow<3>*>(src), reinterpret_cast<FixedRow<3>*>(dst));
    case 4:
      return fn(reinterpret_cast<const FixedRow<4>*>(src), reinterpret_cast<FixedRow<4>*>(dst));
    default:
      return fn(FloatRows{const_cast<float*>(src), width}, FloatRows{dst, width});
  }
}

// Refinement level `level` of a primvar of `width` floats per value, from level - 1 (`src`) into
// `dst`. kind: 0 vertex, 1 varying, 2 face-varying (of `channel`).
inline void InterpolateLevel(const OpenSubdiv::Far::PrimvarRefiner& refiner, int kind, int channel,
                             int level, const float* src, float* dst, int width) {
  WithRows(src, dst, width, [&](auto s, auto d) {
    if (kind == 0)
      refiner.Interpolate(level, s, d);
    else if (kind == 1)
      refiner.InterpolateVarying(level, s, d);
    else
      refiner.InterpolateFaceVarying(level, s, d, channel);
  });
}

}  // namespace rows
}  // namespace hds
