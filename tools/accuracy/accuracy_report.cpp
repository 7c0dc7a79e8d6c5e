#include "tools/accuracy/accuracy_report.h"

#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tools/accuracy/accuracy_metrics.h"
#include "tools/cli_util.h"

namespace hds {

std::unique_ptr<AccuracyScene> AccuracyScene::Open(const std::string& path,
                                                   RenderDelegate& delegate, std::string* error) {
  Diagnostics diag;
  std::shared_ptr<Stage> stage = Stage::Open(path, diag);
  if (!stage) {
    *error = "cannot open " + path;
    return nullptr;
  }
  auto s = std::make_unique<AccuracyScene>();
  s->session_ = std::make_unique<RenderSession>(stage, delegate);
  s->time_ = stage->timeRange().startTimeCode;
  return s;
}

bool AccuracyScene::Render(const RenderRequest& request, int levelOverride, RenderResult* result,
                           FrameStats* stats, double* wallMs, std::string* error) {
  *stats = FrameStats{};
  stats->frame = time_;
  session_->SetLevelOverride(levelOverride);
  session_->Sync(time_, *stats);
  // Every frame is drawn: a repeated frame of a still stage would otherwise be relit, and the
  // report times and compares the passes of the setting under test.
  RenderRequest drawn = request;
  drawn.relight = false;
  const auto start = std::chrono::steady_clock::now();
  const bool ok = session_->Draw(drawn, *stats, result);
  *wallMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (!ok) *error = "render failed";
  return ok;
}

bool AccuracyScene::Measure(const RenderRequest& request, int levelOverride, int repeats,
                            RenderResult* result, double* medianMs, std::string* error,
                            const std::string& phase, double* medianPhaseMs) {
  FrameStats stats;
  double ms = 0;
  // Warm-up: programs compiled, targets sized, this level's meshes refined and uploaded.
  if (!Render(request, levelOverride, result, &stats, &ms, error)) return false;
  std::vector<double> wall, phaseMs;
  for (int i = 0; i < repeats; ++i) {
    if (!Render(request, levelOverride, result, &stats, &ms, error)) return false;
    wall.push_back(ms);
    phaseMs.push_back(stats.PhaseMs(phase));
  }
  *medianMs = Median(wall);
  if (medianPhaseMs) *medianPhaseMs = Median(phaseMs);
  return true;
}

std::string CpuModelName() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  int cores = 0;
  std::string model;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      ++cores;
      if (model.empty()) model = line.substr(line.find(':') + 2);
    }
  }
  if (model.empty()) return "unknown";
  return model + " (" + std::to_string(cores) + " logical cores)";
}

bool WriteAccuracyReport(const AccuracyReport& report, const std::string& dir, std::string* error) {
  nlohmann::json j;
  j["machine"] = {{"cpu", report.cpu}, {"renderer", report.renderer}};
  j["resolution"] = {report.resolution.x, report.resolution.y};
  j["quick"] = report.quick;
  j["repeats"] = report.repeats;
  j["knobs"] = nlohmann::json::array();
  for (const KnobTable& t : report.knobs) {
    nlohmann::json k = {{"id", t.id},
                        {"title", t.title},
                        {"stage", t.stage},
                        {"reference", t.reference},
                        {"columns", t.columns},
                        {"settings", t.settings},
                        {"default", t.defaultRow},
                        {"time_column", t.timeColumn},
                        {"error_column", t.errorColumn},
                        {"notes", t.notes}};
    k["rows"] = t.values;
    j["knobs"].push_back(k);
    std::ostringstream csv;
    csv.precision(8);
    csv << "setting,default";
    for (const std::string& c : t.columns) csv << "," << c;
    csv << "\n";
    for (size_t r = 0; r < t.values.size(); ++r) {
      csv << t.settings[r] << "," << (int(r) == t.defaultRow ? 1 : 0);
      for (double v : t.values[r]) csv << "," << v;
      csv << "\n";
    }
    if (!WriteTextFileAtomic(dir + "/" + t.id + ".csv", csv.str(), error)) return false;
  }
  return WriteTextFileAtomic(dir + "/accuracy.json", j.dump(2) + "\n", error);
}

}  // namespace hds
