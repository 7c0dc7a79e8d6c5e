#pragma once
// The page `hdstylized serve` serves: its files are embedded in the binary (tools/serve/page,
// cmake/EmbedFiles.cmake), so nothing is read from disk and no request can reach a file
// outside them.

#include <string>

namespace hds {

struct StaticResponse {
  int status = 200;         // 200, 400 (a path that tries to leave the page), 404
  std::string contentType;  // of the file; text/plain for errors
  std::string body;
};

// The answer to a GET of `target` (the request line's path, with its query). "/" is the page.
// Any "..", backslash, NUL or percent-encoded byte in the path is refused with 400 before
// anything is looked up.
StaticResponse ServeStatic(const std::string& target);

}  // namespace hds
