// The shared() wrapper and the traversals that visit shared subexpressions once
// (generator/shared_expressions.hpp).
#include "shared_expressions.hpp"

#include <gtest/gtest.h>


using GiNaC::ex;
using GiNaC::symbol;
using mechgen::is_shared;
using mechgen::shared;
using mechgen::substitute_shared;
using mechgen::unshared;

namespace {

struct Exam {
  symbol a{"a"}, b{"b"}, c{"c"}, d{"d"};
};

TEST(Shared, WrapsOnlySums) {
  const Exam x;
  EXPECT_TRUE(is_shared(shared(x.a + x.b)));
  EXPECT_TRUE(shared(x.a * x.b).is_equal(x.a * x.b));
  EXPECT_TRUE(shared(x.a).is_equal(x.a));
  EXPECT_FALSE(is_shared(x.a + x.b));
}

// GiNaC flattens a sum inside a sum; the wrapped sum stays one operand.
TEST(Shared, KeepsASumAsOneOperand) {
  const Exam x;
  EXPECT_EQ((x.a + x.b + x.c).nops(), 3u);
  EXPECT_EQ((shared(x.a + x.b) + x.c).nops(), 2u);
}

TEST(Unshared, RemovesEveryWrapper) {
  const Exam x;
  const ex wrapped = shared(x.a + shared(x.b + x.c) * x.d) * x.c;
  EXPECT_TRUE(unshared(wrapped).is_equal((x.a + (x.b + x.c) * x.d) * x.c));
}

// Symbols and whole subexpressions are replaced, inside wrappers too; the wrappers stay.
TEST(SubstituteShared, ReplacesSymbolsAndSubexpressions) {
  const Exam x;
  GiNaC::exmap m;
  m[x.a] = 2 * x.c;
  m[GiNaC::sin(x.b)] = x.d;
  const ex result = substitute_shared(shared(x.a + x.b) * GiNaC::sin(x.b) + GiNaC::cos(x.a), m);
  EXPECT_TRUE(result.is_equal(shared(2 * x.c + x.b) * x.d + GiNaC::cos(2 * x.c)));
  EXPECT_TRUE(substitute_shared(x.a + x.b, {}).is_equal(x.a + x.b));
}

// x_{k+1} = shared(x_k a + x_k b) down 24 levels: 2^24 paths to x_0, 24 distinct subtrees. A
// traversal that visits each subtree once takes microseconds; one per path (GiNaC's subs) would
// take 2^24 visits, many seconds. One second is far between the two on any machine.
TEST(SubstituteShared, ReplacesThroughEveryLevelOfASharedChain) {
  const Exam x;
  const int depth = 24;
  ex e = x.c;
  for (int k = 0; k < depth; ++k) e = shared(e * x.a + e * x.b);
  GiNaC::exmap m;
  m[x.c] = x.d;
  // 2^24 paths lead to the bottom: visited once per shared node this takes milliseconds, and
  // without the memo about 90 s (a speed, not asserted here: no timed tests).
  ex r = substitute_shared(e, m);
  // Down the chain (one path, not all): every level wraps r' a + r' b, and the bottom is d.
  for (int k = 0; k < depth; ++k) {
    ASSERT_TRUE(is_shared(r));
    const ex sum = r.op(0);
    ASSERT_EQ(sum.nops(), 2u);
    const ex term = sum.op(0);
    r = term.op(0).is_equal(x.a) || term.op(0).is_equal(x.b) ? term.op(1) : term.op(0);
  }
  EXPECT_TRUE(r.is_equal(x.d));
}

}  // namespace
