// `hdstylized submit` for the three engines with --dry-run (tests/farm/slurm_farm_test.sh runs
// a real Slurm), and `render --skip-existing`. Each job file is checked by what its engine would
// do with it: the Slurm script is run as each array task, the OpenCue and Deadline commands
// are run with their frame tokens substituted as cuebot and the CommandLine plugin substitute
// them, and the files are validated against the engines' own definitions: the OpenCue XML
// against OpenCue's cjsl DTD (xmllint), the Deadline keys against the documented keys.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "tests/cli/run_hds.h"

namespace hds::test {
namespace {

namespace fs = std::filesystem;

const char* kStage = "stages/demo.usda";
const char* kRes = "48x27";
const char* kDtd = "tests/data/external/opencue/cjsl-1.15.dtd";

// Runs `command` through sh; its exit code, with stdout and stderr in *output.
int Shell(const std::string& command, std::string* output = nullptr) {
  std::string text;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buffer[4096];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) text.append(buffer, n);
  const int status = ::pclose(pipe);
  if (output) *output = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// key=value lines; `order` gets the keys as written.
std::map<std::string, std::string> ReadKeyValues(const std::string& path,
                                                 std::vector<std::string>* order = nullptr) {
  std::map<std::string, std::string> kv;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    kv[line.substr(0, eq)] = line.substr(eq + 1);
    if (order) order->push_back(line.substr(0, eq));
  }
  return kv;
}

// What one <tag>...</tag> holds, XML entities decoded (the few XmlEscape writes).
std::string XmlText(const std::string& xml, const std::string& tag) {
  const size_t open = xml.find("<" + tag + ">");
  const size_t close = xml.find("</" + tag + ">");
  if (open == std::string::npos || close == std::string::npos) return "";
  std::string s = xml.substr(open + tag.size() + 2, close - open - tag.size() - 2);
  for (auto [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}})
    s = Replace(s, from, to);
  return s;
}

// The regular files under `dir`, relative to it.
std::set<std::string> FilesUnder(const std::string& dir) {
  std::set<std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.insert(fs::relative(e.path(), dir).string());
  return files;
}

class Submit : public ScratchTest {
 protected:
  std::string Pattern() const { return Out("demo.####.png"); }
  std::string Frame(int f) const {
    char name[32];
    std::snprintf(name, sizeof name, "demo.%04d.png", f);
    return Out(name);
  }
  // The frame numbers with a file in the scratch folder.
  std::vector<int> FramesOnDisk() const {
    std::vector<int> frames;
    for (int f = -20; f <= 60; ++f)
      if (fs::exists(Frame(f))) frames.push_back(f);
    return frames;
  }
  void RemoveFrames() const {
    for (int f : FramesOnDisk()) fs::remove(Frame(f));
  }
  RunResult SubmitDryRun(const std::string& engine, const std::string& frames, int chunk,
                         std::vector<std::string> more = {}) const {
    std::vector<std::string> args = {"submit",   kStage, "-o",        Pattern(),
                                     "--frames", frames, "--chunk",   std::to_string(chunk),
                                     "--engine", engine, "--dry-run", "--res",
                                     kRes};
    args.insert(args.end(), more.begin(), more.end());
    return RunHds(args);
  }
};

using Frames = std::vector<int>;

