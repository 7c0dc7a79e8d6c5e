#pragma once
// Where a render's time goes before its first frame, for `--stats` ("startup"): a farm task
// pays it once per task, so it is the farm's overhead over one process (docs/performance.md,
// "Farm overhead").

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace hds {

class StartupStats {
 public:
  // Reads the CPU time the process used before it: loading the shared libraries and the
  // static initialisers they run, which no timer inside main can see.
  StartupStats();

  // The wall and process CPU time since the previous mark (or construction) belong to `phase`.
  void Mark(const std::string& phase);

  // {"loadCpuMs": ..., "ms": {phase: ...}, "cpuMs": {phase: ...}}.
  nlohmann::json Json() const;

 private:
  double loadCpuMs_ = 0.0;
  std::chrono::steady_clock::time_point wallMark_;
  double cpuMark_ = 0.0;
  std::vector<std::pair<std::string, double>> ms_, cpuMs_;
};

}  // namespace hds
