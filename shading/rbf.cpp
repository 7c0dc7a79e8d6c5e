#include "shading/rbf.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <glm/geometric.hpp>
#include <unordered_map>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hds {
namespace {

using Clock = std::chrono::steady_clock;

double Dot(const double* a, const double* b, int n) {
  int i = 0;
#if defined(__SSE2__)
  __m128d s0 = _mm_setzero_pd(), s1 = _mm_setzero_pd();
  for (; i + 4 <= n; i += 4) {
    s0 = _mm_add_pd(s0, _mm_mul_pd(_mm_loadu_pd(a + i), _mm_loadu_pd(b + i)));
    s1 = _mm_add_pd(s1, _mm_mul_pd(_mm_loadu_pd(a + i + 2), _mm_loadu_pd(b + i + 2)));
  }
  double lanes[2];
  _mm_storeu_pd(lanes, _mm_add_pd(s0, s1));
  double sum = lanes[0] + lanes[1];
#else
  double sum = 0.0;
#endif
  for (; i < n; ++i) sum += a[i] * b[i];
  return sum;
}

// row[k] -= a * x[k] + b * y[k] for k < n: the rank-2 update of a two-sided reflection.
void SubtractTwo(double* row, double a, const double* x, double b, const double* y, int n) {
  int k = 0;
#if defined(__SSE2__)
  const __m128d va = _mm_set1_pd(a), vb = _mm_set1_pd(b);
  for (; k + 2 <= n; k += 2) {
    const __m128d update =
        _mm_add_pd(_mm_mul_pd(va, _mm_loadu_pd(x + k)), _mm_mul_pd(vb, _mm_loadu_pd(y + k)));
    _mm_storeu_pd(row + k, _mm_sub_pd(_mm_loadu_pd(row + k), update));
  }
#endif
  for (; k < n; ++k) row[k] -= a * x[k] + b * y[k];
}

// out[j] = |p - (xs[j], ys[j], zs[j])| for j < n: one row of the kernel matrix, phi(r) = |r|.
void DistanceRow(const glm::dvec3& p, const double* xs, const double* ys, const double* zs, int n,
                 double* out) {
  int j = 0;
#if defined(__SSE2__)
  const __m128d px = _mm_set1_pd(p.x), py = _mm_set1_pd(p.y), pz = _mm_set1_pd(p.z);
  for (; j + 2 <= n; j += 2) {
    const __m128d dx = _mm_sub_pd(_mm_loadu_pd(xs + j), px);
    const __m128d dy = _mm_sub_pd(_mm_loadu_pd(ys + j), py);
    const __m128d dz = _mm_sub_pd(_mm_loadu_pd(zs + j), pz);
    _mm_storeu_pd(out + j,
                  _mm_sqrt_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)),
                                         _mm_mul_pd(dz, dz))));
  }
#endif
  for (; j < n; ++j) {
    const double dx = xs[j] - p.x, dy = ys[j] - p.y, dz = zs[j] - p.z;
    out[j] = std::sqrt(dx * dx + dy * dy + dz * dz);
  }
}

// Lower Cholesky factor of sign * S + shift I, S the m x m block of the row-major matrix `s`
// (row stride `stride`) at `s`. Only the lower part of `l` is written and read. False when a
// pivot is not positive: the block is not numerically positive definite.
bool Cholesky(const double* s, int stride, double sign, int m, double shift, double* l) {
  for (int i = 0; i < m; ++i) {
    double* li = l + static_cast<size_t>(i) * m;
    const double* si = s + static_cast<size_t>(i) * stride;
    for (int j = 0; j <= i; ++j) {
      const double* lj = l + static_cast<size_t>(j) * m;
      const double value = sign * si[j] + (i == j ? shift : 0.0) - Dot(li, lj, j);
      if (i == j) {
        if (!(value > 0.0) || !std::isfinite(value)) return false;
        li[i] = std::sqrt(value);
      } else {
        li[j] = value / lj[j];
      }
    }
  }
  return true;
}

