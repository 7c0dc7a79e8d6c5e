#pragma once
// What one frame did, for `--stats` and the benchmarks: which passes ran, which meshes were
// refined or re-evaluated, how many bytes went to the GPU and where the time went.

#include <string>
#include <utility>
#include <vector>

namespace hds {

struct FrameStats {
  double frame = 0.0;
  std::vector<std::string> passes;           // names in execution order
  std::vector<std::string> refinedMeshes;    // topology refinement ran
  std::vector<std::string> evaluatedMeshes;  // points or primvars re-evaluated
  size_t uploadedBytes = 0;
  int compiledPrograms = 0;  // shading programs compiled (a new material or light setup)
  std::vector<std::pair<std::string, double>> ms;  // phase -> milliseconds, in order

  void AddTime(const std::string& phase, double milliseconds) {
    ms.emplace_back(phase, milliseconds);
  }
  // Milliseconds of `phase` ("sync", "shade", "edgeField", ...), 0 when it did not run.
  double PhaseMs(const std::string& phase) const {
    for (const auto& [name, v] : ms)
      if (name == phase) return v;
    return 0.0;
  }
  double TotalMs() const {
    double t = 0;
    for (const auto& [phase, v] : ms) t += v;
    return t;
  }
};

}  // namespace hds
