// `hdstylized inspect`: output sections, warnings, exit codes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "test_util.h"
#include "tools/commands.h"

namespace hds {
namespace {

int Inspect(std::vector<std::string> args, std::string* out, std::string* err) {
  args.insert(args.begin(), "inspect");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  int rc = RunInspect(int(argv.size()), argv.data());
  *out = testing::internal::GetCapturedStdout();
  *err = testing::internal::GetCapturedStderr();
  return rc;
}

TEST(Inspect, PrintsTreeMaterialsAnimationRangeLayersAndWarnings) {
  std::string out, err;
  int rc = Inspect({test::ExternalUsda("openusd/RecordTest/AnimCube.usda")}, &out, &err);
  EXPECT_EQ(rc, 0) << err;
  EXPECT_NE(out.find("up axis: Z"), std::string::npos) << out;
  EXPECT_NE(out.find("frame range: 1 .. 10"), std::string::npos) << out;
  EXPECT_NE(out.find("def Mesh \""), std::string::npos) << out;
  EXPECT_NE(out.find("material </"), std::string::npos) << out;
  EXPECT_NE(out.find("~ points: 10 samples, 1 .. 10"), std::string::npos) << out;
  EXPECT_NE(out.find("layers (1):"), std::string::npos) << out;
}

TEST(Inspect, ReportsUnknownMetadataAndSkippedTypes) {
  std::string out, err;
  EXPECT_EQ(Inspect({test::ExternalUsda(
                        "openusd/testUsdImagingGLFaceVarying/testUsdImagingGLFaceVarying.usda")},
                    &out, &err),
            0);
  EXPECT_NE(out.find("unknown metadata 'interplation'"), std::string::npos) << out;
  EXPECT_EQ(Inspect({test::ExternalUsda("openusd/testUsdImagingGLVaryingTopology/varying.usda")},
                    &out, &err),
            0);
  EXPECT_NE(out.find("prim type 'Points' is not drawn"), std::string::npos) << out;
}

TEST(Inspect, ErrorsGoToStderrWithExitOneUsageErrorsExitTwo) {
  std::string out, err;
  EXPECT_EQ(Inspect({test::ExternalUsda(
                        "usd-wg-assets/test_assets/foundation/stage_composition/references_prim/"
                        "reference_prim_in_other_file.usda")},
                    &out, &err),
            1);
  EXPECT_NE(err.find("file_does_not_exist.usda"), std::string::npos) << err;
  EXPECT_NE(out.find("Cube_with_reference"), std::string::npos);  // the rest is still printed
  EXPECT_EQ(Inspect({"/no/such/stage.usda"}, &out, &err), 1);
  EXPECT_NE(err.find("/no/such/stage.usda"), std::string::npos);
  EXPECT_EQ(Inspect({}, &out, &err), 2);
  EXPECT_EQ(Inspect({"a.usda", "b.usda"}, &out, &err), 2);
  EXPECT_EQ(Inspect({"--bogus"}, &out, &err), 2);
}

}  // namespace
}  // namespace hds