// Solves L L^T x = b in place.
void CholeskySolve(const double* l, int m, double* x) {
  for (int i = 0; i < m; ++i) {
    const double* li = l + static_cast<size_t>(i) * m;
    x[i] = (x[i] - Dot(li, x, i)) / li[i];
  }
  for (int i = m - 1; i >= 0; --i) {
    double s = x[i];
    for (int j = i + 1; j < m; ++j) s -= l[static_cast<size_t>(j) * m + i] * x[j];
    x[i] = s / l[static_cast<size_t>(i) * m + i];
  }
}

// Hager's estimate of ||K^-1||_1 for symmetric K, from its Cholesky factor.
double InverseNormEstimate(const double* l, int m) {
  std::vector<double> x(m, 1.0 / m), y(m), z(m);
  double estimate = 0.0;
  for (int iteration = 0; iteration < 5; ++iteration) {
    y = x;
    CholeskySolve(l, m, y.data());
    double norm = 0.0;
    for (double value : y) norm += std::abs(value);
    if (iteration > 0 && norm <= estimate) break;
    estimate = norm;
    for (int i = 0; i < m; ++i) z[i] = y[i] >= 0.0 ? 1.0 : -1.0;
    CholeskySolve(l, m, z.data());
    int best = 0;
    for (int i = 1; i < m; ++i)
      if (std::abs(z[i]) > std::abs(z[best])) best = i;
    double zx = 0.0;
    for (int i = 0; i < m; ++i) zx += z[i] * x[i];
    if (std::abs(z[best]) <= zx) break;
    std::fill(x.begin(), x.end(), 0.0);
    x[best] = 1.0;
  }
  return estimate;
}

// Eigen-decomposition of a symmetric 3x3 matrix by cyclic Jacobi rotations: a = V diag(e) V^T,
// columns of v are the eigenvectors.
void SymmetricEigen3(double a[3][3], double e[3], double v[3][3]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v[i][j] = i == j ? 1.0 : 0.0;
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-32 * diag || off == 0.0) break;
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t =
            (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {  // a <- a J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // a <- J^T a
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  for (int i = 0; i < 3; ++i) e[i] = a[i][i];
}

// Scratch matrices kept between fits on the same thread: a fresh n x n allocation per stroke
// costs more in page faults than the factorization itself.
struct Workspace {
  std::vector<double> kernel;  // A, then Q^T A Q
  std::vector<double> factor;  // Cholesky factor of the reduced system
};
Workspace& ThreadWorkspace() {
  thread_local Workspace workspace;
  return workspace;
}

struct CellKey {
  int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  size_t operator()(const CellKey& k) const {
    return static_cast<size_t>(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL);
  }
};
CellKey CellOf(const glm::dvec3& p, double cell) {
  return {static_cast<int64_t>(std::floor(p.x / cell)),
          static_cast<int64_t>(std::floor(p.y / cell)),
          static_cast<int64_t>(std::floor(p.z / cell))};
}

void Normalize(const std::vector<glm::dvec3>& points, glm::dvec3& origin, double& scale) {
  origin = glm::dvec3(0.0);
  for (const glm::dvec3& p : points) origin += p;
  if (!points.empty()) origin /= static_cast<double>(points.size());
  scale = 0.0;
  for (const glm::dvec3& p : points) scale = std::max(scale, glm::length(p - origin));
  if (!(scale > 0.0) || !std::isfinite(scale)) scale = 1.0;
}

std::string Join(const std::vector<std::string>& parts) {
  if (parts.empty()) return "none";
  std::string joined;
  for (const std::string& part : parts) joined += (joined.empty() ? "" : "; ") + part;
  return joined;
}

}  // namespace

