#include "delegate/line_pass.h"

#include <cmath>

#include "delegate/shading_uniforms.h"
#include "shading/line_style.h"

namespace hds {

namespace {

struct ScissorTo {
  explicit ScissorTo(const PixelRect& r) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(r.x0, r.y0, r.Width(), r.Height());
  }
  ~ScissorTo() { glDisable(GL_SCISSOR_TEST); }
};

}  // namespace

bool LinePass::Ensure(GlFramebuffer& fb, int width, int height, GLenum format,
                      std::string* error) {
  if (fb.IsValid() && fb.Width() == width && fb.Height() == height && fb.ColorFormat(0) == format)
    return true;
  return fb.Create(width, height, {format}, false, error);
}

void LinePass::UploadStyles(const std::vector<sl::LineStyle>& styles) {
  std::vector<glm::vec4> texels(styles.size() * kLineStyleTexels);
  std::vector<glm::vec4> column(kLineStyleTexels);
  for (size_t slot = 0; slot < styles.size(); ++slot) {
    PackLineStyle(styles[slot], column.data());
    for (int row = 0; row < kLineStyleTexels; ++row) texels[row * styles.size() + slot] = column[row];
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
  // With the last run's pixels: a relit frame redraws where the last frame's ink was.
  const PixelRect rect =
      PixelRect::Union(in.rect.ClampedTo(w, h), seeds_.Width() == w && seeds_.Height() == h
                                                    ? lastRect_
                                                    : PixelRect{});
  lastRect_ = in.rect.ClampedTo(w, h);
  if (rect.Empty() || reach <= 0) return true;
  if (!Ensure(seeds_, w, h, GL_RGBA32F, error) ||
      !Ensure(colorSource_, w, h, target.ColorFormat(0), error) ||
      !Ensure(styles_, int(in.styles.size()), kLineStyleTexels, GL_RGBA32F, error))
    return false;
  UploadStyles(in.styles);

  const GlProgram* seeds =
      shaders.Get("pass_fullscreen.vert.glsl", "pass_line_seeds.frag.glsl", {}, error);
  std::vector<std::string> defines;
  if (in.linesLocation >= 0)
    defines = {"HDS_LINES_AOV", "HDS_LINES_LOCATION " + std::to_string(in.linesLocation)};
  const GlProgram* lines =
      shaders.Get("pass_fullscreen.vert.glsl", "pass_lines.frag.glsl", defines, error);
  if (!seeds || !lines) return false;

  {  // Every edge a covered pixel can reach.
    ScissorTo scissor(rect.Grown(reach, reach).ClampedTo(w, h));
    seeds->Use();
    ImagePass::BindTexture(*seeds, "uGeometry", 0, in.geometry);
    ImagePass::BindTexture(*seeds, "uMaterial", 1, in.material);
    ImagePass::BindTexture(*seeds, "uPrim", 2, in.prim);
    ImagePass::BindTexture(*seeds, "uLineStyles", 3, styles_.ColorTexture(0));
    seeds->SetUniform("uProjection", in.projection);
    seeds->SetUniform("uWorldFromView", glm::transpose(glm::mat3(in.viewRotation)));
    seeds->SetUniform("uOrthographic", in.orthographic ? 1 : 0);
    seeds->SetUniform("uImageHeight", float(h));
    SetLightUniforms(*seeds, "uLights", in.lights);
    seeds->SetUniform("uLightCount", int(in.lights.size()));
    image.Run(*seeds, seeds_);
  }

  std::vector<bool> written = {true};
  if (in.linesLocation >= 0) {
    written.assign(in.linesLocation + 1, false);
    written.front() = written.back() = true;
  }
  target.Bind();
  target.DrawOnly(written);
  if (in.linesLocation >= 0) target.ClearColor(in.linesLocation, glm::vec4(0.0f));

  ScissorTo scissor(rect);
  glCopyImageSubData(target.ColorTexture(0), GL_TEXTURE_2D, 0, rect.x0, rect.y0, 0,
                     colorSource_.ColorTexture(0), GL_TEXTURE_2D, 0, rect.x0, rect.y0, 0,
                     rect.Width(), rect.Height(), 1);
  lines->Use();
  ImagePass::BindTexture(*lines, "uSeeds", 0, seeds_.ColorTexture(0));
  ImagePass::BindTexture(*lines, "uMaterial", 1, in.material);
  ImagePass::BindTexture(*lines, "uColorSource", 2, colorSource_.ColorTexture(0));
  ImagePass::BindTexture(*lines, "uLineStyles", 3, styles_.ColorTexture(0));
  lines->SetUniform("uReach", reach);
  image.Run(*lines, target);
  return true;
}

}  // namespace hds
