#include "tools/png_writer.h"

#include <png.h>
#include <strings.h>
#include <zlib.h>

#include <algorithm>
#include <csetjmp>

#include "tools/eight_bit.h"

namespace hds {
namespace {

struct Sink {
  std::vector<unsigned char>* out;
  std::string error;
};

void Append(png_structp png, png_bytep data, png_size_t size) {
  auto* sink = static_cast<Sink*>(png_get_io_ptr(png));
  sink->out->insert(sink->out->end(), data, data + size);
}
void Flush(png_structp) {}

void OnError(png_structp png, png_const_charp message) {
  auto* sink = static_cast<Sink*>(png_get_error_ptr(png));
  sink->error = message;
  png_longjmp(png, 1);
}
void OnWarning(png_structp, png_const_charp) {}

// One row of 8-bit pixels, converted as OpenImageIO's unpremult and colorconvert did.
void ConvertRow(const float* in, int width, int channels, unsigned char* out) {
  const EightBitCurve& srgb = SrgbCurve();
  const EightBitCurve& linear = LinearCurve();
  for (int x = 0; x < width; ++x, in += channels, out += channels) {
    if (channels == 4) {
      const float a = in[3];
      const bool keep = a == 0.0f || a == 1.0f;  // unpremult leaves these pixels as they are
      for (int c = 0; c < 3; ++c) out[c] = srgb(keep ? in[c] : in[c] / a);
      out[3] = linear(a);
    } else {
      for (int c = 0; c < 3; ++c) out[c] = srgb(in[c]);
    }
  }
}

// Runs libpng; every call that can longjmp is inside this one frame.
bool Encode(const ImageLayers& image, const ImageLayer& color, int level, Sink* sink) {
  const int width = image.width, height = image.height;
  const int channels = int(color.channels.size());
  std::vector<png_text> texts;
  const std::string colorSpaceKey = "oiio:ColorSpace", colorSpace = "sRGB";
  auto addText = [&](const std::string& key, const std::string& text) {
    png_text t{};
    t.compression = PNG_TEXT_COMPRESSION_NONE;
    t.key = const_cast<char*>(key.c_str());
    t.text = const_cast<char*>(text.c_str());
    texts.push_back(t);
  };
  addText(colorSpaceKey, colorSpace);
  for (const auto& [key, value] : image.metadata) addText(key, value);
  std::vector<unsigned char> row(size_t(width) * channels);

  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, sink, OnError, OnWarning);
  if (!png) return sink->error = "cannot create the PNG writer", false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    if (sink->error.empty()) sink->error = "PNG library error";
    return false;
  }
  // OpenImageIO's PNG writer's calls, in its order (png_pvt.h, pngoutput.cpp of 2.4).
  png_set_write_fn(png, sink, Append, Flush);
  png_set_compression_level(png, std::clamp(level, Z_NO_COMPRESSION, Z_BEST_COMPRESSION));
  png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
  png_set_filter(png, 0, PNG_NO_FILTERS);
  png_set_option(png, PNG_SKIP_sRGB_CHECK_PROFILE, PNG_OPTION_ON);
  png_set_IHDR(png, info, width, height, 8,
               channels == 4 ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);
  png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
  png_set_text(png, info, texts.data(), int(texts.size()));
  png_write_info(png, info);
  png_set_packing(png);
  for (int y = 0; y < height; ++y) {
    ConvertRow(color.values.data() + size_t(y) * width * channels, width, channels, row.data());
    png_write_row(png, row.data());
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

bool EncodesPngWithoutOiio(const ImageLayers& image) {
  // OpenImageIO's PNG writer maps these names to other chunks or leaves them out.
  for (const char* special :
       {"planarconfig", "compression", "ResolutionUnit", "XResolution", "YResolution", "Artist",
        "name", "DocumentName", "description", "ImageDescription", "DateTime", "PixelAspectRatio",
        "ICCProfile", "oiio:ColorSpace", "oiio:Gamma", "oiio:UnassociatedAlpha"})
    for (const auto& entry : image.metadata)
      if (!strcasecmp(entry.first.c_str(), special)) return false;
  return true;
}

bool EncodePng(const ImageLayers& image, int compressionLevel, std::vector<unsigned char>* out,
               std::string* error) {
  // The messages are those of the OpenImageIO path (image_writer.cpp's PrepareEightBit).
  const ImageLayer* color = image.Find("color");
  if (!color) {
    *error = ".png output needs a layer named 'color'";
    return false;
  }
  const size_t n = color->channels.size();
  if ((n != 3 && n != 4) || color->storage == ChannelStorage::Uint ||
      color->values.size() != size_t(image.width) * image.height * n) {
    *error = "the 'color' layer must have 3 or 4 float channels for .png output";
    return false;
  }
  out->clear();
  Sink sink{out, {}};
  if (!Encode(image, *color, compressionLevel, &sink)) {
    *error = "PNG encoding failed: " + sink.error;
    return false;
  }
  return true;
}

}  // namespace hds
