// A registry of named parameters, bound to the fields of parameter structs.
//
// Every component keeps its parameters in a plain struct with default member
// initializers; next to the struct, a Describe function registers each field
// with its key, unit, range and source. `keepaway3d params` prints the
// registry; `--set key=value` and `--config FILE` write through it.
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"

namespace ka {

struct ParamInfo {
  enum class Type { kDouble, kInt, kBool };
  std::string key;     // e.g. "vision.sigma_horizontal_deg"
  std::string unit;    // e.g. "deg", "m/s", "1" for dimensionless
  std::string help;    // one line: what it means
  std::string source;  // where the default comes from ("ours: ..." for own choices)
  Type type = Type::kDouble;
  void* ptr = nullptr;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

class ParamRegistry {
 public:
  // Registration; the prefix set by Scope() is prepended to the key.
  void Add(std::string_view key, double* v, std::string_view unit, std::string_view help,
           std::string_view source, Range range = {});
  void Add(std::string_view key, int* v, std::string_view unit, std::string_view help,
           std::string_view source, Range range = {});
  void Add(std::string_view key, bool* v, std::string_view help, std::string_view source);

  // Sets the key's value from text; unknown key, unparsable or out-of-range
  // values give an error naming the key.
  Status Set(std::string_view key, std::string_view value);
  // Parses "key=value".
  Status SetAssignment(std::string_view assignment);
  // Current value as text (shortest round-trip form for doubles).
  std::string Get(const ParamInfo& p) const;
  const ParamInfo* Find(std::string_view key) const;
  const std::vector<ParamInfo>& entries() const { return entries_; }

  // RAII prefix: while alive, registered keys get "prefix." in front.
  class Scope {
   public:
    Scope(ParamRegistry& r, std::string_view prefix);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    ParamRegistry& r_;
    std::size_t old_size_;
  };

 private:
  void AddEntry(ParamInfo info);
  std::string prefix_;
  std::vector<ParamInfo> entries_;
};

// Shortest text that parses back to the same double.
std::string FormatDouble(double v);
// Strict parse of a whole string; false on any trailing junk or non-finite.
bool ParseDouble(std::string_view s, double* out);
bool ParseInt(std::string_view s, long long* out);

}  // namespace ka
