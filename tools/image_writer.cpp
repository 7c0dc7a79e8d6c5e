#include "tools/image_writer.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/half.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "base/temporary_file.h"
#include "tools/png_writer.h"

namespace hds {
namespace fs = std::filesystem;
using OIIO::ImageBuf;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

namespace {

enum class FileKind { Exr, EightBit, Unsupported };

std::string LowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

FileKind KindOf(const std::string& ext) {
  if (ext == ".exr") return FileKind::Exr;
  if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" || ext == ".tiff")
    return FileKind::EightBit;
  return FileKind::Unsupported;
}

const char* kSupported = ".exr .png .jpg .jpeg .tif .tiff";

// OpenImageIO's names for OpenEXR's compressions; pxr24 and dwaa/dwab are lossy (b44 and b44a
// too, on half channels, the only ones they compress).
const char* kExrCompressions = "none rle zips zip piz pxr24 b44 b44a dwaa dwab";

bool ValidateLayers(const ImageLayers& image, std::string* error) {
  if (image.width <= 0 || image.height <= 0) {
    *error = "image size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
             " is empty";
    return false;
  }
  if (image.layers.empty()) {
    *error = "no layers to write";
    return false;
  }
  std::set<std::string> names;
  const size_t pixels = size_t(image.width) * image.height;
  for (const ImageLayer& layer : image.layers) {
    if (layer.channels.empty()) {
      *error = "layer '" + layer.name + "' has no channels";
      return false;
    }
    const size_t expected = pixels * layer.channels.size();
    const size_t got =
        layer.storage == ChannelStorage::Uint ? layer.uintValues.size() : layer.values.size();
    if (got != expected) {
      *error = "layer '" + layer.name + "' has " + std::to_string(got) + " values, expected " +
               std::to_string(expected) + " (" + std::to_string(image.width) + "x" +
               std::to_string(image.height) + "x" + std::to_string(layer.channels.size()) + ")";
      return false;
    }
    for (const std::string& channel : layer.channels) {
      if (!names.insert(channel).second) {
        *error = "channel '" + channel + "' appears in more than one layer";
        return false;
      }
    }
  }
  return true;
}

TypeDesc StorageType(ChannelStorage storage) {
  switch (storage) {
    case ChannelStorage::Half:
      return OIIO::TypeHalf;
    case ChannelStorage::Float:
      return OIIO::TypeFloat;
    case ChannelStorage::Uint:
      return OIIO::TypeUInt32;
  }
  return OIIO::TypeFloat;
}

void AddMetadata(const ImageLayers& image, ImageSpec* spec) {
  for (const auto& [key, value] : image.metadata) spec->attribute(key, value);
}

// Every channel of every layer, each in its storage type, as one native pixel buffer.
bool PrepareExr(const ImageLayers& image, ImageSpec* spec, std::vector<unsigned char>* pixels) {
  std::vector<std::string> names;
  std::vector<TypeDesc> formats;
  for (const ImageLayer& layer : image.layers) {
    for (const std::string& channel : layer.channels) {
      names.push_back(channel);
      formats.push_back(StorageType(layer.storage));
    }
  }
  *spec = ImageSpec(image.width, image.height, int(names.size()), OIIO::TypeFloat);
  spec->channelnames = names;
  const bool mixed =
      std::any_of(formats.begin(), formats.end(), [&](TypeDesc t) { return t != formats.front(); });
  if (mixed) {
    spec->channelformats = formats;
  } else {
    spec->set_format(formats.front());
  }
  spec->alpha_channel = -1;
  spec->z_channel = -1;
  for (size_t c = 0; c < names.size(); ++c) {
    if (names[c] == "A") spec->alpha_channel = int(c);
    if (names[c] == "Z") spec->z_channel = int(c);
  }
  spec->attribute("oiio:ColorSpace", "Linear");
  AddMetadata(image, spec);

  size_t pixelBytes = 0;
  for (TypeDesc t : formats) pixelBytes += t.size();
  const size_t count = size_t(image.width) * image.height;
  pixels->assign(count * pixelBytes, 0);
  size_t channelOffset = 0;
  for (const ImageLayer& layer : image.layers) {
    const size_t n = layer.channels.size();
    const size_t bytes = StorageType(layer.storage).size();
    for (size_t c = 0; c < n; ++c, channelOffset += bytes) {
      unsigned char* out = pixels->data() + channelOffset;
      for (size_t p = 0; p < count; ++p, out += pixelBytes) {
        if (layer.storage == ChannelStorage::Uint) {
          std::memcpy(out, &layer.uintValues[p * n + c], 4);
        } else if (layer.storage == ChannelStorage::Half) {
          const half h(layer.values[p * n + c]);
          std::memcpy(out, &h, 2);
        } else {
          std::memcpy(out, &layer.values[p * n + c], 4);
        }
      }
    }
  }
  return true;
}

// The color layer as 8-bit sRGB: unpremultiplied with straight alpha (PNG, TIFF), or RGB over
// black (JPEG, no alpha). Pixels come back as float; OIIO rounds them to 8 bits on write.
bool PrepareEightBit(const ImageLayers& image, const std::string& ext, ImageSpec* spec,
                     std::vector<float>* pixels, std::string* error) {
  const ImageLayer* color = image.Find("color");
  if (!color) {
    *error = ext + " output needs a layer named 'color'";
    return false;
  }
  const int n = int(color->channels.size());
  if ((n != 3 && n != 4) || color->storage == ChannelStorage::Uint) {
    *error = "the 'color' layer must have 3 or 4 float channels for " + ext + " output";
    return false;
  }
  const bool jpeg = ext == ".jpg" || ext == ".jpeg";
  ImageSpec linearSpec(image.width, image.height, n, OIIO::TypeFloat);
  linearSpec.alpha_channel = n == 4 ? 3 : -1;
  ImageBuf linear(linearSpec, const_cast<float*>(color->values.data()));
  ImageBuf straight;
  bool ok = true;
  if (n == 4 && jpeg) {
    ok = OIIO::ImageBufAlgo::channels(straight, linear, 3, {0, 1, 2});
  } else if (n == 4) {
    ok = OIIO::ImageBufAlgo::unpremult(straight, linear);
  } else {
    ok = straight.copy(linear);
  }
  ImageBuf encoded;
  ok = ok && OIIO::ImageBufAlgo::colorconvert(encoded, straight, "linear", "sRGB",
                                              /*unpremult=*/false);
  if (!ok) {
    *error = "linear to sRGB conversion failed: " +
             (encoded.has_error() ? encoded.geterror() : straight.geterror());
    return false;
  }
  const int channels = encoded.nchannels();
  *spec = ImageSpec(image.width, image.height, channels, OIIO::TypeUInt8);
  spec->channelnames = channels == 4 ? std::vector<std::string>{"R", "G", "B", "A"}
                                     : std::vector<std::string>{"R", "G", "B"};
  spec->alpha_channel = channels == 4 ? 3 : -1;
  if (channels == 4) spec->attribute("oiio:UnassociatedAlpha", 1);
  spec->attribute("oiio:ColorSpace", "sRGB");
  AddMetadata(image, spec);
  pixels->resize(size_t(image.width) * image.height * channels);
  encoded.get_pixels(OIIO::ROI::All(), OIIO::TypeFloat, pixels->data());
  return true;
}

bool Encode(OIIO::ImageOutput& output, const std::string& name, const ImageSpec& spec,
            TypeDesc format, const void* pixels, std::string* message) {
  if (!output.open(name, spec)) {
    *message = output.geterror();
    return false;
  }
  if (!output.write_image(format, pixels)) {
    *message = output.geterror();
    output.close();
    return false;
  }
  if (!output.close()) {
    *message = output.geterror();
    return false;
  }
  return true;
}

// The file's bytes through OIIO's in-memory output; the format comes from `path`'s extension.
bool EncodeInMemory(const std::string& path, const ImageSpec& spec, TypeDesc format,
                    const void* pixels, std::vector<unsigned char>* encoded, std::string* message) {
  OIIO::Filesystem::IOVecOutput memory(*encoded);
  auto output = OIIO::ImageOutput::create(path);
  if (!output) {
    *message = "no OpenImageIO writer: " + OIIO::geterror();
    return false;
  }
  if (!output->supports("ioproxy") || !output->set_ioproxy(&memory)) {
    *message = "the OpenImageIO writer for '" + path + "' cannot write to memory";
    return false;
  }
  return Encode(*output, path, spec, format, pixels, message);
}

// OIIO 2.4's TIFF writer says it supports an IOProxy but leaves the image size out of what
// it writes through one. TIFF goes through a scratch file beside the target instead, which
// must read back whole (a write error OIIO lost shows as a short file) before its bytes are
// taken and it is removed.
bool EncodeThroughScratchFile(const std::string& path, const ImageSpec& spec, TypeDesc format,
                              const void* pixels, std::vector<unsigned char>* encoded,
                              std::string* message) {
  const std::string scratch = TemporaryPathBeside(path);
  auto output = OIIO::ImageOutput::create(path);
  if (!output) {
    *message = "no OpenImageIO writer: " + OIIO::geterror();
    return false;
  }
  bool ok = Encode(*output, scratch, spec, format, pixels, message);
  output.reset();
  if (ok) {
    auto input = OIIO::ImageInput::open(scratch);
    std::vector<float> check(size_t(spec.width) * spec.height * spec.nchannels);
    ok = input && input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeFloat, check.data());
    if (!ok)
      *message =
          "the written file does not read back: " + (input ? input->geterror() : OIIO::geterror());
  }
  if (ok) {
    std::ifstream in(scratch, std::ios::binary);
    encoded->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    ok = !in.bad();
    if (!ok) *message = "cannot read back the written file";
  }
  std::remove(scratch.c_str());
  return ok;
}

}  // namespace

