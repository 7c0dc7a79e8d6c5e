#include "base/usdz_package.h"

#include <zip.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "base/memory_budget.h"

namespace hds {

namespace {

// Members larger than this are refused before they are read (a layer or texture that big
// inside a package is a corrupt size field, not an asset).
constexpr zip_uint64_t kMaxMemberBytes = zip_uint64_t(1) << 30;

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
using ZipPtr = std::unique_ptr<zip_t, ZipCloser>;

std::string ZipError(int code) {
  zip_error_t e;
  zip_error_init_with_code(&e, code);
  std::string s = zip_error_strerror(&e);
  zip_error_fini(&e);
  return s;
}

// An open archive over a file or over bytes (a nested package), with the bytes kept alive.
struct Archive {
  ZipPtr zip;
  std::shared_ptr<std::string> bytes;
};

bool OpenArchive(const std::string& packagePath, Archive& out, std::string& error);

bool ReadMember(Archive& archive, const std::string& packageName, const std::string& member,
                std::string& bytes, std::string& error) {
  const zip_int64_t index = zip_name_locate(archive.zip.get(), member.c_str(), 0);
  if (index < 0) {
    error = "package '" + packageName + "' has no file '" + member + "'";
    return false;
  }
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(archive.zip.get(), zip_uint64_t(index), 0, &st) != 0 ||
      !(st.valid & ZIP_STAT_SIZE)) {
    error = "package '" + packageName + "': cannot read the entry of '" + member + "'";
    return false;
  }
  if (st.size > kMaxMemberBytes) {
    error = "package '" + packageName + "': file '" + member + "' claims " +
            std::to_string(st.size) + " bytes, over the limit of 1 GiB";
    return false;
  }
  if (st.size > MemoryBudgetBytes()) {
    error = "package '" + packageName + "': file '" + member + "' is " +
            MemoryText(double(st.size)) + " unpacked, over the memory limit of " +
            MemoryText(double(MemoryBudgetBytes())) + " (--memory-limit)";
    return false;
  }
  zip_file_t* f = zip_fopen_index(archive.zip.get(), zip_uint64_t(index), 0);
  if (!f) {
    error = "package '" + packageName + "': cannot open '" + member +
            "': " + zip_strerror(archive.zip.get());
    return false;
  }
  bytes.resize(size_t(st.size));
  const zip_int64_t got = st.size ? zip_fread(f, bytes.data(), st.size) : 0;
  const std::string readError = got < 0 ? zip_file_strerror(f) : "";
  zip_fclose(f);
  if (got < 0 || zip_uint64_t(got) != st.size) {
    error = "package '" + packageName + "': file '" + member + "' is truncated or corrupt" +
            (readError.empty() ? "" : ": " + readError);
    return false;
  }
  return true;
}

bool OpenArchive(const std::string& packagePath, Archive& out, std::string& error) {
  std::string outer, member;
  if (!SplitInnermostPackage(packagePath, outer, member)) {
    int code = 0;
    zip_t* z = zip_open(packagePath.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &code);
    if (!z) {
      error = code == ZIP_ER_NOENT ? "cannot open package '" + packagePath + "': no such file"
                                   : "package '" + packagePath +
                                         "' is not a readable zip archive: " + ZipError(code);
      return false;
    }
    out.zip.reset(z);
    return true;
  }
  // A package inside a package: read its bytes, then open them in memory.
  Archive parent;
  if (!OpenArchive(outer, parent, error)) return false;
  auto bytes = std::make_shared<std::string>();
  if (!ReadMember(parent, outer, member, *bytes, error)) return false;
  zip_error_t zerr;
  zip_error_init(&zerr);
  zip_source_t* src = zip_source_buffer_create(bytes->data(), bytes->size(), 0, &zerr);
  zip_t* z = src ? zip_open_from_source(src, ZIP_RDONLY | ZIP_CHECKCONS, &zerr) : nullptr;
  if (!z) {
    error =
        "package '" + packagePath + "' is not a readable zip archive: " + zip_error_strerror(&zerr);
    if (src) zip_source_free(src);
    zip_error_fini(&zerr);
    return false;
  }
  zip_error_fini(&zerr);
  out.zip.reset(z);
  out.bytes = std::move(bytes);
  return true;
}

}  // namespace

bool IsPackagePath(const std::string& path) {
  return !path.empty() && path.back() == ']' && path.find('[') != std::string::npos;
}

std::string JoinPackagePath(const std::string& package, const std::string& member) {
  if (!IsPackagePath(package)) return package + "[" + member + "]";
  size_t closing = 0;
  while (closing < package.size() && package[package.size() - 1 - closing] == ']') ++closing;
  return package.substr(0, package.size() - closing) + "[" + member + "]" +
         std::string(closing, ']');
}

bool SplitInnermostPackage(const std::string& path, std::string& package, std::string& member) {
  if (!IsPackagePath(path)) return false;
  const size_t open = path.rfind('[');
  size_t closing = 0;
  while (closing < path.size() && path[path.size() - 1 - closing] == ']') ++closing;
  if (open + 1 > path.size() - closing) return false;
  member = path.substr(open + 1, path.size() - closing - open - 1);
  package = path.substr(0, open) + std::string(closing - 1, ']');
  return !member.empty();
}

bool LooksLikeZip(std::string_view head) {
  return head.substr(0, 4) == std::string_view("PK\3\4", 4);
}

bool ReadAssetBytes(const std::string& path, std::string& bytes, std::string& error) {
  std::string package, member;
  if (!SplitInnermostPackage(path, package, member)) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      error = "cannot open '" + path + "': no such file";
      return false;
    }
    std::stringstream ss;
    ss << in.rdbuf();
    bytes = ss.str();
    return true;
  }
  Archive archive;
  if (!OpenArchive(package, archive, error)) return false;
  return ReadMember(archive, package, member, bytes, error);
}

bool ListPackage(const std::string& path, std::vector<std::string>& names, std::string& error) {
  Archive archive;
  if (!OpenArchive(path, archive, error)) return false;
  const zip_int64_t n = zip_get_num_entries(archive.zip.get(), 0);
  for (zip_int64_t i = 0; i < n; ++i) {
    const char* name = zip_get_name(archive.zip.get(), zip_uint64_t(i), 0);
    if (name) names.emplace_back(name);
  }
  return true;
}

namespace {

// Listings of packages already opened; resolving asset paths asks for them repeatedly.
const std::vector<std::string>& CachedListing(const std::string& package) {
  static std::mutex mutex;
  static std::map<std::string, std::vector<std::string>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(package);
  if (it == cache.end()) {
    std::vector<std::string> names;
    std::string error;
    ListPackage(package, names, error);  // an unreadable package lists nothing
    it = cache.emplace(package, std::move(names)).first;
  }
  return it->second;
}

}  // namespace

bool PackageHasFile(const std::string& package, const std::string& member) {
  const auto& names = CachedListing(package);
  return std::find(names.begin(), names.end(), member) != names.end();
}

std::string PackageRootFile(const std::string& package) {
  const auto& names = CachedListing(package);
  return names.empty() ? "" : names[0];
}

}  // namespace hds
