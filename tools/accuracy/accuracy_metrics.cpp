#include "tools/accuracy/accuracy_metrics.h"

#include <algorithm>
#include <cmath>

#include "delegate/mesh_refiner.h"
#include "shading/glsl_cpp.h"

namespace hds {

LimitDistance LimitSurfaceDistance(const MeshRefiner& refiner, const std::vector<float>& coarse) {
  LimitDistance out;
  if (!refiner.IsBuilt() || coarse.empty()) return out;
  std::vector<float> refined, limit;
  refiner.RefineVertex(coarse.data(), 3, &refined);
  refiner.LimitPositions(coarse.data(), &limit);
  const size_t n = std::min(refined.size(), limit.size()) / 3;
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    const double dx = refined[3 * i] - limit[3 * i], dy = refined[3 * i + 1] - limit[3 * i + 1],
                 dz = refined[3 * i + 2] - limit[3 * i + 2];
    const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
    sum += d;
    out.max = std::max(out.max, d);
  }
  out.vertices = n;
  out.mean = n ? sum / double(n) : 0.0;
  return out;
}

LimitDistance NearestPointDistance(const std::vector<float>& points,
                                   const std::vector<float>& reference) {
  LimitDistance out;
  const size_t n = points.size() / 3, m = reference.size() / 3;
  if (!n || !m) return out;
  // A uniform grid over the reference points, about one point per cell; the search grows ring
  // by ring until the nearest found is closer than any cell not yet visited.
  glm::dvec3 lo(1e300), hi(-1e300);
  for (size_t i = 0; i < m; ++i) {
    const glm::dvec3 p(reference[3 * i], reference[3 * i + 1], reference[3 * i + 2]);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-12});
  const int cells = std::clamp(int(std::cbrt(double(m))), 1, 256);
  const double cell = extent / cells + 1e-12;
  auto key = [&](const glm::dvec3& p) {
    return glm::ivec3(
        glm::clamp(glm::floor((p - lo) / cell), glm::dvec3(0), glm::dvec3(cells - 1)));
  };
  std::vector<std::vector<size_t>> grid(size_t(cells) * cells * cells);
  auto slot = [&](glm::ivec3 k) { return (size_t(k.z) * cells + k.y) * cells + k.x; };
  for (size_t i = 0; i < m; ++i)
    grid[slot(key({reference[3 * i], reference[3 * i + 1], reference[3 * i + 2]}))].push_back(i);
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec3 p(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    const glm::ivec3 c = key(p);
    double best = 1e300;
    for (int r = 0; r < cells; ++r) {
      for (int z = std::max(0, c.z - r); z <= std::min(cells - 1, c.z + r); ++z)
        for (int y = std::max(0, c.y - r); y <= std::min(cells - 1, c.y + r); ++y)
          for (int x = std::max(0, c.x - r); x <= std::min(cells - 1, c.x + r); ++x) {
            if (std::max({std::abs(x - c.x), std::abs(y - c.y), std::abs(z - c.z)}) != r)
              continue;  // the shell of ring r only
            for (size_t j : grid[slot({x, y, z})]) {
              const glm::dvec3 q(reference[3 * j], reference[3 * j + 1], reference[3 * j + 2]);
              best = std::min(best, glm::length(p - q));
            }
          }
      if (best <= r * cell) break;  // cells of later rings are at least r * cell away
    }
    sum += best;
    out.max = std::max(out.max, best);
  }
  out.vertices = n;
  out.mean = sum / double(n);
  return out;
}

size_t CoveragePerimeter(const std::vector<uint8_t>& mask, int width, int height) {
  auto at = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < width && y < height && mask[size_t(y) * width + x] != 0;
  };
  size_t edges = 0;
  // Each pixel's left and top pair, plus the pairs across the right and bottom borders.
  for (int y = 0; y <= height; ++y)
    for (int x = 0; x <= width; ++x) {
      if (y < height && at(x, y) != at(x - 1, y)) ++edges;
      if (x < width && at(x, y) != at(x, y - 1)) ++edges;
    }
  return edges;
}

