// `hdstylized` as a user runs it: a corpus of malformed stages (tests/cli/malformed/) never
// crashes the binary, every failure names the file (and line/prim) and exits 1 without leaving
// an output or temporary file, usable remainders render with the problem reported, and the
// options behave as the usage text says.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "tests/cli/run_hds.h"
#include "tools/image_writer.h"

namespace fs = std::filesystem;

namespace {

using hds::test::RunHds;
using hds::test::RunResult;

const std::string kMalformed = "tests/cli/malformed/";

// A fresh empty directory per test.
class Cli : public hds::test::ScratchTest {};

struct BadCase {
  const char* file;
  std::vector<std::string> mustSay;  // substrings of the message (besides the file name)
};

// The stage cannot be used: exit 1, one clear error, no image and no temp file.
const BadCase kUnusable[] = {
    {"truncated.usda", {":12:", "/World/Quad", "expected ')'", "end of file"}},
    {"unbalanced_braces.usda", {":11:", "expected '}'", "prim 'World'", "line 3"}},
    {"unterminated_string.usda", {":3:", "unterminated string", "closing '\"'"}},
    {"binary_garbage.usda", {":1:1:", "expected the '#usda 1.0' header"}},
    {"empty.usda", {"expected the '#usda 1.0' header", "end of file"}},
    {"usdc_magic.usd", {"crate file, bootstrap", "crate version 0.0.0 is older"}},
    {"directory_stage.usda", {"not a regular file"}},
    {"truncated.gltf", {"not a readable glTF file", "parse error"}},
    {"mesh_index_oob.gltf", {"not a readable glTF file", "indices"}},
    {"truncated.mtlx", {"truncated.mtlx:4:", "not a well-formed MaterialX (XML) document"}},
};

TEST_F(Cli, UnusableStagesFailWithTheFileNamedAndNoOutput) {
  for (const BadCase& c : kUnusable) {
    SCOPED_TRACE(c.file);
    const std::string stage = kMalformed + c.file;
    for (const char* command : {"render", "inspect"}) {
      SCOPED_TRACE(command);
      RunResult r = std::string(command) == "render"
                        ? RunHds({"render", stage, "-o", Out("out.png"), "--res", "64x64"})
                        : RunHds({"inspect", stage});
      EXPECT_NO_SIGNAL(r);
      EXPECT_EQ(r.exitCode, 1) << r.output;
      EXPECT_NE(r.output.find(stage), std::string::npos) << r.output;
      EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
      for (const std::string& s : c.mustSay)
        EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
      EXPECT_EQ(r.output.find("frame "), std::string::npos) << "rendering started:\n" << r.output;
      EXPECT_TRUE(Files().empty()) << "left a file behind: " << *Files().begin();
    }
  }
}

// True when the PNG has pixels that are not background (alpha > 0).
size_t CoveredPixels(const std::string& png) {
  hds::LoadedImage img;
  std::string error;
  if (!hds::ReadImage(png, &img, &error)) {
    ADD_FAILURE() << error;
    return 0;
  }
  const hds::ImageChannel* a = img.Find("A");
  if (!a) {
    ADD_FAILURE() << "no alpha channel in " << png;
    return 0;
  }
  size_t n = 0;
  for (float v : a->values) n += v > 0.5f;
  return n;
}

// A broken part of a usable stage: reported (file, line, prim, what was expected), skipped, and
// the rest renders (exit 0, one image). inspect reports the same error and, as its usage says,
// exits 1 while still printing the tree.
struct PartialCase {
  const char* file;
  std::vector<std::string> mustSay;
  bool restHasGeometry;  // a valid Quad renders beside the broken part
};

const PartialCase kPartial[] = {
    {"index_out_of_range.usda",
     {":8:", "/World/Bad", "faceVertexIndices[3] = 99", "'points' has 4 entries"},
     true},
    {"huge_count.usda", {":7:", "/World/Huge", "sum to 2147483647", "has 4 entries"}, true},
    {"wrong_types.usda", {":7:9:", "/World/Quad", "expected int[]", "found a string"}, false},
    {"missing_reference.usda", {":5:", "/World/Gone", "does_not_exist.usda", "no such file"}, true},
    {"cycle_a.usda", {"cycle_b.usda:3:", "/World", "composition cycle"}, false},
};

TEST_F(Cli, BrokenPartsAreReportedAndTheRestRenders) {
  for (const PartialCase& c : kPartial) {
    SCOPED_TRACE(c.file);
    const std::string stage = kMalformed + c.file;
    RunResult r = RunHds({"render", stage, "-o", Out("out.png"), "--res", "64x64"});
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    for (const std::string& s : c.mustSay)
      EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
    EXPECT_EQ(Files(), std::set<std::string>{"out.png"});
    if (c.restHasGeometry && Files().count("out.png")) {
      EXPECT_GT(CoveredPixels(Out("out.png")), 50u);
    }
    fs::remove(Out("out.png"));

    RunResult i = RunHds({"inspect", stage});
    EXPECT_NO_SIGNAL(i);
    EXPECT_EQ(i.exitCode, 1) << i.output;
    EXPECT_NE(i.output.find("prims:"), std::string::npos) << i.output;
    for (const std::string& s : c.mustSay)
      EXPECT_NE(i.output.find(s), std::string::npos) << s << "\n" << i.output;
  }
}

TEST_F(Cli, MissingTextureIsReportedAndTheMeshStillRenders) {
  const std::string stage = kMalformed + "missing_texture.usda";
  RunResult r = RunHds({"render", stage, "-o", Out("out.png"), "--res", "64x64"});
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("no_such_texture.png"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cannot read texture"), std::string::npos) << r.output;
  ASSERT_EQ(Files(), std::set<std::string>{"out.png"});
  EXPECT_GT(CoveredPixels(Out("out.png")), 50u);
}

TEST_F(Cli, SeveralFramesIntoOneFileIsAnErrorBeforeRendering) {
  RunResult r = RunHds(
      {"render", "stages/demo.usda", "--frames", "1-3", "-o", Out("out.png"), "--res", "64x64"});
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("no frame number"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("3 frames"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("frame 1:"), std::string::npos) << r.output;
  EXPECT_TRUE(Files().empty());
}

TEST_F(Cli, UnwritableOutputDirectoryFailsBeforeRendering) {
  std::ofstream(Out("plainfile")) << "x";
  // A regular file as the output directory: unwritable even for root (who ignores modes).
  for (const std::string& out : {Out("plainfile") + "/out.png", Out("missing") + "/out.####.exr"}) {
    SCOPED_TRACE(out);
    RunResult r =
        RunHds({"render", "stages/demo.usda", "--frames", "1-48", "-o", out, "--res", "64x64"});
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find(out), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("frame "), std::string::npos) << "rendering started:\n" << r.output;
  }
  EXPECT_EQ(Files(), std::set<std::string>{"plainfile"});
}

TEST_F(Cli, UnknownOptionIsAUsageError) {
  RunResult r = RunHds({"render", "stages/demo.usda", "-o", Out("out.png"), "--bogus"});
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("unknown option '--bogus'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("usage: hdstylized render"), std::string::npos) << r.output;
  EXPECT_TRUE(Files().empty());

  RunResult m = RunHds({"frobnicate"});
  EXPECT_EQ(m.exitCode, 2) << m.output;
  EXPECT_NE(m.output.find("unknown command 'frobnicate'"), std::string::npos) << m.output;
  RunResult i = RunHds({"inspect", "stages/demo.usda", "--bogus"});
  EXPECT_EQ(i.exitCode, 2) << i.output;
  EXPECT_NE(i.output.find("usage: hdstylized inspect"), std::string::npos) << i.output;
}

TEST_F(Cli, EglInfoPrintsTheRenderer) {
  RunResult r = RunHds({"render", "--egl-info"});
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("vendor: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("renderer: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("version: 4."), std::string::npos) << r.output;
}

TEST_F(Cli, FramesWithAovsAndStats) {
  RunResult r =
      RunHds({"render", "stages/demo.usda", "--frames", "1-3", "-o", Out("out.####.exr"), "--aov",
              "color,depth,normal,id", "--stats", Out("s.json"), "--res", "64x48"});
  EXPECT_NO_SIGNAL(r);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(Files(),
            (std::set<std::string>{"out.0001.exr", "out.0002.exr", "out.0003.exr", "s.json"}));
  for (int f = 1; f <= 3; ++f) {
    SCOPED_TRACE(f);
    hds::LoadedImage img;
    std::string error;
    ASSERT_TRUE(hds::ReadImage(Out("out.000" + std::to_string(f) + ".exr"), &img, &error)) << error;
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 48);
    for (const char* ch : {"R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "id"})
      EXPECT_TRUE(img.Find(ch)) << "missing channel " << ch;
    EXPECT_EQ(img.metadata["hds:frame"], std::to_string(f));
    // The creature covers part of the frame: ids and depth where alpha is.
    const hds::ImageChannel* id = img.Find("id");
    const hds::ImageChannel* z = img.Find("Z");
    ASSERT_TRUE(id && z);
    size_t withId = 0;
    for (size_t p = 0; p < id->uintValues.size(); ++p)
      if (id->uintValues[p] > 0) {
        ++withId;
        EXPECT_GT(z->values[p], 0.0f);
      }
    EXPECT_GT(withId, 100u);
    EXPECT_LT(withId, size_t(64 * 48));
  }
  std::ifstream in(Out("s.json"));
  nlohmann::json stats = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(stats.is_discarded());
  ASSERT_TRUE(stats["frames"].is_array());
  ASSERT_EQ(stats["frames"].size(), 3u);
  for (int f = 0; f < 3; ++f) {
    const nlohmann::json& fr = stats["frames"][f];
    for (const char* key : {"frame", "passes", "syncedPrims", "refinedMeshes", "evaluatedMeshes",
                            "uploadedBytes", "compiledPrograms", "ms"})
      EXPECT_TRUE(fr.contains(key)) << key;
    EXPECT_EQ(fr["frame"].get<double>(), f + 1.0);
    EXPECT_FALSE(fr["passes"].empty());
    EXPECT_TRUE(fr["ms"].contains("sync"));
    for (const auto& [phase, ms] : fr["ms"].items())
      EXPECT_GE(fr["cpuMs"].value(phase, -1.0), 0.0) << "no CPU time for " << phase;
  }
  // What a farm task pays before its first frame, once per process (docs/performance.md).
  const nlohmann::json& startup = stats["startup"];
  EXPECT_GT(startup.value("loadCpuMs", 0.0), 0.0) << startup.dump();
  for (const char* phase : {"checks", "open", "outputChecks", "context", "populate"}) {
    EXPECT_GE(startup["ms"].value(phase, -1.0), 0.0) << phase << ": " << startup.dump();
    EXPECT_GE(startup["cpuMs"].value(phase, -1.0), 0.0) << phase << ": " << startup.dump();
  }
  // Every prim syncs on the first frame; later ones sync only what varies over time, a subset.
  EXPECT_LT(stats["frames"][1]["syncedPrims"].size(), stats["frames"][0]["syncedPrims"].size());
  EXPECT_FALSE(stats["frames"][1]["syncedPrims"].empty());
  // Topology is refined once; later frames only re-evaluate what moves (the breathing head).
  EXPECT_FALSE(stats["frames"][0]["refinedMeshes"].empty());
  EXPECT_TRUE(stats["frames"][1]["refinedMeshes"].empty());
  EXPECT_GT(stats["frames"][0]["uploadedBytes"].get<size_t>(),
            stats["frames"][1]["uploadedBytes"].get<size_t>());
  // Shading programs are compiled for the materials and light setup once; a moving light or a
  // breathing mesh compiles nothing new.
  EXPECT_GT(stats["frames"][0]["compiledPrograms"].get<int>(), 0);
  EXPECT_EQ(stats["frames"][1]["compiledPrograms"].get<int>(), 0);
  EXPECT_EQ(stats["frames"][2]["compiledPrograms"].get<int>(), 0);
}

// A sequence in which only a light moves is relit after its first frame; --no-relight draws
// every frame. The progress line names the pass.
TEST_F(Cli, LightOnlyFramesAreRelitUnlessAskedNotTo) {
  for (bool relight : {true, false}) {
    SCOPED_TRACE(relight);
    std::vector<std::string> args = {"render",   "stages/demo_lighting.usda",
                                     "--frames", "1-3",
                                     "-o",       Out("l.#.png"),
                                     "--stats",  Out("l.json"),
                                     "--res",    "64x36"};
    if (!relight) args.push_back("--no-relight");
    RunResult r = RunHds(args);
    EXPECT_NO_SIGNAL(r);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::ifstream in(Out("l.json"));
    nlohmann::json stats = nlohmann::json::parse(in, nullptr, false);
    ASSERT_FALSE(stats.is_discarded());
    ASSERT_EQ(stats["frames"].size(), 3u);
    // The demo's ink lines are drawn on relit frames too (docs/lines.md).
    for (int f = 0; f < 3; ++f) {
      const nlohmann::json passes = relight && f > 0
                                        ? nlohmann::json::array({"relight", "lines"})
                                        : nlohmann::json::array({"gbuffer", "shade", "lines"});
      EXPECT_EQ(stats["frames"][f]["passes"], passes) << f;
      EXPECT_NE(r.output.find("frame " + std::to_string(f + 1) + ": "), std::string::npos);
    }
    EXPECT_EQ(r.output.find("(relight,lines)") == std::string::npos, !relight) << r.output;
  }
}

TEST_F(Cli, InspectPrintsThePrimTree) {
  RunResult r = RunHds({"inspect", "stages/demo.usda"});
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  for (const char* s :
       {"default prim: Demo", "prims:", "def Xform \"Demo\"", "def Mesh \"Head\"",
        "material </Demo/Creature/Looks/Skin>", "frame range: 1 .. 48", "warnings (0):"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
}

const std::string kFidelityStages = "tests/delegate/stages/";

TEST_F(Cli, CameraOptionRendersThroughThatCameraAndAnyOtherPathIsAnError) {
  const std::string stage = kFidelityStages + "two_cameras.usda";
  // /A looks at the cube; /B, behind it, looks away.
  for (const auto& [camera, covered] : {std::pair<std::string, bool>{"/A", true}, {"/B", false}}) {
    SCOPED_TRACE(camera);
    const std::string out = Out("out" + camera.substr(1) + ".png");
    RunResult r = RunHds({"render", stage, "-o", out, "--res", "48x48", "--camera", camera});
    EXPECT_NO_SIGNAL(r);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(CoveredPixels(out) > 0, covered);
  }
  struct Bad {
    std::string camera, mustSay;
  };
  for (const Bad& bad : {Bad{"/NoSuchCamera", "'/NoSuchCamera' is no prim of the stage"},
                         Bad{"/C", "'/C' is a Cube, not a Camera"}}) {
    SCOPED_TRACE(bad.camera);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    RunResult r =
        RunHds({"render", stage, "-o", Out("bad.png"), "--res", "48x48", "--camera", bad.camera});
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find(bad.mustSay), std::string::npos) << r.output;
    EXPECT_TRUE(Files().empty()) << "left a file behind: " << *Files().begin();
  }
}

TEST_F(Cli, WindowPolicyAndPurposesAreOptionsWithUsageErrors) {
  RunResult help = RunHds({"render", "--help"});
  EXPECT_EQ(help.exitCode, 0);
  for (const char* s : {"--window-policy P", "matchVertically (default", "--purposes LIST",
                        "usdrecord's default is proxy"})
    EXPECT_NE(help.output.find(s), std::string::npos) << s << "\n" << help.output;
  for (const auto& [flag, value, mustSay] :
       {std::tuple<std::string, std::string, std::string>{
            "--window-policy", "stretch", "--window-policy expects matchVertically"},
        {"--purposes", "render,props", "unknown purpose 'props'"}}) {
    RunResult r = RunHds({"render", "stages/demo.usda", "-o", Out("out.png"), flag, value});
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find(mustSay), std::string::npos) << r.output;
  }
  EXPECT_TRUE(Files().empty());
}

TEST_F(Cli, WindowPolicyAndPurposesChangeWhatIsDrawn) {
  // A unit quad, aperture 4 × 2 units, a square image: matching vertically (the default) draws
  // it 32 pixels wide (1024 pixels), horizontally 16 (256).
  const std::string wide = kFidelityStages + "wide_aperture.usda";
  for (const auto& [policy, covered] : {std::pair<std::string, size_t>{"", 1024},
                                        {"matchVertically", 1024},
                                        {"matchHorizontally", 256},
                                        {"fit", 256},
                                        {"crop", 1024}}) {
    SCOPED_TRACE(policy);
    std::vector<std::string> args = {"render", wide, "-o", Out("w.png"), "--res", "64x64"};
    if (!policy.empty()) args.insert(args.end(), {"--window-policy", policy});
    RunResult r = RunHds(args);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NEAR(double(CoveredPixels(Out("w.png"))), double(covered), covered * 0.1);
  }
  // Four 8 × 8-pixel cubes: default, render, proxy, guide. Default + render unless asked.
  const std::string purposes = kFidelityStages + "purposes.usda";
  for (const auto& [list, cubes] : {std::pair<std::string, int>{"", 2},
                                    {"default", 1},
                                    {"proxy", 2},
                                    {"render,proxy,guide", 4}}) {
    SCOPED_TRACE(list);
    std::vector<std::string> args = {"render", purposes, "-o", Out("p.png"), "--res", "64x64"};
    if (!list.empty()) args.insert(args.end(), {"--purposes", list});
    RunResult r = RunHds(args);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NEAR(double(CoveredPixels(Out("p.png"))), 64.0 * cubes, 8.0 * cubes);
  }
}

// A stage without lights is lit by the default camera lights and the log says so once;
// --default-lights off renders it unlit, a bad value is a usage error.
TEST_F(Cli, DefaultLightsForAStageWithoutLights) {
  const std::string stage = Out("unlit.usda");
  std::ofstream(stage) << "#usda 1.0\ndef Sphere \"Ball\" {\n}\n";
  RunResult lit = RunHds({"render", stage, "--frames", "1-2", "-o", Out("lit.#.png"), "--stats",
                          Out("lit.json"), "--res", "32x32"});
  EXPECT_NO_SIGNAL(lit);
  ASSERT_EQ(lit.exitCode, 0) << lit.output;
  const std::string note = "the stage has no lights; lit by the default camera key and fill lights";
  const size_t at = lit.output.find(note);
  EXPECT_NE(at, std::string::npos) << lit.output;
  EXPECT_EQ(lit.output.find(note, at + 1), std::string::npos) << "said once\n" << lit.output;
  std::ifstream in(Out("lit.json"));
  nlohmann::json stats = nlohmann::json::parse(in, nullptr, false);
  ASSERT_FALSE(stats.is_discarded());
  EXPECT_EQ(stats["frames"][0]["defaultLights"], true);

  RunResult off = RunHds({"render", stage, "--default-lights", "off", "-o", Out("off.png"),
                          "--stats", Out("off.json"), "--res", "32x32"});
  ASSERT_EQ(off.exitCode, 0) << off.output;
  EXPECT_EQ(off.output.find("default camera"), std::string::npos) << off.output;
  std::ifstream inOff(Out("off.json"));
  EXPECT_EQ(nlohmann::json::parse(inOff, nullptr, false)["frames"][0]["defaultLights"], false);

  RunResult bad = RunHds({"render", stage, "--default-lights", "maybe", "-o", Out("bad.png")});
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_NE(bad.output.find("--default-lights expects auto, on or off, got 'maybe'"),
            std::string::npos)
      << bad.output;
  EXPECT_FALSE(fs::exists(Out("bad.png")));
}

}  // namespace
