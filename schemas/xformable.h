#pragma once
// UsdGeomXformable: local and world transforms from xformOps at a time code.
// Column-vector convention (glm): p_world = World * p_local.

#include <glm/glm.hpp>

#include "base/diagnostics.h"
#include "schemas/stage.h"

namespace hds {

// Local transform from `xformOpOrder`: translate|scale|rotateX/Y/Z|rotateXYZ (and the other
// five orders)|orient|transform, op suffixes (`xformOp:translate:pivot`), `!invert!`.
// `resetsXformStack` is set when the order starts with `!resetXformStack!`.
// Unknown ops or ops missing their attribute are reported once in `diag` (when given) and
// treated as identity.
glm::dmat4 ComputeLocalTransform(const Prim& prim, double time, bool* resetsXformStack = nullptr,
                                 Diagnostics* diag = nullptr);
// Product of local transforms from the root down, honoring !resetXformStack!.
glm::dmat4 ComputeWorldTransform(const Prim& prim, double time);
// `xformOpOrder` or an `xformOp:*` attribute: what the prim's local transform reads.
bool IsTransformAttribute(const std::string& name);
// True when any xformOp of this prim or of an ancestor has more than one distinct sample.
bool IsTransformTimeVarying(const Prim& prim);
// `visibility` inherited from ancestors ("invisible" anywhere above hides).
bool IsVisible(const Prim& prim, double time);
// `purpose` (default, render, proxy, guide), inherited.
std::string ComputePurpose(const Prim& prim);

}  // namespace hds