double SilhouetteErrorPixels(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                             int width, int height, size_t* differing) {
  size_t diff = 0;
  const size_t n = size_t(width) * height;
  for (size_t i = 0; i < n; ++i) diff += (a[i] != 0) != (b[i] != 0);
  if (differing) *differing = diff;
  const double perimeter =
      0.5 * double(CoveragePerimeter(a, width, height) + CoveragePerimeter(b, width, height));
  return perimeter > 0 ? double(diff) / perimeter : 0.0;
}

double TerminatorErrorPixels(const std::vector<uint8_t>& litA, const std::vector<uint8_t>& litB,
                             const std::vector<uint8_t>& coveredA,
                             const std::vector<uint8_t>& coveredB, int width, int height,
                             size_t* differing) {
  auto in = [&](int x, int y) {
    const size_t i = size_t(y) * width + x;
    return coveredA[i] != 0 && coveredB[i] != 0;
  };
  size_t diff = 0, lengthA = 0, lengthB = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      if (!in(x, y)) continue;
      const size_t p = size_t(y) * width + x;
      diff += (litA[p] != 0) != (litB[p] != 0);
      // The pairs with the right and lower neighbour, each counted once.
      for (const auto& [qx, qy] : {std::pair<int, int>{x + 1, y}, {x, y + 1}}) {
        if (qx >= width || qy >= height || !in(qx, qy)) continue;
        const size_t q = size_t(qy) * width + qx;
        lengthA += (litA[p] != 0) != (litA[q] != 0);
        lengthB += (litB[p] != 0) != (litB[q] != 0);
      }
    }
  if (differing) *differing = diff;
  const double length = 0.5 * double(lengthA + lengthB);
  return length > 0 ? double(diff) / length : 0.0;
}

std::vector<float> ToDisplay(const std::vector<float>& linearRgba) {
  std::vector<float> out(linearRgba.size());
  for (size_t i = 0; i < linearRgba.size(); ++i) {
    float v = std::clamp(linearRgba[i], 0.0f, 1.0f);
    if (i % 4 != 3) v = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    out[i] = v;
  }
  return out;
}

ColorError CompareColor(const std::vector<float>& test, const std::vector<float>& ref, int width,
                        int height) {
  ColorError e;
  const float step = 1.0f / 255.0f;
  auto differs = [&](const std::vector<float>& img, size_t p, size_t q) {
    for (int c = 0; c < 3; ++c)
      if (std::fabs(img[4 * p + c] - img[4 * q + c]) > step) return true;
    return false;
  };
  double sumAll = 0, sumBoundary = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const size_t p = size_t(y) * width + x;
      double pixel = 0;
      bool over = false;
      for (int c = 0; c < 3; ++c) {
        const double d = std::fabs(double(test[4 * p + c]) - ref[4 * p + c]);
        pixel += d / 3.0;
        e.maxAbs = std::max(e.maxAbs, d);
        over = over || d > step;
      }
      e.pixelsOver1of255 += over;
      sumAll += pixel;
      bool boundary = false;
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4 && !boundary; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= width || ny[k] >= height) continue;
        const size_t q = size_t(ny[k]) * width + nx[k];
        boundary = differs(ref, p, q) || differs(test, p, q);
      }
      if (boundary) {
        ++e.boundaryPixels;
        sumBoundary += pixel;
      }
    }
  const size_t n = size_t(width) * height;
  e.meanAbs = n ? sumAll / double(n) : 0.0;
  e.meanAbsBoundary = e.boundaryPixels ? sumBoundary / double(e.boundaryPixels) : 0.0;
  return e;
}

double SurfaceMeanAbs(const std::vector<float>& test, const std::vector<float>& ref,
                      const std::vector<float>& id, int width, int height, size_t* pixels) {
  double sum = 0;
  size_t count = 0;
  for (int y = 1; y + 1 < height; ++y)
    for (int x = 1; x + 1 < width; ++x) {
      const size_t p = size_t(y) * width + x;
      bool inside = id[p] > 0.0f;
      for (int j = -1; j <= 1 && inside; ++j)
        for (int i = -1; i <= 1 && inside; ++i) inside = id[p + j * width + i] == id[p];
      if (!inside) continue;
      for (int c = 0; c < 3; ++c) sum += std::fabs(double(test[4 * p + c]) - ref[4 * p + c]) / 3.0;
      ++count;
    }
  if (pixels) *pixels = count;
  return count ? sum / double(count) : 0.0;
}

