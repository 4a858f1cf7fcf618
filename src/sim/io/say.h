// SimSpark's rules for a `say` message (rcssserver3d 0.7.2, sayeffector.cpp
// and SoccerRuleAspect; reference/simspark-facts.md §2.3): at most 20
// characters, each printable ASCII 0x21-0x7E except '(' and ')'. The server
// drops a message that breaks them. Shared by the embedded simulator and
// the SimSpark protocol client, so both refuse the same messages.
#pragma once

#include <cstddef>
#include <string_view>

#include "core/status.h"

namespace ka::sim {

inline constexpr std::size_t kMaxSayChars = 20;  // characters, SimSpark mSayMsgSize (simspark-facts.md §2.3)

// Ok, or an error naming the first rule the message breaks (empty, too
// long, or which character at which position is not allowed).
Status ValidateSayMessage(std::string_view text);

// True when `c` may appear in a say message.
constexpr bool IsSayChar(char c) {
  const unsigned char u = static_cast<unsigned char>(c);
  return u >= 0x21 && u <= 0x7E && c != '(' && c != ')';
}

}  // namespace ka::sim
