#include <gtest/gtest.h>
#include <shading/rbf.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <random>

namespace hds {
namespace {

std::vector<glm::dvec3> RandomPoints(int n, unsigned seed, double scale = 1.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<glm::dvec3> points;
  for (int i = 0; i < n; ++i) points.push_back(scale * glm::dvec3(u(rng), u(rng), u(rng)));
  return points;
}

double Smooth(const glm::dvec3& p) { return std::sin(2.0 * p.x) + 0.5 * p.y * p.z; }

std::vector<double> Values(const std::vector<glm::dvec3>& points, double scale = 1.0) {
  std::vector<double> values;
  for (const glm::dvec3& p : points) values.push_back(Smooth(p / scale));
  return values;
}

TEST(Rbf, InterpolatesScatteredPointsAndFastPathAgrees) {
  const std::vector<glm::dvec3> points = RandomPoints(400, 1);
  const std::vector<double> values = Values(points);
  RbfFitReport report;
  const RbfInterpolant rbf = RbfInterpolant::Fit(points, values, 1, {}, &report);
  EXPECT_EQ(report.centers, 400);
  EXPECT_EQ(report.polynomialRank, 4);
  EXPECT_EQ(report.stabilization, "none");
  EXPECT_LT(report.maxResidual, 1e-9);
  EXPECT_GT(report.conditionEstimate, 1.0);
  const std::vector<glm::dvec3> probes = RandomPoints(300, 2, 0.5);  // inside the data
  std::vector<double> fast(probes.size());
  rbf.EvaluateMany(probes.data(), probes.size(), fast.data());
  for (size_t i = 0; i < probes.size(); ++i) {
    const double exact = rbf.Evaluate(probes[i]);
    EXPECT_NEAR(fast[i], exact, 1e-4);
    EXPECT_NEAR(exact, Smooth(probes[i]), 0.03);  // a good interpolant of a smooth field
  }
}

TEST(Rbf, ReproducesLinearFunctionsExactly) {
  const std::vector<glm::dvec3> points = RandomPoints(50, 3);
  auto linear = [](const glm::dvec3& p) { return 0.3 - 2.0 * p.x + 0.5 * p.y + 4.0 * p.z; };
  std::vector<double> values;
  for (const glm::dvec3& p : points) values.push_back(linear(p));
  const RbfInterpolant rbf = RbfInterpolant::Fit(points, values, 1);
  for (const glm::dvec3& p : RandomPoints(50, 4, 3.0))
    EXPECT_NEAR(rbf.Evaluate(p), linear(p), 1e-8);
}

TEST(Rbf, CoplanarConstraintsDropTheNormalTermAndStayFinite) {
  // A flat panel tilted in space: boundary points of a stroke on a planar face.
  const glm::dvec3 u = glm::normalize(glm::dvec3(1, 1, 0)),
                   v = glm::normalize(glm::dvec3(-1, 1, 2));
  const glm::dvec3 normal = glm::normalize(glm::cross(u, v));
  std::vector<glm::dvec3> points;
  std::vector<double> values;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) {
      points.push_back(glm::dvec3(5, -2, 7) + u * (i * 0.1) + v * (j * 0.1));
      values.push_back(std::cos(i * 0.4) * std::sin(j * 0.3));
    }
  RbfFitReport report;
  const RbfInterpolant rbf = RbfInterpolant::Fit(points, values, 1, {}, &report);
  EXPECT_EQ(report.polynomialRank, 3);
  EXPECT_NE(report.stabilization.find("coplanar"), std::string::npos) << report.stabilization;
  EXPECT_LT(report.maxResidual, 1e-8);
  // Off the plane the interpolant is finite and mirror-symmetric about it.
  for (int k = 0; k < 20; ++k) {
    const glm::dvec3 onPlane = glm::dvec3(5, -2, 7) + u * (k * 0.05) + v * (0.6 - k * 0.02);
    const double above = rbf.Evaluate(onPlane + 0.3 * normal);
    const double below = rbf.Evaluate(onPlane - 0.3 * normal);
    ASSERT_TRUE(std::isfinite(above));
    EXPECT_NEAR(above, below, 1e-8);
  }
}

TEST(Rbf, CollinearConstraints) {
  std::vector<glm::dvec3> points;
  std::vector<double> values;
  for (int i = 0; i < 30; ++i) {
    points.push_back(glm::dvec3(1, 2, 3) + glm::dvec3(0.3, -0.2, 0.1) * double(i));
    values.push_back(std::sin(0.5 * i));
  }
  RbfFitReport report;
  const RbfInterpolant rbf = RbfInterpolant::Fit(points, values, 1, {}, &report);
  EXPECT_EQ(report.polynomialRank, 2);
  EXPECT_NE(report.stabilization.find("collinear"), std::string::npos);
  for (size_t i = 0; i < points.size(); ++i) EXPECT_NEAR(rbf.Evaluate(points[i]), values[i], 1e-8);
  EXPECT_TRUE(std::isfinite(rbf.Evaluate(glm::dvec3(10, -4, 2))));
}

TEST(Rbf, DuplicateAndNearDuplicatePointsAreMerged) {
  std::vector<glm::dvec3> points = RandomPoints(40, 5);
  std::vector<double> values = Values(points);
  points.push_back(points[3]);  // exact duplicate, conflicting value
  values.push_back(values[3] + 1.0);
  points.push_back(points[7] + glm::dvec3(1e-9, 0, 0));  // nearly coincident
  values.push_back(values[7] - 1.0);
  RbfFitReport report;
  const RbfInterpolant rbf = RbfInterpolant::Fit(points, values, 1, {}, &report);
  EXPECT_EQ(report.mergedDuplicates, 2);
  EXPECT_EQ(report.centers, 40);
  EXPECT_NEAR(rbf.Evaluate(points[3]), values[3] + 0.5, 1e-8);  // the average
  EXPECT_NEAR(rbf.Evaluate(points[7]), values[7] - 0.5, 1e-8);
}

TEST(Rbf, CloseButDistinctPointsStayFinite) {
  std::vector<glm::dvec3> points = RandomPoints(60, 6);
  std::vector<double> values = Values(points);
  for (int i = 0; i < 10; ++i) {  // 1e-5 apart, just above the merge distance, values clash
    points.push_back(points[i] + glm::dvec3(0, 1e-5, 0));
    values.push_back(values[i] + 0.5);
  }
  RbfFitReport report;
  const RbfInterpolant rbf = RbfInterpolant::Fit(points, values, 1, {}, &report);
  EXPECT_EQ(report.mergedDuplicates, 0);
  EXPECT_GT(report.conditionEstimate, 1e4);
  EXPECT_LE(report.conditionEstimate, RbfOptions().maxCondition);
  for (const glm::dvec3& p : RandomPoints(100, 7)) ASSERT_TRUE(std::isfinite(rbf.Evaluate(p)));
}

TEST(Rbf, FewConstraints) {
  {
    RbfFitReport report;
    const RbfInterpolant none = RbfInterpolant::Fit({}, {}, 1, {}, &report);
    EXPECT_EQ(report.centers, 0);
    EXPECT_EQ(none.Evaluate(glm::dvec3(1, 2, 3)), 0.0);
  }
  {
    RbfFitReport report;
    const RbfInterpolant one = RbfInterpolant::Fit({{1, 2, 3}}, {0.25}, 1, {}, &report);
    EXPECT_EQ(report.polynomialRank, 1);
    EXPECT_DOUBLE_EQ(one.Evaluate(glm::dvec3(-7, 0, 9)), 0.25);
  }
  {
    RbfFitReport report;
    const RbfInterpolant two =
        RbfInterpolant::Fit({{0, 0, 0}, {2, 0, 0}}, {1.0, 3.0}, 1, {}, &report);
    EXPECT_EQ(report.polynomialRank, 2);
    EXPECT_NEAR(two.Evaluate(glm::dvec3(0, 0, 0)), 1.0, 1e-12);
    EXPECT_NEAR(two.Evaluate(glm::dvec3(2, 0, 0)), 3.0, 1e-12);
    EXPECT_NEAR(two.Evaluate(glm::dvec3(1, 5, 0)), 2.0, 1e-12);  // linear along the line only
  }
  {
    const std::vector<glm::dvec3> points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 1}};
    RbfFitReport report;
    const RbfInterpolant three = RbfInterpolant::Fit(points, {0.1, -0.2, 0.7}, 1, {}, &report);
    EXPECT_EQ(report.polynomialRank, 3);
    EXPECT_NEAR(three.Evaluate(points[0]), 0.1, 1e-12);
    EXPECT_NEAR(three.Evaluate(points[1]), -0.2, 1e-12);
    EXPECT_NEAR(three.Evaluate(points[2]), 0.7, 1e-12);
  }
}

