#pragma once
namespace ka {
inline constexpr const char* kVersion = "0.1.0";
}  // namespace ka
