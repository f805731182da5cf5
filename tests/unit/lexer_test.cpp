#include <gtest/gtest.h>

#include "lex/lexer.h"

namespace cgvk {
namespace {

std::vector<Token> lexString(SourceManager& sm, DiagList& diags, const std::string& text) {
  uint32_t f = sm.add("t.cg", text);
  return lex(sm, f, diags);
}

TEST(Lexer, PunctuatorsAreLongestMatch) {
  SourceManager sm;
  DiagList diags(sm);
  auto toks = lexString(sm, diags, "a<<=b>>c&&d");
  ASSERT_EQ(toks.size(), 8u);
  EXPECT_EQ(toks[1].kind, Tok::ShlAssign);
  EXPECT_EQ(toks[3].kind, Tok::Shr);
  EXPECT_EQ(toks[5].kind, Tok::AmpAmp);
  EXPECT_EQ(toks[7].kind, Tok::Eof);
  EXPECT_FALSE(diags.hasErrors());
}

// A large file denser than the lexer's first guess (a token per 3 bytes)
// grows its vector past what a thread keeps: "a+b;\n" is a token per 1.25
// bytes. Every token survives the growth in order, with its place.
TEST(Lexer, DenseLargeFileKeepsEveryToken) {
  SourceManager sm;
  DiagList diags(sm);
  const size_t lines = 400000;  // 1.6M tokens in 2 MB: 667K guessed, grown twice
  std::string text;
  for (size_t i = 0; i < lines; ++i) text += "a+b;\n";
  auto toks = lexString(sm, diags, text);
  EXPECT_FALSE(diags.hasErrors());
  ASSERT_EQ(toks.size(), 4 * lines + 1);
  EXPECT_GT(toks.size(), kKeptTokens);
  const Tok cycle[] = {Tok::Identifier, Tok::Plus, Tok::Identifier, Tok::Semicolon};
  for (size_t i = 0; i < 4 * lines; ++i) {
    ASSERT_EQ(toks[i].kind, cycle[i % 4]) << i;
    ASSERT_EQ(toks[i].loc.offset, (i / 4) * 5 + i % 4) << i;
    ASSERT_EQ(toks[i].atLineStart, i % 4 == 0) << i;
  }
  EXPECT_EQ(toks.back().kind, Tok::Eof);
  EXPECT_EQ(toks[4 * lines - 2].text, "b");
}

TEST(Lexer, NumbersAndSuffixes) {
  SourceManager sm;
  DiagList diags(sm);
  auto toks = lexString(sm, diags, "1 1.5 .5f 2e-3 3h 0x1F 4x 7.");
  std::vector<Tok> kinds;
  for (auto& t : toks) kinds.push_back(t.kind);
  std::vector<Tok> want = {Tok::IntLiteral,   Tok::FloatLiteral, Tok::FloatLiteral, Tok::FloatLiteral, Tok::FloatLiteral,
                           Tok::IntLiteral,   Tok::FloatLiteral, Tok::FloatLiteral, Tok::Eof};
  EXPECT_EQ(kinds, want);
  EXPECT_EQ(toks[3].text, "2e-3");
}

TEST(Lexer, CommentsLinesAndPlaces) {
  SourceManager sm;
  DiagList diags(sm);
  auto toks = lexString(sm, diags, "a /* x\n y */ b\n// c\n  d");
  ASSERT_EQ(toks.size(), 4u);
  EXPECT_TRUE(toks[0].atLineStart);
  EXPECT_FALSE(toks[1].atLineStart);
  EXPECT_TRUE(toks[1].leadingSpace);
  EXPECT_TRUE(toks[2].atLineStart);
  SourceLocation where = sm.resolve(toks[2].loc);
  EXPECT_EQ(where.line, 4u);
  EXPECT_EQ(where.column, 3u);
}

TEST(Lexer, UnterminatedCommentIsAnError) {
  SourceManager sm;
  DiagList diags(sm);
  lexString(sm, diags, "a /* never closed");
  ASSERT_TRUE(diags.hasErrors());
  EXPECT_EQ(diags.all()[0].code, "C0001");
}

TEST(Lexer, InvalidBytesAreReportedNotPassedOn) {
  SourceManager sm;
  DiagList diags(sm);
  auto toks = lexString(sm, diags, std::string("a \xC3\xA9 @ b\0c", 10));
  EXPECT_EQ(diags.errorCount(), 3u);
  std::vector<std::string_view> texts;
  for (auto& t : toks) texts.push_back(t.text);
  ASSERT_EQ(toks.size(), 4u);
  EXPECT_EQ(toks[1].text, "b");
  EXPECT_EQ(toks[2].text, "c");
}

TEST(Lexer, ByteOrderMarkIsSkipped) {
  SourceManager sm;
  DiagList diags(sm);
  auto toks = lexString(sm, diags, "\xEF\xBB\xBF" "float x;");
  EXPECT_FALSE(diags.hasErrors());
  EXPECT_EQ(toks[0].text, "float");
}

TEST(Lexer, KeywordsAreClassifiedFromTheTable) {
  EXPECT_EQ(keywordKind("uniform"), Tok::KwUniform);
  EXPECT_EQ(keywordKind("texture"), Tok::Identifier);
  EXPECT_EQ(keywordKind("float4"), Tok::Identifier);
}

}  // namespace
}  // namespace cgvk
