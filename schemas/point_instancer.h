#pragma once
// UsdGeomPointInstancer at a time code: which prototype each instance draws and the
// instance's transform relative to the instancer. Prototype subtrees and nested instancers are
// expanded by the scene delegate (delegate/scene_delegate.cpp), which knows what is drawn.

#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "base/diagnostics.h"
#include "schemas/stage.h"

namespace hds {

struct PointInstance {
  size_t index = 0;    // into protoIndices
  int64_t id = 0;      // ids[index], or index when `ids` is not authored (USD's default)
  int protoIndex = 0;  // into PointInstancerData::prototypes
  glm::dmat4 transform = glm::dmat4(1.0);  // InstanceTransform(): instancer space
};

struct PointInstancerData {
  std::vector<std::string> prototypes;   // `rel prototypes` targets; protoIndices index them
  std::vector<PointInstance> instances;  // drawn ones: valid, not invisible, not inactive
};

// USD's per-instance transform (UsdGeomPointInstancer::ComputeInstanceTransformsAtTime, row
// vectors: scale * orient * translate): column vectors T * R * S. The prototype root's local
// transform goes on the right of it, the instancer's world transform on the left.
glm::dmat4 InstanceTransform(const glm::dvec3& position, const glm::dquat& orientation,
                             const glm::dvec3& scale);

// Reads `protoIndices`, `positions`, `orientations` (quath, or `orientationsf`), `scales`,
// `ids`, `invisibleIds` and the `inactiveIds` metadata (an explicit list, plus the items of
// prepend/append/add edits, less those of delete, as far as the strongest layer authors them)
// at `time`. Bad input (a protoIndex out of range, positions shorter than protoIndices, a
// prototype target that does not exist, a NaN or infinite value) is one warning each naming
// the file, line and prim; those instances are skipped.
PointInstancerData ReadPointInstancer(const Stage& stage, const Prim& instancer, double time,
                                      Diagnostics& diag);

// Any per-instance attribute of the instancer has more than one distinct sample.
bool IsPointInstancerTimeVarying(const Prim& instancer);

}  // namespace hds