TEST(Rbf, TenThousandConstraintsAreThinnedAndStayAccurate) {
  // Points on a closed wavy curve on the unit sphere, as a long stroke boundary gives.
  std::vector<glm::dvec3> points;
  for (int i = 0; i < 10000; ++i) {
    const double t = 2.0 * M_PI * i / 10000.0;
    const double polar = 0.6 + 0.1 * std::sin(7.0 * t);
    points.push_back(
        {std::sin(polar) * std::cos(t), std::cos(polar), std::sin(polar) * std::sin(t)});
  }
  const std::vector<double> values = Values(points);
  RbfFitReport report;
  const RbfInterpolant rbf = RbfInterpolant::Fit(points, values, 1, {}, &report);
  EXPECT_EQ(report.inputConstraints, 10000);
  EXPECT_LE(report.centers, RbfOptions().maxCenters);
  EXPECT_GT(report.thinnedAway, 0);
  EXPECT_NE(report.stabilization.find("thinned"), std::string::npos);
  std::vector<double> fast(points.size());
  rbf.EvaluateMany(points.data(), points.size(), fast.data());
  for (size_t i = 0; i < points.size(); ++i) {
    ASSERT_TRUE(std::isfinite(fast[i]));
    EXPECT_NEAR(fast[i], values[i], 2e-3);  // dropped points are still matched closely
  }
}

