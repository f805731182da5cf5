// Sema's implicit conversions, through check() and the tree it leaves: the
// Convert nodes it puts in and the diagnostics it gives. The rules are the
// Cg 3.1 specification's ("Type conversions"; summed up in
// ../shared/docs/cg-facts.md, "Language rules"): scalars smear to vectors,
// vectors truncate with a warning (cgc's C7011), numeric scalar kinds convert
// into each other, and a mixed expression takes the more precise kind.
#include <gtest/gtest.h>

#include "sema_harness.h"

namespace cgvk::test {
namespace {

// A vertex program whose body is `body`; it returns `result` as its position.
std::string program(const std::string& body, const std::string& result = "p") {
  return "float4 main(float4 p : POSITION) : POSITION {\n" + body + "\n  return " + result + ";\n}\n";
}

using Codes = std::vector<std::string>;

TEST(SemaConversion, ScalarSmearsToAVectorThroughOneConvert) {
  // cg-facts: "Scalars smear to vectors (`float3 p = 0;`)". The literal 0 is an
  // int (Cg 3.1, "Literals"): one Convert takes it to float3, kind and shape at once.
  Checked c(program("  float3 v = 0;", "float4(v, 1)"));
  EXPECT_EQ(c.codes(), Codes{});
  EXPECT_EQ(c.typeOf("v"), "float3");
  EXPECT_EQ(shape(c.init("v")), "Convert float3 (IntLit int)");
}

TEST(SemaConversion, FloatLiteralSmearsWithoutChangingKind) {
  Checked c(program("  float4 v = 0.5;", "v"));
  EXPECT_EQ(c.codes(), Codes{});
  EXPECT_EQ(shape(c.init("v")), "Convert float4 (FloatLit float)");
}

TEST(SemaConversion, VectorTruncationWarnsC7011) {
  // Cg 3.1: a vector converts to a shorter one implicitly, dropping its last
  // components; cgc warns "implicit cast" (C7011, cg-facts "cgc conventions").
  Checked c(program("  float2 t = p;", "float4(t, 0, 1)"));
  EXPECT_EQ(c.codes(), Codes{"C7011"});
  EXPECT_EQ(c.diagnostic("C7011")->severity, Severity::Warning);
  EXPECT_EQ(shape(c.init("t")), "Convert float2 (Name float4)");
}

TEST(SemaConversion, VectorToScalarTruncatesToo) {
  Checked c(program("  float s = p;", "p * s"));
  EXPECT_EQ(c.codes(), Codes{"C7011"});
  EXPECT_EQ(shape(c.init("s")), "Convert float (Name float4)");
}

TEST(SemaConversion, NoWiderVectorFromANarrowerOne) {
  // Only scalars smear: a float2 does not grow into a float4 (C1020).
  Checked c(program("  float2 t = p.xy;\n  float4 w = t;", "w"));
  EXPECT_EQ(c.codes(), Codes{"C1020"});
}

TEST(SemaConversion, IntToFloatIsSilent) {
  Checked c(program("  int i = 3;\n  float f = i;", "p * f"));
  EXPECT_EQ(c.codes(), Codes{});
  EXPECT_EQ(c.typeOf("i"), "int");
  EXPECT_EQ(shape(c.init("f")), "Convert float (Name int)");
}

TEST(SemaConversion, FloatToIntConvertsWithCgvksNarrowingWarning) {
  // Cg allows it implicitly; cgvk adds C7012 (docs/diagnostics.md) where a
  // value other than a whole-number constant loses its fraction.
  Checked c(program("  float f = p.x;\n  int i = f;", "p * i"));
  EXPECT_EQ(c.codes(), Codes{"C7012"});
  EXPECT_EQ(shape(c.init("i")), "Convert int (Name float)");
  Checked whole(program("  int i = 2.0;", "p * i"));
  EXPECT_EQ(whole.codes(), Codes{});
  EXPECT_EQ(shape(whole.init("i")), "Convert int (FloatLit float)");
}

TEST(SemaConversion, BoolsConvertToAndFromNumbers) {
  // Cg 3.1, "Type conversions": bool converts to a numeric type (false 0,
  // true 1) and a number to bool (non-zero is true).
  Checked c(program("  float f = true;\n  bool b = p.x;", "b ? p * f : p"));
  EXPECT_EQ(c.codes(), Codes{});
  EXPECT_EQ(shape(c.init("f")), "Convert float (BoolLit bool)");
  EXPECT_EQ(shape(c.init("b")), "Convert bool (Member float)");
}

TEST(SemaConversion, ConditionMustBeAScalar) {
  // A scalar of any kind is a condition (converted to bool); a vector is not (C1024).
  Checked scalar(program("  float x = p.x;\n  if (x) x = 2;", "p * x"));
  EXPECT_EQ(scalar.codes(), Codes{});
  Checked vector(program("  if (p.xy) p = 0;"));
  EXPECT_EQ(vector.codes(), Codes{"C1024"});
}

TEST(SemaConversion, MixedScalarKindsTakeTheMorePreciseOne) {
  // int + float is float, and the int operand is what converts.
  Checked c(program("  int i = 2;\n  float f = p.x;\n  float r = i + f;", "p * r"));
  EXPECT_EQ(c.codes(), Codes{});
  const Expr* sum = c.init("r");
  ASSERT_NE(sum, nullptr);
  EXPECT_EQ(shape(sum), "Binary float");
  EXPECT_EQ(shape(sum->operands[0].get()), "Convert float (Name int)");
  EXPECT_EQ(shape(sum->operands[1].get()), "Name float");
}

TEST(SemaConversion, ScalarOperandSmearsToTheVectorsShape) {
  Checked c(program("  float4 r = p * 2;", "r"));
  EXPECT_EQ(c.codes(), Codes{});
  const Expr* product = c.init("r");
  ASSERT_NE(product, nullptr);
  EXPECT_EQ(shape(product), "Binary float4");
  EXPECT_EQ(shape(product->operands[1].get()), "Convert float4 (IntLit int)");
}

TEST(SemaConversion, VectorsOfTwoSizesMeetAtTheShorterWithAWarning) {
  // Cg 3.1: the longer operand truncates to the shorter, with cgc's C7011.
  Checked c(program("  float2 r = p + p.xy;", "float4(r, 0, 1)"));
  EXPECT_EQ(c.codes(), Codes{"C7011"});
  EXPECT_EQ(shape(c.init("r")), "Binary float2");
}

TEST(SemaConversion, MatrixToVectorAndStructToNumberAreIncompatible) {
  Checked matrix(program("  float3x3 m = float3x3(1, 0, 0, 0, 1, 0, 0, 0, 1);\n  float3 v = m;", "float4(v, 1)"));
  EXPECT_EQ(matrix.codes(), Codes{"C1020"});
  Checked record("struct S { float a; };\nfloat4 main(float4 p : POSITION) : POSITION {\n"
                 "  S s;\n  s.a = 1;\n  float f = s;\n  return p * f;\n}\n");
  EXPECT_EQ(record.codes(), Codes{"C1020"});
}

TEST(SemaConversion, ArgumentsConvertToTheParameterTypes) {
  // A call converts each argument as an initialization would (Cg 3.1, "Functions").
  Checked c("float half_of(float3 v) { return v.x * 0.5; }\n"
            "float4 main(float4 p : POSITION) : POSITION {\n  float h = half_of(2);\n  return p * h;\n}\n");
  EXPECT_EQ(c.codes(), Codes{});
  const Expr* call = c.init("h");
  ASSERT_NE(call, nullptr);
  ASSERT_EQ(call->kind, ExprKind::Call);
  EXPECT_EQ(shape(call->operands[0].get()), "Convert float3 (IntLit int)");
}

}  // namespace
}  // namespace cgvk::test
