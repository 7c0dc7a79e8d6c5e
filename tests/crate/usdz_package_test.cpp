// .usdz packages: the first file is the root layer, asset paths resolve inside the package
// (anchored, search and @pkg.usdz[path]@ paths, nested packages), textures are read from
// inside the package, and broken packages give one clear error.

#include "base/usdz_package.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "schemas/stage.h"
#include "shading/texture.h"

using namespace hds;

namespace {

const std::string kUsdz =
    std::string(HDS_EXTERNAL_DIR) + "/usdc/openusd/pxr/usd/usd/testenv/testUsdUsdzFileFormat/";
const std::string kNested =
    std::string(HDS_EXTERNAL_DIR) +
    "/usdc/openusd/pxr/usd/usdUtils/testenv/testUsdUtilsCreateNewUsdzPackage/nestedUsdz/";

std::string Messages(const Diagnostics& d) {
  std::string s;
  for (const Diagnostic& x : d.All()) s += x.Format() + "\n";
  return s;
}

std::unique_ptr<Stage> OpenClean(const std::string& path) {
  Diagnostics diag;
  auto stage = Stage::Open(path, diag);
  EXPECT_TRUE(stage) << Messages(diag);
  EXPECT_TRUE(diag.All().empty()) << Messages(diag);
  return stage;
}

std::string StringAttr(const Stage& stage, const std::string& prim, const std::string& attr) {
  const Prim* p = stage.GetPrim(prim);
  if (!p) return "(no prim " + prim + ")";
  return p->Get(attr, 0.0).AsString("(no value)");
}

std::vector<std::string> LayerIds(const Stage& stage) {
  std::vector<std::string> ids;
  for (const auto& l : stage.usedLayers()) ids.push_back(l->identifier);
  return ids;
}

bool HasLayer(const Stage& stage, const std::string& id) {
  for (const auto& l : stage.usedLayers())
    if (l->identifier == id) return true;
  return false;
}

}  // namespace

TEST(UsdzPackage, PackagePathsJoinAndSplit) {
  EXPECT_EQ(JoinPackagePath("/a.usdz", "b/c.usd"), "/a.usdz[b/c.usd]");
  EXPECT_EQ(JoinPackagePath("/a.usdz[b.usdz]", "c.usd"), "/a.usdz[b.usdz[c.usd]]");
  std::string package, member;
  ASSERT_TRUE(SplitInnermostPackage("/a.usdz[b.usdz[c.usd]]", package, member));
  EXPECT_EQ(package, "/a.usdz[b.usdz]");
  EXPECT_EQ(member, "c.usd");
  EXPECT_FALSE(SplitInnermostPackage("/a.usdz", package, member));
}

TEST(UsdzPackage, FirstFileIsTheRootLayerWhateverItsFormat) {
  for (const char* name : {"single_usda", "single_usdc", "single_usd"}) {
    SCOPED_TRACE(name);
    auto stage = OpenClean(kUsdz + name + ".usdz");
    ASSERT_TRUE(stage);
    const std::string suffix = std::string(name).substr(7);
    std::string upper;
    for (char c : suffix) upper += char(toupper(c));
    EXPECT_TRUE(stage->GetPrim("/Root_" + upper)) << name;
  }
}

TEST(UsdzPackage, AnchoredReferencesResolveInsideThePackage) {
  for (const std::string name : {"anchored_refs.usdz", "anchored_refs_sub.usdz",
                                 "nested_anchored_refs.usdz", "nested_anchored_refs_sub.usdz"}) {
    SCOPED_TRACE(name);
    auto stage = OpenClean(kUsdz + name);
    ASSERT_TRUE(stage);
    EXPECT_EQ(StringAttr(*stage, "/Model", "attr_usd"), "usd");
    EXPECT_EQ(StringAttr(*stage, "/Model", "attr_usda"), "usda");
    EXPECT_EQ(StringAttr(*stage, "/Model", "attr_usdc"), "usdc");
    EXPECT_EQ(stage->usedLayers().size(), 4u);
    for (const std::string& id : LayerIds(*stage))
      EXPECT_NE(id.find(".usdz["), std::string::npos) << id;
  }
  auto nested = OpenClean(kUsdz + "nested_anchored_refs.usdz");
  ASSERT_TRUE(nested);
  EXPECT_TRUE(
      HasLayer(*nested, kUsdz + "nested_anchored_refs.usdz[anchored_refs.usdz[sub/ref.usdc]]"));
}

