// Chapter 5 end to end, through real renders: straight lighting (5.5, Eq. 5.3), smooth motion
// over flat polygons (Fig. 5.2), the image-space edge field and edge offsets (Eq. 5.9 - 5.11,
// both methods, supersampled), detail lighting (Eq. 5.12), and the GPU pixel against the CPU
// reference fed from the AOVs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "shading/reference_shader.h"
#include "tests/delegate/render_fixture.h"
#include "tests/delegate/stage_snippets.h"

namespace hds::test {
namespace {

std::string Header(int endFrame = 1) {
  return "#usda 1.0\n(\n  startTimeCode = 1\n  endTimeCode = " + std::to_string(endFrame) +
         "\n  upAxis = \"Y\"\n)\n";
}

// A two-tone StylizedToon (kDarkTone below `threshold`, kLightTone from it) with extra inputs.
std::string ToonAt(const std::string& name, double threshold, const std::string& extra = "") {
  std::ostringstream s;
  s << "def Material \"" << name << "\" {\n"
    << "  token outputs:surface.connect = </World/Looks/" << name << "/Shader.outputs:surface>\n"
    << "  def Shader \"Shader\" {\n"
    << "    uniform token info:id = \"StylizedToon\"\n"
    << "    color3f[] inputs:diffuseRamp:colors = [(0.1, 0.1, 0.2), (0.9, 0.8, 0.7)]\n"
    << "    float[] inputs:diffuseRamp:positions = [-1, " << threshold << "]\n"
    << "    token inputs:specularModel = \"none\"\n"
    << extra << "    token outputs:surface\n  }\n}\n";
  return s.str();
}

bool IsTone(const glm::vec4& c, const glm::vec3& tone, float tol = 1e-6f) {
  return std::abs(c.r - tone.r) <= tol && std::abs(c.g - tone.g) <= tol &&
         std::abs(c.b - tone.b) <= tol;
}

// Fraction of the light tone in a (possibly supersampled) pixel of a two-tone image.
double LightCoverage(const RenderResult& r, int x, int y) {
  return (Pixel(r, x, y).r - kDarkTone.r) / double(kLightTone.r - kDarkTone.r);
}

std::unique_ptr<StageRender> Open(const std::string& usda, Diagnostics& diag) {
  auto s = StageRender::FromText(usda, diag);
  if (!s) ADD_FAILURE() << (diag.All().empty() ? "stage failed" : diag.All()[0].Format());
  return s;
}

// ---------------------------------------------------------------------------------------------
// 1. Straight lighting on a flat panel (Eq. 5.3).

constexpr double kPanelView = 3.0;  // ortho view width and height, scene units
constexpr int kPanelRes = 256;
constexpr double kLightHeight = 1.0, kPanelThreshold = 0.8;

std::string PanelStage(double alpha) {
  std::ostringstream s;
  s << Header() << "def Xform \"World\" {\n"
    << "def Mesh \"Panel\" {\n  uniform token subdivisionScheme = \"none\"\n"
    << "  int[] faceVertexCounts = [4]\n  int[] faceVertexIndices = [0, 1, 2, 3]\n"
    << "  point3f[] points = [(-4, -4, 0), (4, -4, 0), (4, 4, 0), (-4, 4, 0)]\n"
    << "  normal3f[] normals = [(0, 0, 1), (0, 0, 1), (0, 0, 1), (0, 0, 1)] (interpolation = "
       "\"vertex\")\n"
    << "  rel material:binding = </World/Looks/Toon>\n}\n"
    << OrthoCamera(kPanelView)
    // Rolled 30° about Z: dv = (-sin 30°, cos 30°, 0), the straight bands' direction.
    << "def SphereLight \"Key\" (\n  prepend apiSchemas = [\"StylizedStraightLightAPI\"]\n) {\n"
    << "  float inputs:intensity = 1\n  float inputs:radius = 0.01\n"
    << "  float stylized:straight:amount = " << alpha << "\n"
    << "  float stylized:straight:r1 = 0.3\n  float stylized:straight:r2 = 0.7\n"
    << "  bool stylized:straight:autoOrient = true\n"
    << "  double3 xformOp:translate = (0, 0, " << kLightHeight << ")\n"
    << "  float xformOp:rotateZ = 30\n"
    << "  uniform token[] xformOpOrder = [\"xformOp:translate\", \"xformOp:rotateZ\"]\n}\n"
    << "def Scope \"Looks\" {\n"
    << ToonAt("Toon", kPanelThreshold) << "}\n}\n";
  return s.str();
}

struct LineFit {
  double slope = 0, intercept = 0, maxResidual = 0;
};
LineFit FitLine(const std::vector<glm::dvec2>& pts) {  // x = slope * y + intercept
  double sy = 0, sx = 0, syy = 0, sxy = 0;
  for (const auto& p : pts) sy += p.y, sx += p.x, syy += p.y * p.y, sxy += p.x * p.y;
  const double n = double(pts.size());
  LineFit f;
  f.slope = (n * sxy - sy * sx) / (n * syy - sy * sy);
  f.intercept = (sx - f.slope * sy) / n;
  for (const auto& p : pts)  // perpendicular distance
    f.maxResidual = std::max(f.maxResidual, std::abs(p.x - (f.slope * p.y + f.intercept)) /
                                                std::sqrt(1 + f.slope * f.slope));
  return f;
}

// Sub-pixel left/right boundaries of the lit run of each row from the light coverage of a
// supersampled render: left of `split` the unlit part is split - Σ coverage, right of it the
// lit part is Σ coverage (pixel edges at integer x).
void RowBoundaries(const RenderResult& r, int row, int split, double* left, double* right) {
  double sl = 0, sr = 0;
  for (int x = 0; x < split; ++x) sl += LightCoverage(r, x, row);
  for (int x = split; x < r.width; ++x) sr += LightCoverage(r, x, row);
  *left = split - sl;
  *right = split + sr;
}

TEST(StraightLighting, AlphaOneMakesTheLitBoundaryAStraightLineAlongDv) {
  Diagnostics diag;
  auto stage = Open(PanelStage(1.0), diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(kPanelRes);
  request.supersample = 4;  // coverage gives the boundary to a fraction of a pixel
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(1, request, &f));
  const double ppu = kPanelRes / kPanelView;  // pixels per unit
  // Lit where |P·du| < h·sqrt(1/t² - 1): a strip around the line through the light's foot along
  // dv. In the image (rows down) its boundaries run at x = x0 + tan 30° · (row - center).
  const double halfWidth = kLightHeight * std::sqrt(1 / (kPanelThreshold * kPanelThreshold) - 1);
  std::vector<glm::dvec2> left, right;
  for (int row = 0; row < kPanelRes; ++row) {
    const double yc = row + 0.5 - kPanelRes / 2.0;  // down from the center, pixels
    const double center = kPanelRes / 2.0 + std::tan(M_PI / 6) * yc;
    const double halfRow = halfWidth / std::cos(M_PI / 6) * ppu;
    if (center - halfRow < 3 || center + halfRow > kPanelRes - 3) continue;  // both inside
    double l, r;
    RowBoundaries(f.result, row, int(center), &l, &r);
    left.push_back({l, row + 0.5});
    right.push_back({r, row + 0.5});
  }
  ASSERT_GT(left.size(), 120u);
  const double oneLineAt1080 = kPanelRes / 1080.0;  // a 1080-line pixel in this image's pixels
  for (const auto* side : {&left, &right}) {
    const LineFit fit = FitLine(*side);
    EXPECT_LT(fit.maxResidual, oneLineAt1080) << "not straight";
    EXPECT_NEAR(fit.slope, std::tan(M_PI / 6), 0.01) << "not along the light's dv";
  }
  // The strip is as wide as Eq. 5.3 makes it: 2 h sqrt(1/t² - 1) across.
  const LineFit l = FitLine(left), r = FitLine(right);
  const double across = (r.intercept - l.intercept) * std::cos(M_PI / 6);
  EXPECT_NEAR(across, 2 * halfWidth * ppu, 0.5);
}

TEST(StraightLighting, AlphaZeroKeepsTheRoundPointLightBoundary) {
  Diagnostics diag;
  auto stage = Open(PanelStage(0.0), diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(kPanelRes);
  request.supersample = 4;
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(1, request, &f));
  // L·N = h / sqrt(r² + h²) >= t: a disc of radius h sqrt(1/t² - 1) around the light's foot.
  const double ppu = kPanelRes / kPanelView;
  const double radius = kLightHeight * std::sqrt(1 / (kPanelThreshold * kPanelThreshold) - 1) * ppu;
  const double c = kPanelRes / 2.0;
  std::vector<glm::dvec2> left;
  double worstCircle = 0;
  for (int row = 0; row < kPanelRes; ++row) {
    const double dy = row + 0.5 - c;
    if (std::abs(dy) > 0.8 * radius) continue;  // rows that cut the disc steeply
    double l, r;
    RowBoundaries(f.result, row, int(c), &l, &r);
    left.push_back({l, row + 0.5});
    worstCircle = std::max(worstCircle, std::abs(std::hypot(l - c, dy) - radius));
    worstCircle = std::max(worstCircle, std::abs(std::hypot(r - c, dy) - radius));
  }
  ASSERT_GT(left.size(), 60u);
  EXPECT_LT(worstCircle, 0.5) << "the boundary is not the point light's circle";
  EXPECT_GT(FitLine(left).maxResidual, 5.0) << "a round boundary fits no line";
}

// ---------------------------------------------------------------------------------------------
// 2. Motion over flat polygons (Fig. 5.2): a directional light flips whole facets, the straight
// point light moves the lit region in small steps.

constexpr int kSweepFrames = 97;  // rotateY -60° .. 60°, 1.25° per frame
constexpr int kPrismRes = 112;

std::string PrismStage(bool straight) {
  std::ostringstream points, normals, counts, indices;
  const int sides = 8;
  for (int k = 0; k < sides; ++k) {
    const double a0 = 2 * M_PI * k / sides, a1 = 2 * M_PI * (k + 1) / sides;
    const double phi = 0.5 * (a0 + a1);
    const char* sep = k ? ", " : "";
    points << sep << "(" << std::sin(a0) << ", -1, " << std::cos(a0) << "), (" << std::sin(a1)
           << ", -1, " << std::cos(a1) << "), (" << std::sin(a1) << ", 1, " << std::cos(a1)
           << "), (" << std::sin(a0) << ", 1, " << std::cos(a0) << ")";
    for (int v = 0; v < 4; ++v)
      normals << (k || v ? ", " : "") << "(" << std::sin(phi) << ", 0, " << std::cos(phi) << ")";
    counts << sep << 4;
    indices << sep << 4 * k << ", " << 4 * k + 1 << ", " << 4 * k + 2 << ", " << 4 * k + 3;
  }
  std::ostringstream s;
  s.precision(9);
  s << Header(kSweepFrames) << "def Xform \"World\" {\n"
    << "def Mesh \"Prism\" {\n  uniform token subdivisionScheme = \"none\"\n"
    << "  int[] faceVertexCounts = [" << counts.str() << "]\n"
    << "  int[] faceVertexIndices = [" << indices.str() << "]\n"
    << "  point3f[] points = [" << points.str() << "]\n"
    << "  normal3f[] normals = [" << normals.str() << "] (interpolation = \"faceVarying\")\n"
    << "  rel material:binding = </World/Looks/Toon>\n}\n"
    << OrthoCamera(2.4);
  const std::string sweep = "  float xformOp:rotateY.timeSamples = { 1: -60, " +
                            std::to_string(kSweepFrames) + ": 60 }\n";
  if (straight) {
    // The same azimuth sweep with a point light 2.5 from the axis; dv stays world up.
    s << "def SphereLight \"Key\" (\n  prepend apiSchemas = [\"StylizedStraightLightAPI\"]\n) {\n"
      << "  float inputs:intensity = 1\n  float inputs:radius = 0.01\n"
      << "  float stylized:straight:amount = 1\n  float stylized:straight:r1 = 0.3\n"
      << "  float stylized:straight:r2 = 0.7\n"
      << sweep << "  double3 xformOp:translate = (0, 0, 2.5)\n"
      << "  uniform token[] xformOpOrder = [\"xformOp:rotateY\", \"xformOp:translate\"]\n}\n";
  } else {
    s << "def DistantLight \"Key\" {\n  float inputs:intensity = 1\n"
      << sweep << "  uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n}\n";
  }
  s << "def Scope \"Looks\" {\n" << ToonAt("Toon", 0.9) << "}\n}\n";
  return s.str();
}

// Pixels grouped by the (flat) normal AOV: -1 for background, else a facet index.
std::vector<int> FacetsByNormal(const RenderResult& r, int* count, float minDot = 0.999f) {
  std::vector<glm::vec3> reps;
  std::vector<int> facet(size_t(r.width) * r.height, -1);
  for (size_t i = 0; i < facet.size(); ++i) {
    if (r.id[i] <= 0) continue;
    const glm::vec3 n(r.normal[3 * i], r.normal[3 * i + 1], r.normal[3 * i + 2]);
    int k = 0;
    while (k < int(reps.size()) && glm::dot(reps[k], n) < minDot) ++k;
    if (k == int(reps.size())) reps.push_back(n);
    facet[i] = k;
  }
  *count = int(reps.size());
  return facet;
}

struct SweepSteps {
  int maxStep = 0;            // most pixels changing tone between two frames
  double maxFacetFlip = 0.0;  // largest fraction of one facet changing between two frames
  int wholeFlips = 0;         // facet changes of >= 98% of its pixels
  int partialChanges = 0;     // facet changes of 2% .. 98% of its pixels
  int facetPixels = 0;        // pixels of the largest facet
  int totalChange = 0;        // pixels changed between first and last frame
};

SweepSteps Sweep(bool straight) {
  Diagnostics diag;
  auto stage = Open(PrismStage(straight), diag);
  SweepSteps out;
  if (!stage) return out;
  RenderRequest request;
  request.resolution = glm::ivec2(kPrismRes);
  request.SetAov("normal");
  request.SetAov("id");
  std::vector<char> previous, first;
  std::vector<int> facet;
  int facets = 0;
  std::vector<int> facetSize;
  for (int frame = 1; frame <= kSweepFrames; ++frame) {
    RenderedFrame f;
    if (!stage->Render(frame, request, &f)) {
      ADD_FAILURE() << "frame " << frame;
      return out;
    }
    if (frame == 1) {
      facet = FacetsByNormal(f.result, &facets);
      facetSize.assign(facets, 0);
      for (int k : facet)
        if (k >= 0) ++facetSize[k];
      out.facetPixels = *std::max_element(facetSize.begin(), facetSize.end());
    }
    std::vector<char> lit(facet.size(), 0);
    for (size_t i = 0; i < facet.size(); ++i)
      lit[i] = facet[i] >= 0 &&
               IsTone(Pixel(f.result, int(i % kPrismRes), int(i / kPrismRes)), kLightTone);
    if (frame == 1) first = lit;
    if (!previous.empty()) {
      std::vector<int> changed(facets, 0);
      int step = 0;
      for (size_t i = 0; i < lit.size(); ++i)
        if (lit[i] != previous[i] && facet[i] >= 0) ++changed[facet[i]], ++step;
      out.maxStep = std::max(out.maxStep, step);
      for (int k = 0; k < facets; ++k) {
        const double fraction = double(changed[k]) / facetSize[k];
        out.maxFacetFlip = std::max(out.maxFacetFlip, fraction);
        if (fraction >= 0.98) {
          ++out.wholeFlips;
        } else if (fraction > 0.02) {
          ++out.partialChanges;
        }
      }
    }
    previous = lit;
  }
  for (size_t i = 0; i < first.size(); ++i) out.totalChange += first[i] != previous[i];
  return out;
}

TEST(StraightLighting, DirectionalSweepFlipsWholeFacetsStraightLightMovesSmoothly) {
  const SweepSteps jumpy = Sweep(false);
  const SweepSteps smooth = Sweep(true);
  ASSERT_GT(jumpy.facetPixels, 1000);
  // Fig. 5.2 (a): every change of the directional light's lit region is a whole facet.
  EXPECT_GE(jumpy.wholeFlips, 3);
  EXPECT_EQ(jumpy.partialChanges, 0);
  EXPECT_GT(jumpy.maxStep, jumpy.facetPixels / 3);
  // Straight lighting over the same sweep: the region moves (over the sweep) in small steps.
  EXPECT_GT(smooth.totalChange, jumpy.facetPixels / 2);
  EXPECT_LT(smooth.maxFacetFlip, 0.25);
  EXPECT_EQ(smooth.wholeFlips, 0);
  EXPECT_LT(smooth.maxStep, jumpy.maxStep / 4) << "jumpy " << jumpy.maxStep;
  std::printf(
      "[ measured ] largest per-frame change: directional %d px, straight %d px "
      "(facet %d px)\n",
      jumpy.maxStep, smooth.maxStep, jumpy.facetPixels);
}

// ---------------------------------------------------------------------------------------------
// 3. Edge enhancement (Eq. 5.9 - 5.11) on a flat-shaded cube.

constexpr int kCubeRes = 256;
constexpr double kCubeThreshold = 0.7;
constexpr double kThickness = 54.0;  // 12.8 px at 256 lines
const glm::vec3 kCubeLight = glm::normalize(glm::vec3(0.0f, 0.981f, 0.196f));  // toward light

// widthOnLight: β^w of the light tone (β^h = 0): negative lowers its threshold near edges (a lit
// band on dark faces), positive raises it (a dark band on lit faces).
std::string CubeStage(double widthOnLight, bool edges = true, double thickness = kThickness) {
  // Cage of stages/edge_cube.usda, half size, flat faceVarying normals per face.
  const char* faceNormals[6] = {"(0, 0, 1)",  "(0, 0, -1)", "(1, 0, 0)",
                                "(-1, 0, 0)", "(0, 1, 0)",  "(0, -1, 0)"};
  std::ostringstream normals;
  for (int f = 0; f < 6; ++f)
    for (int v = 0; v < 4; ++v) normals << (f || v ? ", " : "") << faceNormals[f];
  std::ostringstream extra;
  if (edges)
    extra << "    float[] inputs:edge:width = [0, " << widthOnLight << "]\n"
          << "    float[] inputs:edge:height = [0, 0]\n"
          << "    float inputs:edge:thickness = " << thickness << "\n";
  std::ostringstream s;
  s << Header() << "def Xform \"World\" {\n"
    << "def Mesh \"Cube\" {\n  uniform token subdivisionScheme = \"none\"\n"
    << "  int[] faceVertexCounts = [4, 4, 4, 4, 4, 4]\n"
    << "  int[] faceVertexIndices = [4, 5, 7, 6, 1, 0, 2, 3, 5, 1, 3, 7, 0, 4, 6, 2, 6, 7, 3, 2, "
       "0, 1, 5, 4]\n"
    << "  point3f[] points = [(-0.5, -0.5, -0.5), (0.5, -0.5, -0.5), (-0.5, 0.5, -0.5), (0.5, "
       "0.5, -0.5), (-0.5, -0.5, 0.5), (0.5, -0.5, 0.5), (-0.5, 0.5, 0.5), (0.5, 0.5, 0.5)]\n"
    << "  normal3f[] normals = [" << normals.str() << "] (interpolation = \"faceVarying\")\n"
    << "  float3 xformOp:rotateXYZ = (30, -40, 0)\n"
    << "  uniform token[] xformOpOrder = [\"xformOp:rotateXYZ\"]\n"
    << "  rel material:binding = </World/Looks/Toon>\n}\n"
    << OrthoCamera(2.4)
    // Toward the light: (0, -sin a, cos a) for rotateX = a.
    << "def DistantLight \"Key\" {\n  float inputs:intensity = 1\n"
    << "  float xformOp:rotateX = " << glm::degrees(-std::asin(kCubeLight.y)) << "\n"
    << "  uniform token[] xformOpOrder = [\"xformOp:rotateX\"]\n}\n"
    << "def Scope \"Looks\" {\n"
    << ToonAt("Toon", kCubeThreshold, extra.str()) << "}\n}\n"
    << "def Scope \"Render\" {\n  def RenderSettings \"Settings\" {\n"
    << "    float stylized:edge:depthThreshold = 0.2\n"
    << "    float stylized:edge:normalThreshold = 30\n"
    << "    bool stylized:edge:materialId = true\n  }\n}\n";
  return s.str();
}

// For one face of the image (pixels of `facet` == k): each pixel's distance to the face's own
// boundary pixels (those with a 4-neighbour outside the face), brute force.
std::vector<double> DistanceToFaceBoundary(const std::vector<int>& facet, int w, int h, int k) {
  std::vector<glm::ivec2> boundary;
  auto in = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && facet[y * w + x] == k;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (in(x, y) && (!in(x + 1, y) || !in(x - 1, y) || !in(x, y + 1) || !in(x, y - 1)))
        boundary.push_back({x, y});
  std::vector<double> d(size_t(w) * h, -1.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!in(x, y)) continue;
      int best = 1 << 30;
      for (const auto& b : boundary)
        best = std::min(best, (b.x - x) * (b.x - x) + (b.y - y) * (b.y - y));
      d[size_t(y) * w + x] = std::sqrt(double(best));
    }
  return d;
}

// Band pixels must lie within `width` of their face's boundary, within `tolerance` pixels, and
// (for `complete`) every pixel closer than width - tolerance is in the band. The rest of the face
// is exactly its un-enhanced tone. `bandOnLit`: the band is on faces above the threshold.
struct BandCheck {
  int faces = 0;  // faces that carry the band
  int bandPixels = 0;
  int interiorPixels = 0;
  double widest = 0;  // largest boundary distance of a band pixel
};

// Expected band width (pixels) on a face of brightness I: E > E* with
// 1 - sqrt(1 - E*²) = |I - t| / |β^w| (Eq. 5.11 with β^h = 0), i.e. d_E < w (1 - E*).
double ExpectedBand(double I, double betaW, double w) {
  const double k = std::abs(I - kCubeThreshold) / std::abs(betaW);
  if (k >= 1) return 0;
  const double e = std::sqrt(1 - (1 - k) * (1 - k));
  return w * (1 - e);
}

BandCheck CheckBands(const RenderResult& r, double betaW, double w, double tolerance, bool complete,
                     bool coverage) {
  BandCheck out;
  int facets = 0;
  const std::vector<int> facet = FacetsByNormal(r, &facets, 0.99f);
  for (int k = 0; k < facets; ++k) {
    glm::vec3 n(0);
    for (size_t i = 0; i < facet.size(); ++i)
      if (facet[i] == k) n = glm::vec3(r.normal[3 * i], r.normal[3 * i + 1], r.normal[3 * i + 2]);
    const double I = glm::dot(n, kCubeLight);
    const bool lit = I >= kCubeThreshold;
    const bool banded = (betaW < 0) != lit;  // the threshold moves toward this face's side
    const glm::vec3 own = lit ? kLightTone : kDarkTone;
    const double expected = banded ? ExpectedBand(I, betaW, w) : 0.0;
    if (banded) ++out.faces;
    const std::vector<double> d = DistanceToFaceBoundary(facet, r.width, r.height, k);
    for (size_t i = 0; i < facet.size(); ++i) {
      if (facet[i] != k) continue;
      const int x = int(i % r.width), y = int(i / r.width);
      const glm::vec4 c = Pixel(r, x, y);
      // Coverage of the other tone (supersampled images blend the two at the band's edge).
      const double other = std::abs(c.r - own.r) / std::abs(kLightTone.r - kDarkTone.r);
      const bool inBand = coverage ? other > 0.5 : !IsTone(c, own);
      if (inBand) {
        ++out.bandPixels;
        out.widest = std::max(out.widest, d[i]);
        EXPECT_LT(d[i], expected + tolerance)
            << "band pixel (" << x << ", " << y << ") too far from the face's edge, I = " << I;
      } else {
        if (d[i] > expected + tolerance) ++out.interiorPixels;
        if (!coverage && d[i] > expected + tolerance) {
          EXPECT_TRUE(IsTone(c, own, 0.0f)) << "interior (" << x << ", " << y << ") not exact";
        }
        // Supersampled pixels on the face's rim blend with the neighbour or the background.
        if (complete && !(coverage && d[i] < 1.0)) {
          EXPECT_GE(d[i], expected - tolerance) << "gap in the band at (" << x << ", " << y
                                                << "), I = " << I << ", band " << expected;
        }
      }
    }
  }
  return out;
}

class EdgeEnhancement : public ::testing::Test {
 protected:
  RenderedFrame Render(double betaW, EdgeFieldMethod method, int supersample = 1,
                       int res = kCubeRes, int samples = 0) {
    Diagnostics diag;
    auto stage = Open(CubeStage(betaW), diag);
    RenderedFrame f;
    if (!stage) return f;
    RenderRequest request;
    request.resolution = glm::ivec2(res);
    request.supersample = supersample;
    request.SetAov("normal");
    request.SetAov("id");
    request.SetAov("position");
    request.edgeMethod = method;
    request.edgeSamples = samples;
    EXPECT_TRUE(stage->Render(1, request, &f));
    return f;
  }
  static double WidthPixels(int res) { return kThickness * res / 1080.0; }
};

TEST_F(EdgeEnhancement, ExactFieldPutsALitBandOfTheRequestedWidthAlongEdgesOfDarkFaces) {
  const RenderedFrame f = Render(-100.0, EdgeFieldMethod::Exact);
  const BandCheck b = CheckBands(f.result, -100.0, WidthPixels(kCubeRes), 1.5, true, false);
  EXPECT_EQ(b.faces, 2);  // the two dark faces; the lit top stays lit
  EXPECT_GT(b.bandPixels, 1000);
  EXPECT_GT(b.interiorPixels, 1000);
  EXPECT_GT(b.widest, 0.8 * WidthPixels(kCubeRes));
  // The passes: g-buffer and edge field before shading, and d_E read back.
  EXPECT_EQ(f.stats.passes, (std::vector<std::string>{"gbuffer", "edgeField", "shade"}));
  EXPECT_EQ(f.result.edgeDistance.size(), size_t(kCubeRes) * kCubeRes);
}

TEST_F(EdgeEnhancement, PositiveWidthDarkensABandOnTheLitFace) {
  const RenderedFrame f = Render(20.0, EdgeFieldMethod::Exact);
  const BandCheck b = CheckBands(f.result, 20.0, WidthPixels(kCubeRes), 1.5, true, false);
  EXPECT_EQ(b.faces, 1);
  EXPECT_GT(b.bandPixels, 500);
  EXPECT_GT(b.interiorPixels, 1000);
}

TEST_F(EdgeEnhancement, SparseFieldBandStaysInsideTheWidthAndLeavesInteriorsExact) {
  for (int samples : {16, 32}) {
    SCOPED_TRACE("M = " + std::to_string(samples));
    const RenderedFrame f = Render(-100.0, EdgeFieldMethod::Sparse, 1, kCubeRes, samples);
    // Sampling only misses dissimilar pixels (d_E over-estimated), so the band can only be
    // narrower than the exact one; it still covers most of the width.
    const BandCheck b = CheckBands(f.result, -100.0, WidthPixels(kCubeRes), 1.5, false, false);
    EXPECT_EQ(b.faces, 2);
    EXPECT_GT(b.bandPixels, 700);
    EXPECT_GT(b.widest, 0.7 * WidthPixels(kCubeRes));
    EXPECT_EQ(f.stats.passes, (std::vector<std::string>{"gbuffer", "edgeField", "shade"}));
  }
}

TEST_F(EdgeEnhancement, NoEdgeMaterialRunsNoEdgePass) {
  Diagnostics diag;
  auto stage = Open(CubeStage(0.0, false), diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(64);
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(1, request, &f));
  EXPECT_EQ(f.stats.passes, (std::vector<std::string>{"shade"}));
  EXPECT_TRUE(f.result.edgeDistance.empty());
}

TEST_F(EdgeEnhancement, EdgeDistanceIsNotLeftOverFromAnEarlierFrame) {
  Diagnostics diag;
  auto edged = Open(CubeStage(-100.0), diag);
  auto plain = Open(CubeStage(0.0, false), diag);
  ASSERT_TRUE(edged && plain);
  RenderRequest request;
  request.resolution = glm::ivec2(64);
  RenderedFrame f;  // one result reused frame after frame, as a render loop does
  ASSERT_TRUE(edged->Render(1, request, &f));
  ASSERT_FALSE(f.result.edgeDistance.empty());
  ASSERT_TRUE(plain->Render(1, request, &f));
  EXPECT_TRUE(f.result.edgeDistance.empty()) << "no edge field ran";
  ASSERT_TRUE(edged->Render(1, request, &f));
  request.supersample = 2;
  ASSERT_TRUE(edged->Render(1, request, &f));
  EXPECT_TRUE(f.result.edgeDistance.empty()) << "supersampled: no per-pixel d_E";
}

// 5. With --supersample 2 the field is computed on the supersampled image, at twice the
// pixels, so the band keeps its width in output pixels.
TEST_F(EdgeEnhancement, SupersamplingKeepsTheBandWidthInOutputPixels) {
  constexpr int res = 128;
  const RenderedFrame one = Render(-100.0, EdgeFieldMethod::Exact, 1, res);
  const RenderedFrame two = Render(-100.0, EdgeFieldMethod::Exact, 2, res);
  EXPECT_EQ(two.stats.passes,
            (std::vector<std::string>{"gbuffer", "edgeField", "shade", "resolve"}));
  const BandCheck a = CheckBands(one.result, -100.0, WidthPixels(res), 1.5, true, false);
  const BandCheck b = CheckBands(two.result, -100.0, WidthPixels(res), 1.5, true, true);
  EXPECT_EQ(b.faces, 2);
  EXPECT_GT(b.widest, 0.8 * WidthPixels(res));
  EXPECT_NEAR(double(b.bandPixels), double(a.bandPixels), 0.15 * a.bandPixels);
}

// 6. The GPU pixel against the CPU reference fed from the AOVs and d_E.
TEST_F(EdgeEnhancement, GpuColorMatchesTheCpuReferenceFromTheAovs) {
  Diagnostics diag;
  auto stage = Open(CubeStage(-100.0), diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(kCubeRes);
  request.SetAov("normal");
  request.SetAov("id");
  request.SetAov("position");
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(1, request, &f));
  const RenderResult& r = f.result;
  ASSERT_EQ(r.edgeDistance.size(), size_t(r.width) * r.height);
  const MaterialPrim& material = stage->index().MaterialFor("/World/Looks/Toon");
  const sl::ToonParams params = ToShaderParams(material.material().toon);
  const float widthPixels = material.EdgeWidthPixels(float(r.height));
  EXPECT_NEAR(widthPixels, WidthPixels(kCubeRes), 1e-4);
  std::vector<sl::ShadingLight> lights;
  for (const auto& [path, light] : stage->index().lights())
    lights.push_back(ToShadingLight(light.data()));
  ASSERT_EQ(lights.size(), 1u);
  int compared = 0, inBand = 0, nearThreshold = 0;
  for (int y = 2; y < r.height; y += 5)
    for (int x = 3; x < r.width; x += 5) {
      const size_t i = size_t(y) * r.width + x;
      if (r.id[i] <= 0) continue;
      PixelInputs in;
      in.P = glm::vec3(r.position[3 * i], r.position[3 * i + 1], r.position[3 * i + 2]);
      in.N = glm::vec3(r.normal[3 * i], r.normal[3 * i + 1], r.normal[3 * i + 2]);
      in.V = glm::vec3(0, 0, 1);  // orthographic camera on +Z
      in.E = sl::hdsEdgeIntensity(r.edgeDistance[i], widthPixels);
      const glm::vec3 cpu = ShadeToonPixel(params, in, lights);
      // Pixels whose tone a hair of E would change are a coin toss between float paths.
      PixelInputs lo = in, hi = in;
      lo.E = std::max(0.0f, in.E - 0.01f);
      hi.E = std::min(1.0f, in.E + 0.01f);
      if (ShadeToonPixel(params, lo, lights) != cpu || ShadeToonPixel(params, hi, lights) != cpu) {
        ++nearThreshold;
        continue;
      }
      const glm::vec4 gpu = Pixel(r, x, y);
      EXPECT_NEAR(gpu.r, cpu.r, 1e-4) << x << ", " << y;
      EXPECT_NEAR(gpu.g, cpu.g, 1e-4) << x << ", " << y;
      EXPECT_NEAR(gpu.b, cpu.b, 1e-4) << x << ", " << y;
      ++compared;
      if (in.E > 0 && glm::dot(in.N, kCubeLight) < kCubeThreshold) ++inBand;
    }
  EXPECT_GT(compared, 500);
  EXPECT_GT(inBand, 30);  // the band itself is compared, not only the interiors
  EXPECT_LT(nearThreshold, compared / 10);
}

// 7. The field passes run only around the edge material's meshes (EdgeMaterialRect, grown by
// the field's reach), and the exact method skips the tiles no seed is near: a small cube (edge
// material) beside a ball (material without edges), at a border, partly off screen,
// supersampled, and under a perspective camera with box corners behind the eye. The frame must
// shade exactly as with the plain passes over the whole frame (edgeFieldReference).
struct ClipCase {
  const char* name;
  glm::dvec3 translate;
  double scale;
  bool perspective;
  int supersample;
};

double WidthPixelsAt(int res) { return kThickness * res / 1080.0; }

std::string ClipStage(const ClipCase& c) {
  std::string s = CubeStage(-100.0);
  std::ostringstream ops;
  ops << "double3 xformOp:translate = (" << c.translate.x << ", " << c.translate.y << ", "
      << c.translate.z << ")\n  float3 xformOp:scale = (" << c.scale << ", " << c.scale << ", "
      << c.scale << ")\n  float3 xformOp:rotateXYZ = (30, -40, 0)\n"
      << "  uniform token[] xformOpOrder = [\"xformOp:translate\", \"xformOp:scale\", "
         "\"xformOp:rotateXYZ\"]";
  auto replace = [&](const std::string& from, const std::string& to) {
    const size_t at = s.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    s.replace(at, from.size(), to);
  };
  replace(
      "float3 xformOp:rotateXYZ = (30, -40, 0)\n  uniform token[] xformOpOrder = "
      "[\"xformOp:rotateXYZ\"]",
      ops.str());
  if (c.perspective)
    replace(OrthoCamera(2.4),
            "def Camera \"Cam\" {\n  float focalLength = 18\n  float horizontalAperture = 20.955\n"
            "  float verticalAperture = 20.955\n  float2 clippingRange = (0.1, 100)\n"
            "  double3 xformOp:translate = (0, 0, 5)\n"
            "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n}\n");
  replace("def Scope \"Looks\" {\n",
          UvSphereMesh("Ball", 24, 12, 0.3,
                       "  double3 xformOp:translate = (0.7, -0.7, 0)\n"
                       "  uniform token[] xformOpOrder = [\"xformOp:translate\"]\n"
                       "  rel material:binding = </World/Looks/Plain>\n") +
              "def Scope \"Looks\" {\n" + ToonAt("Plain", 0.5));
  return s;
}

TEST(EdgeFieldShortcuts, ShadeExactlyAsThePlainWholeFrameField) {
  const ClipCase cases[] = {
      {"small, centre left", {-0.55, 0.3, 0}, 0.35, false, 1},
      {"at the top left border", {-1.05, 1.05, 0}, 0.35, false, 1},
      {"partly off the right edge", {1.2, 0.2, 0}, 0.5, false, 1},
      {"at the bottom border, supersampled", {-0.3, -1.1, 0}, 0.4, false, 2},
      {"perspective, partly off screen", {2.6, 0.8, 0}, 0.8, true, 1},
      {"perspective, corners behind the eye", {0.7, 0.0, 4.3}, 1.0, true, 1},
  };
  constexpr int res = 128;
  for (const ClipCase& c : cases) {
    for (EdgeFieldMethod method : {EdgeFieldMethod::Exact, EdgeFieldMethod::Sparse}) {
      SCOPED_TRACE(std::string(c.name) +
                   (method == EdgeFieldMethod::Exact ? ", exact" : ", sparse M = 16"));
      Diagnostics diag;
      auto stage = Open(ClipStage(c), diag);
      ASSERT_TRUE(stage);
      RenderRequest request;
      request.resolution = glm::ivec2(res);
      request.supersample = c.supersample;
      request.SetAov("id");
      request.edgeMethod = method;
      request.edgeSamples = 16;
      RenderedFrame clipped, whole;
      ASSERT_TRUE(stage->Render(1, request, &clipped));
      request.edgeFieldReference = true;
      ASSERT_TRUE(stage->Render(1, request, &whole));
      ASSERT_EQ(clipped.stats.passes, whole.stats.passes);
      // Clipped again after the whole-frame field: what that field left outside the rectangle
      // is cleared (each frame clears only what the last one may have written).
      RenderedFrame again;
      request.edgeFieldReference = false;
      ASSERT_TRUE(stage->Render(1, request, &again));
      EXPECT_TRUE(again.result.edgeDistance == clipped.result.edgeDistance);
      EXPECT_TRUE(again.result.color == clipped.result.color);
      // What the shading read is the same: every channel of every pixel, bit for bit.
      ASSERT_EQ(clipped.result.color.size(), whole.result.color.size());
      int differing = 0;
      for (size_t i = 0; i < whole.result.color.size(); ++i)
        differing += clipped.result.color[i] != whole.result.color[i];
      EXPECT_EQ(differing, 0) << "color channels differ";
      const std::vector<std::string>& paths = whole.result.primPaths;
      const float cubeId =
          float(std::find(paths.begin(), paths.end(), "/World/Cube") - paths.begin() + 1);
      const float ballId =
          float(std::find(paths.begin(), paths.end(), "/World/Ball") - paths.begin() + 1);
      int cubePixels = 0, cubeBand = 0;
      for (size_t i = 0; i < whole.result.id.size(); ++i)
        cubePixels += whole.result.id[i] == cubeId;
      EXPECT_GT(cubePixels, 300) << "the cube is in view";
      if (c.supersample > 1) {
        EXPECT_TRUE(clipped.result.edgeDistance.empty());
        continue;
      }
      // d_E itself where the edge material reads it, and the band is there to be read.
      const std::vector<float>& dc = clipped.result.edgeDistance;
      const std::vector<float>& dw = whole.result.edgeDistance;
      ASSERT_EQ(dc.size(), size_t(res) * res);
      ASSERT_EQ(dw.size(), dc.size());
      int fieldDiffers = 0, ballClipped = 0, nearDiffers = 0;
      const double w = WidthPixelsAt(res);  // "nothing in reach" of each method
      const double cap = method == EdgeFieldMethod::Exact ? std::ceil(w) + 1 : w + 1;
      // Pixels within w + 1 of the cube (the band on both sides of its silhouette): RenderResult
      // promises the whole-frame d_E there too.
      const int reach = int(std::ceil(w)) + 1;
      auto nearCube = [&](int x, int y) {
        for (int dy = -reach; dy <= reach; ++dy)
          for (int dx = -reach; dx <= reach; ++dx) {
            const int u = x + dx, v = y + dy;
            if (u >= 0 && v >= 0 && u < res && v < res && dx * dx + dy * dy <= reach * reach &&
                whole.result.id[size_t(v) * res + u] == cubeId)
              return true;
          }
        return false;
      };
      for (size_t i = 0; i < dc.size(); ++i) {
        if (whole.result.id[i] == cubeId) {
          fieldDiffers += dc[i] != dw[i];
          cubeBand += dw[i] < w;
        } else if (dc[i] != dw[i] && nearCube(int(i % res), int(i / res))) {
          ++nearDiffers;
        }
        // Clipping did happen: the ball's own band lies outside the cube's rectangle in the
        // orthographic cases.
        if (whole.result.id[i] == ballId && dw[i] < w && std::abs(dc[i] - cap) < 1e-4)
          ++ballClipped;
      }
      EXPECT_EQ(fieldDiffers, 0) << "d_E differs on the edge material's pixels";
      EXPECT_EQ(nearDiffers, 0) << "d_E differs within the field's reach of the edge material";
      EXPECT_GT(cubeBand, 50);
      if (!c.perspective) {
        EXPECT_GT(ballClipped, 20) << "the field was not clipped at all";
      }
    }
  }
}

// 8. The exact method's sweeps (seed bit words, row distances by bit search, columns with the
// window in registers) give the plain passes' d_E bit for bit at every pixel: a cube twice the
// size, whose screen rectangle covers the whole frame (so nothing is clipped), silhouettes at
// the corners and creases inside, on a frame 150 px wide (rows end mid-word), for fields from
// 1 px to wider than one 32-pixel word on each side, both column windows (a shift register up
// to 15, a ring beyond), the widest the sweeps compile for (64), and one wider (the plain passes
// then run both times).
TEST(EdgeFieldSweeps, MatchThePlainPassesAtEveryPixelAndRadius) {
  const glm::ivec2 res(150, 96);
  for (const int radius : {1, 7, 15, 16, 31, 32, 33, 64, 65}) {
    // A width just under the radius: ceil(w) = radius.
    const double thickness = (radius - 0.25) * 1080.0 / res.y;
    SCOPED_TRACE("radius " + std::to_string(radius));
    std::string usda = CubeStage(-100.0, true, thickness);
    const std::string rotate = "float3 xformOp:rotateXYZ = (30, -40, 0)\n";
    const size_t at = usda.find(rotate);
    ASSERT_NE(at, std::string::npos);
    usda.replace(at, rotate.size(), rotate + "  float3 xformOp:scale = (2, 2, 2)\n");
    const std::string order = "[\"xformOp:rotateXYZ\"]";
    usda.replace(usda.find(order, at), order.size(), "[\"xformOp:scale\", \"xformOp:rotateXYZ\"]");
    Diagnostics diag;
    auto stage = Open(usda, diag);
    ASSERT_TRUE(stage);
    RenderRequest request;
    request.resolution = res;
    // The square aperture's width across the 150 px: the cube fills the frame's width.
    request.windowPolicy = WindowPolicy::MatchHorizontally;
    request.edgeMethod = EdgeFieldMethod::Exact;
    RenderedFrame fast, plain;
    ASSERT_TRUE(stage->Render(1, request, &fast));
    request.edgeFieldReference = true;
    ASSERT_TRUE(stage->Render(1, request, &plain));
    const std::vector<float>& df = fast.result.edgeDistance;
    const std::vector<float>& dp = plain.result.edgeDistance;
    ASSERT_EQ(df.size(), size_t(res.x) * res.y);
    ASSERT_EQ(dp.size(), df.size());
    int differing = 0, inBand = 0, seeds = 0;
    for (size_t i = 0; i < df.size(); ++i) {
      differing += df[i] != dp[i];
      inBand += dp[i] < float(radius + 1);
      seeds += dp[i] == 0.0f;
    }
    EXPECT_EQ(differing, 0) << "of " << df.size() << " pixels";
    EXPECT_GT(seeds, 100) << "silhouettes and creases are in view";
    EXPECT_GT(inBand, std::min(radius, 8) * int(df.size()) / 64) << "the band is in view";
    EXPECT_LT(inBand, int(df.size())) << "and not all of it";
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Detail lighting (Eq. 5.12) on the v coordinate of a lat/long sphere.

constexpr int kSphereRes = 256;
constexpr double kSphereView = 2.4, kDetailStrength = 0.25;

// The lat/long UV set of the sphere below, per vertex: v = 1 - θ/π (0 at the south pole, 1 at
// the north), as in detail_band.usda; `swapped` gives (v, u) instead, a layout whose v runs
// around the sphere.
std::string LatLongSt(int slices, int stacks, bool swapped = false) {
  std::ostringstream st;
  for (int j = 0; j <= stacks; ++j)
    for (int i = 0; i <= slices; ++i) {
      const double u = double(i) / slices, v = 1.0 - double(j) / stacks;
      st << (i || j ? ", " : "") << "(" << (swapped ? v : u) << ", " << (swapped ? u : v) << ")";
    }
  return st.str();
}

// Face-vertex indices of UvSphereMesh's quads (to author a UV set as indexed faceVarying).
std::string UvSphereFaceVertexIndices(int slices, int stacks) {
  std::ostringstream s;
  for (int j = 0; j < stacks; ++j)
    for (int i = 0; i < slices; ++i) {
      const int a = j * (slices + 1) + i, b = (j + 1) * (slices + 1) + i;
      s << (i || j ? ", " : "") << a << ", " << a + 1 << ", " << b + 1 << ", " << b;
    }
  return s.str();
}

// With `uvSet` other than st, st gets the swapped layout and `uvSet` the lat/long one (vertex or
// indexed faceVarying), and the material reads detail from `uvSet`.
std::string DetailStage(double periods, const std::string& uvSet = "st", bool faceVarying = false) {
  const int slices = 64, stacks = 64;
  std::string uvs = "  texCoord2f[] primvars:st = [" + LatLongSt(slices, stacks, uvSet != "st") +
                    "] (interpolation = \"vertex\")\n";
  if (uvSet != "st") {
    uvs += "  texCoord2f[] primvars:" + uvSet + " = [" + LatLongSt(slices, stacks) + "] (" +
           "interpolation = \"" + (faceVarying ? "faceVarying" : "vertex") + "\")\n";
    if (faceVarying)
      uvs += "  int[] primvars:" + uvSet + ":indices = [" +
             UvSphereFaceVertexIndices(slices, stacks) + "]\n";
  }
  std::ostringstream extra;
  extra.precision(9);
  extra << "    float[] inputs:detail:strength = [0, " << kDetailStrength << "]\n"
        << "    float[] inputs:detail:frequency = [0, " << 2 * M_PI * periods << "]\n"
        << "    token inputs:detail:primvar = \"" << uvSet << "\"\n";
  std::ostringstream s;
  s << Header() << "def Xform \"World\" {\n"
    << UvSphereMesh("Ball", slices, stacks, 1.0,
                    uvs + "  rel material:binding = </World/Looks/Toon>\n")
    << OrthoCamera(kSphereView)
    // rotateY 90: toward the light +X, so N·L = x on the image and the boundary is x = o(v).
    << "def DistantLight \"Key\" {\n  float inputs:intensity = 1\n  float xformOp:rotateY = 90\n"
    << "  uniform token[] xformOpOrder = [\"xformOp:rotateY\"]\n}\n"
    << "def Scope \"Looks\" {\n"
    << ToonAt("Toon", 0.0, extra.str()) << "}\n}\n";
  return s.str();
}

// Alternations of a curve between above +a and below -a (zero crossings, noise-proof).
int Alternations(const std::vector<double>& values, double a) {
  int state = 0, count = 0;
  for (double v : values) {
    const int s = v > a ? 1 : (v < -a ? -1 : 0);
    if (s != 0 && state != 0 && s != state) ++count;
    if (s != 0) state = s;
  }
  return count;
}

void CheckDetail(double periods, const std::string& uvSet = "st", bool faceVarying = false) {
  SCOPED_TRACE("periods " + std::to_string(periods) + " on " + uvSet +
               (faceVarying ? " (faceVarying)" : ""));
  Diagnostics diag;
  auto stage = Open(DetailStage(periods, uvSet, faceVarying), diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(kSphereRes);
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(1, request, &f));
  const double pixel = kSphereView / kSphereRes;
  std::vector<double> measured, expected;
  double worst = 0;
  for (int row = 0; row < kSphereRes; ++row) {
    const double y = kSphereView / 2 - (row + 0.5) * pixel;
    if (std::abs(y) > 0.95) continue;
    const double v = 1.0 - std::acos(y) / M_PI;
    const double want = kDetailStrength * std::sin(2 * M_PI * periods * v);  // Eq. 5.12
    int firstLit = -1;
    for (int col = 0; col < kSphereRes && firstLit < 0; ++col) {
      const double x = -kSphereView / 2 + (col + 0.5) * pixel;
      if (x * x + y * y < 0.98 && IsTone(Pixel(f.result, col, row), kLightTone)) firstLit = col;
    }
    ASSERT_GE(firstLit, 0) << "row " << row;
    const double boundary = -kSphereView / 2 + firstLit * pixel;
    measured.push_back(boundary);
    expected.push_back(want);
    worst = std::max(worst, std::abs(boundary - want) / pixel);
  }
  // The boundary follows o(v) = γ^s sin(γ^f v) (faceted sphere, linear v inside faces).
  EXPECT_LT(worst, 3.0) << "pixels off the Eq. 5.12 boundary";
  const int got = Alternations(measured, kDetailStrength / 2);
  const int want = Alternations(expected, kDetailStrength / 2);
  EXPECT_EQ(got, want);
  EXPECT_GE(want, int(2 * periods * 0.8) - 1);  // the visible v range is 0.1 .. 0.9
}

TEST(DetailLighting, BoundaryOscillatesWithTheRequestedFrequencyInV) {
  CheckDetail(3.0);
  CheckDetail(7.0);
}

// inputs:detail:primvar names the UV set: the boundary waves along st1's v, not along st's
// (which here runs around the sphere).
TEST(DetailLighting, FollowsTheUvSetTheMaterialNames) {
  CheckDetail(3.0, "st1");
  CheckDetail(3.0, "st1", true);
}

// The highlight ramp's detail inputs (§5.6 waves both ramps): light and view along +Z, so
// H·N = N_z and the highlight's tone starts where N_z = δ_1 + o(v) (Eq. 5.12 on the threshold).
constexpr double kHighlightThreshold = 0.5, kSpecularDetailStrength = 0.15;
const glm::vec3 kHighlightTone(0.8f, 0.7f, 0.5f);

std::string SpecularDetailStage(double periods) {
  const int slices = 64, stacks = 64;
  std::ostringstream s;
  s.precision(9);
  s << Header() << "def Xform \"World\" {\n"
    << UvSphereMesh("Ball", slices, stacks, 1.0,
                    "  texCoord2f[] primvars:st = [" + LatLongSt(slices, stacks) +
                        "] (interpolation = \"vertex\")\n"
                        "  rel material:binding = </World/Looks/Toon>\n")
    << OrthoCamera(kSphereView) << "def DistantLight \"Key\" {\n  float inputs:intensity = 1\n}\n"
    << "def Scope \"Looks\" {\ndef Material \"Toon\" {\n"
    << "  token outputs:surface.connect = </World/Looks/Toon/Shader.outputs:surface>\n"
    << "  def Shader \"Shader\" {\n    uniform token info:id = \"StylizedToon\"\n"
    << "    color3f[] inputs:diffuseRamp:colors = [(0.1, 0.1, 0.2)]\n"
    << "    float[] inputs:diffuseRamp:positions = [-1]\n"
    << "    token inputs:specularModel = \"blinn\"\n"
    << "    color3f[] inputs:specularRamp:colors = [(0, 0, 0), (" << kHighlightTone.r << ", "
    << kHighlightTone.g << ", " << kHighlightTone.b << ")]\n"
    << "    float[] inputs:specularRamp:positions = [-1, " << kHighlightThreshold << "]\n"
    << "    float[] inputs:detail:specularStrength = [0, " << kSpecularDetailStrength << "]\n"
    << "    float[] inputs:detail:specularFrequency = [0, " << 2 * M_PI * periods << "]\n"
    << "    token outputs:surface\n  }\n}\n}\n}\n";
  return s.str();
}

TEST(DetailLighting, SpecularDetailWavesTheHighlightBoundaryAsEq512Says) {
  const double periods = 3.0;
  Diagnostics diag;
  auto stage = Open(SpecularDetailStage(periods), diag);
  ASSERT_TRUE(stage);
  RenderRequest request;
  request.resolution = glm::ivec2(kSphereRes);
  RenderedFrame f;
  ASSERT_TRUE(stage->Render(1, request, &f));
  const glm::vec3 highlighted = glm::vec3(0.1f, 0.1f, 0.2f) + kHighlightTone;
  const double pixel = kSphereView / kSphereRes;
  std::vector<double> measured, expected;
  double worst = 0, worstPlain = 0;
  for (int row = 0; row < kSphereRes; ++row) {
    const double y = kSphereView / 2 - (row + 0.5) * pixel;
    if (std::abs(y) > 0.6) continue;
    const double v = 1.0 - std::acos(y) / M_PI;
    const double threshold =
        kHighlightThreshold + kSpecularDetailStrength * std::sin(2 * M_PI * periods * v);
    const double want = -std::sqrt(1.0 - y * y - threshold * threshold);  // left edge, N_z = t
    const double plain =
        -std::sqrt(1.0 - y * y - kHighlightThreshold * kHighlightThreshold);  // no detail
    int first = -1;
    for (int col = 0; col < kSphereRes && first < 0; ++col)
      if (IsTone(Pixel(f.result, col, row), highlighted, 1e-5f)) first = col;
    ASSERT_GE(first, 0) << "row " << row;
    const double boundary = -kSphereView / 2 + first * pixel;
    measured.push_back(boundary - plain);
    expected.push_back(want - plain);
    worst = std::max(worst, std::abs(boundary - want) / pixel);
    worstPlain = std::max(worstPlain, std::abs(boundary - plain) / pixel);
  }
  EXPECT_LT(worst, 3.0) << "pixels off the Eq. 5.12 highlight boundary";
  EXPECT_GT(worstPlain, 6.0) << "pixels the detail moves the highlight's edge";
  const int want = Alternations(expected, 2 * pixel);
  EXPECT_EQ(Alternations(measured, 2 * pixel), want);
  EXPECT_GE(want, 2);
}

}  // namespace
}  // namespace hds::test
