#include "simspark/transcript.h"

#include <cerrno>
#include <chrono>
#include <cstring>

namespace ka::simspark {

TranscriptWriter::~TranscriptWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

TranscriptWriter::TranscriptWriter(TranscriptWriter&& o) noexcept
    : f_(o.f_), wall_time_(o.wall_time_), path_(std::move(o.path_)) {
  o.f_ = nullptr;
}

TranscriptWriter& TranscriptWriter::operator=(TranscriptWriter&& o) noexcept {
  if (this != &o) {
    if (f_ != nullptr) std::fclose(f_);
    f_ = o.f_;
    wall_time_ = o.wall_time_;
    path_ = std::move(o.path_);
    o.f_ = nullptr;
  }
  return *this;
}

Result<TranscriptWriter> TranscriptWriter::Create(const std::string& path, bool with_wall_time) {
  TranscriptWriter w;
  w.f_ = std::fopen(path.c_str(), "wb");
  if (w.f_ == nullptr) return Status::Error("cannot write transcript " + path + ": " + std::strerror(errno));
  w.wall_time_ = with_wall_time;
  w.path_ = path;
  return w;
}

Status TranscriptWriter::Write(std::string_view message) {
  if (f_ == nullptr) return Status::Error("transcript is not open");
  // the wall-clock prefix of sent messages
  if (wall_time_) {
    const double t = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    std::fprintf(f_, "%.6f\t", t);
  }
  // one message, one line
  for (char c : message) std::fputc(c == '\n' || c == '\r' ? ' ' : c, f_);
  std::fputc('\n', f_);
  if (std::fflush(f_) != 0) return Status::Error("cannot write transcript " + path_ + ": " + std::strerror(errno));
  return Status::Ok();
}

std::vector<std::string_view> TranscriptLines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty()) lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

std::string_view StripWallTime(std::string_view line) {
  const auto tab = line.find('\t');
  return tab == std::string_view::npos ? line : line.substr(tab + 1);
}

}  // namespace ka::simspark
