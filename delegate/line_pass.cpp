#include "delegate/line_pass.h"

#include <cmath>

#include "delegate/shading_uniforms.h"
#include "shading/line_style.h"

namespace hds {

namespace {

constexpr int kTile = 8;  // pixels per side of a pass_line_tiles.frag.glsl texel

struct ScissorTo {
  explicit ScissorTo(const PixelRect& r) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(r.x0, r.y0, r.Width(), r.Height());
  }
  ~ScissorTo() { glDisable(GL_SCISSOR_TEST); }
};

}  // namespace

void LinePass::BindGeometry(const GlProgram& program, const LinePassInputs& in) {
  ImagePass::BindTexture(program, "uGeometry", 0, in.geometry);
  ImagePass::BindTexture(program, "uIds", 1, in.ids);
}

void LinePass::UploadStyles(const std::vector<sl::LineStyle>& styles) {
  std::vector<glm::vec4> texels(styles.size() * kLineStyleTexels);
  std::vector<glm::vec4> column(kLineStyleTexels);
  for (size_t slot = 0; slot < styles.size(); ++slot) {
    PackLineStyle(styles[slot], column.data());
    for (int row = 0; row < kLineStyleTexels; ++row)
      texels[row * styles.size() + slot] = column[row];
  }
  glBindTexture(GL_TEXTURE_2D, styles_.ColorTexture(0));
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, GLsizei(styles.size()), kLineStyleTexels, GL_RGBA,
                  GL_FLOAT, texels.data());
  glBindTexture(GL_TEXTURE_2D, 0);
}

