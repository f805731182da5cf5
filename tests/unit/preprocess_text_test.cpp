// tokensToText: the preprocessed program as text (cgc -E), with and without
// #line markers.
#include "preprocess_test.h"

namespace cgvk {
namespace {

using test::Prep;
using test::TempDir;

std::string text(Prep& r, bool markers) { return tokensToText(r.sm, r.result.tokens, markers); }

TEST(PreprocessText, KeepsLinesSpacesAndIndentation) {
  Prep r;
  r.text("float4 main(float4 p) {\n  return p*2;\n}\n");
  EXPECT_EQ(text(r, false), "float4 main(float4 p) {\n  return p*2;\n}\n");
}

TEST(PreprocessText, ExpansionsStayOnTheirUseLineWithoutRunningTogether) {
  Prep r;
  r.text("#define NEG -1\n#define F(x) x\nint y = -NEG;\nF(a)F(b)\nF(\n c\n)+1\n");
  // "- -1": written together the two minus signs would be "--".
  EXPECT_EQ(text(r, false), "\n\nint y = - -1;\na b\nc\n\n +1\n");
}

TEST(PreprocessText, BlankLinesUpToEightOtherwiseAMarker) {
  Prep r;
  r.text("a\n\n\nb\n" + std::string(20, '\n') + "c\n");
  EXPECT_EQ(text(r, false), "a\n\n\nb\nc\n");
  EXPECT_EQ(text(r, true), "#line 1 \"t.cg\"\na\n\n\nb\n#line 25 \"t.cg\"\nc\n");
}

TEST(PreprocessText, MarkersFollowIncludesAndLineDirectives) {
  TempDir dir("pp-text");
  std::string main = dir.write("main.cg", "a\n#include \"h.h\"\nb\n#line 50 \"x.cg\"\nc\n");
  std::string header = dir.write("h.h", "\nx\n");
  Prep r;
  r.file(main);
  EXPECT_EQ(text(r, true), "#line 1 \"" + main + "\"\na\n#line 2 \"" + header + "\"\nx\n#line 3 \"" + main +
                               "\"\nb\n#line 50 \"x.cg\"\nc\n");
  EXPECT_EQ(text(r, false), "a\nx\nb\nc\n");
}

TEST(PreprocessText, TextPreprocessesBackToTheSameTokens) {
  // What -E writes is a program that means the same: its tokens come back.
  Prep r;
  r.text(
      "#define cat(a, b) a ## b\n#define s(x) #x\n#define M(x) -x+\n"
      "int cat(a, b) = M(-1) +M(+2) s(q \"r\") x/ /y; - - -cat(1, 2)cat(1, e)+2\n");
  std::string once = text(r, false);
  Prep again;
  again.text(once);
  EXPECT_EQ(again.spelled(), r.spelled());
  EXPECT_TRUE(again.clean()) << once;
}

TEST(PreprocessText, EmptyProgramIsEmptyText) {
  Prep r;
  r.text("#define X 1\n");
  EXPECT_EQ(text(r, true), "");
}

}  // namespace
}  // namespace cgvk
