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

// Tiles of the exact method's skip test: at least the search radius wide (so a seed in reach
// lies in a pixel's tile or its 8 neighbours), and not so small that the tile steps cost more
// than they save.
constexpr int kMinTileSize = 8;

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
                        const PixelRect& needed, bool shortcuts, const EdgeFieldSettings& settings,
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
  const GlProgram* nearProgram = shaders.Get(vs, "pass_edge_near_tiles.frag.glsl", {}, error);
  if (!seedProgram || !rowProgram || !columnProgram || !nearProgram) return false;
  ClearOutside(field_, fieldRect_, float(radius + 1));
  // Each step reads its input up to `radius` away (columns: vertically; rows: horizontally), so
  // the earlier steps cover that much more and no pass reads a texel no pass wrote this frame.
  // Seeds mark their tiles; tiles are cleared each frame, so only this frame's seeds count.
  const int tile = std::max(radius, kMinTileSize);
  const int tilesX = (width + tile - 1) / tile, tilesY = (height + tile - 1) / tile;
  if (!Ensure(tiles_, tilesX, tilesY, error) || !Ensure(nearTiles_, tilesX, tilesY, error))
    return false;
  const PixelRect rowRect = fieldRect_.Grown(0, radius).ClampedTo(width, height);
  const PixelRect seedRect = rowRect.Grown(radius, 0).ClampedTo(width, height);

  Scissor(PixelRect::Whole(tilesX, tilesY));
  tiles_.ClearColor(0, glm::vec4(0.0f));  // tiny; the seeds mark theirs
  glBindImageTexture(0, tiles_.ColorTexture(0), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  ImagePass::BindTexture(*seedProgram, "uGeometry", 0, geometry);
  ImagePass::BindTexture(*seedProgram, "uMaterial", 1, material);
  SetThresholds(*seedProgram, settings);
  seedProgram->SetUniform("uTileSize", tile);
  seedProgram->SetUniform("uSkipBackground", shortcuts);
  RunIn(image, *seedProgram, seeds_, seedRect);
  glBindImageTexture(0, 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);  // the marks are read as a texture next

  Scissor(PixelRect::Whole(tilesX, tilesY));
  if (shortcuts) {
    ImagePass::BindTexture(*nearProgram, "uTiles", 0, tiles_.ColorTexture(0));
    RunIn(image, *nearProgram, nearTiles_, PixelRect::Whole(tilesX, tilesY));
  } else {
    nearTiles_.ClearColor(0, glm::vec4(1.0f));  // every tile searched
  }

  ImagePass::BindTexture(*rowProgram, "uSeeds", 0, seeds_.ColorTexture(0));
  ImagePass::BindTexture(*rowProgram, "uNearTiles", 1, nearTiles_.ColorTexture(0));
  rowProgram->SetUniform("uTileSize", tile);
  rowProgram->SetUniform("uRadius", radius);
  RunIn(image, *rowProgram, rows_, rowRect);

  ImagePass::BindTexture(*columnProgram, "uRowDistance", 0, rows_.ColorTexture(0));
  ImagePass::BindTexture(*columnProgram, "uNearTiles", 1, nearTiles_.ColorTexture(0));
  columnProgram->SetUniform("uTileSize", tile);
  columnProgram->SetUniform("uRadius", radius);
  RunIn(image, *columnProgram, field_, fieldRect_);
  passNames_ =
      shortcuts ? std::vector<std::string>{"edgeSeeds", "edgeNearTiles", "edgeRows", "edgeColumns"}
                : std::vector<std::string>{"edgeSeeds", "edgeRows", "edgeColumns"};
  return true;
}

}  // namespace hds
