#pragma once
// Patch/limit evaluation of a subdivision surface (MeshRefiner's limit path): the topology is
// refined feature-adaptively (Far::TopologyRefiner::RefineAdaptive), turned into patches
// (Far::PatchTableFactory, Gregory-basis end caps around extraordinary vertices) and sampled
// on a uniform parametric grid per ptex face (rate N: (N+1)² samples on a quad, (N+1)(N+2)/2
// on a loop triangle) through Far::PatchMap + PatchTable::EvaluateBasis. Every drawn vertex
// lies on the limit surface (up to the end caps' approximation next to extraordinary
// vertices), its normal is the cross product of the patch derivatives. Samples are per ptex
// face (not shared): face-varying data needs no seams; shared edges evaluate the same curve
// from both sides, summed in double so both round to the same floats.
// Internal to delegate/mesh_refiner.cpp.

#include <opensubdiv/far/patchMap.h>
#include <opensubdiv/far/patchTable.h>
#include <opensubdiv/far/topologyRefiner.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace hds {

class LimitTessellator {
 public:
  // Refines `refiner` (unrefined) adaptively and builds the patches and the sample grid.
  // catmullClark and loop only. `leftHanded` flips the triangles and normals as the uniform
  // path does.
  bool Build(OpenSubdiv::Far::TopologyRefiner& refiner, int rate, bool leftHanded,
             std::string* error);

  int SampleCount() const { return int(vertex_.offsets.size()) - 1; }
  const std::vector<uint32_t>& Triangles() const { return triangles_; }  // sample indices
  const std::vector<int>& TriangleCoarseFace() const { return triangleCoarseFace_; }

  // Coarse data -> one value per sample. kind 0: vertex data (optional d/du, d/dv), 1: varying,
  // 2: face-varying channel `channel` (coarse = that channel's values).
  void Evaluate(int kind, int channel, const float* coarse, int width, std::vector<float>* out,
                std::vector<float>* du = nullptr, std::vector<float>* dv = nullptr) const;
  // Unit limit normals per sample for coarse points (3 floats each).
  void Normals(const float* coarsePoints, std::vector<float>* normals) const;

 private:
  // Per sample, the patch's control points and the basis weights at its (u, v).
  struct Weights {
    std::vector<int> offsets{0};   // sample s: [offsets[s], offsets[s + 1])
    std::vector<int> points;       // into the control point buffer (all levels + local points)
    std::vector<float> p, du, dv;  // du, dv: vertex weights only
  };
  // The control points of `kind` for coarse data: every refinement level, then the local
  // points (end caps), `width` floats each.
  void ControlPoints(int kind, int channel, const float* coarse, int width,
                     std::vector<float>* points) const;

  OpenSubdiv::Far::TopologyRefiner* refiner_ = nullptr;
  std::unique_ptr<OpenSubdiv::Far::PatchTable> patches_;
  Weights vertex_, varying_;
  std::vector<Weights> faceVarying_;
  std::vector<uint32_t> triangles_;
  std::vector<int> triangleCoarseFace_;
  bool leftHanded_ = false;
};

}  // namespace hds
