#include "tools/paint_session.h"

#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>
#include <optional>

#include "base/interrupt.h"
#include "delegate/scene_delegate.h"
#include "schemas/camera.h"
#include "schemas/light.h"
#include "schemas/material.h"
#include "schemas/mesh.h"
#include "schemas/render_settings.h"
#include "schemas/xformable.h"
#include "shading/light_poses.h"
#include "shading/offset_mesh.h"
#include "shading/toon_material.h"
#include "tools/paint_picking.h"

namespace hds {

const char* OffsetPrimvar(OffsetTarget target) {
  return target == OffsetTarget::Diffuse ? "primvars:stylized:diffuseOffset"
                                         : "primvars:stylized:specularOffset";
}

namespace {

namespace fs = std::filesystem;

Value ToValue(const std::vector<float>& v) {
  return Value::Numbers("float", std::vector<double>(v.begin(), v.end()), true);
}

// The offsets of `mesh` and `target` as the stage has them, resolved like the renderer
// resolves them (samples win over the default, linear between them), so a stroke at a frame
// between two keys starts from what the render shows there. False with `error` when they are not
// one value per vertex (the brushes paint per-vertex offsets).
bool StartTrack(const Prim& mesh, OffsetTarget target, size_t vertexCount, Attribute* track,
                std::string* error) {
  *track = Attribute{};
  track->name = OffsetPrimvar(target);
  const Attribute* a = mesh.GetAttribute(OffsetPrimvar(target));
  if (!a || a->isFallback) return true;
  const std::string interpolation = a->Interpolation();
  if (!interpolation.empty() && interpolation != "vertex" && interpolation != "varying") {
    *error = std::string(OffsetPrimvar(target)) + " has interpolation '" + interpolation +
             "'; painting needs one offset per vertex";
    return false;
  }
  auto check = [&](const Value& v, const std::string& where) {
    const size_t n = v.AsFloatArray().size();
    if (!v.HasValue() || n == vertexCount) return true;
    *error = std::string(OffsetPrimvar(target)) + where + " has " + std::to_string(n) +
             " values; the mesh has " + std::to_string(vertexCount) + " vertices";
    return false;
  };
  if (a->defaultValue && !check(*a->defaultValue, "")) return false;
  for (const auto& [time, value] : a->timeSamples)
    if (!check(value, " at time " + NumberText(time))) return false;
  *track = *a;
  return true;
}

// The offsets at `frame` (nullopt: the default value) before the next stroke.
std::vector<float> CurrentOffsets(const Attribute& a, const std::optional<double>& frame,
                                  size_t vertexCount) {
  std::vector<float> o;
  if (frame)
    o = a.Get(*frame).AsFloatArray();
  else if (a.defaultValue && a.defaultValue->HasValue())
    o = a.defaultValue->AsFloatArray();
  o.resize(vertexCount, 0.0f);
  return o;
}

const Prim* FirstLight(const Stage& stage) {
  for (const Prim* p : stage.Traverse())
    if (IsLight(*p)) return p;
  return nullptr;
}

// The camera whose view direction the specular term uses: the stroke's own (screen-space
// strokes), else the render settings' camera, else the stage's first camera.
const Prim* ViewingCamera(const Stage& stage, const Stroke& stroke, double time) {
  std::string path = stroke.inScreenSpace ? stroke.screen.camera : "";
  if (path.empty())
    if (std::optional<RenderSettingsData> settings = ReadRenderSettings(stage, time))
      path = settings->cameraPath;
  if (!path.empty()) {
    const Prim* camera = stage.GetPrim(path);
    return camera && camera->IsA("Camera") ? camera : nullptr;
  }
  for (const Prim* p : stage.Traverse())
    if (p->IsA("Camera")) return p;
  return nullptr;
}

std::optional<StylizedMaterial> BoundMaterial(const Stage& stage, const Prim& mesh, double time) {
  Diagnostics quiet;
  const std::string bound = ComputeBoundMaterial(stage, mesh, &quiet);
  if (bound.empty()) return std::nullopt;
  std::optional<MaterialNetwork> net = ReadMaterial(stage, bound, time, quiet);
  if (!net) return std::nullopt;
  return ReadStylizedMaterial(*net, quiet);
}

// Default threshold: the lower threshold of the brightest tone of the bound ramp.
double DefaultThreshold(const std::optional<StylizedMaterial>& material, OffsetTarget target) {
  if (!material) return 0.0;
  const RampData& ramp =
      target == OffsetTarget::Diffuse ? material->toon.diffuseRamp : material->toon.specularRamp;
  return ramp.positions.size() >= 2 ? ramp.positions.back() : 0.0;
}

// The cage the brushes paint on: the mesh's points at `time`, with its authored vertex
// normals where the renderer shades with them (scheme none), else area-weighted ones, turned
// for left-handed meshes as the renderer turns them.
bool BuildOffsetMesh(const Prim& mesh, double time, OffsetMesh* out, Diagnostics& diag) {
  MeshTopology topology;
  if (!ReadMeshTopology(mesh, time, &topology, diag)) return false;
  std::vector<glm::dvec3> points, normals;
  for (const glm::vec3& p : ReadPoints(mesh, time)) points.emplace_back(p);
  if (topology.scheme == SubdivisionScheme::None)
    if (std::optional<Primvar> n = ReadNormals(mesh, time);
        n &&
        (n->interpolation == Interpolation::Vertex || n->interpolation == Interpolation::Varying) &&
        n->indices.empty()) {
      const std::vector<float> flat = n->FlattenedFloats();
      if (flat.size() == 3 * points.size())
        for (size_t i = 0; i < points.size(); ++i)
          normals.emplace_back(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
    }
  const size_t errorsBefore = diag.Errors().size();
  *out = OffsetMesh::FromPolygons(points, normals, topology.faceVertexCounts,
                                  topology.faceVertexIndices, diag, mesh.path());
  if (topology.leftHanded && normals.empty()) {
    normals = out->Normals();
    for (glm::dvec3& n : normals) n = -n;
    *out = OffsetMesh::FromPolygons(points, normals, topology.faceVertexCounts,
                                    topology.faceVertexIndices, diag, mesh.path());
  }
  return diag.Errors().size() == errorsBefore;
}

// The light-driven poses the renderer adds to the authored diffuse offset at `time`
// (delegate/mesh_prim.cpp, Eq. 4.9), per vertex; zeros when the mesh has none.
std::vector<float> BlendedPoses(const Stage& stage, const std::string& meshPath, double time,
                                size_t vertexCount) {
  Diagnostics quiet;
  SceneDelegate delegate(stage, quiet);
  delegate.SetTime(time);
  std::vector<float> blended;
  const SceneDelegate::OffsetPoses poses = delegate.GetOffsetPoses(meshPath);
  if (!poses.primvarNames.empty())
    if (std::optional<glm::dvec3> light =
            delegate.GetLightDirectionInObjectSpace(poses.lightPath, meshPath)) {
      std::vector<std::vector<float>> offsets;
      for (const std::string& name : poses.primvarNames) {
        std::optional<Primvar> pv = delegate.GetPrimvar(meshPath, name);
        offsets.push_back(pv ? pv->FlattenedFloats() : std::vector<float>());
      }
      blended =
          LightPoseBlend::Blend(LightPoseBlend(poses.lightDirections).Weights(*light), offsets);
    }
  blended.resize(vertexCount, 0.0f);
  return blended;
}

// The brightness term the offsets add to, per vertex, as the shader computes it
// (hds_lighting.glsl): L.N for diffuse, H.N (blinn) or R.V (phong) for specular, Eq. 3.3.
bool BrightnessFor(const Stage& stage, const Prim& mesh, const Stroke& stroke, int index,
                   double time, const OffsetMesh& offsetMesh,
                   const std::optional<StylizedMaterial>& material, std::vector<float>* out,
                   std::string* error) {
  const std::string label = "stroke " + std::to_string(index);
  const Prim* light = stroke.light.empty() ? FirstLight(stage) : stage.GetPrim(stroke.light);
  if (!light || !IsLight(*light)) {
    *error = label + ": no light to paint against" +
             (stroke.light.empty() ? " (the stage has none)"
                                   : ": '" + stroke.light + "' is not a light of the stage");
    return false;
  }
  const glm::dmat4 toObject = glm::inverse(ComputeWorldTransform(mesh, time));
  const LightData lightData = ReadLight(*light, time);
  const std::vector<glm::dvec3>& positions = offsetMesh.Positions();
  std::vector<glm::dvec3> towardLight(positions.size());
  const glm::dvec3 lightVector =
      lightData.type == LightType::Distant
          ? glm::dvec3(toObject * glm::dvec4(-lightData.Direction(), 0.0))
          : glm::dvec3(toObject * glm::dvec4(lightData.Position(), 1.0));
  for (size_t v = 0; v < positions.size(); ++v)
    towardLight[v] = glm::normalize(
        lightData.type == LightType::Distant ? lightVector : lightVector - positions[v]);
  if (stroke.target == OffsetTarget::Diffuse) {
    *out = BrightnessTerm(offsetMesh, towardLight);
    const std::vector<float> poses = BlendedPoses(stage, mesh.path(), time, positions.size());
    for (size_t v = 0; v < out->size(); ++v) (*out)[v] += poses[v];
    return true;
  }
  const Prim* cameraPrim = ViewingCamera(stage, stroke, time);
  if (!cameraPrim) {
    *error = label + ": a specular stroke needs a camera for the view direction";
    return false;
  }
  const CameraData camera = ReadCamera(*cameraPrim, time);
  const glm::dvec3 eye(toObject * camera.worldTransform[3]);
  const glm::dvec3 towardViewer =  // orthographic: the camera's +Z, the same at every point
      glm::normalize(glm::dvec3(toObject * camera.worldTransform[2]));
  const bool phong = material && material->toon.specularModel == SpecularModel::Phong;
  std::vector<glm::dvec3> halfVectors(positions.size());
  out->assign(positions.size(), 0.0f);
  for (size_t v = 0; v < positions.size(); ++v) {
    const glm::dvec3 toEye = eye - positions[v];
    const glm::dvec3 view =
        camera.orthographic || glm::length(toEye) == 0.0 ? towardViewer : glm::normalize(toEye);
    const glm::dvec3& l = towardLight[v];
    const glm::dvec3& n = offsetMesh.Normals()[v];
    if (phong)
      (*out)[v] = float(glm::dot(glm::reflect(-l, n), view));  // R.V
    else
      halfVectors[v] = l + view;  // H, normalized below
  }
  if (!phong) *out = BrightnessTerm(offsetMesh, halfVectors);
  return true;
}

// Layer metadata the stage reads from its root layer only (time range, units, default prim),
// carried over so the output opens as the same stage with the offsets on top.
void CopyStageMetadata(const Layer& input, Layer* output) {
  for (const char* key : {"defaultPrim", "upAxis", "metersPerUnit", "startTimeCode", "endTimeCode",
                          "timeCodesPerSecond", "framesPerSecond"})
    if (auto it = input.metadata.find(key); it != input.metadata.end())
      output->metadata[key] = it->second;
}

}  // namespace

PaintSession::PaintSession(std::shared_ptr<Stage> stage, std::string stagePath)
    : stage_(std::move(stage)), stagePath_(std::move(stagePath)) {}

bool PaintSession::Apply(const Stroke& stroke, PaintReport* report, std::string* error,
                         std::string* warning) {
  const int index = int(state_.strokes.size());
  const std::string label = "stroke " + std::to_string(index);
  const Prim* mesh = stage_->GetPrim(stroke.mesh);
  if (!mesh || !mesh->IsA("Mesh")) {
    *error = label + ": '" + stroke.mesh + "' is " +
             (mesh ? "a " + mesh->typeName() + ", not a Mesh prim" : "not a prim of the stage");
    return false;
  }
  const double time = stroke.frame.value_or(stage_->timeRange().startTimeCode);
  Diagnostics meshDiag;
  OffsetMesh offsetMesh;
  if (!BuildOffsetMesh(*mesh, time, &offsetMesh, meshDiag)) {
    *error = label + ": the topology of '" + stroke.mesh + "' is invalid" +
             (meshDiag.Errors().empty() ? "" : ": " + meshDiag.Errors()[0].message);
    return false;
  }
  const std::optional<StylizedMaterial> material = BoundMaterial(*stage_, *mesh, time);
  std::vector<float> brightness;
  if (!BrightnessFor(*stage_, *mesh, stroke, index, time, offsetMesh, material, &brightness, error))
    return false;

  std::vector<glm::dvec3> centerline = stroke.objectPoints;
  if (stroke.inScreenSpace) {
    centerline.clear();
    if (!PickCenterline(stage_, stroke, index, time, &centerline, error)) return false;
  }
  const auto key = std::make_pair(stroke.mesh, std::string(OffsetPrimvar(stroke.target)));
  Attribute track;
  if (auto it = state_.tracks.find(key); it != state_.tracks.end()) {
    track = it->second;
  } else if (auto base = baseline_.find(key); base != baseline_.end()) {
    track = base->second;
  } else {
    if (!StartTrack(*mesh, stroke.target, offsetMesh.VertexCount(), &track, error)) {
      *error = label + " (" + stroke.mesh + "): " + *error;
      return false;
    }
    baseline_[key] = track;
  }
  if (!stroke.frame && !track.timeSamples.empty() && warning)
    *warning = label + " paints the default value of " + key.second + " on " + stroke.mesh +
               ", which has time samples; the samples win wherever the stage is rendered";
  const std::vector<float> before = CurrentOffsets(track, stroke.frame, offsetMesh.VertexCount());
  BrushSettings settings = SettingsFor(stroke);
  settings.threshold = stroke.threshold.value_or(DefaultThreshold(material, stroke.target));
  std::vector<float> after =
      ApplyBrush(offsetMesh, brightness, before, centerline, settings, report);
  if (!report->ok) {
    *error = label + " (" + stroke.mesh + "): " + report->error;
    return false;
  }
  if (report->verticesInD == 0) {
    *error = label + " (" + stroke.mesh + "): the centerline reaches no vertex of the mesh";
    return false;
  }
  if (stroke.frame)
    track.timeSamples[*stroke.frame] = ToValue(after);
  else
    track.defaultValue = ToValue(after);
  undo_.push_back(state_);
  redo_.clear();
  state_.strokes.push_back(stroke);
  state_.tracks[key] = std::move(track);
  return true;
}

bool PaintSession::Undo() {
  if (undo_.empty()) return false;
  redo_.push_back(std::move(state_));
  state_ = std::move(undo_.back());
  undo_.pop_back();
  return true;
}

bool PaintSession::Redo() {
  if (redo_.empty()) return false;
  undo_.push_back(std::move(state_));
  state_ = std::move(redo_.back());
  redo_.pop_back();
  return true;
}

const Attribute* PaintSession::Offsets(const std::string& mesh, const std::string& primvar) const {
  const auto key = std::make_pair(mesh, primvar);
  if (auto it = state_.tracks.find(key); it != state_.tracks.end()) return &it->second;
  if (auto it = baseline_.find(key); it != baseline_.end()) return &it->second;
  return nullptr;
}

std::vector<std::pair<std::string, std::string>> PaintSession::TouchedPrimvars() const {
  std::vector<std::pair<std::string, std::string>> keys;
  for (const auto& [key, attribute] : baseline_) keys.push_back(key);
  return keys;
}

Layer PaintSession::BuildLayer(const std::string& outPath) const {
  // Sublayers the input (relative to the output's folder) and holds the painted time samples
  // merged over what the stage already had for those primvars (a stronger layer's time
  // samples replace the weaker ones whole, so all are written).
  Layer layer;
  layer.identifier = outPath;
  CopyStageMetadata(stage_->rootLayer(), &layer);
  const fs::path outDir = fs::absolute(outPath).parent_path();
  layer.subLayers = {fs::relative(fs::absolute(stagePath_), outDir).generic_string()};
  layer.subLayerOffsets = {Reference{}};
  for (const auto& [key, track] : state_.tracks) {
    PrimSpec* over = layer.FindOrCreateOver(key.first);
    PropertySpec prop;
    prop.name = key.second;
    prop.typeName = "float[]";
    prop.metadata["interpolation"] = Value::Text("token", "vertex");
    prop.timeSamples = track.timeSamples;
    prop.defaultValue = track.defaultValue;
    over->properties.push_back(std::move(prop));
  }
  return layer;
}

}  // namespace hds
