// glTF node transforms and animation clips, sampled onto integer time codes at load so the
// renderer reads ordinary USD time samples (nothing glTF-specific is evaluated per frame).

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "schemas/gltf_internal.h"

namespace hds::gltf {
namespace {

size_t MorphTargetCount(const tinygltf::Model& model, int mesh) {
  if (mesh < 0 || size_t(mesh) >= model.meshes.size()) return 0;
  size_t n = 0;
  for (const tinygltf::Primitive& p : model.meshes[size_t(mesh)].primitives)
    n = std::max(n, p.targets.size());
  return n;
}

enum class Path { Translation, Rotation, Scale, Weights };

struct Channel {
  int node = -1;
  Path path = Path::Translation;
  std::string interpolation;  // LINEAR, STEP, CUBICSPLINE
  std::vector<float> times;
  std::vector<float> values;  // per key: width numbers (×3 for CUBICSPLINE: in, value, out)
  size_t width = 0;
};

// The channel's value at time `t` (seconds) into `out` (width numbers).
void Evaluate(const Channel& ch, double t, std::vector<double>* out) {
  const size_t w = ch.width;
  const bool cubic = ch.interpolation == "CUBICSPLINE";
  const size_t keyStride = cubic ? 3 * w : w;
  const size_t valueOffset = cubic ? w : 0;
  auto value = [&](size_t key, size_t c) {
    return double(ch.values[key * keyStride + valueOffset + c]);
  };
  out->assign(w, 0.0);
  const size_t keys = ch.times.size();
  const float tf = float(t);  // compare as the keys are stored, so t < back() holds below
  if (tf <= ch.times.front() || keys == 1) {
    for (size_t c = 0; c < w; ++c) (*out)[c] = value(0, c);
    return;
  }
  if (tf >= ch.times.back()) {
    for (size_t c = 0; c < w; ++c) (*out)[c] = value(keys - 1, c);
    return;
  }
  // Clamped: unsorted (invalid) key times must still index inside the keys.
  const size_t found =
      size_t(std::upper_bound(ch.times.begin(), ch.times.end(), tf) - ch.times.begin());
  const size_t k = std::min(std::max(found, size_t(1)), keys - 1) - 1;
  const double t0 = ch.times[k], t1 = ch.times[k + 1];
  const double dt = t1 - t0;
  const double u = dt > 0 ? (t - t0) / dt : 0.0;
  if (ch.interpolation == "STEP") {
    for (size_t c = 0; c < w; ++c) (*out)[c] = value(k, c);
  } else if (cubic) {
    // glTF 2.0 Appendix C: cubic Hermite spline with tangents scaled by the key interval.
    const double u2 = u * u, u3 = u2 * u;
    for (size_t c = 0; c < w; ++c) {
      const double outTangent = ch.values[k * keyStride + 2 * w + c];
      const double inTangent = ch.values[(k + 1) * keyStride + c];
      (*out)[c] = (2 * u3 - 3 * u2 + 1) * value(k, c) + dt * (u3 - 2 * u2 + u) * outTangent +
                  (-2 * u3 + 3 * u2) * value(k + 1, c) + dt * (u3 - u2) * inTangent;
    }
  } else if (ch.path == Path::Rotation) {
    const glm::dquat a(value(k, 3), value(k, 0), value(k, 1), value(k, 2));
    const glm::dquat b(value(k + 1, 3), value(k + 1, 0), value(k + 1, 1), value(k + 1, 2));
    const glm::dquat q = glm::slerp(a, b, u);  // takes the short way round
    *out = {q.x, q.y, q.z, q.w};
  } else {
    for (size_t c = 0; c < w; ++c) (*out)[c] = value(k, c) + (value(k + 1, c) - value(k, c)) * u;
  }
}

}  // namespace

glm::dmat4 NodePose::LocalMatrix() const {
  if (hasMatrix) return matrix;
  return glm::translate(glm::dmat4(1.0), translation) * glm::mat4_cast(rotation) *
         glm::scale(glm::dmat4(1.0), scale);
}

std::vector<NodePose> RestPoses(const tinygltf::Model& model) {
  std::vector<NodePose> poses(model.nodes.size());
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    const tinygltf::Node& n = model.nodes[i];
    NodePose& p = poses[i];
    if (n.matrix.size() == 16) {
      p.hasMatrix = true;
      p.matrix = glm::make_mat4(n.matrix.data());  // both column-major
    }
    if (n.translation.size() == 3) p.translation = glm::make_vec3(n.translation.data());
    if (n.rotation.size() == 4)
      p.rotation = glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
    if (n.scale.size() == 3) p.scale = glm::make_vec3(n.scale.data());
    const size_t targets = MorphTargetCount(model, n.mesh);
    if (!n.weights.empty())
      p.weights = n.weights;
    else if (n.mesh >= 0 && size_t(n.mesh) < model.meshes.size())
      p.weights = model.meshes[size_t(n.mesh)].weights;
    p.weights.resize(targets, 0.0);
  }
  return poses;
}

