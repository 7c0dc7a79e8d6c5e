#include "shading/light_poses.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace hds {
namespace {

bool Unit(const glm::dvec3& d, glm::dvec3& out) {
  const double length = glm::length(d);
  if (!(length > 0.0) || !std::isfinite(length)) return false;
  out = d / length;
  return true;
}

}  // namespace

LightPoseBlend::LightPoseBlend(std::vector<glm::dvec3> poseLightDirections) {
  for (const glm::dvec3& d : poseLightDirections) {
    glm::dvec3 unit(0.0);
    if (!Unit(d, unit)) {
      directions_.push_back(glm::dvec3(0.0));
      group_.push_back(-1);
      continue;
    }
    directions_.push_back(unit);
    int match = -1;
    for (size_t g = 0; g < groupDirections_.size() && match < 0; ++g)
      if (glm::length(groupDirections_[g] - unit) <= 1e-6) match = static_cast<int>(g);
    if (match < 0) {
      match = static_cast<int>(groupDirections_.size());
      groupDirections_.push_back(unit);
      groupSize_.push_back(0);
    }
    ++groupSize_[match];
    group_.push_back(match);
  }
  // Eq. 4.9: f'(P_Li) = t_i, the i-th unit vector, one channel per distinct direction.
  const int groups = static_cast<int>(groupDirections_.size());
  if (groups > 1) {
    std::vector<double> targets(static_cast<size_t>(groups) * groups, 0.0);
    for (int g = 0; g < groups; ++g) targets[static_cast<size_t>(g) * groups + g] = 1.0;
    RbfOptions options;
    options.mergeDistance = 1e-9;
    rbf_ = RbfInterpolant::Fit(groupDirections_, targets, groups, options);
  }
}

std::vector<double> LightPoseBlend::Weights(const glm::dvec3& lightDirection) const {
  std::vector<double> weights(directions_.size(), 0.0);
  const int groups = static_cast<int>(groupDirections_.size());
  if (groups == 0) return weights;
  std::vector<double> groupWeights(groups, 0.0);
  glm::dvec3 light(0.0);
  const bool valid = Unit(lightDirection, light);
  double sum = 0.0;
  if (groups == 1) {
    groupWeights[0] = 1.0;
    sum = 1.0;
  } else if (valid) {
    rbf_.Evaluate(light, groupWeights.data());
    for (double& w : groupWeights) {
      w = std::isfinite(w) && w > 0.0 ? w : 0.0;  // clamp extrapolation below 0
      sum += w;
    }
  }
  if (!(sum > 1e-12)) {  // nothing positive: the nearest pose direction
    int nearest = 0;
    for (int g = 1; g < groups; ++g)
      if (glm::dot(groupDirections_[g], light) > glm::dot(groupDirections_[nearest], light))
        nearest = g;
    std::fill(groupWeights.begin(), groupWeights.end(), 0.0);
    groupWeights[nearest] = 1.0;
    sum = 1.0;
  }
  for (size_t i = 0; i < directions_.size(); ++i)
    if (group_[i] >= 0) weights[i] = groupWeights[group_[i]] / sum / groupSize_[group_[i]];
  return weights;
}

std::vector<float> LightPoseBlend::Blend(const std::vector<double>& weights,
                                         const std::vector<std::vector<float>>& poseOffsets) {
  size_t vertexCount = 0;
  for (const std::vector<float>& pose : poseOffsets)
    vertexCount = std::max(vertexCount, pose.size());
  std::vector<double> sum(vertexCount, 0.0);
  for (size_t i = 0; i < poseOffsets.size() && i < weights.size(); ++i) {
    if (weights[i] == 0.0) continue;
    for (size_t v = 0; v < poseOffsets[i].size(); ++v) sum[v] += weights[i] * poseOffsets[i][v];
  }
  return std::vector<float>(sum.begin(), sum.end());
}

}  // namespace hds
