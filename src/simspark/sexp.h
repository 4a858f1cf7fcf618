// A small, allocation-light S-expression parser for SimSpark messages.
//
// The server writes each perceptor as `(name elem elem ...)`, predicates
// concatenated without separators, atoms separated by single spaces and
// floats with two decimals (reference/simspark-facts.md §1.2). The parser
// turns a message into a flat array of nodes that point into the text: no
// copy of the characters, and once the document has grown to the largest
// message seen, no allocation at all. Atoms are maximal runs of characters
// other than whitespace and parentheses.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "core/status.h"

namespace ka::simspark {

struct SexpNode {
  std::string_view atom;    // the atom's text; empty for a list
  std::int32_t first = -1;  // first child (lists only), -1 if none
  std::int32_t next = -1;   // next sibling, -1 if last
  bool is_list = false;
};

class SexpDoc;

// A cursor on one node of a parsed document (or an invalid cursor).
class SexpView {
 public:
  SexpView() = default;
  SexpView(const SexpDoc* doc, std::int32_t index) : doc_(doc), index_(index) {}

  bool valid() const { return doc_ != nullptr && index_ >= 0; }
  explicit operator bool() const { return valid(); }
  bool is_list() const;
  bool is_atom() const { return valid() && !is_list(); }
  // The atom's text; empty for a list or an invalid cursor.
  std::string_view atom() const;
  // The first element of a list (invalid for atoms and empty lists).
  SexpView first() const;
  // The following sibling (invalid at the end).
  SexpView next() const;
  // For a list whose first element is an atom: that atom ("" otherwise).
  std::string_view head() const;
  // Number of elements of a list (0 for an atom).
  int size() const;
  // The element at `i` of a list (invalid past the end).
  SexpView at(int i) const;
  // The first child list whose head is `name` (invalid if none).
  SexpView find(std::string_view name) const;

 private:
  const SexpDoc* doc_ = nullptr;
  std::int32_t index_ = -1;
};

struct SexpLimits {
  int max_depth = 64;            // nesting deeper than this is malformed; ours: the deepest real message (monitor scene) is ~10
  std::size_t max_text_bytes = 1 << 24;  // bytes: a bound on the text (and so the node array), against absurd input; ours
};

// A parsed message. Parse() replaces the previous content and reuses the
// storage. The nodes refer to the text passed to Parse(), which must outlive
// every use of the document.
class SexpDoc {
 public:
  explicit SexpDoc(SexpLimits limits = {}) : limits_(limits) {}

  // Parses every top-level expression of `text`. Unbalanced parentheses,
  // atoms at the top level, excessive nesting or an empty text give an
  // error naming the byte offset.
  Status Parse(std::string_view text);

  // The first top-level expression (follow next() for the others).
  SexpView root() const { return SexpView(this, count_ == 0 ? -1 : 0); }
  int top_level_count() const { return top_level_; }
  std::size_t node_count() const { return static_cast<std::size_t>(count_); }
  const SexpNode& node(std::int32_t i) const { return nodes_[static_cast<std::size_t>(i)]; }

 private:
  SexpLimits limits_;
  std::vector<SexpNode> nodes_;     // grown to the longest text seen; count_ in use
  std::vector<std::int32_t> open_;  // indices of the lists being filled, by depth
  std::vector<std::int32_t> last_;  // last child appended to each open list
  std::int32_t count_ = 0;
  int top_level_ = 0;
};

// SexpView's small accessors, inline: the decoders call them per element.
inline bool SexpView::is_list() const { return valid() && doc_->node(index_).is_list; }
inline std::string_view SexpView::atom() const { return valid() ? doc_->node(index_).atom : std::string_view(); }
inline SexpView SexpView::first() const {
  if (!valid()) return {};
  const SexpNode& n = doc_->node(index_);
  return n.is_list ? SexpView(doc_, n.first) : SexpView();
}
inline SexpView SexpView::next() const { return valid() ? SexpView(doc_, doc_->node(index_).next) : SexpView(); }
inline std::string_view SexpView::head() const {
  const SexpView f = first();
  return f.is_atom() ? f.atom() : std::string_view();
}
inline int SexpView::size() const {
  int n = 0;
  for (SexpView c = first(); c.valid(); c = c.next()) ++n;
  return n;
}
inline SexpView SexpView::at(int i) const {
  SexpView c = first();
  for (; c.valid() && i > 0; --i) c = c.next();
  return c;
}
inline SexpView SexpView::find(std::string_view name) const {
  for (SexpView c = first(); c.valid(); c = c.next())
    if (c.is_list() && c.head() == name) return c;
  return {};
}

// Strict number parsing of a whole atom: no trailing characters, finite.
bool AtomToDouble(std::string_view atom, double* out);
bool AtomToInt(std::string_view atom, int* out);

// Reads the list elements after the head as `n` numbers: `(name a b c)`.
// False if there are not exactly n numeric elements.
bool ReadNumbers(SexpView list, double* out, int n);

}  // namespace ka::simspark
