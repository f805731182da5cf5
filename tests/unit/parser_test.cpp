// Parser tests: printed trees compared with goldens written by hand from the
// grammar (grammar/cg.ebnf), and syntax-error recovery.
#include <gtest/gtest.h>

#include <cstdint>
#include <deque>

#include "preprocess/preprocess.h"
#include "lex/lexer.h"
#include "syntax/parser.h"

namespace cgvk {
namespace {

struct Parsed {
  SourceManager sm;
  DiagList diags{sm};
  std::unique_ptr<TranslationUnit> tu;
  std::string tree;
};

std::unique_ptr<Parsed> parseText(const std::string& text) {
  auto p = std::make_unique<Parsed>();
  uint32_t f = p->sm.add("t.cg", text);
  auto tokens = lex(p->sm, f, p->diags);
  p->tu = parse(tokens, p->diags);
  p->tree = printAst(*p->tu, p->sm);
  return p;
}

TEST(Parser, PrecedenceAndAssociativity) {
  auto p = parseText("void f() { x = a + b * c - d; }");
  EXPECT_FALSE(p->diags.hasErrors());
  EXPECT_EQ(p->tree,
            "Function f : void <1:6>\n"
            "  Block <1:10>\n"
            "    ExprStmt <1:12>\n"
            "      Assign '=' <1:14>\n"
            "        Name x <1:12>\n"
            "        Binary '-' <1:26>\n"
            "          Binary '+' <1:18>\n"
            "            Name a <1:16>\n"
            "            Binary '*' <1:22>\n"
            "              Name b <1:20>\n"
            "              Name c <1:24>\n"
            "          Name d <1:28>\n");
}

TEST(Parser, ConstructorsCastsAndMembers) {
  auto p = parseText("void f() { y = (float3)float4(v, 1).xyz[i]; }");
  EXPECT_FALSE(p->diags.hasErrors());
  EXPECT_EQ(p->tree,
            "Function f : void <1:6>\n"
            "  Block <1:10>\n"
            "    ExprStmt <1:12>\n"
            "      Assign '=' <1:14>\n"
            "        Name y <1:12>\n"
            "        Cast float3 <1:16>\n"
            "          Index <1:40>\n"
            "            Member xyz <1:37>\n"
            "              Call float4 <1:24>\n"
            "                Name v <1:31>\n"
            "                IntLit 1 <1:34>\n"
            "            Name i <1:41>\n");
}

TEST(Parser, EntryWithSemanticsStructsAndStatements) {
  auto p = parseText(
      "struct V { float4 p : POSITION; };\n"
      "uniform float4x4 m;\n"
      "V main(in float3 a : POSITION, out float4 c : COLOR, uniform float k) {\n"
      "  V o; for (int i = 0; i < 2; i++) { if (k > 0) break; else continue; }\n"
      "  while (k) discard; do o.p = m[0]; while (false); return o;\n"
      "}\n");
  EXPECT_FALSE(p->diags.hasErrors());
  EXPECT_EQ(p->tree,
            "Struct V <1:1>\n"
            "  Field p : float4 semantic POSITION <1:19>\n"
            "Global m : uniform float4x4 <2:18>\n"
            "Function main : V <3:3>\n"
            "  Param a : in float3 semantic POSITION <3:18>\n"
            "  Param c : out float4 semantic COLOR <3:43>\n"
            "  Param k : uniform float <3:68>\n"
            "  Block <3:71>\n"
            "    Decl <4:3>\n"
            "      Var o : V <4:5>\n"
            "    For <4:8>\n"
            "      Decl <4:13>\n"
            "        Var i : int <4:17>\n"
            "          IntLit 0 <4:21>\n"
            "      Binary '<' <4:26>\n"
            "        Name i <4:24>\n"
            "        IntLit 2 <4:28>\n"
            "      PostIncDec '++' <4:32>\n"
            "        Name i <4:31>\n"
            "      Block <4:36>\n"
            "        If <4:38>\n"
            "          Binary '>' <4:44>\n"
            "            Name k <4:42>\n"
            "            IntLit 0 <4:46>\n"
            "          Break <4:49>\n"
            "          Else <4:61>\n"
            "            Continue <4:61>\n"
            "    While <5:3>\n"
            "      Name k <5:10>\n"
            "      Discard <5:13>\n"
            "    DoWhile <5:22>\n"
            "      BoolLit false <5:44>\n"
            "      ExprStmt <5:25>\n"
            "        Assign '=' <5:29>\n"
            "          Member p <5:27>\n"
            "            Name o <5:25>\n"
            "          Index <5:32>\n"
            "            Name m <5:31>\n"
            "            IntLit 0 <5:33>\n"
            "    Return <5:52>\n"
            "      Name o <5:59>\n");
}

TEST(Parser, LiteralsAndSuffixes) {
  auto p = parseText("void f() { a = 1.5h + 2x + 0x10 + 3.0f; }");
  EXPECT_FALSE(p->diags.hasErrors());
  EXPECT_NE(p->tree.find("FloatLit 1.5 suffix h"), std::string::npos);
  EXPECT_NE(p->tree.find("FloatLit 2 suffix x"), std::string::npos);
  EXPECT_NE(p->tree.find("IntLit 16"), std::string::npos);
  EXPECT_NE(p->tree.find("FloatLit 3 suffix f"), std::string::npos);
}

TEST(Parser, RecoversToReportSeveralErrors) {
  auto p = parseText("void f() { a = ; b = 1 }\nvoid g() { c = (1 + ; }\nfloat ok;");
  ASSERT_GE(p->diags.errorCount(), 2u);
  EXPECT_EQ(p->diags.all()[0].code, "C0000");
  EXPECT_EQ(p->diags.all()[0].location.line, 1u);
  bool sawLine2 = false;
  for (auto& d : p->diags.all()) sawLine2 |= d.location.line == 2;
  EXPECT_TRUE(sawLine2);
  EXPECT_NE(p->tree.find("Global ok : float"), std::string::npos);  // parsing went on after the errors
}

TEST(Parser, ReservedWordsAreRejectedClearly) {
  auto p = parseText("void f() { switch (x) { } }");
  ASSERT_TRUE(p->diags.hasErrors());
  EXPECT_EQ(p->diags.all()[0].code, "C3007");
  EXPECT_NE(p->diags.all()[0].message.find("switch"), std::string::npos);
}

TEST(Parser, DeepNestingIsALimitNotACrash) {
  std::string deep = "void f() { x = " + std::string(200000, '(') + "1" + std::string(200000, ')') + "; }";
  auto p = parseText(deep);
  ASSERT_TRUE(p->diags.hasErrors());
  EXPECT_EQ(p->diags.all()[0].code, "C0108");
}

TEST(Parser, EveryPrefixOfTheSeedProgramFailsCleanly) {
  const std::string src =
      "float4 f(float3 p : POSITION, uniform float4x4 m) : POSITION { return mul(m, float4(p, 1)); }";
  SourceManager sm;
  DiagList d(sm);
  auto all = lex(sm, sm.add("t.cg", src), d);
  for (size_t n = 1; n + 1 < all.size(); ++n) {
    std::vector<Token> prefix(all.begin(), all.begin() + n);
    prefix.push_back(all.back());  // Eof
    DiagList diags(sm);
    auto tu = parse(prefix, diags);
    EXPECT_TRUE(diags.hasErrors()) << "prefix of " << n << " tokens parsed without error";
  }
}

// The tree keeps its own copies of the spellings it names: tokens point
// into text (a caller's buffer, the preprocessor's pasted spellings) that
// may be gone by the time later phases read the tree.
TEST(Parser, NamesOutliveTheTextTheyWereSpelledIn) {
  const std::string longName(40, 'q');  // longer than a short-string buffer
  const std::string src = "void f(float4 p : POSITION, uniform sampler2D s : register(s3)) { float " + longName +
                          "[2]; " + longName +
                          " = (vec3)float3(a, b, c).xyz; float y[2] = float[](1, 2); Undeclared u; unsigned w; }";
  SourceManager sm;
  DiagList diags(sm);
  std::vector<Token> tokens = lex(sm, sm.add("t.cg", src), diags);
  std::deque<std::string> spellings;
  for (Token& t : tokens) t.text = spellings.emplace_back(t.text);
  auto tu = parse(tokens, diags);
  for (std::string& s : spellings) s.assign(s.size(), '#');
  tokens.clear();
  const std::string tree = printAst(*tu, sm);
  EXPECT_EQ(tree.find('#'), std::string::npos) << tree;
  EXPECT_NE(tree.find("Name " + longName + " "), std::string::npos) << tree;
  EXPECT_NE(tree.find("Cast float3 "), std::string::npos) << tree;  // GLSL's vec3, renamed
  EXPECT_NE(tree.find("Member xyz "), std::string::npos) << tree;
  EXPECT_NE(tree.find("Call float[] "), std::string::npos) << tree;  // the GLSL array constructor
  EXPECT_NE(tree.find("Undeclared"), std::string::npos) << tree;
  EXPECT_NE(tree.find("int"), std::string::npos) << tree;  // `unsigned` alone
  EXPECT_NE(tree.find("Var " + longName + " : float"), std::string::npos) << tree;
  EXPECT_NE(tree.find("Param p : float4 semantic POSITION"), std::string::npos) << tree;
  EXPECT_NE(tree.find("semantic register(s3)"), std::string::npos) << tree;  // rebuilt from three tokens
}

TEST(NodeArena, TextIsCopiedWholeAcrossBlocks) {
  NodeArena arena;
  std::vector<std::pair<std::string_view, std::string>> kept;
  for (int i = 0; i < 20000; ++i) {  // about 180 KB: several blocks
    std::string s = "name" + std::to_string(i);
    kept.emplace_back(arena.text(s), s);
    if (i % 7 == 0) {
      auto* node = arena.make<double>(i);  // nodes keep their alignment between texts
      EXPECT_EQ(reinterpret_cast<uintptr_t>(node) % alignof(std::max_align_t), 0u);
      EXPECT_EQ(*node, i);
    }
  }
  std::string big(200000, 'x');  // past a block: a block of its own
  big[123456] = 'y';
  std::string_view bigCopy = arena.text(big);
  EXPECT_TRUE(arena.text("").empty());
  for (auto& [view, original] : kept) {
    EXPECT_EQ(view, original);
    EXPECT_NE(view.data(), original.data());
  }
  EXPECT_EQ(bigCopy, big);
}

}  // namespace
}  // namespace cgvk
