#pragma once
// The key-offset experiment of thesis 7.2 / 7.3 (Tables 7.1, 7.2): an animation that a
// procedural method draws exactly (straight lighting, Eq. 5.3; an edge offset, Eq. 5.11) is
// approximated by chapter 4's key-framed lighting offsets. At K key frames the offset is the
// difference truth - original (what a painter would paint there); in between, the renderer
// blends the keys of `primvars:stylized:diffuseOffset` over time (Attribute::Get: linear
// between time samples, held outside) and adds the blend to the original brightness.
// Plain arrays in, numbers out, so tests/accuracy/ can check the metric on known cases.

#include <glm/glm.hpp>
#include <vector>

#include "schemas/stage.h"
#include "shading/glsl_cpp.h"

namespace hds {

// Per frame, one brightness per vertex.
using FrameBrightness = std::vector<std::vector<float>>;

// `keys` whole frames evenly spaced over [first, last], both ends included (keys >= 2; fewer
// than 2 gives {first}); rounded to the nearest frame, never repeated.
std::vector<double> EvenKeyFrames(int first, int last, int keys);

// The key offsets as the renderer stores them: a float[] attribute with one time sample per
// key frame (keyOffsets[k] at keyFrames[k]).
Attribute KeyOffsetAttribute(const std::vector<double>& keyFrames,
                             const std::vector<std::vector<float>>& keyOffsets);
// The offsets at `frame`, blended by the renderer's time-sample interpolation.
std::vector<float> BlendKeyOffsets(const Attribute& keyed, double frame);

// offset_k = truth - original at every key frame (frames[i] is the frame of truth[i]).
std::vector<std::vector<float>> AuthorKeyOffsets(const std::vector<double>& frames,
                                                 const FrameBrightness& truth,
                                                 const FrameBrightness& original,
                                                 const std::vector<double>& keyFrames);

struct KeyOffsetError {
  double max = 0;        // max |approx - truth| over the vertices of the in-between frames
  double mean = 0;       // mean of the same
  double maxAtKeys = 0;  // the same over the key frames (0 up to float rounding)
  int inBetweenFrames = 0;
  int worstFrame = 0;  // the in-between frame holding `max`
};
// approx = original + BlendKeyOffsets(KeyOffsetAttribute(keys, AuthorKeyOffsets(...)), frame).
KeyOffsetError KeyOffsetApproximationError(const std::vector<double>& frames,
                                           const FrameBrightness& truth,
                                           const FrameBrightness& original,
                                           const std::vector<double>& keyFrames);

// The ground truths, per vertex (world-space P, unit N), through the shared shading functions.
// Straight lighting (Eq. 5.3 / 5.6): L·N with L = hdsShadingLightVector (the light's α);
// `original` is the same light with α = 0 (plain L·N).
std::vector<float> DiffuseBrightness(const std::vector<glm::vec3>& P,
                                     const std::vector<glm::vec3>& N,
                                     const sl::ShadingLight& light);
// Edge enhancement of one tone (Eq. 5.10, 5.11) as a brightness: a threshold raised by
// o^e(E) shows the tone where x >= δ + o^e, i.e. where x - o^e >= δ, so the brightness that
// gives the same tone is brightness - o^e(E). E = hdsEdgeIntensity(d_E, width) per vertex.
std::vector<float> EdgeEnhancedBrightness(const std::vector<float>& brightness,
                                          const std::vector<float>& edgeDistance, float fieldWidth,
                                          float betaWidth, float betaHeight);

}  // namespace hds
