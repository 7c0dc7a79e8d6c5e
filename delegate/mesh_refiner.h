#pragma once
// Uniform subdivision of a mesh cage with OpenSubdiv (Far): topology refined and stencil
// tables built once per topology, per-frame refinement as weighted sums, a triangle draw
// mesh with face-varying seams split into separate draw vertices, smooth/limit normals and
// limit positions. Independent of USD and GL: the caller passes plain topology and floats.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "scene/mesh_data.h"

namespace hds {

// How vertex/varying/face-varying data reaches the finest level each call. Measured on a
// 9.6k-vertex torus cage -> level 3 (614k vertices, tools/bench/bench_subdiv.cpp, CPU time on
// the shared 2-core machine): the stencil tables add ~1.7-2.6 s to a ~1.2-1.4 s Build, while
// RefineVertex costs 11-16 ms either way (the difference between the paths within the
// noise). A whole sequence is cheaper level by level unless one topology is refined many
// hundreds of times, so LevelByLevel is the default.
enum class RefinementPath {
  LevelByLevel,  // Far::PrimvarRefiner level by level per call (no build cost)
  Stencils       // Far::StencilTable (vertex, varying, each face-varying channel) built once
};

struct RefinerInput {
  MeshTopology topology;
  int level = 2;               // uniform refinement level (0 = the cage); scheme none: always 0
  int coarseVertexCount = -1;  // number of points; -1: 1 + the largest index
  // Per face-varying channel (st, faceVarying normals, ...): one value index per face-vertex,
  // in faceVertexIndices layout. Channel c's coarse data has 1 + max(index) values.
  std::vector<std::vector<int>> faceVaryingIndices;
  RefinementPath path = RefinementPath::LevelByLevel;
  // 0: uniform refinement to `level` (the renderer's path). N > 0: patch/limit evaluation
  // (delegate/limit_tessellator.h): catmullClark and loop faces are drawn as N×N grids of
  // samples of the limit surface per ptex face, normals from the patch derivatives, primvars
  // through their patches; `level` is unused. Bilinear and none are their own limit surface:
  // uniform level ceil(log2 N), and 0. Used by `bench accuracy`.
  int limitTessellation = 0;
};

class MeshRefiner {
 public:
  MeshRefiner();
  ~MeshRefiner();
  MeshRefiner(MeshRefiner&&) noexcept;
  MeshRefiner& operator=(MeshRefiner&&) noexcept;

  // Refines the topology and builds the stencil tables and the draw mesh. Topology that is
  // invalid or that OpenSubdiv rejects returns false with a message in *error (the caller
  // names the prim); the refiner is then empty.
  bool Build(const RefinerInput& in, std::string* error);
  bool IsBuilt() const;

  int Level() const;  // the effective level (0 for scheme none and for limit evaluation)
  int LimitTessellation() const;  // N of limit evaluation, 0 for uniform refinement
  int CoarseVertexCount() const;
  int RefinedVertexCount() const;
  int CoarseFaceCount() const;
  int FaceVaryingChannelCount() const;
  int CoarseFaceVaryingValueCount(int channel) const;
  int RefinedFaceVaryingValueCount(int channel) const;

  // `width` floats per coarse vertex -> per refined vertex (points, vertex primvars).
  void RefineVertex(const float* coarse, int width, std::vector<float>* refined) const;
  // Varying primvars: linear interpolation over the refined faces.
  void RefineVarying(const float* coarse, int width, std::vector<float>* refined) const;
  // `width` floats per coarse value of `channel` -> per refined value of that channel. Fewer
  // than CoarseFaceVaryingValueCount(channel) values refine to nothing (never read past them).
  void RefineFaceVarying(int channel, const std::vector<float>& coarseValues, int width,
                         std::vector<float>* refined) const;
  // `width` floats per coarse face -> per triangle of Triangles().
  void RefineUniform(const float* perCoarseFace, int width, std::vector<float>* perTriangle) const;

  // The draw mesh: 3 draw-vertex indices per triangle, counter-clockwise seen from outside
  // (leftHanded meshes are flipped). Hole faces produce no triangles. Without face-varying
  // channels a draw vertex is a refined vertex; with them it is a unique (refined vertex,
  // one value per channel) tuple, so seams get one draw vertex per side.
  const std::vector<uint32_t>& Triangles() const;
  const std::vector<int>& TriangleCoarseFace() const;  // per triangle: its coarse face
  int DrawVertexCount() const;
  // True without face-varying channels: draw vertex i is refined vertex i, no gather needed.
  bool DrawVerticesAreRefinedVertices() const;
  const std::vector<int>& DrawVertexRefinedVertex() const;                // per draw vertex
  const std::vector<int>& DrawVertexFaceVaryingValue(int channel) const;  // per draw vertex
  // Per refined vertex -> per draw vertex (positions, normals, vertex/varying primvars).
  void GatherVertexToDraw(const std::vector<float>& perRefinedVertex, int width,
                          std::vector<float>* perDrawVertex) const;
  // Per refined value of `channel` -> per draw vertex.
  void GatherFaceVaryingToDraw(int channel, const std::vector<float>& perRefinedValue, int width,
                               std::vector<float>* perDrawVertex) const;

  // Unit normals per refined vertex for refined positions (3 floats each): limit normals
  // (cross product of the limit tangents) for catmullClark and loop, area-weighted face
  // normals of the refined triangles for bilinear and none, and wherever the limit tangents
  // degenerate. Zero-area neighbourhoods take a neighbour's normal, never NaN. Under limit
  // evaluation area-weighted over the sample triangles: LimitNormals gives the limit normals.
  void ComputeNormals(const std::vector<float>& refinedPositions,
                      std::vector<float>* normals) const;
  bool HasLimitNormals() const;
  // Limit normals from the coarse points: under limit evaluation the patch derivatives at the
  // samples (ComputeNormals only sees the samples); otherwise RefineVertex + ComputeNormals.
  void LimitNormals(const float* coarsePoints, std::vector<float>* normals) const;

  // Limit-surface positions of the refined vertices (3 floats each) for coarse points: the
  // point of the limit surface each drawn vertex converges to. Optional tangents likewise.
  // Under limit evaluation the samples themselves (and the patch derivatives d/du, d/dv).
  void LimitPositions(const float* coarsePoints, std::vector<float>* limit,
                      std::vector<float>* tangent1 = nullptr,
                      std::vector<float>* tangent2 = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hds
