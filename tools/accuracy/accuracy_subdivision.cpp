// Knob 1, subdivision: uniform levels and patch/limit evaluation (RefinerInput::
// limitTessellation) as points of one sweep: how far the drawn surface is from the OpenSubdiv
// limit surface, how far its silhouette and its terminator are from a finer render's, and
// what each setting costs per frame and in memory.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "delegate/mesh_refiner.h"
#include "tools/accuracy/accuracy_metrics.h"
#include "tools/accuracy/accuracy_report.h"

namespace hds {
namespace {

std::vector<uint8_t> Coverage(const RenderResult& r) {
  std::vector<uint8_t> mask(r.depth.size());
  for (size_t i = 0; i < r.depth.size(); ++i) mask[i] = r.depth[i] > 0.0f;
  return mask;
}

// Lit where the shading normal faces the light (N.L >= 0), per covered pixel.
std::vector<uint8_t> LitMask(const RenderResult& r, const glm::vec3& towardLight) {
  std::vector<uint8_t> lit(r.depth.size(), 0);
  for (size_t i = 0; i < r.depth.size(); ++i)
    lit[i] = r.depth[i] > 0.0f &&
             glm::dot(glm::vec3(r.normal[3 * i], r.normal[3 * i + 1], r.normal[3 * i + 2]),
                      towardLight) >= 0.0f;
  return lit;
}

// A distant light at right angles to the mean visible normal (about the view direction), so
// the terminator crosses the middle of what the camera sees.
glm::vec3 SideLight(const RenderResult& r) {
  glm::vec3 mean(0.0f);
  for (size_t i = 0; i < r.depth.size(); ++i)
    if (r.depth[i] > 0.0f)
      mean += glm::vec3(r.normal[3 * i], r.normal[3 * i + 1], r.normal[3 * i + 2]);
  if (glm::length(mean) < 1e-6f) mean = glm::vec3(0, 0, 1);
  glm::vec3 side = glm::cross(glm::normalize(mean), glm::vec3(0, 1, 0));
  if (glm::length(side) < 1e-3f) side = glm::cross(glm::normalize(mean), glm::vec3(1, 0, 0));
  return glm::normalize(side);
}

std::vector<float> Flatten(const std::vector<glm::vec3>& points) {
  std::vector<float> flat;
  for (const glm::vec3& p : points) flat.insert(flat.end(), {p.x, p.y, p.z});
  return flat;
}

size_t DrawDataBytes(const RenderIndex& index) {
  size_t bytes = 0;
  for (const auto& [path, mesh] : index.meshes()) {
    const MeshDrawData& d = mesh->drawData();
    for (const auto& a : d.attributes) bytes += a.size() * sizeof(float);
    bytes += d.indices.size() * sizeof(uint32_t);
  }
  return bytes;
}

}  // namespace

bool SweepSubdivision(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                      std::string* error) {
  auto scene = AccuracyScene::Open(options.stage, delegate, error);
  if (!scene) return false;
  // Uniform levels, then limit evaluation at N samples per face side (N = 2^k: the samples
  // sit at the parameters of uniform level k's vertices).
  struct Setting {
    int level, rate;
  };
  std::vector<Setting> settings;
  for (int level : options.quick ? std::vector<int>{0, 1} : std::vector<int>{0, 1, 2, 3, 4, 5})
    settings.push_back({level, 0});
  for (int rate : options.quick ? std::vector<int>{2} : std::vector<int>{2, 4, 8})
    settings.push_back({0, rate});
  const int referenceLevel = options.quick ? 3 : 6;

  RenderRequest request;
  request.resolution = options.resolution;
  request.supersample = 1;  // coverage per pixel center: the silhouette itself
  request.SetAov("depth");
  request.SetAov("normal");  // the shading normal: where the terminator falls
  RenderResult result;
  double ms = 0;
  if (!scene->Measure(request, referenceLevel, 0, &result, &ms, error)) return false;
  const std::vector<uint8_t> reference = Coverage(result);
  const glm::vec3 towardLight = SideLight(result);
  const std::vector<uint8_t> referenceLit = LitMask(result, towardLight);

  table->id = "subdivision";
  table->title = "Subdivision level";
  table->stage = options.stage;
  table->reference =
      "limit surface (OpenSubdiv LimitPositions); silhouette and terminator of "
      "a level " +
      std::to_string(referenceLevel) + " render";
  table->columns = {
      "level",         "limit_rate",        "limit_mean",    "limit_max",         "limit_max_pct",
      "silhouette_px", "silhouette_pixels", "terminator_px", "terminator_pixels", "ms_frame",
      "eval_ms",       "draw_mb",           "triangles"};
  table->timeColumn = "ms_frame";
  table->errorColumn = "silhouette_px";
  table->notes = {
      "limit_mean / limit_max: distance (object units) of every refined vertex to the limit "
      "point it converges to (MeshRefiner::RefineVertex vs LimitPositions), over all meshes; "
      "limit_max_pct: the largest per-mesh max as % of that mesh's bounds diagonal",
      "limit N rows (limit_rate N): patch/limit evaluation, feature-adaptive refinement + "
      "Far::PatchTable (Gregory end caps, isolation level 6), an N×N grid of limit samples per "
      "face; limit_mean / limit_max there: distance of every sample to the nearest exact limit "
      "point (LimitPositions) of uniform level max(log2 N + 1, the sharpest semi-sharp "
      "crease), whose vertices include the samples' parameters; level rows compare with "
      "LimitPositions at their own level, exact only once no semi-sharp crease is left",
      "silhouette_px: pixels whose coverage differs from the reference render / mean "
      "perimeter of the two coverage masks (mean outline displacement in pixels); "
      "silhouette_pixels: the differing pixel count",
      "terminator_px: under a distant light at right angles to the mean visible normal, the "
      "pixels (covered in both renders) lit (shading normal . L >= 0) in one render and not in "
      "the reference / the mean terminator length in pixels (mean terminator displacement); "
      "terminator_pixels: the differing pixel count",
      "eval_ms: re-evaluating every mesh's points and normals from the cage (CPU, what a "
      "deforming mesh pays per frame; ms_frame excludes it), median",
      "draw_mb: CPU-side draw data (attributes + indices) of all meshes"};
  const int defaultLevel =
      scene->index().settings() ? scene->index().settings()->subdivisionLevel : 2;

  for (const Setting& setting : settings) {
    const int level = setting.level;
    scene->index().SetLimitTessellation(setting.rate);
    const bool measured = scene->Measure(request, level, options.repeats, &result, &ms, error);
    scene->index().SetLimitTessellation(0);
    if (!measured) return false;
    double sum = 0, maxD = 0, maxPct = 0;
    size_t vertices = 0, triangles = 0;
    std::vector<double> evalMs;
    for (int repeat = 0; repeat < std::max(1, options.repeats); ++repeat) {
      double total = 0;
      for (const auto& [path, mesh] : scene->index().meshes()) {
        if (!mesh->IsValid() || !mesh->refiner().IsBuilt()) continue;
        const std::vector<float> coarse = Flatten(scene->sceneDelegate().GetPoints(path));
        if (int(coarse.size() / 3) < mesh->refiner().CoarseVertexCount()) continue;
        const auto start = std::chrono::steady_clock::now();
        std::vector<float> refined, normals;
        mesh->refiner().RefineVertex(coarse.data(), 3, &refined);
        if (mesh->refiner().LimitTessellation() > 0)
          mesh->refiner().LimitNormals(coarse.data(), &normals);
        else
          mesh->refiner().ComputeNormals(refined, &normals);
        total += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                     .count();
      }
      evalMs.push_back(total);
    }
    for (const auto& [path, mesh] : scene->index().meshes()) {
      if (!mesh->IsValid() || !mesh->refiner().IsBuilt()) continue;
      const std::vector<float> coarse = Flatten(scene->sceneDelegate().GetPoints(path));
      if (int(coarse.size() / 3) < mesh->refiner().CoarseVertexCount()) continue;
      LimitDistance d;
      if (mesh->refiner().LimitTessellation() > 0) {
        // Against an independent evaluation: the limit masks of uniform refinement at level
        // log2 N + 1 (a Catmull-Clark n-gon's ptex quads start one level down; the levels
        // nest, so quads' samples meet level log2 N's points there too), and at least as deep
        // as the semi-sharp creases reach: Far's limit masks are exact only once no semi-sharp
        // sharpness is left (10 = infinitely sharp, exact at any level).
        int k = 1;
        while ((1 << (k - 1)) < setting.rate) ++k;
        RefinerInput uniform;
        if (!scene->sceneDelegate().GetMeshTopology(path, &uniform.topology)) continue;
        float sharpest = 0;
        for (const std::vector<float>* v :
             {&uniform.topology.creaseSharpnesses, &uniform.topology.cornerSharpnesses})
          for (float sharpness : *v)
            if (sharpness < 10.0f) sharpest = std::max(sharpest, sharpness);
        uniform.level = std::max(k, std::min(6, int(std::ceil(sharpest))));
        uniform.coarseVertexCount = int(coarse.size() / 3);
        MeshRefiner exact;
        std::string buildError;
        if (!exact.Build(uniform, &buildError)) continue;
        std::vector<float> samples, limit;
        mesh->refiner().RefineVertex(coarse.data(), 3, &samples);
        exact.LimitPositions(coarse.data(), &limit);
        d = NearestPointDistance(samples, limit);
      } else {
        d = LimitSurfaceDistance(mesh->refiner(), coarse);
      }
      sum += d.mean * double(d.vertices);
      vertices += d.vertices;
      maxD = std::max(maxD, d.max);
      const double diagonal = glm::length(mesh->boundsMax() - mesh->boundsMin());
      if (diagonal > 0) maxPct = std::max(maxPct, 100.0 * d.max / diagonal);
      triangles += mesh->drawData().indices.size() / 3;
    }
    size_t differing = 0, terminatorDiffering = 0;
    const std::vector<uint8_t> coverage = Coverage(result);
    const double silhouette =
        SilhouetteErrorPixels(coverage, reference, result.width, result.height, &differing);
    const double terminator =
        TerminatorErrorPixels(LitMask(result, towardLight), referenceLit, coverage, reference,
                              result.width, result.height, &terminatorDiffering);
    if (setting.rate == 0 && level == defaultLevel) table->defaultRow = int(table->settings.size());
    table->settings.push_back(setting.rate ? "limit " + std::to_string(setting.rate)
                                           : "level " + std::to_string(level));
    table->values.push_back(
        {double(level), double(setting.rate), vertices ? sum / double(vertices) : 0.0, maxD, maxPct,
         silhouette, double(differing), terminator, double(terminatorDiffering), ms, Median(evalMs),
         double(DrawDataBytes(scene->index())) / (1024.0 * 1024.0), double(triangles)});
  }
  return true;
}

}  // namespace hds
