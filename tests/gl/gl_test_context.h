#pragma once
// One EGL context per test suite: the GL tests need it current, not re-created per test.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "delegate/egl_context.h"

namespace hds {

class GlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string error;
    context_ = EglContext::Create(&error);
    creationError_ = error;
  }
  static void TearDownTestSuite() { context_.reset(); }
  void SetUp() override { ASSERT_NE(context_, nullptr) << creationError_; }

  static inline std::unique_ptr<EglContext> context_;
  static inline std::string creationError_;
};

}  // namespace hds
