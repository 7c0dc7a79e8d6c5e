// The shipped lit-sphere maps: what the generator paints, and that stages/maps/ holds exactly it.
#include "shading/litsphere_maps.h"

#include <gtest/gtest.h>

#include "shading/texture.h"
#include "tests/shading/test_util.h"

namespace hds {
namespace {

// Painting 256 x 256 maps takes a moment: once per test binary.
const std::vector<GeneratedImage>& Shipped() {
  static const std::vector<GeneratedImage> maps = GenerateShippedMaps(256);
  return maps;
}

const GeneratedImage& Find(const std::vector<GeneratedImage>& maps, const std::string& name) {
  for (const auto& m : maps)
    if (m.fileName == name) return m;
  static GeneratedImage none;
  ADD_FAILURE() << "no map " << name;
  return none;
}

// Pixel at map coordinates (u, v) in [-1, 1]² (image rows top-down).
glm::vec4 At(const GeneratedImage& img, float u, float v) {
  int x = std::clamp(static_cast<int>((u * 0.5f + 0.5f) * img.width), 0, img.width - 1);
  int y = std::clamp(static_cast<int>((0.5f - v * 0.5f) * img.height), 0, img.height - 1);
  const float* p = &img.pixels[(static_cast<size_t>(y) * img.width + x) * img.channels];
  if (img.channels == 1) return glm::vec4(p[0], p[0], p[0], 1.0f);
  return glm::vec4(p[0], p[1], p[2], img.channels == 4 ? p[3] : 1.0f);
}

TEST(LitSphereMaps, CentersFaceTheLightRimsFaceAway) {
  auto maps = GenerateShippedMaps(64);
  for (const char* name :
       {"litsphere_minimal.png", "litsphere_illustrative.png", "litsphere_metallic.png"}) {
    const GeneratedImage& m = Find(maps, name);
    float center = sl::hdsLuminance(glm::vec3(At(m, 0.0f, 0.0f)));
    float rim = sl::hdsLuminance(glm::vec3(At(m, 0.97f, 0.0f)));
    EXPECT_GT(center, rim + 0.3f) << name;
  }
  const GeneratedImage& minimal = Find(maps, "litsphere_minimal.png");
  EXPECT_GT(At(minimal, 0.3f, 0.2f).x, 0.9f);
  EXPECT_LT(At(minimal, 0.7f, -0.2f).x, 0.1f);
}

TEST(LitSphereMaps, SpecularMapsAreTransparentOutsideTheirHighlights) {
  auto maps = GenerateShippedMaps(64);
  for (const char* name :
       {"litsphere_illustrative_specular.png", "litsphere_metallic_specular.png"}) {
    const GeneratedImage& m = Find(maps, name);
    ASSERT_EQ(m.channels, 4);
    EXPECT_GT(At(m, 0.0f, 0.03f).w, 0.9f) << name;   // highlight near the center
    EXPECT_EQ(At(m, 0.99f, 0.99f).w, 0.0f) << name;  // outside the disk
    EXPECT_EQ(At(m, -0.8f, -0.5f).w, 0.0f) << name;
  }
}

TEST(LitSphereMaps, StrokesCenterOnNoOffsetAndTile) {
  const auto& maps = Shipped();
  for (const char* name : {"stroke_hatch.png", "stroke_crosshatch.png"}) {
    const GeneratedImage& m = Find(maps, name);
    ASSERT_EQ(m.channels, 1);
    double sum = 0;
    for (float v : m.pixels) sum += v;
    double mean = sum / m.pixels.size();
    EXPECT_GT(mean, 0.35) << name;
    EXPECT_LT(mean, 0.6) << name;
    // Seamless: the last column continues into the first like any neighboring pair.
    double seam = 0, inner = 0;
    for (int y = 0; y < m.height; ++y) {
      seam += std::abs(m.pixels[y * m.width + m.width - 1] - m.pixels[y * m.width]);
      inner += std::abs(m.pixels[y * m.width + 10] - m.pixels[y * m.width + 11]);
    }
    EXPECT_LT(seam, 2.0 * inner + 1.0) << name;
  }
}

TEST(LitSphereMaps, ShippedFilesMatchTheGenerator) {
  for (const GeneratedImage& m : Shipped()) {
    Diagnostics diag;
    auto tex = Texture::Load(std::string(HDS_SOURCE_DIR) + "/stages/maps/" + m.fileName,
                             TextureRole::Data, diag);
    ASSERT_TRUE(tex) << m.fileName << " missing: run hds_make_litsphere_maps stages/maps";
    ASSERT_EQ(tex->width(), m.width);
    ASSERT_EQ(tex->channels(), m.channels);
    float worst = 0;
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x)
        for (int c = 0; c < m.channels; ++c) {
          float want = m.pixels[(static_cast<size_t>(y) * m.width + x) * m.channels + c];
          float alpha =
              m.channels == 4 ? m.pixels[(static_cast<size_t>(y) * m.width + x) * 4 + 3] : 1.0f;
          if (c < 3 && m.channels == 4) want *= std::round(alpha * 255) / 255;  // read associated
          glm::vec4 got = tex->Fetch(0, x, m.height - 1 - y);
          float g = m.channels == 1 ? got.x : got[c];
          worst = std::max(worst, std::abs(g - want));
        }
    EXPECT_LT(worst, 1.5f / 255.0f) << m.fileName;
  }
}

}  // namespace
}  // namespace hds
