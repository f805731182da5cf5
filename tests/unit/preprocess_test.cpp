// Macro definition and replacement (C99 6.10.3): the standard's own examples
// (6.10.3.5) with their results written out by hand, and each diagnostic.
#include "preprocess_test.h"

#include "lex/lexer.h"

namespace cgvk {
namespace {

using test::Prep;

TEST(PreprocessMacro, ObjectLikeMacro) {
  Prep r;
  r.text("#define TABSIZE 100\nint table[TABSIZE];\n");
  EXPECT_EQ(r.spelled(), "int table [ 100 ] ;");
  EXPECT_TRUE(r.clean());
  ASSERT_FALSE(r.result.tokens.empty());
  EXPECT_TRUE(r.result.tokens.back().is(Tok::Eof));
}

TEST(PreprocessMacro, ResultEndsWithExactlyOneEof) {
  Prep r;
  r.text("#define E\nE\n");
  ASSERT_EQ(r.result.tokens.size(), 1u);
  EXPECT_TRUE(r.result.tokens[0].is(Tok::Eof));
  Prep empty;
  empty.text("");
  ASSERT_EQ(empty.result.tokens.size(), 1u);
}

TEST(PreprocessMacro, FunctionLikeArgumentsNestAndMayBeEmpty) {
  Prep r;
  r.text("#define f(a, b) [a|b]\nf((1, 2), g(3)) f(,) f( , x)\n");
  EXPECT_EQ(r.spelled(), "[ ( 1 , 2 ) | g ( 3 ) ] [ | ] [ | x ]");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessMacro, NameWithoutParenthesisIsNotAnInvocation) {
  Prep r;
  // C99 6.10.3p10: only a '(' next makes an invocation, though it may be on the next line.
  r.text("#define f(x) <x>\nf + 1;\nf\n(2)\n");
  EXPECT_EQ(r.spelled(), "f + 1 ; < 2 >");
}

TEST(PreprocessMacro, StandardExample3) {
  // C99 6.10.3.5p5, with its result.
  Prep r;
  r.text(
      "#define x 3\n#define f(a) f(x * (a))\n#undef x\n#define x 2\n#define g f\n#define z z[0]\n"
      "#define h g(~\n#define m(a) a(w)\n#define w 0,1\n#define t(a) a\n#define p() int\n#define q(x) x\n"
      "#define r(x,y) x ## y\n#define str(x) # x\n"
      "f(y+1) + f(f(z)) % t(t(g)(0) + t)(1);\n"
      "g(x+(3,4)-w) | h 5) & m\n(f)^m(m);\n"
      "p() i[q()] = { q(1), r(2,3), r(4,), r(,5), r(,) };\n"
      "char c[2][6] = { str(hello), str() };\n");
  EXPECT_TRUE(r.clean()) << r.message();
  EXPECT_EQ(r.spelled(),
            "f ( 2 * ( y + 1 ) ) + f ( 2 * ( f ( 2 * ( z [ 0 ] ) ) ) ) % f ( 2 * ( 0 ) ) + t ( 1 ) ; "
            "f ( 2 * ( 2 + ( 3 , 4 ) - 0 , 1 ) ) | f ( 2 * ( ~ 5 ) ) & f ( 2 * ( 0 , 1 ) ) ^ m ( 0 , 1 ) ; "
            "int i [ ] = { 1 , 23 , 4 , 5 , } ; "
            "char c [ 2 ] [ 6 ] = { \"hello\" , \"\" } ;");
}

TEST(PreprocessMacro, StandardExample4StringizeAndPaste) {
  // C99 6.10.3.5p6 (its '\4' character constant left out: Cg has none).
  Prep r;
  r.text(
      "#define str(s) # s\n#define xstr(s) str(s)\n"
      "#define debug(s, t) printf(\"x\" # s \"= %d, x\" # t \"= %s\", \\\n x ## s, x ## t)\n"
      "#define glue(a, b) a ## b\n#define xglue(a, b) glue(a, b)\n"
      "#define HIGHLOW \"hello\"\n#define LOW LOW \", world\"\n"
      "debug(1, 2);\n"
      "fputs(str(strncmp(\"abc\\0d\", \"abc\", 4) // this goes away\n== 0), s);\n"
      "glue(HIGH, LOW);\nxglue(HIGH, LOW)\n");
  EXPECT_EQ(r.spelled(),
            "printf ( \"x\" \"1\" \"= %d, x\" \"2\" \"= %s\" , x1 , x2 ) ; "
            "fputs ( \"strncmp(\\\"abc\\\\0d\\\", \\\"abc\\\", 4) == 0\" , s ) ; "
            "\"hello\" ; \"hello\" \", world\"");
}

TEST(PreprocessMacro, StandardExampleHashHash) {
  // C99 6.10.3.3p4: a ## made by pasting is not an operator.
  Prep r;
  r.text(
      "#define hash_hash # ## #\n#define mkstr(a) # a\n#define in_between(a) mkstr(a)\n"
      "#define join(c, d) in_between(c hash_hash d)\nchar p[] = join(x, y);\n");
  EXPECT_EQ(r.spelled(), "char p [ ] = \"x ## y\" ;");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessMacro, StandardExample5Placemarkers) {
  // C99 6.10.3.5p7.
  Prep r;
  r.text(
      "#define t(x,y,z) x ## y ## z\n"
      "int j[] = { t(1,2,3), t(,4,5), t(6,,7), t(8,9,),\n t(10,,), t(,11,), t(,,12), t(,,) };\n");
  EXPECT_EQ(r.spelled(), "int j [ ] = { 123 , 45 , 67 , 89 , 10 , 11 , 12 , } ;");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessMacro, StandardExample7Variadic) {
  // C99 6.10.3.5p9.
  Prep r;
  r.text(
      "#define debug(...) fprintf(stderr, __VA_ARGS__)\n#define showlist(...) puts(#__VA_ARGS__)\n"
      "#define report(test, ...) ((test)?puts(#test):\\\n printf(__VA_ARGS__))\n"
      "debug(\"Flag\");\ndebug(\"X = %d\\n\", x);\nshowlist(The first, second, and third items.);\n"
      "report(x>y, \"x is %d but y is %d\", x, y);\n");
  EXPECT_EQ(r.spelled(),
            "fprintf ( stderr , \"Flag\" ) ; "
            "fprintf ( stderr , \"X = %d\\n\" , x ) ; "
            "puts ( \"The first, second, and third items.\" ) ; "
            "( ( x > y ) ? puts ( \"x>y\" ) : printf ( \"x is %d but y is %d\" , x , y ) ) ;");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessMacro, VariadicArgumentMayBeAbsent) {
  Prep r;
  r.text("#define v(a, ...) <a|__VA_ARGS__>\nv(1) v(1,) v(1,2,3)\n");
  EXPECT_EQ(r.spelled(), "< 1 | > < 1 | > < 1 | 2 , 3 >");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessMacro, StandardExample6RedefinitionRules) {
  // C99 6.10.3.5p8: the first four are the same definition; the last four are not.
  Prep same;
  same.text(
      "#define OBJ_LIKE (1-1)\n#define OBJ_LIKE /* white space */ (1-1) /* other */\n"
      "#define FUNC_LIKE(a) ( a )\n#define FUNC_LIKE( a )( /* note the white space */ \\\n"
      "a /* other stuff on this line\n */ )\n");
  EXPECT_TRUE(same.clean()) << same.message();
  Prep different;
  different.text(
      "#define OBJ_LIKE (1-1)\n#define FUNC_LIKE(a) ( a )\n"
      "#define OBJ_LIKE (0)\n#define OBJ_LIKE (1 - 1)\n"
      "#define FUNC_LIKE(b) ( a )\n#define FUNC_LIKE(b) ( b )\nOBJ_LIKE\n");
  EXPECT_EQ(different.codes(), (std::vector<std::string>{"C0105", "C0105", "C0105", "C0105"}));
  EXPECT_EQ(different.message(), "macro 'OBJ_LIKE' redefined differently");
  ASSERT_EQ(different.diags.all()[0].notes.size(), 1u);
  EXPECT_EQ(different.diags.all()[0].notes[0].location.line, 1u);
  EXPECT_EQ(different.diags.all()[0].location.line, 3u);
  EXPECT_EQ(different.spelled(), "( 1 - 1 )");  // the latest definition wins
}

TEST(PreprocessMacro, RescanDoesNotLoop) {
  // C99 6.10.3.4p2: a macro's name met while rescanning its replacement stays.
  Prep r;
  r.text(
      "#define x x + 1\n#define a b\n#define b a\n#define f(y) y f\n#define g(y) g(y + 1)\n"
      "x; a; b; f(1)(2); g(g(0));\n");
  EXPECT_EQ(r.spelled(), "x + 1 ; a ; b ; 1 f ( 2 ) ; g ( g ( 0 + 1 ) + 1 ) ;");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessMacro, PaintedNameStaysUnreplacedLater) {
  // f is painted inside its own argument's rescan, and stays so after.
  Prep r;
  r.text("#define f(x) x\n#define id(x) x\nf(f)(1); id(f)(2);\n");
  EXPECT_EQ(r.spelled(), "f ( 1 ) ; 2 ;");
}

TEST(PreprocessMacro, NestedReplacementAtTheEndReadsOn) {
  // C99 6.10.3.4p4: the result is 2*9*g.
  Prep r;
  r.text("#define f(a) a*g\n#define g(a) f(a)\nf(2)(9)\n");
  EXPECT_EQ(r.spelled(), "2 * 9 * g");
}

TEST(PreprocessMacro, UndefRemovesAMacro) {
  Prep r;
  r.text("#define A 1\nA\n#undef A\nA\n#undef NEVER_DEFINED\n");
  EXPECT_EQ(r.spelled(), "1 A");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessMacro, PastedTokenIsRelexedAndRescanned) {
  Prep r;
  r.text("#define cat(a, b) a ## b\n#define xy 42\ncat(x, y) cat(<, <=) cat(1, .5f) cat(+, +)\n");
  EXPECT_EQ(r.spelled(), "42 <<= 1.5f ++");
  ASSERT_GE(r.result.tokens.size(), 4u);
  EXPECT_EQ(r.result.tokens[1].kind, Tok::ShlAssign);
  EXPECT_EQ(r.result.tokens[2].kind, Tok::FloatLiteral);
  EXPECT_EQ(r.result.tokens[3].kind, Tok::PlusPlus);
  // Made text lives in the result's arena.
  bool inArena = false;
  for (const std::string& s : *r.result.arena) inArena |= s.data() == r.result.tokens[1].text.data();
  EXPECT_TRUE(inArena);
}

TEST(PreprocessMacro, InvalidPasteIsAnError) {
  Prep r;
  r.text("#define cat(a, b) a ## b\ncat(+, -) cat(x, ;)\n");
  EXPECT_EQ(r.codes(), (std::vector<std::string>{"C0100", "C0100"}));
  EXPECT_EQ(r.message(), "pasting '+' and '-' does not give a valid token");
  EXPECT_EQ(r.spelled(), "+ - x ;");  // both operands stay
}

TEST(PreprocessMacro, StringizeEscapesStringsAndFoldsWhiteSpace) {
  Prep r;
  r.text("#define s(x) #x\ns(  a   \"q\\\"\\\\\"\n  b  ) s(\"\")\n");
  EXPECT_EQ(r.spelled(), "\"a \\\"q\\\\\\\"\\\\\\\\\\\" b\" \"\\\"\\\"\"");
  EXPECT_EQ(r.result.tokens[0].kind, Tok::StringLiteral);
}

TEST(PreprocessMacro, WrongArgumentCountIsC0104) {
  Prep r;
  r.text("#define f(a, b) a\n#define g() 1\nf(1) f(1, 2, 3) g(1) f((1, 2), 3)\n");
  EXPECT_EQ(r.codes(), (std::vector<std::string>{"C0104", "C0104", "C0104"}));
  EXPECT_EQ(r.message(), "macro 'f' expects 2 arguments but 1 was given");
  ASSERT_EQ(r.diags.all()[0].notes.size(), 1u);
  EXPECT_EQ(r.diags.all()[0].notes[0].location.line, 1u);
  EXPECT_EQ(r.diags.all()[1].message, "macro 'f' expects 2 arguments but 3 were given");
  EXPECT_EQ(r.diags.all()[2].message, "macro 'g' expects 0 arguments but 1 was given");
  EXPECT_EQ(r.spelled(), "( 1 , 2 )");  // a wrong invocation is dropped
}

TEST(PreprocessMacro, UnterminatedArgumentListIsC0104) {
  Prep r;
  r.text("#define f(a) a\nint x;\nf(1, (2)\n");
  EXPECT_EQ(r.codes(), std::vector<std::string>{"C0104"});
  EXPECT_EQ(r.message(), "unterminated argument list invoking macro 'f'");
  EXPECT_EQ(r.diags.all()[0].location.line, 3u);
  EXPECT_EQ(r.spelled(), "int x ;");
}

TEST(PreprocessMacro, MalformedDefinitionsAreC0100) {
  const char* cases[][2] = {
      {"#define\n", "#define needs a macro name"},
      {"#define 3 x\n", "macro name must be an identifier"},
      {"#define f(x, x) x\n", "duplicate macro parameter 'x'"},
      {"#define f(x y) x\n", "expected ',' or ')' in a macro parameter list"},
      {"#define f(x\n", "expected ',' or ')' in a macro parameter list"},
      {"#define f(..., x) x\n", "expected ')' after '...' in a macro parameter list"},
      {"#define f(x) #y\n", "'#' is not followed by a macro parameter"},
      {"#define a ## b\n", "'##' cannot appear at either end of a macro body"},
      {"#define a b ##\n", "'##' cannot appear at either end of a macro body"},
      {"#define v(x) __VA_ARGS__\n", "'__VA_ARGS__' can only appear in the body of a variadic macro"},
      {"#define f(__VA_ARGS__) 1\n", "'__VA_ARGS__' cannot be a macro parameter name"},
      {"#define defined 1\n", "'defined' cannot be used as a macro name"},
      {"#define __LINE__ 1\n", "cannot redefine the built-in macro '__LINE__'"},
      {"#undef __FILE__\n", "cannot undefine '__FILE__'"},
      {"#undef 1\n", "#undef needs a macro name"},
  };
  for (auto& c : cases) {
    Prep r;
    r.text(c[0]);
    EXPECT_EQ(r.codes(), std::vector<std::string>{"C0100"}) << c[0];
    EXPECT_EQ(r.message(), c[1]) << c[0];
  }
  // An object-like macro may have '#' in its body: it is only an operator in function-like ones.
  Prep ok;
  ok.text("#define h # x\nh\n");
  EXPECT_TRUE(ok.clean());
  EXPECT_EQ(ok.spelled(), "# x");
}

TEST(PreprocessMacro, ExpansionRemembersTheOutermostUse) {
  Prep r;
  r.text("#define inner(v) (v + one)\n#define one 1\n#define outer(v) inner(v)\n\n  outer(k) after\n");
  // ( k + 1 ) after
  ASSERT_EQ(r.result.tokens.size(), 7u);
  for (size_t i = 0; i < 5; ++i) {
    const Token& t = r.result.tokens[i];
    ASSERT_TRUE(t.expansion.valid()) << i;
    SourceLocation use = r.sm.resolve(t.expansion);
    EXPECT_EQ(use.line, 5u);
    EXPECT_EQ(use.column, 3u);
    EXPECT_EQ(r.sm.resolve(t.where()).line, 5u);
  }
  // `loc` is where each token is spelled: '(' in inner's body, k in the use, 1 in one's body.
  EXPECT_EQ(r.sm.resolve(r.result.tokens[0].loc).line, 1u);
  EXPECT_EQ(r.sm.resolve(r.result.tokens[1].loc).line, 5u);
  EXPECT_EQ(r.sm.resolve(r.result.tokens[3].loc).line, 2u);
  EXPECT_FALSE(r.result.tokens[5].expansion.valid());
  EXPECT_TRUE(r.result.tokens[0].atLineStart);
  EXPECT_FALSE(r.result.tokens[1].atLineStart);
}

TEST(PreprocessMacro, LineAndFileAreThoseOfTheUse) {
  Prep r;
  r.text("#define HERE __LINE__ __FILE__\n#define call(x) x\n__LINE__\nHERE\ncall(\n\n__LINE__)\n",
         {}, "dir/shader.cg");
  EXPECT_EQ(r.spelled(), "3 4 \"dir/shader.cg\" 5");
  EXPECT_EQ(r.result.tokens[0].kind, Tok::IntLiteral);
  EXPECT_EQ(r.result.tokens[2].kind, Tok::StringLiteral);
}

TEST(PreprocessMacro, FileNameIsQuotedWithEscapes) {
  Prep r;
  r.text("__FILE__\n", {}, "C:\\shaders\\a\"b.cg");
  EXPECT_EQ(r.spelled(), "\"C:\\\\shaders\\\\a\\\"b.cg\"");
}

TEST(PreprocessMacro, CgvkIsPredefined) {
  Prep r;
  r.text("#ifdef __cgvk__\n__cgvk__\n#endif\n");
  EXPECT_EQ(r.spelled(), "1");
}

TEST(PreprocessMacro, CommandLineDefinesApplyInOrder) {
  PreprocessOptions o;
  o.defines = {{"A", "1"}, {"V", "a + b"}, {"E", ""}, {"B", "2"}, {"B", "", true}, {"F(x)", "[x]"}, {"__cgvk__", "", true}};
  Prep r;
  r.text("A V E B F(3) __cgvk__\n", o);
  EXPECT_EQ(r.spelled(), "1 a + b B [ 3 ] __cgvk__");
  EXPECT_TRUE(r.clean()) << r.message();
}

TEST(PreprocessMacro, CommandLineDefineWithAnInvalidNameIsC0100) {
  PreprocessOptions o;
  o.defines = {{"1X", "1"}, {"A B", "1"}, {"OK", "2"}, {"F(x)", "", true}};
  Prep r;
  r.text("OK\n", o);
  EXPECT_EQ(r.codes(), (std::vector<std::string>{"C0100", "C0100", "C0100"}));
  EXPECT_EQ(r.message(), "'1X' is not a valid macro name for -D or -U");
  EXPECT_EQ(r.spelled(), "2");
}

TEST(PreprocessMacro, CommandLineValueCannotInjectDirectives) {
  PreprocessOptions o;
  o.defines = {{"A", "1\n#define B 2"}, {"C", "x\\"}};
  Prep r;
  r.text("A B\n", o);
  // The value stays on one line, so "#define B 2" is part of A's body.
  EXPECT_EQ(r.spelled(), "1 # define B 2 B");
}

TEST(PreprocessMacro, DirectivesInsideArgumentsAreCarriedOut) {
  // Undefined in C99 (6.10.3p11); GCC and Clang carry them out, and so do we.
  Prep r;
  r.text("#define f(x) [x]\nf(1\n#ifdef NOPE\n2\n#else\n3\n#endif\n)\n");
  EXPECT_EQ(r.spelled(), "[ 1 3 ]");
  EXPECT_TRUE(r.clean());
}

TEST(PreprocessMacro, EmptyExpansionPassesItsSpacingOn) {
  Prep r;
  r.text("#define E\na E+b\n");
  ASSERT_EQ(r.result.tokens.size(), 4u);
  EXPECT_TRUE(r.result.tokens[1].leadingSpace);  // '+' took E's space
}

// A file with no directive and no macro name is its own output: the
// lexer's tokens, every field the same. A macro's name (a -D one or
// __LINE__), _Pragma or a directive anywhere sends the file through the
// expander.
TEST(PreprocessMacro, FileWithoutDirectivesOrMacrosIsItsTokens) {
  std::string source = test::readFile(test::sourcePath("samples/keyframe/C6E4v_litKeyFrame.cg"));
  ASSERT_FALSE(source.empty());
  Prep r;
  r.text(source);
  EXPECT_TRUE(r.clean());
  SourceManager sm;
  DiagList diags(sm);
  std::vector<Token> lexed = lex(sm, sm.add("t.cg", source), diags);
  ASSERT_EQ(r.result.tokens.size(), lexed.size());
  for (size_t i = 0; i < lexed.size(); ++i) {
    const Token &a = r.result.tokens[i], &b = lexed[i];
    EXPECT_TRUE(a.kind == b.kind && a.text == b.text && a.loc.offset == b.loc.offset && a.leadingSpace == b.leadingSpace &&
                a.atLineStart == b.atLineStart)
        << i << ": " << a.text << " vs " << b.text;
  }

  PreprocessOptions o;
  o.defines = {{"N", "2"}};
  Prep d;
  d.text("float x = N + 1;\n", o);
  EXPECT_EQ(d.spelled(), "float x = 2 + 1 ;");
  Prep line;
  line.text("float x = 1;\nfloat y = __LINE__;\n");
  EXPECT_EQ(line.spelled(), "float x = 1 ; float y = 2 ;");
  Prep pragma;
  pragma.text("float x = 1; _Pragma(\"pack_matrix(row_major)\") float y;\n");
  EXPECT_EQ(pragma.spelled(), "float x = 1 ; float y ;");
  EXPECT_EQ(pragma.result.pragmas.size(), 1u);
  Prep late;
  late.text("float x = A;\n#define A 3\nfloat y = A;\n");
  EXPECT_EQ(late.spelled(), "float x = A ; float y = 3 ;");
}

}  // namespace
}  // namespace cgvk
