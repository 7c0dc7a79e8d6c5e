#include "tools/quality/quality_preset.h"

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "schemas/render_settings.h"

namespace hds {

const std::map<std::string, std::string>& EmbeddedQualityPresetFiles();  // quality_embedded.cpp

namespace {

// "limit 4" with prefix "limit " gives 4; false when the rest is not a positive integer.
bool LabelNumber(const std::string& label, const std::string& prefix, int* n) {
  if (label.compare(0, prefix.size(), prefix) != 0) return false;
  char extra = 0;
  return std::sscanf(label.c_str() + prefix.size(), "%d%c", n, &extra) == 1 && *n > 0;
}

bool ApplyLabel(const std::string& knob, const std::string& label, QualityPreset* p) {
  int n = 0;
  if (knob == "subdivision") {
    if (LabelNumber(label, "limit ", &n)) return p->limitTessellation = n, true;
    if (label == "level 0") return p->subdivisionLevel = 0, true;
    if (LabelNumber(label, "level ", &n)) return p->subdivisionLevel = n, true;
  } else if (knob == "supersample") {
    int m = 0;
    char extra = 0;
    if (std::sscanf(label.c_str(), "%dx%d%c", &n, &m, &extra) == 2 && n == m && n > 0)
      return p->supersample = n, true;
  } else if (knob == "edge_field") {
    if (label == "exact") return p->edgeMethod = EdgeFieldMethod::Exact, true;
    if (LabelNumber(label, "sparse M=", &n))
      return p->edgeMethod = EdgeFieldMethod::Sparse, p->edgeSamples = n, true;
  } else if (knob == "precision") {
    if (label == "Float32") return p->precision = ColorPrecision::Float32, true;
    if (label == "Float16") return p->precision = ColorPrecision::Float16, true;
  } else if (knob == "texture_filter") {
    if (label == "nearest") return p->litSphereFilter = MapFilter::Nearest, true;
    if (label == "bilinear") return p->litSphereFilter = MapFilter::Bilinear, true;
    if (label == "trilinear") return p->litSphereFilter = MapFilter::Trilinear, true;
    if (label.rfind("anisotropic", 0) == 0)  // the driver's maximum, up to 16x
      return p->litSphereFilter = MapFilter::Anisotropic, true;
  }
  return false;
}

}  // namespace

std::optional<Quality> ParseQuality(const std::string& token) {
  if (token == "preview") return Quality::Preview;
  if (token == "lookdev") return Quality::Lookdev;
  if (token == "final") return Quality::Final;
  return std::nullopt;
}

const char* QualityName(Quality quality) {
  switch (quality) {
    case Quality::Preview:
      return "preview";
    case Quality::Lookdev:
      return "lookdev";
    case Quality::Final:
      return "final";
  }
  return "";
}

bool QualityPresetFromJson(const std::string& json, Quality quality, QualityPreset* preset,
                           std::string* error) {
  const nlohmann::json table = nlohmann::json::parse(json, nullptr, false);
  if (table.is_discarded() || !table.contains("knobs") || !table["knobs"].is_object()) {
    *error = "presets.json is not a table of knobs";
    return false;
  }
  *preset = QualityPreset{};
  // The knobs that are render settings; key offsets and brush density are authoring choices.
  for (const char* knob :
       {"subdivision", "supersample", "edge_field", "precision", "texture_filter"}) {
    const auto& picks = table["knobs"].value(knob, nlohmann::json::object());
    const std::string use = QualityName(quality);
    if (!picks.contains(use) || !picks[use].is_string()) {
      *error = std::string("presets.json has no ") + use + " pick for " + knob;
      return false;
    }
    const std::string label = picks[use].get<std::string>();
    if (!ApplyLabel(knob, label, preset)) {
      *error = std::string("presets.json: unknown ") + knob + " setting '" + label + "'";
      return false;
    }
  }
  return true;
}

const std::string& EmbeddedQualityPresets() {
  return EmbeddedQualityPresetFiles().at("presets.json");
}

bool QualityPresetFor(Quality quality, QualityPreset* preset, std::string* error) {
  return QualityPresetFromJson(EmbeddedQualityPresets(), quality, preset, error);
}

bool ResolveQualityPreset(const Stage& stage, const std::string& token,
                          const std::string& tokenSource, std::optional<QualityPreset>* preset,
                          std::string* error) {
  preset->reset();
  std::string name = token;
  std::string source = tokenSource;
  if (name.empty()) {
    const double start = stage.timeRange().startTimeCode;
    if (std::optional<RenderSettingsData> settings = ReadRenderSettings(stage, start)) {
      name = settings->quality;
      if (const Prim* prim = stage.GetPrim(settings->path)) {
        const SourceLocation& where = prim->where();
        source = where.file + ":" + std::to_string(where.line) + ": " + settings->path +
                 ": stylized:quality";
      }
    }
  }
  if (name.empty()) return true;
  std::optional<Quality> quality = ParseQuality(name);
  if (!quality) {
    *error = source + " = \"" + name + "\" is not one of preview, lookdev, final";
    return false;
  }
  QualityPreset p;
  if (!QualityPresetFor(*quality, &p, error)) {
    *error = "built-in " + *error;
    return false;
  }
  *preset = p;
  return true;
}

void ApplyQualityPreset(const QualityPreset& p, bool edgeMethodGiven, bool precisionGiven,
                        RenderRequest* request, int* subdiv, int* limitTessellation) {
  if (*subdiv < 0) {
    if (p.limitTessellation > 0)
      *limitTessellation = p.limitTessellation;
    else
      *subdiv = p.subdivisionLevel;
  }
  if (request->supersample == 0) request->supersample = p.supersample;
  if (!edgeMethodGiven) {
    request->edgeMethod = p.edgeMethod;
    if (request->edgeSamples == 0) request->edgeSamples = p.edgeSamples;
  }
  if (!precisionGiven) request->precision = p.precision;
  request->litSphereFilter = p.litSphereFilter;
}

}  // namespace hds
