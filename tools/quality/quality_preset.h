#pragma once
// `hdstylized render --quality preview|lookdev|final` and RenderSettings' stylized:quality: the
// accuracy report's recommendations (docs/accuracy.md) as render settings. They are read from
// docs/accuracy/presets.json, which tools/plot_accuracy.py writes from the same picks as the
// report's table and the build embeds, so a preset cannot drift from the measurements.

#include <optional>
#include <string>

#include "delegate/render_request.h"
#include "schemas/stage.h"

namespace hds {

enum class Quality { Preview, Lookdev, Final };

// "preview", "lookdev", "final"; nullopt for anything else.
std::optional<Quality> ParseQuality(const std::string& token);
const char* QualityName(Quality quality);

struct QualityPreset {
  int subdivisionLevel = 2;   // uniform level, used when limitTessellation is 0
  int limitTessellation = 0;  // > 0: patch/limit evaluation at this rate (RenderIndex)
  int supersample = 1;        // N×N samples per pixel
  EdgeFieldMethod edgeMethod = EdgeFieldMethod::Exact;
  int edgeSamples = 0;  // M of the sparse method
  ColorPrecision precision = ColorPrecision::Float32;
  MapFilter litSphereFilter = MapFilter::Default;
};

// The preset of `quality` in a presets.json text: per knob id the report's setting label
// ("limit 2", "3x3", "sparse M=16", "Float16", "anisotropic 16x"). False, with *error, when a
// render knob or use is missing or a label is not one this renderer knows.
bool QualityPresetFromJson(const std::string& json, Quality quality, QualityPreset* preset,
                           std::string* error);
// The same from the presets.json built into the binary.
bool QualityPresetFor(Quality quality, QualityPreset* preset, std::string* error);
// The embedded presets.json text.
const std::string& EmbeddedQualityPresets();

// The preset a render of `stage` uses: `token` (given as `tokenSource`: "--quality", Python's
// "quality="; "" for none), else the RenderSettings' stylized:quality. True with *preset
// empty when neither names one; false with *error (naming the option, or the settings prim's
// file, line and attribute) for a token that is no preset.
bool ResolveQualityPreset(const Stage& stage, const std::string& token,
                          const std::string& tokenSource, std::optional<QualityPreset>* preset,
                          std::string* error);
// Fills what no explicit setting set: flags win over the preset and the preset over the
// RenderSettings (it sets the request and the level, which the settings only default).
// `subdiv` -1 and `request` fields 0 mean unset; edge method and precision have no such value.
void ApplyQualityPreset(const QualityPreset& preset, bool edgeMethodGiven, bool precisionGiven,
                        RenderRequest* request, int* subdiv, int* limitTessellation);

}  // namespace hds
