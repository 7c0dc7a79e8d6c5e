// Knobs 5 and 6, key offsets (thesis 7.2 / 7.3, Tables 7.1 and 7.2): how many key-framed
// lighting offsets (chapter 4) it takes to reproduce an animation that straight lighting
// (Eq. 5.3) or an edge offset (Eq. 5.11) draws procedurally. Per vertex, over 48 frames: the
// truth and the original brightness through the shared shading functions with the lights the
// scene delegate reads; at K keys offset = truth - original; in between the renderer's own
// time-sample blend (tools/accuracy/key_offsets.h). The keyed stage is then rendered for the
// 48 frames through the real delegate, and so is the procedural one, for the times.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

#include "schemas/usda_parser.h"
#include "shading/reference_shader.h"
#include "tools/accuracy/accuracy_metrics.h"
#include "tools/accuracy/accuracy_report.h"
#include "tools/accuracy/key_offsets.h"

namespace hds {
namespace {

constexpr int kFirstFrame = 1, kLastFrame = 48;  // the thesis' 48 frames

using Clock = std::chrono::steady_clock;

std::string ErrorText(const Diagnostics& diag) {
  std::string s;
  for (const Diagnostic& d : diag.Errors()) s += (s.empty() ? "" : "; ") + d.Format();
  return s.empty() ? "unknown error" : s;
}

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct Geometry {
  std::vector<glm::vec3> points, normals;
  std::vector<int> counts, indices;
  std::vector<float> edgeDistance;  // object-space distance to the nearest crease (cube only)
};

// A flat nx × ny quad panel in z = 0, normals +Z.
Geometry FlatPanel(int nx, int ny, float width, float height) {
  Geometry g;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      g.points.emplace_back(width * (float(i) / nx - 0.5f), height * (float(j) / ny - 0.5f), 0);
      g.normals.emplace_back(0, 0, 1);
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i;
      g.counts.push_back(4);
      g.indices.insert(g.indices.end(), {a, a + 1, a + nx + 2, a + nx + 1});
    }
  return g;
}

double SegmentDistance(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double t = glm::clamp(glm::dot(p - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(p - (a + t * ab));
}

// The cube [-1, 1]^3 with every face its own n × n grid (vertices split along the 12 edges, so
// each face keeps its flat normal: sharp creases), and per vertex the distance to the nearest
// of the 12 edges.
Geometry FacetedCube(int n) {
  Geometry g;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = -1; side <= 1; side += 2) {
      glm::vec3 normal(0), u(0), v(0);
      normal[axis] = float(side);
      u[(axis + 1) % 3] = 1;
      v[(axis + 2) % 3] = 1;
      if (side < 0) std::swap(u, v);  // counter-clockwise seen from outside
      const int base = int(g.points.size());
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
          g.points.push_back(normal + u * (2.0f * i / n - 1) + v * (2.0f * j / n - 1));
          g.normals.push_back(normal);
        }
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const int a = base + j * (n + 1) + i;
          g.counts.push_back(4);
          g.indices.insert(g.indices.end(), {a, a + 1, a + n + 2, a + n + 1});
        }
    }
  std::vector<std::pair<glm::dvec3, glm::dvec3>> edges;
  for (int axis = 0; axis < 3; ++axis)
    for (int s1 = -1; s1 <= 1; s1 += 2)
      for (int s2 = -1; s2 <= 1; s2 += 2) {
        glm::dvec3 a(0);
        a[(axis + 1) % 3] = s1;
        a[(axis + 2) % 3] = s2;
        glm::dvec3 b = a;
        a[axis] = -1;
        b[axis] = 1;
        edges.emplace_back(a, b);
      }
  for (const glm::vec3& p : g.points) {
    double d = 1e30;
    for (const auto& [a, b] : edges) d = std::min(d, SegmentDistance(glm::dvec3(p), a, b));
    g.edgeDistance.push_back(float(d));
  }
  return g;
}

