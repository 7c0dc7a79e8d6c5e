#pragma once
// Prim paths ("/World/Mesh", "/Mat/Tex.outputs:rgb") and asset paths, as plain strings.
// Shared by the stage readers and the scene delegate.

#include <string>

namespace hds {

// "/A/B" -> "/A"; "/A" -> "/"; "/" -> "".
std::string ParentPath(const std::string& primPath);
// Last element: "/A/B" -> "B".
std::string PathName(const std::string& primPath);
// "/" + "B" -> "/B"; "/A" + "B" -> "/A/B".
std::string AppendChild(const std::string& primPath, const std::string& child);
// Number of elements: "/" -> 0, "/A/B" -> 2.
int PathDepth(const std::string& primPath);
// True when `path` is `prefix` or lies below it (a child prim or a property of it).
bool HasPathPrefix(const std::string& path, const std::string& prefix);
// Replaces the leading `from` of `path` with `to` (HasPathPrefix(path, from) must hold).
std::string ReplacePathPrefix(const std::string& path, const std::string& from,
                              const std::string& to);
// Makes a relative target ("../Mat", "Child.prop", ".prop") absolute against `anchorPrim`.
std::string MakeAbsolutePath(const std::string& path, const std::string& anchorPrim);

// Resolves an asset path as authored in `anchorLayer` (a file path): absolute paths stay,
// relative ones are taken from the anchor layer's folder. Lexically normalized. Inside a
// .usdz package ("/a.usdz[sub/l.usda]") relative paths stay in the package
// ("/a.usdz[sub/tex.png]"); "@b.usdz[x]@" names a file in package b.usdz.
std::string ResolveAssetPath(const std::string& assetPath, const std::string& anchorLayer);

}  // namespace hds
