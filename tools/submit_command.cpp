// hdstylized submit: a frame sequence as render farm tasks, one `hdstylized render` per chunk of
// frames. Slurm: an sbatch array script, submitted; OpenCue: a cjsl job spec; Deadline: the job
// and plugin info files of its CommandLine plugin. docs/farm.md has the details.
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "base/temporary_file.h"
#include "schemas/stage_files.h"
#include "schemas/stage_open.h"
#include "tools/cli_util.h"
#include "tools/commands.h"
#include "tools/frame_spec.h"
#include "tools/image_writer.h"
#include "tools/output_targets.h"

namespace hds {

namespace {

namespace fs = std::filesystem;

const char* kSubmitUsage =
    "usage: hdstylized submit STAGE -o OUTPUT --frames SPEC --engine ENGINE [options]\n"
    "                         [render options]\n"
    "\n"
    "  --engine E            slurm: writes an sbatch array script (one task per chunk) and\n"
    "                        submits it with sbatch, printing the job id; opencue: writes a\n"
    "                        job spec (cjsl-1.15 XML); deadline: writes the job info and plugin\n"
    "                        info files of Deadline's CommandLine plugin\n"
    "  --frames SPEC         the frames, as render reads them (1-48, 1-48x2, 1,5,10-12)\n"
    "  --chunk N             frames per task (default 1)\n"
    "  --dry-run             write the job files only, submit nothing (slurm)\n"
    "  --job-file PATH       where the script / spec goes (default: beside the outputs,\n"
    "                        NAME.sbatch, NAME.cue.xml, NAME.job_info.job + NAME.plugin_info.job)\n"
    "  --name NAME           the job name (default: hdstylized-<stage file stem>)\n"
    "  --max-running N       slurm: at most N tasks of the array at once (--array=...%N)\n"
    "  --show SHOW           opencue: the show (default: testing, OpenCue's sandbox show)\n"
    "\n"
    "Every other option is a render option (hdstylized render --help), checked here and passed\n"
    "to each task unchanged; paths become absolute. --stats FILE becomes one file per task,\n"
    "FILE's stem followed by the task's first frame. Tasks share Mesa's shader cache in\n"
    "OUTPUT's folder (.hdstylized-shader-cache).\n";

// Render options that take a value: submit must know them to tell a value from STAGE.
const std::set<std::string> kRenderValueFlags = {
    "--camera",      "--window-policy",  "--purposes",    "--res",          "--aov",
    "--supersample", "--subdiv",         "--edge-method", "--edge-samples", "--precision",
    "--quality",     "--default-lights", "--memory-limit"};
const std::set<std::string> kRenderSwitches = {"--strict", "--no-relight", "--skip-existing"};

enum class Engine { Slurm, OpenCue, Deadline };

struct SubmitOptions {
  std::string stage, output, frames, statsFile, jobFile, name, show = "testing";
  std::string engineName;
  Engine engine = Engine::Slurm;
  int chunk = 1;
  int maxRunning = 0;
  bool dryRun = false;
  std::vector<std::string> renderArgs;  // passed on, in order, paths absolute
  StageOpenOptions open;
};

std::string Absolute(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::absolute(path, ec);
  return (ec ? fs::path(path) : p).lexically_normal().string();
}

bool ParseSubmitArgs(int argc, char** argv, SubmitOptions* o) {
  ArgReader args(argc, argv, "submit");
  bool engineGiven = false;
  while (args.Next()) {
    const std::string& a = args.flag();
    if (a == "--engine") {
      if (!args.Value(&o->engineName)) return false;
      engineGiven = true;
      if (o->engineName == "slurm")
        o->engine = Engine::Slurm;
      else if (o->engineName == "opencue")
        o->engine = Engine::OpenCue;
      else if (o->engineName == "deadline")
        o->engine = Engine::Deadline;
      else
        return args.Fail("--engine expects slurm, opencue or deadline, got '" + o->engineName +
                         "'");
    } else if (a == "--chunk") {
      if (!args.IntValue(&o->chunk, 1, 1000000)) return false;
    } else if (a == "--max-running") {
      if (!args.IntValue(&o->maxRunning, 1, 1000000)) return false;
    } else if (a == "--dry-run") {
      o->dryRun = true;
    } else if (a == "--job-file") {
      if (!args.Value(&o->jobFile)) return false;
    } else if (a == "--name") {
      if (!args.Value(&o->name)) return false;
    } else if (a == "--show") {
      if (!args.Value(&o->show)) return false;
    } else if (a == "-o" || a == "--output") {
      if (!args.Value(&o->output)) return false;
    } else if (a == "--frames") {
      if (!args.Value(&o->frames)) return false;
    } else if (a == "--stats") {
      if (!args.Value(&o->statsFile)) return false;
    } else if (a == "--allow-asset-path") {
      std::vector<std::string> dirs;
      if (!args.DirectoryValue(&dirs)) return false;
      o->open.allowedAssetPaths.push_back(Absolute(dirs[0]));
      o->renderArgs.insert(o->renderArgs.end(), {a, Absolute(dirs[0])});
    } else if (kRenderValueFlags.count(a)) {
      std::string v;
      if (!args.Value(&v)) return false;
      o->renderArgs.insert(o->renderArgs.end(), {a, v});
    } else if (kRenderSwitches.count(a)) {
      o->renderArgs.push_back(a);
    } else if (a == "--egl-info") {
      return args.Fail("--egl-info is not a farm job (run hdstylized render --egl-info)");
    } else if (a == "-h" || a == "--help") {
      std::fputs(kSubmitUsage, stdout);
      std::exit(0);
    } else if (!a.empty() && a[0] == '-') {
      return args.Fail("unknown option '" + a + "'");
    } else if (o->stage.empty()) {
      o->stage = a;
    } else {
      return args.Fail("unexpected argument '" + a + "' (one STAGE only)");
    }
  }
  if (o->stage.empty()) return args.Fail("missing STAGE");
  if (o->output.empty()) return args.Fail("missing -o OUTPUT");
  if (o->frames.empty()) return args.Fail("missing --frames SPEC (the sequence to split)");
  if (!engineGiven) return args.Fail("missing --engine slurm|opencue|deadline");
  if (o->maxRunning && o->engine != Engine::Slurm)
    return args.Fail("--max-running is a Slurm option (--engine slurm)");
  return true;
}

// The shortest spelling that reads back as the same double (frames may be fractional).
std::string FrameText(double frame) {
  char text[40];
  if (frame == std::floor(frame) && std::fabs(frame) < 1e15) {
    std::snprintf(text, sizeof text, "%.0f", frame);  // never 1e+01
    return text;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(text, sizeof text, "%.*g", precision, frame);
    if (std::strtod(text, nullptr) == frame) break;
  }
  return text;
}

bool IsInteger(double frame) { return frame == std::floor(frame); }

// A frame list as a spec both render and the engines read: ascending step-1 integer runs of
// three or more as A-B, every other frame listed.
std::string CompactSpec(const std::vector<double>& frames, size_t begin, size_t end) {
  std::string spec;
  for (size_t i = begin; i < end;) {
    size_t j = i;
    while (j + 1 < end && IsInteger(frames[i]) && frames[j + 1] == frames[j] + 1) ++j;
    spec += spec.empty() ? "" : ",";
    if (j >= i + 2) {
      spec += FrameText(frames[i]) + "-" + FrameText(frames[j]);
      i = j + 1;
    } else {
      spec += FrameText(frames[i]);
      ++i;
    }
  }
  return spec;
}

// POSIX shell quoting: bare when only safe characters, else single quotes.
std::string ShellQuote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-+=./:,@%") == std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string XmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Job names become OpenCue NMTOKENs and file names: letters, digits, '.', '_', '-'.
std::string SafeName(const std::string& s) {
  std::string out;
  for (char c : s)
    out +=
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' ? c : '_';
  return out.empty() ? "hdstylized" : out;
}

// --stats FILE for the task whose first frame is `first` (a frame or an engine's token).
std::string TaskStatsPath(const std::string& statsFile, const std::string& first) {
  const fs::path p(statsFile);
  return (p.parent_path() / (p.stem().string() + "." + first + p.extension().string())).string();
}

std::string Join(const std::vector<std::string>& words, const std::string& sep) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : sep) + w;
  return s;
}

