// Knob 3, the edge field (thesis 5.6.1): the sparse M-sample method against the exact
// distance field, in the edge intensity E (Eq. 5.10) the shaders use, against the edgeField
// phase's ms. The exact reference is a CPU brute force over the GPU's own seed mask (pixels
// with a dissimilar 4-neighbour, where the exact GPU field is 0), so the exact GPU transform
// is checked too.
#include <algorithm>
#include <cmath>

#include "tools/accuracy/accuracy_metrics.h"
#include "tools/accuracy/accuracy_report.h"

namespace hds {

bool SweepEdgeField(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                    std::string* error) {
  auto scene = AccuracyScene::Open(options.edgeStage, delegate, error);
  if (!scene) return false;
  RenderRequest request;
  request.resolution = options.resolution;
  request.supersample = 1;  // d_E comes back only for a per-output-pixel field
  request.edgeMethod = EdgeFieldMethod::Exact;
  RenderResult result;
  double ms = 0, edgeMs = 0;
  if (!scene->Measure(request, -1, options.repeats, &result, &ms, error, "edgeField", &edgeMs))
    return false;
  if (result.edgeDistance.empty()) {
    *error = options.edgeStage + ": no edge field (no material with an edge width)";
    return false;
  }
  const std::vector<float> exactGpu = result.edgeDistance;
  // The field's width: the widest any material asks for (as RenderDelegate::Render picks it);
  // the exact GPU transform is windowed to ceil(width) and stores ceil(width) + 1 beyond it.
  float widthPixels = 0;
  for (const auto& [path, material] : scene->index().materials())
    widthPixels = std::max(widthPixels, material->EdgeWidthPixels(float(result.height)));
  const float cap = std::ceil(widthPixels) + 1.0f;
  std::vector<uint8_t> seeds(exactGpu.size());
  for (size_t i = 0; i < seeds.size(); ++i) seeds[i] = exactGpu[i] == 0.0f;
  const std::vector<float> reference =
      BruteForceSeedDistance(seeds, result.width, result.height, cap);

  // The g-buffer for the sparse method's own limit: depth and normal AOVs (the normal angle
  // is the same in world and view space), the prim id standing in for the material id (one
  // material per prim on this stage).
  RenderRequest aovRequest = request;
  aovRequest.SetAov("depth");
  aovRequest.SetAov("normal");
  aovRequest.SetAov("id");
  RenderResult aovs;
  FrameStats aovStats;
  double aovMs = 0;
  if (!scene->Render(aovRequest, -1, &aovs, &aovStats, &aovMs, error)) return false;
  const EdgeFieldSettings settings =
      scene->index().settings() ? scene->index().settings()->edge : EdgeFieldSettings{};
  const EdgeGBuffer gbuffer{aovs.width, aovs.height, aovs.depth, aovs.normal, aovs.id};
  const std::vector<float> sparseLimit = BruteForceSparseLimit(
      gbuffer, widthPixels, settings.depthThreshold, settings.normalThreshold, settings.materialId);

  // The field is computed, and read, only for materials that use it (the passes are clipped to
  // those prims' screen rectangle): errors are taken over their pixels.
  std::vector<uint8_t> edgeMaterialPixels(aovs.id.size(), 0);
  for (size_t i = 0; i < aovs.id.size(); ++i) {
    const int prim = int(aovs.id[i]) - 1;
    if (prim < 0 || prim >= int(aovs.primPaths.size())) continue;
    const auto mesh = scene->index().meshes().find(aovs.primPaths[prim]);
    if (mesh == scene->index().meshes().end()) continue;
    for (const MaterialRange& range : mesh->second->drawData().ranges)
      if (scene->index().MaterialFor(range.materialPath).usesEdgeField()) edgeMaterialPixels[i] = 1;
  }

  table->id = "edge_field";
  table->title = "Edge field method (sparse M samples vs exact)";
  table->stage = options.edgeStage;
  table->reference =
      "CPU brute-force Euclidean distance to the seed pixels of the exact GPU "
      "field, E = hdsEdgeIntensity(d, w)";
  table->columns = {
      "samples", "E_mean_abs", "E_max_abs", "d_bias_px",           "band_pixels",
      "edge_ms", "ms_frame",   "width_px",  "E_mean_vs_own_limit", "E_max_vs_own_limit"};
  table->timeColumn = "edge_ms";
  table->errorColumn = "E_mean_abs";
  table->notes = {
      "samples 0 = the exact separable distance transform",
      "errors are taken over the pixels of prims whose material uses the edge field (the only "
      "pixels that read it; the passes are clipped to them)",
      "E_mean_abs: mean |E - E_ref| over the band (pixels where either E > 0); E_max_abs: the "
      "largest there; d_bias_px: mean d_E - d_ref over the band (the sparse method measures "
      "the distance to the nearest dissimilar sample across the boundary, the exact one to the "
      "nearest seed, which is on this pixel's own side: about 1 px apart)",
      "edge_ms: median of FrameStats 'edgeField'; ms_frame: the whole Render call",
      "E_mean_vs_own_limit / E_max_vs_own_limit: sparse rows against what the sparse method "
      "converges to as M grows (CPU brute force over the disk of radius w: nearest pixel "
      "dissimilar to this one, from the depth/normal/id AOVs); the sampling error M controls. "
      "The gap between the two is the definitions' difference: sparse compares a pixel with "
      "pixels up to w away, so smooth depth/normal change over w counts as an edge; exact "
      "seeds need a dissimilar 4-neighbour"};
  table->defaultRow = 0;  // RenderRequest and `render --edge-method` default to exact
  auto add = [&](int samples, const std::vector<float>& d) {
    const FieldError e = EdgeIntensityError(d, reference, widthPixels, &edgeMaterialPixels);
    const FieldError own =
        EdgeIntensityError(d, samples ? sparseLimit : reference, widthPixels, &edgeMaterialPixels);
    table->settings.push_back(samples ? "sparse M=" + std::to_string(samples) : "exact");
    table->values.push_back({double(samples), e.meanBand, e.max, e.meanDistanceBias,
                             double(e.bandPixels), edgeMs, ms, double(widthPixels), own.meanBand,
                             own.max});
  };
  add(0, exactGpu);
  const std::vector<int> samples =
      options.quick ? std::vector<int>{8, 32} : std::vector<int>{8, 16, 24, 32, 64};
  request.edgeMethod = EdgeFieldMethod::Sparse;
  for (int m : samples) {
    request.edgeSamples = m;
    if (!scene->Measure(request, -1, options.repeats, &result, &ms, error, "edgeField", &edgeMs))
      return false;
    add(m, result.edgeDistance);
  }
  return true;
}

}  // namespace hds
