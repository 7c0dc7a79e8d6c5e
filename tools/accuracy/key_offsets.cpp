#include "tools/accuracy/key_offsets.h"

#include <algorithm>
#include <cmath>

namespace hds {

std::vector<double> EvenKeyFrames(int first, int last, int keys) {
  std::vector<double> frames;
  if (keys < 2 || last <= first) return {double(first)};
  for (int k = 0; k < keys; ++k) {
    const double f = std::round(first + double(k) * (last - first) / (keys - 1));
    if (frames.empty() || f > frames.back()) frames.push_back(f);
  }
  return frames;
}

Attribute KeyOffsetAttribute(const std::vector<double>& keyFrames,
                             const std::vector<std::vector<float>>& keyOffsets) {
  Attribute a;
  a.name = "primvars:stylized:diffuseOffset";
  a.typeName = "float[]";
  a.metadata["interpolation"] = Value::Text("token", "vertex");
  for (size_t k = 0; k < keyFrames.size() && k < keyOffsets.size(); ++k)
    a.timeSamples[keyFrames[k]] = Value::Numbers(
        "float", std::vector<double>(keyOffsets[k].begin(), keyOffsets[k].end()), true);
  return a;
}

std::vector<float> BlendKeyOffsets(const Attribute& keyed, double frame) {
  return keyed.Get(frame).AsFloatArray();
}

std::vector<std::vector<float>> AuthorKeyOffsets(const std::vector<double>& frames,
                                                 const FrameBrightness& truth,
                                                 const FrameBrightness& original,
                                                 const std::vector<double>& keyFrames) {
  std::vector<std::vector<float>> offsets;
  for (double key : keyFrames) {
    const size_t f = size_t(std::find(frames.begin(), frames.end(), key) - frames.begin());
    std::vector<float> o;
    if (f < frames.size()) {
      o.resize(truth[f].size());
      for (size_t v = 0; v < o.size(); ++v) o[v] = truth[f][v] - original[f][v];
    }
    offsets.push_back(std::move(o));
  }
  return offsets;
}

KeyOffsetError KeyOffsetApproximationError(const std::vector<double>& frames,
                                           const FrameBrightness& truth,
                                           const FrameBrightness& original,
                                           const std::vector<double>& keyFrames) {
  const Attribute keyed =
      KeyOffsetAttribute(keyFrames, AuthorKeyOffsets(frames, truth, original, keyFrames));
  KeyOffsetError e;
  double sum = 0;
  size_t count = 0;
  for (size_t f = 0; f < frames.size(); ++f) {
    const std::vector<float> offset = BlendKeyOffsets(keyed, frames[f]);
    const bool isKey = std::find(keyFrames.begin(), keyFrames.end(), frames[f]) != keyFrames.end();
    double frameMax = 0;
    for (size_t v = 0; v < truth[f].size(); ++v) {
      const double o = v < offset.size() ? offset[v] : 0.0;
      const double d = std::abs(double(original[f][v]) + o - double(truth[f][v]));
      frameMax = std::max(frameMax, d);
      if (!isKey) sum += d;
    }
    if (isKey) {
      e.maxAtKeys = std::max(e.maxAtKeys, frameMax);
      continue;
    }
    count += truth[f].size();
    if (e.inBetweenFrames++ == 0 || frameMax > e.max) {
      e.max = frameMax;
      e.worstFrame = int(frames[f]);
    }
  }
  e.mean = count ? sum / double(count) : 0.0;
  return e;
}

std::vector<float> DiffuseBrightness(const std::vector<glm::vec3>& P,
                                     const std::vector<glm::vec3>& N,
                                     const sl::ShadingLight& light) {
  std::vector<float> b(P.size());
  for (size_t v = 0; v < P.size(); ++v)
    b[v] = sl::hdsDiffuseBrightness(sl::hdsShadingLightVector(light, P[v], N[v]), N[v], 0.0f);
  return b;
}

std::vector<float> EdgeEnhancedBrightness(const std::vector<float>& brightness,
                                          const std::vector<float>& edgeDistance, float fieldWidth,
                                          float betaWidth, float betaHeight) {
  std::vector<float> b(brightness.size());
  for (size_t v = 0; v < b.size(); ++v) {
    const float E = sl::hdsEdgeIntensity(edgeDistance[v], fieldWidth);   // Eq. 5.10
    b[v] = brightness[v] - sl::hdsEdgeOffset(E, betaWidth, betaHeight);  // Eq. 5.11
  }
  return b;
}

}  // namespace hds
