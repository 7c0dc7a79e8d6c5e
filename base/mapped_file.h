#pragma once
// A read-only memory map of a local file: binary layers are read in place, without a copy.
// Private to schemas/.

#include <string>
#include <string_view>

namespace hds {

class MappedFile {
 public:
  MappedFile() = default;
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  ~MappedFile();
  // Maps `path`; on failure returns false with a reason ("no such file", "not a regular
  // file", ...). An empty file maps to empty bytes.
  bool Open(const std::string& path, std::string& error);
  std::string_view bytes() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace hds
