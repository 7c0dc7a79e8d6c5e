#include "delegate/edge_field_pass.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace hds {

namespace {

void SetThresholds(const GlProgram& p, const EdgeFieldSettings& s) {
  p.SetUniform("uThresholds.depth", s.depthThreshold);
  p.SetUniform("uThresholds.normalAngle", glm::radians(s.normalThreshold));
  p.SetUniform("uThresholds.materialId", s.materialId);
}

// The fast path keeps 2R + 1 row distances per column in registers (the radius is compiled
// in); wider fields take the plain passes.
constexpr int kMaxFastRadius = 64;
// Rows per seeds invocation (HDS_SEED_ROWS): 2 is slower, 4 to 16 measure alike.
constexpr int kSeedRows = 4;
constexpr int kLocalSize = 8;  // local_size_x of the edge compute programs

int Groups(int invocations) { return (invocations + kLocalSize - 1) / kLocalSize; }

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

PixelRect Intersection(const PixelRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// Fills `fb` with `value` outside `rect`, four strips instead of the whole target, but only
// inside `dirty` (what may hold anything else).
void ClearOutside(const GlFramebuffer& fb, const PixelRect& rect, const PixelRect& dirty,
                  float value) {
  const int w = fb.Width(), h = fb.Height();
  const PixelRect strips[4] = {rect.Empty() ? PixelRect::Whole(w, h) : PixelRect{0, 0, w, rect.y0},
                               PixelRect{0, rect.y1, w, h}, PixelRect{0, rect.y0, rect.x0, rect.y1},
                               PixelRect{rect.x1, rect.y0, w, rect.y1}};
  for (int i = 0; i < (rect.Empty() ? 1 : 4); ++i) {
    const PixelRect strip = Intersection(strips[i], dirty);
    if (strip.Empty()) continue;
    Scissor(strip);
    fb.ClearColor(0, glm::vec4(value));
  }
}

}  // namespace

void EdgeFieldPass::ClearField(float value) {
  // Outside the last frame's rectangle the field holds the last frame's "nothing in reach"
  // already: only that rectangle's part outside this one needs clearing (most frames: none).
  const bool kept = fieldValid_ && keptValue_ == value;
  ClearOutside(field_, fieldRect_,
               kept ? keptRect_ : PixelRect::Whole(field_.Width(), field_.Height()), value);
  fieldValid_ = true;
  keptValue_ = value;
  keptRect_ = fieldRect_;
}

bool EdgeFieldPass::Run(ShaderCache& shaders, const ImagePass& image, GLuint geometry,
                        GLuint material, int width, int height, float widthPixels,
                        const PixelRect& needed, bool shortcuts, const EdgeFieldSettings& settings,
                        EdgeFieldMethod method, int samples, std::string* error) {
  passNames_.clear();
  if (!field_.IsValid() || field_.Width() != width || field_.Height() != height)
    fieldValid_ = false;  // a new texture: nothing cleared yet
  if (!field_.Ensure(width, height, {GL_R32F}, false, error)) return false;
  const char* vs = "pass_fullscreen.vert.glsl";
  const int radius = int(std::ceil(widthPixels));
  // The field where it is read, and every pixel within its reach (radius + 1 covers the seeds
  // next to a silhouette on the background side), so the band around what is read is whole.
  fieldRect_ = needed.Grown(radius + 1, radius + 1).ClampedTo(width, height);
  ScissorScope scissor;
  if (method == EdgeFieldMethod::Sparse) {
    const GlProgram* p = shaders.Get(vs, "pass_edge_sparse.frag.glsl", {}, error);
    if (!p) return false;
    ClearField(widthPixels + 1.0f);
    ImagePass::BindTexture(*p, "uGeometry", 0, geometry);
    ImagePass::BindTexture(*p, "uMaterial", 1, material);
    SetThresholds(*p, settings);
    p->SetUniform("uSamples", samples);
    p->SetUniform("uWidthPixels", widthPixels);
    RunIn(image, *p, field_, fieldRect_);
    passNames_.push_back("edgeSparse");
    return true;
  }
  ClearField(float(radius + 1));
  // Each step reads its input up to `radius` away (columns: vertically; rows: horizontally), so
  // the earlier steps cover that much more and no step reads a value no step wrote this frame.
  const PixelRect rowRect = fieldRect_.Grown(0, radius).ClampedTo(width, height);
  const PixelRect seedRect = rowRect.Grown(radius, 0).ClampedTo(width, height);
  if (shortcuts && radius <= kMaxFastRadius)
    return RunFast(shaders, geometry, material, width, height, radius, rowRect, seedRect, settings,
                   error);

  // The plain passes: every pixel compares its four neighbours and searches its whole window.
  if (!seeds_.Ensure(width, height, {GL_R32F}, false, error) ||
      !rows_.Ensure(width, height, {GL_R32F}, false, error))
    return false;
  const GlProgram* seedProgram = shaders.Get(vs, "pass_edge_seeds.frag.glsl", {}, error);
  const GlProgram* rowProgram = shaders.Get(vs, "pass_edge_rows.frag.glsl", {}, error);
  const GlProgram* columnProgram = shaders.Get(vs, "pass_edge_columns.frag.glsl", {}, error);
  if (!seedProgram || !rowProgram || !columnProgram) return false;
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

bool EdgeFieldPass::RunFast(ShaderCache& shaders, GLuint geometry, GLuint material, int width,
                            int height, int radius, const PixelRect& rowRect,
                            const PixelRect& seedRect, const EdgeFieldSettings& settings,
                            std::string* error) {
  const std::vector<std::string> radiusDefine = {"HDS_EDGE_RADIUS " + std::to_string(radius)};
  const GlProgram* seedProgram = shaders.GetCompute(
      "pass_edge_seed_words.comp.glsl", {"HDS_SEED_ROWS " + std::to_string(kSeedRows)}, error);
  const GlProgram* rowProgram =
      shaders.GetCompute("pass_edge_row_words.comp.glsl", radiusDefine, error);
  const GlProgram* columnProgram =
      shaders.GetCompute("pass_edge_column_sweep.comp.glsl", radiusDefine, error);
  if (!seedProgram || !rowProgram || !columnProgram) return false;
  passNames_ = {"edgeSeeds", "edgeRows", "edgeColumns"};
  if (fieldRect_.Empty()) return true;  // cleared to "nothing in reach" already
  if (!seedWords_.Ensure((width + 31) / 32, height, {GL_R32UI}, false, error) ||
      !rowWords_.Ensure(width, height, {GL_R16UI}, false, error))
    return false;

  // Seeds: 32 pixels × kSeedRows rows per invocation, over the words covering seedRect.
  const int firstWord = seedRect.x0 / 32, words = (seedRect.x1 - 1) / 32 - firstWord + 1;
  const int blocks = (seedRect.Height() + kSeedRows - 1) / kSeedRows;
  ImagePass::BindTexture(*seedProgram, "uGeometry", 0, geometry);
  ImagePass::BindTexture(*seedProgram, "uMaterial", 1, material);
  SetThresholds(*seedProgram, settings);
  seedProgram->SetUniform("uFirst", glm::ivec2(firstWord, seedRect.y0));
  seedProgram->SetUniform("uCount", glm::ivec2(words, blocks));
  glBindImageTexture(0, seedWords_.ColorTexture(0), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
  seedProgram->Use();
  glDispatchCompute(GLuint(Groups(words)), GLuint(blocks), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);

  // Rows: one invocation per row of rowRect.
  ImagePass::BindTexture(*rowProgram, "uSeedWords", 0, seedWords_.ColorTexture(0));
  rowProgram->SetUniform("uRect", glm::ivec4(rowRect.x0, rowRect.y0, rowRect.x1, rowRect.y1));
  glBindImageTexture(0, rowWords_.ColorTexture(0), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R16UI);
  rowProgram->Use();
  glDispatchCompute(GLuint(Groups(rowRect.Height())), 1, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);

  // Columns: one invocation per column of the field rectangle.
  ImagePass::BindTexture(*columnProgram, "uRowDistance", 0, rowWords_.ColorTexture(0));
  columnProgram->SetUniform("uRect",
                            glm::ivec4(fieldRect_.x0, fieldRect_.y0, fieldRect_.x1, fieldRect_.y1));
  columnProgram->SetUniform("uHeight", height);
  glBindImageTexture(0, field_.ColorTexture(0), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  columnProgram->Use();
  glDispatchCompute(GLuint(Groups(fieldRect_.Width())), 1, 1);
  glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  // The field is read by the shading pass as a texture and read back through its framebuffer.
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT |
                  GL_PIXEL_BUFFER_BARRIER_BIT);
  return true;
}

}  // namespace hds
