#pragma once
// A paint stroke as the `hdstylized paint` tool reads it from JSON: which mesh and frame, which
// brush, and the centerline, either in screen space (to be projected onto the surface through a
// camera by the tool) or already as object-space points.
//
//   {"strokes": [{
//      "mesh": "/World/Head", "frame": 12,           // or "frame": "default" (no time sample)
//      "brush": "boundary",                           // boundary | intensity | smooth
//      "mode": "light",                               // light | dark (boundary, intensity)
//      "target": "diffuse",                           // diffuse | specular
//      "radius": 0.05, "bandWidth": 0.03,             // bandWidth: boundary brush
//      "magnitude": 0.2,                              // intensity / smooth brush
//      "centerline": {"screen": {"camera": "/Cam", "resolution": [1920, 1080],
//                                "points": [[960, 540], [980, 550]]}}
//                 or {"object": [[0, 1, 0], [0.1, 0.99, 0]]},
//      "light": "/World/Key", "threshold": 0.0        // optional, see hdstylized paint --help
//   }]}
// A bare top-level array of strokes is accepted too. Every missing or ill-typed field is an
// error naming the stroke index and the field; "mode" defaults to light for the smoothing brush.

#include <base/diagnostics.h>
#include <shading/brushes.h>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace hds {

struct ScreenCenterline {
  std::string camera;              // camera prim path
  int width = 0, height = 0;       // resolution the points are given in
  std::vector<glm::dvec2> points;  // pixels, origin top-left, y down
};

struct Stroke {
  std::string mesh;             // mesh prim path
  std::optional<double> frame;  // time code; empty = the default value
  BrushKind brush = BrushKind::Boundary;
  PaintMode mode = PaintMode::Light;
  OffsetTarget target = OffsetTarget::Diffuse;
  double radius = 0.0;
  double bandWidth = 0.0;
  double magnitude = 0.0;
  std::string light;                // light prim path; "" = the stage's first light
  std::optional<double> threshold;  // tone threshold d0; empty = the bound ramp's brightest tone
  bool inScreenSpace = false;       // which of the two centerlines is set
  ScreenCenterline screen;
  std::vector<glm::dvec3> objectPoints;
};

// Parses the JSON text of a stroke file (`file` names it in diagnostics). Strokes with errors
// are left out of the result; each error is one diagnostic.
std::vector<Stroke> ParseStrokes(const std::string& text, const std::string& file,
                                 Diagnostics& diags);
// Stroke files are hand-written or exported lists of strokes: far below this.
constexpr size_t kMaxStrokeFileBytes = size_t(64) << 20;

// Reads and parses a stroke file; a file that is not a regular file (a FIFO, /dev/zero) or is
// over kMaxStrokeFileBytes, or nests JSON deeper than kMaxJsonDepth, is one error.
std::vector<Stroke> ReadStrokeFile(const std::string& path, Diagnostics& diags);

// The stroke file that ParseStrokes reads back as `strokes` (every number with all its digits,
// so a written file re-paints the same offsets). `hdstylized serve` saves its strokes so.
std::string FormatStrokeFile(const std::vector<Stroke>& strokes);

// The brush settings of a stroke (threshold and solver options stay at their defaults).
BrushSettings SettingsFor(const Stroke& stroke);

}  // namespace hds