RbfInterpolant RbfInterpolant::Fit(const std::vector<glm::dvec3>& inputPoints,
                                   const std::vector<double>& inputValues, int channels,
                                   const RbfOptions& options, RbfFitReport* reportOut) {
  const auto start = Clock::now();
  RbfFitReport report;
  std::vector<std::string> notes;
  RbfInterpolant rbf;
  rbf.channels_ = std::max(channels, 1);
  const int nc = rbf.channels_;
  rbf.polynomial_.assign(4 * nc, 0.0);

  // 1. Finite constraints only.
  const size_t given = std::min(inputPoints.size(), inputValues.size() / nc);
  report.inputConstraints = static_cast<int>(given);
  std::vector<glm::dvec3> points;
  std::vector<double> values;
  for (size_t i = 0; i < given; ++i) {
    bool finite = std::isfinite(inputPoints[i].x) && std::isfinite(inputPoints[i].y) &&
                  std::isfinite(inputPoints[i].z);
    for (int c = 0; c < nc; ++c) finite = finite && std::isfinite(inputValues[i * nc + c]);
    if (!finite) {
      ++report.rejectedNonFinite;
      continue;
    }
    points.push_back(inputPoints[i]);
    values.insert(values.end(), inputValues.begin() + i * nc, inputValues.begin() + (i + 1) * nc);
  }
  if (report.rejectedNonFinite > 0)
    notes.push_back("ignored " + std::to_string(report.rejectedNonFinite) + " non-finite");

  // 2. Normalize, then merge coincident points (values averaged).
  glm::dvec3 origin;
  double scale;
  Normalize(points, origin, scale);
  for (glm::dvec3& p : points) p = (p - origin) / scale;
  {
    // Sweep along an oblique axis (so planar or axis-aligned sets still spread out along it):
    // only points within the tolerance along it can coincide.
    const double tolerance = std::max(options.mergeDistance, 1e-12);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(1.0, 1.618034, 2.414214));
    std::vector<double> key(points.size());
    std::vector<int> order(points.size());
    for (size_t i = 0; i < order.size(); ++i) {
      order[i] = static_cast<int>(i);
      key[i] = glm::dot(points[i], axis);
    }
    std::sort(order.begin(), order.end(), [&](int i, int j) { return key[i] < key[j]; });
    std::vector<int> mergedInto(points.size(), -1);
    std::vector<int> counts(points.size(), 1);
    for (size_t a = 0; a < order.size(); ++a) {
      const int i = order[a];
      if (mergedInto[i] >= 0) continue;
      for (size_t b = a + 1; b < order.size() && key[order[b]] - key[i] <= tolerance; ++b) {
        const int j = order[b];
        if (mergedInto[j] >= 0 || glm::length(points[j] - points[i]) > tolerance) continue;
        mergedInto[j] = i;
        ++counts[i];
        for (int c = 0; c < nc; ++c)
          values[static_cast<size_t>(i) * nc + c] += values[static_cast<size_t>(j) * nc + c];
        ++report.mergedDuplicates;
      }
    }
    if (report.mergedDuplicates > 0) {
      std::vector<glm::dvec3> kept;
      std::vector<double> averaged;
      for (size_t i = 0; i < points.size(); ++i) {
        if (mergedInto[i] >= 0) continue;
        kept.push_back(points[i]);
        for (int c = 0; c < nc; ++c) averaged.push_back(values[i * nc + c] / counts[i]);
      }
      points = std::move(kept);
      values = std::move(averaged);
    }
  }
  if (report.mergedDuplicates > 0)
    notes.push_back("merged " + std::to_string(report.mergedDuplicates) + " coincident");

  // 3. Thin to maxCenters: one point per grid cell, the one nearest the cell's centre.
  const int maxCenters = std::max(options.maxCenters, 1);
  if (static_cast<int>(points.size()) > maxCenters) {
    double cell = 2.0 / std::sqrt(static_cast<double>(maxCenters));
    std::unordered_map<CellKey, int, CellHash> pick;
    for (int attempt = 0; attempt < 200; ++attempt, cell *= 1.15) {
      pick.clear();
      for (size_t i = 0; i < points.size(); ++i) {
        const CellKey key = CellOf(points[i], cell);
        const glm::dvec3 middle = (glm::dvec3(key.x, key.y, key.z) + 0.5) * cell;
        auto [it, inserted] = pick.emplace(key, static_cast<int>(i));
        if (!inserted && glm::length(points[i] - middle) < glm::length(points[it->second] - middle))
          it->second = static_cast<int>(i);
      }
      if (static_cast<int>(pick.size()) <= maxCenters) break;
    }
    std::vector<int> chosen;
    for (const auto& entry : pick) chosen.push_back(entry.second);
    std::sort(chosen.begin(), chosen.end());
    std::vector<glm::dvec3> keptPoints;
    std::vector<double> keptValues;
    for (int i : chosen) {
      keptPoints.push_back(points[i]);
      keptValues.insert(keptValues.end(), values.begin() + i * nc, values.begin() + (i + 1) * nc);
    }
    report.thinnedAway = static_cast<int>(points.size() - chosen.size());
    notes.push_back("thinned " + std::to_string(points.size()) + " to " +
                    std::to_string(chosen.size()) + " centers");
    points = std::move(keptPoints);
    values = std::move(keptValues);
  }

  // Re-centre on the final set so the constant column is orthogonal to the linear ones.
  {
    glm::dvec3 shift;
    double rescale;
    Normalize(points, shift, rescale);
    for (glm::dvec3& p : points) p = (p - shift) / rescale;
    origin += shift * scale;
    scale *= rescale;
  }
  rbf.origin_ = origin;
  rbf.scale_ = scale;
  const int n = static_cast<int>(points.size());
  report.centers = n;

  if (n == 0) {
    report.solveMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    report.stabilization = Join(notes);
    if (reportOut) *reportOut = report;
    return rbf;  // no constraints: f = 0
  }

  // 4. Polynomial block: the constant plus the principal directions the points span.
  double scatter[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (const glm::dvec3& p : points)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) scatter[i][j] += p[i] * p[j];
  double eigenvalues[3], eigenvectors[3][3];
  SymmetricEigen3(scatter, eigenvalues, eigenvectors);
  const double largest = std::max({eigenvalues[0], eigenvalues[1], eigenvalues[2], 0.0});
  std::vector<glm::dvec3> directions;
  for (int k = 0; k < 3; ++k) {
    // Singular values of the linear columns are sqrt(eigenvalue).
    if (eigenvalues[k] > 0.0 && largest > 0.0 &&
        std::sqrt(eigenvalues[k] / largest) > options.rankTolerance)
      directions.push_back({eigenvectors[0][k], eigenvectors[1][k], eigenvectors[2][k]});
  }
  int r = 1 + static_cast<int>(directions.size());
  if (r > n) {  // cannot happen for distinct points; kept as a guard
    directions.resize(n - 1);
    r = n;
  }
  report.polynomialRank = r;
  if (r < 4)
    notes.push_back("dropped " + std::to_string(4 - r) + " polynomial term" + (r < 3 ? "s" : "") +
                    (r == 3   ? " (points coplanar)"
                     : r == 2 ? " (points collinear)"
                              : " (one point)"));

  // 5. Householder QR of the n x r polynomial block P.
  std::vector<double> p(static_cast<size_t>(n) * r);  // column-major
  for (int i = 0; i < n; ++i) {
    p[i] = 1.0;
    for (int k = 1; k < r; ++k)
      p[static_cast<size_t>(k) * n + i] = glm::dot(points[i], directions[k - 1]);
  }
  std::vector<std::vector<double>> reflectors(r, std::vector<double>(n, 0.0));
  std::vector<double> tau(r, 0.0), rDiag(r, 0.0);
  std::vector<double> rUpper(static_cast<size_t>(r) * r, 0.0);  // row-major R
  for (int j = 0; j < r; ++j) {
    double* column = p.data() + static_cast<size_t>(j) * n;
    double norm = 0.0;
    for (int i = j; i < n; ++i) norm += column[i] * column[i];
    norm = std::sqrt(norm);
    const double alpha = column[j] >= 0.0 ? -norm : norm;
    std::vector<double>& v = reflectors[j];
    for (int i = j; i < n; ++i) v[i] = column[i];
    v[j] -= alpha;
    double vv = 0.0;
    for (int i = j; i < n; ++i) vv += v[i] * v[i];
    tau[j] = vv > 0.0 ? 2.0 / vv : 0.0;
    for (int k = j; k < r; ++k) {
      double* target = p.data() + static_cast<size_t>(k) * n;
      double s = 0.0;
      for (int i = j; i < n; ++i) s += v[i] * target[i];
      s *= tau[j];
      for (int i = j; i < n; ++i) target[i] -= s * v[i];
    }
    for (int k = j; k < r; ++k)
      rUpper[static_cast<size_t>(j) * r + k] = p[static_cast<size_t>(k) * n + j];
  }
  auto applyQt = [&](double* y) {  // y <- Q^T y
    for (int j = 0; j < r; ++j) {
      const std::vector<double>& v = reflectors[j];
      double s = 0.0;
      for (int i = j; i < n; ++i) s += v[i] * y[i];
      s *= tau[j];
      for (int i = j; i < n; ++i) y[i] -= s * v[i];
    }
  };

  // 6. B = Q^T A Q with A_ij = |x_i - x_j|, one symmetric two-sided reflector at a time.
  Workspace& workspace = ThreadWorkspace();
  std::vector<double>& a = workspace.kernel;
  a.resize(static_cast<size_t>(n) * n);
  std::vector<double> xs(n), ys(n), zs(n);
  for (int i = 0; i < n; ++i) {
    xs[i] = points[i].x;
    ys[i] = points[i].y;
    zs[i] = points[i].z;
  }
  for (int i = 0; i < n; ++i)
    DistanceRow(points[i], xs.data(), ys.data(), zs.data(), n,
                a.data() + static_cast<size_t>(i) * n);
  std::vector<double> u(n), z(n);
  for (int j = 0; j < r; ++j) {
    const std::vector<double>& v = reflectors[j];
    double vu = 0.0;
    for (int i = 0; i < n; ++i) {
      u[i] = Dot(a.data() + static_cast<size_t>(i) * n + j, v.data() + j, n - j);
      vu += v[i] * u[i];
    }
    for (int i = 0; i < n; ++i) z[i] = tau[j] * u[i] - 0.5 * tau[j] * tau[j] * vu * v[i];
    for (int i = 0; i < n; ++i)
      SubtractTwo(a.data() + static_cast<size_t>(i) * n, v[i], z.data(), z[i], v.data(), n);
  }
  std::vector<double> g(values.size());  // g = Q^T f, per channel (column-major n x nc)
  for (int c = 0; c < nc; ++c) {
    double* column = g.data() + static_cast<size_t>(c) * n;
    for (int i = 0; i < n; ++i) column[i] = values[static_cast<size_t>(i) * nc + c];
    applyQt(column);
  }

  // 7. Kernel system on the null space: K = -B22 is positive definite; K gamma = -g2.
  const int m = n - r;
  std::vector<double> gamma(static_cast<size_t>(m) * nc, 0.0);
  bool kernelSolved = m == 0;
  if (m > 0) {
    const double* block = a.data() + static_cast<size_t>(r) * n + r;  // B22, row stride n
    double norm1 = 0.0;
    for (int i = 0; i < m; ++i) {
      double rowSum = 0.0;
      for (int j = 0; j < m; ++j) rowSum += std::abs(block[static_cast<size_t>(i) * n + j]);
      norm1 = std::max(norm1, rowSum);  // symmetric: row sums are column sums
    }
    std::vector<double>& l = workspace.factor;
    l.resize(static_cast<size_t>(m) * m);
    double shift = 0.0;
    for (int attempt = 0; attempt < 6 && !kernelSolved; ++attempt) {
      if (Cholesky(block, n, -1.0, m, shift, l.data())) {
        const double condition = (norm1 + shift) * InverseNormEstimate(l.data(), m);
        report.conditionEstimate = condition;
        if (std::isfinite(condition) && condition <= options.maxCondition) {
          kernelSolved = true;
          break;
        }
      }
      shift = shift == 0.0 ? norm1 / options.maxCondition : shift * 100.0;
    }
    if (kernelSolved) {
      report.regularization = shift / std::max(norm1, 1e-300);
      if (shift > 0.0) {
        char text[96];
        std::snprintf(text, sizeof text, "regularized (diagonal shift %.2g of the system norm)",
                      report.regularization);
        notes.push_back(text);
      }
      for (int c = 0; c < nc; ++c) {
        double* column = gamma.data() + static_cast<size_t>(c) * m;
        for (int i = 0; i < m; ++i) column[i] = -g[static_cast<size_t>(c) * n + r + i];
        CholeskySolve(workspace.factor.data(), m, column);
      }
    } else {
      notes.push_back("kernel system singular: polynomial least-squares fit only");
      std::fill(gamma.begin(), gamma.end(), 0.0);
    }
  }

  // 8. Weights w = Q [0; gamma]; polynomial R d = g1 - B12 gamma.
  rbf.centers_ = points;
  rbf.weights_.assign(static_cast<size_t>(n) * nc, 0.0);
  for (int c = 0; c < nc; ++c) {
    std::vector<double> w(n, 0.0);
    for (int i = 0; i < m; ++i) w[r + i] = gamma[static_cast<size_t>(c) * m + i];
    for (int j = r - 1; j >= 0; --j) {  // w <- Q w = H_0 ... H_{r-1} w
      const std::vector<double>& v = reflectors[j];
      double s = 0.0;
      for (int i = j; i < n; ++i) s += v[i] * w[i];
      s *= tau[j];
      for (int i = j; i < n; ++i) w[i] -= s * v[i];
    }
    for (int i = 0; i < n; ++i) rbf.weights_[static_cast<size_t>(i) * nc + c] = w[i];

    std::vector<double> d(r);
    for (int i = 0; i < r; ++i) {
      double s = g[static_cast<size_t>(c) * n + i];
      for (int j = 0; j < m; ++j)
        s -= a[static_cast<size_t>(i) * n + r + j] * gamma[static_cast<size_t>(c) * m + j];
      d[i] = s;
    }
    for (int i = r - 1; i >= 0; --i) {
      for (int j = i + 1; j < r; ++j) d[i] -= rUpper[static_cast<size_t>(i) * r + j] * d[j];
      const double diagonal = rUpper[static_cast<size_t>(i) * r + i];
      d[i] = diagonal != 0.0 ? d[i] / diagonal : 0.0;
    }
    glm::dvec3 linear(0.0);
    for (int k = 1; k < r; ++k) linear += d[k] * directions[k - 1];
    rbf.polynomial_[0 * nc + c] = d[0];
    rbf.polynomial_[1 * nc + c] = linear.x;
    rbf.polynomial_[2 * nc + c] = linear.y;
    rbf.polynomial_[3 * nc + c] = linear.z;
  }
  (void)kernelSolved;

  // Single-precision copy of channel 0 for EvaluateMany, padded to a multiple of 8.
  const size_t padded = (static_cast<size_t>(n) + 7) / 8 * 8;
  rbf.packedX_.assign(padded, 0.0f);
  rbf.packedY_.assign(padded, 0.0f);
  rbf.packedZ_.assign(padded, 0.0f);
  rbf.packedW_.assign(padded, 0.0f);
  for (int i = 0; i < n; ++i) {
    rbf.packedX_[i] = static_cast<float>(points[i].x);
    rbf.packedY_[i] = static_cast<float>(points[i].y);
    rbf.packedZ_[i] = static_cast<float>(points[i].z);
    rbf.packedW_[i] = static_cast<float>(rbf.weights_[static_cast<size_t>(i) * nc]);
  }

  std::vector<double> row(n), w0(n);
  for (int i = 0; i < n; ++i) w0[i] = rbf.weights_[static_cast<size_t>(i) * nc];
  for (int i = 0; i < n; ++i) {
    DistanceRow(points[i], xs.data(), ys.data(), zs.data(), n, row.data());
    const double value = rbf.polynomial_[0] + rbf.polynomial_[nc] * points[i].x +
                         rbf.polynomial_[2 * nc] * points[i].y +
                         rbf.polynomial_[3 * nc] * points[i].z + Dot(w0.data(), row.data(), n);
    report.maxResidual = std::max(report.maxResidual, std::abs(value - values[i * nc]));
  }
  report.stabilization = Join(notes);
  report.solveMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  if (reportOut) *reportOut = report;
  return rbf;
}

