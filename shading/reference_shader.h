#pragma once
// The CPU reference of a full pixel, built from the same shared functions the GPU shaders
// include (shading/glsl/*.glsl through glsl_cpp.h). GPU renders are compared against it.
//
// Texture lookups the GPU must match: the toon diffuse texture and stroke maps bilinear with
// repeat wrap; lit-sphere maps bilinear with clamp-to-edge; all through hds::Texture's data
// (rows bottom-up, linear, associated alpha).

#include <glm/glm.hpp>
#include <vector>

#include "scene/light_data.h"
#include "shading/glsl_cpp.h"
#include "shading/texture.h"
#include "shading/toon_material.h"

namespace hds {

// What the g-buffer holds for a pixel, in world space.
struct PixelInputs {
  glm::vec3 P = glm::vec3(0.0f);
  glm::vec3 N = glm::vec3(0.0f, 0.0f, 1.0f);          // unit shading normal
  glm::vec3 V = glm::vec3(0.0f, 0.0f, 1.0f);          // unit, toward the eye
  glm::vec3 tangent = glm::vec3(1.0f, 0.0f, 0.0f);    // dPdu (tangent lit-sphere orientation)
  glm::vec3 bitangent = glm::vec3(0.0f, 1.0f, 0.0f);  // dPdv
  glm::vec2 st = glm::vec2(0.0f);  // primvars:st (texture and stroke coordinates)
  float diffuseOffset = 0.0f;      // primvars:stylized:diffuseOffset
  float specularOffset = 0.0f;     // primvars:stylized:specularOffset
  float E = 0.0f;                  // edge field (Eq. 5.10)
  float D = 0.0f;                  // detail parameter: v of inputs:detail:primvar
};

// The camera's world axes: right (Vx), up (Vy), backward (Vz, toward the viewer).
struct CameraFrame {
  glm::vec3 right = glm::vec3(1.0f, 0.0f, 0.0f);
  glm::vec3 up = glm::vec3(0.0f, 1.0f, 0.0f);
  glm::vec3 back = glm::vec3(0.0f, 0.0f, 1.0f);
};

// A light as the shaders see it: axes from its world transform (normalized columns), radiance
// color × intensity × 2^exposure, cone angles in radians, StylizedStraightLightAPI when applied.
sl::ShadingLight ToShadingLight(const LightData& light);

// StylizedToon (and UsdPreviewSurface) pixel, linear RGB. `diffuseTexture` may be null.
glm::vec3 ShadeToonPixel(const sl::ToonParams& params, const PixelInputs& in,
                         const std::vector<sl::ShadingLight>& lights,
                         const Texture* diffuseTexture = nullptr);

struct LitSphereTextures {
  const Texture* diffuseMap = nullptr;   // null: black
  const Texture* specularMap = nullptr;  // null: no specular layer
  const Texture* stroke = nullptr;       // null: gray 0.5 (no offset)
  glm::vec2 strokeTiling = glm::vec2(1.0f);
};

// StylizedLitSphere pixel, linear RGB: each light's layer (specular over diffuse, × radiance)
// blended by hdsLitSphereLightWeight; no light samples the diffuse map's rim.
glm::vec3 ShadeLitSpherePixel(const sl::LitSphereParams& params, const PixelInputs& in,
                              const CameraFrame& camera,
                              const std::vector<sl::ShadingLight>& lights,
                              const LitSphereTextures& textures);

}  // namespace hds
