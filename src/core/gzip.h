// Gzip in memory (zlib), for files whose name ends in .gz: monitor logs, as
// RoboViz reads them. Compression is deterministic (no time stamp in the
// header): the same text gives the same bytes.
#pragma once

#include <string>
#include <string_view>

#include "core/status.h"

namespace ka {

bool HasGzipSuffix(std::string_view path);
std::string GzipCompress(std::string_view text);
// A gzip stream's text; a truncated or corrupt stream is an error.
Result<std::string> GzipDecompress(std::string_view bytes);

// WriteFileAtomic, gzipped when `path` ends in .gz.
Status WriteFileAtomicMaybeGzip(const std::string& path, std::string_view text);
// ReadFile, decompressed when the file starts with gzip's magic bytes.
Result<std::string> ReadFileMaybeGzip(const std::string& path);

}  // namespace ka
