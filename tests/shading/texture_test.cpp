// Textures through OpenImageIO: formats, sRGB decoding, NaN texels, mip chain, exact borders.
#include "shading/texture.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "tests/shading/test_util.h"

namespace hds {
namespace {

// Writes `pixels` (top-down rows) through OIIO in `format`.
void Write(const std::string& path, int w, int h, int nch, OIIO::TypeDesc format,
           const std::vector<float>& pixels) {
  auto out = OIIO::ImageOutput::create(path);
  ASSERT_TRUE(out) << path;
  OIIO::ImageSpec spec(w, h, nch, format);
  if (nch == 4) spec.alpha_channel = 3;
  ASSERT_TRUE(out->open(path, spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()));
  out->close();
}

float SrgbToLinear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

TEST(Texture, EightBitColorMapIsDecodedFromSrgb) {
  std::string path = test::TempDir("tex8") + "/c.png";
  Write(path, 2, 1, 3, OIIO::TypeDesc::UINT8, {128 / 255.0f, 1.0f, 0.0f, 64 / 255.0f, 0, 0});
  Diagnostics diag;
  auto tex = Texture::Load(path, TextureRole::Color, diag);
  ASSERT_TRUE(tex) << (diag.All().empty() ? "" : diag.All()[0].Format());
  glm::vec4 c = tex->Fetch(0, 0, 0);
  EXPECT_NEAR(c.x, SrgbToLinear(128 / 255.0f), 1e-4f);
  EXPECT_NEAR(c.y, 1.0f, 1e-5f);
  EXPECT_NEAR(c.z, 0.0f, 1e-6f);
  EXPECT_EQ(c.w, 1.0f);
  // The same file as data keeps the stored value.
  auto data = Texture::Load(path, TextureRole::Data, diag);
  ASSERT_TRUE(data);
  EXPECT_NEAR(data->Fetch(0, 0, 0).x, 128 / 255.0f, 1e-6f);
}

TEST(Texture, SixteenBitGrayAndHalfAndFloatExr) {
  std::string dir = test::TempDir("tex16");
  Write(dir + "/g.png", 1, 1, 1, OIIO::TypeDesc::UINT16, {0.5f});
  Write(dir + "/h.exr", 1, 1, 3, OIIO::TypeDesc::HALF, {0.25f, 2.0f, 0.5f});
  Write(dir + "/f.exr", 1, 1, 1, OIIO::TypeDesc::FLOAT, {0.123456f});
  Diagnostics diag;
  auto g = Texture::Load(dir + "/g.png", TextureRole::Color, diag);
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->Fetch(0, 0, 0).x, SrgbToLinear(0.5f), 2e-4f);
  EXPECT_EQ(g->Fetch(0, 0, 0).x, g->Fetch(0, 0, 0).z);  // gray expanded to RGB
  auto h = Texture::Load(dir + "/h.exr", TextureRole::Color, diag);
  ASSERT_TRUE(h);
  EXPECT_EQ(h->Fetch(0, 0, 0), glm::vec4(0.25f, 2.0f, 0.5f, 1.0f));  // linear, not decoded
  auto f = Texture::Load(dir + "/f.exr", TextureRole::Data, diag);
  ASSERT_TRUE(f);
  EXPECT_FLOAT_EQ(f->Fetch(0, 0, 0).x, 0.123456f);
  EXPECT_TRUE(diag.All().empty());
}

TEST(Texture, NanTexelsBecomeZeroWithOneWarning) {
  std::string path = test::TempDir("texnan") + "/nan.exr";
  float nan = std::numeric_limits<float>::quiet_NaN();
  float inf = std::numeric_limits<float>::infinity();
  Write(path, 2, 2, 1, OIIO::TypeDesc::FLOAT, {nan, 1.0f, inf, nan});
  Diagnostics diag;
  auto tex = Texture::Load(path, TextureRole::Data, diag);
  ASSERT_TRUE(tex);
  ASSERT_EQ(diag.Warnings().size(), 1u);
  EXPECT_NE(diag.Warnings()[0].message.find("3 non-finite"), std::string::npos)
      << diag.Warnings()[0].message;
  EXPECT_EQ(diag.Warnings()[0].where.file, path);
  for (int l = 0; l < tex->levelCount(); ++l)
    for (float v : tex->level(l).texels) EXPECT_TRUE(std::isfinite(v));
  // Top-left (image) pixel is NaN -> 0; top-right 1. Row order: bottom-up.
  EXPECT_EQ(tex->Fetch(0, 0, 1).x, 0.0f);
  EXPECT_EQ(tex->Fetch(0, 1, 1).x, 1.0f);
  EXPECT_EQ(tex->Sample({0.5f, 0.5f}, TextureFilter::Bilinear, TextureWrap::Clamp).x, 0.25f);
}

TEST(Texture, OneByOneSamplesTheSameEverywhere) {
  Texture t = Texture::FromTexels(1, 1, 4, {0.1f, 0.2f, 0.3f, 0.4f});
  EXPECT_EQ(t.levelCount(), 1);
  for (auto filter : {TextureFilter::Nearest, TextureFilter::Bilinear, TextureFilter::Trilinear})
    for (auto wrap : {TextureWrap::Repeat, TextureWrap::Clamp})
      for (glm::vec2 st : {glm::vec2(0), glm::vec2(1), glm::vec2(-3.7f, 12.2f), glm::vec2(0.5f)})
        EXPECT_EQ(t.Sample(st, filter, wrap, 3.0f), glm::vec4(0.1f, 0.2f, 0.3f, 0.4f));
}

TEST(Texture, NonSquareMipChainAndOrientation) {
  // 4 x 2, value = x + 10 * y with y = 0 the bottom row.
  std::vector<float> texels;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) texels.push_back(x + 10.0f * y);
  Texture t = Texture::FromTexels(4, 2, 1, texels);
  ASSERT_EQ(t.levelCount(), 3);
  EXPECT_EQ(t.level(1).width, 2);
  EXPECT_EQ(t.level(1).height, 1);
  EXPECT_EQ(t.level(2).width, 1);
  EXPECT_NEAR(t.level(1).texels[0], (0 + 1 + 10 + 11) / 4.0f, 1e-5f);
  EXPECT_NEAR(t.level(2).texels[0], 6.5f, 1e-5f);
  EXPECT_EQ(t.Sample({0.1f, 0.1f}, TextureFilter::Nearest, TextureWrap::Clamp).x, 0.0f);
  EXPECT_EQ(t.Sample({0.9f, 0.9f}, TextureFilter::Nearest, TextureWrap::Clamp).x, 13.0f);
  // Trilinear between levels.
  EXPECT_NEAR(t.Sample({0.25f, 0.5f}, TextureFilter::Trilinear, TextureWrap::Clamp, 1.0f).x, 5.5f,
              1e-5f);
  float l0 = t.Sample({0.25f, 0.5f}, TextureFilter::Trilinear, TextureWrap::Clamp, 0.0f).x;
  EXPECT_NEAR(l0, t.Sample({0.25f, 0.5f}, TextureFilter::Bilinear, TextureWrap::Clamp).x, 1e-6f);
  EXPECT_NEAR(t.Sample({0.25f, 0.5f}, TextureFilter::Trilinear, TextureWrap::Clamp, 0.5f).x,
              0.5f * (l0 + 5.5f), 1e-5f);
}

