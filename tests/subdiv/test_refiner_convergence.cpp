// The accuracy metric "distance of the drawn surface to the limit surface": validated against
// closed-form limit points, then shown to shrink with the refinement level.

#include <gtest/gtest.h>

#include "tests/subdiv/cages.h"

namespace hds {
namespace {
using namespace hds::testing;

float MaxDistanceToLimit(const Cage& cage, int level) {
  MeshRefiner r;
  std::string error;
  EXPECT_TRUE(r.Build(Input(cage, level), &error)) << error;
  std::vector<float> refined, limit;
  r.RefineVertex(cage.points.data(), 3, &refined);
  r.LimitPositions(cage.points.data(), &limit);
  float worst = 0;
  for (int v = 0; v < r.RefinedVertexCount(); ++v)
    worst = std::max(worst, glm::length(Point(refined, v) - Point(limit, v)));
  return worst;
}

// Catmull-Clark limit point of an interior vertex of valence n in an all-quad mesh:
// (n^2 v + 4 sum(edge neighbours) + sum(diagonal face vertices)) / (n (n + 5)).
glm::vec3 CatmarkLimitPoint(glm::vec3 v, const std::vector<glm::vec3>& edgeNeighbours,
                            const std::vector<glm::vec3>& diagonals) {
  float n = float(edgeNeighbours.size());
  glm::vec3 e(0), f(0);
  for (glm::vec3 p : edgeNeighbours) e += p;
  for (glm::vec3 p : diagonals) f += p;
  return (n * n * v + 4.0f * e + f) / (n * (n + 5.0f));
}

TEST(MeshRefinerConvergence, LimitPositionsMatchTheClosedForm) {
  Cage cube = UnitCube();
  MeshRefiner r;
  std::string error;
  ASSERT_TRUE(r.Build(Input(cube, 0), &error)) << error;
  std::vector<float> limit;
  r.LimitPositions(cube.points.data(), &limit);
  ASSERT_EQ(limit.size(), cube.points.size());
  for (int v = 0; v < 8; ++v) {
    std::vector<glm::vec3> edges, diagonals;
    for (int u = 0; u < 8; ++u) {
      int differing = __builtin_popcount(unsigned(u ^ v));
      if (differing == 1) edges.push_back(Point(cube.points, u));
      if (differing == 2) diagonals.push_back(Point(cube.points, u));
    }
    glm::vec3 expected = CatmarkLimitPoint(Point(cube.points, v), edges, diagonals);
    EXPECT_LT(glm::length(Point(limit, v) - expected), 1e-6f) << "corner " << v;
  }
  // A regular (valence-4) vertex raised out of a plane.
  Cage grid = Grid(4);
  const int centre = 2 * 5 + 2;
  grid.points[3 * centre + 2] = 1.0f;
  ASSERT_TRUE(r.Build(Input(grid, 0), &error)) << error;
  r.LimitPositions(grid.points.data(), &limit);
  EXPECT_NEAR(limit[3 * centre + 2], 16.0f / 36.0f, 1e-6f);
}

TEST(MeshRefinerConvergence, PlanarGridLimitIsThePlane) {
  Cage grid = Grid(4);
  for (int level : {0, 2, 4}) {
    MeshRefiner r;
    std::string error;
    ASSERT_TRUE(r.Build(Input(grid, level), &error)) << error;
    std::vector<float> limit;
    r.LimitPositions(grid.points.data(), &limit);
    for (int v = 0; v < r.RefinedVertexCount(); ++v) ASSERT_EQ(Point(limit, v).z, 0.0f);
  }
}

TEST(MeshRefinerConvergence, CubeDistanceToLimitShrinksWithLevel) {
  Cage cube = UnitCube();
  float previous = 1e9f;
  for (int level = 0; level <= 4; ++level) {
    float d = MaxDistanceToLimit(cube, level);
    EXPECT_LT(d, previous) << "level " << level;
    if (level > 0) {
      EXPECT_LT(d, 0.5f * previous) << "level " << level;  // at least halves
    }
    previous = d;
  }
  EXPECT_LT(previous, 2e-3f);  // level 4 of a unit cube
}

}  // namespace
}  // namespace hds
