#pragma once
// .usdz packages: zip archives (read with libzip) whose first file is the root layer and whose
// other files (layers, textures, nested packages) are addressed as package-relative paths,
// "/dir/pkg.usdz[sub/tex.png]", nested as "/dir/a.usdz[b.usdz[c.usda]]" (USD's notation, see
// OpenUSD pxr/usd/usd/usdzFileFormat.cpp and zipFile.cpp). Nothing is extracted to disk.

#include <string>
#include <string_view>
#include <vector>

namespace hds {

// True for "pkg.usdz[member]" paths.
bool IsPackagePath(const std::string& path);
// "/a.usdz" + "b.usdz[c]"-style joining: Join("/a.usdz[b.usdz]", "c") = "/a.usdz[b.usdz[c]]".
std::string JoinPackagePath(const std::string& package, const std::string& member);
// Splits "/a.usdz[b.usdz[c]]" into "/a.usdz[b.usdz]" (the innermost package) and "c".
// False when `path` is not a package path.
bool SplitInnermostPackage(const std::string& path, std::string& package, std::string& member);
// True when the bytes start with a zip local file header ("PK\3\4").
bool LooksLikeZip(std::string_view head);

// The bytes of a file on disk or inside a (nested) package. Errors name the package and the
// member ("package '/a.usdz' has no file 'tex/x.png'", "... is not a zip archive").
bool ReadAssetBytes(const std::string& path, std::string& bytes, std::string& error);
// Names of the files in the package at `path` (a file or a package member), in archive order.
bool ListPackage(const std::string& path, std::vector<std::string>& names, std::string& error);
// True when the package holds `member` (listings are cached per package path).
bool PackageHasFile(const std::string& package, const std::string& member);
// The package's first file (its root layer), "" when it cannot be read.
std::string PackageRootFile(const std::string& package);

}  // namespace hds