std::string SelfExecutable() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("hdstylized") : self.string();
}

// Runs `command` through the shell; its output (stdout and stderr) in *output.
int RunCapture(const std::string& command, std::string* output) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output->append(buffer, n);
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Job {
  std::vector<double> frames;
  std::vector<std::pair<size_t, size_t>> chunks;  // [begin, end) into frames
  std::string executable, stage, output, outDir, cacheDir, name;
};

// The render command of one task without its --frames and --stats (which each engine spells
// its own way), each word shell-quoted. The executable is this one, by absolute path: farm
// hosts run the same install.
std::vector<std::string> RenderWords(const SubmitOptions& o, const Job& job) {
  std::vector<std::string> words = {ShellQuote(job.executable), "render", ShellQuote(job.stage),
                                    "-o", ShellQuote(job.output)};
  for (const std::string& a : o.renderArgs) words.push_back(ShellQuote(a));
  return words;
}

std::string SlurmScript(const SubmitOptions& o, const Job& job, const std::string& logDir) {
  std::string s = "#!/bin/bash\n";
  s += "# Written by hdstylized submit: " + std::to_string(job.frames.size()) + " frames of " +
       job.stage + " in " + std::to_string(job.chunks.size()) + " tasks of up to " +
       std::to_string(o.chunk) + " frames.\n";
  s += "#SBATCH --job-name=" + job.name + "\n";
  s += "#SBATCH --array=0-" + std::to_string(job.chunks.size() - 1) +
       (o.maxRunning ? "%" + std::to_string(o.maxRunning) : "") + "\n";
  // %A: the array's job id, %a: the task index. Slurm does not expand quotes here: the log
  // folder is named without them (submit refuses one with spaces).
  s += "#SBATCH --output=" + logDir + "/" + job.name + "-%A_%a.log\n";
  s += "#SBATCH --chdir=" + job.outDir + "\n";
  s += "set -euo pipefail\n";
  s += "# One entry per task: the frames it renders.\nframes=(\n";
  for (const auto& [b, e] : job.chunks)
    s += "  " + ShellQuote(CompactSpec(job.frames, b, e)) + "\n";
  s += ")\n";
  if (!o.statsFile.empty()) {
    s += "stats=(\n";
    for (const auto& [b, e] : job.chunks)
      s += "  " + ShellQuote(TaskStatsPath(Absolute(o.statsFile), FrameText(job.frames[b]))) + "\n";
    s += ")\n";
  }
  s += "task=${SLURM_ARRAY_TASK_ID:?run me with sbatch (an array task)}\n";
  s += "# Only the first task on a host compiles the shaders; the others read Mesa's cache.\n";
  s += "export MESA_SHADER_CACHE_DIR=" + ShellQuote(job.cacheDir) + "\n";
  s += "echo \"hdstylized submit: task $task renders frames ${frames[$task]}\"\n";
  std::vector<std::string> words = RenderWords(o, job);
  words.push_back("--frames");
  words.push_back("\"${frames[$task]}\"");
  if (!o.statsFile.empty()) {
    words.push_back("--stats");
    words.push_back("\"${stats[$task]}\"");
  }
  s += "exec " + Join(words, " ") + "\n";
  return s;
}

