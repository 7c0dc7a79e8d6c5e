// Ink lines (docs/lines.md): how close an outline comes to the width asked for, over output
// resolutions and supersampling, and how steady it stays while an object turns slowly, against
// the line pass's ms. The stages are written here: a unit square facing an orthographic camera,
// turned 7° (its left edge a slanted silhouette), and a flat-shaded cube turning 0.3° per frame.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "tools/accuracy/accuracy_report.h"

namespace hds {
namespace {

constexpr float kWidth = 6.0f;  // inputs:lines:width, pixels at 1080 lines
constexpr double kSlant = 7.0;  // degrees the square is turned

std::string Material() {
  return "    def Scope \"Looks\" {\n      def Material \"Ink\" {\n"
         "        token outputs:surface.connect = </World/Looks/Ink/Shader.outputs:surface>\n"
         "        def Shader \"Shader\" {\n          uniform token info:id = \"StylizedToon\"\n"
         "          bool inputs:lines:outline = 1\n          bool inputs:lines:crease = 1\n"
         "          float inputs:lines:width = " +
         std::to_string(kWidth) + "\n          token outputs:surface\n        }\n      }\n    }\n";
}

std::string Stage(const std::string& camera, const std::string& mesh) {
  return "#usda 1.0\n(\n  defaultPrim = \"World\"\n  startTimeCode = 1\n  endTimeCode = 8\n)\n"
         "def Xform \"World\" {\n" +
         camera + "    def DistantLight \"Sun\" {\n    }\n" + Material() + mesh + "}\n";
}

std::string SquareStage() {
  return Stage(
      "    def Camera \"Cam\" {\n      token projection = \"orthographic\"\n"
      "      float horizontalAperture = 20\n      float verticalAperture = 20\n"
      "      double3 xformOp:translate = (0, 0, 5)\n"
      "      uniform token[] xformOpOrder = [\"xformOp:translate\"]\n    }\n",
      "    def Mesh \"Square\" {\n"
      "      point3f[] points = [(-0.5, -0.5, 0), (0.5, -0.5, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0)]\n"
      "      int[] faceVertexCounts = [4]\n      int[] faceVertexIndices = [0, 1, 2, 3]\n"
      "      uniform token subdivisionScheme = \"none\"\n"
      "      float xformOp:rotateZ = " +
          std::to_string(kSlant) +
          "\n      uniform token[] xformOpOrder = [\"xformOp:rotateZ\"]\n"
          "      rel material:binding = </World/Looks/Ink>\n    }\n");
}

std::string CubeStage() {
  // Each face its own four vertices (flat normals): face f's corners from its axis and sign.
  std::string points, indices;
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2, u = (axis + 1) % 3, v = (axis + 2) % 3;
    const double sign = f % 2 ? -0.5 : 0.5;
    const double corners[4][2] = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
    for (int c = 0; c < 4; ++c) {
      double p[3];
      p[axis] = sign;
      p[u] = corners[c][0] * (sign > 0 ? 1 : -1);
      p[v] = corners[c][1];
      points += std::string(points.empty() ? "(" : ", (") + std::to_string(p[0]) + ", " +
                std::to_string(p[1]) + ", " + std::to_string(p[2]) + ")";
      indices += (indices.empty() ? "" : ", ") + std::to_string(4 * f + c);
    }
  }
  return Stage(
      "    def Camera \"Cam\" {\n      float focalLength = 35\n      float horizontalAperture = "
      "20\n"
      "      float verticalAperture = 20\n      double3 xformOp:translate = (0, 0.8, 4)\n"
      "      float xformOp:rotateX = -11\n"
      "      uniform token[] xformOpOrder = [\"xformOp:translate\", \"xformOp:rotateX\"]\n    }\n",
      "    def Mesh \"Cube\" {\n      point3f[] points = [" + points +
          "]\n      int[] faceVertexCounts = [4, 4, 4, 4, 4, 4]\n      int[] faceVertexIndices = "
          "[" +
          indices +
          "]\n      uniform token subdivisionScheme = \"none\"\n      uniform bool doubleSided = "
          "1\n"
          "      float xformOp:rotateY.timeSamples = {1: 20, 8: 22.1}\n"
          "      uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n"
          "      rel material:binding = </World/Looks/Ink>\n    }\n");
}

float Coverage(const RenderResult& r, int x, int y) {
  return r.lines[2 * (size_t(y) * r.width + x)];
}

bool WriteText(const std::filesystem::path& path, const std::string& text, std::string* error) {
  std::ofstream out(path);
  out << text;
  if (out.flush()) return true;
  *error = "cannot write " + path.string();
  return false;
}

}  // namespace

