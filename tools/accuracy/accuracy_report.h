#pragma once
// Shared pieces of `hdstylized bench accuracy`: the options, a stage opened for repeated
// renders, the per-knob tables and the writer of their CSV/JSON files. One file per knob
// (accuracy_<knob>.cpp) fills a KnobTable; tools/plot_accuracy.py turns the JSON into PNGs
// and docs/accuracy.md.

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "delegate/render_session.h"

namespace hds {

struct AccuracyOptions {
  std::string stage;  // knobs 1, 2, 4 (edge field: stages/edge_cube.usda)
  std::string edgeStage;
  std::string litSphereStage;  // lit-sphere map filtering (stages/litsphere_lookdev.usda)
  std::string strokeFile;      // boundary-brush constraint density (stages/strokes/...)
  glm::ivec2 resolution{1280, 720};
  bool quick = false;  // two points per knob, small resolution (CI)
  int repeats = 5;     // frames per setting; times are medians
};

// A stage rendered frame after frame at its start time.
class AccuracyScene {
 public:
  // A render session on `delegate` for the stage at `path`.
  static std::unique_ptr<AccuracyScene> Open(const std::string& path, RenderDelegate& delegate,
                                             std::string* error);
  // Syncs (levelOverride >= 0 replaces the settings' subdivision level) and renders; *wallMs is
  // the render's wall time (sync excluded).
  bool Render(const RenderRequest& request, int levelOverride, RenderResult* result,
              FrameStats* stats, double* wallMs, std::string* error);
  // Median wall ms (and of the `phase` in FrameStats::ms when given) over `repeats` frames
  // after one warm-up frame; the last frame's result stays in *result.
  bool Measure(const RenderRequest& request, int levelOverride, int repeats, RenderResult* result,
               double* medianMs, std::string* error, const std::string& phase = "",
               double* medianPhaseMs = nullptr);
  RenderIndex& index() { return session_->index(); }
  SceneDelegate& sceneDelegate() { return session_->sceneDelegate(); }
  void SetTime(double time) { time_ = time; }  // the frame later renders are of

 private:
  std::unique_ptr<RenderSession> session_;
  double time_ = 0.0;
};

// One knob's sweep: a row per setting, numeric columns.
struct KnobTable {
  std::string id;                     // file stem: subdivision, supersample, edge_field, precision
  std::string title;                  // "Subdivision level"
  std::string stage;                  // the stage it ran on
  std::string reference;              // what the errors are measured against
  std::vector<std::string> columns;   // numeric column names (units in the name)
  std::vector<std::string> settings;  // per row: the setting's label
  std::vector<std::vector<double>> values;  // per row, one per column
  int defaultRow = -1;                      // the row of the default setting
  std::string timeColumn, errorColumn;      // what the plot puts on x and y
  std::vector<std::string> notes;           // how each metric is defined
};

struct AccuracyReport {
  std::string cpu, renderer;
  glm::ivec2 resolution{0};
  bool quick = false;
  int repeats = 0;
  std::vector<KnobTable> knobs;
};

// <dir>/<id>.csv per knob and <dir>/accuracy.json with everything.
bool WriteAccuracyReport(const AccuracyReport& report, const std::string& dir, std::string* error);
std::string CpuModelName();

// The sweeps (tools/accuracy/accuracy_<knob>.cpp).
bool SweepSubdivision(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                      std::string* error);
bool SweepSupersample(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                      std::string* error);
bool SweepEdgeField(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                    std::string* error);
bool SweepPrecision(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                    std::string* error);
bool SweepKeyOffsetsStraight(RenderDelegate& delegate, const AccuracyOptions& options,
                             KnobTable* table, std::string* error);
bool SweepKeyOffsetsEdge(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                         std::string* error);
bool SweepTextureFilter(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                        std::string* error);
bool SweepLines(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                std::string* error);
bool SweepBrushConstraints(RenderDelegate& delegate, const AccuracyOptions& options,
                           KnobTable* table, std::string* error);

}  // namespace hds