TEST(Texture, ExactBordersWithClampAndRepeat) {
  Texture t = Texture::FromTexels(4, 1, 1, {1.0f, 2.0f, 3.0f, 4.0f});
  // Clamp: the edge texels exactly, at and beyond the border.
  EXPECT_EQ(t.Sample({0.0f, 0.5f}, TextureFilter::Bilinear, TextureWrap::Clamp).x, 1.0f);
  EXPECT_EQ(t.Sample({1.0f, 0.5f}, TextureFilter::Bilinear, TextureWrap::Clamp).x, 4.0f);
  EXPECT_EQ(t.Sample({1.0f, 0.5f}, TextureFilter::Nearest, TextureWrap::Clamp).x, 4.0f);
  EXPECT_EQ(t.Sample({-0.5f, 0.5f}, TextureFilter::Nearest, TextureWrap::Clamp).x, 1.0f);
  // Repeat: st = 1 is st = 0 (GL's convention); halfway between the last and first texel.
  EXPECT_EQ(t.Sample({1.0f, 0.5f}, TextureFilter::Nearest, TextureWrap::Repeat).x, 1.0f);
  EXPECT_EQ(t.Sample({0.0f, 0.5f}, TextureFilter::Bilinear, TextureWrap::Repeat).x, 2.5f);
  EXPECT_EQ(t.Sample({1.0f, 0.5f}, TextureFilter::Bilinear, TextureWrap::Repeat).x, 2.5f);
  EXPECT_EQ(t.Sample({0.125f, 0.5f}, TextureFilter::Bilinear, TextureWrap::Repeat).x, 1.0f);
  EXPECT_EQ(t.Sample({-0.875f, 0.5f}, TextureFilter::Bilinear, TextureWrap::Repeat).x, 1.0f);
  // Non-finite coordinates do not poison the result.
  float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(std::isfinite(t.Sample({nan, 0.5f}, TextureFilter::Bilinear, TextureWrap::Repeat).x));
}

