#include "shading/brushes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/geometric.hpp>

#include "shading/surface_distance.h"

namespace hds {
namespace {

using Clock = std::chrono::steady_clock;

double MillisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The "smooth-step" cubic falloff of the intensity brush (4.5.4): 1 on the centerline, 0 at
// the radius and beyond.
double Falloff(double distance, double radius) {
  const double s = std::clamp(distance / radius, 0.0, 1.0);
  return 1.0 - s * s * (3.0 - 2.0 * s);
}

bool IsLit(double term, double threshold) { return term >= threshold; }  // Eq. 4.1

std::string Validate(const OffsetMesh& mesh, const std::vector<float>& brightness,
                     const std::vector<float>& offsets, const std::vector<glm::dvec3>& centerline,
                     const BrushSettings& settings) {
  const size_t n = mesh.VertexCount();
  if (brightness.size() != n)
    return "expected one brightness value per vertex (" + std::to_string(n) + "), got " +
           std::to_string(brightness.size());
  if (offsets.size() != n)
    return "expected one offset per vertex (" + std::to_string(n) + "), got " +
           std::to_string(offsets.size());
  for (size_t v = 0; v < n; ++v)
    if (!std::isfinite(brightness[v]) || !std::isfinite(offsets[v]))
      return "vertex " + std::to_string(v) + ": brightness and offset must be finite";
  if (centerline.empty()) return "the stroke centerline has no points";
  for (const glm::dvec3& p : centerline)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return "the stroke centerline has a non-finite point";
  if (!(settings.radius > 0.0) || !std::isfinite(settings.radius))
    return "radius must be a positive number";
  if (settings.brush == BrushKind::Boundary) {
    if (!(settings.bandWidth >= 0.0) || !std::isfinite(settings.bandWidth))
      return "bandWidth must be a number >= 0";
    if (!std::isfinite(settings.threshold)) return "threshold must be finite";
  }
  if (!std::isfinite(settings.magnitude)) return "magnitude must be finite";
  return "";
}

// Boundary brush, Eq. 4.4-4.7. The RBF is fitted to the change o_{k+1} - o_k: at the boundary
// points of Eq. 4.5 that is d0 - (L.N + o_k), elsewhere on the constraints 0. With o_0 = 0 this
// is the thesis's f = o_1; for later strokes it keeps o_k's detail inside D.
std::vector<float> BoundaryBrush(const OffsetMesh& mesh, const std::vector<float>& brightness,
                                 const std::vector<float>& offsets,
                                 const std::vector<glm::dvec3>& centerline,
                                 const BrushSettings& settings, PaintReport& report) {
  const double d0 = settings.threshold;
  const double radiusC = settings.radius;
  const double radiusD = settings.radius + settings.bandWidth;
  const bool light = settings.mode == PaintMode::Light;
  const std::vector<glm::dvec3>& positions = mesh.Positions();

  auto startDistance = Clock::now();
  const SurfaceDistanceField field = ComputeSurfaceDistance(mesh, centerline, radiusD);
  report.distanceMs = MillisecondsSince(startDistance);
  const std::vector<double>& distance = field.distance;
  auto inC = [&](int v) { return distance[v] <= radiusC; };
  auto inD = [&](int v) { return distance[v] <= radiusD; };
  auto termK = [&](int v) { return double(brightness[v]) + double(offsets[v]); };

  std::vector<int> regionD;
  std::vector<glm::dvec3> regionPositions;
  for (int v : field.reached)
    if (inD(v)) {
      regionD.push_back(v);
      regionPositions.push_back(positions[v]);
      report.verticesInC += inC(v) ? 1 : 0;
    }
  report.verticesInD = static_cast<int>(regionD.size());
  std::vector<float> result = offsets;
  if (regionD.empty()) return result;

  // Constraint points on mesh edges, by linear interpolation along the edge (4.5.3); with
  // constraintStride N only every Nth crossing of each kind is kept.
  std::vector<glm::dvec3> points;
  std::vector<double> values;
  const int stride = std::max(1, settings.constraintStride);
  int crossings[3] = {0, 0, 0};  // dC, dD, the band's light/dark boundary
  auto keep = [&](int kind) { return crossings[kind]++ % stride == 0; };
  for (const OffsetMesh::Edge& e : mesh.Edges()) {
    const double da = distance[e.a], db = distance[e.b];
    if (!std::isfinite(da) || !std::isfinite(db)) continue;
    const double ga = termK(e.a), gb = termK(e.b);
    auto along = [&](double s) { return positions[e.a] + s * (positions[e.b] - positions[e.a]); };
    // dC: the painted region's boundary; light mode uses dC - B_k, dark mode dC n B_k.
    if (inC(e.a) != inC(e.b)) {
      const double s = (radiusC - da) / (db - da);
      const double g = ga + s * (gb - ga);
      if (IsLit(g, d0) != light && keep(0)) {
        points.push_back(along(s));
        values.push_back(d0 - g);  // Eq. 4.5: L.N + o_{k+1} = d0 on the new boundary
      }
    }
    if (settings.bandWidth > 0.0) {
      // dD: o_{k+1} = o_k where the band ends (S - D_k in Eq. 4.5).
      if (inD(e.a) != inD(e.b) && keep(1)) {
        points.push_back(along((radiusD - da) / (db - da)));
        values.push_back(0.0);
      }
      // dB_k n (D_k - C_k): the current light/dark boundary inside the band stays put.
      if (IsLit(ga, d0) != IsLit(gb, d0)) {
        const double s = (d0 - ga) / (gb - ga);
        const double d = da + s * (db - da);
        if (d > radiusC && d <= radiusD && keep(2)) {
          points.push_back(along(s));
          values.push_back(0.0);
        }
      }
    }
  }
  report.constraints = static_cast<int>(points.size());

  const double margin = light ? settings.interiorMargin : -settings.interiorMargin;
  auto wrongSide = [&](int v, float offset) {
    const bool lit = IsLit(double(brightness[v]) + double(offset), d0);
    return inC(v) ? lit != light : lit != IsLit(termK(v), d0);
  };

  std::vector<double> delta(regionD.size(), 0.0);
  std::vector<float> painted(regionD.size());
  std::vector<int> wrong;
  for (int pass = 0;; ++pass) {
    RbfFitReport fit;
    const RbfInterpolant rbf = RbfInterpolant::Fit(points, values, 1, settings.rbf, &fit);
    report.solveMs += fit.solveMs;
    report.centers = fit.centers;
    report.polynomialRank = fit.polynomialRank;
    report.conditionEstimate = fit.conditionEstimate;
    report.regularization = fit.regularization;
    report.stabilization = fit.stabilization;
    const auto startEvaluate = Clock::now();
    rbf.EvaluateMany(regionPositions.data(), regionPositions.size(), delta.data());
    report.evaluateMs += MillisecondsSince(startEvaluate);

    wrong.clear();
    for (size_t i = 0; i < regionD.size(); ++i) {
      painted[i] = static_cast<float>(double(offsets[regionD[i]]) + delta[i]);
      if (wrongSide(regionD[i], painted[i])) wrong.push_back(static_cast<int>(i));
    }
    if (pass == 0) report.firstSolveWrongSide = static_cast<int>(wrong.size());
    if (wrong.empty() || pass >= settings.maxRefinements) break;
    ++report.refinements;
    for (int i : wrong) {
      const int v = regionD[i];
      points.push_back(positions[v]);
      values.push_back(inC(v) ? d0 + margin - termK(v) : 0.0);
      ++report.vertexConstraints;
    }
  }

  for (size_t i = 0; i < regionD.size(); ++i) {
    const int v = regionD[i];
    float offset = painted[i];
    if (settings.enforceSides && wrongSide(v, offset)) {
      offset = inC(v) ? static_cast<float>(d0 + margin - double(brightness[v])) : offsets[v];
      ++report.enforcedVertices;
    }
    result[v] = offset;
    report.wrongSideVertices += wrongSide(v, offset) ? 1 : 0;
  }
  return result;
}

std::vector<float> IntensityBrush(const OffsetMesh& mesh, const std::vector<float>& offsets,
                                  const std::vector<glm::dvec3>& centerline,
                                  const BrushSettings& settings, PaintReport& report) {
  const auto startDistance = Clock::now();
  const SurfaceDistanceField field = ComputeSurfaceDistance(mesh, centerline, settings.radius);
  report.distanceMs = MillisecondsSince(startDistance);
  const double sign = settings.mode == PaintMode::Light ? 1.0 : -1.0;
  std::vector<float> result = offsets;
  const auto startEvaluate = Clock::now();
  for (int v : field.reached) {
    const double d = field.distance[v];
    if (!(d < settings.radius)) continue;
    ++report.verticesInC;
    result[v] =
        static_cast<float>(offsets[v] + sign * settings.magnitude * Falloff(d, settings.radius));
  }
  report.evaluateMs = MillisecondsSince(startEvaluate);
  report.verticesInD = report.verticesInC;
  return result;
}

// §4.5.4: the stored offsets are filtered by a weighted mean over connected vertices and L·N is
// left as it is, so a stroke over unpainted surface changes nothing (docs/paint.md, "Smoothing
// brush", measures this against averaging L·N + o).
std::vector<float> SmoothingBrush(const OffsetMesh& mesh, const std::vector<float>& offsets,
                                  const std::vector<glm::dvec3>& centerline,
                                  const BrushSettings& settings, PaintReport& report) {
  const auto startDistance = Clock::now();
  const SurfaceDistanceField field = ComputeSurfaceDistance(mesh, centerline, settings.radius);
  report.distanceMs = MillisecondsSince(startDistance);
  const double strength = std::clamp(settings.magnitude, 0.0, 1.0);
  const std::vector<glm::dvec3>& positions = mesh.Positions();
  std::vector<float> result = offsets;
  const auto startEvaluate = Clock::now();
  for (int v : field.reached) {
    const double d = field.distance[v];
    if (!(d < settings.radius)) continue;
    ++report.verticesInC;
    // Inverse-edge-length weighted mean of the neighbours' offsets (reads o_k only).
    double sum = 0.0, weightSum = 0.0;
    for (const int* n = mesh.NeighborBegin(v); n != mesh.NeighborEnd(v); ++n) {
      const double length = glm::length(positions[*n] - positions[v]);
      const double weight = length > 0.0 ? 1.0 / length : 0.0;
      sum += weight * double(offsets[*n]);
      weightSum += weight;
    }
    if (!(weightSum > 0.0) || !std::isfinite(sum / weightSum)) continue;
    const double alpha = strength * Falloff(d, settings.radius);
    result[v] = static_cast<float>((1.0 - alpha) * double(offsets[v]) + alpha * (sum / weightSum));
  }
  report.evaluateMs = MillisecondsSince(startEvaluate);
  report.verticesInD = report.verticesInC;
  return result;
}

std::vector<float> DotWithNormals(const OffsetMesh& mesh,
                                  const std::vector<glm::dvec3>& directions) {
  std::vector<float> term(mesh.VertexCount(), 0.0f);
  for (size_t v = 0; v < term.size() && v < directions.size(); ++v) {
    const double length = glm::length(directions[v]);
    if (length > 0.0 && std::isfinite(length))
      term[v] = static_cast<float>(glm::dot(directions[v] / length, mesh.Normals()[v]));
  }
  return term;
}

}  // namespace

std::vector<float> DiffuseTerm(const OffsetMesh& mesh, const glm::dvec3& towardLight) {
  return DotWithNormals(mesh, std::vector<glm::dvec3>(mesh.VertexCount(), towardLight));
}

std::vector<float> SpecularTerm(const OffsetMesh& mesh, const glm::dvec3& towardLight,
                                const glm::dvec3& eye) {
  const double lightLength = glm::length(towardLight);
  const glm::dvec3 l = lightLength > 0.0 ? towardLight / lightLength : glm::dvec3(0.0);
  std::vector<glm::dvec3> halfVectors(mesh.VertexCount());
  for (size_t v = 0; v < halfVectors.size(); ++v) {
    const glm::dvec3 view = eye - mesh.Positions()[v];
    const double viewLength = glm::length(view);
    halfVectors[v] = l + (viewLength > 0.0 ? view / viewLength : glm::dvec3(0.0));
  }
  return DotWithNormals(mesh, halfVectors);
}

std::vector<float> BrightnessTerm(const OffsetMesh& mesh,
                                  const std::vector<glm::dvec3>& directions) {
  return DotWithNormals(mesh, directions);
}

std::vector<float> ApplyBrush(const OffsetMesh& mesh, const std::vector<float>& brightness,
                              const std::vector<float>& offsets,
                              const std::vector<glm::dvec3>& centerline,
                              const BrushSettings& settings, PaintReport* reportOut) {
  PaintReport report;
  std::vector<float> result;
  report.error = Validate(mesh, brightness, offsets, centerline, settings);
  if (!report.error.empty()) {
    report.ok = false;
    result = offsets;
  } else if (settings.brush == BrushKind::Boundary) {
    result = BoundaryBrush(mesh, brightness, offsets, centerline, settings, report);
  } else if (settings.brush == BrushKind::Intensity) {
    result = IntensityBrush(mesh, offsets, centerline, settings, report);
  } else {
    result = SmoothingBrush(mesh, offsets, centerline, settings, report);
  }
  for (size_t v = 0; v < result.size() && v < offsets.size(); ++v)
    report.changedVertices += result[v] != offsets[v] ? 1 : 0;
  if (reportOut) *reportOut = report;
  return result;
}

}  // namespace hds
