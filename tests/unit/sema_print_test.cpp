// The checked tree as printAst prints it with sema's types (style habit 7:
// every tree has a printer, and a golden test reads it). The golden was
// checked line by line against the source: every node's line:column is where
// its token starts (a binary expression's is its operator's), the literals'
// kinds are Cg's (an unsuffixed 1 is an int), and the Convert nodes are the
// conversions the Cg 3.1 specification calls for: the uniform float s
// smeared to float4, twice's int result smeared to float4, 0 to float3, and
// p truncated to float2 (which warns C7011).
#include <gtest/gtest.h>

#include "sema_harness.h"

namespace cgvk::test {
namespace {

const char* const kSource =
    "int twice(int n) { return n * 2; }\n"
    "float4 main(float4 p : POSITION, uniform float s) : POSITION {\n"
    "  float3 v = 0;\n"
    "  float2 t = p;\n"
    "  return p * s + twice(1) + float4(v, t.x);\n"
    "}\n";

const char* const kGolden = R"(Function twice : int <1:5>
  Param n : int <1:15>
  Block <1:18>
    Return <1:20>
      Binary '*' : int <1:29>
        Name n : int <1:27>
        IntLit 2 : int <1:31>
Function main : float4 semantic POSITION <2:8>
  Param p : float4 semantic POSITION <2:20>
  Param s : uniform float <2:48>
  Block <2:62>
    Decl <3:3>
      Var v : float3 <3:10>
        Convert : float3 <3:14>
          IntLit 0 : int <3:14>
    Decl <4:3>
      Var t : float2 <4:10>
        Convert : float2 <4:14>
          Name p : float4 <4:14>
    Return <5:3>
      Binary '+' : float4 <5:27>
        Binary '+' : float4 <5:16>
          Binary '*' : float4 <5:12>
            Name p : float4 <5:10>
            Convert : float4 <5:14>
              Name s : float <5:14>
          Convert : float4 <5:18>
            Call twice : int <5:18>
              IntLit 1 : int <5:24>
        Call float4 : float4 <5:29>
          Name v : float3 <5:36>
          Member x : float <5:41>
            Name t : float2 <5:39>
)";

TEST(SemaPrint, CheckedTreeWithTypesAndConversions) {
  Checked c(kSource);
  EXPECT_EQ(c.codes(), std::vector<std::string>{"C7011"});
  EXPECT_EQ(c.printed(), kGolden);
}

}  // namespace
}  // namespace cgvk::test
