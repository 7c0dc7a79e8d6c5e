// Knob 1, uniform subdivision level: how far the drawn surface is from the OpenSubdiv limit
// surface, how far its silhouette is from a finer render's, and what each level costs.
#include <algorithm>
#include <cmath>

#include "tools/accuracy/accuracy_metrics.h"
#include "tools/accuracy/accuracy_report.h"

namespace hds {
namespace {

std::vector<uint8_t> Coverage(const RenderResult& r) {
  std::vector<uint8_t> mask(r.depth.size());
  for (size_t i = 0; i < r.depth.size(); ++i) mask[i] = r.depth[i] > 0.0f;
  return mask;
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
  auto scene = AccuracyScene::Open(options.stage, error);
  if (!scene) return false;
  const std::vector<int> levels =
      options.quick ? std::vector<int>{0, 1} : std::vector<int>{0, 1, 2, 3, 4, 5};
  const int referenceLevel = levels.back() + (options.quick ? 2 : 1);

  RenderRequest request;
  request.resolution = options.resolution;
  request.supersample = 1;  // coverage per pixel center: the silhouette itself
  request.wantDepth = true;
  RenderResult result;
  double ms = 0;
  if (!scene->Measure(delegate, request, referenceLevel, 0, &result, &ms, error)) return false;
  const std::vector<uint8_t> reference = Coverage(result);

  table->id = "subdivision";
  table->title = "Subdivision level";
  table->stage = options.stage;
  table->reference = "limit surface (OpenSubdiv LimitPositions); silhouette of a level " +
                     std::to_string(referenceLevel) + " render";
  table->columns = {"level",         "limit_mean",    "limit_max",
                    "limit_max_pct", "silhouette_px", "silhouette_pixels",
                    "ms_frame",      "draw_mb",       "triangles"};
  table->timeColumn = "ms_frame";
  table->errorColumn = "silhouette_px";
  table->notes = {
      "limit_mean / limit_max: distance (object units) of every refined vertex to the limit "
      "point it converges to (MeshRefiner::RefineVertex vs LimitPositions), over all meshes; "
      "limit_max_pct: the largest per-mesh max as % of that mesh's bounds diagonal",
      "silhouette_px: pixels whose coverage differs from the reference render / mean "
      "perimeter of the two coverage masks (mean outline displacement in pixels); "
      "silhouette_pixels: the differing pixel count",
      "draw_mb: CPU-side draw data (attributes + indices) of all meshes"};
  const int defaultLevel =
      scene->index().settings() ? scene->index().settings()->subdivisionLevel : 2;

  for (int level : levels) {
    if (!scene->Measure(delegate, request, level, options.repeats, &result, &ms, error))
      return false;
    double sum = 0, maxD = 0, maxPct = 0;
    size_t vertices = 0, triangles = 0;
    for (const auto& [path, mesh] : scene->index().meshes()) {
      if (!mesh->IsValid() || !mesh->refiner().IsBuilt()) continue;
      const std::vector<glm::vec3> points = scene->sceneDelegate().GetPoints(path);
      std::vector<float> coarse;
      for (const glm::vec3& p : points) coarse.insert(coarse.end(), {p.x, p.y, p.z});
      if (int(points.size()) < mesh->refiner().CoarseVertexCount()) continue;
      const LimitDistance d = LimitSurfaceDistance(mesh->refiner(), coarse);
      sum += d.mean * double(d.vertices);
      vertices += d.vertices;
      maxD = std::max(maxD, d.max);
      const double diagonal = glm::length(mesh->boundsMax() - mesh->boundsMin());
      if (diagonal > 0) maxPct = std::max(maxPct, 100.0 * d.max / diagonal);
      triangles += mesh->drawData().indices.size() / 3;
    }
    size_t differing = 0;
    const double silhouette =
        SilhouetteErrorPixels(Coverage(result), reference, result.width, result.height, &differing);
    if (level == defaultLevel) table->defaultRow = int(table->settings.size());
    table->settings.push_back("level " + std::to_string(level));
    table->values.push_back({double(level), vertices ? sum / double(vertices) : 0.0, maxD, maxPct,
                             silhouette, double(differing), ms,
                             double(DrawDataBytes(scene->index())) / (1024.0 * 1024.0),
                             double(triangles)});
  }
  return true;
}

}  // namespace hds
