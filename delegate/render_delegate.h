#pragma once
// The render delegate: owns the headless GL context and every GPU resource, and renders a
// synced render index as one frame. The pass list is planned per frame (delegate/frame_plan.h)
// from what the prims need: a g-buffer and the edge field only when a drawn material uses edge
// enhancement, a transparent pass only when a blended material is drawn, a resolve only when
// supersampling, extra targets only for requested AOVs, and for a frame in which only lights
// changed just the relight pass (delegate/surface_capture.h).

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "delegate/edge_field_pass.h"
#include "delegate/egl_context.h"
#include "delegate/frame_camera.h"
#include "delegate/frame_plan.h"
#include "delegate/gl_framebuffer.h"
#include "delegate/gpu_mesh.h"
#include "delegate/gpu_texture.h"
#include "delegate/image_pass.h"
#include "delegate/line_pass.h"
#include "delegate/render_index.h"
#include "delegate/render_request.h"
#include "delegate/render_stats.h"
#include "delegate/shader_cache.h"
#include "delegate/surface_capture.h"
#include "shading/opacity.h"

namespace hds {

class RenderDelegate {
 public:
  // Creates the EGL context (hardware device, software device, then surfaceless). Null with
  // `error` when no context can be made.
  static std::unique_ptr<RenderDelegate> Create(std::string* error);
  ~RenderDelegate();

  const EglContext& context() const { return *context_; }
  // Leaves the GL context current on no thread, so that the next Render may come from another
  // one (Render makes it current again): the Python module's sessions, used from any thread.
  // Whoever then deletes GPU resources outside Render (a render index's meshes, with its
  // session) makes it current on its thread first.
  void ReleaseContext() { context_->ReleaseCurrent(); }
  bool MakeContextCurrent(std::string* error) { return context_->MakeCurrent(error); }

  // Renders `index` (already synced for the frame's time) into `result`. False, with errors in
  // `diag`, when a requested camera does not exist or a shader cannot be built.
  bool Render(const RenderIndex& index, const RenderRequest& request, FrameStats& stats,
              RenderResult* result, Diagnostics& diag);

 private:
  RenderDelegate() = default;

  // True when any mesh's GPU buffers changed.
  bool UploadMeshes(const RenderIndex& index, FrameStats& stats);
  // The id AOV's prim (or instance) of every mesh and instance, and the instance buffers of
  // instanced meshes for this frame's eye (only changed ones are uploaded).
  void PrepareIds(const RenderIndex& index, FramePlan& frame, FrameStats& stats,
                  RenderResult* result);
  // The GPU copy of a texture, sampled as the CPU reference does (shading/reference_shader.h):
  // `filter` and `repeat` (else clamp to edge) are part of the cache key.
  const GpuTexture* TextureFor(const std::string& path, TextureRole role, Diagnostics& diag,
                               FrameStats& stats, GpuFilter filter = GpuFilter::Trilinear,
                               bool repeat = true);
  bool DrawGeometryBuffer(const RenderIndex& index, const FramePlan& frame, Diagnostics& diag,
                          FrameStats& stats, std::string* error);
  // Adds the opacity defines of `material` drawn as `mode` (pass_opacity.glsl) and returns its
  // opacity texture (null: none, or unreadable, and the constant alone applies).
  const GpuTexture* OpacityVariant(const MaterialPrim& material, OpacityMode mode,
                                   std::vector<std::string>* defines, Diagnostics& diag,
                                   FrameStats& stats);
  // Picks and binds the shading program of `material` drawn as `mode` for this frame (variant,
  // textures, material and light uniforms); null with `error` when it cannot be built.
  const GlProgram* BindMaterial(const RenderIndex& index, const MaterialPrim& material,
                                const FramePlan& frame, Diagnostics& diag, FrameStats& stats,
                                std::string* error, OpacityMode mode = OpacityMode::Opaque);
  bool DrawShading(const RenderIndex& index, const FramePlan& frame, Diagnostics& diag,
                   FrameStats& stats, std::string* error);
  // After the opaque shading: blended ranges back to front, "over" the color target, depth
  // tested but not written (delegate/transparent_order.h).
  bool DrawTransparent(const RenderIndex& index, const FramePlan& frame, Diagnostics& diag,
                       FrameStats& stats, std::string* error);
  // The light-only frame: re-shades the kept surface capture (delegate/surface_capture.h).
  const GlProgram* RelightProgram(const MaterialPrim& material, const FramePlan& frame,
                                  std::string* error);
  bool Relight(const RenderIndex& index, const FramePlan& frame, std::string* error);
  // `relit`: the frame was relit (its background keeps the last frame's ink).
  bool DrawLines(const RenderIndex& index, const FramePlan& frame, bool relit, std::string* error);
  bool Resolve(const FramePlan& frame, std::string* error);
  bool ReadBack(const FramePlan& frame, RenderResult* result, std::string* error);

  std::unique_ptr<EglContext> context_;
  std::unique_ptr<ShaderCache> shaders_;
  std::unique_ptr<ImagePass> image_;
  std::unique_ptr<EdgeFieldPass> edgeField_;
  std::unique_ptr<LinePass> lines_;
  std::map<std::string, std::unique_ptr<GpuTexture>> textures_;  // by role + path
  GlFramebuffer geometryBuffer_;  // RGBA32F view normal + depth, R32F material id, depth
  GlFramebuffer shadeTarget_;     // color (+ normal, position, id AOVs, + surface capture), depth
  // The key of the surface capture shadeTarget_ holds; nullopt when it holds none.
  std::optional<SurfaceCaptureKey> capture_;
  GlFramebuffer resolveTarget_;  // the same channels at the output resolution
  // RGBA read-backs of the normal and position AOVs, kept across frames (ReadBack).
  std::vector<float> readNormal_, readPosition_;
};

}  // namespace hds