template <typename T>
std::string Join(const std::vector<T>& v, const std::function<std::string(const T&)>& f) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + f(v[i]);
  return s;
}
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
std::string Vec(const glm::vec3& p) {
  return "(" + Num(p.x) + ", " + Num(p.y) + ", " + Num(p.z) + ")";
}
std::string Floats(const std::vector<float>& v) {
  return "[" + Join<float>(v, [](const float& x) { return Num(x); }) + "]";
}

// `primvars:stylized:diffuseOffset` key-framed at `keyFrames`, as a USD text attribute.
std::string KeyedOffsetText(const std::vector<double>& keyFrames,
                            const std::vector<std::vector<float>>& offsets) {
  std::string s =
      "        float[] primvars:stylized:diffuseOffset (interpolation = \"vertex\")\n"
      "        float[] primvars:stylized:diffuseOffset.timeSamples = {\n";
  for (size_t k = 0; k < keyFrames.size(); ++k)
    s += "            " + Num(keyFrames[k]) + ": " + Floats(offsets[k]) + ",\n";
  return s + "        }\n";
}

struct CaseStage {
  Geometry geometry;
  std::string meshXform;     // xformOp lines of the mesh
  std::string light;         // the light prim (path /World/Key), straight α given by %ALPHA%
  std::string camera;        // the camera prim (path /World/Camera)
  std::string shaderInputs;  // StylizedToon inputs (ramp; edge inputs for the procedural stage)
};

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::string StageText(const CaseStage& c, const std::string& alpha, const std::string& inputs,
                      const std::string& meshExtra, glm::ivec2 resolution) {
  const Geometry& g = c.geometry;
  std::ostringstream s;
  s << "#usda 1.0\n(\n    defaultPrim = \"World\"\n    metersPerUnit = 1\n    upAxis = \"Y\"\n"
    << "    startTimeCode = " << kFirstFrame << "\n    endTimeCode = " << kLastFrame
    << "\n    timeCodesPerSecond = 24\n    framesPerSecond = 24\n)\n\n"
    << "def Xform \"World\"\n{\n    def Mesh \"Model\"\n    {\n"
    << "        uniform token subdivisionScheme = \"none\"\n"
    << "        int[] faceVertexCounts = ["
    << Join<int>(g.counts, [](const int& i) { return std::to_string(i); }) << "]\n"
    << "        int[] faceVertexIndices = ["
    << Join<int>(g.indices, [](const int& i) { return std::to_string(i); }) << "]\n"
    << "        point3f[] points = [" << Join<glm::vec3>(g.points, Vec) << "]\n"
    << "        normal3f[] normals = [" << Join<glm::vec3>(g.normals, Vec)
    << "] (interpolation = \"vertex\")\n"
    << c.meshXform << meshExtra << "        rel material:binding = </World/Looks/Toon>\n    }\n\n"
    << "    def Scope \"Looks\"\n    {\n        def Material \"Toon\"\n        {\n"
    << "            token outputs:surface.connect = </World/Looks/Toon/Shader.outputs:surface>\n"
    << "            def Shader \"Shader\"\n            {\n"
    << "                uniform token info:id = \"StylizedToon\"\n"
    << inputs << "                token outputs:surface\n            }\n        }\n    }\n\n"
    << Replace(c.light, "%ALPHA%", alpha) << c.camera << "}\n\n"
    << "def Scope \"Render\"\n{\n    def RenderSettings \"Settings\"\n    {\n"
    << "        rel camera = </World/Camera>\n        uniform int2 resolution = (" << resolution.x
    << ", " << resolution.y << ")\n        int stylized:subdivisionLevel = 0\n"
    << "        float stylized:edge:depthThreshold = 0.05\n"
    << "        float stylized:edge:normalThreshold = 30\n    }\n}\n";
  return s.str();
}

// A stage from text, rendered frame after frame at changing times.
struct Sequence {
  std::unique_ptr<RenderSession> session;
  SceneDelegate* scene = nullptr;  // the session's
  RenderIndex* index = nullptr;    // the session's

