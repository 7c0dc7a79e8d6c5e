#include "shading/texture.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "base/interrupt.h"
#include "base/memory_budget.h"
#include "base/regular_file.h"
#include "base/temporary_file.h"
#include "base/usdz_package.h"

namespace hds {
namespace {

using OIIO::ImageBuf;
using OIIO::ImageSpec;
using OIIO::ROI;
using OIIO::TypeDesc;

int WrapIndex(int i, int n, TextureWrap wrap) {
  if (wrap == TextureWrap::Clamp) return std::clamp(i, 0, n - 1);
  int m = i % n;
  return m < 0 ? m + n : m;
}

// Image rows (top-down) <-> texture rows (bottom-up).
std::vector<float> FlipRows(const std::vector<float>& in, int width, int height, int channels) {
  std::vector<float> out(in.size());
  size_t row = static_cast<size_t>(width) * channels;
  for (int y = 0; y < height; ++y) {
    std::copy_n(in.begin() + row * y, row, out.begin() + row * (height - 1 - y));
  }
  return out;
}

// a + (b - a) t: exact where a == b (flat regions and 1 x 1 maps sample their texel exactly).
glm::vec4 Lerp(glm::vec4 a, glm::vec4 b, float t) { return a + (b - a) * t; }

bool IsLinearName(const std::string& colorSpace) {
  std::string s = colorSpace;
  std::transform(s.begin(), s.end(), s.begin(), ::tolower);
  return s == "linear" || s == "scene_linear" || s == "lin_srgb" || s == "raw";
}

// What Load holds at its peak, in copies of the float texels: the pixels and their flipped
// copy, the sRGB conversion's two buffers, the mip chain (a third more).
constexpr double kLoadCopiesAtPeak = 5.0;

// The image averaged over factor x factor blocks (partial blocks at the right and bottom
// edges average what they hold), read `factor` rows at a time.
bool ReadDownsampled(OIIO::ImageInput& in, int channels, int factor, std::vector<float>* out) {
  const ImageSpec& spec = in.spec();
  const int w = (spec.width + factor - 1) / factor, h = (spec.height + factor - 1) / factor;
  out->assign(size_t(w) * h * channels, 0.0f);
  std::vector<float> strip(size_t(spec.width) * factor * channels);
  std::vector<float> sums(size_t(w) * channels);
  for (int oy = 0; oy < h; ++oy) {
    ThrowIfInterrupted();
    const int y0 = spec.y + oy * factor, y1 = std::min(y0 + factor, spec.y + spec.height);
    if (!in.read_scanlines(0, 0, y0, y1, 0, 0, channels, TypeDesc::FLOAT, strip.data()))
      return false;
    std::fill(sums.begin(), sums.end(), 0.0f);
    for (int y = 0; y < y1 - y0; ++y)
      for (int x = 0; x < spec.width; ++x)
        for (int c = 0; c < channels; ++c)
          sums[size_t(x / factor) * channels + c] +=
              strip[(size_t(y) * spec.width + x) * channels + c];
    for (int ox = 0; ox < w; ++ox) {
      const int cols = std::min(factor, spec.width - ox * factor);
      const float n = float(cols * (y1 - y0));
      for (int c = 0; c < channels; ++c)
        (*out)[(size_t(oy) * w + ox) * channels + c] = sums[size_t(ox) * channels + c] / n;
    }
  }
  return true;
}

}  // namespace

std::optional<Texture> Texture::Load(const std::string& path, TextureRole role, Diagnostics& diag) {
  SourceLocation where{path, 0, 0, ""};
  // A texture inside a .usdz package is read from memory (OIIO's IOProxy), never extracted;
  // the member's name picks the image format. OIIO would block on a FIFO and read /dev/zero
  // forever: only regular files (or package members) reach it.
  std::string packed;
  std::unique_ptr<OIIO::Filesystem::IOMemReader> memory;
  std::string openName = path;
  if (IsPackagePath(path)) {
    std::string package, member, error;
    SplitInnermostPackage(path, package, member);
    if (!ReadAssetBytes(path, packed, error)) {
      diag.Warning(where, "cannot read texture: " + error, StrictClass::UnreadableTexture);
      return std::nullopt;
    }
    memory = std::make_unique<OIIO::Filesystem::IOMemReader>(packed.data(), packed.size());
    openName = member;
  } else if (const std::string why = CheckRegularFile(path); !why.empty()) {
    diag.Warning(where, "cannot read texture: " + why, StrictClass::UnreadableTexture);
    return std::nullopt;
  }
  auto in = OIIO::ImageInput::open(openName, nullptr, memory.get());
  if (!in) {
    diag.Warning(where, "cannot read texture: " + OIIO::geterror(), StrictClass::UnreadableTexture);
    return std::nullopt;
  }
  ImageSpec spec = in->spec();
  int channels = std::min(spec.nchannels, 4);
  if (spec.width <= 0 || spec.height <= 0 || channels <= 0) {
    diag.Warning(where, "texture has no pixels (expected a width, height and channels > 0)",
                 StrictClass::UnreadableTexture);
    return std::nullopt;
  }
  // The size comes from the header, before any texel is read: over the memory budget, the
  // texture is averaged down by a whole factor while it is read (a strip at a time).
  const double needed =
      double(spec.width) * spec.height * channels * sizeof(float) * kLoadCopiesAtPeak;
  const double budget = double(MemoryBudgetBytes());
  const int factor = needed > budget ? int(std::ceil(std::sqrt(needed / budget))) : 1;
  std::vector<float> pixels;
  if (factor > 1) {
    const int w = (spec.width + factor - 1) / factor, h = (spec.height + factor - 1) / factor;
    diag.Warning(where, "texture is " + std::to_string(spec.width) + "x" +
                            std::to_string(spec.height) + ": loading it needs about " +
                            MemoryText(needed) + ", over the memory limit of " +
                            MemoryText(budget) + " (--memory-limit); downsampled by " +
                            std::to_string(factor) + " to " + std::to_string(w) + "x" +
                            std::to_string(h));
    if (!ReadDownsampled(*in, channels, factor, &pixels)) {
      diag.Warning(where, "cannot read texture pixels: " + in->geterror(),
                   StrictClass::UnreadableTexture);
      return std::nullopt;
    }
    spec.width = w;
    spec.height = h;
  } else {
    pixels.resize(static_cast<size_t>(spec.width) * spec.height * channels);
    // A large texture takes seconds to decode: the progress callback stops it on a signal.
    const auto stopOnInterrupt = [](void*, float) { return InterruptRequested(); };
    if (!in->read_image(0, 0, 0, channels, TypeDesc::FLOAT, pixels.data(), OIIO::AutoStride,
                        OIIO::AutoStride, OIIO::AutoStride, stopOnInterrupt)) {
      ThrowIfInterrupted();
      diag.Warning(where, "cannot read texture pixels: " + in->geterror(),
                   StrictClass::UnreadableTexture);
      return std::nullopt;
    }
  }
  ThrowIfInterrupted();
  in->close();

  bool decodeSrgb = role == TextureRole::Color && !spec.format.is_floating_point() &&
                    !IsLinearName(spec.get_string_attribute("oiio:ColorSpace"));
  if (decodeSrgb) {
    // colorconvert treats a 2-channel image as color + color: give gray its RGB(A) first.
    ImageSpec bufSpec(spec.width, spec.height, channels, TypeDesc::FLOAT);
    ImageBuf buf(bufSpec, pixels.data());
    ImageBuf color;
    if (channels == 1) {
      color = OIIO::ImageBufAlgo::channels(buf, 3, {0, 0, 0});
    } else if (channels == 2) {
      color = OIIO::ImageBufAlgo::channels(buf, 4, {0, 0, 0, 1});
    } else {
      color.copy(buf);
    }
    int outChannels = color.nchannels();
    ImageSpec& colorSpec = color.specmod();
    colorSpec.alpha_channel = outChannels == 4 ? 3 : -1;
    ImageBuf linear;
    if (!OIIO::ImageBufAlgo::colorconvert(linear, color, "sRGB", "linear", true)) {
      diag.Warning(where, "cannot decode sRGB texture: " + linear.geterror(),
                   StrictClass::UnreadableTexture);
      return std::nullopt;
    }
    channels = outChannels;
    pixels.assign(static_cast<size_t>(spec.width) * spec.height * channels, 0.0f);
    linear.get_pixels(ROI(0, spec.width, 0, spec.height, 0, 1, 0, channels), TypeDesc::FLOAT,
                      pixels.data());
  }
  Texture tex = FromTexels(spec.width, spec.height, channels,
                           FlipRows(pixels, spec.width, spec.height, channels), &diag, path);
  tex.path_ = path;
  return tex;
}

Texture Texture::FromTexels(int width, int height, int channels, std::vector<float> texels,
                            Diagnostics* diag, const std::string& name) {
  Texture tex;
  tex.channels_ = std::clamp(channels, 1, 4);
  size_t nonFinite = 0;
  for (float& v : texels) {
    if (!std::isfinite(v)) {
      v = 0.0f;
      ++nonFinite;
    }
  }
  if (nonFinite > 0 && diag) {
    diag->Warning({name, 0, 0, ""},
                  std::to_string(nonFinite) + " non-finite texel values (NaN/Inf) replaced by 0");
  }
  TextureLevel base;
  base.width = std::max(width, 1);
  base.height = std::max(height, 1);
  base.texels = std::move(texels);
  base.texels.resize(static_cast<size_t>(base.width) * base.height * tex.channels_, 0.0f);
  tex.levels_.push_back(std::move(base));
  tex.BuildMipChain();
  return tex;
}

// Each level halves the previous one (rounding down, at least 1) with OpenImageIO's box filter.
void Texture::BuildMipChain() {
  while (levels_.back().width > 1 || levels_.back().height > 1) {
    const TextureLevel& prev = levels_.back();
    ImageSpec spec(prev.width, prev.height, channels_, TypeDesc::FLOAT);
    ImageBuf src(spec, const_cast<float*>(prev.texels.data()));
    TextureLevel next;
    next.width = std::max(prev.width / 2, 1);
    next.height = std::max(prev.height / 2, 1);
    ImageBuf dst = OIIO::ImageBufAlgo::resize(
        src, "box", 0.0f, ROI(0, next.width, 0, next.height, 0, 1, 0, channels_));
    next.texels.assign(static_cast<size_t>(next.width) * next.height * channels_, 0.0f);
    dst.get_pixels(ROI(0, next.width, 0, next.height, 0, 1, 0, channels_), TypeDesc::FLOAT,
                   next.texels.data());
    levels_.push_back(std::move(next));
  }
}

glm::vec4 Texture::Fetch(int level, int x, int y) const {
  const TextureLevel& l = levels_[std::clamp(level, 0, levelCount() - 1)];
  x = std::clamp(x, 0, l.width - 1);
  y = std::clamp(y, 0, l.height - 1);
  const float* p = &l.texels[(static_cast<size_t>(y) * l.width + x) * channels_];
  switch (channels_) {
    case 1:
      return glm::vec4(p[0], p[0], p[0], 1.0f);
    case 2:
      return glm::vec4(p[0], p[0], p[0], p[1]);
    case 3:
      return glm::vec4(p[0], p[1], p[2], 1.0f);
    default:
      return glm::vec4(p[0], p[1], p[2], p[3]);
  }
}

glm::vec4 Texture::SampleBilinear(int level, glm::vec2 st, TextureWrap wrap) const {
  const TextureLevel& l = levels_[level];
  float x = st.x * l.width - 0.5f;
  float y = st.y * l.height - 0.5f;
  float x0f = std::floor(x);
  float y0f = std::floor(y);
  float fx = x - x0f;
  float fy = y - y0f;
  int x0 = static_cast<int>(x0f);
  int y0 = static_cast<int>(y0f);
  int xa = WrapIndex(x0, l.width, wrap), xb = WrapIndex(x0 + 1, l.width, wrap);
  int ya = WrapIndex(y0, l.height, wrap), yb = WrapIndex(y0 + 1, l.height, wrap);
  glm::vec4 bottom = Lerp(Fetch(level, xa, ya), Fetch(level, xb, ya), fx);
  glm::vec4 top = Lerp(Fetch(level, xa, yb), Fetch(level, xb, yb), fx);
  return Lerp(bottom, top, fy);
}

glm::vec4 Texture::Sample(glm::vec2 st, TextureFilter filter, TextureWrap wrap, float lod) const {
  if (levels_.empty()) return glm::vec4(0.0f);
  if (!std::isfinite(st.x) || !std::isfinite(st.y)) st = glm::vec2(0.0f);
  if (filter == TextureFilter::Nearest) {
    const TextureLevel& l = levels_[0];
    // Clamp first: an st far outside would overflow the int conversion.
    float sx = std::clamp(st.x, -1.0e6f, 1.0e6f), sy = std::clamp(st.y, -1.0e6f, 1.0e6f);
    int x = WrapIndex(static_cast<int>(std::floor(sx * l.width)), l.width, wrap);
    int y = WrapIndex(static_cast<int>(std::floor(sy * l.height)), l.height, wrap);
    return Fetch(0, x, y);
  }
  st = glm::clamp(st, glm::vec2(-1.0e6f), glm::vec2(1.0e6f));
  if (filter == TextureFilter::Bilinear) return SampleBilinear(0, st, wrap);
  float l = std::clamp(std::isfinite(lod) ? lod : 0.0f, 0.0f, static_cast<float>(levelCount() - 1));
  int l0 = static_cast<int>(std::floor(l));
  int l1 = std::min(l0 + 1, levelCount() - 1);
  return Lerp(SampleBilinear(l0, st, wrap), SampleBilinear(l1, st, wrap), l - l0);
}

bool WriteTextureImage(const std::string& path, int width, int height, int channels,
                       const std::vector<float>& texels, Diagnostics& diag) {
  SourceLocation where{path, 0, 0, ""};
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  TypeDesc format =
      ext == ".exr" ? TypeDesc::HALF : (ext == ".png" ? TypeDesc::UINT8 : TypeDesc::FLOAT);
  ImageSpec spec(width, height, channels, format);
  if (channels == 4) {
    spec.alpha_channel = 3;
    spec.attribute("oiio:UnassociatedAlpha", 1);
  }
  // Written beside the target and renamed over it once complete: a failed write leaves what
  // was there.
  const std::string temporary = TemporaryPathBeside(path);
  auto fail = [&](const std::string& what) {
    std::remove(temporary.c_str());
    diag.Error(where, what);
    return false;
  };
  if (width <= 0 || height <= 0 || channels < 1 || channels > 4 ||
      texels.size() != size_t(width) * height * channels)
    return fail("cannot write image: " + std::to_string(width) + "x" + std::to_string(height) +
                "x" + std::to_string(channels) + " does not match " +
                std::to_string(texels.size()) + " values");
  auto out = OIIO::ImageOutput::create(temporary);
  if (!out) return fail("cannot write image (unknown format?): " + OIIO::geterror());
  if (!out->open(temporary, spec) || !out->write_image(TypeDesc::FLOAT, texels.data()) ||
      !out->close())
    return fail("cannot write image: " + out->geterror());
  out.reset();
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    return fail(std::string("cannot replace the file: ") + std::strerror(errno));
  return true;
}

}  // namespace hds
