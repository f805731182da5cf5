// The preprocessor's named limits and hostile input (issue 9): each case ends
// quickly with a diagnostic, never a crash, a hang or memory exhaustion.
#include <chrono>
#include <random>

#include "preprocess_test.h"

namespace cgvk {
namespace {

using test::Prep;
using test::TempDir;

std::string repeat(const std::string& s, size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

bool has(const Prep& r, const std::string& code) {
  for (const Diagnostic& d : r.diags.all())
    if (d.code == code) return true;
  return false;
}

TEST(PreprocessLimits, MacroDoublingFortyTimesStopsAtTheTokenLimit) {
  std::string src = "#define a0 x\n";
  for (int i = 1; i <= 40; ++i)
    src += "#define a" + std::to_string(i) + " a" + std::to_string(i - 1) + " a" + std::to_string(i - 1) + "\n";
  src += "a40\n";
  Prep r;
  r.text(src);
  ASSERT_EQ(r.codes(), std::vector<std::string>{"C0108"});
  EXPECT_EQ(r.message(), "macro expansion produced more than 1048576 tokens");
  EXPECT_EQ(r.diags.all()[0].location.line, 42u);
  EXPECT_LE(r.result.tokens.size(), (size_t{1} << 20) + 1);
  EXPECT_TRUE(r.result.tokens.back().is(Tok::Eof));
}

TEST(PreprocessLimits, DoublingJustBelowTheLimitIsFine) {
  std::string src = "#define a0 x\n";
  for (int i = 1; i <= 16; ++i)
    src += "#define a" + std::to_string(i) + " a" + std::to_string(i - 1) + " a" + std::to_string(i - 1) + "\n";
  Prep r;
  r.text(src + "a16\n");
  EXPECT_TRUE(r.clean());
  EXPECT_EQ(r.result.tokens.size(), (size_t{1} << 16) + 1);
}

TEST(PreprocessLimits, PastingThatDoublesTextStopsAtTheTextLimit) {
  // Each level pastes its argument to itself: a number of 2^n digits at depth n.
  Prep r;
  r.text("#define P(a) a ## a\n#define Q(a) P(a)\n" + repeat("Q(", 40) + "1" + repeat(")", 40) + "\n");
  ASSERT_EQ(r.codes(), std::vector<std::string>{"C0108"});
  EXPECT_EQ(r.message(), "the preprocessor made more than 8 MiB of text with # and ##");
}

TEST(PreprocessLimits, DeeplyNestedArgumentsStopAtTheDepthLimit) {
  Prep r;
  r.text("#define f(x) x\n" + repeat("f(", 1000) + "1" + repeat(")", 1000) + "\n");
  ASSERT_EQ(r.codes(), std::vector<std::string>{"C0108"});
  EXPECT_EQ(r.message(), "macro expansions nested more than 128 deep");
  Prep ok;
  ok.text("#define f(x) x\n" + repeat("f(", 100) + "1" + repeat(")", 100) + "\n");
  EXPECT_TRUE(ok.clean());
  EXPECT_EQ(ok.spelled(), "1");
}

TEST(PreprocessLimits, LongMacroChainsStopAtTheDepthLimit) {
  // m0 -> m1 -> ... each replacement ends in the next macro's name.
  std::string src;
  for (int i = 0; i < 300; ++i) src += "#define m" + std::to_string(i) + " m" + std::to_string(i + 1) + "\n";
  Prep r;
  r.text(src + "m0\n");
  ASSERT_EQ(r.codes(), std::vector<std::string>{"C0108"});
  EXPECT_EQ(r.message(), "macro expansions nested more than 128 deep");
  Prep ok;
  ok.text(src + "m200\n");
  EXPECT_EQ(ok.spelled(), "m300");
}

TEST(PreprocessLimits, TenThousandNestedIfsStopAtTheConditionalLimit) {
  Prep active;
  active.text(repeat("#if 1\n", 10000) + "x\n" + repeat("#endif\n", 10000));
  ASSERT_EQ(active.codes(), std::vector<std::string>{"C0108"});
  EXPECT_EQ(active.message(), "#if nested more than 1024 deep");
  Prep skipped;
  skipped.text("#if 0\n" + repeat("#ifdef X\n", 10000) + repeat("#endif\n", 10001));
  ASSERT_EQ(skipped.codes(), std::vector<std::string>{"C0108"});
  Prep ok;
  ok.text(repeat("#if 1\n", 1000) + "x\n" + repeat("#endif\n", 1000));
  EXPECT_TRUE(ok.clean());
  EXPECT_EQ(ok.spelled(), "x");
}

TEST(PreprocessLimits, DeepIfExpressionsStopAtTheExpressionLimit) {
  for (const std::string& expr : {repeat("(", 20000) + "1" + repeat(")", 20000), repeat("- ", 20000) + "1",
                                  repeat("1 ? ", 20000) + "1" + repeat(" : 0", 20000)}) {
    Prep r;
    r.text("#if " + expr + "\nx\n#endif\n");
    ASSERT_EQ(r.codes(), std::vector<std::string>{"C0108"});
    EXPECT_EQ(r.message(), "preprocessor expression nested more than 256 deep");
  }
  Prep ok;
  ok.text("#if " + repeat("(", 200) + "1" + repeat(")", 200) + "\nx\n#endif\n");
  EXPECT_EQ(ok.spelled(), "x");
}

TEST(PreprocessLimits, IncludeCountLimit) {
  // An unguarded header entered 10,001 times from one file.
  TempDir dir("pp-count");
  dir.write("leaf.h", "\n");
  std::string main = dir.write("main.cg", repeat("#include \"leaf.h\"\n", 10001) + "x\n");
  Prep r;
  r.file(main);
  ASSERT_EQ(r.codes(), std::vector<std::string>{"C0108"});
  EXPECT_EQ(r.message(), "more than 10000 files entered by #include");
  EXPECT_EQ(r.diags.all()[0].location.line, 10001u);
}

TEST(PreprocessLimits, OutputTokenLimit) {
  // 2,100 entries of a header of 1,000 tokens is over the 2M tokens of output.
  TempDir dir("pp-output");
  dir.write("big.h", repeat("a ", 1000) + "\n");
  std::string main = dir.write("main.cg", repeat("#include \"big.h\"\n", 2100));
  Prep r;
  r.file(main);
  ASSERT_EQ(r.codes(), std::vector<std::string>{"C0108"});
  EXPECT_EQ(r.message(), "the preprocessed program has more than 2097152 tokens");
}

TEST(PreprocessLimits, AMainFileWithoutDirectivesOverTheOutputLimitIsRefused) {
  // No directive and no macro, but more tokens than the output may hold:
  // the main file is not passed through, it meets the same limit.
  Prep r;
  r.text(repeat("a ", (size_t{2} << 20) + 10));
  ASSERT_EQ(r.codes(), std::vector<std::string>{"C0108"});
  EXPECT_EQ(r.message(), "the preprocessed program has more than 2097152 tokens");
}

TEST(PreprocessLimits, ALargeMainFileWithoutDirectivesKeepsEveryToken) {
  // 200,000 lines of `vN = N;` (800,000 tokens, past the 512K a thread
  // keeps): the output is the file's tokens, spelled and placed as written.
  constexpr size_t kLines = 200000;
  std::string text;
  for (size_t i = 0; i < kLines; ++i) text += "v" + std::to_string(i) + " = " + std::to_string(i) + ";\n";
  Prep r;
  r.text(text);
  ASSERT_TRUE(r.clean()) << r.message();
  ASSERT_EQ(r.result.tokens.size(), 4 * kLines + 1);
  EXPECT_TRUE(r.result.tokens.back().is(Tok::Eof));
  for (size_t line : {size_t{0}, size_t{1}, size_t{131071}, size_t{131072}, kLines - 1}) {
    const Token* t = &r.result.tokens[4 * line];
    EXPECT_EQ(t[0].text, "v" + std::to_string(line));
    EXPECT_TRUE(t[0].atLineStart);
    EXPECT_EQ(t[1].kind, Tok::Assign);
    EXPECT_EQ(t[2].text, std::to_string(line));
    EXPECT_EQ(t[3].kind, Tok::Semicolon);
    EXPECT_EQ(r.sm.resolve(t[2].loc).line, line + 1);
  }
}

TEST(PreprocessHostile, UnguardedRecursionThatChangesMacrosStopsAtTheDepthLimit) {
  // Each entry defines a macro, so no two entries are alike: the depth limit ends it.
  TempDir dir("pp-recurse");
  std::string main = dir.write("r.cg", "#define N N+1\n#include \"r.cg\"\n");
  Prep r;
  r.file(main);
  EXPECT_TRUE(has(r, "C0108"));
  EXPECT_EQ(r.message(), "#include nested more than 64 deep");
}

TEST(PreprocessHostile, NulBytesAndGarbageEndWithDiagnostics) {
  const char withNul[] = "#define A \0 1\nA\0\n#if \0\n#endif\n";
  Prep nul;
  nul.text(std::string(withNul, sizeof(withNul) - 1));
  EXPECT_TRUE(has(nul, "C0003"));
  std::mt19937 rng(1234);
  std::string bytes(1 << 16, '\0');
  for (char& c : bytes) c = static_cast<char>(rng());
  // Random bytes with directive starts sprinkled in.
  for (size_t i = 0; i + 8 < bytes.size(); i += 997) bytes.replace(i, 5, "\n#if ");
  auto start = std::chrono::steady_clock::now();
  Prep garbage;
  garbage.text(bytes);
  EXPECT_TRUE(garbage.diags.hasErrors());
  EXPECT_TRUE(garbage.result.tokens.back().is(Tok::Eof));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(PreprocessHostile, UnterminatedThingsAtTheEnd) {
  for (const char* src : {"#define f(x) x\nf(", "#define f(x) x\nf((((", "#if 1", "#define", "#include \"",
                          "#define s(x) #x\ns(\"", "#if (", "#line"}) {
    Prep r;
    r.text(src);
    EXPECT_TRUE(r.diags.hasErrors()) << src;
    ASSERT_FALSE(r.result.tokens.empty()) << src;
    EXPECT_TRUE(r.result.tokens.back().is(Tok::Eof)) << src;
  }
}

TEST(PreprocessHostile, ErrorFloodStopsAtTheDiagnosticLimit) {
  Prep r;
  r.text(repeat("#bogus\n", 1000));
  EXPECT_EQ(r.diags.errorCount(), DiagList::kMaxErrors);
}

}  // namespace
}  // namespace cgvk
