// The g-buffer for the edge field and the ink lines: view-space normal and depth, material id
// and, when lines are drawn (an RG32F target), prim id. A cutout's cut part is not written
// (HDS_ALPHA_CUTOUT, pass_opacity.glsl); blended surfaces are not drawn.
#include "pass_surface_common.glsl"
#include "pass_opacity.glsl"

uniform float uMaterialId;

layout(location = 0) out vec4 oGeometry;  // xyz: view-space normal, w: view depth (> 0)
layout(location = 1) out vec2 oIds;        // material id, prim id (an R32F target keeps the first)
flat in float vPrimId;  // the id AOV's value (pass_mesh.vert.glsl)

void main() {
#ifdef HDS_ALPHA_CUTOUT
  if (hdsCutAway(surfaceOpacity(), uOpacityThreshold)) discard;
#endif
  vec3 viewNormal = normalize(mat3(uView) * surfaceNormal());
  float viewDepth = -(uView * vec4(vPosition, 1.0f)).z;
  oGeometry = vec4(viewNormal, max(viewDepth, 1.0e-30f));
  oIds = vec2(uMaterialId, vPrimId);
}
