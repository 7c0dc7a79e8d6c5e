#pragma once
// What one frame did, for `--stats` and the benchmarks: which passes ran, which meshes were
// refined or re-evaluated, how many bytes went to the GPU and where the time went.

#include <time.h>

#include <string>
#include <utility>
#include <vector>

namespace hds {

// CPU time of the whole process (every llvmpipe worker thread included), ms. On a machine that
// other jobs share, wall time measures the load as much as the work; CPU time mostly the work.
inline double ProcessCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct FrameStats {
  double frame = 0.0;
  std::vector<std::string> passes;           // names in execution order
  std::vector<std::string> syncedPrims;      // prims whose Sync ran (they had dirty bits)
  std::vector<std::string> refinedMeshes;    // topology refinement ran
  std::vector<std::string> evaluatedMeshes;  // points or primvars re-evaluated
  size_t uploadedBytes = 0;
  int instances = 0;           // instances drawn through instanced draws
  int instancedMeshes = 0;     // meshes drawn that way: one refinement and upload each
  int compiledPrograms = 0;    // shading programs compiled (a new material or light setup)
  bool defaultLights = false;  // the frame was lit by the default camera lights
  std::vector<std::pair<std::string, double>> ms;  // phase -> milliseconds, in order
  // Phase -> process CPU ms since the previous phase ended (or since these stats were made):
  // phases run back to back, so this is each phase's CPU time, every GL worker thread included.
  std::vector<std::pair<std::string, double>> cpuMs;
  double cpuMark = ProcessCpuMs();

  void AddTime(const std::string& phase, double milliseconds) {
    ms.emplace_back(phase, milliseconds);
    const double now = ProcessCpuMs();
    cpuMs.emplace_back(phase, now - cpuMark);
    cpuMark = now;
  }
  double PhaseCpuMs(const std::string& phase) const {
    for (const auto& [name, v] : cpuMs)
      if (name == phase) return v;
    return 0.0;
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
