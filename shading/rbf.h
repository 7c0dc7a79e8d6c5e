#pragma once
// Scattered-data interpolation with radial basis functions, Eq. 4.7:
//   f(x) = sum_i w_i phi(x - x_i) + P(x),  phi(r) = |r|,  P linear on R^3,
// with sum_i w_i q(x_i) = 0 for every linear q (the side conditions that make the system
// solvable). Used for the lighting offset function (4.5.3) and for pose-space weights (4.5.6).
//
// Solved stably: coordinates are centred and scaled to the unit ball (phi is homogeneous, so
// f does not depend on the unit); coincident points are merged; the polynomial block is
// rank-revealed (eigen-decomposition of the centred coordinates' scatter) and directions the
// points do not span (coplanar, collinear, single point) are dropped; the saddle-point system
// is reduced to the null space of the polynomial block (Householder QR), where -Z^T A Z is
// positive definite for phi = |r|, and factored by Cholesky; a 1-norm condition estimate
// decides whether a small diagonal regularization is added. Nothing here returns NaN.

#include <glm/vec3.hpp>
#include <string>
#include <vector>

namespace hds {

struct RbfOptions {
  // Points closer than this (relative to the constraint set's radius) are merged, their
  // values averaged.
  double mergeDistance = 1e-6;
  // More centers than this are thinned on a grid (one point kept per cell).
  int maxCenters = 1024;
  // Polynomial directions whose singular value is below this fraction of the largest are
  // dropped (the points are flat or straight in that direction).
  double rankTolerance = 1e-4;
  // Above this 1-norm condition estimate the reduced system is regularized.
  double maxCondition = 1e11;
};

struct RbfFitReport {
  int inputConstraints = 0;
  int rejectedNonFinite = 0;       // constraints with a NaN/inf coordinate or value, ignored
  int mergedDuplicates = 0;        // constraints folded into a coincident one
  int thinnedAway = 0;             // constraints dropped to respect maxCenters
  int centers = 0;                 // RBF centers actually used
  int polynomialRank = 0;          // 0..4 polynomial terms kept (constant + spanned directions)
  double conditionEstimate = 1.0;  // of the reduced kernel system, as factored
  double regularization = 0.0;     // relative diagonal shift added (0: exact interpolation)
  double maxResidual = 0.0;        // max |f(x_i) - value_i| over the centers (channel 0)
  double solveMs = 0.0;
  std::string stabilization;  // what was done, "none" when nothing was needed
};

class RbfInterpolant {
 public:
  RbfInterpolant() = default;

  // values holds `channels` values per point, point after point (values[i * channels + c]).
  // Every channel shares the centers; one solve factors the system once for all of them.
  static RbfInterpolant Fit(const std::vector<glm::dvec3>& points,
                            const std::vector<double>& values, int channels,
                            const RbfOptions& options = {}, RbfFitReport* report = nullptr);

  int Channels() const { return channels_; }
  int CenterCount() const { return static_cast<int>(centers_.size()); }

  // All channels at x, in double precision.
  void Evaluate(const glm::dvec3& x, double* out) const;
  double Evaluate(const glm::dvec3& x) const;  // channel 0

  // Channel 0 at many points: the fast path for a stroke region (single-precision kernel
  // sums on the normalized coordinates; about 1e-6 relative to the offsets' range).
  void EvaluateMany(const glm::dvec3* points, size_t count, double* out) const;

 private:
  int channels_ = 1;
  glm::dvec3 origin_{0.0};
  double scale_ = 1.0;               // normalized x' = (x - origin_) / scale_
  std::vector<glm::dvec3> centers_;  // normalized
  std::vector<double> weights_;      // centers x channels
  std::vector<double> polynomial_;   // 4 x channels: c0 + c1 x' + c2 y' + c3 z'
  // Channel 0 in single precision, structure of arrays, padded to a multiple of 4 (w = 0).
  std::vector<float> packedX_, packedY_, packedZ_, packedW_;
};

}  // namespace hds
