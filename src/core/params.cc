#include "core/params.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/status.h"

namespace ka {

std::string FormatDouble(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

bool ParseDouble(std::string_view s, double* out) {
  if (s.empty()) return false;
  // from_chars rejects a leading '+'; accept it as users type it
  if (s.front() == '+') s.remove_prefix(1);
  double v = 0;
  auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool ParseInt(std::string_view s, long long* out) {
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);
  long long v = 0;
  auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  if (res.ec != std::errc() || res.ptr != s.data() + s.size()) return false;
  *out = v;
  return true;
}

void ParamRegistry::AddEntry(ParamInfo info) {
  if (!prefix_.empty()) info.key = prefix_ + info.key;
  KA_CHECK_MSG(Find(info.key) == nullptr, info.key.c_str());
  entries_.push_back(std::move(info));
}

void ParamRegistry::Add(std::string_view key, double* v, std::string_view unit, std::string_view help,
                        std::string_view source, Range range) {
  AddEntry({std::string(key), std::string(unit), std::string(help), std::string(source),
            ParamInfo::Type::kDouble, v, range.min, range.max});
}

void ParamRegistry::Add(std::string_view key, int* v, std::string_view unit, std::string_view help,
                        std::string_view source, Range range) {
  AddEntry({std::string(key), std::string(unit), std::string(help), std::string(source),
            ParamInfo::Type::kInt, v, range.min, range.max});
}

void ParamRegistry::Add(std::string_view key, bool* v, std::string_view help, std::string_view source) {
  AddEntry({std::string(key), "bool", std::string(help), std::string(source), ParamInfo::Type::kBool, v, 0, 1});
}

const ParamInfo* ParamRegistry::Find(std::string_view key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

static std::string RangeText(const ParamInfo& p) {
  std::string lo = std::isinf(p.min) ? "-inf" : FormatDouble(p.min);
  std::string hi = std::isinf(p.max) ? "inf" : FormatDouble(p.max);
  return "[" + lo + ", " + hi + "]";
}

Status ParamRegistry::Set(std::string_view key, std::string_view value) {
  const ParamInfo* p = Find(key);
  if (!p) return Status::Error("unknown parameter '" + std::string(key) + "' (see `keepaway3d params`)");
  const std::string k(key), val(value);
  switch (p->type) {
    case ParamInfo::Type::kDouble: {
      double v;
      if (!ParseDouble(value, &v)) return Status::Error("parameter " + k + ": '" + val + "' is not a finite number");
      if (v < p->min || v > p->max)
        return Status::Error("parameter " + k + ": " + val + " is outside " + RangeText(*p));
      *static_cast<double*>(p->ptr) = v;
      return Status::Ok();
    }
    case ParamInfo::Type::kInt: {
      long long v;
      if (!ParseInt(value, &v)) return Status::Error("parameter " + k + ": '" + val + "' is not an integer");
      if (static_cast<double>(v) < p->min || static_cast<double>(v) > p->max)
        return Status::Error("parameter " + k + ": " + val + " is outside " + RangeText(*p));
      *static_cast<int*>(p->ptr) = static_cast<int>(v);
      return Status::Ok();
    }
    case ParamInfo::Type::kBool: {
      bool b;
      if (value == "true" || value == "1") b = true;
      else if (value == "false" || value == "0") b = false;
      else return Status::Error("parameter " + k + ": '" + val + "' is not true/false");
      *static_cast<bool*>(p->ptr) = b;
      return Status::Ok();
    }
  }
  return Status::Ok();
}

Status ParamRegistry::SetAssignment(std::string_view a) {
  auto eq = a.find('=');
  if (eq == std::string_view::npos || eq == 0)
    return Status::Error("--set expects key=value, got '" + std::string(a) + "'");
  return Set(a.substr(0, eq), a.substr(eq + 1));
}

std::string ParamRegistry::Get(const ParamInfo& p) const {
  switch (p.type) {
    case ParamInfo::Type::kDouble: return FormatDouble(*static_cast<const double*>(p.ptr));
    case ParamInfo::Type::kInt: return std::to_string(*static_cast<const int*>(p.ptr));
    case ParamInfo::Type::kBool: return *static_cast<const bool*>(p.ptr) ? "true" : "false";
  }
  return {};
}

ParamRegistry::Scope::Scope(ParamRegistry& r, std::string_view prefix) : r_(r), old_size_(r.prefix_.size()) {
  r_.prefix_ += std::string(prefix) + ".";
}
ParamRegistry::Scope::~Scope() { r_.prefix_.resize(old_size_); }

}  // namespace ka
