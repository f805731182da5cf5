// #include (C99 6.10.2) over real files in a temporary folder, and #line (6.10.4).
#include "preprocess_test.h"

namespace cgvk {
namespace {

using test::Prep;
using test::TempDir;

TEST(PreprocessInclude, QuotedSearchesTheIncludersFolderThenIncludeDirs) {
  TempDir dir("pp-quoted");
  std::string main = dir.write("src/main.cg", "#include \"local.h\"\n#include \"lib.h\"\n#include \"sub/deep.h\"\nend\n");
  dir.write("src/local.h", "local\n");
  dir.write("inc/lib.h", "lib\n");
  dir.write("src/sub/deep.h", "#include \"sibling.h\"\n");  // found beside deep.h, not main.cg
  dir.write("src/sub/sibling.h", "sibling\n");
  dir.write("src/sibling.h", "wrong\n");
  PreprocessOptions o;
  o.includeDirs = {dir.path("inc")};
  Prep r;
  r.file(main, o);
  EXPECT_TRUE(r.clean()) << r.message();
  EXPECT_EQ(r.spelled(), "local lib sibling end");
  ASSERT_EQ(r.result.includedFiles.size(), 4u);
  EXPECT_EQ(r.result.includedFiles[0], dir.path("src/local.h"));
  EXPECT_EQ(r.result.includedFiles[1], dir.path("inc/lib.h"));
  EXPECT_EQ(r.result.includedFiles[3], dir.path("src/sub/sibling.h"));
}

TEST(PreprocessInclude, AngledSearchesIncludeDirsFirst) {
  TempDir dir("pp-angled");
  std::string main = dir.write("main.cg", "#include <both.h>\n#include <here.h>\n");
  dir.write("both.h", "beside\n");
  dir.write("here.h", "here\n");
  dir.write("inc/both.h", "from_inc\n");
  PreprocessOptions o;
  o.includeDirs = {dir.path("inc")};
  Prep r;
  r.file(main, o);
  // -I first; the including folder is still searched, for cgc's programs.
  EXPECT_EQ(r.spelled(), "from_inc here");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessInclude, MissingFileIsC0102) {
  TempDir dir("pp-missing");
  std::string main = dir.write("main.cg", "#include \"nope.h\"\n#include <sub>\nx\n");
  dir.write("sub/file.h", "");  // a folder is not a file
  Prep r;
  r.file(main);
  EXPECT_EQ(r.codes(), (std::vector<std::string>{"C0102", "C0102"}));
  EXPECT_EQ(r.message(), "include file 'nope.h' not found");
  EXPECT_EQ(r.diags.all()[0].location.line, 1u);
  EXPECT_EQ(r.spelled(), "x");
}

TEST(PreprocessInclude, MalformedIncludeIsC0100) {
  const char* cases[][2] = {
      {"#include\n", "#include expects \"file\" or <file>"},
      {"#include foo\n", "#include expects \"file\" or <file>"},
      {"#include <foo\n", "missing '>' after the #include file name"},
      {"#include \"\"\n", "empty file name in #include"},
  };
  for (auto& c : cases) {
    Prep r;
    r.text(c[0]);
    EXPECT_EQ(r.codes(), std::vector<std::string>{"C0100"}) << c[0];
    EXPECT_EQ(r.message(), c[1]) << c[0];
  }
}

TEST(PreprocessInclude, MacroReplacedFileName) {
  // C99 6.10.3.5p6: #include xstr(INCFILE(2).h) includes "vers2.h".
  TempDir dir("pp-computed");
  std::string main = dir.write("main.cg",
                               "#define str(s) # s\n#define xstr(s) str(s)\n#define INCFILE(n) vers ## n\n"
                               "#include xstr(INCFILE(2).h)\n#define HDR <other.h>\n#include HDR\n");
  dir.write("vers2.h", "two\n");
  dir.write("other.h", "other\n");
  Prep r;
  r.file(main);
  EXPECT_TRUE(r.clean()) << r.message();
  EXPECT_EQ(r.spelled(), "two other");
}

TEST(PreprocessInclude, PragmaOnceAndIncludeGuards) {
  TempDir dir("pp-once");
  std::string main = dir.write("main.cg",
                               "#include \"once.h\"\n#include \"once.h\"\n#include \"guard.h\"\n#include \"./guard.h\"\n"
                               "#include \"notguard.h\"\n#include \"notguard.h\"\n#include \"op.h\"\n#include \"op.h\"\n");
  dir.write("once.h", "#pragma once\nonce\n");
  dir.write("op.h", "_Pragma(\"once\") op\n");
  dir.write("guard.h", "// a comment before is fine\n#ifndef GUARD_H\n#define GUARD_H\nguard\n#endif\n");
  dir.write("notguard.h", "#ifndef NG\n#define NG\n#endif\nafter\n");
  Prep r;
  r.file(main);
  EXPECT_EQ(r.spelled(), "once guard after after op");
  EXPECT_TRUE(r.clean());
  // Each file once, however often it is included.
  EXPECT_EQ(r.result.includedFiles.size(), 4u);
}

TEST(PreprocessInclude, SelfIncludeIsACycleError) {
  TempDir dir("pp-self");
  std::string main = dir.write("self.cg", "a\n#include \"self.cg\"\nb\n");
  Prep r;
  r.file(main);
  EXPECT_EQ(r.codes(), std::vector<std::string>{"C0108"});
  EXPECT_EQ(r.message(), "#include cycle: '" + dir.path("self.cg") + "' includes itself");
  EXPECT_EQ(r.spelled(), "a b");
}

TEST(PreprocessInclude, CycleThroughAnotherFileNamesEachStep) {
  TempDir dir("pp-cycle");
  std::string main = dir.write("main.cg", "#include \"a.h\"\nend\n");
  dir.write("a.h", "#include \"b.h\"\n");
  dir.write("b.h", "#include \"a.h\"\n");
  Prep r;
  r.file(main);
  ASSERT_EQ(r.codes(), std::vector<std::string>{"C0108"});
  const Diagnostic& d = r.diags.all()[0];
  EXPECT_EQ(d.message, "#include cycle: '" + dir.path("a.h") + "' includes itself");
  EXPECT_EQ(d.location.file, dir.path("b.h"));
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_EQ(d.notes[0].message, "'" + dir.path("b.h") + "' is included here");
  EXPECT_EQ(d.notes[0].location.file, dir.path("a.h"));
  EXPECT_EQ(r.spelled(), "end");
}

TEST(PreprocessInclude, GuardedMutualIncludesAreNoCycle) {
  TempDir dir("pp-mutual");
  std::string main = dir.write("main.cg", "#include \"a.h\"\n");
  dir.write("a.h", "#ifndef A\n#define A\n#include \"b.h\"\na\n#endif\n");
  dir.write("b.h", "#ifndef B\n#define B\n#include \"a.h\"\nb\n#endif\n");
  Prep r;
  r.file(main);
  EXPECT_TRUE(r.clean()) << r.message();
  EXPECT_EQ(r.spelled(), "b a");
}

TEST(PreprocessInclude, DepthLimitIsC0108) {
  // Each file includes the next: 64 levels are fine, the 65th is not.
  TempDir dir("pp-depth");
  for (size_t i = 0; i <= 70; ++i)
    dir.write("f" + std::to_string(i) + ".h", "#include \"f" + std::to_string(i + 1) + ".h\"\nx" + std::to_string(i) + "\n");
  Prep ok;
  std::string main64 = dir.write("main64.cg", "#include \"f7.h\"\n");  // f7 .. f70, then f71 is missing
  ok.file(main64);
  EXPECT_EQ(ok.codes(), std::vector<std::string>{"C0102"});
  Prep deep;
  deep.file(dir.path("f0.h"));
  EXPECT_EQ(deep.codes(), std::vector<std::string>{"C0108"});
  EXPECT_EQ(deep.message(), "#include nested more than 64 deep");
  EXPECT_EQ(deep.diags.all()[0].location.file, dir.path("f64.h"));
}

TEST(PreprocessInclude, ConditionalsEndInTheirOwnFile) {
  TempDir dir("pp-condfile");
  std::string main = dir.write("main.cg", "#if 1\n#include \"open.h\"\nx\n#endif\n");
  dir.write("open.h", "#ifdef NEVER\n");
  Prep r;
  r.file(main);
  ASSERT_EQ(r.codes(), std::vector<std::string>{"C0103"});
  EXPECT_EQ(r.diags.all()[0].location.file, dir.path("open.h"));
  EXPECT_EQ(r.spelled(), "x");  // main's own #if is still matched by its #endif
}

TEST(PreprocessInclude, MacroInvocationDoesNotSpanFiles) {
  TempDir dir("pp-span");
  std::string main = dir.write("main.cg", "#define f(x) x\n#include \"half.h\"\n1)\n");
  dir.write("half.h", "f(0,\n");
  Prep r;
  r.file(main);
  EXPECT_EQ(r.codes(), std::vector<std::string>{"C0104"});
  EXPECT_EQ(r.diags.all()[0].location.file, dir.path("half.h"));
  EXPECT_EQ(r.spelled(), "1 )");
}

TEST(PreprocessInclude, DiagnosticsInIncludedFilesNameThem) {
  TempDir dir("pp-where");
  std::string main = dir.write("main.cg", "\n#include \"bad.h\"\n");
  dir.write("bad.h", "ok\n\n#error here\n");
  Prep r;
  r.file(main);
  ASSERT_EQ(r.codes(), std::vector<std::string>{"C0101"});
  EXPECT_EQ(r.diags.all()[0].location.file, dir.path("bad.h"));
  EXPECT_EQ(r.diags.all()[0].location.line, 3u);
  EXPECT_EQ(r.sm.resolve(r.result.tokens[0].loc).file, dir.path("bad.h"));
}

TEST(PreprocessLine, LineRenumbersAndRenames) {
  Prep r;
  r.text("a\n#line 100 \"other.cg\"\nb\n\nc __LINE__ __FILE__\n#line 7\nd\n", {}, "t.cg");
  ASSERT_EQ(r.spelled(), "a b c 102 \"other.cg\" d");
  SourceLocation b = r.sm.resolve(r.result.tokens[1].loc);
  EXPECT_EQ(b.line, 100u);
  EXPECT_EQ(b.file, "other.cg");
  SourceLocation d = r.sm.resolve(r.result.tokens[5].loc);
  EXPECT_EQ(d.line, 7u);
  EXPECT_EQ(d.file, "other.cg");  // #line without a name keeps the presumed one
  EXPECT_EQ(r.sm.resolve(r.result.tokens[0].loc).line, 1u);
}

TEST(PreprocessLine, LaterDiagnosticsUseTheNewLine) {
  Prep r;
  r.text("#line 41 \"gen.cg\" /* a comment\n */\n#error here\n#define L 500\n#line L\n@\n");
  ASSERT_EQ(r.codes(), (std::vector<std::string>{"C0101", "C0003"}));
  EXPECT_EQ(r.diags.all()[0].location.file, "gen.cg");
  EXPECT_EQ(r.diags.all()[0].location.line, 41u);  // the line after the directive's comment
  EXPECT_EQ(r.diags.all()[1].location.line, 500u);  // macro-replaced (6.10.4p5)
}

TEST(PreprocessLine, GccLineMarkersAreAccepted) {
  Prep r;
  r.text("# 20 \"pre.cg\" 1 3\nx\n");
  EXPECT_TRUE(r.clean());
  EXPECT_EQ(r.sm.resolve(r.result.tokens[0].loc).line, 20u);
  EXPECT_EQ(r.sm.resolve(r.result.tokens[0].loc).file, "pre.cg");
}

TEST(PreprocessLine, MalformedLineIsC0100) {
  const char* cases[][2] = {
      {"#line\n", "#line needs a line number"},
      {"#line x\n", "#line needs a line number"},
      {"#line 0x10\n", "#line needs a line number"},
      {"#line 0\n", "#line number must be between 1 and 2147483647"},
      {"#line 2147483648\n", "#line number must be between 1 and 2147483647"},
      {"#line 99999999999999999999999\n", "#line number must be between 1 and 2147483647"},
      {"#line 5 name\n", "#line expects a file name in a string literal"},
  };
  for (auto& c : cases) {
    Prep r;
    r.text(c[0]);
    EXPECT_EQ(r.codes(), std::vector<std::string>{"C0100"}) << c[0];
    EXPECT_EQ(r.message(), c[1]) << c[0];
  }
  Prep extra;
  extra.text("#line 5 \"a\" b\n");
  EXPECT_EQ(extra.codes(), std::vector<std::string>{"C0109"});
}

}  // namespace
}  // namespace cgvk
