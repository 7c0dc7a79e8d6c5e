#pragma once
// Screen-space stroke centerlines of `hdstylized paint`, picked onto the surface through the
// renderer's id and position AOVs (the same pixels `hdstylized render` would draw).

#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "schemas/stage.h"
#include "shading/stroke.h"

namespace hds {

// Renders `stage` at `time` through the stroke's camera and resolution and returns each
// centerline pixel's surface point on the stroke's mesh, in the mesh's object space. False,
// with `error` naming the stroke (`index`), pixel and camera, when a pixel misses the mesh.
bool PickCenterline(const std::shared_ptr<Stage>& stage, const Stroke& stroke, int index,
                    double time, std::vector<glm::dvec3>* out, std::string* error);

}  // namespace hds
