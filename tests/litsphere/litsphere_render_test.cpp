// End-to-end renders of the light-space dynamic Lit-Sphere (thesis chapter 6, StylizedLitSphere)
// through the real delegate on llvmpipe: maps written by the tests into a temp dir, a UV sphere
// (or a flat panel) under an orthographic camera on +Z, measured on the rendered pixels.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>

#include "shading/reference_shader.h"
#include "shading/texture.h"
#include "tests/delegate/render_fixture.h"
#include "tests/delegate/stage_snippets.h"

namespace hds::test {
namespace {

namespace fs = std::filesystem;

std::string Messages(const Diagnostics& diag) {
  std::string s;
  for (const Diagnostic& d : diag.All()) s += d.Format() + "\n";
  return s;
}

constexpr double kViewWidth = 2.4;  // the unit sphere fills 1/1.2 of the image
constexpr float kPi = 3.14159265f;

fs::path TempDir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("hds_litsphere_test_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// A size × size RGBA map (EXR: linear, no sRGB step) from f(u, v), (u, v) in [-1, 1]² with v up.
std::string WriteMap(const std::string& name, int size,
                     const std::function<glm::vec4(float u, float v)>& f) {
  std::vector<float> texels(size_t(size) * size * 4);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const float u = 2.0f * (i + 0.5f) / size - 1.0f;
      const float v = 1.0f - 2.0f * (j + 0.5f) / size;  // rows top-down
      const glm::vec4 c = f(u, v);
      for (int k = 0; k < 4; ++k) texels[4 * (size_t(j) * size + i) + k] = c[k];
    }
  const std::string path = (TempDir() / (name + ".exr")).string();
  Diagnostics diag;
  EXPECT_TRUE(WriteTextureImage(path, size, size, 4, texels, diag)) << Messages(diag);
  return path;
}

float Radius(float u, float v) { return std::sqrt(u * u + v * v); }

// Bright at the center (r = 0, facing the light), dark at the rim: gray 1 - r.
const std::string& RadialMap() {
  static const std::string p = WriteMap("radial", 128, [](float u, float v) {
    const float g = std::clamp(1.0f - Radius(u, v), 0.0f, 1.0f);
    return glm::vec4(g, g, g, 1.0f);
  });
  return p;
}

// A DistantLight whose direction toward the light is Rz(azimuth) Ry(tilt) (0, 0, 1) = (sin t cos a,
// sin t sin a, cos t): `tilt` degrees off the view axis +Z, turned by `azimuth` about it.
std::string Light(const std::string& name, float tilt, float azimuth = 0.0f,
                  const std::string& extra = "") {
  std::ostringstream s;
  s << "def DistantLight \"" << name << "\" {\n"
    << "  float inputs:intensity = 1\n"
    << extra << "  float xformOp:rotateZ = " << azimuth << "\n"
    << "  float xformOp:rotateY = " << tilt << "\n"
    << "  uniform token[] xformOpOrder = [\"xformOp:rotateZ\", \"xformOp:rotateY\"]\n}\n";
  return s.str();
}

// The same light on a sweep: (x, y, z) rotated about the camera up axis (rotateY) or its right
// axis (rotateX) by `degrees`.
std::string SweepLight(const char* axisOp, double degrees) {
  std::ostringstream s;
  s.precision(10);
  s << "def DistantLight \"Key\" {\n  float inputs:intensity = 1\n"
    << "  float xformOp:" << axisOp << " = " << degrees << "\n"
    << "  uniform token[] xformOpOrder = [\"xformOp:" << axisOp << "\"]\n}\n";
  return s.str();
}

std::string LitSphereMaterial(const std::string& name, const std::string& inputs) {
  return "def Material \"" + name +
         "\" {\n"
         "  token outputs:surface.connect = </World/Looks/" +
         name +
         "/Shader.outputs:surface>\n"
         "  def Shader \"Shader\" {\n"
         "    uniform token info:id = \"StylizedLitSphere\"\n" +
         inputs +
         "    token outputs:surface\n"
         "  }\n"
         "}\n";
}

std::string Asset(const std::string& input, const std::string& path) {
  return "    asset inputs:" + input + " = @" + path + "@\n";
}

std::string Stage(const std::string& geometry, const std::string& lights,
                  const std::string& materials, int endFrame = 1) {
  return "#usda 1.0\n(\n  startTimeCode = 1\n  endTimeCode = " + std::to_string(endFrame) +
         "\n  upAxis = \"Y\"\n)\n"
         "def Xform \"World\" {\n" +
         OrthoCamera(kViewWidth) + geometry + lights + "def Scope \"Looks\" {\n" + materials +
         "}\n}\n";
}

std::string Sphere(const std::string& material = "Ls") {
  return UvSphereMesh("Ball", 96, 48, 1.0,
                      "  rel material:binding = </World/Looks/" + material + ">\n");
}

// A sphere stage with one lit-sphere material `inputs` and the given lights.
std::string SphereStage(const std::string& lights, const std::string& inputs) {
  return Stage(Sphere(), lights, LitSphereMaterial("Ls", inputs));
}

RenderResult RenderStage(const std::string& usda, int res, bool aovs = false, double frame = 1.0,
                         StageRender* reuse = nullptr) {
  Diagnostics diag;
  std::unique_ptr<StageRender> owned;
  if (!reuse) {
    owned = StageRender::FromText(usda, diag);
    EXPECT_TRUE(owned) << Messages(diag);
    if (!owned) return {};
    reuse = owned.get();
  }
  RenderRequest request;
  request.resolution = glm::ivec2(res);
  request.SetAov("id");
  request.SetAov("normal", aovs);
  request.SetAov("position", aovs);
  RenderedFrame out;
  EXPECT_TRUE(reuse->Render(frame, request, &out)) << Messages(reuse->diagnostics());
  EXPECT_FALSE(reuse->diagnostics().HasErrors()) << Messages(reuse->diagnostics());
  return out.result;
}

bool Covered(const RenderResult& r, int x, int y) { return r.id[size_t(y) * r.width + x] > 0.0f; }
glm::vec3 Rgb(const RenderResult& r, int x, int y) { return glm::vec3(Pixel(r, x, y)); }
float Luma(const RenderResult& r, int x, int y) {
  const glm::vec3 c = Rgb(r, x, y);
  return (c.x + c.y + c.z) / 3.0f;
}
glm::vec3 NormalAt(const RenderResult& r, int x, int y) {
  const float* n = &r.normal[3 * (size_t(y) * r.width + x)];
  return glm::vec3(n[0], n[1], n[2]);
}
glm::vec3 PositionAt(const RenderResult& r, int x, int y) {
  const float* p = &r.position[3 * (size_t(y) * r.width + x)];
  return glm::vec3(p[0], p[1], p[2]);
}
// Pixel center in scene units, y up (the orthographic camera looks down -Z at the origin).
glm::vec2 Screen(const RenderResult& r, int x, int y) {
  return glm::vec2(-kViewWidth / 2 + (x + 0.5) * kViewWidth / r.width,
                   kViewWidth / 2 - (y + 0.5) * kViewWidth / r.height);
}

// Centroid, principal axis (degrees, counter-clockwise from screen right) and standard
// deviations along / across it of the pixels where `inside` holds.
struct Blob {
  int count = 0;
  glm::vec2 centroid{0.0f};
  float axisDegrees = 0.0f;
  float major = 0.0f, minor = 0.0f;
};

Blob Measure(const RenderResult& r, const std::function<bool(int, int)>& inside) {
  Blob b;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      if (!inside(x, y)) continue;
      const glm::vec2 p = Screen(r, x, y);
      ++b.count;
      sx += p.x, sy += p.y, sxx += p.x * p.x, syy += p.y * p.y, sxy += p.x * p.y;
    }
  if (b.count == 0) return b;
  const double n = b.count, mx = sx / n, my = sy / n;
  const double cxx = sxx / n - mx * mx, cyy = syy / n - my * my, cxy = sxy / n - mx * my;
  b.centroid = glm::vec2(mx, my);
  b.axisDegrees = float(0.5 * std::atan2(2 * cxy, cxx - cyy) * 180.0 / M_PI);
  const double mid = 0.5 * (cxx + cyy), d = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
  b.major = float(std::sqrt(mid + d));
  b.minor = float(std::sqrt(std::max(0.0, mid - d)));
  return b;
}

// The covered pixel whose rendered normal is closest to `n`.
glm::ivec2 PixelFacing(const RenderResult& r, glm::vec3 n, float* bestDot = nullptr) {
  n = glm::normalize(n);
  glm::ivec2 best(-1);
  float bd = -2.0f;
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x)
      if (Covered(r, x, y) && glm::dot(NormalAt(r, x, y), n) > bd) {
        bd = glm::dot(NormalAt(r, x, y), n);
        best = glm::ivec2(x, y);
      }
  if (bestDot) *bestDot = bd;
  return best;
}

