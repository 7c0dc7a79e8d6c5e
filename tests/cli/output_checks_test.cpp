// Everything that can go wrong with what `render` writes fails before rendering starts, with
// one message and nothing written: an output that is one of the stage's inputs (the stage, a
// sublayer, a texture, a glTF buffer; also through a symlink or a hard link) or another
// output, an output that is a directory, an AOV the format cannot hold, a --stats path that
// cannot be written, a resolution that does not fit, a stage whose startTimeCode has no frame
// number. And what is written says what it should: a warning for a blank image whose meshes
// were all rejected, the id -> prim map only beside an id AOV.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/cli/run_hds.h"
#include "tools/image_writer.h"

namespace hds::test {
namespace {

namespace fs = std::filesystem;

// A progress line "frame 1: 12.3 ms (shade), write 4.1 ms -> out.png" was printed.
bool RenderedAFrame(const RunResult& r) {
  return r.output.rfind("frame ", 0) == 0 || r.output.find("\nframe ") != std::string::npos;
}

class OutputChecks : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hds_outputs_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* f : {"textured.usda", "lights.usda", "tex.png"})
      fs::copy_file(fs::path("tests/cli/outputs") / f, dir_ / f);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string In(const std::string& name) const { return (dir_ / name).string(); }
  std::string Stage() const { return In("textured.usda"); }

  // The run failed before rendering, with `says` in its message, and left `dir_` as it was.
  void ExpectRefused(const RunResult& r, const std::set<std::string>& filesBefore,
                     const std::vector<std::string>& says, int exitCode = 1) {
    EXPECT_EQ(r.signal, 0) << r.output;
    EXPECT_EQ(r.exitCode, exitCode) << r.output;
    for (const std::string& s : says)
      EXPECT_NE(r.output.find(s), std::string::npos) << "missing '" << s << "' in:\n" << r.output;
    EXPECT_FALSE(RenderedAFrame(r)) << "rendering started:\n" << r.output;
    EXPECT_EQ(FilesIn(dir_), filesBefore);
  }
  fs::path dir_;
};

TEST_F(OutputChecks, AnOutputThatIsAnInputIsRefusedBeforeRendering) {
  const std::string stageBytes = ReadBytes(Stage());
  const std::string textureBytes = ReadBytes(In("tex.png"));
  fs::create_symlink(In("tex.png"), In("link_to_tex.png"));
  fs::create_hard_link(In("tex.png"), In("hardlink_to_tex.png"));
  fs::create_directory(In("sub"));
  const std::set<std::string> before = FilesIn(dir_);
  struct Case {
    std::vector<std::string> args;
    std::vector<std::string> says;
  };
  const Case cases[] = {
      {{"-o", In("out.png"), "--stats", Stage()}, {"--stats '" + Stage() + "'", "the stage"}},
      {{"-o", In("out.png"), "--stats", In("lights.usda")}, {"a layer of the stage"}},
      {{"-o", In("tex.png")},
       {"-o '" + In("tex.png") + "'", "</World/Looks/Tex/Image.inputs:file>"}},
      {{"-o", In("link_to_tex.png")}, {"link_to_tex.png", "inputs:file"}},
      {{"-o", In("hardlink_to_tex.png")}, {"hardlink_to_tex.png", "inputs:file"}},
      {{"-o", In("sub/../tex.png")}, {"inputs:file"}},
      {{"-o", In("out.png"), "--stats", In("out.png")}, {"is the same file as -o"}},
      {{"-o", In("out.png"), "--stats", In("sub/../out.png")}, {"is the same file as -o"}},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"render", Stage(), "--res", "32x32"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    SCOPED_TRACE(c.args[1] + " " + (c.args.size() > 2 ? c.args[3] : ""));
    ExpectRefused(RunHds(args), before, c.says);
    EXPECT_EQ(ReadBytes(Stage()), stageBytes);
    EXPECT_EQ(ReadBytes(In("tex.png")), textureBytes);
  }
}

TEST_F(OutputChecks, AGltfBufferIsAnInputToo) {
  const fs::path box = fs::path(HDS_EXTERNAL_DIR) / "gltf/Box";
  for (const char* f : {"Box.gltf", "Box0.bin"}) fs::copy_file(box / f, dir_ / f);
  const std::string bufferBytes = ReadBytes(In("Box0.bin"));
  const std::set<std::string> before = FilesIn(dir_);
  ExpectRefused(RunHds({"render", In("Box.gltf"), "-o", In("out.png"), "--res", "32x32", "--stats",
                        In("Box0.bin")}),
                before, {"--stats '" + In("Box0.bin") + "'", "a buffer of"});
  EXPECT_EQ(ReadBytes(In("Box0.bin")), bufferBytes);
}

