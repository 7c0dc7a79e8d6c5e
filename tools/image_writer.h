#pragma once
// Frame output through OpenImageIO. EXR files carry every AOV as named channels of one file;
// PNG, JPEG and 8-bit TIFF carry the color AOV, linear -> sRGB. Writes are atomic: a temporary
// file beside the target, renamed over it only once complete.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hds {

// How an EXR stores a layer's channels (8-bit formats always get 8-bit sRGB color).
enum class ChannelStorage { Half, Float, Uint };

struct ImageLayer {
  std::string name;                   // AOV: "color", "depth", "normal", "id", ...
  std::vector<std::string> channels;  // file channel names: {"R","G","B","A"}, {"Z"}, {"N.X",...}
  ChannelStorage storage = ChannelStorage::Float;
  // Interleaved (width * height * channels.size()), row 0 = top of the image.
  std::vector<float> values;         // for Half and Float storage
  std::vector<uint32_t> uintValues;  // for Uint storage (ids, exact above 2^24)
};

struct ImageLayers {
  int width = 0;
  int height = 0;
  // The layer named "color" is the one 8-bit formats write. Its RGB is linear and, with an "A"
  // channel, premultiplied by alpha (the EXR convention).
  std::vector<ImageLayer> layers;
  std::map<std::string, std::string> metadata;  // string attributes, e.g. {"hds:frame", "12"}

  const ImageLayer* Find(const std::string& name) const;
};

// zlib's level for PNG frames, measured size against time on the demo (docs/performance.md,
// "Image output"): 6, OpenImageIO's default, took 1.2x as long for a file a third smaller.
constexpr int kDefaultPngCompression = 1;

// How files are compressed, a choice of speed against size.
struct ImageWriteOptions {
  int pngCompression = kDefaultPngCompression;  // 0 (stored) .. 9 (smallest)
  std::string exrCompression = "zip";           // one of ExrCompressions()
  // PNG through OpenImageIO even where tools/png_writer.h writes the same bytes without it (the
  // reference that writer is tested against).
  bool pngThroughOiio = false;
};

// The EXR compressions `exrCompression` may name, space-separated ("none rle zips zip piz ...").
const char* ExrCompressions();
bool IsExrCompression(const std::string& name);

// Writes `layers` to `path`, format from the extension (.exr .png .jpg .jpeg .tif .tiff).
// On failure (a full disk included) returns false, fills `error` naming `path`, removes the
// temporary file and leaves an existing file at `path` untouched.
bool WriteImage(const std::string& path, const ImageLayers& layers, std::string* error,
                const ImageWriteOptions& options = {});

// True for the formats that hold every AOV (EXR); the others hold the color only.
bool WritesEveryAov(const std::string& path);

// Checks before rendering that `outputPattern`'s directory exists and accepts new files (by
// creating and removing a probe file), that it is not itself a directory, and that its
// extension is one WriteImage writes and OIIO has a writer for. The directory part is taken
// literally: frame tokens belong in the file name.
bool CheckWritable(const std::string& outputPattern, std::string* error);

// An image read back as stored (PNG/TIFF alpha stays straight), one plane per channel in the file's
// order (OIIO reorders EXR channels: find them by name).
struct ImageChannel {
  std::string name;
  std::string format;                // "half", "float", "uint", "uint8", ...
  std::vector<float> values;         // width * height, top-down; 8-bit data normalized to [0,1]
  std::vector<uint32_t> uintValues;  // exact values, for uint channels only
};

struct LoadedImage {
  int width = 0;
  int height = 0;
  std::vector<ImageChannel> channels;
  std::map<std::string, std::string> metadata;  // string attributes

  const ImageChannel* Find(const std::string& name) const;
};

bool ReadImage(const std::string& path, LoadedImage* image, std::string* error);

}  // namespace hds
