// Frames written by the writer thread (tools/frame_writer.h): the same bytes as frames written
// on the render thread (--write-queue 0), a failed write named with its frame and path (exit 1,
// no temporary, no later frame claimed written), an interrupt that leaves only complete frames,
// and the compression options changing what is written.

#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/cli/run_hds.h"
#include "tools/image_writer.h"

namespace hds::test {
namespace {

namespace fs = std::filesystem;

const std::string kStage = "stages/demo.usda";

class AsyncOutput : public ScratchTest {
 protected:
  std::vector<std::string> Render(const std::string& output, const std::string& frames,
                                  std::vector<std::string> extra = {}) const {
    std::vector<std::string> args = {"render", kStage, "--frames", frames,
                                     "-o",     output, "--res",    "96x54"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
};

bool IsCompleteImage(const fs::path& file) {
  LoadedImage image;
  std::string error;
  return ReadImage(file.string(), &image, &error) && image.width > 0;
}

bool HasHiddenFile(const std::set<std::string>& names) {
  for (const std::string& n : names)
    if (!n.empty() && n[0] == '.') return true;
  return false;
}

TEST_F(AsyncOutput, FramesWrittenAsyncAreTheSyncFrames) {
  for (const std::string ext : {"png", "exr"}) {
    SCOPED_TRACE(ext);
    const std::vector<std::string> aov = {"--aov", ext == "exr" ? "color,depth,id" : "color"};
    fs::create_directories(dir_ / ("sync_" + ext));
    fs::create_directories(dir_ / ("async_" + ext));
    std::vector<std::string> sync = aov, async = aov;
    sync.insert(sync.end(), {"--write-queue", "0"});
    async.insert(async.end(), {"--write-queue", "2"});
    RunResult s = RunHds(Render(Out("sync_" + ext + "/f.#." + ext), "1-6", sync));
    ASSERT_EQ(s.exitCode, 0) << s.output;
    RunResult a = RunHds(Render(Out("async_" + ext + "/f.#." + ext), "1-6", async));
    ASSERT_EQ(a.exitCode, 0) << a.output;
    for (int f = 1; f <= 6; ++f) {
      const std::string name = "f." + std::to_string(f) + "." + ext;
      const fs::path syncFile = dir_ / ("sync_" + ext) / name;
      const fs::path asyncFile = dir_ / ("async_" + ext) / name;
      const std::string bytes = ReadBytes(syncFile);
      ASSERT_GT(bytes.size(), 100u) << name;
      if (ext == "png") {
        EXPECT_EQ(ReadBytes(asyncFile), bytes) << name;
      } else {
        // An EXR's header carries the time it was written (capDate): compare what it holds.
        LoadedImage a, b;
        std::string error;
        ASSERT_TRUE(ReadImage(syncFile.string(), &a, &error)) << error;
        ASSERT_TRUE(ReadImage(asyncFile.string(), &b, &error)) << error;
        ASSERT_EQ(a.channels.size(), b.channels.size());
        for (size_t c = 0; c < a.channels.size(); ++c) {
          EXPECT_EQ(a.channels[c].name, b.channels[c].name);
          EXPECT_TRUE(a.channels[c].values == b.channels[c].values) << a.channels[c].name;
          EXPECT_TRUE(a.channels[c].uintValues == b.channels[c].uintValues) << a.channels[c].name;
        }
        a.metadata.erase("DateTime");
        b.metadata.erase("DateTime");
        EXPECT_EQ(a.metadata, b.metadata);
      }
      EXPECT_NE(a.output.find("-> " + Out("async_" + ext + "/" + name)), std::string::npos)
          << a.output;
    }
    EXPECT_EQ(FilesIn(dir_ / ("async_" + ext)).size(), 6u);
  }
}

// Every write fails (a file size limit below one frame): frame 1 is named with its path, the
// run exits 1, and no file, temporary or frame line is left for any frame.
TEST_F(AsyncOutput, AFailedWriteNamesItsFrameAndNothingAfterItIsClaimed) {
  RunOptions limited;
  limited.fileSizeLimit = 64;
  RunResult r = RunHds(Render(Out("f.#.png"), "1-6"), limited);
  EXPECT_NO_SIGNAL(r);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("frame 1: cannot write '" + Out("f.1.png") + "'"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("-> "), std::string::npos) << "a frame was claimed written:\n"
                                                     << r.output;
  EXPECT_TRUE(Files().empty()) << *Files().begin();
}

// Frames' paths become folders while the sequence renders: the first frame that cannot be
// renamed into place is named, every frame before it is complete, none after it is claimed
// written, and no temporary is left.
TEST_F(AsyncOutput, APathThatBecomesAFolderStopsTheSequenceAtThatFrame) {
  const int count = 200;
  auto frame = [&](int f) { return dir_ / ("f." + std::to_string(f) + ".png"); };
  std::atomic<bool> done{false};
  RunResult r;
  std::thread render([&] {
    r = RunHds(Render(Out("f.#.png"), "1-" + std::to_string(count)));
    done = true;
  });
  // Once two frames are in place, every later frame's name becomes a folder (those written
  // meanwhile stay files).
  while (!done && !fs::exists(frame(2))) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  for (int f = 3; f <= count; ++f) {
    std::error_code ec;
    fs::create_directory(frame(f), ec);
  }
  render.join();
  EXPECT_NO_SIGNAL(r);
  ASSERT_EQ(r.exitCode, 1) << r.output;
  int complete = 0;
  while (fs::is_regular_file(frame(complete + 1))) ++complete;
  ASSERT_GE(complete, 2);
  ASSERT_LT(complete, count);
  for (int f = 1; f <= complete; ++f) EXPECT_TRUE(IsCompleteImage(frame(f))) << f;
  const int failed = complete + 1;
  EXPECT_TRUE(fs::is_directory(frame(failed)));
  EXPECT_NE(r.output.find("frame " + std::to_string(failed) + ": cannot write '" +
                          frame(failed).string() + "'"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("Is a directory"), std::string::npos) << r.output;
  for (int f = failed; f <= count; ++f) {
    EXPECT_FALSE(fs::is_regular_file(frame(f))) << f;
    EXPECT_EQ(r.output.find("-> " + frame(f).string() + "\n"), std::string::npos)
        << "frame " << f << " claimed written:\n"
        << r.output;
  }
  EXPECT_FALSE(HasHiddenFile(Files())) << "a temporary file was left";
}

// SIGINT in the middle of a sequence: exit 130, only complete frames, no temporary, and every
// frame claimed written is there.
TEST_F(AsyncOutput, AnInterruptLeavesOnlyCompleteFrames) {
  RunOptions options;
  options.signal = SIGINT;
  options.signalAfterSeconds = 1.0;
  RunResult r = RunHds(Render(Out("f.#.png"), "1-400"), options);
  EXPECT_TRUE(r.signalled) << r.output;
  EXPECT_EQ(r.exitCode, 130) << r.output;
  EXPECT_LT(r.secondsAfterSignal, 1.5) << r.output;
  const std::set<std::string> files = Files();
  EXPECT_FALSE(HasHiddenFile(files)) << "a temporary file was left";
  for (const std::string& name : files) EXPECT_TRUE(IsCompleteImage(dir_ / name)) << name;
  for (int f = 1; f <= 400; ++f) {
    const std::string name = "f." + std::to_string(f) + ".png";
    if (r.output.find("-> " + Out(name) + "\n") != std::string::npos)
      EXPECT_TRUE(files.count(name)) << name << " claimed written but missing";
  }
}

TEST_F(AsyncOutput, CompressionOptionsChangeTheFileSize) {
  auto size = [&](const std::string& name, std::vector<std::string> extra) {
    RunResult r = RunHds(Render(Out(name), "1", extra));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return fs::exists(Out(name)) ? fs::file_size(Out(name)) : 0;
  };
  const auto stored = size("stored.png", {"--png-compression", "0"});
  const auto fast = size("fast.png", {});
  const auto best = size("best.png", {"--png-compression", "9"});
  EXPECT_GT(stored, 96u * 54 * 4) << "level 0 stores every pixel";
  EXPECT_LT(fast, stored);
  EXPECT_LE(best, fast);
  const auto none = size("none.exr", {"--exr-compression", "none"});
  const auto zip = size("zip.exr", {"--exr-compression", "zip"});
  const auto dwaa = size("dwaa.exr", {"--exr-compression", "dwaa"});
  EXPECT_LT(zip, none);
  EXPECT_GT(dwaa, 0u);
  RunResult bad = RunHds(Render(Out("x.exr"), "1", {"--exr-compression", "lzma"}));
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_NE(bad.output.find("--exr-compression expects one of"), std::string::npos) << bad.output;
  RunResult level = RunHds(Render(Out("x.png"), "1", {"--png-compression", "10"}));
  EXPECT_EQ(level.exitCode, 2) << level.output;
}

// --stats: each frame's write time and how much of it ran beside rendering; nothing overlaps
// when the render thread writes (--write-queue 0).
TEST_F(AsyncOutput, StatsShowTheWriteAndItsOverlap) {
  for (const char* queue : {"0", "2"}) {
    SCOPED_TRACE(queue);
    const std::string stats = Out(std::string("stats") + queue + ".json");
    RunResult r = RunHds(Render(Out("f.#.png"), "1-4", {"--write-queue", queue, "--stats", stats}));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    nlohmann::json json = nlohmann::json::parse(std::ifstream(stats));
    ASSERT_EQ(json["frames"].size(), 4u);
    for (const auto& frame : json["frames"]) {
      const double ms = frame["write"]["ms"], overlapped = frame["write"]["overlappedMs"];
      EXPECT_GT(ms, 0);
      EXPECT_GE(overlapped, 0);
      EXPECT_LE(overlapped, ms + 1e-6);
      if (std::string(queue) == "0") EXPECT_EQ(overlapped, 0);
      EXPECT_FALSE(frame["ms"].contains("write")) << "the write is no render phase";
    }
  }
}

}  // namespace
}  // namespace hds::test