bool LinePass::Run(ShaderCache& shaders, const ImagePass& image, const GlFramebuffer& target,
                   const LinePassInputs& in, std::string* error) {
  const int w = target.Width(), h = target.Height();
  const int reach = int(std::ceil(0.5f * in.widestLine));
  const PixelRect rect = in.rect.ClampedTo(w, h);
  // A relit frame's background keeps the last frame's ink, which lay inside the last rectangle.
  const PixelRect cleared = PixelRect::Union(rect, lastRect_.ClampedTo(w, h));
  lastRect_ = rect;
  const int tilesW = (w + kTile - 1) / kTile, tilesH = (h + kTile - 1) / kTile;
  const std::vector<GLenum> workFormats = {GL_RGBA16F, target.ColorFormat(0), GL_RG32F};
  if (!work_.Ensure(w, h, workFormats, true, error, true) ||
      !tiles_.Ensure(tilesW, tilesH, {GL_R8}, false, error) ||
      !styles_.Ensure(int(in.styles.size()), kLineStyleTexels, {GL_RGBA32F}, false, error))
    return false;
  UploadStyles(in.styles);

  const bool aov = in.linesLocation >= 0;
  const std::string vertex = "pass_fullscreen.vert.glsl";
  const GlProgram* candidates = shaders.Get(vertex, "pass_line_candidates.frag.glsl", {}, error);
  const GlProgram* seeds = shaders.Get(vertex, "pass_line_seeds.frag.glsl", {}, error);
  const GlProgram* tiles = shaders.Get(vertex, "pass_line_tiles.frag.glsl", {}, error);
  const GlProgram* mark =
      shaders.Get(vertex, "pass_line_tiles.frag.glsl", {"HDS_LINE_MARK"}, error);
  const GlProgram* lines = shaders.Get(
      vertex, "pass_lines.frag.glsl",
      aov ? std::vector<std::string>{"HDS_LINES_AOV"} : std::vector<std::string>{}, error);
  // Compiled on every frame, so that a relit frame compiles nothing.
  const GlProgram* clear = shaders.Get(vertex, "pass_clear_color.frag.glsl", {}, error);
  if (!candidates || !seeds || !tiles || !mark || !lines || !clear) return false;

  if (aov) {
    std::vector<bool> written(in.linesLocation + 1, false);
    written.back() = true;
    target.DrawOnly(written);
    target.ClearColor(in.linesLocation, glm::vec4(0.0f));
  }
  if (in.relit && !cleared.Empty()) {
    ScissorTo scissor(cleared);
    target.DrawOnly({true});
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    image.Run(*clear, target);
    glDisable(GL_STENCIL_TEST);
  }
  if (rect.Empty() || reach <= 0) return true;

  // The steps draw into work_ under its stencil, which the shaders set: 1 marks the seed
  // candidates, then 2 the pixels of tiles a line reaches. llvmpipe shades no block the stencil
  // test rejects whole.
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0xFF);
  {  // Every edge a covered pixel can reach.
    const PixelRect seeded = rect.Grown(reach, reach).ClampedTo(w, h);
    ScissorTo scissor(seeded);
    work_.Bind();
    work_.DrawOnly({true});  // the candidates step clears the seeds
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    candidates->Use();
    BindGeometry(*candidates, in);
    candidates->SetUniform("uCreaseCos", in.creaseCos);
    image.Run(*candidates, work_);

    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    seeds->Use();
    BindGeometry(*seeds, in);
    ImagePass::BindTexture(*seeds, "uLineStyles", 3, styles_.ColorTexture(0));
    seeds->SetUniform("uProjection", in.projection);
    seeds->SetUniform("uWorldFromView", glm::transpose(glm::mat3(in.viewRotation)));
    seeds->SetUniform("uOrthographic", in.orthographic ? 1 : 0);
    seeds->SetUniform("uImageHeight", float(h));
    SetLightUniforms(*seeds, "uLights", in.lights);
    seeds->SetUniform("uLightCount", int(in.lights.size()));
    image.Run(*seeds, work_);
  }
  glDisable(GL_STENCIL_TEST);
  {
    const PixelRect tileRect = {rect.x0 / kTile, rect.y0 / kTile, (rect.x1 + kTile - 1) / kTile,
                                (rect.y1 + kTile - 1) / kTile};
    ScissorTo scissor(tileRect);
    tiles->Use();
    ImagePass::BindTexture(*tiles, "uSeeds", 0, work_.ColorTexture(0));
    tiles->SetUniform("uReach", reach);
    tiles->SetUniform("uTile", kTile);
    image.Run(*tiles, tiles_);
  }

  ScissorTo scissor(rect);
  glEnable(GL_STENCIL_TEST);
  work_.Bind();
  work_.DrawOnly({});
  glStencilFunc(GL_ALWAYS, 0, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  mark->Use();
  ImagePass::BindTexture(*mark, "uTiles", 0, tiles_.ColorTexture(0));
  mark->SetUniform("uTile", kTile);
  image.Run(*mark, work_);

  // The lines step writes the colour with its ink (and the AOV) into work_, over a copy of the
  // shaded colour, reading the shaded colour from the target; the result is copied back.
  auto copy = [&](GLuint from, GLuint to) {
    glCopyImageSubData(from, GL_TEXTURE_2D, 0, rect.x0, rect.y0, 0, to, GL_TEXTURE_2D, 0, rect.x0,
                       rect.y0, 0, rect.Width(), rect.Height(), 1);
  };
  copy(target.ColorTexture(0), work_.ColorTexture(1));
  if (aov) {
    work_.DrawOnly({false, false, true});
    work_.ClearColor(2, glm::vec4(0.0f));
  }
  work_.DrawOnly({false, true, aov});
  glStencilFunc(GL_EQUAL, 2, 0xFF);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  lines->Use();
  ImagePass::BindTexture(*lines, "uSeeds", 0, work_.ColorTexture(0));
  ImagePass::BindTexture(*lines, "uIds", 1, in.ids);
  ImagePass::BindTexture(*lines, "uColorSource", 2, target.ColorTexture(0));
  ImagePass::BindTexture(*lines, "uLineStyles", 3, styles_.ColorTexture(0));
  lines->SetUniform("uReach", reach);
  image.Run(*lines, work_);
  glDisable(GL_STENCIL_TEST);
  copy(work_.ColorTexture(1), target.ColorTexture(0));
  if (aov) copy(work_.ColorTexture(2), target.ColorTexture(in.linesLocation));
  return true;
}

}  // namespace hds
