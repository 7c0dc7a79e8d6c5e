// Each metric of tools/accuracy/accuracy_metrics.h on a case whose answer is known in closed
// form, so the accuracy report's numbers mean what its notes say.
#include "tools/accuracy/accuracy_metrics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "delegate/mesh_refiner.h"

namespace hds {
namespace {

// The cube [-1, 1]^3 as a quad cage, faces counter-clockwise seen from outside.
RefinerInput CubeCage(SubdivisionScheme scheme, int level, std::vector<float>* points) {
  *points = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1, 1, 1, 1, -1, 1, 1};
  RefinerInput in;
  in.topology.scheme = scheme;
  in.topology.faceVertexCounts = {4, 4, 4, 4, 4, 4};
  in.topology.faceVertexIndices = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4,
                                   2, 3, 7, 6, 1, 2, 6, 5, 0, 4, 7, 3};
  in.level = level;
  return in;
}

TEST(LimitDistance, BilinearSurfaceIsItsOwnLimit) {
  std::vector<float> points;
  MeshRefiner r;
  std::string error;
  ASSERT_TRUE(r.Build(CubeCage(SubdivisionScheme::Bilinear, 2, &points), &error)) << error;
  const LimitDistance d = LimitSurfaceDistance(r, points);
  EXPECT_EQ(d.vertices, size_t(r.RefinedVertexCount()));
  EXPECT_GT(d.vertices, 8u);
  EXPECT_LT(d.max, 1e-6);
}

TEST(LimitDistance, CubeCageCornersMatchTheCatmullClarkLimitMask) {
  // Limit position of a valence-n vertex: (n² v + 4 Σ edge neighbours + Σ face-diagonal
  // vertices) / (n (n + 5)). Corner (1,1,1), n = 3: each coordinate (9 + 4·1 - 1) / 24 = 1/2,
  // so every corner of the cage is sqrt(3)/2 from its limit point.
  std::vector<float> points;
  MeshRefiner r;
  std::string error;
  ASSERT_TRUE(r.Build(CubeCage(SubdivisionScheme::CatmullClark, 0, &points), &error)) << error;
  const LimitDistance d = LimitSurfaceDistance(r, points);
  EXPECT_EQ(d.vertices, 8u);
  EXPECT_NEAR(d.max, std::sqrt(3.0) / 2, 1e-5);
  EXPECT_NEAR(d.mean, std::sqrt(3.0) / 2, 1e-5);
  // Refining converges: each level is closer to the limit.
  double previous = d.max;
  for (int level = 1; level <= 3; ++level) {
    MeshRefiner finer;
    ASSERT_TRUE(finer.Build(CubeCage(SubdivisionScheme::CatmullClark, level, &points), &error));
    const double m = LimitSurfaceDistance(finer, points).max;
    EXPECT_LT(m, 0.5 * previous) << "level " << level;
    previous = m;
  }
}

std::vector<uint8_t> Square(int w, int h, int x0, int y0, int side) {
  std::vector<uint8_t> m(size_t(w) * h, 0);
  for (int y = y0; y < y0 + side; ++y)
    for (int x = x0; x < x0 + side; ++x) m[size_t(y) * w + x] = 1;
  return m;
}

TEST(Silhouette, KnownDisplacements) {
  const int w = 64, h = 48, s = 20;
  const auto a = Square(w, h, 10, 10, s);
  EXPECT_EQ(CoveragePerimeter(a, w, h), size_t(4 * s));
  EXPECT_EQ(SilhouetteErrorPixels(a, a, w, h), 0.0);
  // Grown by one pixel all around: |xor| = (s+2)² - s² = 4s + 4 = the mean perimeter.
  size_t differing = 0;
  EXPECT_DOUBLE_EQ(SilhouetteErrorPixels(a, Square(w, h, 9, 9, s + 2), w, h, &differing), 1.0);
  EXPECT_EQ(differing, size_t(4 * s + 4));
  // Shifted one pixel sideways: two sides move by 1, two by 0.
  EXPECT_DOUBLE_EQ(SilhouetteErrorPixels(a, Square(w, h, 11, 10, s), w, h), 0.5);
  // The image border counts as an outline.
  EXPECT_EQ(CoveragePerimeter(Square(w, h, 0, 0, 5), w, h), 20u);
}

