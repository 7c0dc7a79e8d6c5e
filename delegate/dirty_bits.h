#pragma once
// Dirty bits: what of a prim changed since its last Sync. A prim's Sync reads from the scene
// delegate only what its bits say and clears them.

#include <cstdint>

namespace hds {

using DirtyBits = uint32_t;

namespace Dirty {
constexpr DirtyBits Clean = 0;
constexpr DirtyBits Topology = 1u << 0;    // faceVertexCounts/Indices, subdivision tags, scheme
constexpr DirtyBits Points = 1u << 1;      // points (deformation)
constexpr DirtyBits Primvar = 1u << 2;     // primvars: offsets, st, normals, displayColor
constexpr DirtyBits Transform = 1u << 3;   // world transform
constexpr DirtyBits MaterialId = 1u << 4;  // material binding
constexpr DirtyBits Visibility = 1u << 5;
constexpr DirtyBits Params = 1u << 6;       // camera/light/material/settings parameters
constexpr DirtyBits RefineLevel = 1u << 7;  // subdivision level
constexpr DirtyBits AllDirty = ~0u;
}  // namespace Dirty

}  // namespace hds