  static std::unique_ptr<Sequence> FromText(const std::string& text, RenderDelegate& delegate,
                                            std::string* error) {
    Diagnostics diag;
    std::shared_ptr<Layer> layer = ParseUsda(text, "key_offsets.usda", diag);
    std::shared_ptr<Stage> stage = layer ? Stage::FromLayer(layer, diag) : nullptr;
    if (!stage || diag.HasErrors()) {
      *error = "key offset stage: " + ErrorText(diag);
      return nullptr;
    }
    auto s = std::make_unique<Sequence>();
    s->session = std::make_unique<RenderSession>(stage, delegate);
    s->scene = &s->session->sceneDelegate();
    s->index = &s->session->index();
    return s;
  }

  // Frames first..last after one warm-up frame: *totalMs sums sync + Render per frame (what
  // playing the sequence costs), *syncMs the sync part, *medianMs the median Render call.
  // `afterSync` (optional) sees the synced index before each frame renders.
  bool Play(const RenderRequest& request, double* totalMs, double* syncMs, double* medianMs,
            std::string* error, const std::function<void(double)>& afterSync = nullptr) {
    RenderResult result;
    std::vector<double> renderMs;
    *totalMs = *syncMs = 0;
    for (int f = kFirstFrame - 1; f <= kLastFrame; ++f) {
      const bool warmUp = f < kFirstFrame;
      FrameStats stats;
      stats.frame = warmUp ? kFirstFrame : f;
      const auto start = Clock::now();
      session->Sync(stats.frame, stats);
      const double sync = MsSince(start);
      if (afterSync && !warmUp) afterSync(stats.frame);
      const auto renderStart = Clock::now();
      if (!session->Draw(request, stats, &result)) {
        *error = "render failed: " + ErrorText(session->diagnostics());
        return false;
      }
      const double render = MsSince(renderStart);
      if (warmUp) continue;
      *totalMs += sync + render;
      *syncMs += sync;
      renderMs.push_back(render);
    }
    *medianMs = Median(renderMs);
    return true;
  }
};

// World-space positions and unit normals of the model at the scene delegate's time.
void WorldGeometry(SceneDelegate& scene, const Geometry& g, std::vector<glm::vec3>* P,
                   std::vector<glm::vec3>* N) {
  const glm::mat4 m(scene.GetTransform("/World/Model"));
  const glm::mat3 n = glm::transpose(glm::inverse(glm::mat3(m)));
  P->resize(g.points.size());
  N->resize(g.points.size());
  for (size_t v = 0; v < g.points.size(); ++v) {
    (*P)[v] = glm::vec3(m * glm::vec4(g.points[v], 1.0f));
    (*N)[v] = glm::normalize(n * g.normals[v]);
  }
}

struct CaseSpec {
  std::string id, title, reference;
  CaseStage stage;
  std::string plainInputs;       // shader inputs of the keyed (approximating) stage
  std::string proceduralInputs;  // shader inputs of the procedural (truth) stage
  std::string keyedAlpha;        // straight α of the keyed stage's light
  std::map<int, double> thesis;  // K -> the thesis' max error
  std::vector<std::string> notes;
  // truth and original brightness per vertex at the procedural scene's current time.
  std::function<void(Sequence&, std::vector<float>*, std::vector<float>*)> evaluate;
};

