#include "sim/io/say.h"

#include <gtest/gtest.h>

#include <string>

namespace ka::sim {
namespace {

TEST(Say, AcceptsTwentyPrintableCharacters) {
  EXPECT_TRUE(ValidateSayMessage("hello123").ok());
  EXPECT_TRUE(ValidateSayMessage("!~azAZ09-+*/.,;:<>=?").ok());  // 20 characters at the edges of the range
  EXPECT_TRUE(ValidateSayMessage(std::string(20, 'x')).ok());
}

TEST(Say, RejectsLongMessagesWithTheLength) {
  const Status s = ValidateSayMessage(std::string(21, 'x'));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("21 characters"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("at most 20"), std::string::npos) << s.message();
}

TEST(Say, RejectsEmpty) {
  const Status s = ValidateSayMessage("");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("empty"), std::string::npos);
}

TEST(Say, RejectsParenthesesSpacesAndNonPrintablesNamingThePosition) {
  struct Case {
    std::string text;
    const char* expect;
  };
  const Case cases[] = {{"ab(c", "character 3 (0x28)"}, {"abc)", "character 4 (0x29)"},
                        {"a b", "character 2 (0x20)"},  {"ab\tc", "character 3 (0x09)"},
                        {"a\x7f", "character 2 (0x7F)"}, {"\xc3\xa9t\xc3\xa9", "character 1 (0xC3)"},
                        {std::string("a\0b", 3), "character 2 (0x00)"}};
  for (const Case& c : cases) {
    const Status s = ValidateSayMessage(c.text);
    ASSERT_FALSE(s.ok()) << c.expect;
    EXPECT_NE(s.message().find(c.expect), std::string::npos) << s.message();
  }
  EXPECT_NE(ValidateSayMessage("a(b").message().find("parentheses"), std::string::npos);
  EXPECT_NE(ValidateSayMessage("a b").message().find("spaces"), std::string::npos);
}

TEST(Say, CharacterClassMatchesTheServerRange) {
  int allowed = 0;
  for (int c = 0; c < 256; ++c) allowed += IsSayChar(static_cast<char>(c)) ? 1 : 0;
  EXPECT_EQ(allowed, 0x7E - 0x21 + 1 - 2);  // 94 printable characters minus the two parentheses
  EXPECT_TRUE(IsSayChar('!'));
  EXPECT_TRUE(IsSayChar('~'));
  EXPECT_FALSE(IsSayChar(' '));
  EXPECT_FALSE(IsSayChar('\x7f'));
}

}  // namespace
}  // namespace ka::sim
