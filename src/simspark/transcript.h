// Transcripts in the format of the recorded fixtures (testdata/simspark/):
// one message per line exactly as received, without the length prefix; for
// sent messages the wall-clock time (Unix seconds), a tab, then the message.
// The writer flushes every line, so a session that ends in an error loses
// nothing that was recorded.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "core/status.h"

namespace ka::simspark {

class TranscriptWriter {
 public:
  TranscriptWriter() = default;
  ~TranscriptWriter();
  TranscriptWriter(TranscriptWriter&& o) noexcept;
  TranscriptWriter& operator=(TranscriptWriter&& o) noexcept;
  TranscriptWriter(const TranscriptWriter&) = delete;
  TranscriptWriter& operator=(const TranscriptWriter&) = delete;

  // Creates (truncates) the file.
  static Result<TranscriptWriter> Create(const std::string& path, bool with_wall_time);

  // Writes one message as a line. Newlines inside a message (the server
  // never sends them) are written as spaces so that one line stays one
  // message.
  Status Write(std::string_view message);
  bool is_open() const { return f_ != nullptr; }
  const std::string& path() const { return path_; }

 private:
  std::FILE* f_ = nullptr;
  bool wall_time_ = false;
  std::string path_;
};

// The non-empty lines of a received-messages transcript (a trailing '\r'
// is dropped). For a sent-messages transcript, StripWallTime removes the
// "time<TAB>" prefix.
std::vector<std::string_view> TranscriptLines(std::string_view text);
std::string_view StripWallTime(std::string_view line);

}  // namespace ka::simspark