TEST_F(OutputChecks, OutputProblemsFailBeforeRendering) {
  fs::create_directory(In("taken.png"));
  fs::create_directory(In("stats_dir"));
  const std::set<std::string> before = FilesIn(dir_);
  ExpectRefused(RunHds({"render", Stage(), "-o", In("taken.png"), "--res", "32x32"}), before,
                {"'" + In("taken.png") + "'", "is a directory"});
  ExpectRefused(RunHds({"render", Stage(), "-o", In("out.png"), "--res", "32x32", "--stats",
                        In("stats_dir")}),
                before, {"--stats '" + In("stats_dir") + "'", "is a directory"});
  // A missing folder is named as given, not as the image path probed for it (`s.json.png`).
  const RunResult missing = RunHds(
      {"render", Stage(), "-o", In("out.png"), "--res", "32x32", "--stats", In("missing/s.json")});
  ExpectRefused(missing, before, {"--stats '" + In("missing/s.json") + "'", "does not exist"});
  EXPECT_EQ(missing.output.find("s.json.png"), std::string::npos) << missing.output;
  ExpectRefused(RunHds({"render", Stage(), "-o", In("out.png"), "--aov", "depth"}), before,
                {"--aov depth", "holds the color only"}, 2);
  ExpectRefused(RunHds({"render", Stage(), "-o", In("out.png"), "--aov", "color,id"}), before,
                {"--aov id", ".exr"}, 2);
  ExpectRefused(RunHds({"render", Stage(), "-o", In("out.exr"), "--aov", ""}), before,
                {"--aov expects one or more"}, 2);
  for (const char* res : {"4294967360x64", "64x4294967297", "99999999999999999999x1", "64x-1"})
    ExpectRefused(RunHds({"render", Stage(), "-o", In("out.png"), "--res", res}), before,
                  {"--res expects WxH", res}, 2);
}

TEST_F(OutputChecks, OnlyTheFileNamesHashRunIsTheFrameNumber) {
  fs::create_directory(In("a#b"));
  RunResult r =
      RunHds({"render", Stage(), "--frames", "1-2", "-o", In("a#b/x.#.png"), "--res", "32x32"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(FilesIn(dir_ / "a#b"), (std::set<std::string>{"x.1.png", "x.2.png"}));
  EXPECT_FALSE(fs::exists(In("a1b"))) << r.output;
  // No frame number in the file name: several frames would overwrite each other.
  RunResult none =
      RunHds({"render", Stage(), "--frames", "1-2", "-o", In("a#b/y.png"), "--res", "32x32"});
  EXPECT_EQ(none.exitCode, 1) << none.output;
  EXPECT_NE(none.output.find("has no frame number"), std::string::npos) << none.output;
}

TEST_F(OutputChecks, AStartTimeCodeWithoutAFrameNumberIsAnError) {
  for (const char* start : {"inf", "-inf", "1e300", "-1e300", "9.3e12", "nan"}) {
    SCOPED_TRACE(start);
    std::ofstream(In("timed.usda"))
        << "#usda 1.0\n(\n    startTimeCode = " << start << "\n    endTimeCode = 1e300\n)\n\n"
        << "def Xform \"World\"\n{\n}\n";
    const std::set<std::string> before = FilesIn(dir_);
    ExpectRefused(RunHds({"render", In("timed.usda"), "-o", In("t.#.png"), "--res", "32x32"}),
                  before, {"startTimeCode", "out of range", "--frames"});
    // --frames chooses instead, and the stage renders.
    RunResult r = RunHds(
        {"render", In("timed.usda"), "--frames", "3", "-o", In("t.#.png"), "--res", "32x32"});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(In("t.3.png")));
    fs::remove(In("t.3.png"));
  }
}

TEST_F(OutputChecks, ABlankImageBecauseEveryMeshWasRejectedSaysSo) {
  std::ofstream(In("rejected.usda"))
      << "#usda 1.0\n\ndef Mesh \"Bad\"\n{\n    int[] faceVertexCounts = [4]\n"
         "    int[] faceVertexIndices = [0, 1, 2, 99]\n"
         "    point3f[] points = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]\n}\n";
  RunResult r = RunHds({"render", In("rejected.usda"), "-o", In("blank.png"), "--res", "32x32"});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("warning: every mesh was rejected (1 mesh"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("the image is blank"), std::string::npos) << r.output;
  // A stage with a mesh that renders says nothing of the kind.
  RunResult fine = RunHds({"render", Stage(), "-o", In("fine.png"), "--res", "32x32"});
  EXPECT_EQ(fine.exitCode, 0) << fine.output;
  EXPECT_EQ(fine.output.find("every mesh was rejected"), std::string::npos) << fine.output;
}

TEST_F(OutputChecks, TheIdMapIsWrittenOnlyBesideAnIdAov) {
  auto metadata = [&](const std::string& file) {
    LoadedImage image;
    std::string error;
    EXPECT_TRUE(ReadImage(file, &image, &error)) << error;
    return image.metadata;
  };
  ASSERT_EQ(RunHds({"render", Stage(), "-o", In("c.png"), "--res", "32x32"}).exitCode, 0);
  ASSERT_EQ(RunHds({"render", Stage(), "-o", In("c.exr"), "--res", "32x32"}).exitCode, 0);
  ASSERT_EQ(RunHds({"render", Stage(), "-o", In("i.exr"), "--res", "32x32", "--aov", "color,id"})
                .exitCode,
            0);
  for (const char* file : {"c.png", "c.exr"})
    for (const auto& [key, value] : metadata(In(file)))
      EXPECT_EQ(key.rfind("hds:id", 0), std::string::npos) << file << " carries " << key;
  const auto withId = metadata(In("i.exr"));
  ASSERT_TRUE(withId.count("hds:idPrims")) << "no id map beside the id AOV";
  EXPECT_EQ(withId.at("hds:idPrims"), "/World/Quad\n");
  for (const auto& [key, value] : withId)
    EXPECT_EQ(key.rfind("hds:id:", 0), std::string::npos) << "one attribute per prim: " << key;
}

}  // namespace
}  // namespace hds::test
