#pragma once
// The plain polygon mesh the lighting-offset brushes work on (chapter 4): object-space
// positions and vertex normals, the edges of its faces and a vertex adjacency. Independent of
// USD: the caller copies a stage mesh's points / faceVertexCounts / faceVertexIndices in.

#include <base/diagnostics.h>

#include <cstdint>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace hds {

class OffsetMesh {
 public:
  struct Edge {
    int a = 0;  // a < b
    int b = 0;
  };

  OffsetMesh() = default;

  // Builds the mesh from USD-style polygon arrays. `normals` holds one normal per vertex or is
  // empty (then area-weighted vertex normals are computed). Faces with out-of-range indices or
  // fewer than three vertices are skipped with one error each in `diags` (prim names the mesh).
  static OffsetMesh FromPolygons(std::vector<glm::dvec3> positions, std::vector<glm::dvec3> normals,
                                 const std::vector<int>& faceVertexCounts,
                                 const std::vector<int>& faceVertexIndices, Diagnostics& diags,
                                 const std::string& prim = "");

  // A closed UV sphere centred at the origin (rings >= 2 latitude bands, segments >= 3),
  // triangles at the poles and quads elsewhere; normals point outwards.
  static OffsetMesh UvSphere(int rings, int segments, double radius);

  size_t VertexCount() const { return positions_.size(); }
  const std::vector<glm::dvec3>& Positions() const { return positions_; }
  const std::vector<glm::dvec3>& Normals() const { return normals_; }
  const std::vector<Edge>& Edges() const { return edges_; }
  const std::vector<int>& FaceVertexCounts() const { return faceVertexCounts_; }
  const std::vector<int>& FaceVertexIndices() const { return faceVertexIndices_; }

  // Neighbours of vertex v over face edges: NeighborBegin(v)..NeighborEnd(v) index Neighbors().
  const int* NeighborBegin(int v) const { return neighbors_.data() + neighborStart_[v]; }
  const int* NeighborEnd(int v) const { return neighbors_.data() + neighborStart_[v + 1]; }
  int NeighborCount(int v) const { return neighborStart_[v + 1] - neighborStart_[v]; }

  double MeanEdgeLength() const { return meanEdgeLength_; }

  // The vertex closest to p (Euclidean), -1 for an empty mesh. Uses a uniform grid.
  int NearestVertex(const glm::dvec3& p) const;

 private:
  void BuildTopology();
  void ComputeNormals();
  void BuildGrid();

  std::vector<glm::dvec3> positions_;
  std::vector<glm::dvec3> normals_;
  std::vector<int> faceVertexCounts_;   // valid faces only
  std::vector<int> faceVertexIndices_;  // valid faces only
  std::vector<Edge> edges_;
  std::vector<int> neighborStart_;  // CSR, VertexCount()+1 entries
  std::vector<int> neighbors_;
  double meanEdgeLength_ = 0.0;

  // Uniform grid over the bounding box: cellStart_[c]..cellStart_[c+1] index cellVertices_.
  glm::dvec3 gridOrigin_{0.0};
  double gridCell_ = 1.0;
  int gridDim_[3] = {1, 1, 1};
  std::vector<int> cellStart_;
  std::vector<int> cellVertices_;
};

}  // namespace hds
