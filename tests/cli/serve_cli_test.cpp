// `hdstylized serve`'s start-up refusals: each bad argument is one message and a non-zero exit
// before anything listens, and no file is written. (What the page does is tested in a real
// browser: tests/serve/browser_test.py.)
#include <gtest/gtest.h>

#include "tests/cli/run_hds.h"

namespace hds::test {
namespace {

class ServeCli : public ScratchTest {
 protected:
  std::string Stage() {
    return Write("stage.usda",
                 "#usda 1.0\ndef Xform \"World\" {\n"
                 "  def DistantLight \"Key\" { float inputs:intensity = 1 }\n}\n");
  }
};

TEST_F(ServeCli, AMissingStageIsOneErrorNamingIt) {
  const RunResult r = RunHds({"serve", Out("nope.usda"), "--port", "0"}, TimeLimit(60));
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("nope.usda"), std::string::npos) << r.output;
}

TEST_F(ServeCli, BadOptionsAreUsageErrors) {
  const std::string stage = Stage();
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--edits", Out("edits.txt")},
        {"--resolution", "10x10"},
        {"--resolution", "wide"},
        {"--port", "70000"},
        {"--idle-supersample", "0"},
        {"--bogus"}}) {
    std::vector<std::string> args = {"serve", stage};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = RunHds(args, TimeLimit(60));
    EXPECT_NO_SIGNAL(r);
    EXPECT_EQ(r.exitCode, 2) << extra[0] << "\n" << r.output;
    EXPECT_NE(r.output.find("hdstylized serve: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(extra[0]), std::string::npos) << "names the option:\n" << r.output;
  }
}

TEST_F(ServeCli, EditsThatWouldOverwriteTheInputAreRefused) {
  const std::string stage = Stage();
  const RunResult r = RunHds({"serve", stage, "--port", "0", "--edits", stage}, TimeLimit(60));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("a file of the input stage"), std::string::npos) << r.output;
  EXPECT_EQ(ReadBytes(stage).substr(0, 10), "#usda 1.0\n");
  EXPECT_EQ(Files(), (std::set<std::string>{"stage.usda"}));
}

TEST_F(ServeCli, AnAddressThatIsNoneIsOneError) {
  const RunResult r =
      RunHds({"serve", Stage(), "--port", "0", "--bind", "1.2.3", "--edits", Out("e.usda")},
             TimeLimit(60));
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("'1.2.3' is not an IP address"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hds::test
