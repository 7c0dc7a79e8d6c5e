#include "tools/serve/static_files.h"

#include <map>

namespace hds {

const std::map<std::string, std::string>& EmbeddedPageFiles();  // page_embedded.cpp

namespace {

std::string ContentType(const std::string& name) {
  auto ends = [&](const char* ext) {
    const std::string e(ext);
    return name.size() >= e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  return "application/octet-stream";
}

StaticResponse Error(int status, const std::string& message) {
  return {status, "text/plain; charset=utf-8", message + "\n"};
}

}  // namespace

StaticResponse ServeStatic(const std::string& target) {
  std::string path = target.substr(0, target.find('?'));
  // Encoded bytes are refused, not decoded: the page's own names need none, and whatever a
  // decoder would make of "%2e%2e" or "%2f" is then never a question.
  if (path.empty() || path[0] != '/' || path.find("..") != std::string::npos ||
      path.find('\\') != std::string::npos || path.find('%') != std::string::npos ||
      path.find('\0') != std::string::npos || path.find("//") != std::string::npos)
    return Error(400, "refused: the path must name a file of the page");
  if (path == "/") path = "/index.html";
  const auto& files = EmbeddedPageFiles();
  auto it = files.find(path.substr(1));
  if (it == files.end()) return Error(404, "not found");
  return {200, ContentType(it->first), it->second};
}

}  // namespace hds
