// `hdstylized render --strict`: errors and the warnings a pipeline cannot accept exit 1 —
// before any frame when found opening and populating the stage, at frame N (frames before it
// complete) when found there. Without --strict the same stages warn, render and exit 0.
#include <gtest/gtest.h>

#include "tests/cli/run_hds.h"
#include "tools/image_writer.h"

namespace hds::test {
namespace {

struct StrictCase {
  const char* stage;
  std::string warning;  // what the stage's problem says, with or without --strict
  std::string stop;     // how --strict stops the render
};

const StrictCase kBeforeAnyFrame[] = {
    {"tests/cli/malformed/missing_reference.usda", "cannot open layer",
     "--strict: an error (unreadable-layer) stops the render before any frame is written"},
    {"tests/cli/strict/missing_material.usda",
     "material:binding targets </World/Looks/Renamed>, which is not a Material",
     "--strict: a warning (missing-material) stops the render before any frame is written"},
    {"tests/cli/malformed/missing_texture.usda", "cannot read texture",
     "--strict: a warning (unreadable-texture) stops the render at frame 1"},
    {"tests/cli/malformed/index_out_of_range.usda", "faceVertexIndices[3] = 99",
     "--strict: an error stops the render at frame 1"},
    {"tests/cli/strict/no_mesh.usda", "the stage has no mesh to draw; the image is empty",
     "--strict: a warning (nothing-drawn) stops the render at frame 1"},
};

class Strict : public ScratchTest {};

TEST_F(Strict, PipelineProblemsExitOneAndWriteNothing) {
  for (const StrictCase& c : kBeforeAnyFrame) {
    SCOPED_TRACE(c.stage);
    RunResult lenient =
        RunHds({"render", c.stage, "-o", Out("f.#.png"), "--frames", "1-2", "--res", "32x32"});
    EXPECT_EQ(lenient.exitCode, 0) << lenient.output;
    EXPECT_NE(lenient.output.find(c.warning), std::string::npos) << lenient.output;
    EXPECT_EQ(Files(), (std::set<std::string>{"f.1.png", "f.2.png"}));
    for (const std::string& f : Files()) std::filesystem::remove(Out(f));

    RunResult strict = RunHds(
        {"render", c.stage, "-o", Out("f.#.png"), "--frames", "1-2", "--res", "32x32", "--strict"});
    EXPECT_EQ(strict.exitCode, 1) << strict.output;
    EXPECT_NE(strict.output.find(c.warning), std::string::npos) << strict.output;
    EXPECT_NE(strict.output.find(c.stop), std::string::npos) << strict.output;
    EXPECT_TRUE(Files().empty()) << "wrote " << *Files().begin();
  }
}

TEST_F(Strict, AProblemAtFrameThreeKeepsFramesOneAndTwo) {
  const char* stage = "tests/cli/strict/points_break_at_frame_3.usda";
  RunResult strict = RunHds(
      {"render", stage, "-o", Out("f.#.png"), "--frames", "1-4", "--res", "32x32", "--strict"});
  EXPECT_EQ(strict.exitCode, 1) << strict.output;
  EXPECT_NE(strict.output.find("points has 3 elements, the topology needs 4"), std::string::npos)
      << strict.output;
  EXPECT_NE(strict.output.find("--strict: an error (skipped-mesh) stops the render at frame 3; "
                               "the frames before it are complete"),
            std::string::npos)
      << strict.output;
  ASSERT_EQ(Files(), (std::set<std::string>{"f.1.png", "f.2.png"}));
  for (const char* f : {"f.1.png", "f.2.png"}) {
    LoadedImage image;
    std::string error;
    ASSERT_TRUE(ReadImage(Out(f), &image, &error)) << error;
    const ImageChannel* alpha = image.Find("A");
    ASSERT_NE(alpha, nullptr);
    size_t covered = 0;
    for (float a : alpha->values) covered += a > 0.5f;
    EXPECT_GT(covered, 20u) << f;  // the quad, drawn whole
  }
  for (const std::string& f : Files()) std::filesystem::remove(Out(f));

  // Without --strict: reported, frames 3 and 4 rendered without the mesh, exit 0.
  RunResult lenient =
      RunHds({"render", stage, "-o", Out("f.#.png"), "--frames", "1-4", "--res", "32x32"});
  EXPECT_EQ(lenient.exitCode, 0) << lenient.output;
  EXPECT_NE(lenient.output.find("points has 3 elements"), std::string::npos) << lenient.output;
  EXPECT_EQ(Files(), (std::set<std::string>{"f.1.png", "f.2.png", "f.3.png", "f.4.png"}));
}

TEST_F(Strict, HelpListsTheClasses) {
  RunResult help = RunHds({"render", "--help"});
  EXPECT_EQ(help.exitCode, 0);
  for (const char* name : {"--strict", "unreadable-layer", "missing-material", "skipped-mesh",
                           "unreadable-texture", "nothing-drawn"})
    EXPECT_NE(help.output.find(name), std::string::npos) << name;
}

}  // namespace
}  // namespace hds::test