TEST(Rbf, ResultDoesNotDependOnTheUnit) {
  const std::vector<glm::dvec3> unitPoints = RandomPoints(120, 8);
  const std::vector<double> values = Values(unitPoints);
  const RbfInterpolant reference = RbfInterpolant::Fit(unitPoints, values, 1);
  const std::vector<glm::dvec3> probes = RandomPoints(50, 9);
  for (double scale : {1e6, 1e-6}) {
    std::vector<glm::dvec3> scaled;
    for (const glm::dvec3& p : unitPoints) scaled.push_back(p * scale + glm::dvec3(3.0 * scale));
    RbfFitReport report;
    const RbfInterpolant rbf = RbfInterpolant::Fit(scaled, values, 1, {}, &report);
    EXPECT_EQ(report.centers, 120);
    for (const glm::dvec3& p : probes) {
      const double expected = reference.Evaluate(p);
      EXPECT_NEAR(rbf.Evaluate(p * scale + glm::dvec3(3.0 * scale)), expected,
                  1e-9 * (1.0 + std::abs(expected)))
          << "scale " << scale;
    }
  }
}

TEST(Rbf, NonFiniteConstraintsAreIgnored) {
  std::vector<glm::dvec3> points = RandomPoints(20, 10);
  std::vector<double> values = Values(points);
  points.push_back({NAN, 0, 0});
  values.push_back(1.0);
  points.push_back({0, 0, 0});
  values.push_back(INFINITY);
  RbfFitReport report;
  const RbfInterpolant rbf = RbfInterpolant::Fit(points, values, 1, {}, &report);
  EXPECT_EQ(report.rejectedNonFinite, 2);
  EXPECT_EQ(report.centers, 20);
  EXPECT_TRUE(std::isfinite(rbf.Evaluate(glm::dvec3(0.0))));
}

TEST(Rbf, SeveralChannelsShareOneSolve) {
  const std::vector<glm::dvec3> points = RandomPoints(30, 11);
  std::vector<double> values;
  for (const glm::dvec3& p : points) values.insert(values.end(), {Smooth(p), p.x * 2.0});
  const RbfInterpolant rbf = RbfInterpolant::Fit(points, values, 2);
  double out[2];
  for (size_t i = 0; i < points.size(); ++i) {
    rbf.Evaluate(points[i], out);
    EXPECT_NEAR(out[0], values[2 * i], 1e-9);
    EXPECT_NEAR(out[1], values[2 * i + 1], 1e-9);
  }
}

}  // namespace
}  // namespace hds
