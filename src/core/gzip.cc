#include "core/gzip.h"

#include <zlib.h>

#include "core/io.h"

namespace ka {

namespace {
constexpr int kGzipWindowBits = 15 + 16;  // a gzip header and trailer around deflate (zlib.h)
constexpr int kAutoWindowBits = 15 + 32;  // inflate: zlib or gzip, detected
}  // namespace

bool HasGzipSuffix(std::string_view path) { return path.size() > 3 && path.substr(path.size() - 3) == ".gz"; }

std::string GzipCompress(std::string_view text) {
  z_stream z{};
  KA_CHECK(deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, kGzipWindowBits, 8, Z_DEFAULT_STRATEGY) == Z_OK);
  std::string out(deflateBound(&z, static_cast<uLong>(text.size())), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&z, Z_FINISH);
  KA_CHECK(rc == Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

Result<std::string> GzipDecompress(std::string_view bytes) {
  z_stream z{};
  if (inflateInit2(&z, kAutoWindowBits) != Z_OK) return Status::Error("gzip: cannot start the decoder");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  std::string out;
  char buf[1 << 16];
  int rc = Z_OK;
  while (rc == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(buf);
    z.avail_out = sizeof buf;
    rc = inflate(&z, Z_NO_FLUSH);
    out.append(buf, sizeof buf - z.avail_out);
    if (rc == Z_BUF_ERROR && z.avail_in == 0) break;  // the input ended before the stream did
  }
  inflateEnd(&z);
  if (rc != Z_STREAM_END) return Status::Error(rc == Z_BUF_ERROR ? "truncated gzip stream" : "corrupt gzip stream");
  return out;
}

Status WriteFileAtomicMaybeGzip(const std::string& path, std::string_view text) {
  if (!HasGzipSuffix(path)) return WriteFileAtomic(path, text);
  return WriteFileAtomic(path, GzipCompress(text));
}

Result<std::string> ReadFileMaybeGzip(const std::string& path) {
  auto raw = ReadFile(path);
  if (!raw.ok()) return raw.status();
  if (raw->size() < 2 || static_cast<unsigned char>((*raw)[0]) != 0x1f || static_cast<unsigned char>((*raw)[1]) != 0x8b)
    return raw;
  auto text = GzipDecompress(*raw);
  if (!text.ok()) return Status::Error(path + ": " + text.status().message());
  return text;
}

}  // namespace ka
