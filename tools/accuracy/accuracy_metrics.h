#pragma once
// The error metrics of `hdstylized bench accuracy` (tools/accuracy/): each compares what a
// quality/speed knob draws against a high-accuracy reference of the same scene. Plain arrays
// in, numbers out, so tests/accuracy/ can check each metric on cases with a known answer.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hds {

class MeshRefiner;

// Distance of the refined (drawn) vertices to the points of the OpenSubdiv limit surface
// they converge to, in the mesh's object units.
struct LimitDistance {
  double mean = 0, max = 0;
  size_t vertices = 0;
};
LimitDistance LimitSurfaceDistance(const MeshRefiner& refiner, const std::vector<float>& coarse);
// Distance of every point (xyz) to the nearest of `reference` (xyz): for limit evaluation, the
// samples against exact limit points (PrimvarRefiner::Limit of the uniform level whose vertices
// sit at the samples' parameters), which the samples should meet.
LimitDistance NearestPointDistance(const std::vector<float>& points,
                                   const std::vector<float>& reference);

// Perimeter of a coverage mask (row-major, 1 = covered): the number of 4-adjacent pixel pairs
// with one covered and one uncovered pixel (the image border counts as uncovered).
size_t CoveragePerimeter(const std::vector<uint8_t>& mask, int width, int height);
// Silhouette error in pixels: |A xor B| / mean perimeter. A silhouette moved outward by d
// pixels all around gives d; a square shifted sideways by 1 gives 0.5 (two of four sides).
double SilhouetteErrorPixels(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                             int width, int height, size_t* differing = nullptr);

// Terminator error in pixels: over the pixels covered in both renders, |litA xor litB| / the
// mean terminator length (4-adjacent covered pairs whose lit flags differ) of the two. A
// terminator moved by d pixels gives d, as SilhouetteErrorPixels does for outlines.
double TerminatorErrorPixels(const std::vector<uint8_t>& litA, const std::vector<uint8_t>& litB,
                             const std::vector<uint8_t>& coveredA,
                             const std::vector<uint8_t>& coveredB, int width, int height,
                             size_t* differing = nullptr);

// Linear RGBA -> display (sRGB-encoded, clamped to [0, 1]) RGBA; alpha kept.
std::vector<float> ToDisplay(const std::vector<float>& linearRgba);

// Color error of `test` against `ref` (RGBA, same size; compared in whatever space they come
// in, RGB only). Boundary pixels: those with a 4-neighbour whose RGB differs by more than
// 1/255 in either image (tone boundaries, edges, silhouettes).
struct ColorError {
  double meanAbsBoundary = 0;  // mean over boundary pixels of the mean |RGB difference|
  double meanAbs = 0;          // the same over every pixel
  double maxAbs = 0;           // largest channel difference
  size_t boundaryPixels = 0;
  size_t pixelsOver1of255 = 0;  // pixels with some channel off by more than 1/255
};
ColorError CompareColor(const std::vector<float>& test, const std::vector<float>& ref, int width,
                        int height);

// Mean |RGB difference| (over the three channels, RGBA in) of `test` against `ref` over the
// pixels inside a surface: the pixel and its 8 neighbours show the same prim (`id` > 0, one per
// pixel, as RenderResult::id). Away from silhouettes and prim borders, where every one-sample
// render aliases alike, so what differs there is shading (e.g. texture filtering).
double SurfaceMeanAbs(const std::vector<float>& test, const std::vector<float>& ref,
                      const std::vector<float>& id, int width, int height,
                      size_t* pixels = nullptr);

// Exact Euclidean distance (pixels, between pixel centers) of every pixel to the nearest seed,
// by brute force over a window of radius `cap`; pixels with no seed within `cap` get `cap`
// (the GPU field stores widthPixels + 1 there).
std::vector<float> BruteForceSeedDistance(const std::vector<uint8_t>& seeds, int width, int height,
                                          float cap);

// The limit the sparse method converges to as M grows (thesis 5.6.1): per drawn pixel, the
// distance to the nearest pixel within `widthPixels` that is dissimilar to it (Eq. 5.9, the
// same hdsPropertyDistance as pass_edge_sparse.frag.glsl), by brute force over the disk.
// depth: view depth (0 = background), normal: 3 per pixel (any one frame for all pixels),
// id: material (or prim) id per pixel, 0 = background. Background pixels and pixels with no
// dissimilar pixel in reach get widthPixels + 1, as on the GPU.
struct EdgeGBuffer {
  int width = 0, height = 0;
  std::vector<float> depth, normal, id;
};
std::vector<float> BruteForceSparseLimit(const EdgeGBuffer& g, float widthPixels,
                                         float depthThreshold, float normalThresholdDegrees,
                                         bool materialId);

// Error of the edge intensity E = hdsEdgeIntensity(d, w) (Eq. 5.10) of `test` distances against
// `ref` distances. The band: pixels where either E > 0 (elsewhere both are 0 by definition).
struct FieldError {
  double meanBand = 0, max = 0;
  double meanDistanceBias = 0;  // mean test - ref distance over the band (pixels)
  size_t bandPixels = 0;
};
// `mask` (optional, one byte per pixel) limits the comparison to pixels where it is non-zero.
FieldError EdgeIntensityError(const std::vector<float>& testDistance,
                              const std::vector<float>& refDistance, float widthPixels,
                              const std::vector<uint8_t>* mask = nullptr);

// Vertices whose tone side differs between two offset sets over one brightness term (L.N or
// H.N): lit where brightness + offset >= threshold (Eq. 4.1), as the boundary brush decides.
size_t ToneSideDifferences(const std::vector<float>& brightness, const std::vector<float>& a,
                           const std::vector<float>& b, double threshold);

double Median(std::vector<double> values);

}  // namespace hds
