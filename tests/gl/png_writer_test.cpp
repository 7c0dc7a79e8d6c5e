// The PNG writer without OpenImageIO (tools/png_writer.h) writes the bytes OpenImageIO's did:
// the 8-bit conversion checked against OpenImageIO for every float in [0, 1] (and beyond), and
// whole frames (opaque, with alpha, with attributes, at every compression level) written both
// ways and compared byte for byte.
#include "tools/png_writer.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "tools/eight_bit.h"
#include "tools/image_writer.h"

namespace hds {
namespace {
namespace fs = std::filesystem;

float FromBits(uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}
uint32_t Bits(float f) {
  uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

// OpenImageIO's conversion of colour values as PrepareEightBit and its PNG writer run it: the
// RGB of an RGBA image (alpha 1) through colorconvert, then float -> uint8.
std::vector<uint8_t> OiioSrgb8(const std::vector<float>& rgb) {
  const int pixels = int(rgb.size() / 3);
  std::vector<float> rgba(size_t(pixels) * 4, 1.0f);
  for (int p = 0; p < pixels; ++p)
    for (int c = 0; c < 3; ++c) rgba[size_t(p) * 4 + c] = rgb[size_t(p) * 3 + c];
  OIIO::ImageSpec spec(pixels, 1, 4, OIIO::TypeFloat);
  spec.alpha_channel = 3;
  OIIO::ImageBuf linear(spec, rgba.data()), encoded;
  EXPECT_TRUE(OIIO::ImageBufAlgo::colorconvert(encoded, linear, "linear", "sRGB", false));
  std::vector<float> converted(rgba.size());
  encoded.get_pixels(OIIO::ROI::All(), OIIO::TypeFloat, converted.data());
  std::vector<uint8_t> bytes(rgba.size()), out(rgb.size());
  OIIO::convert_pixel_values(OIIO::TypeFloat, converted.data(), OIIO::TypeUInt8, bytes.data(),
                             int(bytes.size()));
  for (int p = 0; p < pixels; ++p)
    for (int c = 0; c < 3; ++c) out[size_t(p) * 3 + c] = bytes[size_t(p) * 4 + c];
  return out;
}

std::vector<uint8_t> Oiio8(const std::vector<float>& values) {
  std::vector<uint8_t> out(values.size());
  OIIO::convert_pixel_values(OIIO::TypeFloat, values.data(), OIIO::TypeUInt8, out.data(),
                             int(values.size()));
  return out;
}

// Every float from 0 to 1.0 (1.07e9 values), a stretch above 1 and below 0, in chunks.
TEST(PngWriter, EightBitConversionIsOiiosForEveryFloat) {
  const uint32_t chunk = 3u << 20;
  std::vector<float> values(chunk);
  size_t srgbMismatches = 0, linearMismatches = 0;
  auto check = [&](uint32_t first, uint32_t last, bool negative) {  // bit patterns, inclusive
    for (uint64_t begin = first; begin <= last; begin += chunk) {
      const uint32_t n = uint32_t(std::min<uint64_t>(chunk, uint64_t(last) - begin + 1));
      values.resize(n - n % 3 + (n % 3 ? 3 : 0), 0.0f);
      for (uint32_t i = 0; i < values.size(); ++i)
        values[i] = FromBits(uint32_t(std::min<uint64_t>(begin + i, last))) * (negative ? -1 : 1);
      const std::vector<uint8_t> srgb = OiioSrgb8(values), linear = Oiio8(values);
      for (size_t i = 0; i < values.size(); ++i) {
        if (LinearToSrgb8(values[i]) != srgb[i] && srgbMismatches++ < 5)
          ADD_FAILURE() << "sRGB of " << values[i] << " (0x" << std::hex << Bits(values[i])
                        << "): " << int(LinearToSrgb8(values[i])) << ", OpenImageIO "
                        << int(srgb[i]);
        if (LinearTo8(values[i]) != linear[i] && linearMismatches++ < 5)
          ADD_FAILURE() << "8 bits of " << values[i] << ": " << int(LinearTo8(values[i]))
                        << ", OpenImageIO " << int(linear[i]);
      }
    }
  };
  check(0, Bits(1.0f) + (1u << 24), false);  // [0, 1] and up to ~4
  check(0, 1u << 24, true);                  // -0 and the smallest negatives
  check(Bits(1e-3f), Bits(1e-3f) + (1u << 20), true);
  for (float v : {1e10f, 3.4e38f, -1e10f, -3.4e38f}) {
    EXPECT_EQ(LinearToSrgb8(v), OiioSrgb8({v, v, v})[0]) << v;
    EXPECT_EQ(LinearTo8(v), Oiio8({v})[0]) << v;
  }
  EXPECT_EQ(srgbMismatches, 0u);
  EXPECT_EQ(linearMismatches, 0u);
}

class PngBytes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hds_png_writer_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The frame written both ways; the two files' bytes.
  std::pair<std::string, std::string> BothWays(const ImageLayers& image, int level) {
    ImageWriteOptions ours, oiio;
    ours.pngCompression = oiio.pngCompression = level;
    oiio.pngThroughOiio = true;
    std::string error;
    const std::string a = (dir_ / "ours.png").string(), b = (dir_ / "oiio.png").string();
    EXPECT_TRUE(WriteImage(a, image, &error, ours)) << error;
    EXPECT_TRUE(WriteImage(b, image, &error, oiio)) << error;
    return {Read(a), Read(b)};
  }
  static std::string Read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

// Linear, premultiplied values over the whole range a frame holds (and a little beyond), with
// alpha 0, 1 and between.
ImageLayers Frame(int width, int height, int channels, unsigned seed) {
  ImageLayers image;
  image.width = width;
  image.height = height;
  ImageLayer color;
  color.name = "color";
  color.channels = channels == 4 ? std::vector<std::string>{"R", "G", "B", "A"}
                                 : std::vector<std::string>{"R", "G", "B"};
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> value(-0.05f, 1.1f), unit(0.0f, 1.0f);
  color.values.resize(size_t(width) * height * channels);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      float* p = &color.values[(size_t(y) * width + x) * channels];
      // Smooth gradients (what deflate meets in a frame) with noisy patches.
      const bool noisy = (x / 16 + y / 16) % 3 == 0;
      for (int c = 0; c < 3; ++c)
        p[c] = noisy ? value(random) : float(x + c * y) / float(width + height);
      if (channels == 4) {
        const int kind = (x / 8 + y / 4) % 4;
        const float a = kind == 0 ? 0.0f : kind == 1 ? 1.0f : unit(random);
        for (int c = 0; c < 3; ++c) p[c] *= a;
        p[3] = a;
      }
    }
  image.layers.push_back(std::move(color));
  return image;
}

TEST_F(PngBytes, OpaqueFramesAreOiiosAtEveryLevel) {
  const ImageLayers image = Frame(320, 180, 3, 1);
  for (int level = 0; level <= 9; ++level) {
    auto [ours, oiio] = BothWays(image, level);
    EXPECT_GT(ours.size(), 100u);
    EXPECT_TRUE(ours == oiio) << "level " << level << ": " << ours.size() << " vs " << oiio.size();
  }
}

TEST_F(PngBytes, FramesWithAlphaAreOiios) {
  for (int level : {1, 6}) {
    auto [ours, oiio] = BothWays(Frame(257, 131, 4, 2), level);
    EXPECT_TRUE(ours == oiio) << "level " << level << ": " << ours.size() << " vs " << oiio.size();
  }
}

TEST_F(PngBytes, FramesWithAttributesAreOiios) {
  ImageLayers image = Frame(64, 48, 4, 3);
  image.metadata = {{"hds:frame", "12"}, {"hds:stage", "stages/demo.usda"}, {"Software", "x"}};
  auto [ours, oiio] = BothWays(image, 1);
  EXPECT_TRUE(ours == oiio) << ours.size() << " vs " << oiio.size();
  EXPECT_NE(ours.find("hds:frame"), std::string::npos);
}

TEST_F(PngBytes, AFullHdFrameIsOiios) {
  auto [ours, oiio] = BothWays(Frame(1920, 1080, 4, 4), 1);
  EXPECT_TRUE(ours == oiio) << ours.size() << " vs " << oiio.size();
}

}  // namespace
}  // namespace hds
