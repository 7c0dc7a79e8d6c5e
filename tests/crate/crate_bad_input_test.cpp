// Corrupt and unsupported crate files: one error naming the file and the section, never a
// crash, a hang or an unbounded allocation.

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "base/memory_budget.h"
#include "schemas/crate_reader.h"
#include "schemas/crate_writer.h"
#include "schemas/usda_parser.h"

using namespace hds;

namespace {

const std::string kSingle = std::string(HDS_EXTERNAL_DIR) +
                            "/usdc/openusd/pxr/usd/usd/testenv/testUsdUsdzFileFormat/single/"
                            "test.usdc";
const std::string kElephant = std::string(HDS_EXTERNAL_DIR) +
                              "/usdc/usd-wg-assets/full_assets/ElephantWithMonochord/"
                              "SoC-ElephantWithMonochord.usdc";

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Reads `bytes`; returns the single error message ("" when the read succeeded).
std::string ErrorOf(const std::string& bytes) {
  Diagnostics diag;
  auto layer = ReadCrate(bytes, "bad.usdc", diag);
  if (layer) {
    EXPECT_FALSE(diag.HasErrors());
    return "";
  }
  EXPECT_EQ(diag.Errors().size(), 1u);
  if (diag.Errors().empty()) return "(no error recorded)";
  const Diagnostic e = diag.Errors()[0];
  EXPECT_EQ(e.where.file, "bad.usdc");
  return e.message;
}

void Put64(std::string& s, size_t at, uint64_t v) { std::memcpy(&s[at], &v, 8); }
uint64_t Get64(const std::string& s, size_t at) {
  uint64_t v;
  std::memcpy(&v, &s[at], 8);
  return v;
}

// The table of contents entry of `section`: offset of its start field.
size_t SectionEntry(const std::string& file, const std::string& section) {
  const size_t toc = size_t(Get64(file, 16));
  const uint64_t n = Get64(file, toc);
  for (uint64_t i = 0; i < n; ++i) {
    const size_t at = toc + 8 + size_t(i) * 32;
    if (std::string(file.c_str() + at) == section) return at + 16;
  }
  ADD_FAILURE() << "no section " << section;
  return 0;
}

}  // namespace

TEST(CrateBadInput, NewerVersionIsNamed) {
  std::string f = ReadAll(kSingle);
  f[9] = 12;
  EXPECT_EQ(
      ErrorOf(f),
      "binary USD crate file, bootstrap: crate version 0.12.0 is newer than this reader supports "
      "(0.4.0 to 0.11.x)");
}

TEST(CrateBadInput, OlderVersionIsNamed) {
  std::string f = ReadAll(kSingle);
  f[9] = 3;
  EXPECT_NE(ErrorOf(f).find("crate version 0.3.0 is older"), std::string::npos);
}

TEST(CrateBadInput, TruncatedFileNamesTheTableOfContents) {
  std::string f = ReadAll(kSingle);
  f.resize(f.size() / 2);
  EXPECT_NE(ErrorOf(f).find("table of contents"), std::string::npos) << ErrorOf(f);
  EXPECT_NE(ErrorOf(f.substr(0, 40)).find("too few for the 88-byte crate header"),
            std::string::npos);
}

TEST(CrateBadInput, SectionPastTheEndIsRefused) {
  std::string f = ReadAll(kSingle);
  const size_t at = SectionEntry(f, "PATHS");
  Put64(f, at + 8, uint64_t(1) << 40);  // size
  const std::string e = ErrorOf(f);
  EXPECT_NE(e.find("section PATHS"), std::string::npos) << e;
  EXPECT_NE(e.find("runs past the end of the file"), std::string::npos) << e;
}

