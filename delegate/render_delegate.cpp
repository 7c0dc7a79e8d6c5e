#include "delegate/render_delegate.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <new>

#include "delegate/finite_values.h"
#include "delegate/material_prim.h"
#include "delegate/shading_uniforms.h"
#include "delegate/transparent_order.h"

namespace hds {

namespace {

// Milliseconds of GPU work since `start`, waiting for the GPU to finish it.
double FinishAndMeasure(std::chrono::steady_clock::time_point start) {
  glFinish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

// Color target formats of the shading pass: color, then the AOVs when asked for, then the
// surface capture when kept (pass_toon.frag.glsl's locations), then the lines AOV
// (LinesAttachment).
std::vector<GLenum> ShadeFormats(const FramePlan& frame, bool capture) {
  std::vector<GLenum> formats = {frame.request->precision == ColorPrecision::Float16
                                     ? GLenum(GL_RGBA16F)
                                     : GLenum(GL_RGBA32F)};
  if (frame.Aovs()) formats.insert(formats.end(), {GL_RGBA32F, GL_RGBA32F, GL_R32F});
  if (capture) formats.insert(formats.end(), {GL_RGBA32F, GL_RGBA32F, GL_RGBA32F, GL_R32F});
  if (frame.aovLines) formats.push_back(GL_RG32F);
  return formats;
}

// The lines AOV is the last attachment of the shading and resolve targets (ShadeFormats).
int LinesAttachment(const GlFramebuffer& target) { return target.ColorCount() - 1; }

// The camera uniforms of pass_view.glsl. Positions are drawn relative to the eye, so the eye
// is the origin.
void SetViewUniforms(const GlProgram& program, const glm::mat4& viewRotation, bool orthographic) {
  program.SetUniform("uView", viewRotation);
  program.SetUniform("uEye", glm::vec3(0.0f));
  program.SetUniform("uViewForward", -glm::vec3(glm::inverse(viewRotation)[2]));
  program.SetUniform("uOrthographic", orthographic ? 1 : 0);
}

// The camera's clipping planes for pass_mesh.vert.glsl, and GL's clip distances enabled for
// as many of them as there are (all disabled when there are none).
void SetClipPlanes(const GlProgram& program, const std::vector<glm::vec4>& planes) {
  std::vector<glm::vec4> padded = planes;
  padded.resize(kMaxClipPlanes, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  program.SetUniform("uClipPlanes", padded);
}
void EnableClipDistances(int count) {
  for (int i = 0; i < kMaxClipPlanes; ++i) {
    if (i < count)
      glEnable(GLenum(GL_CLIP_DISTANCE0 + i));
    else
      glDisable(GLenum(GL_CLIP_DISTANCE0 + i));
  }
}

bool Mirrors(const glm::dmat4& model) { return glm::determinant(glm::dmat3(model)) < 0.0; }

// Back faces of single-sided prims are culled (USD's doubleSided = false); a mirroring
// transform flips which winding faces the camera.
void SetFaceCulling(const MeshPrim& mesh, bool mirrored) {
  if (mesh.IsDoubleSided()) {
    glDisable(GL_CULL_FACE);
    return;
  }
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(mirrored ? GL_CW : GL_CCW);
}
void SetFaceCulling(const MeshPrim& mesh, const glm::dmat4& model) {
  SetFaceCulling(mesh, Mirrors(model));
}

// pass_opacity.glsl's uniforms and texture (unit 4: the shading pass uses 0-3).
void BindOpacity(const GlProgram& program, const MaterialPrim& material,
                 const GpuTexture* texture) {
  material.SetOpacityUniforms(program);
  if (texture) ImagePass::BindTexture(program, "uOpacityTexture", 4, texture->id());
}

}  // namespace

namespace {
// One material range of a mesh: a plain draw with the model uniforms, or one instanced draw
// per winding (mirroring instances cull the other faces) reading the instance buffer.
void DrawRange(const GlProgram& program, const MeshPrim& mesh, const glm::dmat4& model,
               const MaterialRange& range, const InstanceCounts* counts) {
  if (!counts) {
    program.SetUniform("uInstanced", 0);
    program.SetUniform("uModel", glm::mat4(model));
    program.SetUniform("uNormalMatrix", glm::mat3(glm::inverseTranspose(glm::dmat3(model))));
    SetFaceCulling(mesh, model);
    mesh.gpu()->Draw(range.firstIndex, range.indexCount);
    return;
  }
  program.SetUniform("uInstanced", 1);
  if (counts->upright) {
    SetFaceCulling(mesh, false);
    mesh.gpu()->DrawInstanced(range.firstIndex, range.indexCount, 0, counts->upright);
  }
  if (counts->mirrored) {
    SetFaceCulling(mesh, true);
    mesh.gpu()->DrawInstanced(range.firstIndex, range.indexCount, counts->upright,
                              counts->mirrored);
  }
}
}  // namespace

void RenderDelegate::PrepareIds(const RenderIndex& index, FramePlan& frame, FrameStats& stats,
                                RenderResult* result) {
  // Ids follow the index's mesh order; an instance's gprims (a prototype subtree) share the
  // instance's id, so the AOV names instances, not prototype parts.
  result->primPaths.clear();
  std::map<std::string, float> instanceIds;
  std::vector<GpuInstance> buffer, mirrored;
  for (const auto& [path, mesh] : index.meshes()) {
    if (!mesh->IsInstanced()) {
      result->primPaths.push_back(path);
      frame.primIds[mesh.get()] = float(result->primPaths.size());
      continue;
    }
    buffer.clear();
    mirrored.clear();
    for (const MeshInstance& inst : mesh->instances()) {
      auto [it, added] = instanceIds.emplace(inst.name, float(result->primPaths.size() + 1));
      if (added) result->primPaths.push_back(inst.name);
      const glm::dmat4 model = glm::translate(glm::dmat4(1.0), -frame.eye) * inst.world;
      GpuInstance g;
      g.model = glm::mat4(model);
      g.normalMatrix = glm::mat4(glm::mat3(glm::inverseTranspose(glm::dmat3(model))));
      g.id = glm::vec4(it->second, 0.0f, 0.0f, 0.0f);
      (Mirrors(model) ? mirrored : buffer).push_back(g);
    }
    if (!mesh->IsValid() || !mesh->IsVisible()) continue;
    frame.instanceCounts[mesh.get()] = {uint32_t(buffer.size()), uint32_t(mirrored.size())};
    buffer.insert(buffer.end(), mirrored.begin(), mirrored.end());
    stats.uploadedBytes += mesh->gpu()->UpdateInstances(buffer);
    stats.instances += int(buffer.size());
    ++stats.instancedMeshes;
  }
}

std::unique_ptr<RenderDelegate> RenderDelegate::Create(std::string* error) {
  std::unique_ptr<RenderDelegate> rd(new RenderDelegate());
  rd->context_ = EglContext::Create(error);
  if (!rd->context_) return nullptr;
  rd->shaders_ = std::make_unique<ShaderCache>();
  rd->image_ = std::make_unique<ImagePass>();
  rd->edgeField_ = std::make_unique<EdgeFieldPass>();
  rd->lines_ = std::make_unique<LinePass>();
  return rd;
}

RenderDelegate::~RenderDelegate() {
  // GL objects go before the context that owns them, deleted in it (another renderer's context
  // may be current).
  if (context_) context_->MakeCurrent(nullptr);
  textures_.clear();
  geometryBuffer_ = GlFramebuffer();
  shadeTarget_ = GlFramebuffer();
  resolveTarget_ = GlFramebuffer();
  edgeField_.reset();
  lines_.reset();
  image_.reset();
  shaders_.reset();
}

bool RenderDelegate::UploadMeshes(const RenderIndex& index, FrameStats& stats) {
  bool any = false;
  for (const auto& [path, mesh] : index.meshes()) {
    if (!mesh->IsValid()) continue;
    uint32_t changed = mesh->changedAttributes();
    if (!mesh->gpu()) {
      mesh->SetGpu(std::make_unique<GpuMesh>());
      changed = ~0u;
    }
    if (changed) stats.uploadedBytes += mesh->gpu()->Update(mesh->drawData(), changed);
    any = any || changed;
    mesh->ClearChanged();
  }
  return any;
}

const GpuTexture* RenderDelegate::TextureFor(const std::string& path, TextureRole role,
                                             Diagnostics& diag, FrameStats& stats, GpuFilter filter,
                                             bool repeat) {
  if (path.empty()) return nullptr;
  const std::string key = (role == TextureRole::Color ? "color:" : "data:") +
                          std::to_string(int(filter)) + (repeat ? "r:" : "c:") + path;
  auto it = textures_.find(key);
  if (it != textures_.end()) return it->second.get();
  std::unique_ptr<GpuTexture>& slot = textures_[key];
  try {
    if (std::optional<Texture> texture = Texture::Load(path, role, diag)) {
      slot = std::make_unique<GpuTexture>(*texture, filter, repeat);
      stats.uploadedBytes += slot->bytes();
    }
  } catch (const std::bad_alloc&) {
    diag.Error({path, 0, 0, ""}, "out of memory loading the texture; it is not used");
  }
  return slot.get();  // null (and kept null) for a texture that failed to load
}

bool RenderDelegate::DrawGeometryBuffer(const RenderIndex& index, const FramePlan& frame,
                                        Diagnostics& diag, FrameStats& stats, std::string* error) {
  // Lines tell prims apart too: the material target holds the prim ids beside the material's.
  const std::vector<GLenum> formats = {GL_RGBA32F,
                                       frame.lines ? GLenum(GL_RG32F) : GLenum(GL_R32F)};
  if (!geometryBuffer_.Ensure(frame.internalWidth, frame.internalHeight, formats, true, error))
    return false;
  const GlProgram* program =
      shaders_->Get("pass_mesh.vert.glsl", "pass_gbuffer.frag.glsl", {}, error);
  if (!program) return false;
  geometryBuffer_.Bind();
  geometryBuffer_.ClearColor(0, glm::vec4(0.0f));
  geometryBuffer_.ClearColor(1, glm::vec4(-1.0f, 0.0f, 0.0f, 0.0f));
  geometryBuffer_.ClearDepth();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  auto use = [&](const GlProgram& p) {
    p.Use();
    p.SetUniform("uViewProjection", frame.viewProjection);
    SetViewUniforms(p, frame.viewRotation, frame.camera.orthographic);
    SetClipPlanes(p, frame.camera.clipPlanes);
  };
  use(*program);
  EnableClipDistances(int(frame.camera.clipPlanes.size()));
  for (const auto& [path, mesh] : index.meshes()) {
    if (!mesh->IsValid() || !mesh->IsVisible()) continue;
    const glm::dmat4 model = glm::translate(glm::dmat4(1.0), -frame.eye) * mesh->worldTransform();
    const MeshDrawData& draw = mesh->drawData();
    for (int a = 0; a < int(DrawAttribute::Count); ++a)
      if (draw.attributes[a].empty()) glVertexAttrib4fv(GLuint(a), &draw.constant[a].x);
    for (const MaterialRange& range : draw.ranges) {
      // Blended surfaces stay out of the edge field; a cutout's cut part is discarded.
      const OpacityMode mode = RangeOpacity(index, *mesh, range, false);
      if (mode == OpacityMode::Blend) continue;
      const GlProgram* drawn = program;
      if (mode == OpacityMode::Cutout) {
        const MaterialPrim& material = index.MaterialFor(range.materialPath);
        std::vector<std::string> defines;
        const GpuTexture* texture = OpacityVariant(material, mode, &defines, diag, stats);
        drawn = shaders_->Get("pass_mesh.vert.glsl", "pass_gbuffer.frag.glsl", defines, error);
        if (!drawn) return false;
        use(*drawn);
        BindOpacity(*drawn, material, texture);
      }
      auto id = frame.materialIds.find(range.materialPath);
      drawn->SetUniform("uMaterialId", id == frame.materialIds.end() ? 0.0f : id->second);
      auto primId = frame.primIds.find(mesh.get());
      drawn->SetUniform("uPrimId", primId == frame.primIds.end() ? 0.0f : primId->second);
      DrawRange(*drawn, *mesh, model, range, frame.CountsOf(*mesh));
      if (drawn != program) use(*program);
    }
  }
  EnableClipDistances(0);
  return true;
}

const GpuTexture* RenderDelegate::OpacityVariant(const MaterialPrim& material, OpacityMode mode,
                                                 std::vector<std::string>* defines,
                                                 Diagnostics& diag, FrameStats& stats) {
  if (mode == OpacityMode::Opaque) return nullptr;
  const SurfaceOpacity& opacity = material.opacity();
  defines->push_back("HDS_OPACITY");
  if (mode == OpacityMode::Cutout) defines->push_back("HDS_ALPHA_CUTOUT");
  if (opacity.fromDisplayOpacity) defines->push_back("HDS_DISPLAY_OPACITY");
  // The base colour's own image shares its upload: alpha is never decoded from sRGB.
  const TextureRole role =
      opacity.texture == material.diffuseTexture() ? TextureRole::Color : TextureRole::Data;
  const GpuTexture* texture = TextureFor(opacity.texture, role, diag, stats);
  if (texture) defines->push_back("HDS_OPACITY_TEXTURE");
  return texture;
}

const GlProgram* RenderDelegate::BindMaterial(const RenderIndex& index,
                                              const MaterialPrim& material, const FramePlan& frame,
                                              Diagnostics& diag, FrameStats& stats,
                                              std::string* error, OpacityMode mode) {
  std::vector<std::string> defines;
  if (frame.Aovs()) defines.push_back("HDS_AOVS");
  if (frame.request->bareLambert) {
    const GlProgram* program =
        shaders_->Get("pass_mesh.vert.glsl", "pass_lambert.frag.glsl", defines, error);
    if (program) {
      program->Use();
      program->SetUniform("uLightDirection",
                          frame.lights.empty() ? glm::vec3(0, 0, 1) : frame.lights[0].dw);
    }
    return program;
  }
  // Textures first: they decide the variant. A lit sphere without a readable diffuse map
  // renders as the toon fallback (the load already reported why).
  const GpuTexture* diffuse = nullptr;
  const GpuTexture* specular = nullptr;
  const GpuTexture* stroke = nullptr;
  if (material.IsLitSphere()) {
    const LitSphereMaterial& ls = material.material().litSphere;
    // Bilinear, level 0, as ShadeLitSpherePixel samples: the map coordinates jump across a few
    // pixels near N = -L and at silhouettes, where mip levels would blur the painted map.
    // RenderRequest::litSphereFilter overrides it (bench accuracy).
    static const GpuFilter kMapFilters[] = {GpuFilter::Bilinear, GpuFilter::Nearest,
                                            GpuFilter::Bilinear, GpuFilter::Trilinear,
                                            GpuFilter::Anisotropic};
    const GpuFilter mapFilter = kMapFilters[int(frame.request->litSphereFilter)];
    diffuse = TextureFor(ls.diffuseMap, TextureRole::Color, diag, stats, mapFilter, false);
    if (!diffuse) return BindMaterial(index, index.MaterialFor(""), frame, diag, stats, error);
    specular = TextureFor(ls.specularMap, TextureRole::Color, diag, stats, mapFilter, false);
    // Strokes keep their mip chain: st is smooth, so the level is too, and minified hatching
    // fades to 0.5 (no offset) instead of aliasing; where the stroke map is magnified this is
    // the reference's bilinear lookup.
    stroke = TextureFor(ls.strokeFile, TextureRole::Data, diag, stats, GpuFilter::Trilinear, true);
    if (specular) defines.push_back("HDS_SPECULAR_MAP");
    if (stroke) defines.push_back("HDS_STROKES");
  } else {
    diffuse = TextureFor(material.diffuseTexture(), TextureRole::Color, diag, stats);
    if (diffuse) defines.push_back("HDS_DIFFUSE_TEXTURE");
    if (material.usesToneEffects()) defines.push_back("HDS_TONE_EFFECTS");
    if (material.useDisplayColor()) defines.push_back("HDS_DISPLAY_COLOR");
  }
  const GpuTexture* opacity = OpacityVariant(material, mode, &defines, diag, stats);
  // Blended surfaces are not in the edge field (drawn after it).
  const bool edge = frame.edgeField && material.usesEdgeField() && mode != OpacityMode::Blend;
  if (edge) defines.push_back("HDS_EDGE_FIELD");
  if (frame.capture) {
    defines.push_back("HDS_SURFACE_CAPTURE");
    defines.push_back("HDS_CAPTURE_LOCATION " + std::to_string(frame.CaptureFirst()));
  }
  for (std::string& d : material.VariantDefines(frame.lights)) defines.push_back(std::move(d));
  const GlProgram* program =
      shaders_->Get("pass_mesh.vert.glsl", material.fragmentShader(), defines, error);
  if (!program) return nullptr;
  program->Use();
  material.SetUniforms(*program, frame.lights);
  if (material.IsLitSphere()) {
    ImagePass::BindTexture(*program, "uDiffuseMap", 0, diffuse->id());
    if (specular) ImagePass::BindTexture(*program, "uSpecularMap", 2, specular->id());
    if (stroke) ImagePass::BindTexture(*program, "uStrokeMap", 3, stroke->id());
  } else if (diffuse) {
    ImagePass::BindTexture(*program, "uDiffuseTexture", 0, diffuse->id());
  }
  if (mode != OpacityMode::Opaque) BindOpacity(*program, material, opacity);
  if (edge) {
    ImagePass::BindTexture(*program, "uEdgeDistance", 1, edgeField_->distance());
    program->SetUniform("uEdgeWidthPixels", material.EdgeWidthPixels(float(frame.internalHeight)));
  }
  return program;
}

bool RenderDelegate::DrawShading(const RenderIndex& index, const FramePlan& frame,
                                 Diagnostics& diag, FrameStats& stats, std::string* error) {
  if (!shadeTarget_.Ensure(frame.internalWidth, frame.internalHeight,
                           ShadeFormats(frame, frame.capture), true, error, frame.capture))
    return false;
  shadeTarget_.Bind();
  std::vector<bool> written = frame.Written();
  shadeTarget_.DrawOnly(written);  // also after a relight frame, which drew color only
  // The capture is read only where the stencil holds a material slot: it needs no clear.
  for (int i = 0; i < (frame.capture ? frame.CaptureFirst() : shadeTarget_.ColorCount()); ++i)
    if (written[i]) shadeTarget_.ClearColor(i, glm::vec4(0.0f));
  if (frame.aovLines) {  // cleared for frames without lines; the line pass draws it
    shadeTarget_.ClearColor(LinesAttachment(shadeTarget_), glm::vec4(0.0f));
    written[LinesAttachment(shadeTarget_)] = false;
    shadeTarget_.DrawOnly(written);
  }
  shadeTarget_.ClearDepth();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (frame.capture) {
    // Each pixel's stencil: the slot of the material of its nearest surface (0: background).
    shadeTarget_.ClearStencil(0);
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilMask(0xFF);
  }

  EnableClipDistances(int(frame.camera.clipPlanes.size()));
  for (const auto& [path, mesh] : index.meshes()) {
    if (!mesh->IsValid() || !mesh->IsVisible()) continue;
    const glm::dmat4 model = glm::translate(glm::dmat4(1.0), -frame.eye) * mesh->worldTransform();
    const MeshDrawData& draw = mesh->drawData();
    for (int a = 0; a < int(DrawAttribute::Count); ++a)
      if (draw.attributes[a].empty()) glVertexAttrib4fv(GLuint(a), &draw.constant[a].x);
    for (const MaterialRange& range : draw.ranges) {
      const OpacityMode mode = RangeOpacity(index, *mesh, range, frame.request->bareLambert);
      if (mode == OpacityMode::Blend) continue;  // the transparent pass draws it
      const GlProgram* program = BindMaterial(index, index.MaterialFor(range.materialPath), frame,
                                              diag, stats, error, mode);
      if (!program) return false;
      program->SetUniform("uViewProjection", frame.viewProjection);
      SetViewUniforms(*program, frame.viewRotation, frame.camera.orthographic);
      SetClipPlanes(*program, frame.camera.clipPlanes);
      program->SetUniform("uCameraAxes", glm::mat3(glm::inverse(frame.viewRotation)));
      auto primId = frame.primIds.find(mesh.get());
      program->SetUniform("uPrimId", primId == frame.primIds.end() ? 0.0f : primId->second);
      if (frame.capture)
        glStencilFunc(GL_ALWAYS, GLint(frame.materialIds.at(range.materialPath)), 0xFF);
      DrawRange(*program, *mesh, model, range, frame.CountsOf(*mesh));
    }
  }
  EnableClipDistances(0);
  glDisable(GL_STENCIL_TEST);
  return true;
}

bool RenderDelegate::DrawTransparent(const RenderIndex& index, const FramePlan& frame,
                                     Diagnostics& diag, FrameStats& stats, std::string* error) {
  std::vector<TransparentDraw> draws;
  for (const auto& [path, mesh] : index.meshes()) {
    if (!mesh->IsValid() || !mesh->IsVisible()) continue;
    for (const MaterialRange& range : mesh->drawData().ranges)
      if (RangeOpacity(index, *mesh, range, false) == OpacityMode::Blend)
        draws.push_back({mesh.get(), &range});
  }
  SortBackToFront(&draws, frame.eye);
  shadeTarget_.Bind();
  // Color only: depth and the AOVs stay the opaque surface's.
  shadeTarget_.DrawOnly({true});
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  // "Over" (hdsOver in hds_opacity.glsl): color by the source's opacity, alpha accumulated.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  EnableClipDistances(int(frame.camera.clipPlanes.size()));
  bool ok = true;
  for (const TransparentDraw& d : draws) {
    const MeshPrim& mesh = *d.mesh;
    const glm::dmat4 model = glm::translate(glm::dmat4(1.0), -frame.eye) * mesh.worldTransform();
    const MeshDrawData& draw = mesh.drawData();
    for (int a = 0; a < int(DrawAttribute::Count); ++a)
      if (draw.attributes[a].empty()) glVertexAttrib4fv(GLuint(a), &draw.constant[a].x);
    const GlProgram* program = BindMaterial(index, index.MaterialFor(d.range->materialPath), frame,
                                            diag, stats, error, OpacityMode::Blend);
    if (!program) {
      ok = false;
      break;
    }
    program->SetUniform("uViewProjection", frame.viewProjection);
    SetViewUniforms(*program, frame.viewRotation, frame.camera.orthographic);
    SetClipPlanes(*program, frame.camera.clipPlanes);
    program->SetUniform("uCameraAxes", glm::mat3(glm::inverse(frame.viewRotation)));
    auto primId = frame.primIds.find(&mesh);
    program->SetUniform("uPrimId", primId == frame.primIds.end() ? 0.0f : primId->second);
    DrawRange(*program, mesh, model, *d.range, frame.CountsOf(mesh));
  }
  EnableClipDistances(0);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  return ok;
}

const GlProgram* RenderDelegate::RelightProgram(const MaterialPrim& material,
                                                const FramePlan& frame, std::string* error) {
  std::vector<std::string> defines = material.VariantDefines(frame.lights);
  if (material.usesToneEffects()) defines.push_back("HDS_TONE_EFFECTS");
  // Untinted materials kept a tint of 1: not read back.
  if (material.useDisplayColor() || !material.diffuseTexture().empty())
    defines.push_back("HDS_CAPTURED_TINT");
  return shaders_->Get("pass_fullscreen.vert.glsl", "pass_toon_relight.frag.glsl", defines, error);
}

bool RenderDelegate::Relight(const RenderIndex& index, const FramePlan& frame, std::string* error) {
  shadeTarget_.Bind();
  // Color only; the AOVs and the capture stay as drawn. The background stays as cleared by the
  // frame that kept the capture: only kept pixels were written since.
  shadeTarget_.DrawOnly({true});
  const std::map<std::string, PixelRect> rects =
      MaterialRects(index, glm::dmat4(frame.viewProjection), frame.eye, frame.internalWidth,
                    frame.internalHeight);
  const char* inputs[kCaptureTargetCount] = {"uCapturePosition", "uCaptureNormal", "uCaptureTint",
                                             "uCaptureDetail"};
  // Each material shades the pixels whose stencil is its slot, inside its meshes' rectangle:
  // llvmpipe tests the stencil before shading and skips blocks where no pixel passes.
  glEnable(GL_STENCIL_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glEnable(GL_SCISSOR_TEST);
  bool ok = true;
  for (const auto& [path, slot] : frame.materialIds) {
    auto rect = rects.find(path);
    if (rect == rects.end() || rect->second.Empty()) continue;
    const MaterialPrim& material = index.MaterialFor(path);
    const GlProgram* program = RelightProgram(material, frame, error);
    if (!program) {
      ok = false;
      break;
    }
    program->Use();
    material.SetUniforms(*program, frame.lights);
    for (int i = 0; i < kCaptureTargetCount; ++i)
      ImagePass::BindTexture(*program, inputs[i], i,
                             shadeTarget_.ColorTexture(frame.CaptureFirst() + i));
    SetViewUniforms(*program, frame.viewRotation, frame.camera.orthographic);
    glStencilFunc(GL_EQUAL, GLint(slot), 0xFF);
    glScissor(rect->second.x0, rect->second.y0, rect->second.Width(), rect->second.Height());
    image_->Run(*program, shadeTarget_);
  }
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  return ok;
}

bool RenderDelegate::DrawLines(const RenderIndex& index, const FramePlan& frame, bool relit,
                               std::string* error) {
  LinePassInputs in;
  in.geometry = geometryBuffer_.ColorTexture(0);
  in.ids = geometryBuffer_.ColorTexture(1);
  in.styles.resize(1);  // slot 0: no material
  for (const auto& [path, slot] : frame.materialIds) {
    if (int(slot) >= int(in.styles.size())) in.styles.resize(int(slot) + 1);
    const sl::LineStyle& style = index.MaterialFor(path).lineStyle();
    in.styles[int(slot)] = style;
    if (sl::hdsDrawsLine(style, sl::HDS_LINE_CREASE))
      in.creaseCos = std::max(in.creaseCos, style.creaseCos);
  }
  in.projection = frame.camera.projection;
  in.viewRotation = frame.viewRotation;
  in.orthographic = frame.camera.orthographic;
  in.lights = frame.lights;
  in.widestLine = frame.widestLine;
  in.rect = LineMaterialRect(index, glm::dmat4(frame.viewProjection), frame.eye,
                             frame.internalWidth, frame.internalHeight)
                .Grown(int(std::ceil(0.5f * frame.widestLine)) + 1,
                       int(std::ceil(0.5f * frame.widestLine)) + 1);
  in.linesLocation = frame.aovLines ? LinesAttachment(shadeTarget_) : -1;
  in.relit = relit;
  return lines_->Run(*shaders_, *image_, shadeTarget_, in, error);
}

bool RenderDelegate::Resolve(const FramePlan& frame, std::string* error) {
  if (!resolveTarget_.Ensure(frame.width, frame.height, ShadeFormats(frame, false), false, error))
    return false;
  std::vector<std::string> defines;
  if (frame.Aovs()) defines.push_back("HDS_AOVS");
  if (frame.aovLines) {
    defines.push_back("HDS_LINES_AOV");
    defines.push_back("HDS_LINES_LOCATION " + std::to_string(LinesAttachment(resolveTarget_)));
  }
  const GlProgram* program =
      shaders_->Get("pass_fullscreen.vert.glsl", "pass_resolve.frag.glsl", defines, error);
  if (!program) return false;
  ImagePass::BindTexture(*program, "uColor", 0, shadeTarget_.ColorTexture(0));
  if (frame.Aovs()) {
    ImagePass::BindTexture(*program, "uNormal", 1, shadeTarget_.ColorTexture(1));
    ImagePass::BindTexture(*program, "uPosition", 2, shadeTarget_.ColorTexture(2));
    ImagePass::BindTexture(*program, "uId", 3, shadeTarget_.ColorTexture(3));
  }
  if (frame.aovLines)
    ImagePass::BindTexture(*program, "uLines", 4,
                           shadeTarget_.ColorTexture(LinesAttachment(shadeTarget_)));
  program->SetUniform("uFactor", frame.factor);
  // The requested AOVs only, as in the shading pass (the resolve target keeps no capture).
  std::vector<bool> written = {true};
  if (frame.Aovs())
    written.insert(written.end(), {frame.aovNormal, frame.aovPosition, frame.aovId});
  if (frame.aovLines) written.push_back(true);
  resolveTarget_.DrawOnly(written);
  image_->Run(*program, resolveTarget_);
  return true;
}

bool RenderDelegate::ReadBack(const FramePlan& frame, RenderResult* result, std::string* error) {
  const GlFramebuffer& source = frame.factor > 1 ? resolveTarget_ : shadeTarget_;
  const RenderRequest& request = *frame.request;
  const size_t n = size_t(frame.width) * frame.height;
  result->width = frame.width;
  result->height = frame.height;
  // Every buffer keeps its storage from the last frame: resizing to the same size writes nothing,
  // and ReadPixels fills a buffer of the right size in place (a 1080p AOV is 8-33 MB).
  auto size = [](std::vector<float>& v, bool wanted, size_t count) {
    if (wanted)
      v.resize(count);
    else
      v.clear();
  };
  size(result->normal, frame.aovNormal, 3 * n);
  size(result->depth, frame.aovPosition, n);
  size(result->position, request.Wants("position"), 3 * n);
  if (!source.ReadPixels(0, GL_RGBA, GL_FLOAT, &result->color, error)) return false;
  if (frame.aovNormal) {
    if (!source.ReadPixels(1, GL_RGBA, GL_FLOAT, &readNormal_, error)) return false;
    for (size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) result->normal[3 * i + c] = readNormal_[4 * i + c];
  }
  if (frame.aovPosition) {
    if (!source.ReadPixels(2, GL_RGBA, GL_FLOAT, &readPosition_, error)) return false;
    for (size_t i = 0; i < n; ++i) {
      result->depth[i] = readPosition_[4 * i + 3];
      if (request.Wants("position"))
        for (int c = 0; c < 3; ++c)  // drawn relative to the eye
          result->position[3 * i + c] = float(double(readPosition_[4 * i + c]) + frame.eye[c]);
    }
  }
  if (frame.aovId) {
    if (!source.ReadPixels(3, GL_RED, GL_FLOAT, &result->id, error)) return false;
  } else {
    result->id.clear();
  }
  if (frame.aovLines) {
    if (!source.ReadPixels(LinesAttachment(source), GL_RG, GL_FLOAT, &result->lines, error))
      return false;
  } else {
    result->lines.clear();
  }
  // d_E is per output pixel only without supersampling.
  if (frame.edgeField && frame.factor == 1)
    return edgeField_->distanceTarget().ReadPixels(0, GL_RED, GL_FLOAT, &result->edgeDistance,
                                                   error);
  result->edgeDistance.clear();
  return true;
}

bool RenderDelegate::Render(const RenderIndex& index, const RenderRequest& request,
                            FrameStats& stats, RenderResult* result, Diagnostics& diag) {
  using Clock = std::chrono::steady_clock;
  FramePlan frame;
  if (!PlanFrame(index, request, &frame, diag)) return false;
  stats.defaultLights = frame.defaultLights;

  std::string contextError;
  if (!context_->MakeCurrent(&contextError)) {  // one process may hold several renderers
    diag.Error({}, "cannot make the GL context current: " + contextError);
    return false;
  }
  EnableClipDistances(0);  // the passes that draw meshes enable the camera's own
  const size_t programsBefore = shaders_->size();
  auto start = Clock::now();
  const bool meshesChanged = UploadMeshes(index, stats);
  stats.AddTime("upload", FinishAndMeasure(start));
  PrepareIds(index, frame, stats, result);  // instances are drawn eye-relative

  // Relight when only lights changed since the capture was kept; keep one when the stage
  // varies nothing but its lights, so that its later frames can be relit.
  const bool relight =
      frame.relightable && !meshesChanged && capture_ && *capture_ == frame.captureKey;
  frame.capture = !relight && frame.relightable &&
                  (index.OnlyLightsVaryOverTime() || frame.request->expectLightEdits) &&
                  frame.materialIds.size() <= kMaxCaptureSlots;
  if (!relight) capture_.reset();  // drawing replaces what was kept

  std::string error;
  auto fail = [&](const std::string& what) {
    diag.Error({}, what + ": " + error);
    return false;
  };
  if (relight) {
    start = Clock::now();
    if (!Relight(index, frame, &error)) return fail("relight pass");
    stats.passes.push_back("relight");
    stats.AddTime("relight", FinishAndMeasure(start));
  } else if (frame.GeometryBuffer()) {
    start = Clock::now();
    if (!DrawGeometryBuffer(index, frame, diag, stats, &error)) return fail("g-buffer pass");
    stats.passes.push_back("gbuffer");
    stats.AddTime("gbuffer", FinishAndMeasure(start));
  }
  if (!relight && frame.edgeField) {
    start = Clock::now();
    // Only the edge materials' pixels read d_E: the field passes run around them.
    const PixelRect needed =
        request.edgeFieldReference
            ? PixelRect::Whole(frame.internalWidth, frame.internalHeight)
            : EdgeMaterialRect(index, glm::dmat4(frame.viewProjection), frame.eye,
                               frame.internalWidth, frame.internalHeight);
    if (!edgeField_->Run(*shaders_, *image_, geometryBuffer_.ColorTexture(0),
                         geometryBuffer_.ColorTexture(1), frame.internalWidth, frame.internalHeight,
                         frame.widestEdge, needed, !request.edgeFieldReference, frame.edgeSettings,
                         request.edgeMethod, frame.edgeSamples, &error))
      return fail("edge field pass");
    stats.passes.push_back("edgeField");
    stats.AddTime("edgeField", FinishAndMeasure(start));
  }

  if (!relight) {
    start = Clock::now();
    if (!DrawShading(index, frame, diag, stats, &error)) return fail("shading pass");
    stats.passes.push_back(request.bareLambert ? "lambert" : "shade");
    stats.AddTime(request.bareLambert ? "lambert" : "shade", FinishAndMeasure(start));
    if (frame.capture) {
      capture_ = frame.captureKey;
      // The relight programs of these lights, now: the later frames are expected to need them.
      for (const auto& [path, slot] : frame.materialIds)
        if (!RelightProgram(index.MaterialFor(path), frame, &error)) return fail("relight pass");
    }
  }

  if (frame.lines) {
    start = Clock::now();
    if (!DrawLines(index, frame, relight, &error)) return fail("line pass");
    stats.passes.push_back("lines");
    stats.AddTime("lines", FinishAndMeasure(start));
  }

  if (frame.transparent) {
    start = Clock::now();
    if (!DrawTransparent(index, frame, diag, stats, &error)) return fail("transparent pass");
    stats.passes.push_back("transparent");
    stats.AddTime("transparent", FinishAndMeasure(start));
  }

  if (frame.factor > 1) {
    start = Clock::now();
    if (!Resolve(frame, &error)) return fail("resolve pass");
    stats.passes.push_back("resolve");
    stats.AddTime("resolve", FinishAndMeasure(start));
  }

  start = Clock::now();
  if (!ReadBack(frame, result, &error)) return fail("read back");
  stats.AddTime("readback", FinishAndMeasure(start));
  stats.compiledPrograms = int(shaders_->size() - programsBefore);
  return true;
}

}  // namespace hds