SampledAnimation SampleAnimation(const tinygltf::Model& model, int animationIndex,
                                 const std::vector<NodePose>& rest) {
  const tinygltf::Animation& anim = model.animations[size_t(animationIndex)];
  const std::string where = "animations[" + std::to_string(animationIndex) + "]";
  std::vector<Channel> channels;
  double endTime = 0.0;
  for (size_t ci = 0; ci < anim.channels.size(); ++ci) {
    const tinygltf::AnimationChannel& src = anim.channels[ci];
    const std::string chWhere = where + ".channels[" + std::to_string(ci) + "]";
    Channel ch;
    ch.node = src.target_node;
    if (ch.node < 0) continue;  // no target node: nothing to drive (allowed by the spec)
    if (size_t(ch.node) >= model.nodes.size())
      throw GltfError(chWhere + ": target node " + std::to_string(ch.node) + " does not exist");
    if (src.target_path == "translation")
      ch.path = Path::Translation, ch.width = 3;
    else if (src.target_path == "rotation")
      ch.path = Path::Rotation, ch.width = 4;
    else if (src.target_path == "scale")
      ch.path = Path::Scale, ch.width = 3;
    else if (src.target_path == "weights")
      ch.path = Path::Weights, ch.width = rest[size_t(ch.node)].weights.size();
    else
      continue;                   // e.g. KHR_animation_pointer: not mapped
    if (ch.width == 0) continue;  // weights on a node without morph targets
    if (src.sampler < 0 || size_t(src.sampler) >= anim.samplers.size())
      throw GltfError(chWhere + ": sampler " + std::to_string(src.sampler) + " does not exist");
    const tinygltf::AnimationSampler& sampler = anim.samplers[size_t(src.sampler)];
    const std::string sWhere = where + ".samplers[" + std::to_string(src.sampler) + "]";
    ch.interpolation = sampler.interpolation.empty() ? "LINEAR" : sampler.interpolation;
    if (ch.interpolation != "LINEAR" && ch.interpolation != "STEP" &&
        ch.interpolation != "CUBICSPLINE")
      throw GltfError(sWhere + ": unknown interpolation '" + ch.interpolation + "'");
    int components = 0;
    ch.times = ReadAccessorFloats(model, sampler.input, sWhere + ".input", &components);
    if (ch.times.empty() || components != 1)
      throw GltfError(sWhere + ": input accessor " + std::to_string(sampler.input) +
                      " must hold at least one scalar time");
    ch.values = ReadAccessorFloats(model, sampler.output, sWhere + ".output", &components);
    const size_t expected =
        ch.times.size() * ch.width * (ch.interpolation == "CUBICSPLINE" ? 3 : 1);
    if (ch.values.size() != expected)
      throw GltfError(sWhere + ": output accessor " + std::to_string(sampler.output) + " holds " +
                      std::to_string(ch.values.size()) + " numbers, expected " +
                      std::to_string(expected) + " for " + std::to_string(ch.times.size()) +
                      " keys of '" + src.target_path + "'");
    endTime = std::max(endTime, double(ch.times.back()));
    channels.push_back(std::move(ch));
  }

  SampledAnimation out;
  const size_t nodes = model.nodes.size();
  out.translated.assign(nodes, false);
  out.rotated.assign(nodes, false);
  out.scaled.assign(nodes, false);
  out.weighted.assign(nodes, false);
  for (const Channel& ch : channels) {
    switch (ch.path) {
      case Path::Translation:
        out.translated[size_t(ch.node)] = true;
        break;
      case Path::Rotation:
        out.rotated[size_t(ch.node)] = true;
        break;
      case Path::Scale:
        out.scaled[size_t(ch.node)] = true;
        break;
      case Path::Weights:
        out.weighted[size_t(ch.node)] = true;
        break;
    }
  }
  if (channels.empty()) return out;
  // Every frame of every node is sampled ahead of time: refuse clips longer than 10 minutes
  // at 24 fps (a key time of 1e22 s overflowed the frame count; long ones exhaust memory),
  // non-finite times, and more node poses than kMaxSampledPoses.
  if (!(endTime * kTimeCodesPerSecond < kMaxSampledFrames))
    throw GltfError(where + ": the clip ends at " + std::to_string(endTime) +
                    " s, longer than the 10 minutes of frames that are sampled");
  if ((endTime * kTimeCodesPerSecond + 2) * double(nodes) > kMaxSampledPoses)
    throw GltfError(where + ": " + std::to_string(nodes) + " nodes over " +
                    std::to_string(endTime) + " s are more poses than are sampled (" +
                    std::to_string(int(kMaxSampledPoses)) + ")");
  // Frames 0 .. ceil(end × 24): the last frame reaches (or just passes) the clip's end.
  out.frameCount = int(std::ceil(endTime * kTimeCodesPerSecond - 1e-6)) + 1;
  out.frames.assign(size_t(out.frameCount), rest);
  std::vector<double> v;
  for (int f = 0; f < out.frameCount; ++f) {
    const double t = f / kTimeCodesPerSecond;
    std::vector<NodePose>& poses = out.frames[size_t(f)];
    for (const Channel& ch : channels) {
      Evaluate(ch, t, &v);
      NodePose& p = poses[size_t(ch.node)];
      switch (ch.path) {
        case Path::Translation:
          p.translation = glm::dvec3(v[0], v[1], v[2]);
          break;
        case Path::Rotation:
          p.rotation = glm::normalize(glm::dquat(v[3], v[0], v[1], v[2]));
          break;
        case Path::Scale:
          p.scale = glm::dvec3(v[0], v[1], v[2]);
          break;
        case Path::Weights:
          p.weights = v;
          break;
      }
    }
  }
  return out;
}

std::vector<glm::dmat4> WorldMatrices(const std::vector<NodePose>& poses,
                                      const std::vector<int>& parents) {
  std::vector<glm::dmat4> world(poses.size());
  std::vector<char> done(poses.size(), 0);
  std::vector<int> chain;
  for (size_t i = 0; i < poses.size(); ++i) {
    // Walk up to the first computed ancestor, then compose downwards (no recursion depth).
    chain.clear();
    for (int n = int(i); n >= 0 && !done[size_t(n)]; n = parents[size_t(n)]) chain.push_back(n);
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const int n = *it;
      const int parent = parents[size_t(n)];
      const glm::dmat4 local = poses[size_t(n)].LocalMatrix();
      world[size_t(n)] = parent >= 0 ? world[size_t(parent)] * local : local;
      done[size_t(n)] = 1;
    }
  }
  return world;
}

}  // namespace hds::gltf
