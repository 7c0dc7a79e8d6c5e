// The light-space Lit-Sphere shading pass against the plain toon pass (thesis Table 6.2: 32 - 120
// fps for 3.4k - 27k-vertex models on a Quadro 600). Generated UV spheres of the table's four
// sizes fill the frame at 1920×1080 (HDS_BENCH_RES overrides, e.g. 960x540); each iteration
// renders the same steady frame once with a StylizedLitSphere material (diffuse + specular maps,
// Blinn, highlight transform, rim, one light) and once with a two-tone StylizedToon material with
// a highlight ramp. Counters: the "shade" pass ms (FrameStats::ms) of each and their ratio
// (target: lit sphere ≤ 1.5× toon), and the whole frame's fps with the lit sphere.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>

#include "delegate/render_session.h"
#include "schemas/stage.h"
#include "schemas/usda_parser.h"

namespace hds {
namespace {

glm::ivec2 BenchResolution() {
  int w = 1920, h = 1080;
  if (const char* env = std::getenv("HDS_BENCH_RES")) std::sscanf(env, "%dx%d", &w, &h);
  return glm::ivec2(w, h);
}

// A unit UV sphere: (slices + 1)(stacks + 1) vertices, exact normals, st.
std::string SphereMesh(int slices, int stacks) {
  std::ostringstream points, normals, st, counts, indices;
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i <= slices; ++i) {
      const double theta = M_PI * j / stacks, phi = 2.0 * M_PI * i / slices;
      const double x = std::sin(theta) * std::cos(phi), y = std::cos(theta),
                   z = std::sin(theta) * std::sin(phi);
      const char* sep = i || j ? ", " : "";
      points << sep << "(" << x << ", " << y << ", " << z << ")";
      normals << sep << "(" << x << ", " << y << ", " << z << ")";
      st << sep << "(" << double(i) / slices << ", " << 1.0 - double(j) / stacks << ")";
    }
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const int a = j * (slices + 1) + i, b = (j + 1) * (slices + 1) + i;
      counts << (i || j ? ", " : "") << 4;
      indices << (i || j ? ", " : "") << a << ", " << a + 1 << ", " << b + 1 << ", " << b;
    }
  return "def Mesh \"Ball\" {\n  uniform token subdivisionScheme = \"none\"\n"
         "  int[] faceVertexCounts = [" +
         counts.str() +
         "]\n"
         "  int[] faceVertexIndices = [" +
         indices.str() +
         "]\n"
         "  point3f[] points = [" +
         points.str() +
         "]\n"
         "  normal3f[] normals = [" +
         normals.str() +
         "] (interpolation = \"vertex\")\n"
         "  texCoord2f[] primvars:st = [" +
         st.str() +
         "] (interpolation = \"vertex\")\n"
         "  rel material:binding = </World/Looks/Look>\n}\n";
}

std::string Material(bool litSphere) {
  const std::string maps = HDS_SOURCE_DIR "/stages/maps/";
  const std::string shader =
      litSphere ? "    uniform token info:id = \"StylizedLitSphere\"\n"
                  "    asset inputs:diffuseMap = @" +
                      maps +
                      "litsphere_illustrative.png@\n"
                      "    asset inputs:specularMap = @" +
                      maps +
                      "litsphere_illustrative_specular.png@\n"
                      "    float2 inputs:highlight:translate = (0.1, 0.05)\n"
                      "    float inputs:highlight:rotate = 20\n"
                      "    float2 inputs:highlight:scale = (1.4, 0.8)\n"
                      "    float inputs:rim:strength = 0.4\n    float inputs:rim:size = 25\n"
                : "    uniform token info:id = \"StylizedToon\"\n"
                  "    color3f[] inputs:diffuseRamp:colors = [(0.1, 0.1, 0.2), (0.9, 0.8, 0.7)]\n"
                  "    float[] inputs:diffuseRamp:positions = [-1, 0]\n"
                  "    color3f[] inputs:specularRamp:colors = [(1, 1, 1)]\n"
                  "    float[] inputs:specularRamp:positions = [0.95]\n";
  return "def Material \"Look\" {\n"
         "  token outputs:surface.connect = </World/Looks/Look/Shader.outputs:surface>\n"
         "  def Shader \"Shader\" {\n" +
         shader + "    token outputs:surface\n  }\n}\n";
}

