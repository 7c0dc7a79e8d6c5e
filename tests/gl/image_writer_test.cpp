// Frame output: EXR channels by name with exact values, sRGB 8-bit formats, atomic writes.
#include "tools/image_writer.h"

#include <gtest/gtest.h>
#include <sys/fsuid.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/gl/contains.h"

namespace hds {
namespace {
namespace fs = std::filesystem;

// A fresh directory per test, removed afterwards.
class ImageWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/hds_image_writer_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
    fs::permissions(dir_, fs::perms(0755));  // reachable when the test drops to "nobody"
  }
  void TearDown() override {
    std::error_code ignored;
    fs::permissions(dir_, fs::perms::owner_all, ignored);
    fs::remove_all(dir_, ignored);
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> Entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

std::string FileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Permission bits do not bind root; for the duration, file access runs as "nobody" (fsuid
// 65534 also drops CAP_DAC_OVERRIDE), so a read-only directory is read-only in the test.
class ScopedUnprivilegedFileAccess {
 public:
  ScopedUnprivilegedFileAccess() {
    if (geteuid() == 0) {
      setfsuid(65534);
      active_ = true;
    }
  }
  ~ScopedUnprivilegedFileAccess() {
    if (active_) setfsuid(0);
  }

 private:
  bool active_ = false;
};

ImageLayers ColorOnly(int width, int height, float value, float alpha) {
  ImageLayers image;
  image.width = width;
  image.height = height;
  ImageLayer color{"color", {"R", "G", "B", "A"}, ChannelStorage::Float, {}, {}};
  for (int p = 0; p < width * height; ++p)
    color.values.insert(color.values.end(), {value, value, value, alpha});
  image.layers.push_back(color);
  return image;
}

TEST_F(ImageWriterTest, ExrHasEveryAovAsNamedChannelsWithExactValues) {
  const int w = 4, h = 3, n = w * h;
  ImageLayers image;
  image.width = w;
  image.height = h;
  ImageLayer color{"color", {"R", "G", "B", "A"}, ChannelStorage::Float, {}, {}};
  ImageLayer depth{"depth", {"Z"}, ChannelStorage::Float, {}, {}};
  ImageLayer normal{"normal", {"N.X", "N.Y", "N.Z"}, ChannelStorage::Half, {}, {}};
  ImageLayer id{"id", {"id"}, ChannelStorage::Uint, {}, {}};
  for (int p = 0; p < n; ++p) {
    // Values no lossy path would keep: float-only fractions, ids above 2^24.
    color.values.insert(color.values.end(), {p * 0.1f + 1e-7f, 0.333333f, -p * 1.5f, 0.5f});
    depth.values.push_back(1000.0f + p * 0.01f);
    normal.values.insert(normal.values.end(), {p / 16.0f, -0.5f, 0.875f});  // exact in half
    id.uintValues.push_back(0xFFFFFF00u + unsigned(p));
  }
  image.layers = {color, depth, normal, id};
  image.metadata["hds:frame"] = "12";
  std::string error;
  const std::string path = Path("frame.0012.exr");
  ASSERT_TRUE(WriteImage(path, image, &error)) << error;

  LoadedImage back;
  ASSERT_TRUE(ReadImage(path, &back, &error)) << error;
  EXPECT_EQ(back.width, w);
  EXPECT_EQ(back.height, h);
  EXPECT_EQ(back.channels.size(), 9u);
  EXPECT_EQ(back.metadata["hds:frame"], "12");
  for (const ImageLayer& layer : image.layers) {
    for (size_t c = 0; c < layer.channels.size(); ++c) {
      const ImageChannel* channel = back.Find(layer.channels[c]);
      ASSERT_NE(channel, nullptr) << layer.channels[c];
      const char* expectedFormat = layer.storage == ChannelStorage::Half    ? "half"
                                   : layer.storage == ChannelStorage::Float ? "float"
                                                                            : "uint";
      EXPECT_EQ(channel->format, expectedFormat) << channel->name;
      for (int p = 0; p < n; ++p) {
        const size_t i = size_t(p) * layer.channels.size() + c;
        if (layer.storage == ChannelStorage::Uint) {
          ASSERT_EQ(channel->uintValues.size(), size_t(n));
          EXPECT_EQ(channel->uintValues[p], layer.uintValues[i]) << channel->name << " " << p;
        } else {
          EXPECT_EQ(channel->values[p], layer.values[i]) << channel->name << " " << p;
        }
      }
    }
  }
  EXPECT_EQ(Entries(), std::vector<std::string>{"frame.0012.exr"});  // no temporary left
}

TEST_F(ImageWriterTest, PngIsSrgbEncodedWithStraightAlpha) {
  ImageLayers image = ColorOnly(2, 2, 0.5f, 1.0f);
  // Pixel 1: premultiplied 0.25 at alpha 0.5 is straight 0.5 -> 188, alpha 128.
  for (int c = 0; c < 3; ++c) image.layers[0].values[4 + c] = 0.25f;
  image.layers[0].values[7] = 0.5f;
  // Pixel 2: black and white stay at the ends; out-of-range values clamp.
  image.layers[0].values[8] = 0.0f;
  image.layers[0].values[9] = 1.0f;
  image.layers[0].values[10] = 7.0f;
  std::string error;
  const std::string path = Path("out.png");
  ASSERT_TRUE(WriteImage(path, image, &error)) << error;
  LoadedImage back;
  ASSERT_TRUE(ReadImage(path, &back, &error)) << error;
  ASSERT_EQ(back.channels.size(), 4u);
  auto byte = [&](const char* name, int pixel) {
    return int(std::lround(back.Find(name)->values[pixel] * 255.0f));
  };
  EXPECT_EQ(back.Find("R")->format, "uint8");
  EXPECT_EQ(byte("R", 0), 188);  // linear 0.5
  EXPECT_EQ(byte("G", 0), 188);
  EXPECT_EQ(byte("A", 0), 255);
  EXPECT_EQ(byte("R", 1), 188);
  EXPECT_EQ(byte("A", 1), 128);
  EXPECT_EQ(byte("R", 2), 0);
  EXPECT_EQ(byte("G", 2), 255);
  EXPECT_EQ(byte("B", 2), 255);
}

TEST_F(ImageWriterTest, JpegAndTiffGetEightBitSrgbColor) {
  const ImageLayers image = ColorOnly(8, 8, 0.5f, 1.0f);
  std::string error;
  ASSERT_TRUE(WriteImage(Path("out.jpg"), image, &error)) << error;
  ASSERT_TRUE(WriteImage(Path("out.tif"), image, &error)) << error;
  LoadedImage jpeg, tiff;
  ASSERT_TRUE(ReadImage(Path("out.jpg"), &jpeg, &error)) << error;
  ASSERT_TRUE(ReadImage(Path("out.tif"), &tiff, &error)) << error;
  EXPECT_EQ(jpeg.channels.size(), 3u);                            // JPEG has no alpha
  EXPECT_NEAR(jpeg.Find("G")->values[9] * 255.0f, 188.0f, 2.0f);  // lossy
  ASSERT_EQ(tiff.channels.size(), 4u);
  EXPECT_EQ(tiff.Find("G")->format, "uint8");
  EXPECT_EQ(std::lround(tiff.Find("G")->values[9] * 255.0f), 188);
}

TEST_F(ImageWriterTest, EightBitOutputNeedsAColorLayer) {
  ImageLayers image;
  image.width = image.height = 1;
  image.layers.push_back({"depth", {"Z"}, ChannelStorage::Float, {1.0f}, {}});
  std::string error;
  EXPECT_FALSE(WriteImage(Path("depth.png"), image, &error));
  EXPECT_TRUE(Contains(error, "needs a layer named 'color'"));
  EXPECT_TRUE(WriteImage(Path("depth.exr"), image, &error)) << error;
}

TEST_F(ImageWriterTest, InconsistentLayersAreRejected) {
  ImageLayers image = ColorOnly(2, 2, 0.5f, 1.0f);
  image.layers[0].values.pop_back();
  std::string error;
  EXPECT_FALSE(WriteImage(Path("bad.exr"), image, &error));
  EXPECT_TRUE(Contains(error, "has 15 values, expected 16"));
  image = ColorOnly(2, 2, 0.5f, 1.0f);
  image.layers.push_back({"alpha", {"A"}, ChannelStorage::Float, std::vector<float>(4), {}});
  EXPECT_FALSE(WriteImage(Path("bad.exr"), image, &error));
  EXPECT_TRUE(Contains(error, "channel 'A' appears in more than one layer"));
  EXPECT_FALSE(WriteImage(Path("bad.bmp"), ColorOnly(1, 1, 0, 1), &error));
  EXPECT_TRUE(Contains(error, "unsupported image format '.bmp'"));
  EXPECT_TRUE(Entries().empty());
}

TEST_F(ImageWriterTest, MissingDirectoryFailsCleanly) {
  std::string error;
  const std::string path = Path("no/such/dir/out.exr");
  EXPECT_FALSE(WriteImage(path, ColorOnly(2, 2, 0.5f, 1.0f), &error));
  EXPECT_TRUE(Contains(error, "cannot write '" + path + "'"));
  EXPECT_TRUE(Entries().empty());
}

TEST_F(ImageWriterTest, ReadOnlyDirectoryLeavesExistingFileAndNoTemporary) {
  const std::string path = Path("existing.exr");
  std::ofstream(path) << "previous frame";
  fs::permissions(dir_, fs::perms(0555));
  std::string error;
  bool written = true, writable = true;
  {
    ScopedUnprivilegedFileAccess unprivileged;
    written = WriteImage(path, ColorOnly(2, 2, 0.5f, 1.0f), &error);
    std::string checkError;
    writable = CheckWritable(Path("out.####.exr"), &checkError);
    EXPECT_TRUE(Contains(checkError, "is not writable"));
  }
  EXPECT_FALSE(written);
  EXPECT_FALSE(writable);
  EXPECT_TRUE(Contains(error, "cannot write"));
  EXPECT_EQ(FileText(path), "previous frame");
  EXPECT_EQ(Entries(), std::vector<std::string>{"existing.exr"});
}

TEST_F(ImageWriterTest, FailedReplaceRemovesTemporaryAndKeepsTarget) {
  // The target is a non-empty directory: the image is written, the rename over it fails.
  const std::string path = Path("taken.png");
  fs::create_directory(path);
  std::ofstream(path + "/keep") << "x";
  std::string error;
  EXPECT_FALSE(WriteImage(path, ColorOnly(2, 2, 0.5f, 1.0f), &error));
  EXPECT_TRUE(Contains(error, "cannot replace the file"));
  EXPECT_EQ(Entries(), std::vector<std::string>{"taken.png"});
  EXPECT_EQ(FileText(path + "/keep"), "x");
}

TEST_F(ImageWriterTest, SuccessfulWriteReplacesExistingFile) {
  const std::string path = Path("frame.png");
  std::ofstream(path) << "previous frame";
  std::string error;
  ASSERT_TRUE(WriteImage(path, ColorOnly(2, 2, 1.0f, 1.0f), &error)) << error;
  LoadedImage back;
  ASSERT_TRUE(ReadImage(path, &back, &error)) << error;
  EXPECT_EQ(back.Find("R")->values[0], 1.0f);
  EXPECT_EQ(Entries(), std::vector<std::string>{"frame.png"});
}

TEST_F(ImageWriterTest, CheckWritableBeforeRendering) {
  std::string error;
  EXPECT_TRUE(CheckWritable(Path("out.####.exr"), &error)) << error;
  EXPECT_TRUE(CheckWritable(Path("out.PNG"), &error)) << error;
  EXPECT_TRUE(Entries().empty());  // the probe file is gone

  EXPECT_FALSE(CheckWritable(Path("missing/out.exr"), &error));
  EXPECT_TRUE(Contains(error, "missing' does not exist"));
  EXPECT_FALSE(CheckWritable(Path("out.bmp"), &error));
  EXPECT_TRUE(Contains(error, "unsupported image format '.bmp'"));
  EXPECT_FALSE(CheckWritable(Path("out"), &error));
  EXPECT_TRUE(Contains(error, "no file extension"));
  std::ofstream(Path("file")) << "";
  EXPECT_FALSE(CheckWritable(Path("file/out.exr"), &error));
  EXPECT_TRUE(Contains(error, "is not a directory"));
}

TEST_F(ImageWriterTest, ReadingAMissingFileIsAnError) {
  LoadedImage image;
  std::string error;
  EXPECT_FALSE(ReadImage(Path("none.exr"), &image, &error));
  EXPECT_TRUE(Contains(error, "cannot read"));
}

}  // namespace
}  // namespace hds
