// What a glTF file may read, checked before and while tinygltf reads it: the file itself only
// when it is a regular file of bounded size with bounded JSON nesting; its buffers only from
// inside its own folder (or a folder the user allowed), only as regular files, and with a
// refusal that says nothing about the target (not whether it exists, nor its size).

#include <algorithm>
#include <filesystem>

#include "base/json_depth.h"
#include "base/regular_file.h"
#include "schemas/asset_folders.h"
#include "schemas/gltf_internal.h"

namespace hds::gltf {

namespace {

struct Confinement {
  std::string folder;
  std::vector<std::string> allowed;
};

// Always true: existence is for ReadConfined to decide (and not to reveal).
bool AnyFileExists(const std::string&, void*) { return true; }

std::string NoExpansion(const std::string& path, void*) { return path; }

bool ReadConfined(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                  void* user) {
  const Confinement& c = *static_cast<const Confinement*>(user);
  // tinygltf joins an absolute URI to the folder as "folder//etc/x": undo that, so the
  // absolute path is what is checked (and read when allowed).
  const bool absoluteUri = path.compare(0, c.folder.size() + 2, c.folder + "//") == 0;
  const std::string target = absoluteUri ? path.substr(c.folder.size() + 1) : path;
  if (!IsInsideAssetFolders(target, c.folder, c.allowed)) {
    *err = "outside the glTF file's folder; refused (--allow-asset-path DIR allows a folder)";
    return false;
  }
  std::string bytes, error;
  if (!ReadRegularFile(target, kMaxGltfFileBytes, &bytes, &error)) {
    *err = error;
    return false;
  }
  out->assign(bytes.begin(), bytes.end());
  return true;
}

bool NoWrites(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "writing is not supported";
  return false;
}

// The JSON chunk of a .glb (header: magic, version, length; then chunk length, type, data),
// or the whole text of a .gltf.
std::string_view JsonText(const std::string& bytes) {
  if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0) return bytes;
  const auto u32 = [&](size_t at) {
    return uint32_t(uint8_t(bytes[at])) | uint32_t(uint8_t(bytes[at + 1])) << 8 |
           uint32_t(uint8_t(bytes[at + 2])) << 16 | uint32_t(uint8_t(bytes[at + 3])) << 24;
  };
  const size_t length = std::min<size_t>(u32(12), bytes.size() - 20);
  return std::string_view(bytes).substr(20, length);
}

}  // namespace

bool KeepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void*) {
  image->image.assign(bytes, bytes + std::max(size, 0));
  image->as_is = true;
  return true;
}

bool LoadGltfModel(const std::string& path, const std::vector<std::string>& allowedAssetPaths,
                   tinygltf::Model* model, std::string* err, std::string* warn) {
  std::string bytes, error;
  if (!ReadRegularFile(path, kMaxGltfFileBytes, &bytes, &error)) {
    *err = "cannot open glTF file: " + error;
    return false;
  }
  const std::string_view json = JsonText(bytes);
  if (JsonNestingDepth(json) > kMaxJsonDepth) {
    *err = "its JSON nests arrays and objects more than " + std::to_string(kMaxJsonDepth) +
           " deep; not read";
    return false;
  }
  CheckGltfJson(json);  // throws GltfError for what tinygltf would silently accept

  std::error_code ec;
  Confinement confinement{
      std::filesystem::absolute(std::filesystem::path(path), ec).parent_path().string(),
      allowedAssetPaths};
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(KeepImageBytes, nullptr);
  loader.SetFsCallbacks({AnyFileExists, NoExpansion, ReadConfined, NoWrites, &confinement});
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0)
    return loader.LoadBinaryFromMemory(model, err, warn, data, unsigned(bytes.size()),
                                       confinement.folder);
  return loader.LoadASCIIFromString(model, err, warn, bytes.data(), unsigned(bytes.size()),
                                    confinement.folder);
}

}  // namespace hds::gltf
