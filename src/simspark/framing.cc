#include "simspark/framing.h"

namespace ka::simspark {

void AppendFrame(std::string_view payload, std::string* out) {
  const auto n = static_cast<std::uint32_t>(payload.size());
  // big-endian length prefix
  const char prefix[4] = {static_cast<char>((n >> 24) & 0xff), static_cast<char>((n >> 16) & 0xff),
                          static_cast<char>((n >> 8) & 0xff), static_cast<char>(n & 0xff)};
  out->append(prefix, 4);
  out->append(payload);
}

std::string EncodeFrame(std::string_view payload) {
  std::string out;
  out.reserve(payload.size() + 4);
  AppendFrame(payload, &out);
  return out;
}

void FrameDecoder::Append(std::string_view bytes) {
  // drop what was handed out before growing the buffer
  if (pos_ > 0 && (pos_ == buf_.size() || pos_ >= buf_.size() / 2)) {
    buf_.erase(0, pos_);
    pos_ = 0;
  }
  buf_.append(bytes);
}

FrameResult FrameDecoder::Next(std::string_view* payload) {
  if (broken_) return FrameResult::kOversized;
  // the prefix
  if (buffered() < 4) return FrameResult::kNeedMore;
  const auto* p = reinterpret_cast<const unsigned char*>(buf_.data() + pos_);
  const std::uint32_t n = (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) |
                          (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
  if (n > max_length_) {
    broken_ = true;
    refused_length_ = n;
    return FrameResult::kOversized;
  }
  // the payload
  if (buffered() - 4 < n) return FrameResult::kNeedMore;
  *payload = std::string_view(buf_.data() + pos_ + 4, n);
  pos_ += 4 + n;
  return FrameResult::kFrame;
}

}  // namespace ka::simspark