const char* ExrCompressions() { return kExrCompressions; }

bool IsExrCompression(const std::string& name) {
  std::istringstream names(kExrCompressions);
  for (std::string n; names >> n;)
    if (n == name) return true;
  return false;
}

const ImageLayer* ImageLayers::Find(const std::string& name) const {
  for (const ImageLayer& layer : layers)
    if (layer.name == name) return &layer;
  return nullptr;
}

const ImageChannel* LoadedImage::Find(const std::string& name) const {
  for (const ImageChannel& channel : channels)
    if (channel.name == name) return &channel;
  return nullptr;
}

bool WriteImage(const std::string& path, const ImageLayers& layers, std::string* error,
                const ImageWriteOptions& options) {
  std::string message;
  auto fail = [&](const std::string& what) {
    if (error) *error = "cannot write '" + path + "': " + what;
    return false;
  };
  const std::string ext = LowerExtension(path);
  const FileKind kind = KindOf(ext);
  if (kind == FileKind::Unsupported)
    return fail("unsupported image format '" + ext + "' (supported: " + kSupported + ")");
  if (!ValidateLayers(layers, &message)) return fail(message);

  // PNG without OpenImageIO where its bytes are OpenImageIO's: with $OCIO set, OpenImageIO's
  // "sRGB" is that config's, so it converts.
  if (ext == ".png" && !options.pngThroughOiio && !std::getenv("OCIO") &&
      EncodesPngWithoutOiio(layers)) {
    std::vector<unsigned char> encoded;
    if (!EncodePng(layers, options.pngCompression, &encoded, &message)) return fail(message);
    if (!WriteFileAtomic(path, encoded.data(), encoded.size(), &message)) {
      if (error) *error = message;
      return false;
    }
    return true;
  }

  ImageSpec spec;
  std::vector<unsigned char> exrPixels;
  std::vector<float> eightBitPixels;
  if (kind == FileKind::Exr) {
    PrepareExr(layers, &spec, &exrPixels);
    if (!IsExrCompression(options.exrCompression))
      return fail("unknown EXR compression '" + options.exrCompression + "'");
    spec.attribute("compression", options.exrCompression);
  } else if (!PrepareEightBit(layers, ext, &spec, &eightBitPixels, &message)) {
    return fail(message);
  }
  if (ext == ".png")
    spec.attribute("png:compressionLevel", std::clamp(options.pngCompression, 0, 9));

  // Encoded into memory, then written by WriteFileAtomic: OIIO's writers do not report every
  // failed write (a PNG on a full disk closed without an error as 0 bytes, an EXR with its
  // last blocks missing), so the bytes reach the disk through a write that checks each step.
  std::vector<unsigned char> encoded;
  const void* pixels = kind == FileKind::Exr ? static_cast<const void*>(exrPixels.data())
                                             : static_cast<const void*>(eightBitPixels.data());
  const TypeDesc format = kind == FileKind::Exr ? OIIO::TypeUnknown : OIIO::TypeFloat;
  const bool tiff = ext == ".tif" || ext == ".tiff";
  if (!(tiff ? EncodeThroughScratchFile(path, spec, format, pixels, &encoded, &message)
             : EncodeInMemory(path, spec, format, pixels, &encoded, &message)))
    return fail(message);
  if (!WriteFileAtomic(path, encoded.data(), encoded.size(), &message)) {
    if (error) *error = message;
    return false;
  }
  return true;
}

