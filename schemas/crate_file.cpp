#include "schemas/crate_file.h"

#include <algorithm>
#include <memory>

#include "base/memory_budget.h"
#include "schemas/fast_compression.h"
#include "schemas/integer_coding.h"

namespace hds::crate {

namespace {

constexpr size_t kBootstrapBytes = 88;  // ident[8], version[8], tocOffset, reserved[8]
constexpr size_t kSectionBytes = 32;    // name[16], start, size
constexpr uint64_t kMaxElements = uint64_t(1) << 28;
// Paths deeper or longer than this are not real scene paths; refusing them bounds the memory
// their texts take.
constexpr int kMaxPathDepth = 1024;
constexpr size_t kMaxPathBytes = 64 * 1024;

}  // namespace

std::string Version::Str() const {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

// ---- Cursor -------------------------------------------------------------------------------

Cursor::Cursor(const CrateFile& file, std::string section, uint64_t begin, uint64_t end,
               uint64_t pos)
    : file_(file), section_(std::move(section)), begin_(begin), end_(end), pos_(pos) {
  if (pos_ < begin_ || pos_ > end_) Fail("offset " + std::to_string(pos) + " is outside the file");
}

Cursor::Cursor(const CrateFile& file, std::string section, uint64_t pos)
    : Cursor(file, std::move(section), 0, file.bytes().size(),
             std::min<uint64_t>(pos, file.bytes().size())) {
  if (pos > file.bytes().size())
    Fail("offset " + std::to_string(pos) + " is past the end of the file (" +
         std::to_string(file.bytes().size()) + " bytes)");
}

const char* Cursor::Take(size_t n) {
  if (n > end_ - pos_)
    Fail("reading " + std::to_string(n) + " bytes at offset " + std::to_string(pos_) +
         " runs past the end (" + std::to_string(end_) + ")");
  const char* p = file_.bytes().data() + pos_;
  pos_ += n;
  return p;
}

void Cursor::Seek(uint64_t pos) {
  if (pos < begin_ || pos > end_)
    Fail("offset " + std::to_string(pos) + " is outside [" + std::to_string(begin_) + ", " +
         std::to_string(end_) + ")");
  pos_ = pos;
}

uint64_t Cursor::ReadCount(size_t elementBytes, bool wide) {
  const uint64_t n = wide ? Read<uint64_t>() : Read<uint32_t>();
  if (n > kMaxElements) Fail("a count of " + std::to_string(n) + " is over the limit of 2^28");
  if (elementBytes && n * elementBytes > Remaining())
    Fail("a count of " + std::to_string(n) + " elements of " + std::to_string(elementBytes) +
         " bytes does not fit in the " + std::to_string(Remaining()) + " bytes left");
  return n;
}

template <class UInt, class Fn>
static std::vector<UInt> ReadCompressed(Cursor& c, uint64_t count, Fn decompress) {
  const uint64_t size = c.Read<uint64_t>();
  if (size > c.Remaining())
    c.Fail("compressed integers claim " + std::to_string(size) + " bytes, " +
           std::to_string(c.Remaining()) + " are left");
  if (count > kMaxElements || count > MaxIntegersIn(size))
    c.Fail(std::to_string(count) + " integers cannot come from " + std::to_string(size) +
           " compressed bytes");
  const char* data = c.Take(size_t(size));
  // The integers and the decompressed stream they are decoded from (at most ~9 bytes each).
  c.CheckFits(count * (sizeof(UInt) * 2 + 1));
  std::vector<UInt> out(count);
  std::string error;
  if (!decompress(data, size_t(size), size_t(count), out.data(), error))
    c.Fail("compressed integers: " + error);
  return out;
}

std::vector<uint32_t> Cursor::ReadCompressedInts32(uint64_t count) {
  return ReadCompressed<uint32_t>(*this, count, DecompressIntegers32);
}
std::vector<uint64_t> Cursor::ReadCompressedInts64(uint64_t count) {
  return ReadCompressed<uint64_t>(*this, count, DecompressIntegers64);
}

// ---- CrateFile ----------------------------------------------------------------------------

void CrateFile::Fail(const std::string& section, const std::string& what) const {
  SourceLocation where;
  where.file = identifier_;
  throw ParseError(where, "binary USD crate file, " + section + ": " + what);
}

void CrateFile::CheckFits(const std::string& section, uint64_t bytes) const {
  const uint64_t budget = MemoryBudgetBytes();
  if (bytes > budget || keptBytes_ > budget - bytes)
    Fail(section, "decoding it needs " + MemoryText(double(keptBytes_ + bytes)) +
                      ", over the memory limit of " + MemoryText(double(budget)) +
                      " (--memory-limit); not read");
}

void CrateFile::Keep(const std::string& section, uint64_t bytes) const {
  CheckFits(section, bytes);
  keptBytes_ += bytes;
}

const std::string& CrateFile::Token(uint32_t i, const char* what) const {
  if (i >= tokens.size())
    Fail(what, "token index " + std::to_string(i) + " out of range (" +
                   std::to_string(tokens.size()) + " tokens)");
  return tokens[i];
}

const std::string& CrateFile::String(uint32_t i, const char* what) const {
  if (i >= strings.size())
    Fail(what, "string index " + std::to_string(i) + " out of range (" +
                   std::to_string(strings.size()) + " strings)");
  return Token(strings[i], what);
}

const PathEntry& CrateFile::Path(uint32_t i, const char* what) const {
  if (i >= paths.size())
    Fail(what, "path index " + std::to_string(i) + " out of range (" +
                   std::to_string(paths.size()) + " paths)");
  return paths[i];
}

CrateFile::CrateFile(std::shared_ptr<const std::string> bytes, std::string identifier)
    : owner_(std::move(bytes)), bytes_(*owner_), identifier_(std::move(identifier)) {
  if (bytes_.size() < kBootstrapBytes)
    Fail("bootstrap", "the file has " + std::to_string(bytes_.size()) +
                          " bytes, too few for the 88-byte crate header");
  if (bytes_.substr(0, 8) != "PXR-USDC") Fail("bootstrap", "no 'PXR-USDC' magic");
  version.major = static_cast<unsigned char>(bytes_[8]);
  version.minor = static_cast<unsigned char>(bytes_[9]);
  version.patch = static_cast<unsigned char>(bytes_[10]);
  if (version.major != 0 || version.minor > kNewestMinor)
    Fail("bootstrap", "crate version " + version.Str() + " is newer than this reader supports (0." +
                          std::to_string(kOldestMinor) + ".0 to 0." + std::to_string(kNewestMinor) +
                          ".x)");
  if (version.minor < kOldestMinor)
    Fail("bootstrap", "crate version " + version.Str() + " is older than this reader supports (0." +
                          std::to_string(kOldestMinor) + ".0 to 0." + std::to_string(kNewestMinor) +
                          ".x)");
  int64_t tocOffset = 0;
  std::memcpy(&tocOffset, bytes_.data() + 16, 8);
  if (tocOffset < int64_t(kBootstrapBytes) || uint64_t(tocOffset) >= bytes_.size())
    Fail("table of contents", "offset " + std::to_string(tocOffset) + " is outside the file (" +
                                  std::to_string(bytes_.size()) + " bytes; truncated?)");
  Cursor toc(*this, "table of contents", uint64_t(tocOffset));
  const uint64_t n = toc.ReadCount(kSectionBytes);
  for (uint64_t i = 0; i < n; ++i) {
    const char* name = toc.Take(16);
    Section s;
    s.name.assign(name, strnlen(name, 16));
    s.start = toc.Read<uint64_t>();
    s.size = toc.Read<uint64_t>();
    if (s.start > bytes_.size() || s.size > bytes_.size() - s.start)
      Fail("table of contents", "section " + s.name + " (" + std::to_string(s.size) +
                                    " bytes at offset " + std::to_string(s.start) +
                                    ") runs past the end of the file");
    sections_.push_back(s);
  }
  ReadTokens();
  ReadStrings();
  ReadFields();
  ReadFieldSets();
  ReadPaths();
  ReadSpecs();
}

const CrateFile::Section& CrateFile::FindSection(const char* name) const {
  for (const Section& s : sections_)
    if (s.name == name) return s;
  Fail(name, "the section is missing from the table of contents");
}

void CrateFile::ReadTokens() {
  const Section& s = FindSection("TOKENS");
  Cursor c(*this, "TOKENS", s.start, s.start + s.size, s.start);
  const uint64_t count = c.ReadCount(0);
  const uint64_t rawSize = c.Read<uint64_t>();
  const uint64_t compressedSize = c.Read<uint64_t>();
  if (compressedSize > c.Remaining())
    c.Fail("compressed size " + std::to_string(compressedSize) + " is larger than the section");
  if (rawSize > FastDecompressBound(compressedSize))
    c.Fail("a decompressed size of " + std::to_string(rawSize) + " bytes cannot come from " +
           std::to_string(compressedSize) + " compressed bytes");
  if (count > rawSize)
    c.Fail(std::to_string(count) + " tokens cannot fit in " + std::to_string(rawSize) + " bytes");
  const char* compressed = c.Take(size_t(compressedSize));
  c.Keep(count * sizeof(std::string) + rawSize * 2);  // the texts, and once more decompressed
  std::unique_ptr<char[]> chars(new char[rawSize + 1]);
  std::string error;
  const size_t got = rawSize ? FastDecompress(compressed, size_t(compressedSize), chars.get(),
                                              size_t(rawSize), error)
                             : 0;
  if (!error.empty()) c.Fail(error);
  if (got != rawSize)
    c.Fail("decompressed to " + std::to_string(got) + " bytes, " + std::to_string(rawSize) +
           " stated");
  chars[rawSize] = '\0';
  tokens.reserve(size_t(count));
  const char* p = chars.get();
  const char* end = chars.get() + rawSize;
  while (tokens.size() < count && p < end) {
    const size_t len = strnlen(p, size_t(end - p));
    tokens.emplace_back(p, len);
    p += len + 1;
  }
  if (tokens.size() != count)
    c.Fail("claims " + std::to_string(count) + " tokens, holds " + std::to_string(tokens.size()));
}

void CrateFile::ReadStrings() {
  const Section& s = FindSection("STRINGS");
  Cursor c(*this, "STRINGS", s.start, s.start + s.size, s.start);
  const uint64_t count = c.ReadCount(4);
  strings.resize(size_t(count));
  const char* data = c.Take(size_t(count) * 4);
  if (count) std::memcpy(strings.data(), data, size_t(count) * 4);
  for (uint32_t t : strings) Token(t, "STRINGS");
}

void CrateFile::ReadFields() {
  const Section& s = FindSection("FIELDS");
  Cursor c(*this, "FIELDS", s.start, s.start + s.size, s.start);
  const uint64_t count = c.ReadCount(0);
  const std::vector<uint32_t> names = c.ReadCompressedInts32(count);
  const uint64_t repsSize = c.Read<uint64_t>();
  if (repsSize > c.Remaining())
    c.Fail("value references claim " + std::to_string(repsSize) + " bytes, the section has " +
           std::to_string(c.Remaining()) + " left");
  if (count * 8 > FastDecompressBound(repsSize))
    c.Fail(std::to_string(count) + " value references cannot come from " +
           std::to_string(repsSize) + " compressed bytes");
  const char* compressed = c.Take(size_t(repsSize));
  c.Keep(count * (sizeof(Field) + 8));
  std::vector<uint64_t> reps(static_cast<size_t>(count));
  std::string error;
  const size_t got =
      count ? FastDecompress(compressed, size_t(repsSize), reinterpret_cast<char*>(reps.data()),
                             size_t(count) * 8, error)
            : 0;
  if (!error.empty()) c.Fail(error);
  if (got != count * 8)
    c.Fail("value references decompressed to " + std::to_string(got) + " bytes, " +
           std::to_string(count * 8) + " expected");
  fields.resize(size_t(count));
  for (size_t i = 0; i < count; ++i) {
    Token(names[i], "FIELDS");
    fields[i].token = names[i];
    fields[i].rep.bits = reps[i];
  }
}

void CrateFile::ReadFieldSets() {
  const Section& s = FindSection("FIELDSETS");
  Cursor c(*this, "FIELDSETS", s.start, s.start + s.size, s.start);
  const uint64_t count = c.ReadCount(0);
  fieldSets = c.ReadCompressedInts32(count);
  for (uint32_t f : fieldSets)
    if (f != kFieldSetEnd && f >= fields.size())
      c.Fail("field index " + std::to_string(f) + " out of range (" +
             std::to_string(fields.size()) + " fields)");
  if (!fieldSets.empty() && fieldSets.back() != kFieldSetEnd)
    c.Fail("the last field set is not terminated");
}

void CrateFile::ReadPaths() {
  const Section& s = FindSection("PATHS");
  Cursor c(*this, "PATHS", s.start, s.start + s.size, s.start);
  const uint64_t numPaths = c.ReadCount(0);
  const uint64_t numEncoded = c.ReadCount(0);
  if (numEncoded > numPaths)
    c.Fail(std::to_string(numEncoded) + " encoded paths for " + std::to_string(numPaths) +
           " paths");
  const std::vector<uint32_t> pathIndexes = c.ReadCompressedInts32(numEncoded);
  const std::vector<uint32_t> elementTokens = c.ReadCompressedInts32(numEncoded);
  const std::vector<uint32_t> jumps = c.ReadCompressedInts32(numEncoded);
  c.Keep(numPaths * sizeof(PathEntry));
  paths.assign(size_t(numPaths), PathEntry{});
  if (numEncoded == 0) return;

  // The tree is stored depth first: an entry's child is the next entry; its sibling is
  // `jump` entries on (jump > 0: child and sibling, 0: sibling only, -1: child only, -2:
  // leaf). Siblings wait on a stack; each entry may be reached once (no cycles).
  struct Pending {
    size_t entry;
    int32_t parent;  // path index of the parent, -1 for the root entry
    int depth;
  };
  std::vector<Pending> pending = {{0, -1, 0}};
  std::vector<char> visited(size_t(numEncoded), 0);
  while (!pending.empty()) {
    Pending cur = pending.back();
    pending.pop_back();
    for (;;) {
      const size_t i = cur.entry;
      if (i >= numEncoded)
        c.Fail("the path tree jumps to entry " + std::to_string(i) + " of " +
               std::to_string(numEncoded));
      if (visited[i]) c.Fail("the path tree reaches entry " + std::to_string(i) + " twice");
      visited[i] = 1;
      const uint32_t index = pathIndexes[i];
      if (index >= numPaths)
        c.Fail("path index " + std::to_string(index) + " out of range (" +
               std::to_string(numPaths) + " paths)");
      PathEntry& e = paths[index];
      if (e.kind != PathEntry::Kind::Unset)
        c.Fail("path index " + std::to_string(index) + " is defined twice");
      if (cur.parent < 0) {
        e.kind = PathEntry::Kind::Root;
        e.text = "/";
      } else {
        const int32_t signedToken = int32_t(elementTokens[i]);
        const bool isProperty = signedToken < 0;
        const uint32_t token = uint32_t(isProperty ? -int64_t(signedToken) : signedToken);
        const std::string& name = Token(token, "PATHS");
        const PathEntry& parent = paths[size_t(cur.parent)];
        if (name.empty()) c.Fail("path index " + std::to_string(index) + " has an empty name");
        if (parent.text.size() + name.size() + 1 > kMaxPathBytes || cur.depth > kMaxPathDepth)
          c.Fail("path below '" + parent.text.substr(0, 200) +
                 "' is deeper or longer than the limit");
        if (isProperty) {
          e.kind = PathEntry::Kind::Property;
          e.text = parent.text + "." + name;
        } else if (name[0] == '{') {
          e.kind = PathEntry::Kind::VariantSelection;
          e.text = parent.text + name;
        } else if (name[0] == '[') {
          e.kind = PathEntry::Kind::Target;
          e.text = parent.text + name;
        } else {
          e.kind = PathEntry::Kind::Prim;
          e.text = parent.text == "/"          ? "/" + name
                   : parent.text.back() == '}' ? parent.text + name
                                               : parent.text + "/" + name;
        }
      }
      const int32_t jump = int32_t(jumps[i]);
      const bool hasChild = jump > 0 || jump == -1;
      const bool hasSibling = jump >= 0;
      if (hasChild && hasSibling) {
        if (uint64_t(jump) >= numEncoded - i)
          c.Fail("the path tree jumps past its end at entry " + std::to_string(i));
        pending.push_back({i + size_t(jump), cur.parent, cur.depth});
      }
      if (hasChild) {
        cur = {i + 1, int32_t(index), cur.depth + 1};
      } else if (hasSibling) {
        cur.entry = i + 1;
      } else {
        break;
      }
    }
  }
}

void CrateFile::ReadSpecs() {
  const Section& s = FindSection("SPECS");
  Cursor c(*this, "SPECS", s.start, s.start + s.size, s.start);
  const uint64_t count = c.ReadCount(0);
  const std::vector<uint32_t> pathIdx = c.ReadCompressedInts32(count);
  const std::vector<uint32_t> setIdx = c.ReadCompressedInts32(count);
  const std::vector<uint32_t> types = c.ReadCompressedInts32(count);
  c.Keep(count * sizeof(Spec));
  specs.resize(size_t(count));
  for (size_t i = 0; i < count; ++i) {
    if (Path(pathIdx[i], "SPECS").kind == PathEntry::Kind::Unset)
      c.Fail("spec " + std::to_string(i) + " has an empty path");
    if (setIdx[i] >= fieldSets.size() ||
        (setIdx[i] > 0 && fieldSets[setIdx[i] - 1] != kFieldSetEnd))
      c.Fail("spec " + std::to_string(i) + " has an invalid field set index " +
             std::to_string(setIdx[i]));
    if (types[i] == 0 || types[i] > uint32_t(SpecType::VariantSet))
      c.Fail("spec " + std::to_string(i) + " has an invalid spec type " + std::to_string(types[i]));
    specs[i] = {pathIdx[i], setIdx[i], SpecType(types[i])};
  }
}

}  // namespace hds::crate
