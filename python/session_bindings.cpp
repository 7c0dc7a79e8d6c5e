// hdstylized.RenderSession: delegate/render_session.h, the session `hdstylized render` draws
// through, set up as the command sets it up (quality presets, purposes, request), with frames
// returned as numpy arrays instead of files.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

#include "delegate/aov.h"
#include "delegate/render_session.h"
#include "delegate/request_names.h"
#include "python/bindings.h"
#include "python/stage.h"
#include "schemas/stage_files.h"
#include "tools/frame_images.h"
#include "tools/frame_spec.h"
#include "tools/frame_stats_json.h"
#include "tools/frame_writer.h"
#include "tools/image_writer.h"
#include "tools/output_targets.h"
#include "tools/quality/quality_preset.h"

namespace hds::python {

namespace {

// One render delegate (EGL context and GPU resources) for every session of the process, as
// sessions may share one: made with the first session, freed with the last. Its mutex keeps
// sessions rendering from several Python threads (the GIL released) one at a time.
struct SharedRenderer {
  std::unique_ptr<RenderDelegate> delegate;
  std::mutex mutex;
};

std::shared_ptr<SharedRenderer> AcquireRenderer() {
  static std::weak_ptr<SharedRenderer> shared;  // touched with the GIL held only
  if (std::shared_ptr<SharedRenderer> r = shared.lock()) return r;
  auto r = std::make_shared<SharedRenderer>();
  std::string error;
  {
    py::gil_scoped_release release;
    r->delegate = RenderDelegate::Create(&error);
  }
  if (!r->delegate) throw Failure{"no OpenGL 4.5 context: " + error, {}};
  r->delegate->ReleaseContext();  // current on no thread: sessions render from any
  shared = r;
  return r;
}

struct PySession {
  ~PySession() {
    if (!session) return;
    // The index's GPU meshes are deleted in the shared context, which is current on no thread
    // between frames.
    if (writer) writer->Finish();  // frames already handed over are written, not dropped
    std::lock_guard<std::mutex> gl(renderer->mutex);
    renderer->delegate->MakeContextCurrent(nullptr);
    session.reset();
    renderer->delegate->ReleaseContext();
  }

