#include "tools/frame_spec.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

namespace hds {
namespace {

constexpr double kMaxFrame = 1e9;           // keeps the 1e-6 fixed-point spelling exact
constexpr size_t kMaxFrameCount = 1000000;  // a typo like 1-10000000 fails instead of hanging

std::string Trim(const std::string& s) {
  size_t begin = 0, end = s.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(s[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(s[end - 1]))) --end;
  return s.substr(begin, end - begin);
}

std::string Number(double value) {
  std::ostringstream s;
  s << value;
  return s.str();
}

// [+-]? (digits [. digits*] | . digits): no exponents, hex, inf or nan, so 'x' stays a step.
bool ParseNumber(const std::string& s, size_t* pos, double* value) {
  size_t i = *pos;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  const size_t digitsBegin = i;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
  bool any = i > digitsBegin;
  if (i < s.size() && s[i] == '.') {
    ++i;
    const size_t fractionBegin = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    any = any || i > fractionBegin;
  }
  if (!any) return false;
  // strtod, not stod: 400 digits give HUGE_VAL (rejected as out of range), not an exception.
  *value = std::strtod(s.substr(*pos, i - *pos).c_str(), nullptr);
  *pos = i;
  return true;
}

// Frames of one comma-separated item; false with `why`.
bool ParseItem(const std::string& item, std::vector<double>* frames, std::string* why) {
  if (item.empty()) {
    *why = "empty item";
    return false;
  }
  size_t pos = 0;
  double start = 0, end = 0, step = 0;
  if (!ParseNumber(item, &pos, &start)) {
    *why = "expected a frame number at '" + item.substr(pos) + "'";
    return false;
  }
  if (pos == item.size()) {
    if (std::fabs(start) > kMaxFrame) {
      *why = "frame " + item + " is out of range";
      return false;
    }
    frames->push_back(start);
    return true;
  }
  if (item[pos] != '-' && item[pos] != ':') {
    *why = item[pos] == 'x' ? "a step (xS) needs a range A-B or A:B"
                            : "unexpected '" + item.substr(pos) + "'";
    return false;
  }
  ++pos;
  if (!ParseNumber(item, &pos, &end)) {
    *why = "expected an end frame after '" + item.substr(0, pos) + "'";
    return false;
  }
  const bool stepGiven = pos < item.size() && item[pos] == 'x';
  if (stepGiven) {
    ++pos;
    if (!ParseNumber(item, &pos, &step)) {
      *why = "expected a step after 'x'";
      return false;
    }
  }
  if (pos != item.size()) {
    *why = "unexpected '" + item.substr(pos) + "'";
    return false;
  }
  if (std::fabs(start) > kMaxFrame || std::fabs(end) > kMaxFrame) {
    *why = "frame out of range (|frame| <= 1e9)";
    return false;
  }
  if (!stepGiven) step = end >= start ? 1.0 : -1.0;
  if (step == 0) {
    *why = "the step must not be zero";
    return false;
  }
  if ((end - start) * step < 0) {
    *why = "going from " + Number(start) + " to " + Number(end) + " needs a " +
           (end < start ? "negative" : "positive") + " step";
    return false;
  }
  // Counted, not accumulated, so 1:2x0.1 ends on 2 and not on 1.9999999.
  const double count = std::floor((end - start) / step + 1e-9) + 1;
  if (count > double(kMaxFrameCount)) {
    *why = "more than " + std::to_string(kMaxFrameCount) + " frames";
    return false;
  }
  for (long k = 0; k < long(count); ++k) frames->push_back(start + double(k) * step);
  return true;
}

}  // namespace

bool ParseFrameSpec(const std::string& text, std::vector<double>* frames, std::string* error) {
  frames->clear();
  std::vector<std::string> items;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    items.push_back(Trim(text.substr(begin, comma == std::string::npos ? comma : comma - begin)));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  std::vector<double> all;
  for (const std::string& item : items) {
    std::string why;
    if (!ParseItem(item, &all, &why)) {
      if (error) {
        *error = "invalid --frames '" + text + "': ";
        if (items.size() > 1 && !item.empty()) *error += "in '" + item + "': ";
        *error += (Trim(text).empty() ? "no frames given" : why);
      }
      frames->clear();
      return false;
    }
  }
  if (all.size() > kMaxFrameCount) {
    if (error)
      *error = "invalid --frames '" + text + "': more than " + std::to_string(kMaxFrameCount) +
               " frames";
    return false;
  }
  // Frames equal to 1e-6 (the file-name precision) are one frame.
  std::set<long long> seen;
  for (double f : all)
    if (seen.insert(std::llround(f * 1e6)).second) frames->push_back(f);
  return true;
}

bool IsFrameInRange(double frame) { return std::fabs(frame) <= kMaxFrame; }

std::string FormatFrameNumber(double frame, int width) {
  if (!IsFrameInRange(frame)) {  // llround would overflow (undefined behaviour)
    char text[32];
    std::snprintf(text, sizeof text, "%g", frame);
    return text;
  }
  const long long scaled = std::llround(std::fabs(frame) * 1e6);
  const long long whole = scaled / 1000000, fraction = scaled % 1000000;
  std::string digits = std::to_string(whole);
  if (int(digits.size()) < width) digits.insert(0, width - digits.size(), '0');
  std::string text = (frame < 0 && scaled != 0 ? "-" : "") + digits;
  if (fraction != 0) {
    std::string f = std::to_string(fraction);
    f.insert(0, 6 - f.size(), '0');
    while (f.size() > 3 && f.back() == '0') f.pop_back();
    text += "." + f;
  }
  return text;
}

bool OutputPattern::Parse(const std::string& pattern, std::string* error) {
  text_ = pattern;
  pieces_.clear();
  hasFrameToken_ = false;
  auto literal = [&](const std::string& s) {
    if (pieces_.empty() || pieces_.back().width != 0) pieces_.push_back({});
    pieces_.back().literal += s;
  };
  auto token = [&](int width) {
    pieces_.push_back({"", width});
    hasFrameToken_ = true;
  };
  // The folder is taken literally ('a#b/x.#.png' keeps 'a#b'): CheckWritable probes it as
  // written, and a frame number in a folder name would need one folder per frame.
  const size_t nameStart = pattern.find_last_of('/') + 1;  // 0 without a '/'
  if (nameStart > 0) literal(pattern.substr(0, nameStart));
  for (size_t i = nameStart; i < pattern.size();) {
    if (pattern[i] == '#') {
      const size_t run = pattern.find_first_not_of('#', i);
      const size_t end = run == std::string::npos ? pattern.size() : run;
      token(int(end - i));
      i = end;
      continue;
    }
    if (pattern[i] != '%') {
      literal(std::string(1, pattern[i++]));
      continue;
    }
    // %%, %d or %0Nd (N up to 99).
    size_t j = i + 1;
    if (j < pattern.size() && pattern[j] == '%') {
      literal("%");
      i = j + 1;
      continue;
    }
    std::string width;
    if (j < pattern.size() && pattern[j] == '0') {
      ++j;
      while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j])))
        width += pattern[j++];
    }
    const bool zeroPadded = j > i + 1;
    if (j < pattern.size() && pattern[j] == 'd' && (!zeroPadded || !width.empty()) &&
        width.size() <= 2) {
      token(std::max(1, width.empty() ? 1 : std::stoi(width)));  // %00d is %d
      i = j + 1;
      continue;
    }
    if (error) {
      const size_t shown = std::min(pattern.size(), j + 1) - i;
      *error = "output path '" + pattern + "': unsupported '" + pattern.substr(i, shown) +
               "' (frame numbers are '####' or '%04d'; write '%%' for a literal '%')";
    }
    pieces_.clear();
    hasFrameToken_ = false;
    return false;
  }
  return true;
}

std::string OutputPattern::PathForFrame(double frame) const {
  std::string path;
  for (const Piece& piece : pieces_)
    path += piece.width ? FormatFrameNumber(frame, piece.width) : piece.literal;
  return path;
}

bool MakeOutputPattern(const std::string& pattern, const std::vector<double>& frames,
                       OutputPattern* out, std::string* error) {
  if (!out->Parse(pattern, error)) return false;
  if (frames.size() > 1 && !out->HasFrameToken()) {
    if (error)
      *error = "output path '" + pattern + "' has no frame number ('####' or '%04d') but " +
               std::to_string(frames.size()) +
               " frames are rendered: each would overwrite the last";
    return false;
  }
  return true;
}

}  // namespace hds
