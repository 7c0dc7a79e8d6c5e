// glTF skins: linear blend skinning with joint matrices from the joints' world transforms.

#include "schemas/gltf_internal.h"

namespace hds::gltf {

std::vector<glm::mat4> JointMatrices(const tinygltf::Skin& skin,
                                     const std::vector<glm::dmat4>& inverseBind,
                                     const std::vector<glm::dmat4>& worlds,
                                     const glm::dmat4& meshWorld) {
  // The mesh prim sits under its node's Xform, so points are wanted in the node's space; the
  // node's own transform is otherwise ignored for skinned meshes (glTF 2.0 §3.7.3).
  const glm::dmat4 toMesh = glm::inverse(meshWorld);
  std::vector<glm::mat4> out(skin.joints.size());
  for (size_t j = 0; j < skin.joints.size(); ++j)
    out[j] = glm::mat4(toMesh * worlds[size_t(skin.joints[j])] * inverseBind[j]);
  return out;
}

void SkinVertices(const SkinWeights& skin, const std::vector<glm::mat4>& jointMatrices,
                  std::vector<glm::vec3>* points, std::vector<glm::vec3>* normals) {
  const bool withNormals = normals && normals->size() == points->size();
  for (size_t i = 0; i < points->size(); ++i) {
    const glm::uvec4 j = skin.joints[i];
    const glm::vec4 w = skin.weights[i];
    const glm::mat4 m = w.x * jointMatrices[j.x] + w.y * jointMatrices[j.y] +
                        w.z * jointMatrices[j.z] + w.w * jointMatrices[j.w];
    (*points)[i] = glm::vec3(m * glm::vec4((*points)[i], 1.0f));
    if (withNormals) {
      // Normals transform by the inverse transpose of the blended matrix.
      const glm::mat3 n = glm::transpose(glm::inverse(glm::mat3(m)));
      const glm::vec3 v = n * (*normals)[i];
      const float len = glm::length(v);
      (*normals)[i] = len > 0.0f ? v / len : (*normals)[i];
    }
  }
}

}  // namespace hds::gltf
