// Conditional inclusion (C99 6.10.1) and #if's integer constant expressions.
#include "preprocess_test.h"

namespace cgvk {
namespace {

using test::Prep;

// The value of `#if expr`, or -1 when it gave a diagnostic.
int ifValue(const std::string& expr) {
  Prep r;
  r.text("#define ONE 1\n#define F(x) (x)\n#if " + expr + "\nyes\n#else\nno\n#endif\n");
  if (!r.clean()) return -1;
  return r.spelled() == "yes" ? 1 : 0;
}

TEST(PreprocessCond, IfdefIfndefElseEndif) {
  Prep r;
  r.text(
      "#define A\n#ifdef A\na\n#else\nnot_a\n#endif\n"
      "#ifndef A\nnot_a2\n#else\na2\n#endif\n"
      "#ifdef B\nb\n#endif\n#ifndef B\nnot_b\n#endif\n");
  EXPECT_EQ(r.spelled(), "a a2 not_b");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessCond, ElifChainTakesTheFirstTrueGroup) {
  Prep r;
  r.text("#define V 2\n#if V == 1\none\n#elif V == 2\ntwo\n#elif V >= 2\nlater\n#else\nother\n#endif\n");
  EXPECT_EQ(r.spelled(), "two");
  Prep none;
  none.text("#if 0\na\n#elif 0\nb\n#else\nc\n#endif\n");
  EXPECT_EQ(none.spelled(), "c");
}

TEST(PreprocessCond, NestedGroupsInsideSkippedOnes) {
  Prep r;
  r.text(
      "#if 0\n#if 1\nhidden\n#else\nhidden2\n#endif\n#ifdef X\n#elif 1\n#endif\n#else\nshown\n"
      "#if 1\ninner\n#endif\n#endif\n");
  EXPECT_EQ(r.spelled(), "shown inner");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessCond, SkippedGroupsAreOnlyScannedForDirectives) {
  // C99 6.10.1p6: no errors for what only looks like code in a skipped group:
  // stray quotes, invalid characters, unknown directives, bad #elif expressions
  // after a taken group, #error.
  Prep r;
  r.text(
      "#if 0\nit's @ \"unterminated\n#foo bar\n#error not me\n#line x\n#endif\n"
      "#if 1\nkept\n#elif 1/0\n#elif garbage (\n#endif\n");
  EXPECT_TRUE(r.clean()) << r.message();
  EXPECT_EQ(r.spelled(), "kept");
}

TEST(PreprocessCond, LexerErrorsInActiveCodeAreStillReported) {
  Prep r;
  r.text("#if 1\na @ b\n#endif\n");
  EXPECT_EQ(r.codes(), std::vector<std::string>{"C0003"});
  EXPECT_EQ(r.diags.all()[0].location.line, 2u);
  // An unterminated comment ends the file even in a skipped group.
  Prep c;
  c.text("#if 0\n/* never closed\n");
  EXPECT_EQ(c.codes(), (std::vector<std::string>{"C0001", "C0103"}));
}

TEST(PreprocessCond, DefinedInBothForms) {
  Prep r;
  r.text(
      "#define A 0\n#if defined A && defined(A) && !defined B && !defined ( B )\nyes\n#endif\n"
      "#define D defined(A)\n#if D\nthrough_macro\n#endif\n");
  EXPECT_EQ(r.spelled(), "yes through_macro");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessCond, DefinedWithoutANameIsC0100) {
  Prep r;
  r.text("#if defined\nx\n#endif\n#if defined(A\ny\n#endif\n#if defined(+)\nz\n#endif\n");
  EXPECT_EQ(r.codes(), (std::vector<std::string>{"C0100", "C0100", "C0100"}));
  EXPECT_EQ(r.message(), "'defined' needs a macro name");
  EXPECT_EQ(r.diags.all()[1].message, "expected ')' after the name in 'defined('");
  EXPECT_EQ(r.spelled(), "");
}

TEST(PreprocessCond, OperatorsAndPrecedence) {
  EXPECT_EQ(ifValue("1 + 2 * 3 == 7"), 1);
  EXPECT_EQ(ifValue("(1 + 2) * 3 == 9"), 1);
  EXPECT_EQ(ifValue("10 - 2 - 3 == 5"), 1);  // left associative
  EXPECT_EQ(ifValue("7 / 2 == 3 && 7 % 3 == 1 && -7 / 2 == -3 && -7 % 2 == -1"), 1);
  EXPECT_EQ(ifValue("(1 << 4) == 16 && (256 >> 4) == 16 && (-16 >> 2) == -4"), 1);
  EXPECT_EQ(ifValue("(6 & 3) == 2 && (6 | 3) == 7 && (6 ^ 3) == 5 && ~0 == -1"), 1);
  EXPECT_EQ(ifValue("1 | 2 ^ 3 & 4"), 1);  // 1 | (2 ^ (3 & 4)) = 3
  EXPECT_EQ(ifValue("(1 | 2 ^ 3 & 4) == 3"), 1);
  EXPECT_EQ(ifValue("1 < 2 == 1 && 2 <= 2 && 3 > 2 && 2 >= 3 == 0 && 1 != 2"), 1);
  EXPECT_EQ(ifValue("!0 && !!5 == 1 && -(-3) == 3 && +4 == 4"), 1);
  EXPECT_EQ(ifValue("0 || 0"), 0);
  EXPECT_EQ(ifValue("1 ? 2 : 0 ? 3 : 4"), 1);
  EXPECT_EQ(ifValue("(0 ? 1 : 0 ? 3 : 4) == 4"), 1);  // ?: groups to the right
  EXPECT_EQ(ifValue("(1, 0)"), 0);
  EXPECT_EQ(ifValue("F(ONE) + F(2) == 3"), 1);
}

TEST(PreprocessCond, LiteralsAndUnsignedArithmetic) {
  EXPECT_EQ(ifValue("0x10 == 16 && 010 == 8 && 0XfF == 255 && 10u == 10 && 5L == 5 && 7ull == 7"), 1);
  // C99 6.10.1p4: intmax_t and uintmax_t with the usual arithmetic conversions.
  EXPECT_EQ(ifValue("-1 < 0"), 1);
  EXPECT_EQ(ifValue("-1 < 0u"), 0);
  EXPECT_EQ(ifValue("(0 ? 1u : -1) > 0"), 1);
  EXPECT_EQ(ifValue("18446744073709551615 == -1"), 1);  // too large for intmax_t: unsigned
  EXPECT_EQ(ifValue("0xFFFFFFFFFFFFFFFF / 2 == 0x7FFFFFFFFFFFFFFF"), 1);
  EXPECT_EQ(ifValue("(-9223372036854775807 - 1) / -1 < 0"), 1);  // wraps, no trap
}

TEST(PreprocessCond, UndefinedIdentifiersAreZero) {
  EXPECT_EQ(ifValue("UNDEFINED"), 0);
  EXPECT_EQ(ifValue("UNDEFINED + 1 == 1"), 1);
  EXPECT_EQ(ifValue("true"), 0);  // as in C: only macros are replaced
}

TEST(PreprocessCond, DivisionByZeroIsAnErrorUnlessUnevaluated) {
  Prep r;
  r.text("#if 1 / 0\na\n#endif\n#if 2 % (1 - 1)\nb\n#endif\nc\n");
  EXPECT_EQ(r.codes(), (std::vector<std::string>{"C0100", "C0100"}));
  EXPECT_EQ(r.message(), "division by zero in a preprocessor expression");
  EXPECT_EQ(r.spelled(), "c");
  EXPECT_EQ(ifValue("0 && 1 / 0"), 0);
  EXPECT_EQ(ifValue("1 || 1 / 0"), 1);
  EXPECT_EQ(ifValue("1 ? 2 : 1 / 0"), 1);
  EXPECT_EQ(ifValue("0 ? 1 % 0 : 3"), 1);
}

TEST(PreprocessCond, MalformedExpressionsAreC0100) {
  const char* cases[][2] = {
      {"", "#if or #elif without an expression"},
      {"1 +", "the preprocessor expression ends early"},
      {"(1", "expected ')' in a preprocessor expression"},
      {"1 2", "'2' is not valid in a preprocessor expression here"},
      {"x = 1", "'=' is not valid in a preprocessor expression here"},
      {"1 ? 2", "expected ':' in a conditional preprocessor expression"},
      {"1.5", "floating-point literal '1.5' in a preprocessor expression"},
      {"\"s\"", "string literal in a preprocessor expression"},
      {"12abc", "invalid integer literal '12abc' in a preprocessor expression"},
      {"08", "invalid integer literal '08' in a preprocessor expression"},
      {"0x", "invalid integer literal '0x' in a preprocessor expression"},
      {"99999999999999999999", "integer literal '99999999999999999999' is too large"},
      {"1 ++ 2", "'++' is not valid in a preprocessor expression here"},
  };
  for (auto& c : cases) {
    Prep r;
    r.text(std::string("#if ") + c[0] + "\nx\n#endif\ny\n");
    EXPECT_EQ(r.codes(), std::vector<std::string>{"C0100"}) << c[0];
    EXPECT_EQ(r.message(), c[1]) << c[0];
    EXPECT_EQ(r.spelled(), "y") << c[0];  // a bad condition skips its group
  }
}

TEST(PreprocessCond, UnterminatedConditionalIsC0103) {
  Prep r;
  r.text("#ifdef A\n#else\n\n#if 1\nx\n");
  EXPECT_EQ(r.codes(), (std::vector<std::string>{"C0103", "C0103"}));
  EXPECT_EQ(r.message(), "#if without #endif");
  EXPECT_EQ(r.diags.all()[0].location.line, 4u);
  EXPECT_EQ(r.diags.all()[1].message, "#ifdef without #endif");
  EXPECT_EQ(r.diags.all()[1].location.line, 1u);
  EXPECT_EQ(r.spelled(), "x");
}

TEST(PreprocessCond, StrayElseElifEndifAreC0100) {
  Prep r;
  r.text("#else\n#elif 1\n#endif\n#if 1\n#else\n#else\n#elif 1\n#endif\n#if 0\n#else\n#else\n#endif\nz\n");
  std::vector<std::string> messages;
  for (const Diagnostic& d : r.diags.all()) messages.push_back(d.message);
  EXPECT_EQ(messages, (std::vector<std::string>{"#else without #if", "#elif without #if", "#endif without #if",
                                                "#else after #else", "#elif after #else", "#else after #else"}));
  EXPECT_EQ(r.codes(), std::vector<std::string>(6, "C0100"));
  EXPECT_EQ(r.spelled(), "z");
}

TEST(PreprocessCond, IfdefNeedsAName) {
  Prep r;
  r.text("#ifdef\n#endif\n#ifndef 3\nx\n#endif\n");
  EXPECT_EQ(r.codes(), (std::vector<std::string>{"C0100", "C0100"}));
  EXPECT_EQ(r.message(), "#ifdef needs a macro name");
  EXPECT_EQ(r.diags.all()[1].message, "#ifndef needs a macro name");
}

TEST(PreprocessCond, ExtraTokensAreC0109Warnings) {
  Prep r;
  r.text("#ifdef A junk\n#else junk\n#endif A\n#undef A B\n#pragma once extra\n");
  EXPECT_EQ(r.codes(), std::vector<std::string>(5, "C0109"));
  EXPECT_EQ(r.message(), "extra tokens after #ifdef are ignored");
  EXPECT_EQ(r.diags.all()[0].severity, Severity::Warning);
  EXPECT_FALSE(r.diags.hasErrors());
}

TEST(PreprocessDirective, ErrorDirectiveIsC0101WithItsText) {
  Prep r;
  r.text("#define V 3\n#if V > 2\n#error version  V is \"too\" new\n#endif\n#error\n");
  EXPECT_EQ(r.codes(), (std::vector<std::string>{"C0101", "C0101"}));
  EXPECT_EQ(r.message(), "#error version V is \"too\" new");  // not macro-replaced (6.10.5)
  EXPECT_EQ(r.diags.all()[0].location.line, 3u);
  EXPECT_EQ(r.diags.all()[1].message, "#error");
}

TEST(PreprocessDirective, UnknownDirectiveIsC0107AndTheNullDirectiveIsFine) {
  Prep r;
  r.text("#\n# /* null */\n#warning hi\n#include_next <x>\n# + 1\na\n");
  EXPECT_EQ(r.codes(), (std::vector<std::string>{"C0107", "C0107", "C0107"}));
  EXPECT_EQ(r.message(), "unknown preprocessor directive '#warning'");
  EXPECT_EQ(r.diags.all()[2].message, "invalid preprocessor directive '#+'");
  EXPECT_EQ(r.spelled(), "a");
}

TEST(PreprocessDirective, HashInsideALineIsNotADirective) {
  Prep r;
  r.text("a # define X 1\nX\n");
  EXPECT_EQ(r.spelled(), "a # define X 1 X");
}

TEST(PreprocessDirective, MacroExpandingToHashIsNotADirective) {
  // C99 6.10.3.4p3.
  Prep r;
  r.text("#define EMPTY\n#define H #\nEMPTY # define Y 1\nH define Z 2\nY Z\n");
  EXPECT_EQ(r.spelled(), "# define Y 1 # define Z 2 Y Z");
}

TEST(PreprocessDirective, PragmasAreKeptForLaterPhases) {
  Prep r;
  r.text("#pragma parameter gain \"Gain\" 1.0 0.0 2.0 0.1\nx\n#pragma\n#if 0\n#pragma hidden\n#endif\n");
  ASSERT_EQ(r.result.pragmas.size(), 2u);
  std::string joined;
  for (const Token& t : r.result.pragmas[0].tokens) joined += std::string(t.text) + " ";
  EXPECT_EQ(joined, "parameter gain \"Gain\" 1.0 0.0 2.0 0.1 ");
  EXPECT_EQ(r.sm.resolve(r.result.pragmas[0].loc).line, 1u);
  EXPECT_TRUE(r.result.pragmas[1].tokens.empty());
  EXPECT_EQ(r.spelled(), "x");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessDirective, PragmaOperator) {
  // C99 6.10.9, also from a macro's replacement.
  Prep r;
  r.text("#define P(x) _Pragma(#x)\na _Pragma(\"parameter g \\\"G\\\" 1\") b P(message(hi)) c\n_Pragma(1 2) d\n");
  ASSERT_EQ(r.result.pragmas.size(), 2u);
  std::vector<std::string_view> first, second;
  for (const Token& t : r.result.pragmas[0].tokens) first.push_back(t.text);
  for (const Token& t : r.result.pragmas[1].tokens) second.push_back(t.text);
  EXPECT_EQ(first, (std::vector<std::string_view>{"parameter", "g", "\"G\"", "1"}));
  EXPECT_EQ(second, (std::vector<std::string_view>{"message", "(", "hi", ")"}));
  EXPECT_EQ(r.result.pragmas[0].tokens[2].kind, Tok::StringLiteral);
  EXPECT_EQ(r.sm.resolve(r.result.pragmas[1].loc).column, 36u);  // the use of P
  EXPECT_EQ(r.codes(), std::vector<std::string>{"C0100"});
  EXPECT_EQ(r.message(), "_Pragma takes a parenthesized string literal");
  EXPECT_EQ(r.spelled(), "a b c d");
}

TEST(PreprocessDirective, PragmaIsNotMacroReplaced) {
  Prep r;
  r.text("#define P parameter\n#pragma P x\n");
  ASSERT_EQ(r.result.pragmas.size(), 1u);
  EXPECT_EQ(r.result.pragmas[0].tokens[0].text, "P");
}

}  // namespace
}  // namespace cgvk
