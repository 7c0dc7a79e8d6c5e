// Instancing through the CLI: bad PointInstancer input is one warning each naming the file,
// line and prim, the bad instances are skipped and the good ones drawn; --stats and the id
// AOV's prim list name the instances (docs/instancing.md).

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/run_hds.h"
#include "tools/image_writer.h"

namespace {

using hds::test::RunHds;
using hds::test::RunResult;

class Instancing : public hds::test::ScratchTest {};

size_t Count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// Covered pixels in the columns [x0, x1) and rows [y0, y1) of the alpha channel.
size_t Covered(const hds::LoadedImage& img, int x0, int x1, int y0, int y1) {
  const hds::ImageChannel* a = img.Find("A");
  size_t n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) n += a && a->values[size_t(y) * img.width + x] > 0.5f;
  return n;
}

TEST_F(Instancing, BadPointInstancerInputIsOneWarningEachAndSkipsOnlyTheBadInstances) {
  const std::string stage = "tests/cli/hostile/point_instancer_bad.usda";
  RunResult r = RunHds({"render", stage, "-o", Out("out.exr"), "--res", "160x80"});
  EXPECT_NO_SIGNAL(r);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::vector<std::vector<std::string>> warnings = {
      {stage + ":16:", "/OutOfRange",
       "protoIndices[1] = 3 is out of range (1 prototype); 1 "
       "instance skipped"},
      {stage + ":24:", "/ShortPositions",
       "positions has 2 entries for 4 protoIndices; 2 instances without one skipped"},
      {stage + ":32:", "/MissingPrototype",
       "prototypes target </Protos/Nowhere> does not exist; 2 instances of it skipped"},
      {stage + ":38:", "/NanPosition",
       "positions[1] is NaN or infinite at time 0; 1 instance "
       "skipped"}};
  for (const auto& parts : warnings) {
    const std::string line = parts[0] + " warning: " + parts[1] + ": " + parts[2];
    EXPECT_EQ(Count(r.output, line), 1u) << line << "\n" << r.output;
  }
  // The good instances: two boxes in each quarter of the frame.
  hds::LoadedImage img;
  std::string error;
  ASSERT_TRUE(hds::ReadImage(Out("out.exr"), &img, &error)) << error;
  EXPECT_GT(Covered(img, 0, 80, 0, 40), 40u);
  EXPECT_GT(Covered(img, 80, 160, 0, 40), 40u);
  EXPECT_GT(Covered(img, 0, 80, 40, 80), 40u);
  EXPECT_GT(Covered(img, 80, 160, 40, 80), 40u);
}

TEST_F(Instancing, StatsAndIdAovNameInstances) {
  RunResult r =
      RunHds({"render", "tests/delegate/stages/point_instancer.usda", "-o", Out("out.exr"), "--aov",
              "color,id", "--stats", Out("s.json"), "--res", "160x96"});
  EXPECT_NO_SIGNAL(r);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  nlohmann::json stats = nlohmann::json::parse(std::ifstream(Out("s.json")));
  const nlohmann::json& frame = stats["frames"][0];
  EXPECT_EQ(frame["instances"], 8) << frame.dump();
  EXPECT_EQ(frame["prototypes"], 4) << frame.dump();
  EXPECT_EQ(frame["refinements"], 4) << frame.dump();
  hds::LoadedImage img;
  std::string error;
  ASSERT_TRUE(hds::ReadImage(Out("out.exr"), &img, &error)) << error;
  const std::string prims = img.metadata["hds:idPrims"];
  for (const char* name : {"/World/Inst[10]\n", "/World/Inst[12][1]\n", "/World/Inst[16]\n"})
    EXPECT_NE(prims.find(name), std::string::npos) << name << " in\n" << prims;
  EXPECT_EQ(prims.find("/World/Inst[13]"), std::string::npos) << "13 is invisible";
}

}  // namespace
