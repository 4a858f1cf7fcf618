// Test helper: golden outputs in testdata/golden/, compared bit for bit.
// Set KA_REGENERATE_GOLDEN=1 to rewrite them after an intended change (and
// say in the commit what changed and why).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "core/io.h"

namespace ka::exp::testing {

// Numbers are written in shortest round-trip form, so equality of the
// parsed values is equality of the bits.
inline void ExpectGolden(const std::string& name, const nlohmann::json& got) {
  const std::string path = std::string(KA_TESTDATA_DIR) + "/golden/" + name;
  if (std::getenv("KA_REGENERATE_GOLDEN")) {
    ASSERT_TRUE(WriteFileAtomic(path, got.dump(1) + "\n").ok());
    GTEST_SKIP() << "regenerated " << path;
  }
  auto text = ReadFile(path);
  ASSERT_TRUE(text.ok()) << text.status().message();
  const nlohmann::json want = nlohmann::json::parse(*text);
  // the first difference by its path, then the whole
  const nlohmann::json diff = nlohmann::json::diff(want, got);
  EXPECT_TRUE(diff.empty()) << name << " differs from the golden output; first: " << diff[0].dump();
}

}  // namespace ka::exp::testing