bool RunCase(RenderDelegate& delegate, const AccuracyOptions& options, const CaseSpec& spec,
             KnobTable* table, std::string* error) {
  auto procedural = Sequence::FromText(
      StageText(spec.stage, "1", spec.proceduralInputs, "", options.resolution), delegate, error);
  if (!procedural) return false;
  std::vector<double> frames;
  FrameBrightness truth, original;
  for (int f = kFirstFrame; f <= kLastFrame; ++f) {
    frames.push_back(f);
    procedural->scene->SetTime(f);
    truth.emplace_back();
    original.emplace_back();
    spec.evaluate(*procedural, &truth.back(), &original.back());
  }
  RenderRequest request;
  request.relight = false;  // every frame measured is drawn
  request.resolution = options.resolution;
  request.supersample = 1;

  table->id = spec.id;
  table->title = spec.title;
  table->stage = "generated in tools/accuracy/accuracy_key_offsets.cpp (" +
                 std::to_string(spec.stage.geometry.points.size()) + " vertices, frames " +
                 std::to_string(kFirstFrame) + "-" + std::to_string(kLastFrame) + ")";
  table->reference = spec.reference;
  table->columns = {"keys",
                    "max_error",
                    "mean_error",
                    "thesis_max_error",
                    "worst_frame",
                    "in_between",
                    "max_at_keys",
                    "author_ms",
                    "offset_kb",
                    "sequence_ms",
                    "sync_ms",
                    "ms_frame",
                    "procedural_sequence_ms",
                    "procedural_ms_frame",
                    "delegate_blend_diff"};
  table->timeColumn = "keys";  // the cost that matters: each key is one paint session
  table->errorColumn = "max_error";
  table->notes = spec.notes;
  table->defaultRow = -1;  // no default: the number of keys is the artist's choice

  const std::vector<int> keyCounts =
      options.quick ? std::vector<int>{5, 40} : std::vector<int>{5, 10, 20, 40};
  for (int K : keyCounts) {
    const std::vector<double> keyFrames = EvenKeyFrames(kFirstFrame, kLastFrame, K);
    // Authoring: what each key's painting produces, truth - original at that frame.
    const auto authorStart = Clock::now();
    std::vector<std::vector<float>> offsets;
    for (double key : keyFrames) {
      procedural->scene->SetTime(key);
      std::vector<float> t, o;
      spec.evaluate(*procedural, &t, &o);
      for (size_t v = 0; v < t.size(); ++v) t[v] -= o[v];
      offsets.push_back(std::move(t));
    }
    const double authorMs = MsSince(authorStart);
    const KeyOffsetError e = KeyOffsetApproximationError(frames, truth, original, keyFrames);

    auto keyed =
        Sequence::FromText(StageText(spec.stage, spec.keyedAlpha, spec.plainInputs,
                                     KeyedOffsetText(keyFrames, offsets), options.resolution),
                           delegate, error);
    if (!keyed) return false;
    // What the synced mesh hands the GPU each frame (per draw vertex, scheme none: draw vertex
    // -> coarse vertex) against the blend the error was measured with.
    const Attribute blend = KeyOffsetAttribute(keyFrames, offsets);
    double delegateDiff = 0;
    auto check = [&](double frame) {
      const MeshPrim& mesh = *keyed->index->meshes().at("/World/Model");
      const std::vector<float>& got = mesh.drawData().attributes[int(DrawAttribute::DiffuseOffset)];
      const std::vector<int>& coarse = mesh.refiner().DrawVertexRefinedVertex();
      const std::vector<float> want = BlendKeyOffsets(blend, frame);
      if (got.size() != coarse.size()) delegateDiff = 1e30;  // offsets missing
      for (size_t d = 0; d < got.size() && d < coarse.size(); ++d)
        delegateDiff = std::max(delegateDiff, double(std::abs(got[d] - want.at(coarse[d]))));
    };
    double sequenceMs = 0, syncMs = 0, medianMs = 0;
    if (!keyed->Play(request, &sequenceMs, &syncMs, &medianMs, error, check)) return false;
    // The procedural stage right after, so both see the same machine load.
    double proceduralMs = 0, proceduralSync = 0, proceduralMedian = 0;
    if (!procedural->Play(request, &proceduralMs, &proceduralSync, &proceduralMedian, error))
      return false;
    table->settings.push_back(std::to_string(keyFrames.size()) + " keys");
    table->values.push_back({double(keyFrames.size()), e.max, e.mean, spec.thesis.at(K),
                             double(e.worstFrame), double(e.inBetweenFrames), e.maxAtKeys, authorMs,
                             double(keyFrames.size() * offsets[0].size() * sizeof(float)) / 1024.0,
                             sequenceMs, syncMs, medianMs, proceduralMs, proceduralMedian,
                             delegateDiff});
  }
  return true;
}