void RbfInterpolant::Evaluate(const glm::dvec3& x, double* out) const {
  const glm::dvec3 q = (x - origin_) / scale_;
  if (channels_ == 1) {  // the common case, without the channel loop
    double value =
        polynomial_[0] + polynomial_[1] * q.x + polynomial_[2] * q.y + polynomial_[3] * q.z;
    for (size_t i = 0; i < centers_.size(); ++i)
      value += weights_[i] * glm::length(q - centers_[i]);
    out[0] = std::isfinite(value) ? value : 0.0;
    return;
  }
  for (int c = 0; c < channels_; ++c)
    out[c] = polynomial_[c] + polynomial_[channels_ + c] * q.x +
             polynomial_[2 * channels_ + c] * q.y + polynomial_[3 * channels_ + c] * q.z;
  for (size_t i = 0; i < centers_.size(); ++i) {
    const double phi = glm::length(q - centers_[i]);  // Eq. 4.7 with phi(r) = |r|
    for (int c = 0; c < channels_; ++c) out[c] += weights_[i * channels_ + c] * phi;
  }
  for (int c = 0; c < channels_; ++c)
    if (!std::isfinite(out[c])) out[c] = 0.0;
}

double RbfInterpolant::Evaluate(const glm::dvec3& x) const {
  if (channels_ == 1) {
    double out;
    Evaluate(x, &out);
    return out;
  }
  std::vector<double> out(channels_);
  Evaluate(x, out.data());
  return out[0];
}