bool WritesEveryAov(const std::string& path) {
  return KindOf(LowerExtension(path)) == FileKind::Exr;
}

bool CheckWritable(const std::string& outputPattern, std::string* error) {
  auto fail = [&](const std::string& what) {
    if (error) *error = "output '" + outputPattern + "': " + what;
    return false;
  };
  std::string message;
  const std::string ext = LowerExtension(outputPattern);
  if (ext.empty()) return fail(std::string("no file extension (use one of ") + kSupported + ")");
  if (KindOf(ext) == FileKind::Unsupported)
    return fail("unsupported image format '" + ext + "' (supported: " + kSupported + ")");
  if (!OIIO::ImageOutput::create("probe" + ext))
    return fail("this OpenImageIO build has no writer for '" + ext + "'");
  if (!CheckReplaceable(outputPattern, &message)) {
    if (error) *error = "output " + message;
    return false;
  }
  return true;
}

bool ReadImage(const std::string& path, LoadedImage* image, std::string* error) {
  // As stored: without this, OIIO premultiplies the straight alpha of PNG/TIFF on read.
  ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(path, &config);
  if (!input) {
    if (error) *error = "cannot read '" + path + "': " + OIIO::geterror();
    return false;
  }
  const ImageSpec& spec = input->spec();
  const int n = spec.nchannels;
  const size_t count = size_t(spec.width) * spec.height;
  std::vector<float> interleaved(count * n);
  if (!input->read_image(0, 0, 0, n, OIIO::TypeFloat, interleaved.data())) {
    if (error) *error = "cannot read '" + path + "': " + input->geterror();
    return false;
  }
  image->width = spec.width;
  image->height = spec.height;
  image->channels.assign(n, {});
  for (int c = 0; c < n; ++c) {
    ImageChannel& channel = image->channels[c];
    channel.name = spec.channel_name(c);
    const TypeDesc format = spec.channelformat(c);
    channel.format = format.c_str();
    channel.values.resize(count);
    for (size_t p = 0; p < count; ++p) channel.values[p] = interleaved[p * n + c];
    if (format.basetype == TypeDesc::UINT32 || format.basetype == TypeDesc::INT32) {
      channel.uintValues.resize(count);
      if (!input->read_image(0, 0, c, c + 1, OIIO::TypeUInt32, channel.uintValues.data())) {
        if (error) *error = "cannot read '" + path + "': " + input->geterror();
        return false;
      }
    }
  }
  image->metadata.clear();
  for (const OIIO::ParamValue& p : spec.extra_attribs)
    if (p.type() == OIIO::TypeString) image->metadata[p.name().string()] = p.get_string();
  return true;
}

}  // namespace hds
