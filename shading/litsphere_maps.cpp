#include "shading/litsphere_maps.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/glm.hpp>

#include "shading/texture.h"

namespace hds {
namespace {

const float kPi = 3.14159265358979f;
const int kSuperSamples = 4;  // per axis, for smooth painted edges

// A painted color at map coordinates (r, θ) with straight alpha.
using Painter = std::function<glm::vec4(float r, float theta)>;

glm::vec3 Hex(unsigned rgb) {
  return glm::vec3((rgb >> 16) & 255, (rgb >> 8) & 255, rgb & 255) / 255.0f;
}

float Smooth(float e0, float e1, float x) {
  float t = glm::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Tones separated at `edges` (ascending r), with a soft painted boundary of `softness`.
glm::vec3 Bands(float r, const std::vector<float>& edges, const std::vector<glm::vec3>& tones,
                float softness) {
  glm::vec3 c = tones[0];
  for (size_t i = 0; i < edges.size(); ++i) {
    c = glm::mix(c, tones[i + 1], Smooth(edges[i] - softness, edges[i] + softness, r));
  }
  return c;
}

// An elliptic spot at polar center (rc, θc) with radii (a along θ-direction, b radial), rotated.
float Spot(float r, float theta, glm::vec2 center, glm::vec2 radii, float angle, float softness) {
  glm::vec2 p(r * std::cos(theta), r * std::sin(theta));
  glm::vec2 d = p - center;
  float c = std::cos(angle), s = std::sin(angle);
  glm::vec2 q(c * d.x + s * d.y, -s * d.x + c * d.y);
  float e = glm::length(q / radii);
  return 1.0f - Smooth(1.0f - softness, 1.0f + softness, e);
}

// Figure 6.20: two flat tones, white facing the light, black away, a thin gray transition.
glm::vec4 Minimal(float r, float) {
  return glm::vec4(Bands(r, {0.47f}, {Hex(0xf4f1ea), Hex(0x15151a)}, 0.01f), 1.0f);
}

// Figure 6.21: stepped warm tones whose boundaries waver as if painted, a cool reflected light
// on the far side.
glm::vec4 Illustrative(float r, float theta) {
  float wobble = 0.025f * std::sin(3.0f * theta + 0.7f) + 0.015f * std::sin(7.0f * theta);
  std::vector<glm::vec3> tones = {Hex(0xfde9cf), Hex(0xf2b98a), Hex(0xc96f4a), Hex(0x6b3a3f),
                                  Hex(0x3e4a6b)};
  return glm::vec4(Bands(r + wobble, {0.28f, 0.5f, 0.7f, 0.9f}, tones, 0.012f), 1.0f);
}

glm::vec4 IllustrativeSpecular(float r, float theta) {
  // A main highlight slightly toward +v and a small secondary glint.
  float main = Spot(r, theta, glm::vec2(0.02f, 0.05f), glm::vec2(0.16f, 0.11f), 0.5f, 0.08f);
  float glint = Spot(r, theta, glm::vec2(0.2f, 0.2f), glm::vec2(0.04f, 0.04f), 0.0f, 0.15f);
  float a = std::max(main, glint);
  return glm::vec4(Hex(0xfffdf5), a);
}

// Figure 6.22: gold with anisotropic bands along u (reflections of a horizon) over the radial
// shading.
glm::vec4 Metallic(float r, float theta) {
  float v = r * std::sin(theta);
  float band = 0.5f + 0.5f * std::sin(9.0f * v + 1.3f * std::sin(3.0f * r));
  glm::vec3 base = Bands(r, {0.35f, 0.62f, 0.85f},
                         {Hex(0xffe08a), Hex(0xe0a030), Hex(0x8a5410), Hex(0x3a2208)}, 0.04f);
  glm::vec3 dark = base * 0.55f;
  return glm::vec4(glm::mix(dark, base, 0.35f + 0.65f * band), 1.0f);
}

glm::vec4 MetallicSpecular(float r, float theta) {
  // Several long thin highlights (multiple lights painted into one map).
  float a = 0.0f;
  a = std::max(a, Spot(r, theta, glm::vec2(0.0f, 0.02f), glm::vec2(0.42f, 0.035f), 0.0f, 0.2f));
  a = std::max(a, Spot(r, theta, glm::vec2(-0.05f, 0.22f), glm::vec2(0.3f, 0.025f), 0.1f, 0.25f));
  a = std::max(a, Spot(r, theta, glm::vec2(0.1f, -0.25f), glm::vec2(0.25f, 0.02f), -0.15f, 0.3f));
  return glm::vec4(Hex(0xfff6d8), a);
}

// A lit-sphere map: outside the unit disk the diffuse color continues the rim (so bilinear
// clamp sampling at the edge sees the rim), the specular map is transparent.
GeneratedImage PaintSphere(const std::string& name, int size, int channels, const Painter& paint) {
  GeneratedImage img{name, size, size, channels, {}};
  img.pixels.reserve(static_cast<size_t>(size) * size * channels);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      glm::vec4 sum(0.0f);
      for (int sy = 0; sy < kSuperSamples; ++sy) {
        for (int sx = 0; sx < kSuperSamples; ++sx) {
          float u = (x + (sx + 0.5f) / kSuperSamples) / size * 2.0f - 1.0f;
          float v = 1.0f - (y + (sy + 0.5f) / kSuperSamples) / size * 2.0f;  // image top: v = 1
          float r = std::sqrt(u * u + v * v);
          glm::vec4 c = paint(std::min(r, 1.0f), std::atan2(v, u));
          if (channels == 4 && r > 1.0f) c.w = 0.0f;
          // Straight alpha: accumulate color weighted by alpha.
          sum += glm::vec4(glm::vec3(c) * (channels == 4 ? c.w : 1.0f), c.w);
        }
      }
      sum /= float(kSuperSamples * kSuperSamples);
      glm::vec3 color = channels == 4 && sum.w > 0.0f ? glm::vec3(sum) / sum.w : glm::vec3(sum);
      for (int c = 0; c < 3; ++c) img.pixels.push_back(glm::clamp(color[c], 0.0f, 1.0f));
      if (channels == 4) img.pixels.push_back(glm::clamp(sum.w, 0.0f, 1.0f));
    }
  }
  return img;
}

// A small deterministic hash in [0, 1) for painted irregularity.
float Hash(int i) {
  unsigned h = static_cast<unsigned>(i) * 2654435761u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 0xffffff) / float(0x1000000);
}