// The frames as one arithmetic progression: its step, or 0.
double ProgressionStep(const std::vector<double>& f) {
  if (f.size() < 2) return 1;
  const double step = f[1] - f[0];
  for (size_t i = 1; i + 1 < f.size(); ++i)
    if (f[i + 1] - f[i] != step) return 0;
  return step > 0 ? step : 0;
}

std::string OpenCueSpec(const SubmitOptions& o, const Job& job, const std::string& user) {
  // OpenCue substitutes #IFRAME# (the chunk's first frame), #FRAME_END# (its last) and
  // #FRAMESPEC# (the chunk's own frames, e.g. 1-7x2) in cmd (cuebot DispatchSupportService).
  // A step-1 range renders #IFRAME#-#FRAME_END#; any other list its chunk's #FRAMESPEC#, which
  // render's --frames reads as written. rqd runs cmd as a /bin/sh script: words shell-quoted.
  const bool contiguous = ProgressionStep(job.frames) == 1;
  std::vector<std::string> words = RenderWords(o, job);
  words.push_back("--frames");
  words.push_back(contiguous ? "#IFRAME#-#FRAME_END#" : "#FRAMESPEC#");
  if (!o.statsFile.empty()) {
    words.push_back("--stats");
    words.push_back(ShellQuote(TaskStatsPath(Absolute(o.statsFile), "#IFRAME#")));
  }
  std::string x = "<?xml version=\"1.0\"?>\n";
  // The DOCTYPE pyoutline writes (outline/backend/cue.py); cuebot validates against its copy.
  x += "<!DOCTYPE spec PUBLIC \"SPI Cue  Specification Language\" "
       "\"http://localhost:8080/spcue/dtd/cjsl-1.15.dtd\">\n";
  x += "<spec>\n";
  x += "  <show>" + XmlEscape(o.show) + "</show>\n";
  x += "  <shot>" + XmlEscape(job.name) + "</shot>\n";
  x += "  <user>" + XmlEscape(user) + "</user>\n";
  x += "  <job name=\"" + XmlEscape(job.name) + "\">\n";
  x += "    <paused>False</paused>\n";
  x += "    <env>\n      <key name=\"MESA_SHADER_CACHE_DIR\">" + XmlEscape(job.cacheDir) +
       "</key>\n    </env>\n";
  x += "    <layers>\n";
  x += "      <layer name=\"render\" type=\"Render\">\n";
  x += "        <cmd>" + XmlEscape(Join(words, " ")) + "</cmd>\n";
  x += "        <range>" + XmlEscape(CompactSpec(job.frames, 0, job.frames.size())) + "</range>\n";
  x += "        <chunk>" + std::to_string(o.chunk) + "</chunk>\n";
  x += "        <services>\n          <service>shell</service>\n        </services>\n";
  x += "      </layer>\n";
  x += "    </layers>\n";
  x += "  </job>\n";
  x += "</spec>\n";
  return x;
}