float MaxDifference(const RenderResult& a, const RenderResult& b) {
  float m = 0.0f;
  for (size_t i = 0; i < a.color.size(); ++i) m = std::max(m, std::abs(a.color[i] - b.color[i]));
  return m;
}

glm::vec3 Dir(float tiltDeg, float azimuthDeg) {
  const float t = glm::radians(tiltDeg), a = glm::radians(azimuthDeg);
  return glm::vec3(std::sin(t) * std::cos(a), std::sin(t) * std::sin(a), std::cos(t));
}

// 1. The `light` orientation turns the shading with the light under a still camera; the classic
// `view` lit sphere (Eq. 6.1) ignores the light direction altogether.
TEST(LitSphereRender, ShadingFollowsTheLightButViewOrientationDoesNot) {
  constexpr int kRes = 96;
  RenderResult firstView;
  for (float azimuth : {0.0f, 90.0f, 200.0f, 300.0f}) {
    SCOPED_TRACE("light azimuth " + std::to_string(azimuth));
    const std::string light = Light("Key", 45.0f, azimuth);
    RenderResult img =
        RenderStage(SphereStage(light, Asset("diffuseMap", RadialMap()) +
                                           "    token inputs:specularModel = \"none\"\n"),
                    kRes);
    // The map's bright center (r < 0.1) lands where N is within 18° of L: around the light's
    // projection on the unit sphere, (sin 45°) (cos a, sin a).
    Blob bright =
        Measure(img, [&](int x, int y) { return Covered(img, x, y) && Luma(img, x, y) > 0.9f; });
    ASSERT_GT(bright.count, 10);
    const glm::vec2 expected =
        std::sin(glm::radians(45.0f)) *
        glm::vec2(std::cos(glm::radians(azimuth)), std::sin(glm::radians(azimuth)));
    EXPECT_NEAR(bright.centroid.x, expected.x, 0.06f);
    EXPECT_NEAR(bright.centroid.y, expected.y, 0.06f);

    RenderResult view =
        RenderStage(SphereStage(light, Asset("diffuseMap", RadialMap()) +
                                           "    token inputs:orientation = \"view\"\n" +
                                           "    token inputs:specularModel = \"none\"\n"),
                    kRes);
    // View orientation: the map's center always faces the camera.
    Blob centered =
        Measure(view, [&](int x, int y) { return Covered(view, x, y) && Luma(view, x, y) > 0.9f; });
    ASSERT_GT(centered.count, 10);
    EXPECT_LT(glm::length(centered.centroid), 0.03f);
    if (firstView.color.empty()) {
      firstView = view;
    } else {
      EXPECT_LE(MaxDifference(view, firstView), 1e-6f)
          << "the view lit sphere moved with the light";
    }
  }
}