TEST_F(Submit, SlurmScriptRendersEachChunkAsOneArrayTask) {
  const RunResult r = SubmitDryRun("slurm", "1-10", 4);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string script = Out("hdstylized-demo.sbatch");
  EXPECT_NE(r.output.find("10 frames in 3 tasks of up to 4 frames: wrote " + script),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("--dry-run: not submitted"), std::string::npos) << r.output;
  EXPECT_TRUE(FramesOnDisk().empty()) << "a dry run rendered";
  const std::string text = ReadBytes(script);
  EXPECT_NE(text.find("#SBATCH --array=0-2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("#SBATCH --output=" + Out("logs") + "/hdstylized-demo-%A_%a.log"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("export MESA_SHADER_CACHE_DIR=" + Out(".hdstylized-shader-cache")),
            std::string::npos)
      << text;
  EXPECT_TRUE(fs::is_directory(Out(".hdstylized-shader-cache")));
  EXPECT_TRUE(fs::is_directory(Out("logs")));

  // Run as Slurm runs it, one array task at a time, from another folder (paths are absolute).
  const std::vector<Frames> expected = {{1, 2, 3, 4}, {5, 6, 7, 8}, {9, 10}};
  std::set<std::string> firstTaskCache;
  for (int task = 0; task < 3; ++task) {
    RemoveFrames();
    std::string out;
    ASSERT_EQ(
        Shell("cd / && SLURM_ARRAY_TASK_ID=" + std::to_string(task) + " bash " + script, &out), 0)
        << out;
    EXPECT_EQ(FramesOnDisk(), expected[task]) << "task " << task << ":\n" << out;
    // Only the first task compiles: the others find every program in the cache, so Mesa
    // writes no entry for them (a miss would add one).
    const std::set<std::string> cache = FilesUnder(Out(".hdstylized-shader-cache"));
    if (task == 0) firstTaskCache = cache;
    EXPECT_EQ(cache, firstTaskCache) << "task " << task << " compiled a program again";
  }
  EXPECT_FALSE(firstTaskCache.empty()) << "Mesa wrote no shader cache where the tasks were told to";
}

TEST_F(Submit, SlurmScriptKeepsTheOrderAndFractionsOfAFrameList) {
  const RunResult r = SubmitDryRun("slurm", "12,3,5-7,2.5", 3);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string text = ReadBytes(Out("hdstylized-demo.sbatch"));
  EXPECT_NE(text.find("frames=(\n  12,3,5\n  6,7,2.5\n)"), std::string::npos) << text;
}

TEST_F(Submit, RenderOptionsArePassedOnAndPathsMadeAbsolute) {
  const fs::path cwd = fs::current_path();
  const RunResult r = SubmitDryRun("slurm", "1-2", 1,
                                   {"--supersample", "2", "--strict", "--skip-existing", "--stats",
                                    Out("stats.json"), "--allow-asset-path", "stages"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string text = ReadBytes(Out("hdstylized-demo.sbatch"));
  EXPECT_NE(text.find(" render " + (cwd / kStage).string() + " -o '" + Pattern() + "'" +
                      " --res 48x27 --supersample 2 --strict --skip-existing"
                      " --allow-asset-path " +
                      (cwd / "stages").string()),
            std::string::npos)
      << text;
  // One --stats file per task, named by its first frame.
  std::string out;
  ASSERT_EQ(Shell("SLURM_ARRAY_TASK_ID=1 bash " + Out("hdstylized-demo.sbatch"), &out), 0) << out;
  const nlohmann::json stats = nlohmann::json::parse(ReadBytes(Out("stats.2.json")));
  ASSERT_EQ(stats["frames"].size(), 1u);
  EXPECT_EQ(stats["frames"][0]["frame"], 2.0);
}

TEST_F(Submit, MaxRunningThrottlesTheArray) {
  const RunResult r = SubmitDryRun("slurm", "1-48", 8, {"--max-running", "1"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(ReadBytes(Out("hdstylized-demo.sbatch")).find("#SBATCH --array=0-5%1\n"),
            std::string::npos);
}

TEST_F(Submit, OpenCueSpecValidatesAgainstTheCjslDtdAndItsCommandRendersAChunk) {
  const RunResult r = SubmitDryRun("opencue", "1-10", 4);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string spec = Out("hdstylized-demo.cue.xml");
  std::string out;
  ASSERT_EQ(Shell("xmllint --noout --dtdvalid " + std::string(kDtd) + " " + spec, &out), 0)
      << out << ReadBytes(spec);
  const std::string xml = ReadBytes(spec);
  EXPECT_NE(xml.find("<layer name=\"render\" type=\"Render\">"), std::string::npos) << xml;
  EXPECT_EQ(XmlText(xml, "range"), "1-10");
  EXPECT_EQ(XmlText(xml, "chunk"), "4");
  EXPECT_EQ(XmlText(xml, "service"), "shell");
  EXPECT_NE(xml.find("<key name=\"MESA_SHADER_CACHE_DIR\">" + Out(".hdstylized-shader-cache")),
            std::string::npos)
      << xml;
  const std::string cmd = XmlText(xml, "cmd");
  ASSERT_NE(cmd.find("--frames #IFRAME#-#FRAME_END#"), std::string::npos) << cmd;
  // cuebot's substitution for the chunk starting at 9: #IFRAME# 9, #FRAME_END# 10 (the last).
  ASSERT_EQ(Shell(Replace(Replace(cmd, "#IFRAME#", "9"), "#FRAME_END#", "10"), &out), 0) << out;
  EXPECT_EQ(FramesOnDisk(), (Frames{9, 10}));
}

TEST_F(Submit, OpenCueStepsAndListsUseTheChunksFrameSpec) {
  const RunResult r = SubmitDryRun("opencue", "1-9x2", 2);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string xml = ReadBytes(Out("hdstylized-demo.cue.xml"));
  EXPECT_EQ(XmlText(xml, "range"), "1,3,5,7,9");
  const std::string cmd = XmlText(xml, "cmd");
  ASSERT_NE(cmd.find("--frames #FRAMESPEC#"), std::string::npos) << cmd;
  // cuebot's FrameSet.getChunk spells the chunk {5, 7} as 5-7x2.
  std::string out;
  ASSERT_EQ(Shell(Replace(cmd, "#FRAMESPEC#", "5-7x2"), &out), 0) << out;
  EXPECT_EQ(FramesOnDisk(), (Frames{5, 7}));
}

// The DTD check can fail: a layer without its chunk is refused.
TEST_F(Submit, TheDtdCheckRefusesASpecWithoutChunk) {
  ASSERT_EQ(SubmitDryRun("opencue", "1-10", 4).exitCode, 0);
  std::string xml = ReadBytes(Out("hdstylized-demo.cue.xml"));
  xml = std::regex_replace(xml, std::regex("<chunk>4</chunk>"), "");
  Write("broken.xml", xml);
  std::string out;
  EXPECT_NE(
      Shell("xmllint --noout --dtdvalid " + std::string(kDtd) + " " + Out("broken.xml"), &out), 0)
      << out;
}

// The keys Thinkbox documents (tests/farm/deadline_keys.txt says where from).
std::set<std::string> DocumentedKeys(const std::string& section) {
  std::set<std::string> keys;
  std::ifstream in("tests/farm/deadline_keys.txt");
  std::string line, current;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      current = line.substr(1, line.find(']') - 1);
      continue;
    }
    if (current == section) keys.insert(line);
  }
  return keys;
}

// OutputDirectory0 -> OutputDirectory#: the documentation's spelling of numbered keys.
std::string NumberedKey(const std::string& key) {
  return std::regex_replace(key, std::regex("[0-9]+$"), "#");
}

TEST_F(Submit, DeadlineFilesUseOnlyDocumentedKeysAndTheirArgumentsRenderATask) {
  const RunResult r = SubmitDryRun("deadline", "1-10", 4);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string jobFile = Out("hdstylized-demo.job_info.job");
  const std::string pluginFile = Out("hdstylized-demo.plugin_info.job");
  EXPECT_NE(r.output.find("deadlinecommand " + jobFile + " " + pluginFile), std::string::npos)
      << r.output;
  const std::set<std::string> jobKeys = DocumentedKeys("JobInfo");
  const std::set<std::string> pluginKeys = DocumentedKeys("CommandLine");
  ASSERT_GT(jobKeys.size(), 20u);
  ASSERT_GT(pluginKeys.size(), 3u);
  std::vector<std::string> written;
  const auto job = ReadKeyValues(jobFile, &written);
  for (const std::string& key : written)
    EXPECT_TRUE(jobKeys.count(NumberedKey(key))) << "undocumented job info key " << key;
  written.clear();
  const auto plugin = ReadKeyValues(pluginFile, &written);
  for (const std::string& key : written)
    EXPECT_TRUE(pluginKeys.count(key)) << "undocumented CommandLine plugin key " << key;

  EXPECT_EQ(job.at("Plugin"), "CommandLine");
  EXPECT_EQ(job.at("Frames"), "1-10");
  EXPECT_EQ(job.at("ChunkSize"), "4");
  EXPECT_EQ(job.at("Name"), "hdstylized-demo");
  EXPECT_EQ(job.at("OutputDirectory0"), dir_.string());
  EXPECT_EQ(job.at("OutputFilename0"), "demo.####.png");
  EXPECT_EQ(job.at("EnvironmentKeyValue0"),
            "MESA_SHADER_CACHE_DIR=" + Out(".hdstylized-shader-cache"));
  const std::string args = plugin.at("Arguments");
  ASSERT_NE(args.find("--frames <STARTFRAME>-<ENDFRAME>"), std::string::npos) << args;
  // The plugin's substitution for the task of frames 5-8.
  std::string out;
  ASSERT_EQ(Shell(plugin.at("Executable") + " " +
                      Replace(Replace(args, "<STARTFRAME>", "5"), "<ENDFRAME>", "8"),
                  &out),
            0)
      << out;
  EXPECT_EQ(FramesOnDisk(), (Frames{5, 6, 7, 8}));
}

TEST_F(Submit, DeadlineStepsKeepTheirStepAndUnevenListsNeedChunksOfOne) {
  ASSERT_EQ(SubmitDryRun("deadline", "1-9x2", 2).exitCode, 0);
  EXPECT_NE(ReadKeyValues(Out("hdstylized-demo.plugin_info.job"))
                .at("Arguments")
                .find("--frames <STARTFRAME>-<ENDFRAME>x2"),
            std::string::npos);
  const RunResult uneven = SubmitDryRun("deadline", "1,5,10-12", 2);
  EXPECT_EQ(uneven.exitCode, 2) << uneven.output;
  EXPECT_NE(uneven.output.find("use --chunk 1"), std::string::npos) << uneven.output;
  const RunResult single = SubmitDryRun("deadline", "1,5,10-12", 1);
  ASSERT_EQ(single.exitCode, 0) << single.output;
  const auto job = ReadKeyValues(Out("hdstylized-demo.job_info.job"));
  EXPECT_EQ(job.at("Frames"), "1,5,10-12");
  const std::string args = ReadKeyValues(Out("hdstylized-demo.plugin_info.job")).at("Arguments");
  EXPECT_EQ(args.substr(args.size() - 21), "--frames <STARTFRAME>") << args;
}

// Usage errors: exit 2, one message naming the problem, nothing written.
TEST_F(Submit, UsageErrorsExit2BeforeWritingAnything) {
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"submit", kStage, "-o", Pattern(), "--frames", "1-4"}, "missing --engine"},
      {{"submit", kStage, "-o", Pattern(), "--engine", "slurm"}, "missing --frames"},
      {{"submit", kStage, "--frames", "1-4", "--engine", "slurm"}, "missing -o OUTPUT"},
      {{"submit", "-o", Pattern(), "--frames", "1-4", "--engine", "slurm"}, "missing STAGE"},
      {{"submit", kStage, "-o", Pattern(), "--frames", "1-4", "--engine", "pbs"},
       "--engine expects slurm, opencue or deadline, got 'pbs'"},
      {{"submit", kStage, "-o", Pattern(), "--frames", "4-x", "--engine", "slurm"}, "'4-x'"},
      {{"submit", kStage, "-o", Pattern(), "--frames", "1-4", "--chunk", "0", "--engine", "slurm"},
       "--chunk expects an integer in 1.."},
      {{"submit", kStage, "-o", Pattern(), "--frames", "1-4", "--engine", "slurm", "--res", "0x9"},
       "--res expects WxH"},
      {{"submit", kStage, "-o", Pattern(), "--frames", "1-4", "--engine", "slurm", "--bogus"},
       "unknown option '--bogus'"},
      {{"submit", kStage, "-o", Out("one.png"), "--frames", "1-4", "--engine", "slurm"},
       "has no frame number"},
      {{"submit", kStage, "-o", Pattern(), "--frames", "1-2x0.5", "--engine", "opencue"},
       "frame 1.5 is not an integer"},
      {{"submit", kStage, "-o", Pattern(), "--frames", "1-4", "--engine", "deadline",
        "--max-running", "2"},
       "--max-running is a Slurm option"},
  };
  for (const Case& c : cases) {
    const RunResult r = RunHds(c.args);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << "no '" << c.says << "' in:\n"
                                                        << r.output;
    EXPECT_TRUE(Files().empty()) << r.output;
  }
}