// Deadline's CommandLine plugin splits Arguments like a command line: double quotes group.
std::string DeadlineQuote(const std::string& s) {
  return s.find_first_of(" \t") == std::string::npos ? s : "\"" + s + "\"";
}

bool DeadlineFiles(const SubmitOptions& o, const Job& job, std::string* jobInfo,
                   std::string* pluginInfo, std::string* error) {
  // Deadline names a task by its first and last frame (<STARTFRAME>, <ENDFRAME>): frames in
  // steps of S read back as <STARTFRAME>-<ENDFRAME>xS; other lists only as single frames.
  const double step = ProgressionStep(job.frames);
  std::string framesArg;
  if (step > 0 && IsInteger(step))
    framesArg = "<STARTFRAME>-<ENDFRAME>" + (step == 1 ? std::string() : "x" + FrameText(step));
  else if (o.chunk == 1)
    framesArg = "<STARTFRAME>";
  else
    return *error = "--engine deadline: --chunk " + std::to_string(o.chunk) +
                    " needs frames in "
                    "even steps (a Deadline task is named by its first and last frame only); "
                    "use --chunk 1 for '" +
                    o.frames + "'",
           false;
  std::vector<std::string> args = {"render", DeadlineQuote(job.stage), "-o",
                                   DeadlineQuote(job.output)};
  for (const std::string& a : o.renderArgs) args.push_back(DeadlineQuote(a));
  args.push_back("--frames");
  args.push_back(framesArg);
  if (!o.statsFile.empty()) {
    args.push_back("--stats");
    args.push_back(DeadlineQuote(TaskStatsPath(Absolute(o.statsFile), "<STARTFRAME>")));
  }
  const fs::path out(job.output);
  *jobInfo = "Plugin=CommandLine\n";
  *jobInfo += "Name=" + job.name + "\n";
  *jobInfo += "Frames=" + CompactSpec(job.frames, 0, job.frames.size()) + "\n";
  *jobInfo += "ChunkSize=" + std::to_string(o.chunk) + "\n";
  *jobInfo += "OutputDirectory0=" + out.parent_path().string() + "\n";
  *jobInfo += "OutputFilename0=" + out.filename().string() + "\n";
  *jobInfo += "EnvironmentKeyValue0=MESA_SHADER_CACHE_DIR=" + job.cacheDir + "\n";
  *pluginInfo = "Executable=" + job.executable + "\n";
  *pluginInfo += "Arguments=" + Join(args, " ") + "\n";
  *pluginInfo += "Shell=default\n";
  *pluginInfo += "ShellExecute=False\n";
  *pluginInfo += "StartupDirectory=" + job.outDir + "\n";
  return true;
}