std::string StageText(int slices, int stacks, bool litSphere) {
  return "#usda 1.0\n(\n  upAxis = \"Y\"\n)\ndef Xform \"World\" {\n"
         "def Camera \"Cam\" {\n  token projection = \"orthographic\"\n"
         "  float horizontalAperture = 42.7\n  float verticalAperture = 24\n"
         "  float2 clippingRange = (0.1, 100)\n  double3 xformOp:translate = (0, 0, 5)\n"
         "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n}\n"
         "def DistantLight \"Key\" {\n  float inputs:intensity = 1\n"
         "  float xformOp:rotateY = 35\n  float xformOp:rotateX = -20\n"
         "  uniform token[] xformOpOrder = [\"xformOp:rotateY\", \"xformOp:rotateX\"]\n}\n" +
         SphereMesh(slices, stacks) + "def Scope \"Looks\" {\n" + Material(litSphere) + "}\n}\n";
}

// One stage rendered frame after frame.
struct Scene {
  Diagnostics diag;
  std::unique_ptr<RenderSession> session;

  Scene(const std::string& text, RenderDelegate& rd) {
    std::shared_ptr<Layer> layer = ParseUsda(text, "bench_litsphere.usda", diag);
    std::shared_ptr<Stage> stage = layer ? Stage::FromLayer(layer, diag) : nullptr;
    if (stage) session = std::make_unique<RenderSession>(stage, rd);
  }
  // The frame's "shade" ms and total ms; false when it failed.
  bool Render(double* shadeMs, double* totalMs) {
    FrameStats stats;
    RenderResult result;
    RenderRequest request;
    request.relight = false;  // every frame measured is drawn
    request.resolution = BenchResolution();
    if (!session->Render(1.0, request, stats, &result)) return false;
    *shadeMs = stats.PhaseMs("shade");
    *totalMs = stats.TotalMs();
    return true;
  }
};

RenderDelegate* SharedDelegate(std::string* error) {
  static std::unique_ptr<RenderDelegate> rd = RenderDelegate::Create(error);
  return rd.get();
}

// state.range(0) × state.range(1): slices × stacks.
void LitSphereVsToon(benchmark::State& state) {
  std::string error;
  RenderDelegate* rd = SharedDelegate(&error);
  if (!rd) return state.SkipWithError(("no EGL context: " + error).c_str());
  const int slices = int(state.range(0)), stacks = int(state.range(1));
  Scene lit(StageText(slices, stacks, true), *rd), toon(StageText(slices, stacks, false), *rd);
  if (!lit.session || !toon.session) return state.SkipWithError("bench stage did not compose");
  double litShade = 0, toonShade = 0, litTotal = 0, s = 0, t = 0;
  if (!lit.Render(&s, &t) || !toon.Render(&s, &t))  // warm: uploads, programs
    return state.SkipWithError("render failed");
  int64_t n = 0;
  for (auto _ : state) {
    if (!lit.Render(&s, &t)) return state.SkipWithError("render failed");
    litShade += s, litTotal += t;
    if (!toon.Render(&s, &t)) return state.SkipWithError("render failed");
    toonShade += s;
    ++n;
  }
  state.counters["vertices"] = double((slices + 1) * (stacks + 1));
  state.counters["litsphere_shade_ms"] = litShade / n;
  state.counters["toon_shade_ms"] = toonShade / n;
  state.counters["ratio"] = toonShade > 0 ? litShade / toonShade : 0.0;
  state.counters["litsphere_fps"] = litTotal > 0 ? 1000.0 * n / litTotal : 0.0;
}

// Table 6.2's four models (3,400, 8,001, 19,985 and 26,850 vertices) as slices × stacks:
// 84 · 42 = 3,528; 127 · 64 = 8,128; 199 · 100 = 19,900; 233 · 117 = 27,261 vertices.
BENCHMARK(LitSphereVsToon)
    ->Args({83, 41})
    ->Args({126, 63})
    ->Args({198, 99})
    ->Args({232, 116})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace
}  // namespace hds
