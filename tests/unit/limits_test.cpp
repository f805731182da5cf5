// The compiler's named limits through cgvk::compile (issue 9, docs/robustness.md):
// each hostile input ends with an error diagnostic naming the limit (C0108),
// or with a valid module, never with a crash, a stack overflow or an
// internal error. The preprocessor's own limits have their unit tests in
// preprocess_limits_test.cpp; these go through the whole pipeline.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "cgvk/compiler.h"

namespace cgvk {
namespace {

std::string repeat(const std::string& s, size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

struct Compiled {
  CompileResult r;
  std::vector<std::string> errors;  // codes of the error diagnostics
  std::string text;                 // every diagnostic, rendered as cgc does

  bool has(const std::string& code) const {
    for (const std::string& c : errors)
      if (c == code) return true;
    return false;
  }
};

Compiled compileMain(const std::string& source, Stage stage = Stage::Vertex) {
  CompileOptions o;
  o.entry = "main";
  o.stage = stage;
  Compiled c{compile(source, "limits.cg", o), {}, {}};
  for (const Diagnostic& d : c.r.diagnostics) {
    EXPECT_FALSE(d.internal) << d.message;
    if (d.severity == Severity::Error) c.errors.push_back(d.code);
  }
  c.text = renderDiagnostics(c.r.diagnostics, DiagnosticFormat::Cgc);
  return c;
}

// The program must fail with C0108 and a message containing `message`.
void expectLimit(const Compiled& c, const std::string& message) {
  EXPECT_FALSE(c.r.ok());
  EXPECT_TRUE(c.r.spirv.empty());
  EXPECT_TRUE(c.has("C0108")) << c.text;
  EXPECT_NE(c.text.find(message), std::string::npos) << c.text;
}

void expectOk(const Compiled& c) { EXPECT_TRUE(c.r.ok()) << c.text; }

const std::string kHead = "float4 main(float4 p : POSITION) : POSITION\n{\n";
const std::string kTail = "\n}\n";

// ---- Nesting (parser: kMaxNestingDepth = 256)

TEST(Limits, TwoHundredThousandParenthesesEndInTheNestingLimit) {
  expectLimit(compileMain(kHead + "return p * " + repeat("(", 200000) + "1" + repeat(")", 200000) + ";" + kTail),
              "nesting is deeper than the limit of 256 levels");
}

// The limit counts the parser's rules, not the source's brackets: a
// parenthesis is some three levels (assignment, unary, the parenthesis), a
// block two (statement, block).
TEST(Limits, ParenthesesBelowTheNestingLimitCompile) {
  expectOk(compileMain(kHead + "return p * " + repeat("(", 60) + "1" + repeat(")", 60) + ";" + kTail));
  expectLimit(compileMain(kHead + "return p * " + repeat("(", 200) + "1" + repeat(")", 200) + ";" + kTail), "nesting");
}

TEST(Limits, HundredThousandBlocksEndInTheNestingLimit) {
  expectLimit(compileMain(kHead + repeat("{", 100000) + repeat("}", 100000) + "return p;" + kTail),
              "nesting is deeper than the limit of 256 levels");
}

TEST(Limits, BlocksBelowTheNestingLimitCompile) {
  expectOk(compileMain(kHead + repeat("{", 100) + "p.x += 1;" + repeat("}", 100) + "return p;" + kTail));
  expectLimit(compileMain(kHead + repeat("{", 200) + "p.x += 1;" + repeat("}", 200) + "return p;" + kTail), "nesting");
}

TEST(Limits, DeepStatementsEndInTheNestingLimit) {
  expectLimit(compileMain(kHead + repeat("if (p.x > 0) ", 100000) + "p.x = 0;\nreturn p;" + kTail), "nesting");
  expectLimit(compileMain(kHead + repeat("while (p.x > 0) ", 100000) + "p.x -= 1;\nreturn p;" + kTail), "nesting");
  expectLimit(compileMain(kHead + repeat("for (;;) ", 100000) + "break;\nreturn p;" + kTail), "nesting");
  expectLimit(compileMain(kHead + repeat("do ", 100000) + "p.x -= 1;" + repeat(" while (p.x > 0);", 100000) +
                          "\nreturn p;" + kTail),
              "nesting");
}

TEST(Limits, DeepUnaryOperatorsEndInTheNestingLimit) {
  expectLimit(compileMain(kHead + "return p * " + repeat("-", 200000) + "1;" + kTail), "nesting");
  expectLimit(compileMain(kHead + "return p * " + repeat("!", 200000) + "true;" + kTail), "nesting");
  expectLimit(compileMain(kHead + "return p * " + repeat("(float)", 200000) + "1;" + kTail), "nesting");
  expectLimit(compileMain(kHead + "float x = 1; return p * " + repeat("++", 200000) + "x;" + kTail), "nesting");
}

TEST(Limits, DeepRightAssociativeOperatorsEndInTheNestingLimit) {
  expectLimit(compileMain(kHead + "float x; return p * (" + repeat("x = ", 100000) + "1);" + kTail), "nesting");
  expectLimit(compileMain(kHead + "return p * (" + repeat("p.x > 0 ? 1 : ", 50000) + "2);" + kTail), "nesting");
}

TEST(Limits, DeepCallsIndexingAndConstructorsEndInTheNestingLimit) {
  expectLimit(compileMain(kHead + "return " + repeat("abs(", 200000) + "p" + repeat(")", 200000) + ";" + kTail),
              "nesting");
  expectLimit(compileMain(kHead + "return " + repeat("float4(", 200000) + "p" + repeat(")", 200000) + ";" + kTail),
              "nesting");
  expectLimit(compileMain(kHead + "float a[2] = {0, 1};\nreturn p * a[" + repeat("a[", 200000) + "0" +
                          repeat("]", 200001) + ";" + kTail),
              "nesting");
  expectLimit(compileMain(kHead + "float a[2] = " + repeat("{", 200000) + "0" + repeat("}", 200000) + ";\nreturn p;" +
                          kTail),
              "nesting");
}

TEST(Limits, LongOperatorChainsEndInTheNestingLimit) {
  // A left-associative chain is a tree as deep as it is long: every later phase
  // walks it recursively, so it counts as nesting too.
  expectLimit(compileMain(kHead + "return p * (1" + repeat(" + 1", 200000) + ");" + kTail), "nesting");
  expectLimit(compileMain(kHead + "return p * (1" + repeat(" * 1", 200000) + ");" + kTail), "nesting");
  expectLimit(compileMain(kHead + "return p" + repeat(".xyzw", 200000) + ";" + kTail), "nesting");
}

TEST(Limits, OperatorChainsBelowTheNestingLimitCompile) {
  expectOk(compileMain(kHead + "return p * (1" + repeat(" + 1", 200) + ");" + kTail));
}

TEST(Limits, DeepStructsEndInTheNestingLimit) {
  expectLimit(compileMain(repeat("struct S { ", 100000) + "float x;" + repeat(" } s;", 100000) + "\n" + kHead +
                          "return p;" + kTail),
              "nesting");
}

// ---- The preprocessor's limits, seen through compile()

TEST(Limits, MacroDoublingFortyTimesEndsInTheExpansionLimit) {
  std::string src = "#define a0 x\n";
  for (int i = 1; i <= 40; ++i)
    src += "#define a" + std::to_string(i) + " a" + std::to_string(i - 1) + " a" + std::to_string(i - 1) + "\n";
  expectLimit(compileMain(src + kHead + "a40" + kTail), "macro expansion produced more than");
}

TEST(Limits, RecursiveMacrosEndInTheMacroDepthLimit) {
  std::string src;
  for (int i = 0; i < 1000; ++i) src += "#define m" + std::to_string(i) + " m" + std::to_string(i + 1) + "\n";
  expectLimit(compileMain(src + kHead + "return m0;" + kTail), "macro expansions nested more than");
}

// ---- Source size (compile.cpp: kMaxSourceBytes = 64 MiB)

TEST(Limits, SourcesOverTheSizeLimitAreRefused) {
  expectLimit(compileMain(std::string((64u << 20) + 1, ' ')), "source file is larger than the limit of 64 MiB");
}

TEST(Limits, TwentyMebibytesOfCommentCompile) {
  expectOk(compileMain("/*" + std::string(20u << 20, '*') + "*/\n" + kHead + "return p;" + kTail));
  expectOk(compileMain(repeat("// a comment line of some length, repeated\n", (20u << 20) / 43) + kHead + "return p;" +
                       kTail));
}

TEST(Limits, TwentyMebibytesOfBlankLinesCompile) {
  expectOk(compileMain(std::string(20u << 20, '\n') + kHead + "return p;" + kTail));
}

TEST(Limits, TwentyMebibytesOfStatementsEndInTheTokenLimit) {
  expectLimit(compileMain(kHead + repeat("p.x += 1;\n", (20u << 20) / 10) + "return p;" + kTail), "tokens");
  // The lexer stops at 4M tokens (kMaxFileTokens); the preprocessor's output
  // limit, lower, is met first.
  expectLimit(compileMain(std::string(20u << 20, ';')), "tokens");
}

TEST(Limits, TwentyMebibytesOfDeclarationsEndInALimit) {
  // 1.2 million uniforms fit under the token limit: the uniform limit stops them.
  std::string src;
  for (size_t i = 0; src.size() < (20u << 20); ++i) src += "uniform float u" + std::to_string(i) + ";\n";
  Compiled c = compileMain(src + kHead + "return p * u0;" + kTail);
  EXPECT_TRUE(c.has("C0108")) << c.text.substr(0, 2000);
}

TEST(Limits, TwentyMebibytesOfFunctionsEndInALimit) {
  std::string src;
  for (size_t i = 0; src.size() < (20u << 20); ++i) src += "float f" + std::to_string(i) + "(float x){return x;}\n";
  Compiled c = compileMain(src + kHead + "return p * f0(1);" + kTail);
  EXPECT_TRUE(c.has("C0108")) << c.text.substr(0, 2000);
}

TEST(Limits, TwentyMebibytesInOneNumberOrStringEndInAnError) {
  Compiled number = compileMain(kHead + "return p * " + std::string(20u << 20, '1') + ";" + kTail);
  EXPECT_FALSE(number.r.ok());
  EXPECT_FALSE(number.errors.empty());
  Compiled str = compileMain("#pragma message \"" + std::string(20u << 20, 'a') + "\"\n" + kHead + "return p;" + kTail);
  EXPECT_FALSE(str.has("CV900")) << str.text.substr(0, 2000);
}

// ---- Identifier length (parser: kMaxIdentifierLength = 1024)

TEST(Limits, LongIdentifiersAreRefused) {
  std::string name(1025, 'n');
  expectLimit(compileMain(kHead + "float " + name + " = 1;\nreturn p * " + name + ";" + kTail),
              "identifier is longer than the limit of 1024 characters");
  std::string huge(20u << 20, 'n');
  expectLimit(compileMain(kHead + "float " + huge + " = 1;\nreturn p;" + kTail), "identifier is longer");
}

TEST(Limits, IdentifiersUpToTheLimitCompile) {
  std::string name(1024, 'n');
  expectOk(compileMain("uniform float " + name + ";\n" + kHead + "return p * " + name + ";" + kTail));
}

TEST(Limits, PastedIdentifiersOverTheLimitAreRefused) {
  // ## doubles a name at each of 11 levels: 2048 characters, made by the
  // preprocessor, which lexes every pasted token again.
  std::string src = "#define CAT(a, b) a ## b\n#define D(a) CAT(a, a)\n";
  Compiled c = compileMain(src + kHead + "float " + repeat("D(", 11) + "n" + repeat(")", 11) + " = 1;\nreturn p;" + kTail);
  EXPECT_FALSE(c.r.ok());
  EXPECT_FALSE(c.errors.empty()) << c.text;
  Compiled ok = compileMain(src + kHead + "float " + repeat("D(", 9) + "n" + repeat(")", 9) + " = 1;\nreturn p;" + kTail);
  EXPECT_TRUE(ok.r.ok()) << ok.text;
}

// ---- Arrays (sema: kMaxArrayElements = 65536, kMaxTypeBytes)

TEST(Limits, ArraysOverTheElementLimitAreRefused) {
  expectLimit(compileMain("uniform float a[65537];\n" + kHead + "return p * a[0];" + kTail),
              "array size 65537 exceeds the limit of 65536 elements");
  expectLimit(compileMain(kHead + "float a[4294967297];\nreturn p;" + kTail), "exceeds the limit");
}

TEST(Limits, NestedArraysOverTheSizeLimitAreRefused) {
  // Each size is under the element limit, their product is 2^32 elements.
  expectLimit(compileMain("uniform float4 a[65536][65536];\n" + kHead + "return p * a[0][0];" + kTail), "limit");
  expectLimit(compileMain(kHead + "float4 a[65536][65536][65536];\nreturn p * a[0][0][0];" + kTail), "limit");
  expectLimit(compileMain("struct S { float4 x[65536]; };\nuniform S s[65536];\n" + kHead + "return p * s[0].x[0];" +
                          kTail),
              "limit");
}

TEST(Limits, HugeLocalArraysAreRefused) {
  expectLimit(compileMain("struct S { float4x4 m[65536]; };\n" + kHead + "S s[65536];\nreturn mul(s[1].m[2], p);" + kTail),
              "limit");
}

// ---- Parameters, uniforms and varyings per stage (sema)

TEST(Limits, FunctionsWithTooManyParametersAreRefused) {
  std::string params, args;
  for (int i = 0; i < 256; ++i) {
    params += std::string(i ? ", " : "") + "float a" + std::to_string(i);
    args += std::string(i ? ", " : "") + "1";
  }
  expectLimit(compileMain("float f(" + params + ") { return a0; }\n" + kHead + "return p * f(" + args + ");" + kTail),
              "parameters, more than the limit of 255");
}

TEST(Limits, FunctionsWithManyParametersBelowTheLimitCompile) {
  std::string params, args;
  for (int i = 0; i < 255; ++i) {
    params += std::string(i ? ", " : "") + "float a" + std::to_string(i);
    args += std::string(i ? ", " : "") + "1";
  }
  expectOk(compileMain("float f(" + params + ") { return a254; }\n" + kHead + "return p * f(" + args + ");" + kTail));
}

TEST(Limits, EntryPointsWithTooManyUniformsAreRefused) {
  std::string src;
  for (int i = 0; i < 20000; ++i) src += "uniform float u" + std::to_string(i) + ";\n";
  expectLimit(compileMain(src + kHead + "return p * u19999;" + kTail), "uniform");
}

TEST(Limits, UniformBlocksOverTheSizeLimitAreRefused) {
  // Vulkan guarantees 16 KiB of uniform buffer; lavapipe and desktop drivers give 64 KiB.
  expectLimit(compileMain("uniform float4 a[4097];\n" + kHead + "return p * a[0];" + kTail), "uniform");
}

TEST(Limits, UniformBlocksAtTheSizeLimitCompile) {
  expectOk(compileMain("uniform float4 a[4096];\n" + kHead + "return p * a[4095];" + kTail));
}

TEST(Limits, ArrayVaryingsPastTheLastLocationAreRefused) {
  Compiled c = compileMain("float4 main(float4 p : POSITION, float4 t[100000] : TEXCOORD0) : POSITION { return p; }\n");
  EXPECT_FALSE(c.r.ok());
  EXPECT_FALSE(c.errors.empty()) << c.text;
}

TEST(Limits, StructsWithTooManyFieldsAreRefused) {
  std::string fields;
  for (int i = 0; i < 20000; ++i) fields += "float f" + std::to_string(i) + ";";
  expectLimit(compileMain("struct S {" + fields + "};\nuniform S s;\n" + kHead + "return p * s.f0;" + kTail), "limit");
}

// ---- Random bytes

TEST(Limits, OneMebibyteOfRandomBytesEndsInAnError) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    std::mt19937 gen(seed);
    std::string bytes(1u << 20, '\0');
    for (char& c : bytes) c = static_cast<char>(gen() & 0xFF);
    Compiled c = compileMain(bytes);
    EXPECT_FALSE(c.r.ok());
    EXPECT_FALSE(c.errors.empty());
  }
}

TEST(Limits, OneMebibyteOfRandomTokensEndsInAnError) {
  static const char* const kWords[] = {"float4", "(", ")", "{", "}", "[", "]", ";", ",", "x", "1", "+", "=", "if",
                                       "return", "struct", "#define", "\n", "uniform", ":", "POSITION", "?", "."};
  std::mt19937 gen(7);
  std::string text;
  while (text.size() < (1u << 20)) {
    text += kWords[gen() % (sizeof kWords / sizeof *kWords)];
    text += ' ';
  }
  Compiled c = compileMain(text);
  EXPECT_FALSE(c.r.ok());
  EXPECT_FALSE(c.errors.empty());
}

}  // namespace
}  // namespace cgvk
