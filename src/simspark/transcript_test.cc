#include "simspark/transcript.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/io.h"

namespace ka::simspark {
namespace {

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("ka_simspark_" + std::to_string(::getpid()) + "_" + name)).string();
}

TEST(Transcript, LinesRoundTripAndAreFlushedAsWritten) {
  const std::string path = TempPath("recv.txt");
  auto w = TranscriptWriter::Create(path, false);
  ASSERT_TRUE(w.ok());
  ASSERT_TRUE(w->Write("(time (now 1.00))").ok());
  // already on disk before the writer is closed
  auto partial = ReadFile(path);
  ASSERT_TRUE(partial.ok());
  EXPECT_EQ(*partial, "(time (now 1.00))\n");
  ASSERT_TRUE(w->Write("(a\nb)").ok());
  auto all = ReadFile(path);
  const auto lines = TranscriptLines(*all);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "(a b)");
  std::filesystem::remove(path);
}

TEST(Transcript, SentLinesCarryWallTime) {
  const std::string path = TempPath("sent.txt");
  {
    auto w = TranscriptWriter::Create(path, true);
    ASSERT_TRUE(w.ok());
    ASSERT_TRUE(w->Write("(syn)").ok());
  }
  auto text = ReadFile(path);
  const auto lines = TranscriptLines(*text);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(StripWallTime(lines[0]), "(syn)");
  const double t = std::stod(std::string(lines[0].substr(0, lines[0].find('\t'))));
  EXPECT_GT(t, 1.5e9);  // Unix seconds
  std::filesystem::remove(path);
}

TEST(Transcript, ReaderSkipsEmptyLinesAndCarriageReturns) {
  const auto lines = TranscriptLines("(a)\r\n\n\n(b)\n(c)");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "(a)");
  EXPECT_EQ(lines[2], "(c)");
  EXPECT_FALSE(TranscriptWriter::Create("/nonexistent-dir/x.txt", false).ok());
}

}  // namespace
}  // namespace ka::simspark
