#pragma once
// What a frame is asked to produce, and what it produced.

#include <glm/glm.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "delegate/default_lights.h"
#include "scene/camera_data.h"

namespace hds {

enum class EdgeFieldMethod { Exact, Sparse };
enum class ColorPrecision { Float32, Float16 };
// Filtering of the lit-sphere diffuse and specular map lookups. Default is bilinear on level 0,
// as the CPU reference (ShadeLitSpherePixel) samples; the others exist for `bench accuracy`.
// Anisotropic is 16x (capped at what the driver offers; trilinear where it offers none).
enum class MapFilter { Default, Nearest, Bilinear, Trilinear, Anisotropic };

struct RenderRequest {
  glm::ivec2 resolution = glm::ivec2(0);  // 0: the render settings' resolution
  std::string cameraPath;                 // "": settings camera, else first camera, else framing
  // A camera of the host's own (an interactive viewer's), used instead of the stage's cameras.
  std::optional<CameraData> freeCamera;
  // How the camera's aperture meets an image of another aspect (usdrecord: matchVertically).
  WindowPolicy windowPolicy = WindowPolicy::MatchVertically;
  int supersample = 0;  // 0: the render settings' value (N gives N×N)
  // AOVs wanted besides color, by name (delegate/aov.h): "depth", "normal", "id", "position".
  std::set<std::string> aovs;
  EdgeFieldMethod edgeMethod = EdgeFieldMethod::Exact;
  int edgeSamples = 0;  // 0: the render settings' stylized:edge:samples (sparse method)
  ColorPrecision precision = ColorPrecision::Float32;
  MapFilter litSphereFilter = MapFilter::Default;
  // Replace every material with a bare Lambert shader (benchmarks: the cost of cel shading
  // against the plainest pass over the same geometry).
  bool bareLambert = false;
  // The edge field by its plain passes over the whole frame: no clipping to the materials that
  // read it, and for the exact method the per-pixel fragment passes instead of the compute
  // sweeps (checks that the shortcuts change nothing).
  bool edgeFieldReference = false;
  // Light-only frames re-shade the surface kept from the last drawn frame (the relight pass,
  // delegate/surface_capture.h) when the stage varies only its lights over time. False: every
  // frame draws the meshes (`hdstylized render --no-relight`; the reference the relit frames
  // must match).
  bool relight = true;
  // Keep the surface for relighting although the stage's lights do not vary over time: the
  // host expects light-only edits next (a light dragged in `hdstylized serve`).
  bool expectLightEdits = false;
  // The camera key and fill lights of delegate/default_lights.h (`--default-lights`).
  DefaultLightsMode defaultLights = DefaultLightsMode::Auto;

  bool Wants(const std::string& aov) const { return aov == "color" || aovs.count(aov) > 0; }
  void SetAov(const std::string& aov, bool wanted = true) {
    if (wanted)
      aovs.insert(aov);
    else
      aovs.erase(aov);
  }
};

// AOVs of one frame, rows top-down, linear color; what each holds: delegate/aov.h.
struct RenderResult {
  int width = 0, height = 0;
  std::vector<float> color;     // RGBA
  std::vector<float> depth;     // camera-space distance along the view axis; 0 = background
  std::vector<float> normal;    // world-space unit normal, 3 per pixel
  std::vector<float> id;        // 1 + index of the drawn prim in RenderResult::primPaths; 0 = none
  std::vector<float> position;  // world-space surface position, 3 per pixel (picking)
  std::vector<float> lines;     // ink line coverage and type, 2 per pixel
  // d_E in pixels, when the edge field ran without supersampling: exact around the materials that
  // use it (their screen rectangle grown by the field's reach), "nothing in reach" elsewhere.
  std::vector<float> edgeDistance;
  std::vector<std::string> primPaths;

  // The values of the AOV named `name` (interleaved components); null for an unknown name.
  const std::vector<float>* Values(const std::string& name) const;
};

}  // namespace hds