std::vector<float> BruteForceSeedDistance(const std::vector<uint8_t>& seeds, int width, int height,
                                          float cap) {
  std::vector<float> out(size_t(width) * height, cap);
  const int r = int(std::ceil(cap));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float best = cap * cap;
      for (int j = std::max(0, y - r); j <= std::min(height - 1, y + r); ++j)
        for (int i = std::max(0, x - r); i <= std::min(width - 1, x + r); ++i)
          if (seeds[size_t(j) * width + i]) {
            const float d2 = float((i - x) * (i - x) + (j - y) * (j - y));
            best = std::min(best, d2);
          }
      out[size_t(y) * width + x] = std::sqrt(best);
    }
  return out;
}

std::vector<float> BruteForceSparseLimit(const EdgeGBuffer& g, float widthPixels,
                                         float depthThreshold, float normalThresholdDegrees,
                                         bool materialId) {
  const float none = widthPixels + 1.0f;
  std::vector<float> out(size_t(g.width) * g.height, none);
  sl::EdgeThresholds t;
  t.depth = depthThreshold;
  t.normalAngle = glm::radians(normalThresholdDegrees);
  t.materialId = materialId;
  const int r = int(std::floor(widthPixels));
  auto material = [&](size_t i) { return g.id[i] > 0 ? g.id[i] : -1.0f; };
  auto depth = [&](size_t i) { return g.depth[i] > 0 ? g.depth[i] : 1.0e30f; };
  auto normal = [&](size_t i) {
    return glm::vec3(g.normal[3 * i], g.normal[3 * i + 1], g.normal[3 * i + 2]);
  };
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const size_t p = size_t(y) * g.width + x;
      if (material(p) < 0) continue;  // the sparse pass takes no samples on the background
      float best = none;
      for (int j = std::max(0, y - r); j <= std::min(g.height - 1, y + r); ++j)
        for (int i = std::max(0, x - r); i <= std::min(g.width - 1, x + r); ++i) {
          const float d = std::sqrt(float((i - x) * (i - x) + (j - y) * (j - y)));
          if (d == 0 || d > widthPixels || d >= best) continue;
          const size_t q = size_t(j) * g.width + i;
          if (sl::hdsIsDissimilar(sl::hdsPropertyDistance(depth(p), normal(p), material(p),
                                                          depth(q), normal(q), material(q), t)))
            best = d;
        }
      out[p] = best;
    }
  return out;
}

FieldError EdgeIntensityError(const std::vector<float>& testDistance,
                              const std::vector<float>& refDistance, float widthPixels,
                              const std::vector<uint8_t>* mask) {
  FieldError e;
  double sum = 0, bias = 0;
  for (size_t i = 0; i < std::min(testDistance.size(), refDistance.size()); ++i) {
    if (mask && (i >= mask->size() || !(*mask)[i])) continue;
    const float a = sl::hdsEdgeIntensity(testDistance[i], widthPixels);
    const float b = sl::hdsEdgeIntensity(refDistance[i], widthPixels);
    if (a <= 0 && b <= 0) continue;
    const double d = std::fabs(double(a) - b);
    ++e.bandPixels;
    sum += d;
    bias += double(testDistance[i]) - refDistance[i];
    e.max = std::max(e.max, d);
  }
  e.meanBand = e.bandPixels ? sum / double(e.bandPixels) : 0.0;
  e.meanDistanceBias = e.bandPixels ? bias / double(e.bandPixels) : 0.0;
  return e;
}

size_t ToneSideDifferences(const std::vector<float>& brightness, const std::vector<float>& a,
                           const std::vector<float>& b, double threshold) {
  size_t n = 0;
  for (size_t v = 0; v < std::min({brightness.size(), a.size(), b.size()}); ++v)
    n += (double(brightness[v]) + a[v] >= threshold) != (double(brightness[v]) + b[v] >= threshold);
  return n;
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t m = values.size() / 2;
  return values.size() % 2 ? values[m] : 0.5 * (values[m - 1] + values[m]);
}

}  // namespace hds
