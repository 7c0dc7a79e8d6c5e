#pragma once
// The structure of a USD crate file (binary .usdc): the bootstrap header, the table of
// contents and the six structural sections (TOKENS, STRINGS, FIELDS, FIELDSETS, PATHS, SPECS),
// read from bytes the caller keeps alive (a memory map). Values are decoded separately, on
// request (crate_values.h). The format is defined by OpenUSD's pxr/usd/usd/crateFile.cpp
// (v24.x; pxr/usd/sdf/ in later releases). Private to schemas/.
//
// Every offset, count and size is checked against the file before it is used; a violation
// throws ParseError naming the file and the section.

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "base/diagnostics.h"

namespace hds::crate {

struct Version {
  int major = 0, minor = 0, patch = 0;
  bool AtLeast(int mi, int pa = 0) const { return minor > mi || (minor == mi && patch >= pa); }
  std::string Str() const;
};
// The versions this reader understands (USD reads every minor up to its own).
constexpr int kOldestMinor = 4;   // 0.4.0: compressed structural sections
constexpr int kNewestMinor = 11;  // 0.11.0: relocates

// A value's 64-bit reference: type, flags and a 48-bit payload (the value itself when
// inlined, else the file offset of its data).
struct ValueRep {
  uint64_t bits = 0;
  bool IsArray() const { return (bits >> 63) & 1; }
  bool IsInlined() const { return (bits >> 62) & 1; }
  bool IsCompressed() const { return (bits >> 61) & 1; }
  int Type() const { return int((bits >> 48) & 0xFF); }
  uint64_t Payload() const { return bits & ((uint64_t(1) << 48) - 1); }
  uint32_t Inline32() const { return uint32_t(bits & 0xFFFFFFFFu); }
};

// SdfSpecType values as stored.
enum class SpecType : uint32_t {
  Unknown = 0,
  Attribute,
  Connection,
  Expression,
  Mapper,
  MapperArg,
  Prim,
  PseudoRoot,
  Relationship,
  RelationshipTarget,
  Variant,
  VariantSet
};

struct Field {
  uint32_t token = 0;  // field name
  ValueRep rep;
};

struct Spec {
  uint32_t path = 0;
  uint32_t fieldSet = 0;  // index of the first field of a run ended by kFieldSetEnd
  SpecType type = SpecType::Unknown;
};
constexpr uint32_t kFieldSetEnd = ~0u;

// One decoded path: its text ("/A/B{set=v}C.prop") and what its last element is. Indices
// the tree does not define are the empty path (a reference without a prim path uses it).
struct PathEntry {
  enum class Kind { Unset, Root, Prim, VariantSelection, Property, Target };
  Kind kind = Kind::Unset;
  std::string text;
};

class CrateFile {
 public:
  // Reads the structure; throws ParseError for anything the file cannot hold or a version
  // this reader does not know.
  // `bytes` is shared so that arrays decoded on first use (after the read) can still reach
  // them; the file's bytes are a copy, never a memory map that another process could truncate.
  CrateFile(std::shared_ptr<const std::string> bytes, std::string identifier);

  Version version;
  std::vector<std::string> tokens;
  std::vector<uint32_t> strings;  // token indices
  std::vector<Field> fields;
  std::vector<uint32_t> fieldSets;
  std::vector<PathEntry> paths;
  std::vector<Spec> specs;

  const std::string& Token(uint32_t i, const char* what) const;
  const std::string& String(uint32_t i, const char* what) const;
  const PathEntry& Path(uint32_t i, const char* what) const;
  std::string_view bytes() const { return bytes_; }
  const std::shared_ptr<const std::string>& sharedBytes() const { return owner_; }
  const std::string& identifier() const { return identifier_; }

  [[noreturn]] void Fail(const std::string& section, const std::string& what) const;
  // Decoded values stay in the layer: their bytes add up against the memory budget
  // (--memory-limit), so a small file whose arrays claim gigabytes, or that points many fields
  // at one large array, fails with a message instead of exhausting the machine. `Keep` adds
  // to the total; `CheckFits` only asks whether a transient buffer fits beside it.
  void Keep(const std::string& section, uint64_t bytes) const;
  void CheckFits(const std::string& section, uint64_t bytes) const;

 private:
  struct Section {
    std::string name;
    uint64_t start = 0, size = 0;
  };
  const Section& FindSection(const char* name) const;
  void ReadTokens();
  void ReadStrings();
  void ReadFields();
  void ReadFieldSets();
  void ReadPaths();
  void ReadSpecs();

  std::shared_ptr<const std::string> owner_;
  std::string_view bytes_;
  std::string identifier_;
  std::vector<Section> sections_;
  mutable uint64_t keptBytes_ = 0;
};

// A bounds-checked read position inside [begin, end) of a crate file. Every read past the
// end throws ParseError naming the section.
class Cursor {
 public:
  Cursor(const CrateFile& file, std::string section, uint64_t begin, uint64_t end, uint64_t pos);
  // The whole file (value data lives anywhere between the bootstrap and the TOC).
  Cursor(const CrateFile& file, std::string section, uint64_t pos);

  template <class T>
  T Read() {
    T v;
    std::memcpy(&v, Take(sizeof v), sizeof v);
    return v;
  }
  const char* Take(size_t n);
  void Seek(uint64_t pos);
  uint64_t pos() const { return pos_; }
  uint64_t Remaining() const { return end_ - pos_; }
  // A count of `elementBytes`-sized elements that must fit in what is left.
  uint64_t ReadCount(size_t elementBytes, bool wide = true);
  // uint64 compressed size, then that many bytes of compressed integers.
  std::vector<uint32_t> ReadCompressedInts32(uint64_t count);
  std::vector<uint64_t> ReadCompressedInts64(uint64_t count);
  [[noreturn]] void Fail(const std::string& what) const { file_.Fail(section_, what); }
  void Keep(uint64_t bytes) const { file_.Keep(section_, bytes); }
  void CheckFits(uint64_t bytes) const { file_.CheckFits(section_, bytes); }
  const std::string& section() const { return section_; }

 private:
  const CrateFile& file_;
  std::string section_;
  uint64_t begin_, end_, pos_;
};

}  // namespace hds::crate
