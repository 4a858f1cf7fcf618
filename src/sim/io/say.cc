#include "sim/io/say.h"

#include <cstdio>
#include <string>

namespace ka::sim {

Status ValidateSayMessage(std::string_view text) {
  // nothing to say is not a message
  if (text.empty()) return Status::Error("say message is empty");
  // the length limit
  if (text.size() > kMaxSayChars)
    return Status::Error("say message has " + std::to_string(text.size()) + " characters, at most " +
                         std::to_string(kMaxSayChars) + " are allowed");
  // every character printable, no space, no parentheses
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (IsSayChar(c)) continue;
    char code[8];
    std::snprintf(code, sizeof code, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(c)));
    const char* why = (c == '(' || c == ')') ? "parentheses are not allowed"
                      : (c == ' ')           ? "spaces are not allowed"
                                             : "only printable ASCII 0x21-0x7E is allowed";
    return Status::Error("say message character " + std::to_string(i + 1) + " (" + code + ") is not allowed: " + why);
  }
  return Status::Ok();
}

}  // namespace ka::sim
