// A headless OpenGL 4.5 core context comes up through EGL with no X server.
#include "delegate/egl_context.h"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cstdlib>

namespace hds {
namespace {

// Sets HDS_EGL_PLATFORM for one test and restores it afterwards.
class ScopedPlatform {
 public:
  explicit ScopedPlatform(const char* value) {
    if (const char* old = std::getenv("HDS_EGL_PLATFORM")) old_ = old, hadOld_ = true;
    if (value) {
      setenv("HDS_EGL_PLATFORM", value, 1);
    } else {
      unsetenv("HDS_EGL_PLATFORM");
    }
  }
  ~ScopedPlatform() {
    if (hadOld_) {
      setenv("HDS_EGL_PLATFORM", old_.c_str(), 1);
    } else {
      unsetenv("HDS_EGL_PLATFORM");
    }
  }

 private:
  std::string old_;
  bool hadOld_ = false;
};

TEST(EglContext, DefaultSearchGivesOpenGl45Core) {
  ScopedPlatform platform(nullptr);
  std::string error;
  auto context = EglContext::Create(&error);
  ASSERT_NE(context, nullptr) << error;
  EXPECT_GE(context->MajorVersion() * 10 + context->MinorVersion(), 45) << context->Version();
  EXPECT_TRUE(context->IsCoreProfile());
  // The device platform comes first; this machine's EGL has it.
  EXPECT_EQ(context->PlatformName().rfind("device", 0), 0u) << context->PlatformName();
  EXPECT_FALSE(context->Renderer().empty());
  EXPECT_FALSE(context->Vendor().empty());
  // The context really is current: GL answers and reports no error.
  GLint maxAttachments = 0;
  glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &maxAttachments);
  EXPECT_GE(maxAttachments, 8);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  if (context->Renderer().find("llvmpipe") != std::string::npos) {
    EXPECT_TRUE(context->IsSoftware());
  }
}

TEST(EglContext, SurfacelessOverride) {
  ScopedPlatform platform("surfaceless");
  std::string error;
  auto context = EglContext::Create(&error);
  ASSERT_NE(context, nullptr) << error;
  EXPECT_EQ(context->PlatformName(), "surfaceless");
  EXPECT_GE(context->MajorVersion() * 10 + context->MinorVersion(), 45);
}

TEST(EglContext, DeviceOverride) {
  ScopedPlatform platform("device");
  std::string error;
  auto context = EglContext::Create(&error);
  ASSERT_NE(context, nullptr) << error;
  EXPECT_TRUE(context->PlatformName() == "device (hardware)" ||
              context->PlatformName() == "device (software)")
      << context->PlatformName();
}

TEST(EglContext, CanBeCreatedAgainAfterDestruction) {
  ScopedPlatform platform(nullptr);
  std::string error;
  for (int i = 0; i < 2; ++i) {
    auto context = EglContext::Create(&error);
    ASSERT_NE(context, nullptr) << "attempt " << i << ": " << error;
    EXPECT_NE(glGetString(GL_VERSION), nullptr);
  }
}

// Two renderers in one process share the device's EGL display: the first going away must not
// take the second's context with it (it used to eglTerminate the shared display).
TEST(EglContext, AContextOutlivesAnotherOnTheSameDevice) {
  ScopedPlatform platform(nullptr);
  std::string error;
  auto survivor = EglContext::Create(&error);
  ASSERT_NE(survivor, nullptr) << error;
  {
    auto other = EglContext::Create(&error);
    ASSERT_NE(other, nullptr) << error;
    ASSERT_TRUE(other->MakeCurrent(&error)) << error;
  }
  ASSERT_TRUE(survivor->MakeCurrent(&error)) << error;
  EXPECT_NE(glGetString(GL_VERSION), nullptr);
  GLuint buffer = 0;
  glCreateBuffers(1, &buffer);
  EXPECT_NE(buffer, 0u) << "the surviving context still creates objects";
  glDeleteBuffers(1, &buffer);
}

TEST(EglContext, UnknownPlatformOverrideIsAnError) {
  ScopedPlatform platform("x11");
  std::string error;
  EXPECT_EQ(EglContext::Create(&error), nullptr);
  EXPECT_NE(error.find("HDS_EGL_PLATFORM='x11'"), std::string::npos) << error;
  EXPECT_NE(error.find("device, surfaceless"), std::string::npos) << error;
}

TEST(EglContext, ErrorCodesHaveNames) {
  EXPECT_EQ(EglErrorName(0x3009), "EGL_BAD_MATCH");
  EXPECT_EQ(EglErrorName(0x3001), "EGL_NOT_INITIALIZED");
  EXPECT_EQ(EglErrorName(0x1234), "EGL error 0x1234");
}

}  // namespace
}  // namespace hds
