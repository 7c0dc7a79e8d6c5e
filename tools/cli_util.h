#pragma once
// What every subcommand shares: argument reading, error reporting, atomic text output.

#include <string>
#include <vector>

#include "base/diagnostics.h"

namespace hds {

// Walks argv (argv[0] is the subcommand): Next() moves to each argument; flags take their
// value from the next argument or after '=' (--frames=1-10).
class ArgReader {
 public:
  ArgReader(int argc, char** argv, std::string command);
  bool Next();
  const std::string& flag() const { return flag_; }
  bool Value(std::string* out);
  bool IntValue(int* out, int lo, int hi);
  bool FloatValue(double* out);
  // An existing directory, appended to *out (the flag may be repeated).
  bool DirectoryValue(std::vector<std::string>* out);
  // A size (2G, 512M, 4096) that becomes the memory budget of this run (--memory-limit).
  bool MemoryLimitValue();
  // Prints "hdstylized <command>: <message>" and returns false.
  bool Fail(const std::string& message) const;

 private:
  std::vector<std::string> args_;
  std::string command_;
  size_t next_ = 1;
  std::string flag_;
  std::string inlineValue_;
  bool hasInlineValue_ = false;
};

std::vector<std::string> SplitList(const std::string& commaSeparated);
// Prints every diagnostic on stderr, one line each.
void PrintDiagnostics(const Diagnostics& diag);
// Prints "hdstylized <command>: error: <message>" and returns 1.
int ReportError(const std::string& command, const std::string& message);
// Writes `text` to `path` through a temporary file and a rename; an existing file is replaced
// only when the new one is complete.
bool WriteTextFileAtomic(const std::string& path, const std::string& text, std::string* error);

}  // namespace hds