const char* kToonRamp =
    "                color3f[] inputs:diffuseRamp:colors = [(0.0331, 0.0245, 0.0509), (0.233, "
    "0.1473, 0.2633), (0.7106, 0.5382, 0.448), (1, 0.9114, 0.7484)]\n"
    "                float[] inputs:diffuseRamp:positions = [-1, 0.55, 0.8, 0.93]\n"
    "                token inputs:diffuseRamp:interpolation = \"constant\"\n";

std::vector<std::string> CommonNotes() {
  return {
      "keys: K key frames evenly spaced over frames 1-48, both ends included, rounded to whole "
      "frames; offset_k = truth - original at each key (what painting that key would give); "
      "in between the renderer's blend of the key-framed primvars:stylized:diffuseOffset "
      "(Attribute::Get: linear between time samples), added to the original brightness",
      "max_error / mean_error: max and mean |original + blend - truth| over every vertex of "
      "the in-between frames (the frames that are not keys: 48 - K of them); worst_frame holds "
      "the max; max_at_keys: the same at the key frames (0 up to float rounding); "
      "thesis_max_error: the thesis' table for the same K (its own model, light path and "
      "image-space errors: compare the trend, not the values)",
      "author_ms: computing the K key offsets (the stand-in for painting them: each key is one "
      "paint session for an artist); offset_kb: the key offset data (K × vertices × 4 bytes)",
      "sequence_ms: the 48 frames of the keyed stage through the real delegate (sync + "
      "RenderDelegate::Render per frame, after a warm-up frame; sync_ms is the sync part, "
      "where the key blend happens); ms_frame: median Render call; procedural_*: the same for "
      "the procedural stage drawing the truth, played right after each keyed sequence (same "
      "machine load); delegate_blend_diff: max |offset the synced "
      "mesh uploads per draw vertex - measured blend| over the 48 frames (the renderer draws "
      "what was measured)"};
}

}  // namespace

bool SweepKeyOffsetsStraight(RenderDelegate& delegate, const AccuracyOptions& options,
                             KnobTable* table, std::string* error) {
  CaseSpec spec;
  spec.id = "key_offsets_straight";
  spec.title = "Key offsets for straight lighting (Table 7.1)";
  spec.reference =
      "per-vertex straight-lighting brightness L'·N, L' = hdsShadingLightVector "
      "(Eq. 5.3 / 5.6, α = 1) for a moving SphereLight; original L·N (α = 0)";
  spec.stage.geometry = FlatPanel(80, 56, 2.0f, 1.4f);
  // A close point light crossing the panel diagonally in 48 frames, rolled 30° so the
  // straight bands run diagonally (as stages/straight_panel.usda).
  spec.stage.light =
      "    def SphereLight \"Key\" (\n        prepend apiSchemas = [\"StylizedStraightLightAPI\"]\n"
      "    )\n    {\n        float inputs:intensity = 1\n        float inputs:radius = 0.05\n"
      "        float stylized:straight:amount = %ALPHA%\n"
      "        float stylized:straight:r1 = 0.3\n        float stylized:straight:r2 = 0.7\n"
      "        bool stylized:straight:autoOrient = true\n"
      "        double3 xformOp:translate.timeSamples = {\n            1: (-0.8, -0.45, 0.4),\n"
      "            48: (0.8, 0.45, 0.4),\n        }\n        float xformOp:rotateZ = 30\n"
      "        uniform token[] xformOpOrder = [\"xformOp:translate\", \"xformOp:rotateZ\"]\n"
      "    }\n\n";
  spec.stage.camera =
      "    def Camera \"Camera\"\n    {\n        float focalLength = 50\n"
      "        float horizontalAperture = 36\n        float verticalAperture = 20.25\n"
      "        double3 xformOp:translate = (0, 0, 3.6)\n"
      "        uniform token[] xformOpOrder = [\"xformOp:translate\"]\n    }\n";
  spec.plainInputs = spec.proceduralInputs = kToonRamp;
  spec.keyedAlpha = "0";
  spec.thesis = {{5, 0.386}, {10, 0.188}, {20, 0.0679}, {40, 0.0221}};
  spec.notes = CommonNotes();
  spec.notes.push_back(
      "Trend: the difference field truth - original travels with the light, and a linear blend "
      "of two keys errs by about gap² / 8 × its second time derivative, so the error falls with "
      "the widest gap between keys. Keys are whole frames: 20 keys leave gaps of 2-3 frames, 40 "
      "keys gaps of 1-2, so the last doubling gains less than the earlier ones");
  spec.notes.insert(
      spec.notes.begin(),
      "A flat 2 × 1.4 panel (80 × 56 quads, normals +Z) under a SphereLight 0.4 above it that "
      "crosses it diagonally from (-0.8, -0.45) to (0.8, 0.45) over frames 1-48, rolled 30°. "
      "Truth: the straight-lighting brightness (α = 1, autoOrient, r1 0.3, r2 0.7); original: "
      "plain L·N of the same light; the keyed stage renders the original light plus the keyed "
      "offsets, the procedural stage the straight light");
  const Geometry& g = spec.stage.geometry;
  spec.evaluate = [&g](Sequence& s, std::vector<float>* truth, std::vector<float>* original) {
    std::vector<glm::vec3> P, N;
    WorldGeometry(*s.scene, g, &P, &N);
    sl::ShadingLight light = ToShadingLight(s.scene->GetLight("/World/Key"));
    *truth = DiffuseBrightness(P, N, light);
    light.straightAmount = 0.0f;
    *original = DiffuseBrightness(P, N, light);
  };
  return RunCase(delegate, options, spec, table, error);
}

