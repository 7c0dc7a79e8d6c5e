#pragma once
// Byte-level scanner for USD text: whitespace and comments, identifiers, numbers, strings,
// asset paths and prim paths, with 1-based line/column for messages. Private to schemas/.
// Errors are thrown as ParseError and turned into one Diagnostic at the parser's boundary.

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "base/diagnostics.h"

namespace hds {

class UsdaScanner {
 public:
  UsdaScanner(std::string_view text, const std::string& file)
      : begin_(text.data()), p_(text.data()), end_(text.data() + text.size()), file_(file) {
    lineScanPos_ = begin_;
  }

  const char* pos() const { return p_; }
  void SetPos(const char* p) { p_ = p; }
  bool AtEnd() const { return p_ >= end_; }
  char Peek(size_t ahead = 0) const { return p_ + ahead < end_ ? p_[ahead] : '\0'; }
  void Advance(size_t n = 1) { p_ += n; }
  const char* begin() const { return begin_; }
  const char* end() const { return end_; }
  const std::string& file() const { return file_; }
  // True when the last Skip() crossed a line break (USD separates statements by lines).
  bool SawNewline() const { return newline_; }

  static bool IsIdentStart(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
           static_cast<unsigned char>(c) >= 0x80;
  }
  static bool IsIdentChar(char c) { return IsIdentStart(c) || (c >= '0' && c <= '9'); }
  static bool IsDigit(char c) { return c >= '0' && c <= '9'; }

  // Skips blanks, line breaks and comments (`#`, `//`, `/* */`).
  void Skip() {
    newline_ = false;
    while (p_ < end_) {
      const char c = *p_;
      if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        ++p_;
      } else if (c == '\n') {
        newline_ = true;
        ++p_;
      } else if (c == '#' || (c == '/' && p_ + 1 < end_ && p_[1] == '/')) {
        const void* nl = std::memchr(p_, '\n', size_t(end_ - p_));
        p_ = nl ? static_cast<const char*>(nl) : end_;
      } else if (c == '/' && p_ + 1 < end_ && p_[1] == '*') {
        const char* close = Find(p_ + 2, "*/");
        if (!close)
          Fail(p_, "unterminated comment: expected '*/' to close the '/*', found end of file");
        if (std::find(p_, close, '\n') != close) newline_ = true;
        p_ = close + 2;
      } else {
        break;
      }
    }
  }

  bool TryConsume(char c) {
    if (p_ < end_ && *p_ == c) {
      ++p_;
      return true;
    }
    return false;
  }

  // Identifier, optionally namespaced with ':' ("primvars:st:indices").
  std::string_view ReadIdentifier(bool allowNamespaces) {
    const char* s = p_;
    while (p_ < end_ && (IsIdentChar(*p_) || (allowNamespaces && *p_ == ':' && p_ + 1 < end_ &&
                                              IsIdentStart(p_[1]) && p_ > s)))
      ++p_;
    return std::string_view(s, size_t(p_ - s));
  }

  // Keyword-sized look-ahead: the identifier at the cursor without consuming it.
  std::string_view PeekIdentifier() const {
    const char* q = p_;
    while (q < end_ && IsIdentChar(*q)) ++q;
    return std::string_view(p_, size_t(q - p_));
  }

  bool AtNumberStart() const {
    const char c = Peek();
    if (IsDigit(c)) return true;
    if (c == '.') return IsDigit(Peek(1));
    if (c == '-' || c == '+') {
      const char d = Peek(1);
      return IsDigit(d) || d == '.' || d == 'i' || d == 'n';
    }
    return false;
  }

  // Numbers in every USD spelling: 1, -2, .5, 1e-5, 1.E3, inf, -inf, nan.
  double ReadNumber() {
    const char* s = p_;
    const char* q = p_;
    bool negative = false;
    if (q < end_ && (*q == '+' || *q == '-')) {
      negative = *q == '-';
      ++q;
    }
    // Fast path: plain integers (most of a mesh's indices and many coordinates).
    const char* d = q;
    uint64_t acc = 0;
    while (d < end_ && IsDigit(*d) && d - q < 18) acc = acc * 10 + uint64_t(*d++ - '0');
    if (d > q && (d >= end_ || !(IsDigit(*d) || *d == '.' || *d == 'e' || *d == 'E'))) {
      p_ = d;
      CheckNumberEnd(s);
      const double v = double(acc);
      return negative ? -v : v;
    }
    double v = 0.0;
    const char* from = (s < end_ && *s == '+') ? s + 1 : s;
    auto r = std::from_chars(from, end_, v);
    if (r.ec == std::errc::invalid_argument || (from < end_ && *from == '-' && s != from))
      Fail(s, "expected a number, found " + Describe(s));
    if (r.ec == std::errc::result_out_of_range)
      v = std::strtod(std::string(from, r.ptr).c_str(), nullptr);
    p_ = r.ptr;
    CheckNumberEnd(s);
    return v;
  }