// 2. A map split by θ into four colored quadrants. Geometric expectation: with the `light`
// orientation the light frame is the camera frame turned by the minimum rotation from the view
// axis onto L (Fig. 6.12), so for a light in front its x axis still points to screen right and its
// y axis to screen up. The map's +u sector (θ ≈ 0) therefore lands on the side of the light's
// spot toward which L_x points, +v (θ ≈ 90°) toward L_y, and so on, around wherever the light's
// projection is; for a light tilted right L_x = (cos t, 0, -sin t), for a light tilted up
// L_y = (0, cos t, -sin t).
TEST(LitSphereRender, ThetaSectorsLandAroundTheLightInLightSpaceDirections) {
  const glm::vec4 kRight(1, 0, 0, 1), kUp(0, 1, 0, 1), kLeft(0, 0, 1, 1), kDown(1, 1, 0, 1);
  const std::string map = WriteMap("quadrants", 128, [&](float u, float v) {
    const float theta = std::atan2(v, u) * 180.0f / kPi;
    if (theta >= -45.0f && theta < 45.0f) return kRight;
    if (theta >= 45.0f && theta < 135.0f) return kUp;
    if (theta >= -135.0f && theta < -45.0f) return kDown;
    return kLeft;
  });
  struct Case {
    const char* name;
    float tilt, azimuth;
    glm::vec3 L, x, y;  // the expected light frame
  };
  const float t = glm::radians(30.0f);
  const Case cases[] = {
      {"light on the view axis", 0.0f, 0.0f, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
      {"light tilted right",
       30.0f,
       0.0f,
       {std::sin(t), 0, std::cos(t)},
       {std::cos(t), 0, -std::sin(t)},
       {0, 1, 0}},
      {"light tilted up",
       30.0f,
       90.0f,
       {0, std::sin(t), std::cos(t)},
       {1, 0, 0},
       {0, std::cos(t), -std::sin(t)}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    RenderResult img = RenderStage(
        SphereStage(Light("Key", c.tilt, c.azimuth),
                    Asset("diffuseMap", map) + "    token inputs:specularModel = \"none\"\n"),
        96, true);
    // Probe normals 40° from L toward ±L_x, ±L_y: r = 0.22, θ = 0°, 90°, 180°, 270°.
    const float b = glm::radians(40.0f);
    const std::pair<glm::vec3, glm::vec4> probes[] = {
        {c.x, kRight}, {c.y, kUp}, {-c.x, kLeft}, {-c.y, kDown}};
    for (const auto& [axis, color] : probes) {
      float d = 0;
      const glm::ivec2 p = PixelFacing(img, std::cos(b) * c.L + std::sin(b) * axis, &d);
      ASSERT_GT(d, 0.99f);
      EXPECT_LT(glm::length(Rgb(img, p.x, p.y) - glm::vec3(color)), 0.05f)
          << "pixel " << p.x << "," << p.y << " for sector " << color.x << color.y << color.z;
    }
  }
}

// 2b. inputs:orientation:roll sets the light view by hand (§6.5.4): the frame of test 2 turned
// about L by the roll, L_x toward L_y, so the map's sectors turn around the light's spot.
TEST(LitSphereRender, OrientationRollTurnsTheLightViewAboutTheLight) {
  const glm::vec4 kRight(1, 0, 0, 1), kUp(0, 1, 0, 1), kLeft(0, 0, 1, 1), kDown(1, 1, 0, 1);
  const std::string map = WriteMap("quadrants_roll", 128, [&](float u, float v) {
    const float theta = std::atan2(v, u) * 180.0f / kPi;
    if (theta >= -45.0f && theta < 45.0f) return kRight;
    if (theta >= 45.0f && theta < 135.0f) return kUp;
    if (theta >= -135.0f && theta < -45.0f) return kDown;
    return kLeft;
  });
  const float t = glm::radians(30.0f);
  struct Case {
    float tilt, roll;
    glm::vec3 L, x, y;  // the unrolled light frame (test 2)
  };
  const Case cases[] = {
      {0.0f, 90.0f, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
      {30.0f, 30.0f, {std::sin(t), 0, std::cos(t)}, {std::cos(t), 0, -std::sin(t)}, {0, 1, 0}},
      {30.0f, -60.0f, {std::sin(t), 0, std::cos(t)}, {std::cos(t), 0, -std::sin(t)}, {0, 1, 0}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE("tilt " + std::to_string(c.tilt) + ", roll " + std::to_string(c.roll));
    std::ostringstream roll;
    roll << "    float inputs:orientation:roll = " << c.roll << "\n";
    RenderResult img = RenderStage(
        SphereStage(Light("Key", c.tilt, 0.0f), Asset("diffuseMap", map) + roll.str() +
                                                    "    token inputs:specularModel = \"none\"\n"),
        96, true);
    const float r = glm::radians(c.roll);
    const glm::vec3 x = std::cos(r) * c.x + std::sin(r) * c.y;
    const glm::vec3 y = std::cos(r) * c.y - std::sin(r) * c.x;
    const float b = glm::radians(40.0f);
    const std::pair<glm::vec3, glm::vec4> probes[] = {
        {x, kRight}, {y, kUp}, {-x, kLeft}, {-y, kDown}};
    for (const auto& [axis, color] : probes) {
      float d = 0;
      const glm::ivec2 p = PixelFacing(img, std::cos(b) * c.L + std::sin(b) * axis, &d);
      ASSERT_GT(d, 0.99f);
      EXPECT_LT(glm::length(Rgb(img, p.x, p.y) - glm::vec3(color)), 0.05f)
          << "pixel " << p.x << "," << p.y << " for sector " << color.x << color.y << color.z;
    }
  }
}

// 3. The highlight transforms (Eq. 6.6 - 6.8) on a specular map that is a small bright disk
// (radius 0.12 in map units). The light is on the view axis, so the Blinn half vector is V and the
// light frame is the camera's: a pixel at screen (x, y) on the unit sphere has the map point
// uv = (acos(N_z) / π) (x, y) / |(x, y)|. It is lit where A(uv) = S⁻¹ R(-φ) (uv - (α, β)) falls
// in the disk: the disk stretched by (γ, δ), turned by φ counter-clockwise (map up = screen up)
// and moved by (α, β). That set is predicted per pixel here and compared with the render.
TEST(LitSphereRender, HighlightTransformMovesTurnsAndStretchesTheHighlight) {
  constexpr int kRes = 128;
  constexpr float kDisk = 0.12f;
  const std::string diffuse =
      WriteMap("gray", 16, [](float, float) { return glm::vec4(0.1f, 0.1f, 0.1f, 1.0f); });
  const std::string disk = WriteMap("disk", 128, [](float u, float v) {
    return Radius(u, v) < kDisk ? glm::vec4(1.0f) : glm::vec4(0.0f);
  });
  struct Transform {
    glm::vec2 translate{0.0f};
    float rotate = 0.0f;
    glm::vec2 scale{1.0f};
  };
  auto render = [&](const Transform& t) {
    std::ostringstream in;
    in << "    float2 inputs:highlight:translate = (" << t.translate.x << ", " << t.translate.y
       << ")\n    float inputs:highlight:rotate = " << t.rotate
       << "\n    float2 inputs:highlight:scale = (" << t.scale.x << ", " << t.scale.y << ")\n";
    RenderResult img =
        RenderStage(SphereStage(Light("Key", 0.0f), Asset("diffuseMap", diffuse) +
                                                        Asset("specularMap", disk) + in.str()),
                    kRes);
    return Measure(img, [&](int x, int y) { return Covered(img, x, y) && Luma(img, x, y) > 0.5f; });
  };
  auto predict = [&](const Transform& t) {
    RenderResult frame;
    frame.width = frame.height = kRes;
    return Measure(frame, [&](int x, int y) {
      const glm::vec2 p = Screen(frame, x, y);
      const float rho = glm::length(p);
      if (rho >= 1.0f) return false;
      const glm::vec2 uv =
          rho > 0.0f ? std::acos(std::sqrt(1.0f - rho * rho)) / kPi * p / rho : glm::vec2(0.0f);
      const glm::vec2 d = uv - t.translate;
      const float c = std::cos(glm::radians(t.rotate)), s = std::sin(glm::radians(t.rotate));
      const glm::vec2 q(c * d.x + s * d.y, -s * d.x + c * d.y);
      return glm::length(q / t.scale) < kDisk;
    });
  };
  auto axis180 = [](float a) { return a < -45.0f ? a + 180.0f : a; };
  const Transform cases[] = {
      {},                              // centered, round
      {{0.3f, 0.0f}, 0.0f, {1, 1}},    // to the right
      {{0.0f, -0.25f}, 0.0f, {1, 1}},  // down
      {{0, 0}, 0.0f, {2.5f, 1}},       // stretched along u
      {{0, 0}, 45.0f, {2.5f, 1}},      // ... and turned
      {{0, 0}, 90.0f, {2.5f, 1}},
      {{0.2f, 0.1f}, 30.0f, {1.5f, 0.6f}},  // everything at once
      {{0, 0}, 0.0f, {0.5f, 0.5f}},         // a quarter of the area
  };
  std::vector<Blob> seen;
  for (const Transform& t : cases) {
    SCOPED_TRACE("translate " + std::to_string(t.translate.x) + "," +
                 std::to_string(t.translate.y) + " rotate " + std::to_string(t.rotate) + " scale " +
                 std::to_string(t.scale.x) + "," + std::to_string(t.scale.y));
    const Blob got = render(t), want = predict(t);
    ASSERT_GT(want.count, 10);
    EXPECT_NEAR(got.count, want.count, 0.1 * want.count + 4);
    EXPECT_NEAR(got.centroid.x, want.centroid.x, 0.02f);
    EXPECT_NEAR(got.centroid.y, want.centroid.y, 0.02f);
    EXPECT_NEAR(got.major / got.minor, want.major / want.minor, 0.15f * want.major / want.minor);
    if (want.major / want.minor > 1.5f) {
      EXPECT_NEAR(axis180(got.axisDegrees), axis180(want.axisDegrees), 4.0f);
    }
    seen.push_back(got);
  }
  // What the parameters say, in image terms.
  EXPECT_LT(glm::length(seen[0].centroid), 0.02f);
  EXPECT_GT(seen[1].centroid.x, 0.6f);
  EXPECT_LT(seen[2].centroid.y, -0.5f);
  EXPECT_GT(seen[3].major / seen[3].minor, 2.0f);
  EXPECT_NEAR(axis180(seen[3].axisDegrees), 0.0f, 4.0f);
  EXPECT_NEAR(axis180(seen[4].axisDegrees), 45.0f, 5.0f);
  EXPECT_NEAR(axis180(seen[5].axisDegrees), 90.0f, 5.0f);
  EXPECT_NEAR(float(seen[7].count) / seen[0].count, 0.25f, 0.1f);
}

// 4. Rim lighting (Eq. 6.10, measured from the silhouette) brightens only where N·V < sin η.
TEST(LitSphereRender, RimLightChangesOnlyPixelsNearTheSilhouette) {
  constexpr int kRes = 128;
  const std::string light = Light("Key", 40.0f, 30.0f);
  const std::string base =
      Asset("diffuseMap", RadialMap()) + "    token inputs:specularModel = \"none\"\n";
  const RenderResult plain = RenderStage(SphereStage(light, base), kRes, true);
  const RenderResult rim = RenderStage(
      SphereStage(light,
                  base + "    float inputs:rim:strength = 0.8\n    float inputs:rim:size = 25\n"),
      kRes, true);
  const float bound = std::sin(glm::radians(25.0f)) + 0.01f;
  const glm::vec3 V(0, 0, 1);
  int differing = 0, nearSilhouette = 0, nearSilhouetteDiffering = 0;
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      if (!Covered(plain, x, y)) {
        EXPECT_FALSE(Covered(rim, x, y));
        continue;
      }
      const float nv = glm::dot(NormalAt(plain, x, y), V);
      const bool differs = glm::length(Rgb(rim, x, y) - Rgb(plain, x, y)) > 1e-4f;
      if (differs) {
        ++differing;
        EXPECT_LT(nv, bound) << "pixel " << x << "," << y << " changed by the rim at N·V " << nv;
      }
      if (nv < 0.15f) {
        ++nearSilhouette;
        if (glm::length(Rgb(rim, x, y) - Rgb(plain, x, y)) > 0.02f &&
            Luma(rim, x, y) > Luma(plain, x, y))
          ++nearSilhouetteDiffering;
      }
    }
  EXPECT_GT(differing, 100);
  ASSERT_GT(nearSilhouette, 50);
  // μ > 0 brightens (h > 0 moves r toward the map's center) every pixel at the silhouette.
  EXPECT_GE(nearSilhouetteDiffering, int(0.95 * nearSilhouette));
}

// A 2 × 2 panel in the z = 0 plane facing the camera, st = (0..1, 0..1), its x range moved by
// `shift` at frame 2 (a deforming mesh: the points are time-sampled).
std::string Panel(double shift) {
  auto points = [](double dx) {
    std::ostringstream s;
    s << "[(" << -1 + dx << ", -1, 0), (" << 1 + dx << ", -1, 0), (" << 1 + dx << ", 1, 0), ("
      << -1 + dx << ", 1, 0)]";
    return s.str();
  };
  return "def Mesh \"Panel\" {\n"
         "  uniform token subdivisionScheme = \"none\"\n"
         "  int[] faceVertexCounts = [4]\n"
         "  int[] faceVertexIndices = [0, 1, 2, 3]\n"
         "  point3f[] points.timeSamples = { 1: " +
         points(0) + ", 2: " + points(shift) +
         " }\n"
         "  normal3f[] normals = [(0, 0, 1), (0, 0, 1), (0, 0, 1), (0, 0, 1)] (interpolation = "
         "\"vertex\")\n"
         "  texCoord2f[] primvars:st = [(0, 0), (1, 0), (1, 1), (0, 1)] (interpolation = "
         "\"vertex\")\n"
         "  rel material:binding = </World/Looks/Ls>\n"
         "}\n";
}

// 5. Shading strokes are read through st, so they stick to the surface: the stroke-induced
// difference pattern moves with the panel.
TEST(LitSphereRender, StrokesFollowTheSurface) {
  constexpr int kRes = 96;
  constexpr double kShift = 0.5;                            // scene units
  const int shiftPixels = int(kShift * kRes / kViewWidth);  // 20 px
  // Slanted stripes (so a horizontal move is not a period of the pattern by accident).
  const std::string stroke = WriteMap("stroke", 64, [](float u, float v) {
    const float g = 0.5f + 0.4f * std::sin(2.0f * kPi * (1.5f * u + 0.5f * v));
    return glm::vec4(g, g, g, 1.0f);
  });
  const std::string light = Light("Key", 60.0f);  // r = 1/3 on the panel: h moves r both ways
  const std::string base =
      Asset("diffuseMap", RadialMap()) + "    token inputs:specularModel = \"none\"\n";
  const std::string withStroke =
      base + Asset("stroke:file", stroke) + "    float inputs:stroke:strength = 0.6\n";
  Diagnostics diag;
  auto plainStage =
      StageRender::FromText(Stage(Panel(kShift), light, LitSphereMaterial("Ls", base), 2), diag);
  auto strokeStage = StageRender::FromText(
      Stage(Panel(kShift), light, LitSphereMaterial("Ls", withStroke), 2), diag);
  ASSERT_TRUE(plainStage && strokeStage) << Messages(diag);
  RenderResult d[2], p[2];
  for (int f = 0; f < 2; ++f) {
    p[f] = RenderStage("", kRes, false, 1.0 + f, plainStage.get());
    d[f] = RenderStage("", kRes, false, 1.0 + f, strokeStage.get());
  }
  auto diff = [&](int f, int x, int y) { return Luma(d[f], x, y) - Luma(p[f], x, y); };
  int compared = 0, mismatched = 0, strong = 0, staticMismatch = 0;
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x + shiftPixels < kRes; ++x) {
      if (!Covered(d[0], x, y) || !Covered(d[1], x + shiftPixels, y)) continue;
      // Skip the panel's edge pixels (partial coverage differs with the sub-pixel position).
      if (!Covered(d[0], std::max(x - 1, 0), y) || !Covered(d[0], std::min(x + 1, kRes - 1), y))
        continue;
      ++compared;
      const float a = diff(0, x, y), b = diff(1, x + shiftPixels, y);
      if (std::abs(a) > 0.05f) ++strong;
      if (std::abs(a - b) > 0.02f) ++mismatched;
      if (Covered(d[1], x, y) && std::abs(a - diff(1, x, y)) > 0.05f) ++staticMismatch;
    }
  ASSERT_GT(compared, 1000);
  EXPECT_GT(strong, compared / 3) << "the strokes barely change the shading";
  EXPECT_LE(mismatched, compared / 100) << "the stroke pattern did not move with the panel";
  EXPECT_GT(staticMismatch, compared / 4) << "the stroke pattern stayed fixed on screen";
}

// 5b. inputs:stroke:primvar names the UV set the strokes are read with: on a panel whose st1 is
// st mirrored, strokes read through st1 are the strokes of a panel whose st is mirrored.
TEST(LitSphereRender, StrokesAreReadThroughTheNamedUvSet) {
  constexpr int kRes = 96;
  const std::string stroke = WriteMap("stroke_uvset", 64, [](float u, float v) {
    const float g = 0.5f + 0.4f * std::sin(2.0f * kPi * (1.5f * u + 0.5f * v));
    return glm::vec4(g, g, g, 1.0f);
  });
  const std::string plain = "[(0, 0), (1, 0), (1, 1), (0, 1)]";
  const std::string mirrored = "[(1, 0), (0, 0), (0, 1), (1, 1)]";
  auto panel = [](const std::string& st, const std::string& st1) {
    return "def Mesh \"Panel\" {\n"
           "  uniform token subdivisionScheme = \"none\"\n"
           "  int[] faceVertexCounts = [4]\n  int[] faceVertexIndices = [0, 1, 2, 3]\n"
           "  point3f[] points = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]\n"
           "  normal3f[] normals = [(0, 0, 1), (0, 0, 1), (0, 0, 1), (0, 0, 1)] "
           "(interpolation = \"vertex\")\n"
           "  texCoord2f[] primvars:st = " +
           st + " (interpolation = \"vertex\")\n" + "  texCoord2f[] primvars:st1 = " + st1 +
           " (interpolation = \"vertex\")\n" + "  rel material:binding = </World/Looks/Ls>\n}\n";
  };
  auto material = [&](const std::string& uvSet) {
    return LitSphereMaterial(
        "Ls", Asset("diffuseMap", RadialMap()) + "    token inputs:specularModel = \"none\"\n" +
                  Asset("stroke:file", stroke) + "    float inputs:stroke:strength = 0.6\n" +
                  "    token inputs:stroke:primvar = \"" + uvSet + "\"\n");
  };
  const std::string light = Light("Key", 60.0f);
  const RenderResult throughSt1 =
      RenderStage(Stage(panel(plain, mirrored), light, material("st1")), kRes);
  const RenderResult mirroredSt =
      RenderStage(Stage(panel(mirrored, plain), light, material("st")), kRes);
  const RenderResult plainSt =
      RenderStage(Stage(panel(plain, mirrored), light, material("st")), kRes);
  EXPECT_LE(MaxDifference(throughSt1, mirroredSt), 1e-5f)
      << "the strokes were not read through st1";
  EXPECT_GT(MaxDifference(throughSt1, plainSt), 0.1f) << "mirroring the strokes changes nothing";
}

// 6. Continuity through the hard cases L = V and L = -V (thesis 6.5.4): a 1° light step changes
// each pixel by a bounded amount, with no NaN and no flip of the light frame. The map is smooth
// in (u, v) and constant on its rim (r = 1 is one point of the sphere: N = -L), the highlight a
// soft blob, so any jump comes from the frame. Sweeps: about the camera's up axis through V and
// through -V (where the half turn about Vy continues the frame), and about the right axis close
// past -V (exactly -V on that path is the one direction where the frame is chosen, documented in
// hdsLightViewFrame).
TEST(LitSphereRender, LightSweepThroughViewAndOppositeIsContinuous) {
  constexpr int kRes = 64;
  const std::string diffuse = WriteMap("smooth", 64, [](float u, float v) {
    const float w = std::clamp(1.0f - Radius(u, v), 0.0f, 1.0f);
    const glm::vec3 c = glm::mix(glm::vec3(0.1f, 0.05f, 0.2f),
                                 glm::vec3(0.5f + 0.5f * u, 0.5f + 0.5f * v, 0.6f), w);
    return glm::vec4(c, 1.0f);
  });
  const std::string blob = WriteMap("blob", 64, [](float u, float v) {
    const float a = std::exp(-(u * u + v * v) / (2 * 0.15f * 0.15f));
    return glm::vec4(a, a, a, a);
  });
  const std::string material = Asset("diffuseMap", diffuse) + Asset("specularMap", blob);
  // 1° of light moves N_l by 1°: uv by 1/180 map units, a few hundredths of color at most.
  constexpr float kStepBound = 0.06f;
  struct Sweep {
    const char* op;
    double from;
    int steps;
  };
  for (const Sweep& s : {Sweep{"rotateY", -5.0, 10}, Sweep{"rotateY", 175.0, 10},
                         Sweep{"rotateX", 175.5, 9}, Sweep{"rotateX", -4.5, 9}}) {
    RenderResult prev;
    for (int i = 0; i <= s.steps; ++i) {
      const double deg = s.from + i;
      SCOPED_TRACE(std::string(s.op) + " " + std::to_string(deg));
      RenderResult img = RenderStage(SphereStage(SweepLight(s.op, deg), material), kRes, true);
      float worst = 0.0f;
      glm::ivec2 at(0);
      for (int y = 0; y < kRes; ++y)
        for (int x = 0; x < kRes; ++x) {
          const glm::vec3 c = Rgb(img, x, y);
          ASSERT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z))
              << x << "," << y;
          if (prev.color.empty() || !Covered(img, x, y)) continue;
          if (glm::dot(NormalAt(img, x, y), glm::vec3(0, 0, 1)) < 0.1f) continue;  // silhouette
          const float d = glm::length(c - Rgb(prev, x, y));
          if (d > worst) worst = d, at = glm::ivec2(x, y);
        }
      EXPECT_LE(worst, kStepBound) << "at pixel " << at.x << "," << at.y;
      prev = std::move(img);
    }
  }
}

