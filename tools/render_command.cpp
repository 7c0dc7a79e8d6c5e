// hdstylized render: renders frames of a stage to EXR/PNG through the render delegate.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "base/interrupt.h"
#include "base/memory_budget.h"
#include "base/temporary_file.h"
#include "delegate/aov.h"
#include "delegate/render_session.h"
#include "delegate/request_names.h"
#include "schemas/stage.h"
#include "schemas/stage_files.h"
#include "schemas/stage_open.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/frame_images.h"
#include "tools/frame_spec.h"
#include "tools/frame_stats_json.h"
#include "tools/frame_writer.h"
#include "tools/image_writer.h"
#include "tools/output_targets.h"
#include "tools/quality/quality_preset.h"
#include "tools/startup_stats.h"

namespace hds {

namespace {

const char* kRenderUsage =
    "usage: hdstylized render STAGE -o OUTPUT [options]\n"
    "       hdstylized render --egl-info\n"
    "\n"
    "  -o, --output PATH     image path; a run of '#' is the zero-padded frame number\n"
    "                        (out.####.exr); .exr holds every AOV, .png/.jpg/.tif the color\n"
    "  --frames SPEC         frames: 12, 1-48, 1:48, 1-48x2, lists 1,5,10-12\n"
    "                        (default: the stage's start time code)\n"
    "  --camera PATH         camera prim (default: the render settings' camera, the first\n"
    "                        camera, or a camera framing the stage)\n"
    "  --res WxH             output resolution (default: RenderSettings resolution, 1920x1080)\n"
    "  --window-policy P     when the image's aspect differs from the camera aperture's:\n"
    "                        matchVertically (default, as usdrecord: the vertical aperture is\n"
    "                        kept), matchHorizontally, fit (all of the aperture in view) or\n"
    "                        crop (the image filled)\n"
    "  --purposes LIST       purposes drawn besides default: any of render, proxy, guide\n"
    "                        (default: render; usdrecord's default is proxy)\n"
    "  --aov LIST            color,depth,normal,id,position,lines (default: color)\n"
    "  --supersample N       N×N samples per pixel, box filtered (default: stylized:supersample)\n"
    "  --subdiv N            uniform subdivision level for every mesh (default: settings)\n"
    "  --edge-method M       exact (default) or sparse (the thesis's M samples)\n"
    "  --edge-samples M      samples of the sparse edge method (default: stylized:edge:samples)\n"
    "  --precision P         float (default) or half color targets\n"
    "  --quality Q           preview, lookdev or final: docs/accuracy.md's picks for that use\n"
    "                        (subdivision, supersampling, edge field, precision, map\n"
    "                        filtering); wins over RenderSettings (default: its\n"
    "                        stylized:quality); the flags above win over it\n"
    "  --no-relight          draw every frame, also frames in which only lights changed\n"
    "                        (default: those re-shade the surface kept from the last frame)\n"
    "  --default-lights M    auto (default): a stage without lights is lit by a key light from\n"
    "                        the camera's upper left and a dim fill; on: also with its lights;\n"
    "                        off: never (a stage without lights shows its first tones)\n"
    "  --stats FILE          per-frame JSON: passes, synced prims, refined/evaluated meshes,\n"
    "                        bytes, ms; the write's ms and how much of it overlapped\n"
    "                        rendering; and the start-up's phases before the first frame\n"
    "  --png-compression N   zlib level of PNG frames, 0 (stored) to 9 (smallest)\n"
    "                        (default: 1; 6, OpenImageIO's, took 1.2x as long for a frame\n"
    "                        a third smaller: docs/performance.md, \"Image output\")\n"
    "  --exr-compression C   none, rle, zips, zip (default), piz, pxr24, b44, b44a, dwaa or\n"
    "                        dwab; pxr24 and dwaa/dwab are lossy, b44(a) compress only half\n"
    "                        channels (the cost of each: docs/performance.md)\n"
    "  --write-queue N       frames that may wait for the writer thread while the next one\n"
    "                        renders (default: 2; 0 writes each frame before rendering on)\n"
    "  --skip-existing       leave frames whose output file exists as they are (a retried farm\n"
    "                        task renders only what is missing; outputs are renamed into place\n"
    "                        whole, so an existing name is a complete frame)\n"
    "  --strict              exit 1 on any error and on the warnings a pipeline cannot\n"
    "                        accept: unreadable-layer (a layer that could not be read),\n"
    "                        missing-material (a binding to a prim that is no Material),\n"
    "                        skipped-mesh, unreadable-texture, nothing-drawn (every mesh\n"
    "                        rejected); before any frame when found opening the stage, else\n"
    "                        at that frame, the frames before it complete (default: warn,\n"
    "                        render the rest, exit 0)\n"
    "  --allow-asset-path DIR  a folder glTF buffers and images may also be read from\n"
    "                        (default: only the glTF file's own folder); repeatable\n"
    "  --memory-limit SIZE   memory budget for textures and refined meshes, e.g. 2G, 512M\n"
    "                        (default: half of the memory available at start)\n"
    "  --egl-info            print the EGL platform and GL renderer chosen, then exit\n";

const char* kWindowPolicies = "matchVertically, matchHorizontally, fit or crop";

struct RenderOptions {
  std::string stage, output, frames, camera, statsFile;  // camera: into request.cameraPath
  RenderRequest request;
  IncludedPurposes purposes;
  int subdiv = -1;
  int limitTessellation = 0;  // from a quality preset: patch/limit evaluation
  bool edgeMethodGiven = false, precisionGiven = false;
  std::string quality;  // --quality; "" uses RenderSettings' stylized:quality
  bool eglInfo = false;
  bool strict = false;        // --strict
  bool skipExisting = false;  // --skip-existing
  std::vector<std::string> aovs = {"color"};
  StageOpenOptions open;
  ImageWriteOptions write;
  int writeQueue = 2;  // --write-queue
};

// "WxH", each 1..32768, read as unsigned 64-bit digits so that 4294967360 is out of range
// instead of wrapping to 64.
bool ParseResolution(const std::string& text, glm::ivec2* resolution) {
  const size_t x = text.find_first_of("xX");
  if (x == std::string::npos) return false;
  long long size[2] = {0, 0};
  const std::string parts[2] = {text.substr(0, x), text.substr(x + 1)};
  for (int i = 0; i < 2; ++i) {
    if (parts[i].empty() || parts[i].size() > 18 ||
        parts[i].find_first_not_of("0123456789") != std::string::npos)
      return false;
    size[i] = std::stoll(parts[i]);
    if (size[i] < 1 || size[i] > 32768) return false;
  }
  *resolution = glm::ivec2(int(size[0]), int(size[1]));
  return true;
}

// Usage errors print one line and return false.
// `command` names the subcommand in messages (submit checks the options it passes on).
bool ParseRenderArgs(int argc, char** argv, RenderOptions* o, const char* command = "render") {
  ArgReader args(argc, argv, command);
  while (args.Next()) {
    const std::string& a = args.flag();
    if (a == "-o" || a == "--output") {
      if (!args.Value(&o->output)) return false;
    } else if (a == "--frames") {
      if (!args.Value(&o->frames)) return false;
    } else if (a == "--camera") {
      if (!args.Value(&o->camera)) return false;
    } else if (a == "--window-policy") {
      std::string v;
      if (!args.Value(&v)) return false;
      if (!ParseWindowPolicy(v, &o->request.windowPolicy))
        return args.Fail("--window-policy expects " + std::string(kWindowPolicies) + ", got '" + v +
                         "'");
    } else if (a == "--purposes") {
      std::string v;
      if (!args.Value(&v)) return false;
      o->purposes = IncludedPurposes{false, false, false};  // the list replaces the default
      for (const std::string& p : SplitList(v)) {
        if (p == "render")
          o->purposes.render = true;
        else if (p == "proxy")
          o->purposes.proxy = true;
        else if (p == "guide")
          o->purposes.guide = true;
        else if (p != "default")  // always drawn; accepted as usdrecord accepts it
          return args.Fail("unknown purpose '" + p + "' (default, render, proxy, guide)");
      }
    } else if (a == "--stats") {
      if (!args.Value(&o->statsFile)) return false;
    } else if (a == "--res") {
      std::string v;
      if (!args.Value(&v)) return false;
      if (!ParseResolution(v, &o->request.resolution))
        return args.Fail("--res expects WxH with 1..32768 pixels each, got '" + v + "'");
    } else if (a == "--aov") {
      std::string v;
      if (!args.Value(&v)) return false;
      o->aovs = SplitList(v);
      if (o->aovs.empty()) return args.Fail("--aov expects one or more of " + AovNames());
      for (const std::string& aov : o->aovs)
        if (!FindAov(aov)) return args.Fail("unknown AOV '" + aov + "' (" + AovNames() + ")");
    } else if (a == "--png-compression") {
      if (!args.IntValue(&o->write.pngCompression, 0, 9)) return false;
    } else if (a == "--exr-compression") {
      if (!args.Value(&o->write.exrCompression)) return false;
      if (!IsExrCompression(o->write.exrCompression))
        return args.Fail("--exr-compression expects one of " + std::string(ExrCompressions()) +
                         ", got '" + o->write.exrCompression + "'");
    } else if (a == "--write-queue") {
      if (!args.IntValue(&o->writeQueue, 0, 16)) return false;
    } else if (a == "--strict") {
      o->strict = true;
    } else if (a == "--skip-existing") {
      o->skipExisting = true;
    } else if (a == "--allow-asset-path") {
      if (!args.DirectoryValue(&o->open.allowedAssetPaths)) return false;
    } else if (a == "--memory-limit") {
      if (!args.MemoryLimitValue()) return false;
    } else if (a == "--no-relight") {
      o->request.relight = false;
    } else if (a == "--default-lights") {
      std::string v;
      if (!args.Value(&v)) return false;
      if (!ParseDefaultLights(v, &o->request.defaultLights))
        return args.Fail("--default-lights expects auto, on or off, got '" + v + "'");
    } else if (a == "--supersample") {
      if (!args.IntValue(&o->request.supersample, 1, 16)) return false;
    } else if (a == "--subdiv") {
      if (!args.IntValue(&o->subdiv, 0, 8)) return false;
    } else if (a == "--edge-samples") {
      if (!args.IntValue(&o->request.edgeSamples, 1, 256)) return false;
    } else if (a == "--edge-method") {
      std::string v;
      if (!args.Value(&v)) return false;
      o->edgeMethodGiven = true;
      if (!ParseEdgeFieldMethod(v, &o->request.edgeMethod))
        return args.Fail("--edge-method expects exact or sparse, got '" + v + "'");
    } else if (a == "--precision") {
      std::string v;
      if (!args.Value(&v)) return false;
      o->precisionGiven = true;
      if (!ParseColorPrecision(v, &o->request.precision))
        return args.Fail("--precision expects float or half, got '" + v + "'");
    } else if (a == "--quality") {
      if (!args.Value(&o->quality)) return false;
      if (!ParseQuality(o->quality))
        return args.Fail("--quality expects preview, lookdev or final, got '" + o->quality + "'");
    } else if (a == "--egl-info") {
      o->eglInfo = true;
    } else if (a == "-h" || a == "--help") {
      std::fputs(kRenderUsage, stdout);
      std::exit(0);
    } else if (!a.empty() && a[0] == '-') {
      return args.Fail("unknown option '" + a + "'");
    } else if (o->stage.empty()) {
      o->stage = a;
    } else {
      return args.Fail("unexpected argument '" + a + "' (one STAGE only)");
    }
  }
  if (o->eglInfo) return true;
  if (o->stage.empty()) return args.Fail("missing STAGE");
  if (o->output.empty()) return args.Fail("missing -o OUTPUT");
  // An AOV the format cannot hold would be rendered and then dropped.
  if (!WritesEveryAov(o->output))
    for (const std::string& aov : o->aovs)
      if (aov != "color")
        return args.Fail("--aov " + aov + ": '" + o->output +
                         "' holds the color only; write AOVs to an .exr output");
  for (const std::string& aov : o->aovs) {
    if (aov != "color") o->request.SetAov(aov);
  }
  o->request.cameraPath = o->camera;
  return true;
}

// --quality, else the stage's stylized:quality; false (after one message) for a bad token.
bool ResolveQuality(const Stage& stage, RenderOptions* o) {
  std::optional<QualityPreset> preset;
  std::string error;
  if (!ResolveQualityPreset(stage, o->quality, "--quality", &preset, &error))
    return ReportError("render", error), false;
  if (preset)
    ApplyQualityPreset(*preset, o->edgeMethodGiven, o->precisionGiven, &o->request, &o->subdiv,
                       &o->limitTessellation);
  return true;
}

// --strict: the first of diag's items from `from` on that a pipeline cannot accept; stops
// the render with one message naming its class (the item itself is already printed).
bool StopsStrictRender(const Diagnostics& diag, size_t from, const std::string& when) {
  for (size_t i = from; i < diag.All().size(); ++i) {
    const Diagnostic& d = diag.All()[i];
    if (!d.FailsStrict()) continue;
    const bool error = d.severity == Diagnostic::Severity::Error;
    const std::string what = d.strictClass == StrictClass::None
                                 ? std::string("an error")
                                 : std::string(error ? "an error (" : "a warning (") +
                                       StrictClassName(d.strictClass) + ")";
    ReportError("render", "--strict: " + what + " stops the render " + when);
    return true;
  }
  return false;
}

// --stats of one frame: the delegate's stats and its write (tools/frame_writer.h).
nlohmann::json FrameStatsJson(const FrameStats& s, const FrameWriter::Timing& write) {
  nlohmann::json j = StatsJson(s);
  j["write"] = {{"ms", write.writeMs}, {"overlappedMs", write.overlappedMs}};
  return j;
}

std::string FormatMs(double ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", ms);
  return text;
}

std::string JoinPasses(const std::vector<std::string>& passes) {
  std::string s;
  for (const std::string& p : passes) s += (s.empty() ? "" : ",") + p;
  return s;
}

}  // namespace

int RunRender(int argc, char** argv) {
  StartupStats startup;
  RenderOptions o;
  if (!ParseRenderArgs(argc, argv, &o)) {
    std::fputs(kRenderUsage, stderr);
    return 2;
  }
  std::string error;
  if (o.eglInfo) {
    std::unique_ptr<EglContext> context = EglContext::Create(&error);
    if (!context) return ReportError("render", "no OpenGL 4.5 context: " + error);
    std::printf("platform: %s\nvendor: %s\nrenderer: %s\nversion: %s\n",
                context->PlatformName().c_str(), context->Vendor().c_str(),
                context->Renderer().c_str(), context->Version().c_str());
    return 0;
  }

  // Everything that can fail without rendering fails first: outputs, stage, frames, context.
  if (!CheckWritable(o.output, &error)) return ReportError("render", error);
  if (!o.statsFile.empty() && !CheckReplaceable(o.statsFile, &error))
    return ReportError("render", "--stats " + error);
  startup.Mark("checks");
  Diagnostics diag;
  std::shared_ptr<Stage> stage = OpenStage(o.stage, diag, o.open);
  PrintDiagnostics(diag);
  if (!stage) return 1;
  if (o.strict && StopsStrictRender(diag, 0, "before any frame is written")) return 1;
  if (!ResolveQuality(*stage, &o)) return 1;
  startup.Mark("open");
  std::vector<double> frames;
  if (o.frames.empty()) {
    // Stage metadata gets the range check --frames gets: inf or 1e300 has no file name.
    const double start = stage->timeRange().startTimeCode;
    if (!IsFrameInRange(start))
      return ReportError("render", "stage '" + o.stage + "': startTimeCode " + NumberText(start) +
                                       " is out of range (|frame| <= 1e9); choose frames with "
                                       "--frames");
    frames = {start};
  } else if (!ParseFrameSpec(o.frames, &frames, &error)) {
    return ReportError("render", error);
  }
  OutputPattern pattern;
  if (!MakeOutputPattern(o.output, frames, &pattern, &error)) return ReportError("render", error);
  std::vector<OutputTarget> outputs;
  outputs.reserve(frames.size() + 1);
  for (double frame : frames) outputs.push_back({pattern.PathForFrame(frame), "-o"});
  if (!o.statsFile.empty()) outputs.push_back({o.statsFile, "--stats"});
  if (!CheckOutputTargets(outputs, FilesReadByStage(*stage), &error))
    return ReportError("render", error);
  startup.Mark("outputChecks");

  std::unique_ptr<RenderDelegate> renderDelegate = RenderDelegate::Create(&error);
  if (!renderDelegate) return ReportError("render", "no OpenGL 4.5 context: " + error);
  startup.Mark("context");

  RenderSession session(stage, *renderDelegate, {o.purposes, o.subdiv, o.limitTessellation});
  Diagnostics& frameDiag = session.diagnostics();
  PrintDiagnostics(frameDiag);  // what populating found (missing materials, skipped prims)
  size_t reported = frameDiag.All().size();
  if (o.strict && StopsStrictRender(frameDiag, 0, "before any frame is written")) return 1;
  startup.Mark("populate");

  const auto sequenceStart = std::chrono::steady_clock::now();
  std::vector<FrameStats> frameStats;  // of the frames handed to the writer, in order
  FrameWriter writer(o.write, size_t(o.writeQueue));
  // A render that stops at a frame still writes the frames before it: they are complete.
  auto stopAfterWrites = [&](int code) {
    return writer.Finish() ? code : ReportError("render", writer.error());
  };
  std::vector<double> skipped;  // --skip-existing
  bool toldDefaultLights = false;
  RenderResult result;  // kept across frames: its image buffers are reused, not reallocated
  for (double frame : frames) {
    ThrowIfInterrupted();        // main reports it (exit 130); the frames written are complete
    if (writer.failed()) break;  // reported below; no frame is rendered for nothing
    // Checked per frame, not up front: a concurrent task (a farm retry) may finish one meanwhile.
    // Only the final name counts: WriteImage renames a complete temporary into place.
    std::error_code exists;
    if (o.skipExisting && std::filesystem::exists(pattern.PathForFrame(frame), exists)) {
      std::fprintf(stderr, "frame %s: skipped (--skip-existing), %s exists\n",
                   FormatFrameNumber(frame, 1).c_str(), pattern.PathForFrame(frame).c_str());
      skipped.push_back(frame);
      continue;
    }
    FrameStats stats;
    stats.frame = frame;
    const bool rendered = session.Render(frame, o.request, stats, &result);
    // New diagnostics of this frame go out as they happen.
    const size_t frameFirst = reported;
    for (; reported < frameDiag.All().size(); ++reported)
      std::fprintf(stderr, "%s\n", frameDiag.All()[reported].Format().c_str());
    if (!rendered) return stopAfterWrites(1);
    if (stats.defaultLights && !toldDefaultLights) {
      std::fprintf(
          stderr,
          "hdstylized render: %s; lit by the default camera key and fill lights "
          "(--default-lights off: unlit)\n",
          session.index().lights().empty() ? "the stage has no lights" : "--default-lights on");
      toldDefaultLights = true;
    }
    if (o.strict && StopsStrictRender(frameDiag, frameFirst,
                                      "at frame " + FormatFrameNumber(frame, 1) +
                                          "; the frames before it are complete"))
      return stopAfterWrites(1);

    // The frame's line is printed once its file is in place, so a frame is never claimed
    // written before it is (nor after a failed write: the writer drops later frames).
    const std::string path = pattern.PathForFrame(frame);
    const std::string line = "frame " + FormatFrameNumber(frame, 1) + ": " +
                             FormatMs(stats.TotalMs()) + " ms (" + JoinPasses(stats.passes) + ")";
    FrameWriter::Job job{FormatFrameNumber(frame, 1), path, ToImageLayers(result, o.aovs, frame),
                         [line, path](double writeMs) {
                           std::fprintf(stderr, "%s, write %s ms -> %s\n", line.c_str(),
                                        FormatMs(writeMs).c_str(), path.c_str());
                         }};
    if (!writer.Submit(std::move(job))) break;  // a write failed: reported below
    frameStats.push_back(std::move(stats));
  }
  if (!writer.Finish()) return ReportError("render", writer.error());
  // From the first frame's start to the last write's end: what output costs a sequence.
  const double sequenceMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sequenceStart)
          .count();
  nlohmann::json statsFrames = nlohmann::json::array();
  for (size_t i = 0; i < frameStats.size(); ++i)
    statsFrames.push_back(FrameStatsJson(frameStats[i], writer.timings()[i]));
  if (!o.statsFile.empty()) {
    nlohmann::json stats = {{"stage", o.stage},
                            {"renderer", renderDelegate->context().Renderer()},
                            {"startup", startup.Json()},
                            {"frames", statsFrames},
                            {"sequenceMs", sequenceMs}};
    if (o.skipExisting) stats["skippedFrames"] = skipped;
    if (!WriteTextFileAtomic(o.statsFile, stats.dump(2) + "\n", &error))
      return ReportError("render", error);
  }
  if (o.skipExisting)
    std::fprintf(stderr, "hdstylized render: --skip-existing: %zu of %zu frames skipped\n",
                 skipped.size(), frames.size());
  return 0;
}

// For `submit`: the render options it passes on, read as `render` reads them.
bool CheckRenderArgs(int argc, char** argv) {
  RenderOptions o;
  return ParseRenderArgs(argc, argv, &o, "submit");
}

}  // namespace hds
