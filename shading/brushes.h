#pragma once
// The paint brushes of locally controllable shading (thesis 4.5.2-4.5.4). A brush takes the
// current per-vertex offsets o_k and returns o_{k+1}: the renderer shades with the brightness
// term plus the offset, L.N + o_d (diffuse) or H.N + o_s (specular), Eq. 3.3.
//
//  - Boundary brush: paints a region C (surface distance <= radius from the centerline) to
//    light (or, in dark mode, to dark) inside a band D (radius + bandWidth); the new region
//    boundary passes through the boundary points of C on mesh edges, Eq. 4.4-4.5, through
//    the RBF of Eq. 4.7. Vertices outside D keep their offsets bit for bit.
//  - Intensity brush: adds (light) or subtracts (dark) `magnitude` with a smooth-step falloff
//    across the radius.
//  - Smoothing brush: replaces each offset inside the radius by a weighted mean of its
//    neighbours' offsets (§4.5.4); the brightness term L.N is left as it is.

#include <shading/offset_mesh.h>
#include <shading/rbf.h>

#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace hds {

enum class BrushKind { Boundary, Intensity, Smooth };
enum class PaintMode { Light, Dark };
enum class OffsetTarget { Diffuse, Specular };

// Brightness terms per vertex. `towardLight` points from the surface to a distant light, in the
// mesh's object space (it need not be unit length).
std::vector<float> DiffuseTerm(const OffsetMesh& mesh, const glm::dvec3& towardLight);  // L.N
// H.N with H = normalize(L + V), V toward `eye` (object space) from each vertex.
std::vector<float> SpecularTerm(const OffsetMesh& mesh, const glm::dvec3& towardLight,
                                const glm::dvec3& eye);
// dot(normalize(direction_v), N_v) per vertex: L per vertex for a point light, or H per vertex.
std::vector<float> BrightnessTerm(const OffsetMesh& mesh,
                                  const std::vector<glm::dvec3>& directions);

struct BrushSettings {
  BrushKind brush = BrushKind::Boundary;
  PaintMode mode = PaintMode::Light;
  double radius = 0.0;     // C: surface distance <= radius from the centerline
  double bandWidth = 0.0;  // D: surface distance <= radius + bandWidth (boundary brush)
  // Intensity brush: offset added at the centerline. Smoothing brush: strength in [0, 1].
  double magnitude = 0.0;
  double threshold = 0.5;  // d0, the tone threshold on brightness + offset (boundary brush)
  // Boundary brush, the sides Eq. 4.4 asks for (C lit in light mode, dark in dark mode; the
  // band D-C keeps its side): vertices the RBF leaves on the wrong side are added as
  // constraints and the RBF solved again, up to `maxRefinements` times; what is still wrong
  // is then set directly (when enforceSides), `interiorMargin` inside the threshold.
  int maxRefinements = 3;
  bool enforceSides = true;
  double interiorMargin = 0.02;
  // Boundary brush, constraint density: keep the boundary point of every Nth crossing edge of
  // each kind (dC, dD, the band's light/dark boundary) in the first solve; 1 = every edge
  // (Eq. 4.5 as written). A speed knob for dense meshes, swept by `bench accuracy`.
  int constraintStride = 1;
  RbfOptions rbf;
};

struct PaintReport {
  bool ok = true;
  std::string error;  // why nothing was painted, when !ok
  int verticesInC = 0;
  int verticesInD = 0;
  int changedVertices = 0;  // vertices whose offset differs from o_k
  // Boundary brush.
  int constraints = 0;        // boundary points of Eq. 4.5 (first solve)
  int vertexConstraints = 0;  // vertices added as constraints by the refinements
  int refinements = 0;        // solves after the first
  int centers = 0;            // RBF centers of the last solve
  int polynomialRank = 0;
  double conditionEstimate = 1.0;  // 1-norm estimate, last solve
  double regularization = 0.0;
  std::string stabilization = "none";  // what the solver did to stay stable (last solve)
  int firstSolveWrongSide = 0;         // C or band vertices on the wrong side after the first solve
  int enforcedVertices = 0;            // set directly after the refinements
  int wrongSideVertices = 0;           // C or band vertices on the wrong side in the result
  double distanceMs = 0.0;
  double solveMs = 0.0;     // all solves
  double evaluateMs = 0.0;  // all RBF evaluations over D
};

// Applies one stroke. `brightness` is the per-vertex term the offsets add to (L.N or H.N, see
// above), `offsets` is o_k (one per vertex), `centerline` the stroke's object-space points on the
// surface. Returns o_{k+1}; on invalid input returns o_k and sets report->ok = false.
std::vector<float> ApplyBrush(const OffsetMesh& mesh, const std::vector<float>& brightness,
                              const std::vector<float>& offsets,
                              const std::vector<glm::dvec3>& centerline,
                              const BrushSettings& settings, PaintReport* report = nullptr);

}  // namespace hds
