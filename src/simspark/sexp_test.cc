#include "simspark/sexp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/rng.h"

namespace ka::simspark {
namespace {

// prints a parsed node back in the server's style
std::string Print(SexpView v) {
  if (v.is_atom()) return std::string(v.atom());
  std::string s = "(";
  bool first = true;
  for (SexpView c = v.first(); c.valid(); c = c.next()) {
    if (!first) s += ' ';
    s += Print(c);
    first = false;
  }
  return s + ")";
}

std::string PrintAll(const SexpDoc& d) {
  std::string s;
  for (SexpView v = d.root(); v.valid(); v = v.next()) s += Print(v);
  return s;
}

TEST(Sexp, ParsesConcatenatedPredicates) {
  SexpDoc d;
  const std::string text = "(time (now 93.60))(GS (t 0.00) (pm BeforeKickOff))(HJ (n hj1) (ax -0.00))";
  ASSERT_TRUE(d.Parse(text).ok());
  EXPECT_EQ(d.top_level_count(), 3);
  const SexpView t = d.root();
  EXPECT_EQ(t.head(), "time");
  EXPECT_EQ(t.size(), 2);
  double now = 0;
  ASSERT_TRUE(ReadNumbers(t.find("now"), &now, 1));
  EXPECT_DOUBLE_EQ(now, 93.6);
  const SexpView gs = t.next();
  EXPECT_EQ(gs.find("pm").at(1).atom(), "BeforeKickOff");
  const SexpView hj = gs.next();
  double ax = 1;
  ASSERT_TRUE(ReadNumbers(hj.find("ax"), &ax, 1));
  EXPECT_EQ(ax, 0.0);
  EXPECT_TRUE(std::signbit(ax));  // -0.00 is read as negative zero
  EXPECT_FALSE(hj.next().valid());
}

TEST(Sexp, AtomsEndAtParentheses) {
  SexpDoc d;
  ASSERT_TRUE(d.Parse("((nd(nd))(nd TRF (SLT 1 2)))").ok());
  const SexpView scene = d.root();
  EXPECT_EQ(scene.size(), 2);
  EXPECT_EQ(scene.first().head(), "nd");
  EXPECT_EQ(scene.first().size(), 2);
  EXPECT_EQ(scene.at(1).at(1).atom(), "TRF");
}

TEST(Sexp, RefusesMalformed) {
  SexpDoc d;
  for (const char* bad : {"", "   ", "(a", "a)", "(a))", "x (a)", "(a) x", ")(", "(((", "(a (b)"}) {
    EXPECT_FALSE(d.Parse(bad).ok()) << "'" << bad << "'";
  }
  SexpDoc shallow(SexpLimits{.max_depth = 3});
  EXPECT_TRUE(shallow.Parse("(((a)))").ok());
  EXPECT_FALSE(shallow.Parse("((((a))))").ok());
}

TEST(Sexp, NumbersAreStrict) {
  double v = 0;
  EXPECT_TRUE(AtomToDouble("-33.55", &v));
  EXPECT_DOUBLE_EQ(v, -33.55);
  EXPECT_TRUE(AtomToDouble("8.74228e-08", &v));
  EXPECT_DOUBLE_EQ(v, 8.74228e-08);
  EXPECT_TRUE(AtomToDouble("+2", &v));
  EXPECT_EQ(v, 2);
  for (const char* bad : {"", "abc", "1.0x", "nan", "inf", "-", "+-1", "1e999", "1 "}) EXPECT_FALSE(AtomToDouble(bad, &v)) << bad;
  int i = 0;
  EXPECT_TRUE(AtomToInt("11", &i));
  EXPECT_EQ(i, 11);
  EXPECT_FALSE(AtomToInt("1.5", &i));
  // ReadNumbers wants exactly n numbers after the head
  SexpDoc d;
  ASSERT_TRUE(d.Parse("(rt 1 2 3)(rt 1 2)(rt 1 2 x)(rt 1 2 3 4)").ok());
  double out[3];
  SexpView p = d.root();
  EXPECT_TRUE(ReadNumbers(p, out, 3));
  EXPECT_FALSE(ReadNumbers(p.next(), out, 3));
  EXPECT_FALSE(ReadNumbers(p.next().next(), out, 3));
  EXPECT_FALSE(ReadNumbers(p.next().next().next(), out, 3));
}

TEST(Sexp, FastDecimalsEqualTheExactConversion) {
  // the server's two-decimal numbers and the monitor's 6 significant digits
  Rng rng(13);
  char buf[64];
  for (int i = 0; i < 20000; ++i) {
    const double x = rng.Uniform(-200, 200) * std::pow(10.0, rng.Uniform(-8, 4));
    std::snprintf(buf, sizeof buf, i % 2 ? "%.2f" : "%g", x);
    double ours = 0;
    ASSERT_TRUE(AtomToDouble(buf, &ours)) << buf;
    EXPECT_EQ(ours, std::strtod(buf, nullptr)) << buf;
  }
}

// a random well-formed expression tree in the server's printing style
std::string RandomExpr(Rng& rng, int depth) {
  static const char* kAtoms[] = {"nd", "pol", "1.00", "-0.00", "B", "matLeft", "x_y", "7"};
  std::string s = "(";
  s += kAtoms[rng.UniformInt(8)];
  const int n = static_cast<int>(rng.UniformInt(4));
  for (int i = 0; i < n; ++i) {
    if (depth > 0 && rng.Bernoulli(0.4)) {
      s += ' ';
      s += RandomExpr(rng, depth - 1);
    } else {
      s += ' ';
      s += kAtoms[rng.UniformInt(8)];
    }
  }
  return s + ")";
}

TEST(Sexp, RandomWellFormedRoundTrips) {
  Rng rng(11);
  SexpDoc d;
  for (int trial = 0; trial < 500; ++trial) {
    std::string text;
    const int n = 1 + static_cast<int>(rng.UniformInt(5));
    for (int i = 0; i < n; ++i) text += RandomExpr(rng, 4);
    ASSERT_TRUE(d.Parse(text).ok()) << text;
    EXPECT_EQ(d.top_level_count(), n);
    EXPECT_EQ(PrintAll(d), text);
  }
}

TEST(Sexp, RandomMalformedNeverCrashes) {
  // random bytes and corrupted well-formed text: either a clean parse whose
  // atoms lie inside the text, or an error
  Rng rng(12);
  SexpDoc d;
  int errors = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::string text = RandomExpr(rng, 4);
    const int edits = 1 + static_cast<int>(rng.UniformInt(4));
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng.UniformInt(text.size());
      const char* kChars = "() a\t\xff";
      switch (rng.UniformInt(3)) {
        case 0: text.erase(at, 1); break;
        case 1: text.insert(at, 1, kChars[rng.UniformInt(6)]); break;
        default: text[at] = kChars[rng.UniformInt(6)]; break;
      }
      if (text.empty()) text = "(";
    }
    const Status s = d.Parse(text);
    if (!s.ok()) {
      ++errors;
      EXPECT_NE(s.message().find("malformed S-expression"), std::string::npos);
      continue;
    }
    for (std::size_t i = 0; i < d.node_count(); ++i) {
      const SexpNode& nd = d.node(static_cast<std::int32_t>(i));
      if (nd.is_list) continue;
      EXPECT_GE(nd.atom.data(), text.data());
      EXPECT_LE(nd.atom.data() + nd.atom.size(), text.data() + text.size());
    }
  }
  // the corruption does break a good part of the inputs
  EXPECT_GT(errors, 500);
}

}  // namespace
}  // namespace ka::simspark