// A vertical half-plane x > edge (white over black), each pixel's value its coverage: exact
// (n = 0) or box filtered from n×n point samples.
std::vector<float> HalfPlane(int w, int h, double edge, int n) {
  std::vector<float> img(size_t(4) * w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double c = 0;
      if (n == 0) {
        c = std::clamp(double(x + 1) - std::max(edge, double(x)), 0.0, 1.0);
      } else {
        for (int i = 0; i < n; ++i) c += (x + (i + 0.5) / n > edge) ? 1.0 / n : 0.0;
      }
      float* p = &img[4 * (size_t(y) * w + x)];
      p[0] = p[1] = p[2] = float(c);
      p[3] = 1;
    }
  return img;
}

TEST(ColorError, HalfPlaneEdgeAgainstExactCoverage) {
  const int w = 32, h = 8;
  const auto exact = HalfPlane(w, h, 10.3, 0);  // column 10 covers 0.7
  // One sample per pixel: column 10 reads 1 (off by 0.3). Boundary: columns 9, 10, 11.
  ColorError e = CompareColor(HalfPlane(w, h, 10.3, 1), exact, w, h);
  EXPECT_EQ(e.boundaryPixels, size_t(3 * h));
  EXPECT_NEAR(e.meanAbsBoundary, 0.3 / 3, 1e-6);
  EXPECT_NEAR(e.maxAbs, 0.3, 1e-6);
  EXPECT_NEAR(e.meanAbs, 0.3 / w, 1e-6);
  EXPECT_EQ(e.pixelsOver1of255, size_t(h));
  // 4×4: three of four sample columns covered, 0.75 against 0.7.
  e = CompareColor(HalfPlane(w, h, 10.3, 4), exact, w, h);
  EXPECT_NEAR(e.meanAbsBoundary, 0.05 / 3, 1e-6);
  EXPECT_NEAR(e.maxAbs, 0.05, 1e-6);
  e = CompareColor(exact, exact, w, h);
  EXPECT_EQ(e.maxAbs, 0.0);
  EXPECT_EQ(e.pixelsOver1of255, 0u);
}

TEST(ColorError, DisplayEncodingIsSrgb) {
  const std::vector<float> d = ToDisplay({0.0f, 0.5f, 1.0f, 0.25f, 2.0f, 0.001f, -1.0f, 1.0f});
  EXPECT_FLOAT_EQ(d[0], 0.0f);
  EXPECT_NEAR(d[1], 0.7354, 1e-4);
  EXPECT_FLOAT_EQ(d[2], 1.0f);
  EXPECT_FLOAT_EQ(d[3], 0.25f);  // alpha untouched
  EXPECT_FLOAT_EQ(d[4], 1.0f);   // clamped
  EXPECT_NEAR(d[5], 0.01292, 1e-6);
  EXPECT_FLOAT_EQ(d[6], 0.0f);
}

TEST(EdgeField, BruteForceDistanceToKnownSeeds) {
  const int w = 32, h = 32;
  std::vector<uint8_t> seeds(size_t(w) * h, 0);
  seeds[size_t(10) * w + 10] = 1;
  const float cap = 6;
  auto d = BruteForceSeedDistance(seeds, w, h, cap);
  EXPECT_EQ(d[size_t(10) * w + 10], 0.0f);
  EXPECT_FLOAT_EQ(d[size_t(14) * w + 13], 5.0f);             // a 3-4-5 triangle
  EXPECT_FLOAT_EQ(d[size_t(11) * w + 11], std::sqrt(2.0f));  // diagonal
  EXPECT_EQ(d[size_t(10) * w + 20], cap);                    // out of reach
  seeds[size_t(10) * w + 16] = 1;                            // a nearer seed wins
  d = BruteForceSeedDistance(seeds, w, h, cap);
  EXPECT_FLOAT_EQ(d[size_t(10) * w + 14], 2.0f);
}