TEST(CrateBadInput, HugeCountsAreRefusedBeforeAllocating) {
  std::string f = ReadAll(kSingle);
  const size_t tokens = size_t(Get64(f, SectionEntry(f, "TOKENS")));
  Put64(f, tokens, uint64_t(1) << 27);  // token count
  std::string e = ErrorOf(f);
  EXPECT_NE(e.find("TOKENS"), std::string::npos) << e;

  f = ReadAll(kSingle);
  const size_t strings = size_t(Get64(f, SectionEntry(f, "STRINGS")));
  Put64(f, strings, uint64_t(1) << 40);
  e = ErrorOf(f);
  EXPECT_NE(e.find("STRINGS"), std::string::npos) << e;
  EXPECT_NE(e.find("over the limit"), std::string::npos) << e;

  // 2^26 paths of which none is encoded: 2.5 GB of empty entries from a few bytes (the fuzz
  // input that stopped CI), refused against the memory limit.
  f = ReadAll(kSingle);
  const size_t paths = size_t(Get64(f, SectionEntry(f, "PATHS")));
  Put64(f, paths, uint64_t(1) << 26);
  SetMemoryBudgetBytes(size_t(512) << 20);
  e = ErrorOf(f);
  SetMemoryBudgetBytes(0);
  EXPECT_NE(e.find("PATHS: decoding it needs 2.5 GB, over the memory limit of 512.0 MB"),
            std::string::npos)
      << e;
}

// A compressed array is a few kilobytes on disk and gigabytes decoded: the values a file
// decodes add up against --memory-limit, and the read stops with that message, not an
// out-of-memory kill (the fuzz run that found it: a 2.5 GB allocation from a 1 MB package).
TEST(CrateBadInput, ArraysOverTheMemoryLimitAreRefused) {
  std::string text = "#usda 1.0\ndef \"A\" {\n  int[] a = [";
  for (int i = 0; i < 1000000; ++i) text += "7,";
  text += "7]\n}\n";
  Diagnostics parsed;
  auto layer = ParseUsda(text, "big.usda", parsed);
  ASSERT_TRUE(layer) << (parsed.HasErrors() ? parsed.Errors()[0].Format() : "");
  std::string bytes, error;
  ASSERT_TRUE(WriteCrateBytes(*layer, bytes, error)) << error;
  EXPECT_LT(bytes.size(), 64u * 1024) << "the array should compress to a few kilobytes";

  EXPECT_EQ(ErrorOf(bytes), "");          // fits the default budget
  SetMemoryBudgetBytes(size_t(4) << 20);  // the array alone is 8 MB as doubles
  const std::string e = ErrorOf(bytes);
  SetMemoryBudgetBytes(0);  // back to the machine's default
  EXPECT_NE(e.find("over the memory limit of 4.0 MB (--memory-limit)"), std::string::npos) << e;
}

TEST(CrateBadInput, MissingSectionIsNamed) {
  std::string f = ReadAll(kSingle);
  const size_t at = SectionEntry(f, "SPECS");
  std::memcpy(&f[at - 16], "NOTSPECS", 9);
  EXPECT_EQ(ErrorOf(f),
            "binary USD crate file, SPECS: the section is missing from the table of contents");
}

// Every truncation and a sweep of byte flips over a small file and a real asset: each read
// either succeeds or reports one error; none crashes (the fuzz target explores further).
TEST(CrateBadInput, TruncationsAndByteFlipsNeverCrash) {
  const std::string small = ReadAll(kSingle);
  for (size_t n = 0; n < small.size(); ++n) ErrorOf(small.substr(0, n));
  for (size_t i = 0; i < small.size(); ++i) {
    for (unsigned char x : {0x01, 0x80, 0xFF}) {
      std::string f = small;
      f[i] = char(static_cast<unsigned char>(f[i]) ^ x);
      ErrorOf(f);
    }
  }
  const std::string big = ReadAll(kElephant);
  const size_t toc = size_t(Get64(big, 16));
  for (size_t i = toc > 4096 ? toc - 4096 : 0; i < big.size(); i += 61) {
    std::string f = big;
    f[i] = char(static_cast<unsigned char>(f[i]) ^ 0x5A);
    ErrorOf(f);
  }
}
