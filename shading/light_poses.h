#pragma once
// Light-driven offsets (thesis 4.5.6): K offset poses, each painted at one light direction,
// blended by the current light direction. Eq. 4.8 asks for an RBF over the light parameters
// per vertex; Eq. 4.9 replaces it by pose-space interpolation: one RBF (Eq. 4.7 on the unit
// light directions) maps the pose directions to the unit weight vectors t_i, and the offsets
// are blended with the weights it gives for the current light.
//
// Fallbacks, so weights are always finite, >= 0 and sum to one: directions that coincide
// (within 1e-6) form one pose whose weight their poses share equally; outside the poses' hull
// the RBF may extrapolate below 0 or above 1, so negative weights are clamped to 0 and the
// rest renormalized; if nothing positive is left the nearest pose gets weight 1 (the first
// pose when the light direction is zero or NaN). Zero or non-finite pose directions get 0.

#include <shading/rbf.h>

#include <glm/vec3.hpp>
#include <vector>

namespace hds {

class LightPoseBlend {
 public:
  explicit LightPoseBlend(std::vector<glm::dvec3> poseLightDirections);

  int PoseCount() const { return static_cast<int>(directions_.size()); }
  // Eq. 4.9: one weight per pose for the current light direction (object space).
  std::vector<double> Weights(const glm::dvec3& lightDirection) const;
  // sum_i weight_i * offsets_i, per vertex; poses with fewer entries count as 0 there.
  static std::vector<float> Blend(const std::vector<double>& weights,
                                  const std::vector<std::vector<float>>& poseOffsets);

 private:
  std::vector<glm::dvec3> directions_;  // unit, or zero when invalid
  std::vector<int> group_;              // pose -> distinct direction, -1 when invalid
  std::vector<int> groupSize_;
  std::vector<glm::dvec3> groupDirections_;
  RbfInterpolant rbf_;  // unit direction -> weight of each distinct direction
};

}  // namespace hds
