#include "shading/glsl_library.h"

#include <set>
#include <sstream>

namespace hds {
namespace {

// The file name of an `#include "name"` line, or "" when the line is no include.
std::string IncludedName(const std::string& line) {
  size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line[i] != '#') return "";
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string::npos || line.compare(i, 7, "include") != 0) return "";
  size_t open = line.find('"', i + 7);
  if (open == std::string::npos) return "";
  size_t close = line.find('"', open + 1);
  if (close == std::string::npos) return "";
  return line.substr(open + 1, close - open - 1);
}

bool Append(const std::string& name, std::set<std::string>& included, std::string& out,
            std::vector<std::string>& stack, std::string* error) {
  if (included.count(name)) return true;
  const auto& files = EmbeddedGlslFiles();
  auto it = files.find(name);
  if (it == files.end()) {
    if (error) {
      *error = "unknown GLSL file \"" + name + "\"";
      if (!stack.empty()) *error += " (included from \"" + stack.back() + "\")";
    }
    return false;
  }
  included.insert(name);
  stack.push_back(name);
  std::istringstream in(it->second);
  std::string line;
  while (std::getline(in, line)) {
    std::string child = IncludedName(line);
    if (child.empty()) {
      out += line;
      out += '\n';
    } else if (!Append(child, included, out, stack, error)) {
      return false;
    }
  }
  stack.pop_back();
  return true;
}

}  // namespace

std::vector<std::string> GlslFileNames() {
  std::vector<std::string> names;
  for (const auto& entry : EmbeddedGlslFiles()) names.push_back(entry.first);
  return names;
}

std::optional<std::string> GlslSources(const std::vector<std::string>& names, std::string* error) {
  std::set<std::string> included;
  std::vector<std::string> stack;
  std::string out;
  for (const auto& name : names) {
    if (!Append(name, included, out, stack, error)) return std::nullopt;
  }
  return out;
}

std::optional<std::string> GlslSource(const std::string& name, std::string* error) {
  return GlslSources({name}, error);
}

}  // namespace hds
