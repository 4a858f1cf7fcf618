// Test helpers: the recorded SimSpark traffic in testdata/simspark/.
#pragma once

#include <string>

#include "core/io.h"
#include "core/status.h"

namespace ka::simspark::testing {

inline std::string FixturePath(const std::string& name) { return std::string(KA_TESTDATA_DIR) + "/simspark/" + name; }

// The whole file (empty on failure, which the tests then report).
inline std::string ReadFixture(const std::string& name) {
  auto r = ReadFile(FixturePath(name));
  return r.ok() ? std::move(r).value() : std::string();
}

// Occurrences of `needle` in `text`, counted by plain search.
inline int CountOccurrences(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t p = text.find(needle); p != std::string::npos; p = text.find(needle, p + 1)) ++n;
  return n;
}

}  // namespace ka::simspark::testing