  // "..." / '...' / """...""" / '''...''' with C-style escapes.
  std::string ReadString() {
    const char* s = p_;
    const char quote = *p_;
    const bool triple = Peek(1) == quote && Peek(2) == quote;
    p_ += triple ? 3 : 1;
    std::string out;
    for (;;) {
      const char* run = p_;
      while (p_ < end_ && *p_ != quote && *p_ != '\\' && *p_ != '\0' && (triple || *p_ != '\n'))
        ++p_;
      out.append(run, size_t(p_ - run));
      if (p_ >= end_)
        Fail(s, "unterminated string: expected a closing " + QuoteText(quote, triple) +
                    ", found end of file");
      const char c = *p_;
      if (c == '\0') FailNul(p_, "a string");
      if (c == '\n')
        Fail(s, "unterminated string: expected a closing " + QuoteText(quote, triple) +
                    " before the end of the line");
      if (c == quote) {
        if (!triple) {
          ++p_;
          return out;
        }
        if (Peek(1) == quote && Peek(2) == quote) {
          p_ += 3;
          return out;
        }
        out.push_back(c);
        ++p_;
        continue;
      }
      // Backslash escape.
      ++p_;
      if (p_ >= end_)
        Fail(s, "unterminated string: expected a closing " + QuoteText(quote, triple) +
                    ", found end of file");
      const char e = *p_++;
      switch (e) {
        case 'n':
          out.push_back('\n');
          break;
        case 't':
          out.push_back('\t');
          break;
        case 'r':
          out.push_back('\r');
          break;
        case 'a':
          out.push_back('\a');
          break;
        case 'b':
          out.push_back('\b');
          break;
        case 'f':
          out.push_back('\f');
          break;
        case 'v':
          out.push_back('\v');
          break;
        case '\n':
          break;  // line continuation
        case 'x': {
          int value = 0, digits = 0;
          while (digits < 2 && p_ < end_ && HexValue(*p_) >= 0)
            value = value * 16 + HexValue(*p_++), ++digits;
          if (digits == 0) Fail(p_ - 2, "expected hex digits after '\\x' in string");
          if (value == 0) FailNul(p_ - 2 - digits, "a string");
          out.push_back(char(value));
          break;
        }
        default:
          if (e >= '0' && e <= '7') {
            int value = e - '0', digits = 1;
            while (digits < 3 && p_ < end_ && *p_ >= '0' && *p_ <= '7')
              value = value * 8 + (*p_++ - '0'), ++digits;
            if ((value & 0xff) == 0) FailNul(p_ - 1 - digits, "a string");
            out.push_back(char(value & 0xff));
          } else {
            out.push_back(e);  // \" \' \\ and unknown escapes keep the character
          }
      }
    }
  }

  // @path@ or @@@path with @ inside@@@ (where \@@@ is a literal @@@).
  std::string ReadAsset() {
    const char* s = p_;
    std::string out;
    if (Peek(1) == '@' && Peek(2) == '@') {
      p_ += 3;
      for (;;) {
        if (p_ >= end_) Fail(s, "unterminated asset path: expected '@@@', found end of file");
        if (*p_ == '\\' && Peek(1) == '@' && Peek(2) == '@' && Peek(3) == '@') {
          out += "@@@";
          p_ += 4;
        } else if (*p_ == '@' && Peek(1) == '@' && Peek(2) == '@') {
          p_ += 3;
          // "@@@a@@@@" ends with the last three of a run of @.
          while (p_ < end_ && *p_ == '@') out.push_back('@'), ++p_;
          return out;
        } else {
          if (*p_ == '\0') FailNul(p_, "an asset path");
          out.push_back(*p_++);
        }
      }
    }
    ++p_;
    const char* run = p_;
    while (p_ < end_ && *p_ != '@' && *p_ != '\n' && *p_ != '\0') ++p_;
    if (p_ < end_ && *p_ == '\0') FailNul(p_, "an asset path");
    if (p_ >= end_ || *p_ != '@') Fail(s, "unterminated asset path: expected a closing '@'");
    out.assign(run, size_t(p_ - run));
    ++p_;
    return out;
  }

