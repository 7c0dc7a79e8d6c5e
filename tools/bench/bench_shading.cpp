// Cost of the CPU reference evaluator per pixel (what a GPU/CPU comparison of a frame costs):
// a 3-tone toon pixel with edge + detail offsets and a lit-sphere pixel with diffuse, specular
// and stroke maps, each lit by 2 lights.

#include <benchmark/benchmark.h>

#include <cmath>

#include "shading/litsphere_maps.h"
#include "shading/reference_shader.h"

namespace hds {
namespace {

std::vector<sl::ShadingLight> TwoLights() {
  std::vector<sl::ShadingLight> lights;
  for (int i = 0; i < 2; ++i) {
    LightData d;
    d.type = i == 0 ? LightType::Distant : LightType::Sphere;
    d.worldTransform[3] = glm::dvec4(2.0 * i, 1.0, 3.0, 1.0);
    if (i == 1) d.straight = StraightLightParams{0.6f, 0.3f, 0.7f, true};
    lights.push_back(ToShadingLight(d));
  }
  return lights;
}

PixelInputs Pixel(int i) {
  PixelInputs in;
  float a = 0.001f * i;
  in.N = glm::normalize(glm::vec3(std::sin(a), std::cos(3 * a), 1.0f));
  in.P = glm::vec3(std::sin(a), 0.3f, std::cos(a));
  in.st = glm::vec2(std::fmod(a, 1.0f), 0.5f);
  in.E = std::fmod(a, 1.0f);
  in.D = in.st.y;
  return in;
}

void BM_ToonReferencePixel(benchmark::State& state) {
  ToonMaterial m;
  m.diffuseRamp.positions = {-1.0f, 0.0f, 0.6f};
  m.diffuseRamp.colors = {glm::vec3(0.2f), glm::vec3(0.6f), glm::vec3(1.0f)};
  m.specularRamp.positions = {-1.0f, 0.95f};
  m.specularRamp.colors = {glm::vec3(0.0f), glm::vec3(1.0f)};
  m.edgeWidth = {0.0f, 0.3f, 0.3f};
  m.edgeHeight = {0.0f, 0.2f, 0.2f};
  m.detailStrength = {0.0f, 0.05f, 0.05f};
  m.detailFrequency = {0.0f, 40.0f, 40.0f};
  sl::ToonParams p = ToShaderParams(m);
  auto lights = TwoLights();
  int i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ShadeToonPixel(p, Pixel(i++), lights));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ToonReferencePixel);

void BM_LitSphereReferencePixel(benchmark::State& state) {
  static const std::vector<GeneratedImage> maps = GenerateShippedMaps(64);
  auto texture = [](const GeneratedImage& g) {
    return Texture::FromTexels(g.width, g.height, g.channels, g.pixels);
  };
  Texture diffuse = texture(maps[1]), specular = texture(maps[2]), stroke = texture(maps[5]);
  LitSphereMaterial m;
  m.rimStrength = 0.5f;
  m.rimSize = 30.0f;
  m.strokeFile = "stroke";
  sl::LitSphereParams p = ToShaderParams(m);
  LitSphereTextures t{&diffuse, &specular, &stroke, glm::vec2(4.0f)};
  auto lights = TwoLights();
  int i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(ShadeLitSpherePixel(p, Pixel(i++), CameraFrame{}, lights, t));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LitSphereReferencePixel);

}  // namespace
}  // namespace hds
