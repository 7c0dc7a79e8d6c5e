// Knob: the texture filter of the lit-sphere map lookups (RenderRequest::litSphereFilter).
// Each filter renders the lit-sphere lookdev stage at the output resolution; the error is
// against a heavily supersampled render (many map lookups per pixel, box filtered: the map
// integrated over the pixel footprint), compared at the output resolution with the metrics of
// the supersampling sweep.
#include "delegate/gpu_texture.h"
#include "tools/accuracy/accuracy_metrics.h"
#include "tools/accuracy/accuracy_report.h"

namespace hds {
bool SweepTextureFilter(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                        std::string* error) {
  auto scene = AccuracyScene::Open(options.litSphereStage, delegate, error);
  if (!scene) return false;
  const float maxAnisotropy = MaxTextureAnisotropy();  // the delegate's context is current
  const bool anisotropic = maxAnisotropy > 1.0f;
  const int referenceFactor = options.quick ? 4 : 8;
  // Per subsample the footprint is small; trilinear picks the mip level for it.
  RenderRequest request;
  request.resolution = options.resolution;
  request.supersample = referenceFactor;
  request.litSphereFilter = MapFilter::Trilinear;
  RenderResult result;
  double ms = 0;
  if (!scene->Measure(request, -1, 0, &result, &ms, error)) return false;
  const std::vector<float> reference = ToDisplay(result.color);

  table->id = "texture_filter";
  table->title = "Lit-sphere map filtering";
  table->stage = options.litSphereStage;
  table->reference = std::to_string(referenceFactor) + "×" + std::to_string(referenceFactor) +
                     " supersampled render with trilinear map lookups";
  table->columns = {"max_anisotropy",    "surface_mean_abs", "mean_abs",
                    "boundary_mean_abs", "max_abs",          "pixels_over_1_255",
                    "boundary_pixels",   "ms_frame",         "shade_ms"};
  table->timeColumn = "ms_frame";
  table->errorColumn = "surface_mean_abs";
  table->notes = {
      "the diffuse and specular maps of every StylizedLitSphere material take the filter; "
      "stroke maps stay trilinear; one sample per pixel (no supersampling)",
      "colors compared as in the supersampling sweep (display space, RGB, 0..1); mean_abs over "
      "every pixel; surface_mean_abs over the pixels inside a surface (the pixel and its 8 "
      "neighbours show the same prim): silhouettes alias alike under every filter at one "
      "sample per pixel, inside the surfaces the map lookups make the difference",
      "shade_ms: the shading pass alone (where the lookups happen)",
      std::string("anisotropic: GL_TEXTURE_MAX_ANISOTROPY 16 (driver maximum ") +
          std::to_string(int(maxAnisotropy)) + ")" +
          (anisotropic ? "" : "; this driver has no anisotropic filtering, so it is trilinear")};
  table->defaultRow = 1;  // MapFilter::Default samples bilinear, level 0
  struct Setting {
    MapFilter filter;
    const char* label;
  };
  std::vector<Setting> settings = {{MapFilter::Nearest, "nearest"},
                                   {MapFilter::Bilinear, "bilinear"}};
  if (!options.quick) {
    settings.push_back({MapFilter::Trilinear, "trilinear"});
    settings.push_back(
        {MapFilter::Anisotropic, anisotropic ? "anisotropic 16x" : "anisotropic (= trilinear)"});
  }
  request.supersample = 1;
  request.SetAov("id");  // which pixels lie inside a surface
  for (const Setting& s : settings) {
    request.litSphereFilter = s.filter;
    double shadeMs = 0;
    if (!scene->Measure(request, -1, options.repeats, &result, &ms, error, "shade", &shadeMs))
      return false;
    const ColorError e =
        CompareColor(ToDisplay(result.color), reference, result.width, result.height);
    const double aniso =
        s.filter == MapFilter::Anisotropic ? std::min(16.0, double(maxAnisotropy)) : 1.0;
    table->settings.push_back(s.label);
    const double surface =
        SurfaceMeanAbs(ToDisplay(result.color), reference, result.id, result.width, result.height);
    table->values.push_back({aniso, surface, e.meanAbs, e.meanAbsBoundary, e.maxAbs,
                             double(e.pixelsOver1of255), double(e.boundaryPixels), ms, shadeMs});
  }
  return true;
}

}  // namespace hds
