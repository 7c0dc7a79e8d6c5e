#include "delegate/frame_plan.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

#include "delegate/aov.h"
#include "delegate/default_lights.h"
#include "delegate/finite_values.h"
#include "shading/reference_shader.h"

namespace hds {

namespace {

constexpr int kMaxLights = 8;
constexpr int kGuaranteedColorAttachments = 8;  // GL_MAX_COLOR_ATTACHMENTS is at least 8

// The default lights go first, so that the stage's own lights are the ones a full list drops.
void PlanLights(const RenderIndex& index, const RenderRequest& request, FramePlan* frame,
                Diagnostics& diag) {
  std::vector<std::pair<std::string, LightData>> lights;
  frame->defaultLights = UseDefaultLights(request.defaultLights, index.lights().size());
  if (frame->defaultLights)
    for (LightData& light : DefaultCameraLights(glm::inverse(glm::dmat4(frame->camera.view))))
      lights.emplace_back(light.path, std::move(light));
  for (const auto& [path, light] : index.lights()) lights.emplace_back(path, light.data());
  for (const auto& [path, light] : lights) {
    if (int(frame->lights.size()) == kMaxLights) {
      diag.Warning({}, "more than " + std::to_string(kMaxLights) + " lights; '" + path +
                           "' and later ones are ignored");
      break;
    }
    if (!FirstNonFinite(light).empty()) continue;  // reported by the scene delegate
    sl::ShadingLight l = ToShadingLight(light);
    l.position = glm::vec3(light.Position() - frame->eye);
    frame->lights.push_back(l);
  }
}

// Which passes the frame needs, from the materials of what is drawn.
void PlanPasses(const RenderIndex& index, const RenderRequest& request, FramePlan* frame,
                Diagnostics& diag) {
  float nextId = 1.0f;
  int validMeshes = 0;
  for (const auto& [path, mesh] : index.meshes()) {
    validMeshes += mesh->IsValid();
    if (!mesh->IsValid() || !mesh->IsVisible()) continue;
    for (const MaterialRange& range : mesh->drawData().ranges) {
      if (!frame->materialIds.count(range.materialPath))
        frame->materialIds[range.materialPath] = nextId++;
      if (RangeOpacity(index, *mesh, range, request.bareLambert) == OpacityMode::Blend) {
        frame->transparent = true;
        continue;  // drawn after the edge field, which sees opaque surfaces only
      }
      const MaterialPrim& material = index.MaterialFor(range.materialPath);
      if (material.usesEdgeField())
        frame->widestEdge =
            std::max(frame->widestEdge, material.EdgeWidthPixels(float(frame->internalHeight)));
      frame->widestLine =
          std::max(frame->widestLine, material.WidestLinePixels(float(frame->internalHeight)));
    }
  }
  frame->edgeField = frame->widestEdge > 0.0f && !request.bareLambert;
  frame->lines = frame->widestLine > 0.0f && !request.bareLambert;
  // An empty image from a stage whose every mesh was rejected (or that has none) is an error
  // in the pipeline's eyes, though not in a renderer's: hidden meshes do not count.
  if (validMeshes == 0) {
    const size_t n = index.meshes().size();
    diag.Warning({},
                 n == 0 ? "the stage has no mesh to draw; the image is empty"
                        : "every mesh was rejected (" + std::to_string(n) +
                              (n == 1 ? " mesh" : " meshes") +
                              ", see the errors above): the image is blank",
                 StrictClass::NothingDrawn);
  }
  bool allToon = !frame->materialIds.empty();
  for (const auto& [path, id] : frame->materialIds)
    allToon = allToon && !index.MaterialFor(path).IsLitSphere();
  // The capture holds one surface per pixel: a blended one over another is not relit.
  // The capture's targets go beside the frame's own: with every AOV and the lines AOV they would
  // pass the 8 colour attachments GL guarantees, and such a frame is drawn every time.
  const int attachments = 1 + (frame->Aovs() ? 3 : 0) + (frame->aovLines ? 1 : 0);
  frame->relightable = request.relight && !request.bareLambert && !request.edgeFieldReference &&
                       allToon && !frame->transparent &&
                       attachments + kCaptureTargetCount <= kGuaranteedColorAttachments;
  frame->captureKey = {frame->internalWidth,
                       frame->internalHeight,
                       frame->AovTargets(),
                       request.precision,
                       request.edgeMethod,
                       request.edgeSamples,
                       frame->viewProjection,
                       frame->viewRotation,
                       frame->eye,
                       frame->camera.orthographic,
                       index.surfaceVersion(),
                       (frame->lines ? 1 : 0) | (frame->aovLines ? 2 : 0)};
}

}  // namespace

OpacityMode RangeOpacity(const RenderIndex& index, const MeshPrim& mesh, const MaterialRange& range,
                         bool bareLambert) {
  if (bareLambert) return OpacityMode::Opaque;
  return index.MaterialFor(range.materialPath).OpacityFor(mesh.HasTranslucentDisplayOpacity());
}

bool PlanFrame(const RenderIndex& index, const RenderRequest& request, FramePlan* frame,
               Diagnostics& diag) {
  frame->request = &request;
  const RenderSettingsData settings = index.settings().value_or(RenderSettingsData{});
  const glm::ivec2 resolution = request.resolution.x > 0 ? request.resolution : settings.resolution;
  frame->width = std::max(1, resolution.x);
  frame->height = std::max(1, resolution.y);
  frame->factor =
      std::clamp(request.supersample > 0 ? request.supersample : settings.supersample, 1, 16);
  frame->internalWidth = frame->width * frame->factor;
  frame->internalHeight = frame->height * frame->factor;
  for (const std::string& aov : request.aovs)
    if (!FindAov(aov) || aov == "color") {
      diag.Error({}, "unknown AOV '" + aov + "' (" + AovNames() + ")");
      return false;
    }
  frame->aovNormal = request.Wants("normal");
  frame->aovPosition = request.Wants("depth") || request.Wants("position");
  frame->aovId = request.Wants("id");
  frame->aovLines = request.Wants("lines");
  frame->edgeSettings = settings.edge;
  frame->edgeSamples =
      std::max(1, request.edgeSamples > 0 ? request.edgeSamples : settings.edge.samples);

  const double aspect = double(frame->width) / double(frame->height) / settings.pixelAspectRatio;
  if (!ChooseFrameCamera(index, request, aspect, &frame->camera, diag)) return false;
  frame->eye = glm::dvec3(glm::inverse(glm::dmat4(frame->camera.view))[3]);
  // The view without its translation, applied to eye-relative positions.
  frame->viewRotation =
      glm::mat4(glm::dmat4(frame->camera.view) * glm::translate(glm::dmat4(1.0), frame->eye));
  frame->viewProjection = frame->camera.projection * frame->viewRotation;
  PlanLights(index, request, frame, diag);
  PlanPasses(index, request, frame, diag);
  return true;
}

}  // namespace hds
