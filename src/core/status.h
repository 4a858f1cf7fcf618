// Errors in three tiers (see docs/design.md):
//  - KA_CHECK for programming errors (abort with a message);
//  - Status / Result<T> for bad input and configuration (one clear line,
//    the command line turns it into exit status 2);
//  - counters plus recovery for numerical trouble (trackers count resets).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace ka {

class Status {
 public:
  Status() = default;
  static Status Ok() { return Status(); }
  static Status Error(std::string message) { return Status(std::move(message)); }
  bool ok() const { return !message_.has_value(); }
  const std::string& message() const {
    static const std::string kEmpty;
    return message_ ? *message_ : kEmpty;
  }

 private:
  explicit Status(std::string m) : message_(std::move(m)) {}
  std::optional<std::string> message_;
};

template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Status error) : v_(std::move(error)) {}  // NOLINT
  bool ok() const { return std::holds_alternative<T>(v_); }
  const T& value() const& { return std::get<T>(v_); }
  T& value() & { return std::get<T>(v_); }
  T&& value() && { return std::get<T>(std::move(v_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }
  Status status() const { return ok() ? Status::Ok() : std::get<Status>(v_); }

 private:
  std::variant<T, Status> v_;
};

[[noreturn]] inline void CheckFailed(const char* cond, const char* file, int line, const char* msg) {
  std::fprintf(stderr, "keepaway3d: internal error: CHECK(%s) failed at %s:%d%s%s\n", cond, file, line,
               msg[0] ? ": " : "", msg);
  std::abort();
}

}  // namespace ka

// Programming errors only; never for user input.
#define KA_CHECK(cond)                                             \
  do {                                                             \
    if (!(cond)) ::ka::CheckFailed(#cond, __FILE__, __LINE__, ""); \
  } while (0)
#define KA_CHECK_MSG(cond, msg)                                       \
  do {                                                                \
    if (!(cond)) ::ka::CheckFailed(#cond, __FILE__, __LINE__, (msg)); \
  } while (0)

// Propagate a non-ok Status.
#define KA_RETURN_IF_ERROR(expr)       \
  do {                                 \
    ::ka::Status ka_status_ = (expr);  \
    if (!ka_status_.ok()) return ka_status_; \
  } while (0)
