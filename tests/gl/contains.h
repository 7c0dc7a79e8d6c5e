#pragma once
// EXPECT_TRUE(Contains(error, "part")) prints the whole text when the part is missing.
#include <gtest/gtest.h>

#include <string>

namespace hds {

inline ::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' not found in:\n" << text;
}

}  // namespace hds
