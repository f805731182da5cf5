// Overload resolution through check(): which user function a call resolves
// to, and the errors where none or several fit. The ranking is the Cg 3.1
// specification's ("Function Overloading"): argument by argument from the
// left, an exact match beats a promotion (a kind to a more precise one: int
// to float), which beats any other conversion; a call two candidates fit
// equally well is ambiguous, and one no candidate fits is cgc's C1115 "no compatible
// overloaded function" (cg-facts, "cgc conventions").
#include <gtest/gtest.h>

#include "sema_harness.h"

namespace cgvk::test {
namespace {

using Codes = std::vector<std::string>;

// `functions`, then a vertex program that sets `float4 r = CALL;` and returns it.
std::string calling(const std::string& functions, const std::string& call, const std::string& locals = "") {
  return functions + "\nfloat4 main(float4 p : POSITION) : POSITION {\n" + locals + "  float4 r = " + call +
         ";\n  return r;\n}\n";
}

const char* const kKinds =
    "float4 f(float x) { return x; }\n"
    "float4 f(int x) { return float4(x, 0, 0, 1); }\n";

TEST(SemaOverload, ExactKindWins) {
  Checked byInt(calling(kKinds, "f(i)", "  int i = 1;\n"));
  EXPECT_EQ(byInt.codes(), Codes{});
  EXPECT_EQ(byInt.called("r"), "f(int)");
  Checked byFloat(calling(kKinds, "f(x)", "  float x = p.x;\n"));
  EXPECT_EQ(byFloat.codes(), Codes{});
  EXPECT_EQ(byFloat.called("r"), "f(float)");
}

TEST(SemaOverload, LiteralsHaveTheirOwnKinds) {
  // 1 is an int, 1.0 a float (Cg 3.1, "Literals"): each finds its exact match.
  Checked c(calling(kKinds, "f(1) + f(1.0)"));
  EXPECT_EQ(c.codes(), Codes{});
}

TEST(SemaOverload, ExactShapeBeatsASmear) {
  const char* shapes = "float4 g(float x) { return x; }\nfloat4 g(float4 v) { return v; }\n";
  Checked scalar(calling(shapes, "g(p.x)"));
  EXPECT_EQ(scalar.codes(), Codes{});
  EXPECT_EQ(scalar.called("r"), "g(float)");
  Checked vector(calling(shapes, "g(p)"));
  EXPECT_EQ(vector.called("r"), "g(float4)");
}

TEST(SemaOverload, PromotionBeatsOtherConversions) {
  // From int, float is a promotion and bool a conversion.
  const char* overloads = "float4 h(float x) { return x; }\nfloat4 h(bool b) { return b ? 1 : 0; }\n";
  Checked c(calling(overloads, "h(i)", "  int i = 2;\n"));
  EXPECT_EQ(c.codes(), Codes{});
  EXPECT_EQ(c.called("r"), "h(float)");
}

TEST(SemaOverload, EachArgumentCountsOnItsOwn) {
  // The better match on one argument and as good on the other wins.
  const char* overloads =
      "float4 k(float a, float b) { return a + b; }\n"
      "float4 k(float a, int b) { return a - b; }\n";
  Checked c(calling(overloads, "k(p.x, 2)"));
  EXPECT_EQ(c.codes(), Codes{});
  EXPECT_EQ(c.called("r"), "k(float, int)");
}

TEST(SemaOverload, TheLeftmostArgumentDecidesFirst) {
  // k(1, 1): the spec's rule 5 goes argument by argument from the left. The
  // first argument matches k(int, float) exactly, so k(float, int) is out
  // before the second argument, which would prefer it, is looked at.
  const char* overloads =
      "float4 k(float a, int b) { return a + b; }\n"
      "float4 k(int a, float b) { return a - b; }\n";
  Checked c(calling(overloads, "k(1, 1)"));
  EXPECT_EQ(c.codes(), Codes{});
  EXPECT_EQ(c.called("r"), "k(int, float)");
}

TEST(SemaOverload, EquallyGoodConversionsAreAmbiguous) {
  // int to float and int to half are both promotions: neither is better (C1116).
  const char* overloads =
      "float4 k(int a, float b) { return a + b; }\n"
      "float4 k(int a, half b) { return a - b; }\n";
  Checked c(calling(overloads, "k(1, 1)"));
  EXPECT_EQ(c.codes(), Codes{"C1116"});
}

TEST(SemaOverload, OptionalArgumentsKeepACandidate) {
  // Rule 3: excess parameters that all have defaults do not eliminate a
  // function; a call they make ambiguous is C1116.
  const char* overloads =
      "float4 o(float a, float k = 2) { return a * k; }\n"
      "float4 o(float4 v) { return v; }\n";
  Checked one(calling(overloads, "o(p.x)"));
  EXPECT_EQ(one.codes(), Codes{});
  EXPECT_EQ(one.called("r"), "o(float, float)");
  Checked both(calling(std::string(overloads) + "float4 o(float a) { return a; }\n", "o(p.x)"));
  EXPECT_EQ(both.codes(), Codes{"C1116"});
}

TEST(SemaOverload, NoCandidateFitsIsC1115) {
  const char* overloads =
      "struct S { float a; };\n"
      "float4 m(float2 v) { return v.xyxy; }\n"
      "float4 m(float3 v) { return v.xyzx; }\n";
  Checked c(calling(overloads, "m(s)", "  S s;\n  s.a = 1;\n"));
  EXPECT_EQ(c.codes(), Codes{"C1115"});
  EXPECT_EQ(c.diagnostic("C1115")->severity, Severity::Error);
}

TEST(SemaOverload, ArgumentCountChoosesBetweenOverloads) {
  const char* overloads = "float4 n(float a) { return a; }\nfloat4 n(float a, float b) { return a * b; }\n";
  Checked one(calling(overloads, "n(p.x)"));
  EXPECT_EQ(one.called("r"), "n(float)");
  Checked two(calling(overloads, "n(p.x, p.y)"));
  EXPECT_EQ(two.called("r"), "n(float, float)");
  Checked three(calling(overloads, "n(p.x, p.y, p.z)"));
  EXPECT_EQ(three.codes(), Codes{"C1115"});
}

TEST(SemaOverload, OneFunctionWithTheWrongArgumentCountNamesTheCount) {
  // Without overloads cgc says which way the count is wrong (C1103, C1104).
  const char* one = "float4 q(float a, float b) { return a * b; }\n";
  Checked few(calling(one, "q(p.x)"));
  EXPECT_EQ(few.codes(), Codes{"C1103"});
  Checked many(calling(one, "q(p.x, p.y, p.z)"));
  EXPECT_EQ(many.codes(), Codes{"C1104"});
}

}  // namespace
}  // namespace cgvk::test
