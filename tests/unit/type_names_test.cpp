// Cg's built-in type names (grammar/types.def, compiler/lex/type_names.h),
// checked against the Cg 3.1 specification's "Built-in types": a base of
// float, half, fixed, int, bool (and uint, double) with a size 1..4 is a
// vector, with RxC a matrix of R rows and C columns; samplers by dimension.
#include <gtest/gtest.h>

#include "cgvk/reflection.h"
#include "lex/token.h"
#include "lex/type_names.h"

namespace cgvk {
namespace {

TEST(TypeNames, NumericShapes) {
  auto t = builtinTypeName("float4x3");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->kind, BuiltinTypeName::Kind::Matrix);
  EXPECT_EQ(t->rows, 4u);
  EXPECT_EQ(t->cols, 3u);
  t = builtinTypeName("half1");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->kind, BuiltinTypeName::Kind::Vector);
  EXPECT_EQ(t->scalar, ScalarKind::Half);
  EXPECT_EQ(t->cols, 1u);
  t = builtinTypeName("uint");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->kind, BuiltinTypeName::Kind::Scalar);
  EXPECT_EQ(t->scalar, ScalarKind::UInt);
  t = builtinTypeName("double2");  // doubles lower to float in these profiles
  ASSERT_TRUE(t);
  EXPECT_EQ(t->scalar, ScalarKind::Float);
  EXPECT_EQ(t->cols, 2u);
}

TEST(TypeNames, NamesThatAreNoBuiltinType) {
  for (const char* name : {"float5", "float0", "float4x5", "float4x", "floatx4", "Float", "vec3", "sampler4D",
                           "integer", "", "float44"})
    EXPECT_FALSE(builtinTypeName(name)) << name;
}

TEST(TypeNames, SamplersVoidAndString) {
  auto t = builtinTypeName("samplerCUBE");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->kind, BuiltinTypeName::Kind::Sampler);
  EXPECT_EQ(t->dim, SamplerDim::Cube);
  t = builtinTypeName("sampler");  // a plain sampler is two-dimensional
  ASSERT_TRUE(t);
  EXPECT_EQ(t->dim, SamplerDim::Dim2D);
  EXPECT_EQ(samplerTypeName(SamplerDim::Dim2D), "sampler2D");
  EXPECT_EQ(samplerTypeName(SamplerDim::Rect), "samplerRECT");
  EXPECT_EQ(builtinTypeName("void")->kind, BuiltinTypeName::Kind::Void);
  EXPECT_EQ(builtinTypeName("string")->kind, BuiltinTypeName::Kind::String);
  EXPECT_EQ(scalarBaseName(ScalarKind::UInt), "uint");
  EXPECT_EQ(scalarBaseName(ScalarKind::Float), "float");
}

TEST(TypeNames, GlslSpellings) {
  EXPECT_EQ(glslTypeName("vec3"), "float3");
  EXPECT_EQ(glslTypeName("ivec2"), "int2");
  EXPECT_EQ(glslTypeName("bvec4"), "bool4");
  EXPECT_EQ(glslTypeName("mat4"), "float4x4");
  EXPECT_EQ(glslTypeName("mat2x3"), "float2x3");
  EXPECT_EQ(glslTypeName("vec1"), "");  // GLSL's vectors have 2 to 4 components
  EXPECT_EQ(glslTypeName("mat5"), "");
  EXPECT_EQ(glslTypeName("float3"), "");
}

TEST(TypeNames, ValueTypesForTheRuntime) {
  ValueType v;
  ASSERT_TRUE(parseValueType("int2x3", &v));
  EXPECT_TRUE(v.matrix);
  EXPECT_EQ(v.rows, 2u);
  EXPECT_EQ(v.columns, 3u);
  EXPECT_EQ(v.scalar, ScalarKind::Int);
  EXPECT_EQ(v.name, "int2x3");
  EXPECT_FALSE(parseValueType("sampler2D", &v));
  EXPECT_FALSE(parseValueType("Light", &v));
}

// C99 6.5.5-6.5.14, as the Cg specification's operator table orders them.
TEST(Precedence, BinaryOperatorsLoosestFirst) {
  EXPECT_LT(binaryPrecedence(Tok::PipePipe), binaryPrecedence(Tok::AmpAmp));
  EXPECT_LT(binaryPrecedence(Tok::AmpAmp), binaryPrecedence(Tok::Pipe));
  EXPECT_LT(binaryPrecedence(Tok::Pipe), binaryPrecedence(Tok::Caret));
  EXPECT_LT(binaryPrecedence(Tok::Caret), binaryPrecedence(Tok::Amp));
  EXPECT_LT(binaryPrecedence(Tok::Amp), binaryPrecedence(Tok::EqualEqual));
  EXPECT_EQ(binaryPrecedence(Tok::EqualEqual), binaryPrecedence(Tok::NotEqual));
  EXPECT_LT(binaryPrecedence(Tok::NotEqual), binaryPrecedence(Tok::Less));
  EXPECT_EQ(binaryPrecedence(Tok::Less), binaryPrecedence(Tok::GreaterEqual));
  EXPECT_LT(binaryPrecedence(Tok::Less), binaryPrecedence(Tok::Shl));
  EXPECT_LT(binaryPrecedence(Tok::Shr), binaryPrecedence(Tok::Plus));
  EXPECT_LT(binaryPrecedence(Tok::Minus), binaryPrecedence(Tok::Star));
  EXPECT_EQ(binaryPrecedence(Tok::Star), binaryPrecedence(Tok::Percent));
  EXPECT_EQ(binaryPrecedence(Tok::Assign), 0);  // assignment and ?: are not climbed
  EXPECT_EQ(binaryPrecedence(Tok::Question), 0);
  EXPECT_EQ(binaryPrecedence(Tok::Comma), 0);
}

}  // namespace
}  // namespace cgvk