std::vector<sl::ShadingLight> ShadingLights(StageRender& stage) {
  std::vector<sl::ShadingLight> lights;
  for (const auto& [path, light] : stage.index().lights())
    lights.push_back(ToShadingLight(light.data()));
  return lights;
}

// 7. The GPU pass equals the CPU reference ShadeLitSpherePixel evaluated from the rendered
// normal and position AOVs, for each orientation and specular model, with rim, highlight
// transforms and two lights (one a colored sphere light with straight lighting authored).
TEST(LitSphereRender, GpuMatchesCpuReferenceAtSamplePixels) {
  constexpr int kRes = 96;
  const std::string diffusePath = HDS_SOURCE_DIR "/stages/maps/litsphere_illustrative.png";
  const std::string specularPath =
      HDS_SOURCE_DIR "/stages/maps/litsphere_illustrative_specular.png";
  Diagnostics diag;
  std::optional<Texture> diffuse = Texture::Load(diffusePath, TextureRole::Color, diag);
  std::optional<Texture> specular = Texture::Load(specularPath, TextureRole::Color, diag);
  ASSERT_TRUE(diffuse && specular) << Messages(diag);
  const std::string lights =
      Light("Key", 35.0f, 120.0f) +
      "def SphereLight \"Fill\" (\n  prepend apiSchemas = [\"StylizedStraightLightAPI\"]\n) {\n"
      "  float inputs:intensity = 0.7\n  color3f inputs:color = (1, 0.6, 0.4)\n"
      "  float stylized:straight:amount = 0.8\n"
      "  double3 xformOp:translate = (3, -1, 2)\n  uniform token[] xformOpOrder = "
      "[\"xformOp:translate\"]\n}\n";
  for (const char* variant : {"light blinn", "light phong", "view blinn", "tangent blinn"}) {
    SCOPED_TRACE(variant);
    const std::string orientation = std::string(variant).substr(0, std::string(variant).find(' '));
    const std::string model = std::string(variant).substr(orientation.size() + 1);
    const std::string inputs =
        Asset("diffuseMap", diffusePath) + Asset("specularMap", specularPath) +
        "    token inputs:orientation = \"" + orientation +
        "\"\n"
        "    token inputs:specularModel = \"" +
        model +
        "\"\n"
        "    float2 inputs:highlight:translate = (0.1, -0.05)\n"
        "    float inputs:highlight:rotate = 30\n"
        "    float2 inputs:highlight:scale = (1.5, 0.8)\n"
        "    float inputs:rim:strength = 0.5\n    float inputs:rim:size = 30\n"
        "    float inputs:orientation:roll = 25\n";
    // The tangent orientation reads dPdu: a sphere with st (u around, v up) gives it.
    std::ostringstream st;
    st << "  texCoord2f[] primvars:st = [";
    for (int j = 0; j <= 48; ++j)
      for (int i = 0; i <= 96; ++i)
        st << (i || j ? ", " : "") << "(" << i / 96.0 << ", " << 1.0 - j / 48.0 << ")";
    st << "] (interpolation = \"vertex\")\n";
    const std::string usda =
        Stage(UvSphereMesh("Ball", 96, 48, 1.0,
                           "  rel material:binding = </World/Looks/Ls>\n" + st.str()),
              lights, LitSphereMaterial("Ls", inputs));
    auto stage = StageRender::FromText(usda, diag);
    ASSERT_TRUE(stage) << Messages(diag);
    RenderResult img = RenderStage("", kRes, true, 1.0, stage.get());
    const std::vector<sl::ShadingLight> shadingLights = ShadingLights(*stage);
    ASSERT_EQ(shadingLights.size(), 2u);
    const MaterialPrim& prim = *stage->index().materials().at("/World/Looks/Ls");
    const sl::LitSphereParams params = ToShaderParams(prim.material().litSphere);
    LitSphereTextures textures;
    textures.diffuseMap = &*diffuse;
    textures.specularMap = &*specular;
    int samples = 0, outside = 0;
    float worst = 0.0f;
    for (int y = 2; y < kRes; y += 3)
      for (int x = 2; x < kRes; x += 3) {
        if (!Covered(img, x, y)) continue;
        PixelInputs in;
        in.P = PositionAt(img, x, y);
        in.N = glm::normalize(NormalAt(img, x, y));
        in.V = glm::vec3(0, 0, 1);  // orthographic
        if (orientation == "tangent") {
          // dPdu of the sphere (u = azimuth around +Y), the surface tangent along increasing s.
          const glm::vec3 t(-in.N.z, 0.0f, in.N.x);
          if (glm::length(t) < 0.2f)
            continue;  // near the poles the GPU's screen-space dPdu is loose
          in.tangent = glm::normalize(t);
          in.bitangent = glm::normalize(glm::cross(in.N, in.tangent));
        }
        // The GPU's dPdu is the flat triangle's (screen derivatives of P and st), within
        // ±2° of the sphere's smooth tangent at this tessellation: the reference is taken at
        // the closest of the tangents turned about N across that range.
        float e = 1e9f;
        const int turns = orientation == "tangent" ? 10 : 0;
        const glm::vec3 T0 = in.tangent;
        for (int k = -turns; k <= turns; ++k) {
          const float a = glm::radians(0.2f * k);
          in.tangent = std::cos(a) * T0 + std::sin(a) * glm::cross(in.N, T0);
          in.bitangent = glm::normalize(glm::cross(in.N, in.tangent));
          const glm::vec3 cpu =
              ShadeLitSpherePixel(params, in, CameraFrame{}, shadingLights, textures);
          e = std::min(e, glm::length(cpu - Rgb(img, x, y)));
        }
        ++samples;
        worst = std::max(worst, e);
        if (e > 0.02f) ++outside;
      }
    ASSERT_GT(samples, 300);
    // Stepped tones: a pixel on a tone boundary may land on either side (float rounding).
    EXPECT_LE(outside, samples / 50) << "worst " << worst;
  }
}