std::string UserName() {
  const char* user = std::getenv("USER");
  if (user && *user) return user;
  return ::getuid() == 0 ? "root" : "user" + std::to_string(::getuid());
}

// Writes each (path, text) atomically after checking none is an input or an output frame.
bool WriteJobFiles(const std::vector<std::pair<std::string, std::string>>& files,
                   const std::vector<OutputTarget>& frameOutputs,
                   const std::vector<StageFile>& inputs, std::string* error) {
  std::vector<OutputTarget> targets = frameOutputs;
  for (const auto& f : files) {
    if (!CheckReplaceable(f.first, error)) return false;
    targets.push_back({f.first, "--job-file"});
  }
  if (!CheckOutputTargets(targets, inputs, error)) return false;
  for (const auto& f : files)
    if (!WriteTextFileAtomic(f.first, f.second, error)) return false;
  return true;
}

}  // namespace

int RunSubmit(int argc, char** argv) {
  SubmitOptions o;
  if (!ParseSubmitArgs(argc, argv, &o)) {
    std::fputs(kSubmitUsage, stderr);
    return 2;
  }
  Job job;
  job.executable = SelfExecutable();
  job.stage = Absolute(o.stage);
  job.output = Absolute(o.output);
  job.outDir = fs::path(job.output).parent_path().string();
  job.cacheDir = (fs::path(job.outDir) / ".hdstylized-shader-cache").string();
  job.name = SafeName(o.name.empty() ? "hdstylized-" + fs::path(o.stage).stem().string() : o.name);

  // Every task must accept what it is given: the render options are read as render reads them.
  std::vector<std::string> check = {"render", job.stage, "-o", job.output, "--frames", o.frames};
  check.insert(check.end(), o.renderArgs.begin(), o.renderArgs.end());
  if (!o.statsFile.empty()) check.insert(check.end(), {"--stats", Absolute(o.statsFile)});
  std::vector<char*> checkArgv;
  for (std::string& a : check) checkArgv.push_back(a.data());
  if (!CheckRenderArgs(int(checkArgv.size()), checkArgv.data())) {
    std::fputs(kSubmitUsage, stderr);
    return 2;
  }

  std::string error;
  if (!ParseFrameSpec(o.frames, &job.frames, &error)) {
    std::fprintf(stderr, "hdstylized submit: --frames: %s\n", error.c_str());
    return 2;
  }
  if (o.engine != Engine::Slurm)
    for (double f : job.frames)
      if (!IsInteger(f)) {
        std::fprintf(stderr,
                     "hdstylized submit: --engine %s: frame %s is not an integer (%s numbers "
                     "frames by integers; --engine slurm renders any frame)\n",
                     o.engineName.c_str(), FrameText(f).c_str(),
                     o.engine == Engine::OpenCue ? "OpenCue" : "Deadline");
        return 2;
      }
  for (size_t b = 0; b < job.frames.size(); b += size_t(o.chunk))
    job.chunks.push_back({b, std::min(job.frames.size(), b + size_t(o.chunk))});
  OutputPattern pattern;
  if (!MakeOutputPattern(job.output, job.frames, &pattern, &error))
    return ReportError("submit", error), 2;
  if (!CheckWritable(job.output, &error)) return ReportError("submit", error);
  if (o.engine == Engine::Slurm && job.outDir.find_first_of(" \t\n'\"") != std::string::npos)
    return ReportError("submit", "the output folder '" + job.outDir +
                                     "' holds a space or quote, which #SBATCH lines cannot carry");

  // The stage is opened once here, so that a task never finds it unreadable and no job file or
  // frame overwrites a file it reads.
  Diagnostics diag;
  std::unique_ptr<Stage> stage = OpenStage(job.stage, diag, o.open);
  PrintDiagnostics(diag);
  if (!stage) return 1;
  std::vector<OutputTarget> frameOutputs;
  for (double frame : job.frames) frameOutputs.push_back({pattern.PathForFrame(frame), "-o"});
  const std::vector<StageFile> inputs = FilesReadByStage(*stage);

  const std::string base =
      o.jobFile.empty() ? (fs::path(job.outDir) / job.name).string() : Absolute(o.jobFile);
  std::vector<std::pair<std::string, std::string>> files;
  const std::string logDir = (fs::path(job.outDir) / "logs").string();
  if (o.engine == Engine::Slurm) {
    files.push_back({o.jobFile.empty() ? base + ".sbatch" : base, SlurmScript(o, job, logDir)});
  } else if (o.engine == Engine::OpenCue) {
    files.push_back(
        {o.jobFile.empty() ? base + ".cue.xml" : base, OpenCueSpec(o, job, UserName())});
  } else {
    std::string jobInfo, pluginInfo;
    if (!DeadlineFiles(o, job, &jobInfo, &pluginInfo, &error))
      return ReportError("submit", error), 2;
    // --job-file names the job info file; the plugin info goes beside it.
    const std::string stem =
        o.jobFile.empty() ? base : (fs::path(base).parent_path() / fs::path(base).stem()).string();
    files.push_back({o.jobFile.empty() ? base + ".job_info.job" : base, jobInfo});
    files.push_back({stem + ".plugin_info.job", pluginInfo});
  }
  if (!WriteJobFiles(files, frameOutputs, inputs, &error)) return ReportError("submit", error);
  std::error_code ec;
  fs::create_directories(job.cacheDir, ec);
  if (o.engine == Engine::Slurm) fs::create_directories(logDir, ec);
  if (ec) return ReportError("submit", "cannot create '" + job.cacheDir + "': " + ec.message());

  std::fprintf(stderr, "hdstylized submit: %zu frames in %zu tasks of up to %d frames: wrote %s\n",
               job.frames.size(), job.chunks.size(), o.chunk,
               files.size() == 1 ? files[0].first.c_str()
                                 : (files[0].first + " and " + files[1].first).c_str());
  if (o.engine == Engine::OpenCue) {
    std::fprintf(stderr,
                 "hdstylized submit: submit it with pycue: python3 -c \"import opencue; "
                 "opencue.api.launchSpec(open('%s').read())\"\n",
                 files[0].first.c_str());
    return 0;
  }
  if (o.engine == Engine::Deadline) {
    std::fprintf(stderr, "hdstylized submit: submit it with: deadlinecommand %s %s\n",
                 ShellQuote(files[0].first).c_str(), ShellQuote(files[1].first).c_str());
    return 0;
  }
  if (o.dryRun) {
    std::fprintf(stderr, "hdstylized submit: --dry-run: not submitted (sbatch %s submits it)\n",
                 ShellQuote(files[0].first).c_str());
    return 0;
  }
  std::string out;
  const int rc = RunCapture("sbatch --parsable " + ShellQuote(files[0].first), &out);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (rc != 0)
    return ReportError("submit", rc == 127
                                     ? "sbatch not found (is Slurm installed? --dry-run "
                                       "writes the script only)"
                                     : "sbatch failed (exit " + std::to_string(rc) + "): " + out);
  // --parsable prints "jobid" or "jobid;cluster".
  const std::string id = out.substr(0, out.find(';'));
  std::printf("%s\n", id.c_str());
  std::fprintf(stderr, "hdstylized submit: Slurm job %s; task logs in %s/%s-%s_<task>.log\n",
               id.c_str(), logDir.c_str(), job.name.c_str(), id.c_str());
  return 0;
}

}  // namespace hds
