#pragma once
// Dirty bits: what of a prim changed since its last Sync, per prim type as in Hydra (the rprim
// bits of HdChangeTracker; HdCamera's, HdLight's and HdMaterial's own). A prim's Sync reads
// from the scene delegate only what its bits say and clears them.

#include <cstdint>

namespace hds {

using DirtyBits = uint32_t;

namespace Dirty {
constexpr DirtyBits Clean = 0;
constexpr DirtyBits AllDirty = ~0u;  // a new prim: everything is read
}  // namespace Dirty

// Meshes (and implicit shapes, drawn as meshes).
namespace MeshDirty {
constexpr DirtyBits Topology = 1u << 0;     // faceVertexCounts/Indices, subdivision tags, scheme
constexpr DirtyBits Points = 1u << 1;       // points (deformation)
constexpr DirtyBits Primvar = 1u << 2;      // primvars: offsets, st, normals, displayColor
constexpr DirtyBits Transform = 1u << 3;    // world transform (of an instanced mesh: instances)
constexpr DirtyBits MaterialId = 1u << 4;   // material binding
constexpr DirtyBits Visibility = 1u << 5;   // (of an instanced mesh: which instances)
constexpr DirtyBits DoubleSided = 1u << 6;  // doubleSided
constexpr DirtyBits RefineLevel = 1u << 7;  // stylized:refineLevel
}  // namespace MeshDirty

namespace CameraDirty {
constexpr DirtyBits Params = 1u << 0;  // projection, apertures, clipping (and the transform)
constexpr DirtyBits Transform = 1u << 1;
}  // namespace CameraDirty

namespace LightDirty {
constexpr DirtyBits Params = 1u << 0;  // inputs, shaping, straight-light API (and the transform)
constexpr DirtyBits Transform = 1u << 1;
}  // namespace LightDirty

namespace MaterialDirty {
constexpr DirtyBits Params = 1u << 0;  // the network: any shader input or connection
}  // namespace MaterialDirty

}  // namespace hds
