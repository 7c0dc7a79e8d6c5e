#include "base/path_util.h"

#include <filesystem>
#include <vector>

#include "base/usdz_package.h"

namespace hds {

std::string ParentPath(const std::string& primPath) {
  if (primPath.empty() || primPath == "/") return "";
  size_t slash = primPath.rfind('/');
  if (slash == 0 || slash == std::string::npos) return "/";
  return primPath.substr(0, slash);
}

std::string PathName(const std::string& primPath) {
  size_t slash = primPath.rfind('/');
  return slash == std::string::npos ? primPath : primPath.substr(slash + 1);
}

std::string AppendChild(const std::string& primPath, const std::string& child) {
  if (primPath == "/" || primPath.empty()) return "/" + child;
  return primPath + "/" + child;
}

int PathDepth(const std::string& primPath) {
  int depth = 0;
  for (char c : primPath) depth += c == '/';
  return primPath == "/" ? 0 : depth;
}

bool HasPathPrefix(const std::string& path, const std::string& prefix) {
  if (prefix == "/") return !path.empty() && path[0] == '/';
  if (path.compare(0, prefix.size(), prefix) != 0) return false;
  if (path.size() == prefix.size()) return true;
  char next = path[prefix.size()];
  return next == '/' || next == '.' || next == '{' || next == '[';
}

std::string ReplacePathPrefix(const std::string& path, const std::string& from,
                              const std::string& to) {
  if (from == "/") {
    if (to == "/") return path;
    return path == "/" ? to : to + path;
  }
  std::string rest = path.substr(from.size());
  if (to == "/") return rest.empty() ? "/" : (rest[0] == '.' ? "/" + rest : rest);
  return to + rest;
}

std::string MakeAbsolutePath(const std::string& path, const std::string& anchorPrim) {
  if (path.empty() || path[0] == '/') return path;
  // Split the prim part from a trailing property part.
  std::string prim = anchorPrim.empty() ? "/" : anchorPrim;
  size_t i = 0;
  while (i < path.size()) {
    if (path.compare(i, 3, "../") == 0) {
      prim = ParentPath(prim);
      i += 3;
    } else if (path.compare(i, 2, "..") == 0 && i + 2 == path.size()) {
      prim = ParentPath(prim);
      i += 2;
    } else if (path.compare(i, 2, "./") == 0) {
      i += 2;
    } else {
      break;
    }
  }
  std::string rest = path.substr(i);
  if (rest.empty()) return prim.empty() ? "/" : prim;
  if (rest[0] == '.') return prim + rest;  // ".prop"
  return AppendChild(prim, rest);
}

std::string ResolveAssetPath(const std::string& assetPath, const std::string& anchorLayer) {
  namespace fs = std::filesystem;
  // "@pkg.usdz[inner/path]@": the package resolves like any file, the inner path stays.
  const size_t open = assetPath.find('[');
  if (open != std::string::npos && IsPackagePath(assetPath))
    return JoinPackagePath(ResolveAssetPath(assetPath.substr(0, open), anchorLayer),
                           assetPath.substr(open + 1, assetPath.size() - open - 2));
  fs::path asset(assetPath);
  if (asset.is_absolute()) return asset.lexically_normal().string();
  // Relative to a layer inside a package: inside that package (USD's package-relative paths).
  std::string package, member;
  if (SplitInnermostPackage(anchorLayer, package, member)) {
    const std::string anchored =
        (fs::path(member).parent_path() / asset).lexically_normal().string();
    // A search path ("dir/layer.usd", not "./" or "../") not found next to its layer is
    // looked up next to the package's root layer, as USD's package resolver does.
    const bool searchPath = assetPath.rfind("./", 0) != 0 && assetPath.rfind("../", 0) != 0;
    if (searchPath && !PackageHasFile(package, anchored)) {
      const std::string fromRoot =
          (fs::path(PackageRootFile(package)).parent_path() / asset).lexically_normal().string();
      if (PackageHasFile(package, fromRoot)) return JoinPackagePath(package, fromRoot);
    }
    return JoinPackagePath(package, anchored);
  }
  fs::path anchorDir = fs::path(anchorLayer).parent_path();
  return (anchorDir / asset).lexically_normal().string();
}

}  // namespace hds
