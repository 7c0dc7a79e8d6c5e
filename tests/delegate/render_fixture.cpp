#include "render_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "schemas/usda_parser.h"

namespace hds::test {

RenderDelegate& SharedDelegate() {
  static std::unique_ptr<RenderDelegate> delegate = [] {
    std::string error;
    auto d = RenderDelegate::Create(&error);
    if (!d) ADD_FAILURE() << "no EGL context: " << error;
    return d;
  }();
  if (!delegate) std::abort();
  return *delegate;
}

std::unique_ptr<StageRender> StageRender::FromText(const std::string& usda, Diagnostics& diag,
                                                   IncludedPurposes purposes) {
  std::shared_ptr<Layer> layer = ParseUsda(usda, "test.usda", diag);
  if (!layer) return nullptr;
  std::shared_ptr<Stage> stage = Stage::FromLayer(layer, diag);
  if (!stage) return nullptr;
  auto r = std::make_unique<StageRender>();
  r->session_ = std::make_unique<RenderSession>(stage, SharedDelegate(), SessionOptions{purposes});
  return r;
}

std::unique_ptr<StageRender> StageRender::FromFile(const std::string& path, Diagnostics& diag,
                                                   IncludedPurposes purposes) {
  std::shared_ptr<Stage> stage = Stage::Open(path, diag);
  if (!stage) return nullptr;
  auto r = std::make_unique<StageRender>();
  r->session_ = std::make_unique<RenderSession>(stage, SharedDelegate(), SessionOptions{purposes});
  return r;
}

bool StageRender::Render(double frame, const RenderRequest& request, RenderedFrame* out,
                         int levelOverride) {
  out->stats = FrameStats{};
  out->stats.frame = frame;
  session_->SetLevelOverride(levelOverride);
  return session_->Render(frame, request, out->stats, &out->result);
}

std::string UvSphereMesh(const std::string& name, int slices, int stacks, double radius,
                         const std::string& extraBody) {
  std::ostringstream points, normals, counts, indices;
  points.precision(9);
  normals.precision(9);
  auto index = [&](int i, int j) { return j * (slices + 1) + i; };
  for (int j = 0; j <= stacks; ++j) {
    const double theta = M_PI * j / stacks;
    for (int i = 0; i <= slices; ++i) {
      const double phi = 2.0 * M_PI * i / slices;
      const double x = std::sin(theta) * std::cos(phi), y = std::cos(theta),
                   z = std::sin(theta) * std::sin(phi);
      points << (i || j ? ", " : "") << "(" << radius * x << ", " << radius * y << ", "
             << radius * z << ")";
      normals << (i || j ? ", " : "") << "(" << x << ", " << y << ", " << z << ")";
    }
  }
  bool first = true;
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      counts << (first ? "" : ", ") << 4;
      // Counter-clockwise seen from outside.
      indices << (first ? "" : ", ") << index(i, j) << ", " << index(i + 1, j) << ", "
              << index(i + 1, j + 1) << ", " << index(i, j + 1);
      first = false;
    }
  std::ostringstream s;
  s << "def Mesh \"" << name << "\" {\n"
    << "  uniform token subdivisionScheme = \"none\"\n"
    << "  int[] faceVertexCounts = [" << counts.str() << "]\n"
    << "  int[] faceVertexIndices = [" << indices.str() << "]\n"
    << "  point3f[] points = [" << points.str() << "]\n"
    << "  normal3f[] normals = [" << normals.str() << "] (interpolation = \"vertex\")\n"
    << extraBody << "}\n";
  return s.str();
}

}  // namespace hds::test
