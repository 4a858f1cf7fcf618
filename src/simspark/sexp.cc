#include "simspark/sexp.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string>

namespace ka::simspark {

namespace {

enum class CharClass : std::uint8_t { kAtom, kSpace, kOpen, kClose };

constexpr std::array<CharClass, 256> MakeClassTable() {
  std::array<CharClass, 256> t{};
  t[static_cast<unsigned char>(' ')] = CharClass::kSpace;
  t[static_cast<unsigned char>('\t')] = CharClass::kSpace;
  t[static_cast<unsigned char>('\n')] = CharClass::kSpace;
  t[static_cast<unsigned char>('\r')] = CharClass::kSpace;
  t[static_cast<unsigned char>('(')] = CharClass::kOpen;
  t[static_cast<unsigned char>(')')] = CharClass::kClose;
  return t;
}
constexpr std::array<CharClass, 256> kClass = MakeClassTable();

Status ErrorAt(std::size_t offset, const char* what) {
  return Status::Error(std::string("malformed S-expression at byte ") + std::to_string(offset) + ": " + what);
}

}  // namespace

Status SexpDoc::Parse(std::string_view text) {
  // every node takes at least one character: size the array once
  const std::size_t n = text.size();
  if (n > limits_.max_text_bytes) return ErrorAt(0, "message too long");
  if (nodes_.size() < n) nodes_.resize(n);
  if (open_.size() < static_cast<std::size_t>(limits_.max_depth) + 1) {
    open_.resize(static_cast<std::size_t>(limits_.max_depth) + 1);
    last_.resize(open_.size());
  }
  SexpNode* nodes = nodes_.data();
  std::int32_t* open = open_.data();
  std::int32_t* last = last_.data();
  int depth = 0;
  std::int32_t count = 0;
  std::int32_t last_top = -1;
  top_level_ = 0;
  count_ = 0;

  // links node idx as the last child of the innermost open list, or as the
  // next top-level expression
  auto link = [&](std::int32_t idx) {
    if (depth == 0) {
      if (last_top >= 0) nodes[last_top].next = idx;
      last_top = idx;
      ++top_level_;
    } else if (last[depth - 1] < 0) {
      nodes[open[depth - 1]].first = idx;
      last[depth - 1] = idx;
    } else {
      nodes[last[depth - 1]].next = idx;
      last[depth - 1] = idx;
    }
  };

  const char* const b = text.data();
  std::size_t i = 0;
  while (i < n) {
    const CharClass c = kClass[static_cast<unsigned char>(b[i])];
    // whitespace between elements
    if (c == CharClass::kSpace) {
      ++i;
      continue;
    }
    // a list opens
    if (c == CharClass::kOpen) {
      if (depth >= limits_.max_depth) return ErrorAt(i, "nested too deeply");
      const std::int32_t idx = count++;
      nodes[idx] = SexpNode{{}, -1, -1, true};
      link(idx);
      open[depth] = idx;
      last[depth] = -1;
      ++depth;
      ++i;
      continue;
    }
    // a list closes
    if (c == CharClass::kClose) {
      if (depth == 0) return ErrorAt(i, "unbalanced ')'");
      --depth;
      ++i;
      continue;
    }
    // an atom: only inside a list
    if (depth == 0) return ErrorAt(i, "text outside parentheses");
    const std::size_t start = i;
    while (i < n && kClass[static_cast<unsigned char>(b[i])] == CharClass::kAtom) ++i;
    const std::int32_t idx = count++;
    nodes[idx] = SexpNode{text.substr(start, i - start), -1, -1, false};
    link(idx);
  }
  count_ = count;
  if (depth != 0) return ErrorAt(n, "unclosed '('");
  if (count == 0) return ErrorAt(0, "empty message");
  return Status::Ok();
}

namespace {

// Clinger's fast path for the server's plain decimals ("-33.55"): when all
// digits fit in 2^53 and there are at most 22 decimals, digits / 10^k is one
// correctly rounded division, so the result equals the exact conversion.
bool FastDecimal(std::string_view atom, double* out) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  std::size_t i = 0;
  const bool neg = atom[0] == '-';
  if (neg) ++i;
  std::uint64_t digits = 0;
  int ndigits = 0, decimals = 0;
  bool point = false, any = false;
  for (; i < atom.size(); ++i) {
    const char c = atom[i];
    if (c >= '0' && c <= '9') {
      if (++ndigits > 15) return false;
      digits = digits * 10 + static_cast<std::uint64_t>(c - '0');
      decimals += point;
      any = true;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      return false;  // exponent or junk: the general path decides
    }
  }
  if (!any) return false;
  const double v = static_cast<double>(digits) / kPow10[decimals];
  *out = neg ? -v : v;
  return true;
}

}  // namespace

bool AtomToDouble(std::string_view atom, double* out) {
  if (atom.empty()) return false;
  if (FastDecimal(atom, out)) return true;
  const char* b = atom.data();
  const char* e = b + atom.size();
  // from_chars does not take a leading '+'
  if (*b == '+') {
    ++b;
    if (b == e || *b == '-') return false;
  }
  double v = 0;
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

bool AtomToInt(std::string_view atom, int* out) {
  if (atom.empty()) return false;
  const char* b = atom.data();
  const char* e = b + atom.size();
  int v = 0;
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e) return false;
  *out = v;
  return true;
}

bool ReadNumbers(SexpView list, double* out, int n) {
  if (!list.is_list()) return false;
  SexpView c = list.first();
  if (!c.valid()) return false;
  c = c.next();
  for (int i = 0; i < n; ++i, c = c.next()) {
    if (!c.is_atom() || !AtomToDouble(c.atom(), &out[i])) return false;
  }
  return !c.valid();
}

}  // namespace ka::simspark