TEST_F(Submit, AStageThatCannotBeReadAndAJobFileThatIsAnInputAreRefused) {
  RunResult r = RunHds({"submit", Out("nope.usda"), "-o", Pattern(), "--frames", "1-4", "--engine",
                        "slurm", "--dry-run"});
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("nope.usda"), std::string::npos) << r.output;
  EXPECT_TRUE(Files().empty());

  const std::string stage = Write("stage.usda", ReadBytes(kStage));
  r = RunHds({"submit", stage, "-o", Pattern(), "--frames", "1-4", "--engine", "opencue",
              "--job-file", stage});
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("stage.usda"), std::string::npos) << r.output;
  EXPECT_EQ(ReadBytes(stage), ReadBytes(kStage)) << "the stage was overwritten";
  EXPECT_EQ(Files(), (std::set<std::string>{"stage.usda"}));
}

TEST_F(Submit, SlurmWithoutSbatchSaysSo) {
  // PATH without sbatch: the script is written, the submission fails with a clear message.
  const char* path = std::getenv("PATH");
  const std::string saved = path ? path : "";
  ::setenv("PATH", "/nonexistent", 1);
  const RunResult r =
      RunHds({"submit", kStage, "-o", Pattern(), "--frames", "1-4", "--engine", "slurm"});
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("sbatch not found"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(Out("hdstylized-demo.sbatch")));
}

