#include "tools/cli_util.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>

#include "base/memory_budget.h"
#include "base/temporary_file.h"

namespace hds {

ArgReader::ArgReader(int argc, char** argv, std::string command)
    : args_(argv, argv + argc), command_(std::move(command)) {}

bool ArgReader::Next() {
  if (next_ >= args_.size()) return false;
  flag_ = args_[next_++];
  hasInlineValue_ = false;
  const size_t eq = flag_.find('=');
  if (flag_.size() > 2 && flag_[0] == '-' && flag_[1] == '-' && eq != std::string::npos) {
    inlineValue_ = flag_.substr(eq + 1);
    flag_ = flag_.substr(0, eq);
    hasInlineValue_ = true;
  }
  return true;
}

bool ArgReader::Value(std::string* out) {
  if (hasInlineValue_) {
    *out = inlineValue_;
    return true;
  }
  if (next_ >= args_.size()) return Fail(flag_ + " needs a value");
  *out = args_[next_++];
  return true;
}

bool ArgReader::IntValue(int* out, int lo, int hi) {
  std::string v;
  if (!Value(&v)) return false;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end || errno || n < lo || n > hi)
    return Fail(flag_ + " expects an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
                ", got '" + v + "'");
  *out = int(n);
  return true;
}

bool ArgReader::DirectoryValue(std::vector<std::string>* out) {
  std::string v;
  if (!Value(&v)) return false;
  std::error_code ec;
  if (v.empty() || !std::filesystem::is_directory(v, ec))
    return Fail(flag_ + " expects an existing directory, got '" + v + "'");
  out->push_back(v);
  return true;
}

bool ArgReader::FloatValue(double* out) {
  std::string v;
  if (!Value(&v)) return false;
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end) return Fail(flag_ + " expects a number, got '" + v + "'");
  *out = d;
  return true;
}

bool ArgReader::MemoryLimitValue() {
  std::string v;
  size_t bytes = 0;
  if (!Value(&v)) return false;
  if (!ParseMemorySize(v, &bytes))
    return Fail(flag_ + " expects a size such as 2G, 512M or 4096, got '" + v + "'");
  SetMemoryBudgetBytes(bytes);
  return true;
}

bool ArgReader::Fail(const std::string& message) const {
  std::fprintf(stderr, "hdstylized %s: %s\n", command_.c_str(), message.c_str());
  return false;
}

std::vector<std::string> SplitList(const std::string& s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= s.size()) {
    const size_t comma = s.find(',', start);
    const std::string item =
        s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void PrintDiagnostics(const Diagnostics& diag) {
  for (const Diagnostic& d : diag.All()) std::fprintf(stderr, "%s\n", d.Format().c_str());
}

int ReportError(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "hdstylized %s: error: %s\n", command.c_str(), message.c_str());
  return 1;
}

bool WriteTextFileAtomic(const std::string& path, const std::string& text, std::string* error) {
  return WriteFileAtomic(path, text.data(), text.size(), error);
}

}  // namespace hds
