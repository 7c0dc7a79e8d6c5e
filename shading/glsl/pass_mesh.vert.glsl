// Mesh vertices to world space for the shading and g-buffer passes. Attribute locations follow
// delegate/mesh_draw_data.h (DrawAttribute); attributes a mesh lacks read their constant value.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aSt;
layout(location = 3) in float aDiffuseOffset;
layout(location = 4) in float aSpecularOffset;
layout(location = 5) in vec3 aDisplayColor;
layout(location = 6) in float aDisplayOpacity;
layout(location = 7) in vec2 aDetailSt;

uniform mat4 uModel;
uniform mat3 uNormalMatrix;  // inverse transpose of uModel's upper 3×3
uniform float uPrimId;       // AOV id: 1 + the prim's index in RenderResult::primPaths
// Instanced draws (delegate/gpu_mesh.h GpuInstance, divisor 1) read model, normal matrix and
// id per instance instead of the three uniforms above.
layout(location = 8) in mat4 aInstanceModel;
layout(location = 12) in mat3 aInstanceNormalMatrix;
layout(location = 15) in float aInstanceId;
uniform int uInstanced;
uniform mat4 uViewProjection;
uniform mat4 uView;  // eye-relative world space to camera space
// The camera's clippingPlanes in camera space; GL clips at the distances the pass enabled
// (delegate/frame_camera.h kMaxClipPlanes), the others are written and ignored.
uniform vec4 uClipPlanes[8];
out float gl_ClipDistance[8];

out vec3 vPosition;  // world space
out vec3 vNormal;    // world space, not normalized
out vec2 vSt;
out float vDiffuseOffset;
out float vSpecularOffset;
out vec3 vDisplayColor;
out float vDisplayOpacity;
#ifdef HDS_DETAIL_ST
out vec2 vDetailSt;  // the material's detail / stroke UV set (a primvar other than st)
#endif
flat out float vPrimId;

void main() {
  mat4 model = uModel;
  mat3 normalMatrix = uNormalMatrix;
  vPrimId = uPrimId;
  if (uInstanced != 0) {
    model = aInstanceModel;
    normalMatrix = aInstanceNormalMatrix;
    vPrimId = aInstanceId;
  }
  vec4 world = model * vec4(aPosition, 1.0f);
  vPosition = world.xyz;
  vNormal = normalMatrix * aNormal;
  vSt = aSt;
  vDiffuseOffset = aDiffuseOffset;
  vSpecularOffset = aSpecularOffset;
  vDisplayColor = aDisplayColor;
  vDisplayOpacity = aDisplayOpacity;
#ifdef HDS_DETAIL_ST
  vDetailSt = aDetailSt;
#endif
  gl_Position = uViewProjection * world;
  const vec4 cameraSpace = uView * world;
  for (int i = 0; i < 8; ++i) gl_ClipDistance[i] = dot(uClipPlanes[i], cameraSpace);
}