  std::shared_ptr<PyStage> stage;
  std::shared_ptr<SharedRenderer> renderer;
  std::unique_ptr<RenderSession> session;
  RenderRequest request;
  bool strict = false;
  std::mutex busy;      // a render or an edit at a time (each runs without the GIL)
  RenderResult result;  // kept across frames: its buffers are reused
  std::optional<FrameStats> stats;
  size_t reported = 0;                           // session diagnostics already seen by a frame
  std::optional<std::vector<StageFile>> inputs;  // what out= may not overwrite, read once
  // render(out=, background=True): frames written on the CLI's writer thread (as `render`
  // writes them), so the next frame renders meanwhile; finish() waits for them.
  std::unique_ptr<FrameWriter> writer;
};

// Diagnostics from `from` on that stop a strict render, as `render --strict` stops.
void ThrowIfStrict(const std::vector<Diagnostic>& all, size_t from, const std::string& when) {
  for (size_t i = from; i < all.size(); ++i)
    if (all[i].FailsStrict())
      throw Failure{"strict: " + all[i].Format() + " stops the render " + when, {all[i]}};
}

std::unique_ptr<PySession> MakeSession(
    std::shared_ptr<PyStage> stage, std::optional<std::pair<int, int>> resolution,
    std::optional<std::string> camera, std::optional<std::string> quality,
    std::optional<std::vector<std::string>> purposes, std::optional<int> supersample,
    std::optional<int> subdiv, std::optional<std::string> edgeMethod,
    std::optional<std::string> precision, bool relight, const std::string& defaultLights,
    const std::string& windowPolicy, bool strict) {
  auto s = std::make_unique<PySession>();
  s->stage = std::move(stage);
  s->strict = strict;
  RenderRequest& r = s->request;
  if (resolution) {
    const auto [w, h] = *resolution;
    if (w < 1 || h < 1 || w > 32768 || h > 32768)
      throw py::value_error("resolution expects (width, height) with 1..32768 pixels each");
    r.resolution = glm::ivec2(w, h);
  }
  r.cameraPath = camera.value_or("");
  IncludedPurposes included;
  if (purposes) {
    included = IncludedPurposes{false, false, false};  // the list replaces the default
    for (const std::string& p : *purposes) {
      if (p == "render")
        included.render = true;
      else if (p == "proxy")
        included.proxy = true;
      else if (p == "guide")
        included.guide = true;
      else if (p != "default")
        throw py::value_error("unknown purpose '" + p + "' (default, render, proxy, guide)");
    }
  }
  if (supersample) {
    if (*supersample < 1 || *supersample > 16) throw py::value_error("supersample expects 1..16");
    r.supersample = *supersample;
  }
  int level = -1, limitTessellation = 0;
  if (subdiv) {
    if (*subdiv < 0 || *subdiv > 8) throw py::value_error("subdiv expects 0..8");
    level = *subdiv;
  }
  if (edgeMethod && !ParseEdgeFieldMethod(*edgeMethod, &r.edgeMethod))
    throw py::value_error("edge_method expects 'exact' or 'sparse'");
  if (precision && !ParseColorPrecision(*precision, &r.precision))
    throw py::value_error("precision expects 'float' or 'half'");
  r.relight = relight;
  if (!ParseDefaultLights(defaultLights, &r.defaultLights))
    throw py::value_error("default_lights expects 'auto', 'on' or 'off'");
  if (!ParseWindowPolicy(windowPolicy, &r.windowPolicy))
    throw py::value_error("window_policy expects matchVertically, matchHorizontally, fit or crop");

  // As `render --quality`: the argument, else the stage's stylized:quality; explicit
  // arguments win over the preset.
  std::optional<QualityPreset> preset;
  std::string error;
  if (!ResolveQualityPreset(*s->stage->stage, quality.value_or(""), "quality=", &preset, &error))
    throw Failure{error, {}};
  if (preset)
    ApplyQualityPreset(*preset, edgeMethod.has_value(), precision.has_value(), &r, &level,
                       &limitTessellation);

  s->renderer = AcquireRenderer();
  {
    py::gil_scoped_release release;  // populating a large stage takes a while
    s->session =
        std::make_unique<RenderSession>(s->stage->stage, *s->renderer->delegate,
                                        SessionOptions{included, level, limitTessellation});
  }
  if (strict) ThrowIfStrict(s->session->diagnostics().All(), 0, "before any frame");
  s->reported = s->session->diagnostics().All().size();
  return s;
}

// One AOV as a (height, width, channels) array: float32, ids as uint32 (exact, as the EXR).
py::array AovArray(const RenderResult& r, const AovDescriptor& aov) {
  const std::vector<float>& values = *r.Values(aov.name);
  const std::vector<py::ssize_t> shape = {r.height, r.width, py::ssize_t(aov.channels.size())};
  if (aov.storage == AovStorage::Uint) {
    py::array_t<uint32_t> a(shape);
    uint32_t* out = a.mutable_data();
    for (size_t i = 0; i < values.size() && i < size_t(a.size()); ++i)
      out[i] = uint32_t(values[i] + 0.5f);
    return std::move(a);
  }
  py::array_t<float> a(shape);
  std::copy(values.begin(), values.begin() + std::min(values.size(), size_t(a.size())),
            a.mutable_data());
  return std::move(a);
}

py::dict Render(PySession& s, std::optional<double> time, const std::vector<std::string>& aovs,
                std::optional<std::string> out, bool background) {
  if (aovs.empty()) throw py::value_error("aovs expects one or more of " + AovNames());
  RenderRequest request = s.request;
  for (const std::string& aov : aovs) {
    if (!FindAov(aov)) throw py::value_error("unknown AOV '" + aov + "' (" + AovNames() + ")");
    if (aov != "color") request.SetAov(aov);
  }
  std::string error;
  if (out) {
    if (!WritesEveryAov(*out))
      for (const std::string& aov : aovs)
        if (aov != "color")
          throw py::value_error("aov " + aov + ": '" + *out +
                                "' holds the color only; write AOVs to an .exr output");
    // As `render -o`: the folder accepts files, and the output is none of the stage's inputs.
    if (!CheckWritable(*out, &error)) throw Failure{error, {}};
    if (!s.inputs) s.inputs = FilesReadByStage(*s.stage->stage);
    if (!CheckOutputTargets({{*out, "out="}}, *s.inputs, &error)) throw Failure{error, {}};
  }
  const double frame = time.value_or(s.stage->stage->timeRange().startTimeCode);
  FrameStats stats;
  stats.frame = frame;
  bool rendered = false, written = true;
  {
    py::gil_scoped_release release;  // other Python threads run while the frame renders
    std::lock_guard<std::mutex> busy(s.busy);
    {
      std::lock_guard<std::mutex> gl(s.renderer->mutex);
      rendered = s.session->Render(frame, request, stats, &s.result);
      s.renderer->delegate->ReleaseContext();  // the next frame may come from another thread
    }
    if (rendered && out && background) {
      if (!s.writer) s.writer = std::make_unique<FrameWriter>(ImageWriteOptions{}, 2);
      written = s.writer->Submit(
          {FormatFrameNumber(frame, 1), *out, ToImageLayers(s.result, aovs, frame), nullptr});
      if (!written) error = s.writer->error();
    } else if (rendered && out) {
      const auto start = std::chrono::steady_clock::now();
      written = WriteImage(*out, ToImageLayers(s.result, aovs, frame), &error);
      stats.AddTime("write", std::chrono::duration<double, std::milli>(
                                 std::chrono::steady_clock::now() - start)
                                 .count());
    }
  }
  const std::vector<Diagnostic>& all = s.session->diagnostics().All();
  const size_t first = s.reported;
  s.reported = all.size();
  if (!rendered) {
    std::vector<Diagnostic> errors;
    for (size_t i = first; i < all.size(); ++i)
      if (all[i].severity == Diagnostic::Severity::Error) errors.push_back(all[i]);
    std::string message = "frame " + FormatFrameNumber(frame, 1) + " could not be rendered";
    if (!errors.empty()) message += ": " + errors[0].Format();
    throw Failure{message, errors};
  }
  if (s.strict) ThrowIfStrict(all, first, "at frame " + FormatFrameNumber(frame, 1));
  if (!written) throw Failure{error, {}};
  s.stats = std::move(stats);
  py::dict images;
  for (const std::string& aov : aovs) images[py::str(aov)] = AovArray(s.result, *FindAov(aov));
  return images;
}

}  // namespace

void BindSession(py::module_& m) {
  py::class_<PySession>(m, "RenderSession",
                        "Frames of one stage rendered one after another through the session "
                        "`hdstylized render` uses: each frame syncs only what changed (a "
                        "frame in which only lights moved is relit from the last surface).")
      .def(py::init(&MakeSession), py::arg("stage"), py::arg("resolution") = py::none(),
           py::arg("camera") = py::none(), py::arg("quality") = py::none(),
           py::arg("purposes") = py::none(), py::arg("supersample") = py::none(),
           py::arg("subdiv") = py::none(), py::arg("edge_method") = py::none(),
           py::arg("precision") = py::none(), py::arg("relight") = true,
           py::arg("default_lights") = "auto", py::arg("window_policy") = "matchVertically",
           py::arg("strict") = false,
           "Populates a render index from `stage`. Arguments are `hdstylized render`'s flags: "
           "resolution=(w, h) (default: the RenderSettings', else 1920x1080), camera (a Camera "
           "prim path; default: the settings' camera, the first camera, or a framing one), "
           "quality ('preview', 'lookdev', 'final'; default: the settings' stylized:quality), "
           "purposes (besides 'default'; default ['render']), supersample, subdiv, "
           "edge_method ('exact', 'sparse'), precision ('float', 'half'), relight, "
           "default_lights ('auto', 'on', 'off'), window_policy. The explicit ones win over "
           "the quality preset. strict=True raises on what `render --strict` stops on.")
      .def("render", &Render, py::arg("time") = py::none(),
           py::arg("aovs") = std::vector<std::string>{"color"}, py::arg("out") = py::none(),
           py::arg("background") = false,
           "Renders the frame at `time` (default: the stage's start time code) and returns "
           "{aov: numpy array (height, width, channels)}, rows top-down: 'color' RGBA linear "
           "(premultiplied), 'depth' 1, 'normal' 3, 'position' 3 as float32, 'id' 1 as uint32 "
           "(N names prim_paths[N-1]; 0 is background). out=PATH also writes the frame as "
           "`hdstylized render -o PATH` writes it (.exr: every AOV; .png/.jpg/.tif: color). "
           "background=True hands the file to a writer thread (as `render` does: two frames "
           "may wait) and returns at once; a failed write raises on the next render or in "
           "finish(). The GIL is released while the frame renders.")
      .def(
          "finish",
          [](PySession& s) {
            bool ok = true;
            {
              py::gil_scoped_release release;
              ok = !s.writer || s.writer->Finish();
            }
            if (!ok) throw Failure{s.writer->error(), {}};
          },
          "Waits until every frame render(out=, background=True) handed over is written; "
          "raises hdstylized.Error naming the first frame that could not be.")
      .def(
          "set_value",
          [](PySession& s, const std::string& prim, const std::string& attribute,
             const py::object& value) {
            const Prim* p = s.stage->stage->GetPrim(prim);
            const Attribute* a = p ? p->GetAttribute(attribute) : nullptr;
            if (!a) throw Failure{"<" + prim + ">." + attribute + " does not exist", {}};
            Value v;
            std::string error;
            if (!FromPython(value, a->typeName, &v, &error)) throw py::value_error(error);
            bool ok = false;
            {
              py::gil_scoped_release release;
              std::lock_guard<std::mutex> busy(s.busy);
              ok = s.session->SetValue(prim, attribute, v, &error);
            }
            if (!ok) throw Failure{error, {}};
          },
          py::arg("prim"), py::arg("attribute"), py::arg("value"),
          "A live edit: `value` becomes the attribute's value at every time (a session "
          "opinion, saved to no layer) and the next frame re-syncs exactly the prims it "
          "changes. The Stage sees the edit too.")
      .def(
          "stats",
          [](const PySession& s) -> py::object {
            if (!s.stats) return py::none();
            nlohmann::json j = StatsJson(*s.stats);
            const std::vector<std::string>& passes = s.stats->passes;
            j["relit"] = std::find(passes.begin(), passes.end(), "relight") != passes.end();
            return py::module_::import("json").attr("loads")(j.dump());
          },
          "The last frame's statistics as `render --stats` writes them per frame (passes, "
          "syncedPrims, refinedMeshes, evaluatedMeshes, uploadedBytes, compiledPrograms, ms, "
          "cpuMs, ...) plus 'relit': True when the frame was relit instead of drawn. None "
          "before the first frame.")
      .def_property_readonly(
          "prim_paths", [](const PySession& s) { return s.result.primPaths; },
          "The prims of the last frame's id AOV: id N is prim_paths[N - 1].")
      .def_property_readonly(
          "diagnostics",
          [](PySession& s) { return DiagnosticList(s.session->diagnostics().All()); },
          "What populating and rendering reported so far.")
      .def_property_readonly("stage", [](const PySession& s) { return s.stage; })
      .def_property_readonly(
          "gl_renderer",
          [](const PySession& s) { return s.renderer->delegate->context().Renderer(); },
          "GL_RENDERER of the context, e.g. 'llvmpipe (LLVM 15.0.6, 256 bits)'.");
}

}  // namespace hds::python