  // </A/B.prop> -> "/A/B.prop"
  std::string ReadPath() {
    const char* s = p_;
    ++p_;
    const char* run = p_;
    while (p_ < end_ && *p_ != '>' && *p_ != '\n' && *p_ != '\0') ++p_;
    if (p_ < end_ && *p_ == '\0') FailNul(p_, "a path");
    if (p_ >= end_ || *p_ != '>') Fail(s, "unterminated path: expected a closing '>'");
    std::string out(run, size_t(p_ - run));
    ++p_;
    return out;
  }

  int Line(const char* at) {
    if (at < lineScanPos_) {
      lineScanPos_ = begin_;
      lineScanLine_ = 1;
    }
    lineScanLine_ += int(std::count(lineScanPos_, at, '\n'));
    lineScanPos_ = at;
    return lineScanLine_;
  }

  int Column(const char* at) const {
    const char* q = at;
    while (q > begin_ && q[-1] != '\n') --q;
    return int(at - q) + 1;
  }

  SourceLocation Where(const char* at, const std::string& prim = {}) {
    if (at > end_) at = end_;
    SourceLocation w;
    w.file = file_;
    w.line = Line(at);
    w.column = Column(at);
    w.prim = prim;
    return w;
  }

  [[noreturn]] void Fail(const char* at, const std::string& message) {
    throw ParseError(Where(at, failPrim_), message);
  }

  // A NUL byte would cut a name or path short wherever it is used as a C string (a prim
  // name printed by inspect, a file opened): refused like any other syntax error.
  [[noreturn]] void FailNul(const char* at, const char* what) {
    Fail(at, std::string("NUL byte in ") + what + " (USD text cannot hold one)");
  }

  // What the user wrote at `at`, for "found ..." in messages.
  std::string Describe(const char* at) const {
    if (at >= end_) return "end of file";
    const char c = *at;
    if (c == '\n' || c == '\r') return "end of line";
    const char* q = at;
    if (IsIdentStart(c)) {
      while (q < end_ && (IsIdentChar(*q) || *q == ':') && q - at < 40) ++q;
    } else if (IsDigit(c) || c == '-' || c == '+' || c == '.') {
      ++q;
      while (q < end_ && (IsIdentChar(*q) || *q == '.' || *q == '-' || *q == '+') && q - at < 40)
        ++q;
    } else {
      ++q;
    }
    std::string s;
    for (const char* r = at; r < q; ++r) {
      const unsigned char u = static_cast<unsigned char>(*r);
      if (u < 0x20 || u == 0x7f) {
        static const char* kHex = "0123456789abcdef";
        s += "\\x";
        s.push_back(kHex[u >> 4]);
        s.push_back(kHex[u & 15]);
      } else {
        s.push_back(*r);
      }
    }
    return "'" + s + "'";
  }

  // Prim path attached to errors thrown from here on (set by the parser as it descends).
  void SetFailPrim(const std::string& prim) { failPrim_ = prim; }

 private:
  const char* Find(const char* from, const char* needle) const {
    const size_t n = std::strlen(needle);
    for (const char* q = from; q + n <= end_; ++q)
      if (std::memcmp(q, needle, n) == 0) return q;
    return nullptr;
  }

  static int HexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  }

  static std::string QuoteText(char quote, bool triple) {
    std::string q(triple ? 3 : 1, quote);
    return "'" + q + "'";
  }

  void CheckNumberEnd(const char* s) {
    if (p_ < end_ && (IsIdentChar(*p_) || *p_ == '.' || *p_ == '"' || *p_ == '@')) {
      const char* q = p_;
      while (q < end_ && (IsIdentChar(*q) || *q == '.' || *q == '-' || *q == '+')) ++q;
      Fail(s, "malformed number '" + std::string(s, size_t(q - s)) + "'");
    }
  }

  const char* begin_;
  const char* p_;
  const char* end_;
  const std::string& file_;
  bool newline_ = false;
  const char* lineScanPos_;
  int lineScanLine_ = 1;
  std::string failPrim_;
};

}  // namespace hds