bool SweepKeyOffsetsEdge(RenderDelegate& delegate, const AccuracyOptions& options, KnobTable* table,
                         std::string* error) {
  CaseSpec spec;
  spec.id = "key_offsets_edge";
  spec.title = "Key offsets for edge enhancement (Table 7.2)";
  constexpr float kFieldWidth = 0.5f;  // object units (the cube's side is 2)
  spec.reference =
      "per-vertex straight-lit brightness minus the edge offset o^e(E) (Eq. 5.11) "
      "of the light tone, β^w and β^h key-framed at frames 1, 24, 48; E = "
      "hdsEdgeIntensity(d_E, 0.5) with d_E the object-space distance to the "
      "nearest cube edge";
  spec.stage.geometry = FacetedCube(24);
  spec.stage.meshXform =
      "        float3 xformOp:rotateXYZ = (20, 35, 0)\n"
      "        uniform token[] xformOpOrder = [\"xformOp:rotateXYZ\"]\n";
  spec.stage.light =
      "    def SphereLight \"Key\" (\n        prepend apiSchemas = [\"StylizedStraightLightAPI\"]\n"
      "    )\n    {\n        float inputs:intensity = 1\n        float inputs:radius = 0.1\n"
      "        float stylized:straight:amount = 1\n"
      "        float stylized:straight:r1 = 0.3\n        float stylized:straight:r2 = 0.7\n"
      "        bool stylized:straight:autoOrient = true\n"
      "        double3 xformOp:translate.timeSamples = {\n            1: (-3, 2.5, 3),\n"
      "            48: (2.5, 1.5, 3.5),\n        }\n"
      "        uniform token[] xformOpOrder = [\"xformOp:translate\"]\n    }\n\n";
  spec.stage.camera =
      "    def Camera \"Camera\"\n    {\n        float focalLength = 50\n"
      "        float horizontalAperture = 36\n        float verticalAperture = 20.25\n"
      "        double3 xformOp:translate = (0, 0, 8)\n"
      "        uniform token[] xformOpOrder = [\"xformOp:translate\"]\n    }\n";
  // The edge animation: 3 keys of the light tone's β^w (width) and β^h (height), the other
  // tones without edge offsets; thickness 24 px at 1080 lines for the image-space field.
  const std::string ramp =
      "                color3f[] inputs:diffuseRamp:colors = [(0.0272, 0.0331, 0.0835), "
      "(0.1706, 0.233, 0.477), (0.5705, 0.6739, 0.89)]\n"
      "                float[] inputs:diffuseRamp:positions = [-1, 0, 0.6]\n"
      "                token inputs:diffuseRamp:interpolation = \"constant\"\n";
  spec.plainInputs = ramp;
  spec.proceduralInputs =
      ramp +
      "                float[] inputs:edge:width.timeSamples = {\n"
      "                    1: [0, 0, 0.2],\n                    24: [0, 0, 0.7],\n"
      "                    48: [0, 0, 0.4],\n                }\n"
      "                float[] inputs:edge:height.timeSamples = {\n"
      "                    1: [0, 0, 0.8],\n                    24: [0, 0, 0.1],\n"
      "                    48: [0, 0, 0.5],\n                }\n"
      "                float inputs:edge:thickness = 24\n";
  spec.keyedAlpha = "1";
  spec.thesis = {{5, 0.3743}, {10, 0.1304}, {20, 0.0386}, {40, 0.0104}};
  spec.notes = CommonNotes();
  spec.notes.push_back(
      "Trend: β^w and β^h are linear between their keys 1, 24, 48, so o^e(t) has a corner at "
      "frame 24; an offset blend whose keys straddle frame 24 cuts that corner (worst_frame 24). "
      "That is why 10 keys (22 and 27 around 24) can do worse than 5 (25 next to it); with 40 "
      "keys frame 24 is a key and only the curvature of o^e in β^h between keys is left. Key "
      "offsets need the edge animation's own key frames among theirs");
  spec.notes.insert(
      spec.notes.begin(),
      "A cube [-1, 1]^3 whose faces are separate 24 × 24 grids (flat normals, sharp creases "
      "along the 12 edges), turned (20°, 35°, 0), under a straight-lit (α = 1) SphereLight "
      "moving from (-3, 2.5, 3) to (2.5, 1.5, 3.5). Truth: the straight-lit brightness with the "
      "light tone's edge offset; β^w = 0.2, 0.7, 0.4 and β^h = 0.8, 0.1, 0.5 at frames 1, 24, 48 "
      "(3 keys, as the thesis' animation), read from the procedural stage's shader at each "
      "frame. Original: the straight-lit brightness");
  spec.notes.insert(
      spec.notes.begin() + 1,
      "Mapping: a tone threshold raised by o^e shows the tone where x >= δ + o^e, i.e. where "
      "x - o^e >= δ; for one tone the edge offset is the brightness offset -o^e(E). d_E: the "
      "renderer's field is per pixel in image space (Eq. 5.9), but key offsets are per vertex, "
      "so the per-vertex d_E is the object-space distance to the nearest crease edge and "
      "E = hdsEdgeIntensity(d_E, 0.5) (Eq. 5.10, width 0.5 object units). The field does not "
      "move in object space, so the error is the time blend's alone (as in the thesis, where "
      "only the edge parameters were animated). The procedural stage renders the image-space "
      "field with the keyed β (thickness 24 px at 1080 lines) for its time");
  const Geometry& g = spec.stage.geometry;
  spec.evaluate = [&g](Sequence& s, std::vector<float>* truth, std::vector<float>* original) {
    std::vector<glm::vec3> P, N;
    WorldGeometry(*s.scene, g, &P, &N);
    *original = DiffuseBrightness(P, N, ToShadingLight(s.scene->GetLight("/World/Key")));
    // β of the light tone at this time, from the procedural shader (its own time samples).
    const Prim* shader = s.session->stage().GetPrim("/World/Looks/Toon/Shader");
    const std::vector<float> w = shader->Get("inputs:edge:width", s.scene->time()).AsFloatArray();
    const std::vector<float> h = shader->Get("inputs:edge:height", s.scene->time()).AsFloatArray();
    *truth = EdgeEnhancedBrightness(*original, g.edgeDistance, kFieldWidth, w.at(2), h.at(2));
  };
  return RunCase(delegate, options, spec, table, error);
}

}  // namespace hds