bool SweepLines(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                std::string* error) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("hds-accuracy-lines-" + std::to_string(getpid()));
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() {
      std::error_code ignored;
      std::filesystem::remove_all(dir, ignored);
    }
  } cleanup{dir};
  if (!WriteText(dir / "square.usda", SquareStage(), error) ||
      !WriteText(dir / "cube.usda", CubeStage(), error))
    return false;
  auto square = AccuracyScene::Open((dir / "square.usda").string(), delegate, error);
  auto cube = AccuracyScene::Open((dir / "cube.usda").string(), delegate, error);
  if (!square || !cube) return false;

  table->id = "lines";
  table->title = "Ink lines (outline width and temporal stability)";
  table->stage = "written by tools/accuracy/accuracy_lines.cpp";
  table->reference =
      "the requested width (inputs:lines:width × height / 1080) across a "
      "silhouette slanted 7°; the previous frame of a slow rotation";
  table->columns = {"height_px",        "supersample",     "requested_px", "width_mean_abs_px",
                    "width_max_abs_px", "temporal_change", "lines_ms",     "ms_frame"};
  table->timeColumn = "lines_ms";
  table->errorColumn = "width_mean_abs_px";
  table->notes = {
      "width: the summed lines AOV coverage of the first ink a row meets (the square's left "
      "edge, slanted 7°), per row over the middle quarter of the image, against requested / "
      "cos 7° (a row crosses the line obliquely); mean and largest difference over those rows",
      "temporal_change: on a flat-shaded cube turning 0.3° per frame (outline and creases), the "
      "mean |coverage change| between consecutive frames over the pixels where either frame has "
      "ink, averaged over 7 frame pairs",
      "lines_ms: median of FrameStats 'lines' on the square; ms_frame: the whole Render call"};
  struct Setting {
    int height, supersample;
  };
  const std::vector<Setting> settings =
      options.quick ? std::vector<Setting>{{360, 1}, {360, 2}, {720, 1}}
                    : std::vector<Setting>{{360, 1}, {360, 2}, {360, 4}, {720, 1}, {1080, 1}};
  table->defaultRow = 0;
  for (const Setting& s : settings) {
    RenderRequest request;
    request.resolution = glm::ivec2(s.height, s.height);
    request.supersample = s.supersample;
    request.SetAov("lines");
    RenderResult result;
    double ms = 0, linesMs = 0;
    if (!square->Measure(request, -1, options.repeats, &result, &ms, error, "lines", &linesMs))
      return false;
    const float requested = kWidth * float(s.height) / 1080.0f;
    // A row crosses the slanted line over its width / cos(slant).
    const double acrossRow = requested / std::cos(kSlant * 3.14159265358979 / 180.0);
    double sum = 0, worst = 0;
    int rows = 0;
    for (int y = s.height * 3 / 8; y < s.height * 5 / 8; ++y, ++rows) {
      int x = 0;  // the first ink from the left: the square's left edge
      while (x < result.width && Coverage(result, x, y) == 0.0f) ++x;
      double width = 0;
      while (x < result.width && Coverage(result, x, y) > 0.0f) width += Coverage(result, x++, y);
      sum += std::abs(width - acrossRow);
      worst = std::max(worst, std::abs(width - acrossRow));
    }
    // The turning cube, frame after frame.
    RenderResult previous, current;
    FrameStats stats;
    double changeSum = 0, wall = 0;
    for (int frame = 1; frame <= 8; ++frame) {
      cube->SetTime(frame);
      if (!cube->Render(request, -1, &current, &stats, &wall, error)) return false;
      if (frame > 1) {
        double change = 0;
        size_t inked = 0;
        for (size_t i = 0; i < current.lines.size(); i += 2) {
          if (current.lines[i] == 0.0f && previous.lines[i] == 0.0f) continue;
          change += std::abs(current.lines[i] - previous.lines[i]);
          ++inked;
        }
        changeSum += inked ? change / double(inked) : 0.0;
      }
      std::swap(previous, current);
    }
    table->settings.push_back(std::to_string(s.height) + " x" + std::to_string(s.supersample));
    table->values.push_back({double(s.height), double(s.supersample), requested,
                             rows ? sum / rows : 0.0, worst, changeSum / 7.0, linesMs, ms});
  }
  return true;
}

}  // namespace hds
