#pragma once
// The draw order of the transparent pass: blended material ranges back to front, so that each
// "over" composites onto what lies behind it. Sorted per mesh by the distance from the eye to
// its bounds centre (an instanced mesh as one, at its instances' mean centre); there is no
// sorting per triangle or per instance, so one mesh that overlaps itself, or instances of one
// prototype, composite in their draw order (docs/architecture.md).

#include <glm/glm.hpp>
#include <vector>

#include "delegate/mesh_draw_data.h"

namespace hds {

class MeshPrim;

struct TransparentDraw {
  const MeshPrim* mesh = nullptr;
  const MaterialRange* range = nullptr;
};

// The distance from `eye` to the world-space centre of `mesh`'s bounds.
double EyeDistance(const MeshPrim& mesh, const glm::dvec3& eye);

// `draws` farthest first; ranges of one mesh keep their order.
void SortBackToFront(std::vector<TransparentDraw>* draws, const glm::dvec3& eye);

}  // namespace hds
