// --frames spellings and frame-numbered output paths.
#include "tools/frame_spec.h"

#include <gtest/gtest.h>

#include "tests/gl/contains.h"

namespace hds {
namespace {

using Frames = std::vector<double>;

Frames Parse(const std::string& text) {
  Frames frames;
  std::string error;
  EXPECT_TRUE(ParseFrameSpec(text, &frames, &error)) << text << ": " << error;
  return frames;
}

std::string ParseError(const std::string& text) {
  Frames frames = {99};
  std::string error;
  EXPECT_FALSE(ParseFrameSpec(text, &frames, &error)) << text << " parsed";
  EXPECT_TRUE(frames.empty());
  return error;
}

TEST(FrameSpec, SingleFrames) {
  EXPECT_EQ(Parse("12"), Frames({12}));
  EXPECT_EQ(Parse("-3"), Frames({-3}));
  EXPECT_EQ(Parse("+4"), Frames({4}));
  EXPECT_EQ(Parse("1.5"), Frames({1.5}));
  EXPECT_EQ(Parse(".25"), Frames({0.25}));
  EXPECT_EQ(Parse(" 7 "), Frames({7}));
}

TEST(FrameSpec, RangesInBothSpellings) {
  EXPECT_EQ(Parse("1-4"), Frames({1, 2, 3, 4}));
  EXPECT_EQ(Parse("1:4"), Frames({1, 2, 3, 4}));
  EXPECT_EQ(Parse("1-10x3"), Frames({1, 4, 7, 10}));
  EXPECT_EQ(Parse("1:10x4"), Frames({1, 5, 9}));  // 10 is not on the step
  EXPECT_EQ(Parse("5-5"), Frames({5}));
}

TEST(FrameSpec, NegativeFrames) {
  EXPECT_EQ(Parse("-3--1"), Frames({-3, -2, -1}));
  EXPECT_EQ(Parse("-1-1"), Frames({-1, 0, 1}));
  EXPECT_EQ(Parse("-2:1"), Frames({-2, -1, 0, 1}));
  EXPECT_EQ(Parse("-4:-1x2"), Frames({-4, -2}));
}

TEST(FrameSpec, DescendingRanges) {
  EXPECT_EQ(Parse("3-1"), Frames({3, 2, 1}));
  EXPECT_EQ(Parse("10:4x-3"), Frames({10, 7, 4}));
}

TEST(FrameSpec, FractionalStepsEndOnTheLastFrame) {
  const Frames frames = Parse("1:2x0.25");
  EXPECT_EQ(frames, Frames({1, 1.25, 1.5, 1.75, 2}));
  const Frames tenths = Parse("0-1x0.1");
  ASSERT_EQ(tenths.size(), 11u);  // accumulating 0.1 would lose the last one
  EXPECT_NEAR(tenths.back(), 1.0, 1e-12);
}

TEST(FrameSpec, CommaListsKeepOrderAndDropRepeats) {
  EXPECT_EQ(Parse("1,5,10-12"), Frames({1, 5, 10, 11, 12}));
  EXPECT_EQ(Parse("10, 1-3, 2"), Frames({10, 1, 2, 3}));
}

TEST(FrameSpec, MalformedSpecsNameTheTextAndTheProblem) {
  EXPECT_TRUE(Contains(ParseError(""), "invalid --frames '': no frames given"));
  EXPECT_TRUE(Contains(ParseError("abc"), "invalid --frames 'abc': expected a frame number"));
  EXPECT_TRUE(Contains(ParseError("1-"), "expected an end frame after '1-'"));
  EXPECT_TRUE(Contains(ParseError("1-5x"), "expected a step after 'x'"));
  EXPECT_TRUE(Contains(ParseError("1-5x0"), "the step must not be zero"));
  EXPECT_TRUE(Contains(ParseError("1-5x-1"), "going from 1 to 5 needs a positive step"));
  EXPECT_TRUE(Contains(ParseError("5-1x2"), "going from 5 to 1 needs a negative step"));
  EXPECT_TRUE(Contains(ParseError("1x2"), "a step (xS) needs a range"));
  EXPECT_TRUE(Contains(ParseError("1-5y2"), "unexpected 'y2'"));
  EXPECT_TRUE(Contains(ParseError("1e3"), "unexpected 'e3'"));
  EXPECT_TRUE(Contains(ParseError("inf"), "expected a frame number"));
  EXPECT_TRUE(Contains(ParseError("1,,2"), "invalid --frames '1,,2': empty item"));
  EXPECT_TRUE(Contains(ParseError("1,2-"), "in '2-': expected an end frame"));
  EXPECT_TRUE(Contains(ParseError("1:5:2"), "unexpected ':2'"));
  EXPECT_TRUE(Contains(ParseError("0-2000000"), "more than 1000000 frames"));
  EXPECT_TRUE(Contains(ParseError("1-2e9"), "unexpected 'e9'"));
  EXPECT_TRUE(Contains(ParseError("5000000000"), "out of range"));
  EXPECT_TRUE(Contains(ParseError("1-1" + std::string(400, '0')), "out of range"));
}

std::string PathFor(const std::string& pattern, double frame) {
  OutputPattern p;
  std::string error;
  EXPECT_TRUE(p.Parse(pattern, &error)) << error;
  return p.PathForFrame(frame);
}

TEST(OutputPattern, HashRunsArePaddedFrameNumbers) {
  EXPECT_EQ(PathFor("out.####.exr", 1), "out.0001.exr");
  EXPECT_EQ(PathFor("out.#.exr", 1), "out.1.exr");
  EXPECT_EQ(PathFor("out.##.exr", 12345), "out.12345.exr");  // '#' count is a minimum
  EXPECT_EQ(PathFor("out.####.exr", -5), "out.-0005.exr");
  EXPECT_EQ(PathFor("out.####.exr", 0), "out.0000.exr");
  // Only the file name holds frame numbers: the folder is taken as written.
  EXPECT_EQ(PathFor("shot_##/f.####.png", 7), "shot_##/f.0007.png");
  EXPECT_EQ(PathFor("take%d/f.%d.png", 7), "take%d/f.7.png");
}

TEST(OutputPattern, FractionalFrames) {
  EXPECT_EQ(PathFor("out.####.exr", 1.5), "out.0001.500.exr");
  EXPECT_EQ(PathFor("out.####.exr", 1.25), "out.0001.250.exr");
  EXPECT_EQ(PathFor("out.####.exr", 1.0625), "out.0001.0625.exr");
  EXPECT_EQ(PathFor("out.####.exr", -0.5), "out.-0000.500.exr");
  EXPECT_EQ(PathFor("out.####.exr", 1.0 + 3 * 0.1), "out.0001.300.exr");  // 1.3000000000000003
  EXPECT_EQ(PathFor("out.####.exr", 2.0000000001), "out.0002.exr");
}

TEST(OutputPattern, PrintfStyle) {
  EXPECT_EQ(PathFor("out.%04d.exr", 1), "out.0001.exr");
  EXPECT_EQ(PathFor("out.%d.exr", 42), "out.42.exr");
  EXPECT_EQ(PathFor("out.%00d.exr", 42), "out.42.exr");
  EXPECT_EQ(PathFor("out.%04d.exr", -5), "out.-0005.exr");
  EXPECT_EQ(PathFor("100%%_%03d.png", 9), "100%_009.png");
  OutputPattern p;
  std::string error;
  EXPECT_FALSE(p.Parse("out.%s.exr", &error));
  EXPECT_TRUE(Contains(error, "unsupported '%s'"));
  EXPECT_FALSE(p.Parse("out.%4d.exr", &error));
  EXPECT_TRUE(Contains(error, "unsupported '%4'"));
  EXPECT_FALSE(p.Parse("out.%0123456789012345d.exr", &error));
  EXPECT_TRUE(Contains(error, "unsupported '%0123456789012345d'"));
  EXPECT_FALSE(p.Parse("50%", &error));
  EXPECT_TRUE(Contains(error, "unsupported '%'"));
}

TEST(OutputPattern, SeveralFramesNeedAFrameToken) {
  OutputPattern p;
  std::string error;
  EXPECT_TRUE(MakeOutputPattern("still.png", {1}, &p, &error)) << error;
  EXPECT_FALSE(p.HasFrameToken());
  EXPECT_EQ(p.PathForFrame(1), "still.png");
  EXPECT_FALSE(MakeOutputPattern("still.png", {1, 2, 3}, &p, &error));
  EXPECT_TRUE(Contains(error, "output path 'still.png' has no frame number"));
  EXPECT_TRUE(Contains(error, "3 frames"));
  EXPECT_TRUE(MakeOutputPattern("f.####.png", {1, 2, 3}, &p, &error)) << error;
  EXPECT_EQ(p.PathForFrame(3), "f.0003.png");
}

}  // namespace
}  // namespace hds
