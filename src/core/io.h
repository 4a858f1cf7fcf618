// Small output helpers: atomic file writes and a CSV builder.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"

namespace ka {

// Writes `content` to `path` through a temporary file and a rename, so a
// reader never sees a half-written file.
Status WriteFileAtomic(const std::string& path, std::string_view content);
Result<std::string> ReadFile(const std::string& path);
// Creates the directory (and parents) if missing.
Status EnsureDirectory(const std::string& path);

// The fields of `line` between the separators (n separators: n + 1 fields,
// empty ones kept), pointing into `line`.
std::vector<std::string_view> SplitFields(std::string_view line, char sep = ',');

// Builds CSV text row by row; numbers in shortest round-trip form.
class CsvBuilder {
 public:
  CsvBuilder& Field(std::string_view s);
  CsvBuilder& Field(double v);
  CsvBuilder& Field(long long v);
  CsvBuilder& Field(int v) { return Field(static_cast<long long>(v)); }
  CsvBuilder& Empty();
  void EndRow();
  const std::string& text() const { return text_; }
  std::string& mutable_text() { return text_; }

 private:
  std::string text_;
  bool row_start_ = true;
};

}  // namespace ka