// 8. Several lights: one light is exactly the single-light model (the layer, unnormalized);
// a copy of the same light leaves the blend unchanged (weights normalize); a second, colored
// light elsewhere tints the side facing it more than the side facing the first.
TEST(LitSphereRender, LightBlendReducesToOneLightAndMixesASecond) {
  constexpr int kRes = 96;
  const std::string material =
      Asset("diffuseMap", RadialMap()) + "    token inputs:specularModel = \"none\"\n";
  const std::string key = Light("Key", 40.0f, 0.0f);
  const RenderResult one = RenderStage(SphereStage(key, material), kRes, true);
  // One white light of intensity 1: the map exactly; facing it, the map's center (white).
  float d = 0;
  glm::ivec2 facing = PixelFacing(one, Dir(40.0f, 0.0f), &d);
  ASSERT_GT(d, 0.999f);
  EXPECT_NEAR(Luma(one, facing.x, facing.y), 1.0f, 0.03f);
  // At N ⟂ L, r = 1/2: the map's gray 1/2.
  glm::ivec2 side = PixelFacing(
      one, glm::vec3(-std::cos(glm::radians(40.0f)), 0.0f, std::sin(glm::radians(40.0f))), &d);
  EXPECT_NEAR(Luma(one, side.x, side.y), 0.5f, 0.03f);

  const RenderResult twice =
      RenderStage(SphereStage(key + Light("Copy", 40.0f, 0.0f), material), kRes, true);
  EXPECT_LE(MaxDifference(one, twice), 1e-4f) << "a duplicated light changed the normalized blend";

  const std::string red =
      Light("Red", 50.0f, 180.0f, "  color3f inputs:color = (1, 0, 0)\n");  // from the left
  const RenderResult two = RenderStage(SphereStage(key + red, material), kRes, true);
  EXPECT_GT(MaxDifference(one, two), 0.2f);
  auto redness = [&](const RenderResult& r, glm::ivec2 p) {
    const glm::vec3 c = Rgb(r, p.x, p.y);
    return c.x - 0.5f * (c.y + c.z);
  };
  const glm::ivec2 facingRed = PixelFacing(two, Dir(50.0f, 180.0f));
  const glm::ivec2 facingKey = PixelFacing(two, Dir(40.0f, 0.0f));
  EXPECT_NEAR(redness(one, facingRed), 0.0f, 1e-3f);
  EXPECT_GT(redness(two, facingRed), 0.2f);
  EXPECT_GT(redness(two, facingRed), redness(two, facingKey) + 0.1f);
  // Blended, not summed: nothing exceeds the brightest layer (the map is ≤ 1, radiance 1).
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x)
      EXPECT_LE(std::max({Rgb(two, x, y).x, Rgb(two, x, y).y, Rgb(two, x, y).z}), 1.0f + 1e-3f);
}

}  // namespace
}  // namespace hds::test
