#pragma once
// Shared pieces of the `hdstylized paint` tests: a lit UV-sphere stage written to a scratch
// folder, running the binary, reading the painted offsets back and rendering the result.

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "tests/delegate/render_fixture.h"

namespace hds::test {

// The sphere stage: /World/Ball, a scheme-none UV sphere of radius 1 (kSlices x kStacks,
// exact normals), two tones split at L.N = 0 (dark 0.1, light 0.9, no specular), lit by
// /World/Sun from +X (the +X half lit) and seen by the orthographic /World/Camera on +Z that
// frames a 3 x 3 square, kRes x kRes pixels.
constexpr int kSlices = 96, kStacks = 48, kRes = 128;
constexpr double kView = 3.0;
// `ballBody` is added inside the mesh (authored offsets).
std::string SphereStageText(const std::string& ballBody = "");

struct ToolRun {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};
// Runs build/bin/hdstylized with `arguments` (already quoted where needed).
ToolRun RunTool(const std::string& arguments);

// A fresh, empty folder for one test, private to this process.
std::string ScratchDir(const std::string& name);
void WriteFile(const std::string& path, const std::string& text);
std::string ReadFile(const std::string& path);

// The composed per-vertex value of `attribute` on `meshPath` at `frame` when `path` is opened
// as a stage (empty when it has none).
std::vector<float> ReadOffsets(const std::string& path, double frame,
                               const std::string& attribute = "primvars:stylized:diffuseOffset",
                               const std::string& meshPath = "/World/Ball");
std::vector<glm::dvec3> ReadBallPoints(const std::string& stagePath);

// Euclidean distance from p to the polyline (the brushes' surface distance for radii small
// against the curvature, shading/surface_distance.h).
double DistanceToPolyline(const glm::dvec3& p, const std::vector<glm::dvec3>& line);

glm::dvec3 OnSphere(double x, double y, double z);  // normalized
// The pixel column / row where the orthographic camera sees world (x, y).
glm::dvec2 ToPixel(const glm::dvec3& p);

// JSON of one stroke on /World/Ball: `fields` are extra "key": value pairs, the centerline
// an object-space polyline.
std::string ObjectStroke(const std::string& fields, const std::vector<glm::dvec3>& line);
std::string StrokeFile(const std::vector<std::string>& strokes);

// Renders `stagePath` at `frame` through /World/Camera with the position and id AOVs.
RenderResult RenderStage(const std::string& stagePath, double frame);
bool IsLit(const RenderResult& r, size_t pixel);  // the light tone (0.9) rather than 0.1
bool OnBall(const RenderResult& r, size_t pixel);
glm::dvec3 PixelPosition(const RenderResult& r, size_t pixel);

}  // namespace hds::test
