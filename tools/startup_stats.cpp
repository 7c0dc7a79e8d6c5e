#include "tools/startup_stats.h"

#include "delegate/render_stats.h"

namespace hds {

StartupStats::StartupStats()
    : loadCpuMs_(ProcessCpuMs()),
      wallMark_(std::chrono::steady_clock::now()),
      cpuMark_(loadCpuMs_) {}

void StartupStats::Mark(const std::string& phase) {
  const auto now = std::chrono::steady_clock::now();
  const double cpu = ProcessCpuMs();
  ms_.emplace_back(phase, std::chrono::duration<double, std::milli>(now - wallMark_).count());
  cpuMs_.emplace_back(phase, cpu - cpuMark_);
  wallMark_ = now;
  cpuMark_ = cpu;
}

nlohmann::json StartupStats::Json() const {
  nlohmann::json ms = nlohmann::json::object(), cpu = nlohmann::json::object();
  for (const auto& [phase, v] : ms_) ms[phase] = v;
  for (const auto& [phase, v] : cpuMs_) cpu[phase] = v;
  return {{"loadCpuMs", loadCpuMs_}, {"ms", ms}, {"cpuMs", cpu}};
}

}  // namespace hds
