#include "core/version.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <string>

namespace ka {
namespace {

// Built from a git checkout, the binary knows its commit: 40 hex digits.
TEST(Version, TheRevisionComesFromTheBuild) {
  const std::string rev = SourceRevision();
  if (!std::filesystem::exists(std::string(KA_SOURCE_DIR) + "/.git")) {
    EXPECT_EQ(rev, "unknown");
    return;
  }
  ASSERT_EQ(rev.size(), 40u) << rev;
  for (char c : rev) EXPECT_TRUE(std::isxdigit(static_cast<unsigned char>(c))) << rev;
  EXPECT_STRNE(kVersion, "");
}

}  // namespace
}  // namespace ka
