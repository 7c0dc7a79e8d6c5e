#include "delegate/edge_field_pass.h"

#include <cmath>
#include <glm/glm.hpp>

namespace hds {

namespace {

void SetThresholds(const GlProgram& p, const EdgeFieldSettings& s) {
  p.SetUniform("uThresholds.depth", s.depthThreshold);
  p.SetUniform("uThresholds.normalAngle", glm::radians(s.normalThreshold));
  p.SetUniform("uThresholds.materialId", s.materialId);
}

void Scissor(const PixelRect& r) { glScissor(r.x0, r.y0, r.Width(), r.Height()); }

// The scissor test clips the fullscreen passes (and clears) to one rectangle; off again on
// every way out, since later passes clear and draw whole targets.
struct ScissorScope {
  ScissorScope() { glEnable(GL_SCISSOR_TEST); }
  ~ScissorScope() { glDisable(GL_SCISSOR_TEST); }
};

// `program` over the pixels of `rect` only.
void RunIn(const ImagePass& image, const GlProgram& program, const GlFramebuffer& target,
           const PixelRect& rect) {
  if (rect.Empty()) return;
  Scissor(rect);
  image.Run(program, target);
}

// Fills `fb` with `value` outside `rect`: four strips instead of the whole target.
void ClearOutside(const GlFramebuffer& fb, const PixelRect& rect, float value) {
  const int w = fb.Width(), h = fb.Height();
  if (rect.Empty()) {
    Scissor(PixelRect::Whole(w, h));
    fb.ClearColor(0, glm::vec4(value));
    return;
  }
  for (const PixelRect& strip :
       {PixelRect{0, 0, w, rect.y0}, PixelRect{0, rect.y1, w, h},
        PixelRect{0, rect.y0, rect.x0, rect.y1}, PixelRect{rect.x1, rect.y0, w, rect.y1}}) {
    if (strip.Empty()) continue;
    Scissor(strip);
    fb.ClearColor(0, glm::vec4(value));
  }
}

}  // namespace

bool EdgeFieldPass::Ensure(GlFramebuffer& fb, int width, int height, std::string* error) {
  if (fb.IsValid() && fb.Width() == width && fb.Height() == height) return true;
  return fb.Create(width, height, {GL_R32F}, false, error);
}

bool EdgeFieldPass::Run(ShaderCache& shaders, const ImagePass& image, GLuint geometry,
                        GLuint material, int width, int height, float widthPixels,
                        const PixelRect& needed, const EdgeFieldSettings& settings,
                        EdgeFieldMethod method, int samples, std::string* error) {
  passNames_.clear();
  if (!Ensure(field_, width, height, error)) return false;
  const char* vs = "pass_fullscreen.vert.glsl";
  const int radius = int(std::ceil(widthPixels));
  // The field where it is read, and every pixel within its reach (radius + 1 covers the seeds
  // next to a silhouette on the background side), so the band around what is read is whole.
  fieldRect_ = needed.Grown(radius + 1, radius + 1).ClampedTo(width, height);
  ScissorScope scissor;
  if (method == EdgeFieldMethod::Sparse) {
    const GlProgram* p = shaders.Get(vs, "pass_edge_sparse.frag.glsl", {}, error);
    if (!p) return false;
    ClearOutside(field_, fieldRect_, widthPixels + 1.0f);
    ImagePass::BindTexture(*p, "uGeometry", 0, geometry);
    ImagePass::BindTexture(*p, "uMaterial", 1, material);
    SetThresholds(*p, settings);
    p->SetUniform("uSamples", samples);
    p->SetUniform("uWidthPixels", widthPixels);
    RunIn(image, *p, field_, fieldRect_);
    passNames_.push_back("edgeSparse");
    return true;
  }
  if (!Ensure(seeds_, width, height, error) || !Ensure(rows_, width, height, error)) return false;
  const GlProgram* seedProgram = shaders.Get(vs, "pass_edge_seeds.frag.glsl", {}, error);
  const GlProgram* rowProgram = shaders.Get(vs, "pass_edge_rows.frag.glsl", {}, error);
  const GlProgram* columnProgram = shaders.Get(vs, "pass_edge_columns.frag.glsl", {}, error);
  if (!seedProgram || !rowProgram || !columnProgram) return false;
  ClearOutside(field_, fieldRect_, float(radius + 1));
  // Each step reads its input up to `radius` away (columns: vertically; rows: horizontally), so
  // the earlier steps cover that much more and no pass reads a texel no pass wrote this frame.
  const PixelRect rowRect = fieldRect_.Grown(0, radius).ClampedTo(width, height);
  const PixelRect seedRect = rowRect.Grown(radius, 0).ClampedTo(width, height);

  ImagePass::BindTexture(*seedProgram, "uGeometry", 0, geometry);
  ImagePass::BindTexture(*seedProgram, "uMaterial", 1, material);
  SetThresholds(*seedProgram, settings);
  RunIn(image, *seedProgram, seeds_, seedRect);

  ImagePass::BindTexture(*rowProgram, "uSeeds", 0, seeds_.ColorTexture(0));
  rowProgram->SetUniform("uRadius", radius);
  RunIn(image, *rowProgram, rows_, rowRect);

  ImagePass::BindTexture(*columnProgram, "uRowDistance", 0, rows_.ColorTexture(0));
  columnProgram->SetUniform("uRadius", radius);
  RunIn(image, *columnProgram, field_, fieldRect_);
  passNames_ = {"edgeSeeds", "edgeRows", "edgeColumns"};
  return true;
}

}  // namespace hds
