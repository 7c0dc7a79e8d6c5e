#include "tests/paint_tool/paint_tool_fixture.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "schemas/mesh.h"
#include "schemas/stage.h"

namespace hds::test {

namespace fs = std::filesystem;

std::string SphereStageText(const std::string& ballBody) {
  std::ostringstream s;
  s << "#usda 1.0\n(\n  defaultPrim = \"World\"\n  metersPerUnit = 1\n  upAxis = \"Y\"\n"
       "  startTimeCode = 1\n  endTimeCode = 11\n)\n\n"
       "def Xform \"World\" {\n"
    << UvSphereMesh("Ball", kSlices, kStacks, 1.0,
                    "  rel material:binding = </World/Looks/TwoTone>\n" + ballBody)
    << "  def Scope \"Looks\" {\n"
       "    def Material \"TwoTone\" {\n"
       "      token outputs:surface.connect = </World/Looks/TwoTone/Toon.outputs:surface>\n"
       "      def Shader \"Toon\" {\n"
       "        uniform token info:id = \"StylizedToon\"\n"
       "        color3f[] inputs:diffuseRamp:colors = [(0.1, 0.1, 0.1), (0.9, 0.9, 0.9)]\n"
       "        float[] inputs:diffuseRamp:positions = [-1, 0]\n"
       "        token inputs:diffuseRamp:interpolation = \"constant\"\n"
       "        token inputs:specularModel = \"none\"\n"
       "        token outputs:surface\n"
       "      }\n"
       "    }\n"
       "  }\n"
       // Travels along -X (rotateY 90), so L = +X.
       "  def DistantLight \"Sun\" {\n"
       "    float inputs:intensity = 1\n"
       "    float inputs:angle = 0\n"
       "    float xformOp:rotateY = 90\n"
       "    uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n"
       "  }\n"
       "  def Camera \"Camera\" {\n"
       "    token projection = \"orthographic\"\n"
       "    float horizontalAperture = 30\n"
       "    float verticalAperture = 30\n"
       "    float2 clippingRange = (0.1, 20)\n"
       "    double3 xformOp:translate = (0, 0, 5)\n"
       "    uniform token[] xformOpOrder = [\"xformOp:translate\"]\n"
       "  }\n"
       "}\n\n"
       "def Scope \"Render\" {\n"
       "  def RenderSettings \"Settings\" {\n"
       "    rel camera = </World/Camera>\n"
       "    uniform int2 resolution = ("
    << kRes << ", " << kRes << ")\n  }\n}\n";
  return s.str();
}

ToolRun RunTool(const std::string& arguments) {
  ToolRun run;
  const std::string command = std::string(HDS_BINARY_DIR "/bin/hdstylized ") + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) run.output.append(buffer, n);
  const int status = pclose(pipe);
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::string ScratchDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hds_paint_tool_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<float> ReadOffsets(const std::string& path, double frame, const std::string& attribute,
                               const std::string& meshPath) {
  Diagnostics diag;
  std::unique_ptr<Stage> stage = Stage::Open(path, diag);
  EXPECT_TRUE(stage && !diag.HasErrors()) << path;
  if (!stage) return {};
  const Prim* mesh = stage->GetPrim(meshPath);
  const Attribute* a = mesh ? mesh->GetAttribute(attribute) : nullptr;
  if (!a || a->isFallback) return {};
  return a->Get(frame).AsFloatArray();
}

std::vector<glm::dvec3> ReadBallPoints(const std::string& stagePath) {
  Diagnostics diag;
  std::unique_ptr<Stage> stage = Stage::Open(stagePath, diag);
  std::vector<glm::dvec3> points;
  if (!stage || !stage->GetPrim("/World/Ball")) return points;
  for (const glm::vec3& p : ReadPoints(*stage->GetPrim("/World/Ball"), 1.0)) points.emplace_back(p);
  return points;
}

double DistanceToPolyline(const glm::dvec3& p, const std::vector<glm::dvec3>& line) {
  double best = glm::length(p - line[0]);
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const glm::dvec3 d = line[i + 1] - line[i];
    const double t = glm::clamp(glm::dot(p - line[i], d) / glm::dot(d, d), 0.0, 1.0);
    best = std::min(best, glm::length(p - (line[i] + t * d)));
  }
  return best;
}

glm::dvec3 OnSphere(double x, double y, double z) { return glm::normalize(glm::dvec3(x, y, z)); }

glm::dvec2 ToPixel(const glm::dvec3& p) {
  return {(p.x + kView / 2) / kView * kRes, (kView / 2 - p.y) / kView * kRes};
}

std::string ObjectStroke(const std::string& fields, const std::vector<glm::dvec3>& line) {
  std::ostringstream s;
  s.precision(12);
  s << "{\"mesh\": \"/World/Ball\", " << fields << ", \"centerline\": {\"object\": [";
  for (size_t i = 0; i < line.size(); ++i)
    s << (i ? ", " : "") << "[" << line[i].x << ", " << line[i].y << ", " << line[i].z << "]";
  s << "]}}";
  return s.str();
}

std::string StrokeFile(const std::vector<std::string>& strokes) {
  std::string s = "{\"strokes\": [\n";
  for (size_t i = 0; i < strokes.size(); ++i) s += (i ? ",\n  " : "  ") + strokes[i];
  return s + "\n]}\n";
}

RenderResult RenderStage(const std::string& stagePath, double frame) {
  Diagnostics diag;
  std::unique_ptr<StageRender> stage = StageRender::FromFile(stagePath, diag);
  EXPECT_TRUE(stage) << stagePath;
  if (!stage) return {};
  RenderRequest request;
  request.resolution = glm::ivec2(kRes);
  request.supersample = 1;
  request.SetAov("position");
  request.SetAov("id");
  RenderedFrame frameOut;
  EXPECT_TRUE(stage->Render(frame, request, &frameOut)) << stagePath;
  EXPECT_FALSE(stage->diagnostics().HasErrors()) << stagePath;
  return frameOut.result;
}

bool IsLit(const RenderResult& r, size_t pixel) { return r.color[4 * pixel] > 0.5f; }
bool OnBall(const RenderResult& r, size_t pixel) { return r.id[pixel] > 0.5f; }
glm::dvec3 PixelPosition(const RenderResult& r, size_t pixel) {
  return {r.position[3 * pixel], r.position[3 * pixel + 1], r.position[3 * pixel + 2]};
}

}  // namespace hds::test
