// Knob 2, supersampling N×N (box filtered): color error near tone boundaries, edges and
// silhouettes against a much denser render of the same frame, and what each N costs.
#include "tools/accuracy/accuracy_metrics.h"
#include "tools/accuracy/accuracy_report.h"

namespace hds {

bool SweepSupersample(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                      std::string* error) {
  auto scene = AccuracyScene::Open(options.stage, delegate, error);
  if (!scene) return false;
  const std::vector<int> factors =
      options.quick ? std::vector<int>{1, 2} : std::vector<int>{1, 2, 3, 4};
  const int referenceFactor = options.quick ? 4 : 8;
  RenderRequest request;
  request.resolution = options.resolution;
  request.supersample = referenceFactor;
  RenderResult result;
  double ms = 0;
  if (!scene->Measure(request, -1, 0, &result, &ms, error)) return false;
  const std::vector<float> reference = ToDisplay(result.color);

  table->id = "supersample";
  table->title = "Supersampling (N×N samples per pixel)";
  table->stage = options.stage;
  table->reference = std::to_string(referenceFactor) + "×" + std::to_string(referenceFactor) +
                     " supersampled render of the same frame";
  table->columns = {"samples_per_axis",  "boundary_mean_abs", "mean_abs", "max_abs",
                    "pixels_over_1_255", "boundary_pixels",   "ms_frame"};
  table->timeColumn = "ms_frame";
  table->errorColumn = "boundary_mean_abs";
  table->notes = {
      "colors compared in display space (sRGB-encoded, clamped), RGB, on a 0..1 scale",
      "boundary_mean_abs: mean |RGB difference| over boundary pixels (a 4-neighbour differs by "
      "> 1/255 in the render or the reference: tone boundaries, edges, silhouettes)",
      "pixels_over_1_255: pixels with a channel off by more than one 8-bit step"};
  const int defaultFactor = scene->index().settings() ? scene->index().settings()->supersample : 1;
  for (int n : factors) {
    request.supersample = n;
    if (!scene->Measure(request, -1, options.repeats, &result, &ms, error)) return false;
    const ColorError e =
        CompareColor(ToDisplay(result.color), reference, result.width, result.height);
    if (n == defaultFactor) table->defaultRow = int(table->settings.size());
    table->settings.push_back(std::to_string(n) + "x" + std::to_string(n));
    table->values.push_back({double(n), e.meanAbsBoundary, e.meanAbs, e.maxAbs,
                             double(e.pixelsOver1of255), double(e.boundaryPixels), ms});
  }
  return true;
}

bool SweepPrecision(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                    std::string* error) {
  auto scene = AccuracyScene::Open(options.stage, delegate, error);
  if (!scene) return false;
  RenderRequest request;
  request.resolution = options.resolution;
  request.supersample = 1;
  request.precision = ColorPrecision::Float32;
  RenderResult result;
  double ms = 0;
  if (!scene->Measure(request, -1, 0, &result, &ms, error)) return false;
  const std::vector<float> referenceLinear = result.color;
  const std::vector<float> reference = ToDisplay(referenceLinear);

  table->id = "precision";
  table->title = "Render target precision";
  table->stage = options.stage;
  table->reference = "a separate Float32 frame of the same scene";
  table->columns = {"bits",           "mean_abs", "max_abs", "pixels_over_1_255",
                    "linear_max_abs", "ms_frame"};
  table->timeColumn = "ms_frame";
  table->errorColumn = "max_abs";
  table->notes = {
      "mean_abs / max_abs / pixels_over_1_255: display-space RGB as for "
      "supersampling; linear_max_abs: the largest linear-value difference"};
  table->defaultRow = 0;  // RenderRequest and `render --precision` default to float
  for (ColorPrecision p : {ColorPrecision::Float32, ColorPrecision::Float16}) {
    request.precision = p;
    if (!scene->Measure(request, -1, options.repeats, &result, &ms, error)) return false;
    const ColorError e =
        CompareColor(ToDisplay(result.color), reference, result.width, result.height);
    const ColorError linear =
        CompareColor(result.color, referenceLinear, result.width, result.height);
    const bool half = p == ColorPrecision::Float16;
    table->settings.push_back(half ? "Float16" : "Float32");
    table->values.push_back(
        {half ? 16.0 : 32.0, e.meanAbs, e.maxAbs, double(e.pixelsOver1of255), linear.maxAbs, ms});
  }
  return true;
}

}  // namespace hds
