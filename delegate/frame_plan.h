#pragma once
// What one frame does, decided once from the synced render index and the request before any
// pass runs: the image and sample sizes, the camera, the shading lights, the material slots,
// which passes run (edge field and its reach, transparent, whether the frame may be relit)
// and which AOV targets are drawn. The passes read the plan; none loops over the index to
// decide again.

#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

#include "delegate/frame_camera.h"
#include "delegate/render_index.h"
#include "delegate/render_request.h"
#include "delegate/surface_capture.h"
#include "shading/glsl_cpp.h"
#include "shading/opacity.h"

namespace hds {

// An instanced mesh's instances in its buffer: those that do not mirror first.
struct InstanceCounts {
  uint32_t upright = 0, mirrored = 0;
};

struct FramePlan {
  const RenderRequest* request = nullptr;
  int width = 0, height = 0;  // output resolution
  int factor = 1;             // supersampling: factor × factor samples per pixel
  int internalWidth = 0, internalHeight = 0;
  FrameCamera camera;
  glm::dvec3 eye = glm::dvec3(0);  // drawing happens relative to the eye (precision far out)
  glm::mat4 viewProjection = glm::mat4(1.0f);  // of eye-relative world positions
  glm::mat4 viewRotation = glm::mat4(1.0f);
  std::vector<sl::ShadingLight> lights;  // eye-relative positions
  bool defaultLights = false;            // lit by the default camera lights
  // The edge field runs (a drawn material uses edge enhancement), as wide as the widest one.
  bool edgeField = false;
  float widestEdge = 0.0f;  // pixels at the internal resolution
  int edgeSamples = 1;      // the sparse method's M
  EdgeFieldSettings edgeSettings;
  // Ink lines run (a drawn opaque material has lines), as wide as the widest one can be.
  bool lines = false;
  float widestLine = 0.0f;  // pixels at the internal resolution, width curves included
  // The AOV attachments (1: normal, 2: position + depth, 3: id): all of them exist when any
  // AOV is requested, only the requested ones are drawn, cleared and read back.
  bool aovNormal = false, aovPosition = false, aovId = false;
  bool aovLines = false;  // the lines AOV: the last attachment of the shading and resolve targets
  bool transparent = false;  // a blended range is drawn: the transparent pass runs
  // The frame may be relit from a kept surface capture with this key (all toon, nothing
  // blended, relighting not turned off); whether it is depends on the GPU side's capture.
  bool relightable = false;
  SurfaceCaptureKey captureKey;
  bool capture = false;                      // the shading pass keeps the surface capture
  std::map<std::string, float> materialIds;  // g-buffer ids and stencil slots, background -1
  // Filled on the GPU side (RenderDelegate::PrepareIds): the id AOV value of each
  // non-instanced mesh, and the instance buffers' counts.
  std::map<const MeshPrim*, float> primIds;
  std::map<const MeshPrim*, InstanceCounts> instanceCounts;

  // Per color attachment of the shading and resolve targets: whether this frame draws it.
  std::vector<bool> Written() const {
    std::vector<bool> written = {true};
    if (Aovs()) written.insert(written.end(), {aovNormal, aovPosition, aovId});
    if (capture) written.insert(written.end(), kCaptureTargetCount, true);
    if (aovLines) written.push_back(true);
    return written;
  }
  // The g-buffer is drawn for the edge field and for lines.
  bool GeometryBuffer() const { return edgeField || lines; }
  int AovTargets() const { return (aovNormal ? 1 : 0) | (aovPosition ? 2 : 0) | (aovId ? 4 : 0); }
  bool Aovs() const { return AovTargets() != 0; }
  int CaptureFirst() const { return Aovs() ? 4 : 1; }  // the capture's first color attachment
  const InstanceCounts* CountsOf(const MeshPrim& mesh) const {
    auto it = instanceCounts.find(&mesh);
    return it == instanceCounts.end() ? nullptr : &it->second;
  }
};

// How `range` of `mesh` is drawn: opaque, cut out or blended (Lambert frames draw all opaque).
OpacityMode RangeOpacity(const RenderIndex& index, const MeshPrim& mesh, const MaterialRange& range,
                         bool bareLambert);

// Plans the frame of `index` for `request`. False, with the error in `diag`, for an unknown
// AOV or a requested camera that is not one; warnings for dropped lights and empty images.
bool PlanFrame(const RenderIndex& index, const RenderRequest& request, FramePlan* plan,
               Diagnostics& diag);

}  // namespace hds