TEST(UsdzPackage, SearchReferencesFallBackToThePackageRootLayer) {
  for (const std::string name : {"search_refs.usdz", "search_refs_sub.usdz",
                                 "nested_search_refs.usdz", "nested_search_refs_sub.usdz"}) {
    SCOPED_TRACE(name);
    auto stage = OpenClean(kUsdz + name);
    ASSERT_TRUE(stage);
    EXPECT_EQ(StringAttr(*stage, "/Model", "attr_in_subdir"), "attr_in_subdir");
    EXPECT_EQ(StringAttr(*stage, "/Model", "attr_in_root"), "attr_in_root");
    // Found next to the referencing layer first: the root's copy is not used.
    EXPECT_EQ(StringAttr(*stage, "/Model", "attr_in_both"), "right_attr_in_both");
    EXPECT_EQ(stage->GetPrim("/Model")->GetAttribute("ref_in_both"), nullptr);
  }
}

TEST(UsdzPackage, PackageMemberSyntaxAndNestedPackagesInAssetPaths) {
  auto stage = OpenClean("tests/crate/stages/package_member_reference.usda");
  ASSERT_TRUE(stage);
  EXPECT_EQ(StringAttr(*stage, "/FromPackage", "attr_usdc"), "usdc");
  EXPECT_EQ(StringAttr(*stage, "/FromNestedPackage", "attr_usda"), "usda");
}

TEST(UsdzPackage, NestedPackagesReferencedFromAPackage) {
  auto stage = OpenClean(kNested + "combined.usdz");
  ASSERT_TRUE(stage);
  EXPECT_GE(stage->Traverse().size(), 3u);
}

TEST(UsdzPackage, TexturesAreReadFromInsideThePackage) {
  Diagnostics diag;
  auto tex =
      Texture::Load(kNested + "simpleMaterial.usdz[simpleMaterial.usdz_FILES/0/USDLogoLrg.png]",
                    TextureRole::Color, diag);
  ASSERT_TRUE(tex) << Messages(diag);
  EXPECT_GT(tex->width(), 100);
  EXPECT_GT(tex->height(), 100);
  // Nested one level deeper: combined.usdz holds simpleMaterial.usdz.
  auto nested = Texture::Load(kNested +
                                  "combined.usdz[combined.usdz_FILES/simpleMaterial.usdz["
                                  "simpleMaterial.usdz_FILES/0/USDLogoLrg.png]]",
                              TextureRole::Color, diag);
  ASSERT_TRUE(nested) << Messages(diag);
  EXPECT_EQ(nested->width(), tex->width());
  Diagnostics missing;
  EXPECT_FALSE(
      Texture::Load(kNested + "simpleMaterial.usdz[no/such.png]", TextureRole::Color, missing));
  ASSERT_EQ(missing.All().size(), 1u);
  EXPECT_NE(missing.All()[0].message.find("has no file 'no/such.png'"), std::string::npos)
      << Messages(missing);
}

TEST(UsdzPackage, FirstFileNotAUsdLayerIsOneClearError) {
  Diagnostics diag;
  EXPECT_FALSE(Stage::Open(kUsdz + "first_file_not_usd.usdz", diag));
  ASSERT_EQ(diag.Errors().size(), 1u) << Messages(diag);
  const Diagnostic e = diag.Errors()[0];
  EXPECT_EQ(e.where.file, kUsdz + "first_file_not_usd.usdz");
  EXPECT_NE(e.message.find("first file 'b.png' is not a USD layer"), std::string::npos)
      << e.message;
}

TEST(UsdzPackage, TruncatedAndCorruptPackagesNeverCrash) {
  std::ifstream in(kUsdz + "anchored_refs.usdz", std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  const std::string path = std::string(HDS_BINARY_DIR) + "/usdz_corrupt_test.usdz";
  auto openBytes = [&](const std::string& b) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << b;
    Diagnostics diag;
    auto stage = Stage::Open(path, diag);
    if (!stage) {
      EXPECT_TRUE(diag.HasErrors());
      EXPECT_NE(Messages(diag).find(path), std::string::npos) << Messages(diag);
    }
  };
  for (size_t n = 0; n < bytes.size(); n += 13) openBytes(bytes.substr(0, n));
  for (size_t i = 0; i < bytes.size(); i += 5) {
    std::string b = bytes;
    b[i] = char(static_cast<unsigned char>(b[i]) ^ 0xA5);
    openBytes(b);
  }
  std::remove(path.c_str());
}
