// Assembling GLSL sources from the embedded table: recursive includes, include-once, errors.
#include "shading/glsl_library.h"

#include <gtest/gtest.h>

namespace hds {
namespace {

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) ++n;
  return n;
}

TEST(GlslLibrary, EmbedsTheSharedFiles) {
  auto names = GlslFileNames();
  for (const char* f : {"hds_math.glsl", "hds_ramp.glsl", "hds_straight.glsl", "hds_lighting.glsl",
                        "hds_edge.glsl", "hds_toon.glsl", "hds_litsphere.glsl"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), f), names.end()) << f;
  }
}

TEST(GlslLibrary, ResolvesIncludesRecursivelyOnce) {
  std::string error;
  auto src = GlslSources({"hds_toon.glsl", "hds_litsphere.glsl"}, &error);
  ASSERT_TRUE(src) << error;
  EXPECT_EQ(Count(*src, "#include"), 0u);
  EXPECT_EQ(Count(*src, "#define HDS_MATH_GLSL"), 1u);  // included by every file, once
  EXPECT_EQ(Count(*src, "float safeAcos(float x)"), 1u);
  EXPECT_EQ(Count(*src, "#define HDS_LITSPHERE_GLSL"), 1u);
  // Dependencies come before their users.
  EXPECT_LT(src->find("float safeAcos("), src->find("hdsRampEvaluate("));
  EXPECT_LT(src->find("struct ShadingLight"), src->find("ToonLightResult hdsToonLight("));
}

TEST(GlslLibrary, UnknownFileIsAnError) {
  std::string error;
  EXPECT_FALSE(GlslSource("nope.glsl", &error));
  EXPECT_NE(error.find("nope.glsl"), std::string::npos);
}

}  // namespace
}  // namespace hds
