#pragma once
// The `--frames` option and frame-numbered output paths.
//
// Frame specs: a comma list of items, each
//   N        one frame                       12   -3   1.5
//   A-B      A to B inclusive, step 1        1-10   -5--1   -2-2
//   A:B      the same (usdrecord spelling)   1:10   -5:-1
//   A-BxS    A to B in steps of S            1-10x2   1:2x0.25
// B < A counts down (step -1 unless given; a given step must then be negative). A range
// includes B only when A + k*S lands on it. Frames keep the order written; a frame listed twice
// is rendered once.
//
// Output patterns: in the file name (the folder part is taken literally), each run of '#' is
// the frame number zero-padded to at least as many digits as '#'s (`out.####.exr`, frame 1 ->
// `out.0001.exr`); `%d` / `%0Nd` mean the same as a run of N '#'s and `%%` is a literal '%'. A
// negative frame keeps its sign in front of the padded digits (-5 -> `out.-0005.exr`). A fractional
// frame appends '.' and its fraction with at least three and at most six digits (1.5 ->
// `out.0001.500.exr`, 1.0625 -> `out.0001.0625.exr`); a frame within 1e-6 of an integer is written
// as that integer.

#include <string>
#include <vector>

namespace hds {

// Parses `text`; false with `error` naming the text and what is wrong.
bool ParseFrameSpec(const std::string& text, std::vector<double>* frames, std::string* error);

class OutputPattern {
 public:
  // False with `error` for an unsupported '%' conversion.
  bool Parse(const std::string& pattern, std::string* error);

  bool HasFrameToken() const { return hasFrameToken_; }
  const std::string& Text() const { return text_; }
  // The pattern with every frame token replaced by `frame`; the pattern itself without tokens.
  std::string PathForFrame(double frame) const;

 private:
  struct Piece {
    std::string literal;  // used when width == 0
    int width = 0;        // a frame token of this minimum width
  };
  std::string text_;
  std::vector<Piece> pieces_;
  bool hasFrameToken_ = false;
};

// Parses `pattern` and checks it can name `frames`: more than one frame needs a frame token.
bool MakeOutputPattern(const std::string& pattern, const std::vector<double>& frames,
                       OutputPattern* out, std::string* error);

// |frame| <= 1e9 and finite: what --frames accepts, and what stage metadata that chooses the
// frame (startTimeCode) must be checked against.
bool IsFrameInRange(double frame);

// The frame number as output paths spell it (see above), padded to `width` digits. A frame out
// of range is spelled as printf's %g does (never reached through --frames).
std::string FormatFrameNumber(double frame, int width);

}  // namespace hds
