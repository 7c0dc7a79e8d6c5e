// hdstylized paint: applies lighting-offset brush strokes (chapter 4) to meshes of a stage and
// writes a layer that sublayers the stage and holds the painted offsets as time samples.
// The input is never rewritten; the output is replaced only once every stroke succeeded.
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "delegate/render_delegate.h"
#include "delegate/render_index.h"
#include "delegate/scene_delegate.h"
#include "schemas/light.h"
#include "schemas/material.h"
#include "schemas/mesh.h"
#include "schemas/stage.h"
#include "schemas/usda_writer.h"
#include "schemas/xformable.h"
#include "shading/brushes.h"
#include "shading/offset_mesh.h"
#include "shading/stroke.h"
#include "shading/toon_material.h"
#include "tools/cli_util.h"
#include "tools/commands.h"

namespace hds {

namespace {

const char* kPaintUsage =
    "usage: hdstylized paint STAGE --strokes STROKES.json --out OFFSETS.usda\n"
    "\n"
    "Applies the strokes in order (each from the offsets the previous ones left) and writes\n"
    "OFFSETS.usda: a layer that sublayers STAGE and holds primvars:stylized:diffuseOffset /\n"
    "specularOffset as time samples at the strokes' frames. Strokes pick the light of their\n"
    "\"light\" field (default: the stage's first light) and paint against the threshold of\n"
    "their \"threshold\" field (default: the brightest tone of the mesh's bound ramp).\n";

const char* OffsetPrimvar(OffsetTarget target) {
  return target == OffsetTarget::Diffuse ? "primvars:stylized:diffuseOffset"
                                         : "primvars:stylized:specularOffset";
}

// The offsets a mesh and target carry, frame by frame, as painting proceeds.
struct OffsetTrack {
  std::map<double, std::vector<float>> samples;  // time code -> per-vertex offsets
  std::optional<std::vector<float>> defaultValue;
};

// The offsets at `frame` before this stroke: painted in this run, else authored on the stage.
std::vector<float> CurrentOffsets(const Prim& mesh, OffsetTarget target,
                                  const std::optional<double>& frame, const OffsetTrack& track,
                                  size_t vertexCount) {
  std::vector<float> o;
  if (frame && track.samples.count(*frame)) o = track.samples.at(*frame);
  else if (!frame && track.defaultValue) o = *track.defaultValue;
  else if (const Attribute* a = mesh.GetAttribute(OffsetPrimvar(target)); a && !a->isFallback)
    o = a->Get(frame.value_or(0.0)).AsFloatArray();
  o.resize(vertexCount, 0.0f);
  return o;
}

const Prim* FirstLight(const Stage& stage) {
  for (const Prim* p : stage.Traverse())
    if (IsLight(*p)) return p;
  return nullptr;
}

// Default threshold: the lower threshold of the brightest tone of the bound ramp.
double DefaultThreshold(const Stage& stage, const Prim& mesh, OffsetTarget target, double time) {
  Diagnostics quiet;
  const std::string bound = ComputeBoundMaterial(stage, mesh, &quiet);
  if (bound.empty()) return 0.0;
  std::optional<MaterialNetwork> net = ReadMaterial(stage, bound, time, quiet);
  if (!net) return 0.0;
  StylizedMaterial m = ReadStylizedMaterial(*net, quiet);
  const RampData& ramp = target == OffsetTarget::Diffuse ? m.toon.diffuseRamp : m.toon.specularRamp;
  return ramp.positions.size() >= 2 ? ramp.positions.back() : 0.0;
}

// Screen-space centerline points picked onto `meshPath` through the renderer's id and position
// AOVs, returned in the mesh's object space. False (with the pixel named) when one misses.
bool PickCenterline(const Stage& stage, const Stroke& stroke, int index, double time,
                    std::vector<glm::dvec3>* out, std::string* error) {
  static std::unique_ptr<RenderDelegate> renderDelegate;
  if (!renderDelegate && !(renderDelegate = RenderDelegate::Create(error))) return false;
  Diagnostics diag;
  SceneDelegate sceneDelegate(stage, diag);
  RenderIndex renderIndex(sceneDelegate);
  renderIndex.Populate();
  FrameStats stats;
  renderIndex.SetTime(time);
  renderIndex.Sync(-1, stats);
  RenderRequest request;
  request.resolution = glm::ivec2(stroke.screen.width, stroke.screen.height);
  request.cameraPath = stroke.screen.camera;
  request.wantId = request.wantPosition = true;
  RenderResult result;
  if (!renderDelegate->Render(renderIndex, sceneDelegate, request, stats, &result, diag)) {
    *error = "stroke " + std::to_string(index) + ": picking render failed" +
             (diag.Errors().empty() ? "" : ": " + diag.Errors()[0].message);
    return false;
  }
  const Prim* mesh = stage.GetPrim(stroke.mesh);
  const glm::dmat4 toObject = glm::inverse(ComputeWorldTransform(*mesh, time));
  for (const glm::dvec2& p : stroke.screen.points) {
    const int x = int(p.x), y = int(p.y);
    const bool inside = x >= 0 && y >= 0 && x < result.width && y < result.height;
    const size_t pixel = inside ? size_t(y) * result.width + x : 0;
    const int id = inside ? int(result.id[pixel] + 0.5f) : 0;
    if (!inside || id < 1 || id > int(result.primPaths.size()) ||
        result.primPaths[id - 1] != stroke.mesh) {
      *error = "stroke " + std::to_string(index) + ": centerline pixel (" + std::to_string(x) +
               ", " + std::to_string(y) + ") of camera " + stroke.screen.camera +
               " misses mesh " + stroke.mesh;
      return false;
    }
    const glm::dvec3 world(result.position[3 * pixel], result.position[3 * pixel + 1],
                           result.position[3 * pixel + 2]);
    out->push_back(glm::dvec3(toObject * glm::dvec4(world, 1.0)));
  }
  return true;
}

void PrintReport(int index, const Stroke& s, const PaintReport& r) {
  static const char* kBrush[] = {"boundary", "intensity", "smooth"};
  std::printf(
      "stroke %d (%s @%s, %s %s %s): C %d, D %d vertices, %d changed; constraints %d (+%d), "
      "solve %.2f ms, evaluate %.2f ms, condition %.3g, stabilization %s, wrong side %d\n",
      index, s.mesh.c_str(), s.frame ? std::to_string(*s.frame).c_str() : "default",
      kBrush[int(s.brush)], s.mode == PaintMode::Light ? "light" : "dark",
      s.target == OffsetTarget::Diffuse ? "diffuse" : "specular", r.verticesInC, r.verticesInD,
      r.changedVertices, r.constraints, r.vertexConstraints, r.solveMs, r.evaluateMs,
      r.conditionEstimate, r.stabilization.c_str(), r.wrongSideVertices);
}

}  // namespace

int RunPaint(int argc, char** argv) {
  std::string stagePath, strokesPath, outPath;
  ArgReader args(argc, argv, "paint");
  while (args.Next()) {
    const std::string& a = args.flag();
    bool ok = true;
    if (a == "--strokes") ok = args.Value(&strokesPath);
    else if (a == "--out" || a == "-o") ok = args.Value(&outPath);
    else if (a == "-h" || a == "--help") { std::fputs(kPaintUsage, stdout); return 0; }
    else if (!a.empty() && a[0] == '-') ok = args.Fail("unknown option '" + a + "'");
    else if (stagePath.empty()) stagePath = a;
    else ok = args.Fail("unexpected argument '" + a + "'");
    if (!ok) { std::fputs(kPaintUsage, stderr); return 2; }
  }
  if (stagePath.empty() || strokesPath.empty() || outPath.empty()) {
    std::fputs(kPaintUsage, stderr);
    return 2;
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::equivalent(stagePath, outPath, ec))
    return ReportError("paint", "--out names the input stage '" + stagePath +
                                    "'; the input is never rewritten");

  Diagnostics diag;
  std::unique_ptr<Stage> stage = Stage::Open(stagePath, diag);
  std::vector<Stroke> strokes = ReadStrokeFile(strokesPath, diag);
  PrintDiagnostics(diag);
  if (!stage || diag.HasErrors()) return 1;

  std::map<std::pair<std::string, int>, OffsetTrack> tracks;  // (mesh, target) -> offsets
  for (size_t i = 0; i < strokes.size(); ++i) {
    const Stroke& stroke = strokes[i];
    const std::string label = "stroke " + std::to_string(i);
    const Prim* mesh = stage->GetPrim(stroke.mesh);
    if (!mesh || !mesh->IsA("Mesh"))
      return ReportError("paint", label + ": '" + stroke.mesh + "' is not a Mesh prim of the stage");
    const double time = stroke.frame.value_or(stage->timeRange().startTimeCode);
    MeshTopology topology;
    if (!ReadMeshTopology(*mesh, time, &topology, diag)) {
      PrintDiagnostics(diag);
      return 1;
    }
    std::vector<glm::dvec3> points;
    for (const glm::vec3& p : ReadPoints(*mesh, time)) points.emplace_back(p);
    Diagnostics meshDiag;
    const OffsetMesh offsetMesh = OffsetMesh::FromPolygons(
        points, {}, topology.faceVertexCounts, topology.faceVertexIndices, meshDiag, stroke.mesh);

    // The light the stroke paints against, in the mesh's object space.
    const Prim* light = stroke.light.empty() ? FirstLight(*stage) : stage->GetPrim(stroke.light);
    if (!light || !IsLight(*light))
      return ReportError("paint", label + ": no light to paint against" +
                                      (stroke.light.empty() ? " (the stage has none)" : ": '" + stroke.light + "' is not a light"));
    const glm::dmat4 toObject = glm::inverse(ComputeWorldTransform(*mesh, time));
    const LightData lightData = ReadLight(*light, time);
    const glm::dvec3 towardLight =
        lightData.type == LightType::Distant
            ? glm::dvec3(toObject * glm::dvec4(-lightData.Direction(), 0.0))
            : glm::dvec3(toObject * glm::dvec4(lightData.Position(), 1.0));
    std::vector<float> brightness;
    if (lightData.type == LightType::Distant) {
      brightness = stroke.target == OffsetTarget::Diffuse ? DiffuseTerm(offsetMesh, towardLight)
                                                          : SpecularTerm(offsetMesh, towardLight,
                                                                         glm::dvec3(toObject[3]));
    } else {
      std::vector<glm::dvec3> directions;
      for (const glm::dvec3& p : offsetMesh.Positions()) directions.push_back(towardLight - p);
      brightness = BrightnessTerm(offsetMesh, directions);
    }

    std::vector<glm::dvec3> centerline = stroke.objectPoints;
    if (stroke.inScreenSpace) {
      std::string error;
      centerline.clear();
      if (!PickCenterline(*stage, stroke, int(i), time, &centerline, &error))
        return ReportError("paint", error);
    }
    OffsetTrack& track = tracks[{stroke.mesh, int(stroke.target)}];
    const std::vector<float> before =
        CurrentOffsets(*mesh, stroke.target, stroke.frame, track, offsetMesh.VertexCount());
    BrushSettings settings = SettingsFor(stroke);
    settings.threshold = stroke.threshold.value_or(DefaultThreshold(*stage, *mesh, stroke.target, time));
    PaintReport report;
    std::vector<float> after = ApplyBrush(offsetMesh, brightness, before, centerline, settings, &report);
    if (!report.ok) return ReportError("paint", label + " (" + stroke.mesh + "): " + report.error);
    PrintReport(int(i), stroke, report);
    if (stroke.frame) track.samples[*stroke.frame] = std::move(after);
    else track.defaultValue = std::move(after);
  }

  // The output layer: sublayers the input (relative to the output's folder) and holds the
  // painted time samples merged over what the stage already had for those primvars.
  Layer layer;
  layer.identifier = outPath;
  const fs::path outDir = fs::absolute(outPath).parent_path();
  layer.subLayers = {fs::relative(fs::absolute(stagePath), outDir).generic_string()};
  layer.subLayerOffsets = {Reference{}};
  for (const auto& [key, track] : tracks) {
    const Prim* mesh = stage->GetPrim(key.first);
    const char* name = OffsetPrimvar(OffsetTarget(key.second));
    PrimSpec* over = layer.FindOrCreateOver(key.first);
    PropertySpec prop;
    prop.name = name;
    prop.typeName = "float[]";
    prop.metadata["interpolation"] = Value::Text("token", "vertex");
    if (const Attribute* existing = mesh->GetAttribute(name); existing && !existing->isFallback) {
      prop.timeSamples = existing->timeSamples;
      if (existing->defaultValue) prop.defaultValue = existing->defaultValue;
    }
    auto toValue = [](const std::vector<float>& v) {
      return Value::Numbers("float", std::vector<double>(v.begin(), v.end()), true);
    };
    for (const auto& [time, offsets] : track.samples) prop.timeSamples[time] = toValue(offsets);
    if (track.defaultValue) prop.defaultValue = toValue(*track.defaultValue);
    over->properties.push_back(std::move(prop));
  }
  if (!WriteUsdaFile(layer, outPath, diag)) {
    PrintDiagnostics(diag);
    return 1;
  }
  std::printf("wrote %s (%zu strokes)\n", outPath.c_str(), strokes.size());
  return 0;
}

}  // namespace hds
