// The version, bumped when a result changes, and the source revision the
// binary was built from (recorded in every summary.json and REPORT.md).
#pragma once
namespace ka {
inline constexpr const char* kVersion = "0.6.7";
// git's HEAD at build time ("unknown" outside a git checkout).
const char* SourceRevision();
// Whether tracked files differed from that revision at build time.
bool SourceModified();
}  // namespace ka
