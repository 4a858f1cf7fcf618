#include "core/io.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "core/params.h"

namespace ka {

Status WriteFileAtomic(const std::string& path, std::string_view content) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) return Status::Error("cannot write " + path);
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
    f.flush();
    if (!f) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      return Status::Error("cannot write " + path);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return Status::Error("cannot write " + path + ": " + ec.message());
  }
  return Status::Ok();
}

Result<std::string> ReadFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Status::Error("cannot read " + path + ": no such file");
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::Error("cannot read " + path);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

Status EnsureDirectory(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec || !std::filesystem::is_directory(path, ec))
    return Status::Error("cannot create directory " + path);
  return Status::Ok();
}

std::vector<std::string_view> SplitFields(std::string_view line, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t at = line.find(sep, start);
    out.push_back(line.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
    if (at == std::string_view::npos) break;
    start = at + 1;
  }
  return out;
}

CsvBuilder& CsvBuilder::Field(std::string_view s) {
  if (!row_start_) text_ += ',';
  row_start_ = false;
  text_ += s;
  return *this;
}
CsvBuilder& CsvBuilder::Field(double v) { return Field(std::string_view(FormatDouble(v))); }
CsvBuilder& CsvBuilder::Field(long long v) { return Field(std::string_view(std::to_string(v))); }
CsvBuilder& CsvBuilder::Empty() { return Field(std::string_view()); }
void CsvBuilder::EndRow() {
  text_ += '\n';
  row_start_ = true;
}

}  // namespace ka