TEST(EdgeField, IntensityErrorOfAOnePixelBias) {
  // Seeds on column 5; the test field reads every distance 1 px too far. With w = 4,
  // E = 1 - d/4: columns with d_ref = 0..3 are in the band and all differ by exactly 1/4
  // (at d_ref = 3 the test's E is already 0 = 0.25 - 0.25).
  const int w = 16, h = 4;
  std::vector<uint8_t> seeds(size_t(w) * h, 0);
  for (int y = 0; y < h; ++y) seeds[size_t(y) * w + 5] = 1;
  const auto ref = BruteForceSeedDistance(seeds, w, h, 5);
  auto test = ref;
  for (float& v : test) v += 1;
  const FieldError e = EdgeIntensityError(test, ref, 4);
  EXPECT_EQ(e.bandPixels, size_t(7 * h));  // columns 2..8
  EXPECT_NEAR(e.meanBand, 0.25, 1e-6);
  EXPECT_NEAR(e.max, 0.25, 1e-6);
  EXPECT_NEAR(e.meanDistanceBias, 1.0, 1e-6);
  EXPECT_EQ(EdgeIntensityError(ref, ref, 4).max, 0.0);
  // Masked to the left half (columns 0..7): the band there is columns 2..7.
  std::vector<uint8_t> left(size_t(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < 8; ++x) left[size_t(y) * w + x] = 1;
  EXPECT_EQ(EdgeIntensityError(test, ref, 4, &left).bandPixels, size_t(6 * h));
}

TEST(EdgeField, SparseLimitIsTheNearestDissimilarPixelInTheDisk) {
  // Two flat regions of different material (id 1 left of column 8, id 2 from it), one facing
  // normal, one depth; the top row is background. w = 4.
  const int w = 16, h = 8;
  EdgeGBuffer g{w, h, std::vector<float>(w * h, 1.0f), {}, std::vector<float>(w * h, 0.0f)};
  for (int i = 0; i < w * h; ++i) g.normal.insert(g.normal.end(), {0, 0, 1});
  for (int y = 1; y < h; ++y)
    for (int x = 0; x < w; ++x) g.id[y * w + x] = x < 8 ? 1.0f : 2.0f;
  for (int x = 0; x < w; ++x) g.depth[x] = 0;
  auto d = BruteForceSparseLimit(g, 4, 0.05f, 30, true);
  EXPECT_FLOAT_EQ(d[4 * w + 5], 3.0f);
  EXPECT_FLOAT_EQ(d[4 * w + 7], 1.0f);
  EXPECT_FLOAT_EQ(d[4 * w + 8], 1.0f);
  EXPECT_FLOAT_EQ(d[6 * w + 3], 5.0f);  // boundary and background 5, 6 px away: none
  EXPECT_FLOAT_EQ(d[0 * w + 8], 5.0f);  // background: no samples
  EXPECT_FLOAT_EQ(d[1 * w + 3], 1.0f);  // next to the background: dissimilar depth and id
  // A slope of 0.02 per pixel with a 0.05 depth threshold: no 4-neighbour pair is dissimilar
  // (no seed), but pixels 3 px apart are, so the sparse limit sees an "edge" everywhere.
  std::fill(g.id.begin(), g.id.end(), 1.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) g.depth[y * w + x] = 1.0f + 0.02f * x;
  d = BruteForceSparseLimit(g, 4, 0.05f, 30, true);
  EXPECT_FLOAT_EQ(d[4 * w + 8], 3.0f);
  EXPECT_FLOAT_EQ(d[4 * w + 1], 3.0f);
}

TEST(NearestPointDistance, DistanceToTheClosestReferencePoint) {
  // Reference: the 11^3 integer lattice over [0, 10]^3. (0.5, 0.5, 0.5) is sqrt(3)/2 from
  // the nearest corner, (3, 4, 5.25) 0.25 from (3, 4, 5), (12, 0, 0) 2 from (10, 0, 0).
  std::vector<float> reference;
  for (int z = 0; z <= 10; ++z)
    for (int y = 0; y <= 10; ++y)
      for (int x = 0; x <= 10; ++x)
        reference.insert(reference.end(), {float(x), float(y), float(z)});
  const LimitDistance d =
      NearestPointDistance({0.5f, 0.5f, 0.5f, 3, 4, 5.25f, 12, 0, 0}, reference);
  EXPECT_EQ(d.vertices, 3u);
  EXPECT_NEAR(d.max, 2.0, 1e-6);
  EXPECT_NEAR(d.mean, (std::sqrt(3.0) / 2 + 0.25 + 2.0) / 3, 1e-6);
  // Points on the reference are at distance 0.
  EXPECT_EQ(NearestPointDistance(reference, reference).max, 0.0);
}

TEST(TerminatorErrorPixels, ShiftedTerminatorGivesTheShift) {
  const int w = 64, h = 48;
  std::vector<uint8_t> a(w * h), b(w * h), covered(w * h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      a[y * w + x] = x < 20;
      b[y * w + x] = x < 23;
    }
  size_t differing = 0;
  EXPECT_DOUBLE_EQ(TerminatorErrorPixels(a, b, covered, covered, w, h, &differing), 3.0);
  EXPECT_EQ(differing, size_t(3 * h));
  EXPECT_DOUBLE_EQ(TerminatorErrorPixels(a, a, covered, covered, w, h), 0.0);
  // Only pixels covered in both count: uncovering the right half of one render changes neither
  // the differing pixels (x < 23) nor the terminator lengths (the lit/unlit pairs near x = 20).
  std::vector<uint8_t> half = covered;
  for (int y = 0; y < h; ++y)
    for (int x = 32; x < w; ++x) half[y * w + x] = 0;
  EXPECT_DOUBLE_EQ(TerminatorErrorPixels(a, b, covered, half, w, h), 3.0);
  // The silhouette itself is no terminator: lit everywhere it is covered gives 0.
  std::vector<uint8_t> lit(w * h, 1);
  EXPECT_DOUBLE_EQ(TerminatorErrorPixels(lit, lit, covered, half, w, h), 0.0);
}

TEST(SurfaceMeanAbs, OnlyPixelsInsideOnePrimCount) {
  // 8x6 image: prim 1 on x < 4, prim 2 on x >= 4, background on the top row. Inside a surface
  // (3x3 of one id, off the image border): y 2..4 at x = 1, 2 (prim 1) and x = 5, 6 (prim 2).
  const int w = 8, h = 6;
  std::vector<float> id(w * h), ref(4 * w * h, 0.0f), test(4 * w * h, 0.0f);
  for (int y = 1; y < h; ++y)
    for (int x = 0; x < w; ++x) id[y * w + x] = x < 4 ? 1.0f : 2.0f;
  // Off by 0.3 in R on prim 1, by 0.6 in G and B on prim 2, by 1 on the prim border x = 3, 4.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* t = &test[4 * (y * w + x)];
      if (x == 3 || x == 4)
        t[0] = t[1] = t[2] = 1.0f;
      else if (x < 4)
        t[0] = 0.3f;
      else
        t[1] = t[2] = 0.6f;
    }
  size_t pixels = 0;
  // 6 pixels at 0.1 (0.3 / 3), 6 at 0.4 (1.2 / 3).
  EXPECT_NEAR(SurfaceMeanAbs(test, ref, id, w, h, &pixels), 0.25, 1e-6);
  EXPECT_EQ(pixels, 12u);
  EXPECT_EQ(SurfaceMeanAbs(ref, ref, id, w, h), 0.0);
}

TEST(ToneSideDifferences, CountsVerticesThatCrossTheThreshold) {
  // brightness + offset against d0 = 0.5 (lit at >= d0): vertex 0 goes 0.1 -> 0.6 (dark to
  // lit), vertex 1 goes 0.5 -> 0.4 (lit, exactly at d0, to dark), vertex 2 moves but stays lit,
  // vertex 3 stays dark.
  const std::vector<float> brightness = {0.1f, 0.5f, 0.9f, -0.3f};
  const std::vector<float> a = {0.0f, 0.0f, 0.0f, 0.0f};
  const std::vector<float> b = {0.5f, -0.1f, -0.3f, 0.7f};
  EXPECT_EQ(ToneSideDifferences(brightness, a, b, 0.5), 2u);
  EXPECT_EQ(ToneSideDifferences(brightness, a, a, 0.5), 0u);
  EXPECT_EQ(ToneSideDifferences(brightness, a, b, 0.0), 1u);  // only vertex 3 crosses 0
}

TEST(Median, OddAndEven) {
  EXPECT_EQ(Median({3, 1, 2}), 2.0);
  EXPECT_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(Median({}), 0.0);
}

}  // namespace
}  // namespace hds