// render --skip-existing: a frame whose file exists is left as it is, whatever it holds; a
// temporary beside a missing frame does not count.
TEST_F(Submit, RenderSkipExistingRendersOnlyMissingFrames) {
  ASSERT_EQ(RunHds({"render", kStage, "--frames", "1-3", "--res", kRes, "-o", Pattern()}).exitCode,
            0);
  const std::string frame2 = ReadBytes(Frame(2));
  fs::remove(Frame(2));
  Write("demo.0001.png", "kept as it is");
  Write(".demo.0002.tmp-1-abcdef", "a temporary of an interrupted write");
  const RunResult r = RunHds({"render", kStage, "--frames", "1-3", "--res", kRes, "-o", Pattern(),
                              "--skip-existing", "--stats", Out("stats.json")});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("frame 1: skipped (--skip-existing), " + Frame(1) + " exists"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("frame 3: skipped"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("frame 2: skipped"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("-> " + Frame(2)), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--skip-existing: 2 of 3 frames skipped"), std::string::npos) << r.output;
  EXPECT_EQ(ReadBytes(Frame(1)), "kept as it is");
  EXPECT_EQ(ReadBytes(Frame(2)), frame2) << "frame 2 rendered after skips differs";
  const nlohmann::json stats = nlohmann::json::parse(ReadBytes(Out("stats.json")));
  EXPECT_EQ(stats["skippedFrames"], nlohmann::json::parse("[1.0, 3.0]"));
  ASSERT_EQ(stats["frames"].size(), 1u);
  EXPECT_EQ(stats["frames"][0]["frame"], 2.0);
}

TEST_F(Submit, RenderWithoutSkipExistingReplacesFrames) {
  Write("demo.0001.png", "old");
  ASSERT_EQ(RunHds({"render", kStage, "--frames", "1", "--res", kRes, "-o", Pattern()}).exitCode,
            0);
  EXPECT_NE(ReadBytes(Frame(1)), "old");
}

}  // namespace
}  // namespace hds::test