// A missing texture does not stop a render: one warning of the strict class
// unreadable-texture, naming the path.
TEST(Texture, MissingFileIsAWarningNamingThePath) {
  Diagnostics diag;
  auto tex = Texture::Load("/nonexistent/map.png", TextureRole::Color, diag);
  EXPECT_FALSE(tex);
  EXPECT_FALSE(diag.HasErrors());
  ASSERT_EQ(diag.Warnings().size(), 1u);
  EXPECT_EQ(diag.Warnings()[0].where.file, "/nonexistent/map.png");
  EXPECT_EQ(diag.Warnings()[0].strictClass, StrictClass::UnreadableTexture);
}

TEST(Texture, WriteImageRoundTripsStraightAlpha) {
  std::string path = test::TempDir("texrt") + "/a.png";
  Diagnostics diag;
  // Straight alpha 0.5 of white over... stored as written; read back associated (0.5 white).
  ASSERT_TRUE(WriteTextureImage(path, 1, 1, 4, {1.0f, 1.0f, 1.0f, 0.5f}, diag));
  auto tex = Texture::Load(path, TextureRole::Data, diag);
  ASSERT_TRUE(tex);
  glm::vec4 c = tex->Fetch(0, 0, 0);
  EXPECT_NEAR(c.w, 128 / 255.0f, 1e-6f);
  EXPECT_NEAR(c.x, c.w, 1e-6f);  // associated alpha
}

// Generated maps are written beside the target and renamed over it: a write that fails keeps
// the file that was there and leaves nothing behind.
TEST(Texture, FailedWriteKeepsTheExistingFileAndLeavesNoTemporary) {
  const std::string dir = test::TempDir("texatomic");
  const std::string path = dir + "/map.png";
  Diagnostics diag;
  ASSERT_TRUE(WriteTextureImage(path, 2, 1, 1, {0.0f, 1.0f}, diag));
  EXPECT_FALSE(WriteTextureImage(path, 2, 1, 1, {0.5f}, diag));  // one value short
  ASSERT_TRUE(diag.HasErrors());
  EXPECT_EQ(diag.Errors().back().where.file, path);
  EXPECT_NE(diag.Errors().back().message.find("does not match"), std::string::npos);
  EXPECT_FALSE(WriteTextureImage(dir + "/map.unknownformat", 2, 1, 1, {0.5f, 0.5f}, diag));
  auto tex = Texture::Load(path, TextureRole::Data, diag);
  ASSERT_TRUE(tex);
  EXPECT_EQ(tex->Fetch(0, 0, 0).x, 0.0f);
  EXPECT_EQ(tex->Fetch(0, 1, 0).x, 1.0f);
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    files.push_back(entry.path().filename().string());
  EXPECT_EQ(files, std::vector<std::string>{"map.png"});
}

}  // namespace
}  // namespace hds