// Tileable hatching around gray 0.5: dark strokes (offset toward -1) along one or two
// diagonals, each stroke with its own weight, on light paper (slightly above 0.5).
GeneratedImage Hatch(const std::string& name, int size, bool cross) {
  GeneratedImage img{name, size, size, 1, {}};
  const int period = size / 16;  // 16 strokes across: tiles seamlessly
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      float value = 0.0f;
      for (int dir = 0; dir < (cross ? 2 : 1); ++dir) {
        int d = dir == 0 ? (x + y) : (x - y + size);
        int line = (d / period) % (2 * 16);
        float f = float(d % period) / period;  // position across the stroke
        float width = 0.25f + 0.2f * Hash(line + 97 * dir);
        float ink = 1.0f - Smooth(width - 0.08f, width + 0.08f, std::abs(f - 0.5f) * 2.0f);
        value = std::max(value, ink * (0.7f + 0.3f * Hash(line * 7 + dir)));
      }
      img.pixels.push_back(glm::clamp((cross ? 0.66f : 0.58f) - 0.5f * value, 0.0f, 1.0f));
    }
  }
  return img;
}

}  // namespace

std::vector<GeneratedImage> GenerateShippedMaps(int size) {
  std::vector<GeneratedImage> maps;
  maps.push_back(PaintSphere("litsphere_minimal.png", size, 3, Minimal));
  maps.push_back(PaintSphere("litsphere_illustrative.png", size, 3, Illustrative));
  maps.push_back(PaintSphere("litsphere_illustrative_specular.png", size, 4, IllustrativeSpecular));
  maps.push_back(PaintSphere("litsphere_metallic.png", size, 3, Metallic));
  maps.push_back(PaintSphere("litsphere_metallic_specular.png", size, 4, MetallicSpecular));
  maps.push_back(Hatch("stroke_hatch.png", size, false));
  maps.push_back(Hatch("stroke_crosshatch.png", size, true));
  return maps;
}

bool WriteShippedMaps(const std::string& dir, int size, Diagnostics& diag) {
  bool ok = true;
  for (const GeneratedImage& img : GenerateShippedMaps(size)) {
    ok = WriteTextureImage(dir + "/" + img.fileName, img.width, img.height, img.channels,
                           img.pixels, diag) &&
         ok;
  }
  return ok;
}

}  // namespace hds