void RbfInterpolant::EvaluateMany(const glm::dvec3* xs, size_t count, double* out) const {
  const size_t padded = packedW_.size();
  for (size_t v = 0; v < count; ++v) {
    const glm::dvec3 q = (xs[v] - origin_) / scale_;
    double value = polynomial_[0] + polynomial_[channels_] * q.x +
                   polynomial_[2 * channels_] * q.y + polynomial_[3 * channels_] * q.z;
    const float qx = static_cast<float>(q.x), qy = static_cast<float>(q.y),
                qz = static_cast<float>(q.z);
    size_t i = 0;
#if defined(__SSE2__)
    const __m128 px = _mm_set1_ps(qx), py = _mm_set1_ps(qy), pz = _mm_set1_ps(qz);
    __m128 sum0 = _mm_setzero_ps(), sum1 = _mm_setzero_ps();
    for (; i < padded; i += 8) {
      __m128 dx = _mm_sub_ps(_mm_loadu_ps(&packedX_[i]), px);
      __m128 dy = _mm_sub_ps(_mm_loadu_ps(&packedY_[i]), py);
      __m128 dz = _mm_sub_ps(_mm_loadu_ps(&packedZ_[i]), pz);
      __m128 r0 = _mm_sqrt_ps(
          _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz)));
      sum0 = _mm_add_ps(sum0, _mm_mul_ps(_mm_loadu_ps(&packedW_[i]), r0));
      dx = _mm_sub_ps(_mm_loadu_ps(&packedX_[i + 4]), px);
      dy = _mm_sub_ps(_mm_loadu_ps(&packedY_[i + 4]), py);
      dz = _mm_sub_ps(_mm_loadu_ps(&packedZ_[i + 4]), pz);
      __m128 r1 = _mm_sqrt_ps(
          _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz)));
      sum1 = _mm_add_ps(sum1, _mm_mul_ps(_mm_loadu_ps(&packedW_[i + 4]), r1));
    }
    float lanes[4];
    _mm_storeu_ps(lanes, _mm_add_ps(sum0, sum1));
    value += static_cast<double>(lanes[0]) + lanes[1] + lanes[2] + lanes[3];
#endif
    for (; i < padded; ++i) {
      const float dx = packedX_[i] - qx, dy = packedY_[i] - qy, dz = packedZ_[i] - qz;
      value += static_cast<double>(packedW_[i] * std::sqrt(dx * dx + dy * dy + dz * dz));
    }
    out[v] = std::isfinite(value) ? value : 0.0;
  }
}

}  // namespace hds
