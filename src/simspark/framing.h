// SimSpark's message framing: every message, in both directions and on the
// agent (3100) and monitor (3200) ports, is a 4-byte unsigned length in
// network byte order followed by that many bytes of ASCII payload, with no
// terminator (reference/simspark-facts.md §1.1, netmessage.cpp). A TCP read
// may end inside a prefix or a payload, or hold several messages; the
// decoder buffers bytes and hands out whole messages.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace ka::simspark {

// Appends the framed `payload` (prefix + bytes) to `out`.
void AppendFrame(std::string_view payload, std::string* out);
std::string EncodeFrame(std::string_view payload);

enum class FrameResult : std::uint8_t {
  kFrame,      // a whole message is available
  kNeedMore,   // the buffer ends inside a prefix or payload
  kOversized,  // the next prefix announces more than the limit: the stream is unusable
};

class FrameDecoder {
 public:
  // ours: 16 KB full monitor frames are the largest seen (simspark-measured.md); 4 MB leaves room
  static constexpr std::uint32_t kDefaultMaxLength = 4u << 20;

  explicit FrameDecoder(std::uint32_t max_length = kDefaultMaxLength) : max_length_(max_length) {}

  // Adds bytes as they came from the socket.
  void Append(std::string_view bytes);
  // The next whole message; `*payload` stays valid until the next call to
  // Append or Next. After kOversized, every later call returns kOversized.
  FrameResult Next(std::string_view* payload);

  // Bytes received but not yet handed out.
  std::size_t buffered() const { return buf_.size() - pos_; }
  // The length announced by the prefix that was refused (after kOversized).
  std::uint32_t refused_length() const { return refused_length_; }
  std::uint32_t max_length() const { return max_length_; }

 private:
  std::uint32_t max_length_;
  std::string buf_;
  std::size_t pos_ = 0;  // start of the first byte not yet handed out
  bool broken_ = false;
  std::uint32_t refused_length_ = 0;
};

}  // namespace ka::simspark
