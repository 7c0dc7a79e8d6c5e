// hdstylized paint: applies lighting-offset brush strokes (chapter 4) to meshes of a stage and
// writes a layer that sublayers the stage and holds the painted offsets as time samples.
// The input is never rewritten; the output is replaced only once every stroke succeeded.
#include <cstdio>
#include <filesystem>
#include <glm/geometric.hpp>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "base/interrupt.h"
#include "delegate/scene_delegate.h"
#include "schemas/camera.h"
#include "schemas/layer_file.h"
#include "schemas/light.h"
#include "schemas/material.h"
#include "schemas/mesh.h"
#include "schemas/render_settings.h"
#include "schemas/stage.h"
#include "schemas/stage_open.h"
#include "schemas/usda_writer.h"
#include "schemas/xformable.h"
#include "shading/brushes.h"
#include "shading/light_poses.h"
#include "shading/offset_mesh.h"
#include "shading/stroke.h"
#include "shading/toon_material.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/paint_picking.h"

namespace hds {

namespace {

const char* kPaintUsage =
    "usage: hdstylized paint STAGE --strokes STROKES.json --out OFFSETS.usda|.usdc\n"
    "                        [--allow-asset-path DIR] [--memory-limit SIZE]\n"
    "\n"
    "Applies the strokes in order (each from the offsets the previous ones left) and writes\n"
    "OFFSETS.usda: a layer that sublayers STAGE and holds primvars:stylized:diffuseOffset /\n"
    "specularOffset as time samples at the strokes' frames. Strokes pick the light of their\n"
    "\"light\" field (default: the stage's first light) and paint against the threshold of\n"
    "their \"threshold\" field (default: the brightest tone of the mesh's bound ramp).\n"
    "OFFSETS.usdc and .usd are written as crate (binary USD, as OpenUSD writes .usd), .usda\n"
    "as text.\n"
    "--allow-asset-path DIR names a folder glTF buffers and images may also be read from\n"
    "(default: only the glTF file's own folder; repeatable).\n"
    "--memory-limit SIZE bounds what layers, textures and refined meshes may take (2G, 512M;\n"
    "default: half the memory available at start).\n"
    "See docs/paint.md for the stroke file format.\n";

namespace fs = std::filesystem;

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

const char* OffsetPrimvar(OffsetTarget target) {
  return target == OffsetTarget::Diffuse ? "primvars:stylized:diffuseOffset"
                                         : "primvars:stylized:specularOffset";
}

Value ToValue(const std::vector<float>& v) {
  return Value::Numbers("float", std::vector<double>(v.begin(), v.end()), true);
}

// The offsets of one mesh and target as painting proceeds: the stage's composed opinion
// (default and time samples) with the painted values written over it. Resolved like the
// renderer resolves it (samples win over the default, linear between them), so a stroke at
// a frame between two keys starts from what the render shows there.
struct OffsetTrack {
  Attribute attribute;
};

// The track of `mesh`'s offsets as the stage has them. False with `error` when they are not
// one value per vertex (the brushes paint per-vertex offsets).
bool StartTrack(const Prim& mesh, OffsetTarget target, size_t vertexCount, OffsetTrack* track,
                std::string* error) {
  track->attribute = Attribute{};
  track->attribute.name = OffsetPrimvar(target);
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
    if (!check(value, " at time " + Number(time))) return false;
  track->attribute = *a;
  return true;
}

// The offsets at `frame` (nullopt: the default value) before the next stroke.
std::vector<float> CurrentOffsets(const OffsetTrack& track, const std::optional<double>& frame,
                                  size_t vertexCount) {
  const Attribute& a = track.attribute;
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

void PrintReport(int index, const Stroke& s, const PaintReport& r) {
  static const char* kBrush[] = {"boundary", "intensity", "smooth"};
  std::printf(
      "stroke %d (%s @%s, %s%s %s): C %d, D %d vertices, %d changed; constraints %d (+%d), "
      "solve %.2f ms, evaluate %.2f ms, condition %.3g, stabilization %s, wrong side %d\n",
      index, s.mesh.c_str(), s.frame ? Number(*s.frame).c_str() : "default", kBrush[int(s.brush)],
      s.brush == BrushKind::Smooth ? ""
      : s.mode == PaintMode::Light ? " light"
                                   : " dark",
      s.target == OffsetTarget::Diffuse ? "diffuse" : "specular", r.verticesInC, r.verticesInD,
      r.changedVertices, r.constraints, r.vertexConstraints, r.solveMs, r.evaluateMs,
      r.conditionEstimate, r.stabilization.c_str(), r.wrongSideVertices);
}

// Layer metadata the stage reads from its root layer only (time range, units, default prim),
// carried over so the output opens as the same stage with the offsets on top.
void CopyStageMetadata(const Layer& input, Layer* output) {
  for (const char* key : {"defaultPrim", "upAxis", "metersPerUnit", "startTimeCode", "endTimeCode",
                          "timeCodesPerSecond", "framesPerSecond"})
    if (auto it = input.metadata.find(key); it != input.metadata.end())
      output->metadata[key] = it->second;
}

bool SameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

}  // namespace

int RunPaint(int argc, char** argv) {
  std::string stagePath, strokesPath, outPath;
  StageOpenOptions open;
  ArgReader args(argc, argv, "paint");
  while (args.Next()) {
    const std::string& a = args.flag();
    bool ok = true;
    if (a == "--strokes")
      ok = args.Value(&strokesPath);
    else if (a == "--out" || a == "-o")
      ok = args.Value(&outPath);
    else if (a == "--allow-asset-path")
      ok = args.DirectoryValue(&open.allowedAssetPaths);
    else if (a == "--memory-limit")
      ok = args.MemoryLimitValue();
    else if (a == "-h" || a == "--help") {
      std::fputs(kPaintUsage, stdout);
      return 0;
    } else if (!a.empty() && a[0] == '-')
      ok = args.Fail("unknown option '" + a + "'");
    else if (stagePath.empty())
      stagePath = a;
    else
      ok = args.Fail("unexpected argument '" + a + "'");
    if (!ok) {
      std::fputs(kPaintUsage, stderr);
      return 2;
    }
  }
  if (stagePath.empty() || strokesPath.empty() || outPath.empty()) {
    std::fputs(kPaintUsage, stderr);
    return 2;
  }
  if (!IsWritableLayerPath(outPath)) {
    std::fprintf(stderr,
                 "hdstylized paint: --out '%s' must end in .usda, .usd (text) or .usdc (crate)\n",
                 outPath.c_str());
    return 2;
  }
  if (SameFile(stagePath, outPath))
    return ReportError(
        "paint", "--out names the input stage '" + stagePath + "'; the input is never rewritten");

  Diagnostics diag;
  std::shared_ptr<Stage> stage = OpenStage(stagePath, diag, open);
  std::vector<Stroke> strokes = ReadStrokeFile(strokesPath, diag);
  PrintDiagnostics(diag);
  if (!stage || diag.HasErrors()) return 1;
  // Nor any layer the stage is composed from (a sublayer or reference of it).
  for (const std::shared_ptr<const Layer>& layer : stage->usedLayers())
    if (SameFile(layer->identifier, outPath))
      return ReportError("paint", "--out names '" + layer->identifier +
                                      "', a layer of the input stage; inputs are never rewritten");
  if (SameFile(strokesPath, outPath))
    return ReportError("paint", "--out names the stroke file '" + strokesPath + "'");

  std::map<std::pair<std::string, int>, OffsetTrack> tracks;  // (mesh, target) -> offsets
  for (size_t i = 0; i < strokes.size(); ++i) {
    ThrowIfInterrupted();  // a signal between strokes ends the run before anything is written
    const Stroke& stroke = strokes[i];
    const std::string label = "stroke " + std::to_string(i);
    const Prim* mesh = stage->GetPrim(stroke.mesh);
    if (!mesh || !mesh->IsA("Mesh"))
      return ReportError("paint", label + ": '" + stroke.mesh + "' is " +
                                      (mesh ? "a " + mesh->typeName() + ", not a Mesh prim"
                                            : "not a prim of the stage"));
    const double time = stroke.frame.value_or(stage->timeRange().startTimeCode);
    Diagnostics meshDiag;
    OffsetMesh offsetMesh;
    if (!BuildOffsetMesh(*mesh, time, &offsetMesh, meshDiag)) {
      PrintDiagnostics(meshDiag);
      return ReportError("paint", label + ": the topology of '" + stroke.mesh + "' is invalid");
    }
    const std::optional<StylizedMaterial> material = BoundMaterial(*stage, *mesh, time);
    std::string error;
    std::vector<float> brightness;
    if (!BrightnessFor(*stage, *mesh, stroke, int(i), time, offsetMesh, material, &brightness,
                       &error))
      return ReportError("paint", error);

    std::vector<glm::dvec3> centerline = stroke.objectPoints;
    if (stroke.inScreenSpace) {
      centerline.clear();
      if (!PickCenterline(stage, stroke, int(i), time, &centerline, &error))
        return ReportError("paint", error);
    }
    const auto key = std::make_pair(stroke.mesh, int(stroke.target));
    if (!tracks.count(key) &&
        !StartTrack(*mesh, stroke.target, offsetMesh.VertexCount(), &tracks[key], &error))
      return ReportError("paint", label + " (" + stroke.mesh + "): " + error);
    OffsetTrack& track = tracks[key];
    if (!stroke.frame && !track.attribute.timeSamples.empty())
      std::fprintf(stderr,
                   "hdstylized paint: warning: %s paints the default value of %s on %s, "
                   "which has time samples; the samples win wherever the stage is rendered\n",
                   label.c_str(), OffsetPrimvar(stroke.target), stroke.mesh.c_str());
    const std::vector<float> before = CurrentOffsets(track, stroke.frame, offsetMesh.VertexCount());
    BrushSettings settings = SettingsFor(stroke);
    settings.threshold = stroke.threshold.value_or(DefaultThreshold(material, stroke.target));
    PaintReport report;
    std::vector<float> after =
        ApplyBrush(offsetMesh, brightness, before, centerline, settings, &report);
    if (!report.ok) return ReportError("paint", label + " (" + stroke.mesh + "): " + report.error);
    if (report.verticesInD == 0)
      return ReportError(
          "paint", label + " (" + stroke.mesh + "): the centerline reaches no vertex of the mesh");
    PrintReport(int(i), stroke, report);
    if (stroke.frame)
      track.attribute.timeSamples[*stroke.frame] = ToValue(after);
    else
      track.attribute.defaultValue = ToValue(after);
  }

  // The output layer: sublayers the input (relative to the output's folder) and holds the
  // painted time samples merged over what the stage already had for those primvars (a
  // stronger layer's time samples replace the weaker ones whole, so all are written).
  Layer layer;
  layer.identifier = outPath;
  CopyStageMetadata(stage->rootLayer(), &layer);
  const fs::path outDir = fs::absolute(outPath).parent_path();
  layer.subLayers = {fs::relative(fs::absolute(stagePath), outDir).generic_string()};
  layer.subLayerOffsets = {Reference{}};
  for (const auto& [key, track] : tracks) {
    PrimSpec* over = layer.FindOrCreateOver(key.first);
    PropertySpec prop;
    prop.name = OffsetPrimvar(OffsetTarget(key.second));
    prop.typeName = "float[]";
    prop.metadata["interpolation"] = Value::Text("token", "vertex");
    prop.timeSamples = track.attribute.timeSamples;
    prop.defaultValue = track.attribute.defaultValue;
    over->properties.push_back(std::move(prop));
  }
  ThrowIfInterrupted();
  if (!WriteLayerFile(layer, outPath, diag)) {  // .usdc: crate; .usda/.usd: text
    PrintDiagnostics(diag);
    return 1;
  }
  std::printf("wrote %s (%zu strokes)\n", outPath.c_str(), strokes.size());
  return 0;
}

}  // namespace hds
