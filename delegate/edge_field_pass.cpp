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

}  // namespace

bool EdgeFieldPass::Ensure(GlFramebuffer& fb, int width, int height, std::string* error) {
  if (fb.IsValid() && fb.Width() == width && fb.Height() == height) return true;
  return fb.Create(width, height, {GL_R32F}, false, error);
}

bool EdgeFieldPass::Run(ShaderCache& shaders, const ImagePass& image, GLuint geometry,
                        GLuint material, int width, int height, float widthPixels,
                        const EdgeFieldSettings& settings, EdgeFieldMethod method, int samples,
                        std::string* error) {
  passNames_.clear();
  if (!Ensure(field_, width, height, error)) return false;
  const char* vs = "pass_fullscreen.vert.glsl";
  if (method == EdgeFieldMethod::Sparse) {
    const GlProgram* p = shaders.Get(vs, "pass_edge_sparse.frag.glsl", {}, error);
    if (!p) return false;
    ImagePass::BindTexture(*p, "uGeometry", 0, geometry);
    ImagePass::BindTexture(*p, "uMaterial", 1, material);
    SetThresholds(*p, settings);
    p->SetUniform("uSamples", samples);
    p->SetUniform("uWidthPixels", widthPixels);
    image.Run(*p, field_);
    passNames_.push_back("edgeSparse");
    return true;
  }
  if (!Ensure(seeds_, width, height, error) || !Ensure(rows_, width, height, error)) return false;
  const int radius = int(std::ceil(widthPixels));
  const GlProgram* seedProgram = shaders.Get(vs, "pass_edge_seeds.frag.glsl", {}, error);
  const GlProgram* rowProgram = shaders.Get(vs, "pass_edge_rows.frag.glsl", {}, error);
  const GlProgram* columnProgram = shaders.Get(vs, "pass_edge_columns.frag.glsl", {}, error);
  if (!seedProgram || !rowProgram || !columnProgram) return false;

  ImagePass::BindTexture(*seedProgram, "uGeometry", 0, geometry);
  ImagePass::BindTexture(*seedProgram, "uMaterial", 1, material);
  SetThresholds(*seedProgram, settings);
  image.Run(*seedProgram, seeds_);

  ImagePass::BindTexture(*rowProgram, "uSeeds", 0, seeds_.ColorTexture(0));
  rowProgram->SetUniform("uRadius", radius);
  image.Run(*rowProgram, rows_);

  ImagePass::BindTexture(*columnProgram, "uRowDistance", 0, rows_.ColorTexture(0));
  columnProgram->SetUniform("uRadius", radius);
  image.Run(*columnProgram, field_);
  passNames_ = {"edgeSeeds", "edgeRows", "edgeColumns"};
  return true;
}

}  // namespace hds
