#include "tools/frame_stats_json.h"

namespace hds {

nlohmann::json StatsJson(const FrameStats& s) {
  nlohmann::json ms = nlohmann::json::object(), cpuMs = nlohmann::json::object();
  for (const auto& [phase, v] : s.ms) ms[phase] = v;
  for (const auto& [phase, v] : s.cpuMs) cpuMs[phase] = v;
  return {{"frame", s.frame},
          {"passes", s.passes},
          {"syncedPrims", s.syncedPrims},
          {"refinedMeshes", s.refinedMeshes},
          {"refinements", s.refinedMeshes.size()},
          {"instances", s.instances},
          {"prototypes", s.instancedMeshes},
          {"evaluatedMeshes", s.evaluatedMeshes},
          {"uploadedBytes", s.uploadedBytes},
          {"compiledPrograms", s.compiledPrograms},
          {"defaultLights", s.defaultLights},
          {"ms", ms},
          {"cpuMs", cpuMs}};
}

}  // namespace hds
