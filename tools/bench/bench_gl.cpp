// The raster baseline the renderer's passes are compared against: a 1M-triangle grid at
// 1920x1080 with a trivial Lambert shader, glFinish per frame. The grid covers every pixel with
// ~2-pixel triangles, like a dense mesh filling the frame; shrinking it to a few pixels removes
// about half of the cost on llvmpipe (the rest is vertex work and triangle setup). TOOLCHAIN.md
// reports ~72 ms (RGBA32F + depth), ~87 ms (3 targets), ~61 ms (RGBA8) for its own grid. "CPU"
// is the whole process (llvmpipe's threads included): on a busy machine it moves less than wall
// time.
#include <benchmark/benchmark.h>
#include <epoxy/gl.h>

#include <chrono>
#include <cmath>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "delegate/egl_context.h"
#include "delegate/gl_buffer.h"
#include "delegate/gl_framebuffer.h"
#include "delegate/gl_program.h"

namespace {

constexpr int kWidth = 1920;
constexpr int kHeight = 1080;
constexpr int kQuadsX = 1000;  // 1000 x 500 quads = 1,000,000 triangles
constexpr int kQuadsY = 500;

const char* kVertex = R"(#version 450 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
out vec3 vNormal;
void main() {
  vNormal = aNormal;
  gl_Position = vec4(aPosition.xy, aPosition.z * 0.5 + 0.5, 1.0);
}
)";

// TARGETS is 1 or 3 (color, normal, depth as the renderer's G-buffer would).
const char* kFragment = R"(
in vec3 vNormal;
layout(location = 0) out vec4 outColor;
#if TARGETS > 1
layout(location = 1) out vec4 outNormal;
layout(location = 2) out float outDepth;
#endif
uniform vec3 uLight;
void main() {
  vec3 n = normalize(vNormal);
  outColor = vec4(vec3(0.8) * max(dot(n, uLight), 0.0), 1.0);
#if TARGETS > 1
  outNormal = vec4(n, 0.0);
  outDepth = gl_FragCoord.z;
#endif
}
)";

// The context and the grid, made once per process; null with `error` when EGL fails.
struct Scene {
  std::unique_ptr<hds::EglContext> context;
  hds::GlBuffer vertices;  // interleaved position, normal
  hds::GlBuffer indices;
  std::unique_ptr<hds::GlVertexArray> vao;
  GLsizei indexCount = 0;
  std::string error;
};

Scene& SharedScene() {
  static Scene scene = [] {
    Scene s;
    s.context = hds::EglContext::Create(&s.error);
    if (!s.context) return s;
    // A gently waving height field over clip space, so normals (and shading) vary.
    std::vector<glm::vec3> data;
    data.reserve(size_t(kQuadsX + 1) * (kQuadsY + 1) * 2);
    for (int j = 0; j <= kQuadsY; ++j) {
      for (int i = 0; i <= kQuadsX; ++i) {
        const float u = float(i) / kQuadsX, v = float(j) / kQuadsY;
        const float a = 12.0f * u, b = 9.0f * v;
        const float z = 0.3f * std::sin(a) * std::cos(b);
        const glm::vec3 normal =
            glm::normalize(glm::vec3(-0.3f * 12.0f * std::cos(a) * std::cos(b) / 2.0f,
                                     0.3f * 9.0f * std::sin(a) * std::sin(b) / 2.0f, 1.0f));
        data.push_back({u * 2.0f - 1.0f, v * 2.0f - 1.0f, z});
        data.push_back(normal);
      }
    }
    std::vector<uint32_t> index;
    index.reserve(size_t(kQuadsX) * kQuadsY * 6);
    for (int j = 0; j < kQuadsY; ++j) {
      for (int i = 0; i < kQuadsX; ++i) {
        const uint32_t a = uint32_t(j * (kQuadsX + 1) + i), b = a + 1;
        const uint32_t c = a + (kQuadsX + 1), d = c + 1;
        index.insert(index.end(), {a, b, d, a, d, c});
      }
    }
    s.vertices.Upload(data);
    s.indices.Upload(index);
    s.indexCount = GLsizei(index.size());
    s.vao = std::make_unique<hds::GlVertexArray>();
    s.vao->SetFloatAttribute(0, s.vertices, 3, 2 * sizeof(glm::vec3), 0);
    s.vao->SetFloatAttribute(1, s.vertices, 3, 2 * sizeof(glm::vec3), sizeof(glm::vec3));
    s.vao->SetIndexBuffer(s.indices);
    return s;
  }();
  return scene;
}

void BM_GlLambert1MTriangles(benchmark::State& state, std::vector<GLenum> formats) {
  Scene& scene = SharedScene();
  if (!scene.context) {
    state.SkipWithError(("no EGL context: " + scene.error).c_str());
    return;
  }
  std::string error;
  hds::GlFramebuffer fbo;
  hds::GlProgram program;
  const std::string header =
      "#version 450 core\n#define TARGETS " + std::to_string(formats.size()) + "\n";
  if (!fbo.Create(kWidth, kHeight, formats, true, &error) ||
      !program.BuildGraphics(kVertex, header + kFragment, &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  program.SetUniform("uLight", glm::normalize(glm::vec3(0.3f, 0.5f, 0.8f)));
  fbo.Bind();
  program.Use();
  scene.vao->Bind();
  glEnable(GL_DEPTH_TEST);
  auto frame = [&] {
    for (int i = 0; i < int(formats.size()); ++i) fbo.ClearColor(i, glm::vec4(0.0f));
    fbo.ClearDepth(1.0f);
    glDrawElements(GL_TRIANGLES, scene.indexCount, GL_UNSIGNED_INT, nullptr);
    glFinish();
  };
  // Untimed, reported apart: llvmpipe compiles the shader variant on the first draw.
  const auto start = std::chrono::steady_clock::now();
  frame();
  const std::chrono::duration<double, std::milli> first = std::chrono::steady_clock::now() - start;
  for (auto _ : state) frame();
  state.counters["first_frame_ms"] = first.count();
  glDisable(GL_DEPTH_TEST);
  state.counters["triangles"] = double(scene.indexCount / 3);
  state.SetLabel(scene.context->Renderer());
}
BENCHMARK_CAPTURE(BM_GlLambert1MTriangles, rgba32f_depth, std::vector<GLenum>{GL_RGBA32F})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_GlLambert1MTriangles, rgba32f_rgba16f_r32f_depth,
                  std::vector<GLenum>{GL_RGBA32F, GL_RGBA16F, GL_R32F})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK_CAPTURE(BM_GlLambert1MTriangles, rgba8_depth, std::vector<GLenum>{GL_RGBA8})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace
