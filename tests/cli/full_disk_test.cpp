// A write that does not fit (a full disk, a file size limit) is reported, exit 1 naming the
// file, and never costs a frame: the previous file stays byte-identical, no temporary is left,
// and a sequence stops at the first frame that did not fit with every earlier frame complete.
// Without a mount, RLIMIT_FSIZE makes the writes fail (EFBIG) as a full disk does (ENOSPC); on
// a machine where the test runs as root and may mount, a small tmpfs fills up for real. That
// case is registered only there (it never reports "skipped": it does not exist elsewhere).

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "tests/cli/run_hds.h"
#include "tools/image_writer.h"

namespace hds::test {
namespace {

namespace fs = std::filesystem;

const std::string kStage = "stages/demo.usda";

fs::path ScratchDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hds_disk_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bool IsCompleteImage(const fs::path& file, int width) {
  LoadedImage image;
  std::string error;
  return ReadImage(file.string(), &image, &error) && image.width == width;
}

class FileSizeLimit : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override { dir_ = ScratchDir(std::string("limit_") + GetParam()); }
  void TearDown() override { fs::remove_all(dir_); }
  // EXR holds every AOV (5 of them, as in the report); 8-bit formats hold the color only.
  std::string Aovs() const {
    return std::string(GetParam()) == "exr" ? "color,depth,normal,id,position" : "color";
  }
  fs::path dir_;
};

// An existing good frame re-rendered where the new one does not fit stays as it was.
TEST_P(FileSizeLimit, AnExistingFrameSurvivesAWriteThatDoesNotFit) {
  const std::string keep = (dir_ / (std::string("keep.") + GetParam())).string();
  RunResult first = RunHds({"render", kStage, "-o", keep, "--res", "64x64", "--aov", Aovs()});
  ASSERT_EQ(first.exitCode, 0) << first.output;
  const std::string before = ReadBytes(keep);
  ASSERT_GT(before.size(), 500u);

  RunOptions limited;
  limited.fileSizeLimit = (long long)(before.size() / 2);
  RunResult r = RunHds({"render", kStage, "-o", keep, "--res", "96x96", "--aov", Aovs()}, limited);
  EXPECT_EQ(r.signal, 0) << r.output;
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write '" + keep + "'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
  EXPECT_EQ(ReadBytes(keep), before) << "the previous frame was changed";
  EXPECT_EQ(FilesIn(dir_), std::set<std::string>{fs::path(keep).filename().string()})
      << "a temporary file was left behind";
}

// A sequence stops at the frame that did not fit; frames already there are not touched.
TEST_P(FileSizeLimit, ASequenceStopsAtTheFrameThatDidNotFit) {
  const std::string pattern = (dir_ / (std::string("seq.#.") + GetParam())).string();
  RunResult first = RunHds({"render", kStage, "--frames", "1-3", "-o", pattern, "--res", "48x48"});
  ASSERT_EQ(first.exitCode, 0) << first.output;
  const std::string frame1 = (dir_ / (std::string("seq.1.") + GetParam())).string();
  const std::string before = ReadBytes(frame1);

  RunOptions limited;
  limited.fileSizeLimit = (long long)(before.size() / 2);
  RunResult r =
      RunHds({"render", kStage, "--frames", "1-3", "-o", pattern, "--res", "48x48"}, limited);
  EXPECT_EQ(r.signal, 0) << r.output;
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("cannot write '" + frame1 + "'"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("frame 2"), std::string::npos) << "went on after a failed frame:\n"
                                                         << r.output;
  EXPECT_EQ(ReadBytes(frame1), before);
  EXPECT_EQ(FilesIn(dir_).size(), 3u) << "a temporary file was left behind";
}

INSTANTIATE_TEST_SUITE_P(Formats, FileSizeLimit, ::testing::Values("png", "exr"));

// --- A real full disk: a tmpfs of a few frames, mounted only where that is allowed. ---

class TmpfsDisk {
 public:
  TmpfsDisk(const fs::path& dir, size_t bytes) : dir_(dir) {
    fs::create_directories(dir);
    mounted_ =
        ::mount("tmpfs", dir.c_str(), "tmpfs", 0, ("size=" + std::to_string(bytes)).c_str()) == 0;
  }
  ~TmpfsDisk() {
    if (mounted_) ::umount(dir_.c_str());
  }
  bool mounted() const { return mounted_; }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

bool CanMountTmpfs() {
  if (geteuid() != 0) return false;
  const fs::path probe =
      fs::temp_directory_path() / ("hds_mount_probe_" + std::to_string(getpid()));
  bool ok = false;
  {
    TmpfsDisk disk(probe, 1 << 16);
    ok = disk.mounted();
  }
  std::error_code ec;
  fs::remove_all(probe, ec);
  return ok;
}

size_t RoundToPages(size_t bytes) { return (bytes + 4095) / 4096 * 4096; }

// Fills the file system of `dir` until a write fails.
void FillUp(const fs::path& dir) {
  FILE* f = std::fopen((dir / "filler").c_str(), "wb");
  ASSERT_TRUE(f);
  std::vector<char> block(4096, 'x');
  while (std::fwrite(block.data(), 1, block.size(), f) == block.size() && std::fflush(f) == 0) {
  }
  std::fclose(f);
}

class FullTmpfs : public ::testing::Test {
 public:
  explicit FullTmpfs(std::string ext) : ext_(std::move(ext)) {}
  void SetUp() override { dir_ = ScratchDir("tmpfs_" + ext_); }
  void TearDown() override { fs::remove_all(dir_); }

 protected:
  std::string ext_;
  fs::path dir_;
};

class SequenceOnFullTmpfs : public FullTmpfs {
 public:
  using FullTmpfs::FullTmpfs;
  void TestBody() override {
    // The size of one frame, measured off the small disk; the disk then holds about four.
    const std::string probe = (dir_ / ("probe." + ext_)).string();
    RunResult p = RunHds({"render", kStage, "-o", probe, "--res", "64x64"});
    ASSERT_EQ(p.exitCode, 0) << p.output;
    const size_t frameBytes = RoundToPages(fs::file_size(probe));
    const fs::path mountPoint = dir_ / "disk";
    TmpfsDisk disk(mountPoint, 4 * frameBytes + frameBytes / 2);
    ASSERT_TRUE(disk.mounted());
    RunResult r = RunHds({"render", kStage, "--frames", "1-48", "-o",
                          (mountPoint / ("seq.##." + ext_)).string(), "--res", "64x64"});
    EXPECT_EQ(r.signal, 0) << r.output;
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
    // Frames 1 .. k-1 are complete, frame k is named in the error, nothing else is on disk.
    int complete = 0;
    while (fs::exists(mountPoint / ("seq." + std::string(complete + 1 < 10 ? "0" : "") +
                                    std::to_string(complete + 1) + "." + ext_)))
      ++complete;
    EXPECT_GE(complete, 2) << r.output;
    EXPECT_LT(complete, 48) << r.output;
    for (int f = 1; f <= complete; ++f) {
      const fs::path frame =
          mountPoint / ("seq." + std::string(f < 10 ? "0" : "") + std::to_string(f) + "." + ext_);
      EXPECT_TRUE(IsCompleteImage(frame, 64)) << frame << " is not a complete image";
    }
    const int failed = complete + 1;
    const std::string failedName = (mountPoint / ("seq." + std::string(failed < 10 ? "0" : "") +
                                                  std::to_string(failed) + "." + ext_))
                                       .string();
    EXPECT_NE(r.output.find("cannot write '" + failedName + "'"), std::string::npos) << r.output;
    EXPECT_EQ(FilesIn(mountPoint).size(), size_t(complete)) << "a temporary file was left";
  }
};

class KeptFrameOnFullTmpfs : public FullTmpfs {
 public:
  using FullTmpfs::FullTmpfs;
  void TestBody() override {
    const fs::path mountPoint = dir_ / "disk";
    TmpfsDisk disk(mountPoint, 2 << 20);
    ASSERT_TRUE(disk.mounted());
    const std::string keep = (mountPoint / ("keep." + ext_)).string();
    RunResult first = RunHds({"render", kStage, "-o", keep, "--res", "64x64"});
    ASSERT_EQ(first.exitCode, 0) << first.output;
    const std::string before = ReadBytes(keep);
    FillUp(mountPoint);
    RunResult r = RunHds({"render", kStage, "-o", keep, "--res", "96x96"});
    EXPECT_EQ(r.signal, 0) << r.output;
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("cannot write '" + keep + "': No space left on device"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(ReadBytes(keep), before) << "the previous frame was changed";
    EXPECT_EQ(FilesIn(mountPoint), (std::set<std::string>{"filler", "keep." + ext_}));
  }
};

// Registered only where a tmpfs can be mounted (root, and a kernel that lets this process).
const bool kTmpfsCasesRegistered = [] {
  if (!CanMountTmpfs()) return false;
  for (const char* ext : {"png", "exr"}) {
    const std::string e = ext;
    ::testing::RegisterTest("FullTmpfs", ("ASequenceStopsAtTheFrameThatDidNotFit_" + e).c_str(),
                            nullptr, nullptr, __FILE__, __LINE__,
                            [e]() -> ::testing::Test* { return new SequenceOnFullTmpfs(e); });
    ::testing::RegisterTest("FullTmpfs", ("AnExistingFrameSurvivesAFullDisk_" + e).c_str(), nullptr,
                            nullptr, __FILE__, __LINE__,
                            [e]() -> ::testing::Test* { return new KeptFrameOnFullTmpfs(e); });
  }
  return true;
}();

}  // namespace
}  // namespace hds::test
