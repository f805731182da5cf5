// Hostile input through cgvk::compile (issue 9, docs/robustness.md): broken
// and binary sources, includes that misbehave, the seed program cut off at
// every token, and the inputs the fuzzers once crashed on
// (tests/fuzz/regressions/). Each ends with error diagnostics or a module
// that passes spirv-val; never a crash, an exception or an internal error.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <spirv-tools/libspirv.hpp>
#include <string>
#include <thread>
#include <vector>

#include "cgvk/compiler.h"
#include "diag/diag.h"
#include "lex/lexer.h"
#include "support/files.h"

namespace cgvk {
namespace {

namespace fs = std::filesystem;

const std::string kProgram = "float4 main(float4 p : POSITION) : POSITION { return p; }\n";

// A folder for files that include one another, removed at the program's end.
fs::path scratch() {
  static const test::TempDir dir("robustness");
  return dir.root();
}

// Checks what every compile must give, whatever its input: no internal
// error, every diagnostic with a code and a message, renderable in every
// format, and a module only without errors, one that passes spirv-val.
void checkResult(const CompileResult& r, const std::string& what) {
  for (const Diagnostic& d : r.diagnostics) {
    EXPECT_FALSE(d.internal) << what << ": " << d.message;
    EXPECT_FALSE(d.code.empty()) << what << ": " << d.message;
    EXPECT_FALSE(d.message.empty()) << what << ": " << d.code;
  }
  for (DiagnosticFormat f : {DiagnosticFormat::Cgc, DiagnosticFormat::Clang, DiagnosticFormat::Json})
    EXPECT_NO_THROW((void)renderDiagnostics(r.diagnostics, f)) << what;
  if (hasErrors(r.diagnostics)) {
    EXPECT_TRUE(r.spirv.empty()) << what;
  } else if (!r.spirv.empty()) {
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_0);
    EXPECT_TRUE(tools.Validate(r.spirv)) << what;
  }
}

struct Outcome {
  CompileResult r;
  std::vector<std::string> errors;
  std::string text;
};

Outcome compileAs(const std::string& source, const std::string& entry = "main", Stage stage = Stage::Vertex,
                  const std::string& file = "hostile.cg") {
  CompileOptions o;
  o.entry = entry;
  o.stage = stage;
  Outcome out{compile(source, file, o), {}, {}};
  checkResult(out.r, file);
  for (const Diagnostic& d : out.r.diagnostics)
    if (d.severity == Severity::Error) out.errors.push_back(d.code);
  out.text = renderDiagnostics(out.r.diagnostics, DiagnosticFormat::Cgc);
  return out;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  for (const std::string& x : v)
    if (x == s) return true;
  return false;
}

// ---- The hostile-input corpus: each source must fail with `code`.
struct Hostile {
  const char* name;
  std::string source;
  const char* code;
};

std::vector<Hostile> hostileCorpus() {
  using namespace std::string_literals;
  return {
      {"unterminated block comment", kProgram + "/* never closed", "C0001"},
      {"unterminated comment in a directive", "#define X /* open\n" + kProgram, "C0001"},
      {"unterminated comment in a skipped group", "#if 0\n/* open\n#endif\n" + kProgram, "C0001"},
      {"unterminated string", "#pragma message \"never closed\n" + kProgram, "C0002"},
      {"unterminated string at the end", kProgram + "\"", "C0002"},
      {"unterminated #if", "#if 1\n" + kProgram, "C0103"},
      {"unterminated #ifdef in a skipped group", "#ifdef NOPE\n#if 1\n#endif\n" + kProgram, "C0103"},
      {"unterminated #else", "#if 0\n#else\n" + kProgram, "C0103"},
      {"#endif without #if", "#endif\n" + kProgram, "C0100"},
      {"#else without #if", "#else\n" + kProgram, "C0100"},
      {"NUL byte in the code", "float4 main(float4 p : POSITION) : POSITION { return\0 p; }\n"s, "C0003"},
      {"NUL bytes only", std::string(64, '\0'), "C0003"},
      {"invalid UTF-8 in the code", "float4 main(float4 p : POSITION) : POSITION { return p\xff\xfe; }\n", "C0003"},
      {"truncated UTF-8 sequence at the end", kProgram + "\xe2\x82", "C0003"},
      {"overlong UTF-8 encoding", kProgram + "\xc0\xaf", "C0003"},
      {"UTF-8 in an identifier", "float4 m\xc3\xa4in(float4 p : POSITION) : POSITION { return p; }\n", "C0003"},
      {"invalid UTF-8 in a string", "#error \"\xff\xfe\"\n" + kProgram, "C0101"},
      {"undefined function-like macro in #if", "#if F(1)\n#endif\n" + kProgram, "C0100"},
      {"#if with no expression", "#if\n#endif\n" + kProgram, "C0100"},
      {"#if dividing by zero", "#if 1 / 0\n#endif\n" + kProgram, "C0100"},
      {"#if with an unbalanced parenthesis", "#if (1\n#endif\n" + kProgram, "C0100"},
      {"#include of nothing", "#include\n" + kProgram, "C0100"},
      {"#include of a missing file", "#include \"no/such/file.cgh\"\n" + kProgram, "C0102"},
      {"#include of a folder", "#include \"/\"\n" + kProgram, "C0102"},
      {"#define without a name", "#define\n" + kProgram, "C0100"},
      {"macro call never closed", "#define F(x) x\nF(1\n" + kProgram, "C0104"},
      {"#line with a huge number", "#line 99999999999999999999\n" + kProgram, "C0100"},
      {"only an opening brace", "{", "C0000"},
      {"a lone entry header", "float4 main(float4 p : POSITION) : POSITION", "C0000"},
      {"binary garbage", "\x7f" "ELF\x02\x01\x01\0\0\0\0\0\0\0\0\0\x03\0>\0"s, "C0003"},
  };
}

TEST(Robustness, HostileInputsEndInTheirDiagnostic) {
  for (const Hostile& h : hostileCorpus()) {
    Outcome o = compileAs(h.source);
    EXPECT_FALSE(o.r.ok()) << h.name;
    EXPECT_TRUE(contains(o.errors, h.code)) << h.name << ": expected " << h.code << ", got\n" << o.text;
  }
}

TEST(Robustness, HostileInputsAlsoFailAsFragmentPrograms) {
  for (const Hostile& h : hostileCorpus()) {
    Outcome o = compileAs(h.source, "main", Stage::Fragment);
    EXPECT_FALSE(o.r.ok()) << h.name;
    EXPECT_FALSE(o.errors.empty()) << h.name;
  }
}

TEST(Robustness, UndefinedMacrosInIfAreZero) {
  // C99 6.10.1p4: an identifier left after macro replacement is 0.
  Outcome o = compileAs("#if UNDEFINED_MACRO || UNDEFINED_MACRO > 3\n#error taken\n#endif\n" + kProgram);
  EXPECT_TRUE(o.r.ok()) << o.text;
}

TEST(Robustness, ByteOrderMarkIsSkipped) {
  Outcome o = compileAs("\xEF\xBB\xBF" + kProgram);
  EXPECT_TRUE(o.r.ok()) << o.text;
  Outcome directive = compileAs("\xEF\xBB\xBF#define P p\n" + std::string("float4 main(float4 p : POSITION) : POSITION { return P; }\n"));
  EXPECT_TRUE(directive.r.ok()) << directive.text;
}

TEST(Robustness, ByteOrderMarkElsewhereIsAnError) {
  Outcome o = compileAs(kProgram + "\xEF\xBB\xBF");
  EXPECT_TRUE(contains(o.errors, "C0003")) << o.text;
}

TEST(Robustness, InvalidUtf8InCommentsIsIgnored) {
  Outcome o = compileAs("// \xff\xfe\xc0\n/* \x80\x81 */\n" + kProgram);
  EXPECT_TRUE(o.r.ok()) << o.text;
}

TEST(Robustness, DiagnosticsWithInvalidUtf8RenderAsJson) {
  Outcome o = compileAs("float4 \xff(float4 p : POSITION) : POSITION { return p; }\n", "main", Stage::Vertex,
                        "bad\xff\xfe.cg");
  ASSERT_FALSE(o.errors.empty());
  std::string json = renderDiagnostics(o.r.diagnostics, DiagnosticFormat::Json);
  EXPECT_NE(json.find("\xEF\xBF\xBD"), std::string::npos) << json;  // U+FFFD stands for the bad bytes
}

TEST(Robustness, SelfIncludingFileIsACycle) {
  fs::path self = scratch() / "self.cg";
  std::ofstream(self) << "#include \"self.cg\"\n" << kProgram;
  CompileOptions o;
  CompileResult r = compileFile(self.string(), o);
  checkResult(r, "self.cg");
  ASSERT_TRUE(hasErrors(r.diagnostics));
  EXPECT_EQ(r.diagnostics[0].code, "C0108");
  EXPECT_NE(r.diagnostics[0].message.find("#include cycle"), std::string::npos) << r.diagnostics[0].message;
}

TEST(Robustness, MutuallyIncludingFilesAreACycle) {
  fs::path a = scratch() / "ping.cgh", b = scratch() / "pong.cgh", main = scratch() / "pingpong.cg";
  std::ofstream(a) << "#include \"pong.cgh\"\n";
  std::ofstream(b) << "#include \"ping.cgh\"\n";
  std::ofstream(main) << "#include \"ping.cgh\"\n" << kProgram;
  CompileResult r = compileFile(main.string(), CompileOptions{});
  checkResult(r, "pingpong.cg");
  ASSERT_TRUE(hasErrors(r.diagnostics));
  EXPECT_EQ(r.diagnostics[0].code, "C0108");
}

TEST(Robustness, UnguardedIncludesThatDefineEndInTheIncludeLimit) {
  // Each entry defines a new macro, so no cycle is seen: the depth limit ends it.
  fs::path a = scratch() / "counter.cgh", main = scratch() / "counter.cg";
  std::ofstream(a) << "#define X __LINE__\n#undef X\n#include \"counter.cgh\"\n";
  std::ofstream(main) << "#include \"counter.cgh\"\n" << kProgram;
  CompileResult r = compileFile(main.string(), CompileOptions{});
  checkResult(r, "counter.cg");
  ASSERT_TRUE(hasErrors(r.diagnostics));
  EXPECT_EQ(r.diagnostics[0].code, "C0108");
}

TEST(Robustness, IncludingAnEndlessDeviceIsRefused) {
  // /dev/zero never ends: reading stops at the source size limit, and the
  // file counts as one that cannot be read.
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  Outcome o = compileAs("#include \"/dev/zero\"\n" + kProgram);
  EXPECT_TRUE(contains(o.errors, "C0102")) << o.text;
}

TEST(Robustness, CompilingAnEndlessDeviceEndsInTheSizeLimit) {
  if (!fs::exists("/dev/zero")) GTEST_SKIP() << "no /dev/zero";
  CompileResult r = compileFile("/dev/zero", CompileOptions{});
  checkResult(r, "/dev/zero");
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_EQ(r.diagnostics[0].code, "C0108");
}

TEST(Robustness, MissingFileIsAnError) {
  CompileResult r = compileFile((scratch() / "does-not-exist.cg").string(), CompileOptions{});
  checkResult(r, "does-not-exist.cg");
  ASSERT_EQ(r.diagnostics.size(), 1u);
  EXPECT_EQ(r.diagnostics[0].code, "CV001");
}

TEST(Robustness, FolderAsInputIsAnError) {
  CompileResult r = compileFile(scratch().string(), CompileOptions{});
  checkResult(r, "a folder");
  EXPECT_TRUE(hasErrors(r.diagnostics));
}

// ---- The seed program cut off at every token, and with every token deleted.

struct SeedTokens {
  std::string text;
  std::vector<std::pair<uint32_t, uint32_t>> spans;  // each token's [begin, end) offsets
};

SeedTokens seedTokens(const std::string& path) {
  SeedTokens s;
  s.text = test::readFile(path);
  SourceManager sm;
  DiagList diags(sm);
  uint32_t file = sm.add(path, s.text);
  for (const Token& t : lex(sm, file, diags))
    if (t.kind != Tok::Eof)
      s.spans.emplace_back(t.loc.offset, t.loc.offset + static_cast<uint32_t>(t.text.size()));
  EXPECT_FALSE(diags.hasErrors());
  return s;
}

TEST(Robustness, SeedProgramCutOffAtEveryTokenIsAnError) {
  const std::string path = test::sourcePath("samples/keyframe/C6E4v_litKeyFrame.cg");
  SeedTokens seed = seedTokens(path);
  ASSERT_GT(seed.spans.size(), 200u);
  Outcome whole = compileAs(seed.text, "C6E4v_litKeyFrame");
  ASSERT_TRUE(whole.r.ok()) << whole.text;
  // Every prefix ending after a token (the last one is the whole program less
  // its closing brace) and every prefix ending inside a token.
  for (size_t i = 0; i + 1 < seed.spans.size(); ++i) {
    auto [begin, end] = seed.spans[i];
    for (uint32_t cut : {end, begin + (end - begin) / 2}) {
      if (cut == begin) continue;
      Outcome o = compileAs(seed.text.substr(0, cut), "C6E4v_litKeyFrame");
      EXPECT_FALSE(o.r.ok()) << "cut at byte " << cut << " (token " << i << ")";
      EXPECT_FALSE(o.errors.empty()) << "cut at byte " << cut;
    }
  }
}

TEST(Robustness, SeedProgramWithAnyTokenDeletedDoesNotCrash) {
  const std::string path = test::sourcePath("samples/keyframe/C6E4v_litKeyFrame.cg");
  SeedTokens seed = seedTokens(path);
  size_t failed = 0;
  for (auto [begin, end] : seed.spans) {
    std::string text = seed.text.substr(0, begin) + " " + seed.text.substr(end);
    Outcome o = compileAs(text, "C6E4v_litKeyFrame");  // checkResult is the oracle
    failed += o.r.ok() ? 0 : 1;
  }
  // Most deletions break the program; some (a comma in a parameter list's
  // end, a redundant parenthesis) may leave a valid one.
  EXPECT_GT(failed, seed.spans.size() / 2);
}

TEST(Robustness, EveryStatementOfTheSeedCutOffInsideTheFunctionDoesNotCrash) {
  // Cut each statement of the entry's body after each of its tokens, keeping
  // its ';' and the closing brace: the parser recovers inside a complete
  // function, and sema meets half-built statements (`float3 position;` is
  // valid, `oPosition = mul(modelViewProj;` is not).
  const std::string path = test::sourcePath("samples/keyframe/C6E4v_litKeyFrame.cg");
  SeedTokens seed = seedTokens(path);
  size_t lastBrace = seed.text.rfind('}');
  size_t bodyOpen = seed.text.rfind('{');
  ASSERT_LT(bodyOpen, lastBrace);
  size_t cuts = 0, failed = 0;
  for (auto [begin, end] : seed.spans) {
    if (begin <= bodyOpen || end > lastBrace) continue;
    // Drop the rest of the statement: up to (not including) its ';'.
    size_t semi = seed.text.find(';', end);
    if (semi == std::string::npos || semi >= lastBrace || seed.text[end] == ';') continue;
    std::string text = seed.text.substr(0, end) + seed.text.substr(semi);
    Outcome o = compileAs(text, "C6E4v_litKeyFrame");  // checkResult is the oracle
    ++cuts;
    failed += o.r.ok() ? 0 : 1;
  }
  EXPECT_GT(cuts, 50u);
  EXPECT_GT(failed, cuts / 2);
}

// ---- Inputs the fuzzers crashed on, compiled as the fuzz targets do.

TEST(Robustness, FuzzerRegressionsStayFixed) {
  fs::path dir = fs::path(test::sourcePath("tests/fuzz/regressions"));
  size_t n = 0;
  for (const char* target : {"preprocess_parse", "compile"}) {
    if (!fs::exists(dir / target)) continue;
    for (const auto& e : fs::directory_iterator(dir / target)) {
      std::string text = test::readFile(e.path().string());
      std::string what = e.path().filename().string();
      for (Stage stage : {Stage::Vertex, Stage::Fragment}) {
        CompileOptions o;
        o.stage = stage;
        CompileResult r = compile(text, "/nonexistent/fuzz.cg", o);
        checkResult(r, what);
        if (stage == Stage::Vertex && r.ok())
          for (VertexOutputMode m : {VertexOutputMode::TransformFeedback, VertexOutputMode::Compute}) {
            o.vertexMode = m;
            checkResult(compile(text, "/nonexistent/fuzz.cg", o), what);
            if (m != VertexOutputMode::Compute) continue;
            o.computeVertices = 4;  // the runtime's shape on CPU devices
            o.computeWideStores = true;
            o.computeLocalSize = 256;
            checkResult(compile(text, "/nonexistent/fuzz.cg", o), what);
            o.computeVertices = 0;
            o.computeWideStores = false;
            o.computeLocalSize = 0;
          }
      }
      ++n;
    }
  }
  EXPECT_GT(n, 0u) << "no regressions under " << dir;
}

// Each thread keeps its own AST blocks and token vectors for its next
// compile (syntax/node_arena.cpp, lex/lexer.cpp). Threads compiling at
// once, each several times and then exiting, get the module one thread
// alone gets: a program of a few lines and one of 3,000 (past the smallest
// kept vectors and many arena blocks).
TEST(Robustness, ThreadsCompilingAtOnceGetTheSameModules) {
  std::string big = "float4 main(float4 p : POSITION) : POSITION {\n  float a = p.x;\n";
  for (int i = 0; i < 3000; ++i) big += "  a = a * 0.5 + p.y * " + std::to_string(i % 7) + ";\n";
  big += "  return float4(a, p.yzw);\n}\n";
  const std::vector<std::string> sources = {kProgram, big};
  std::vector<std::vector<uint32_t>> expected;
  for (const std::string& s : sources) {
    CompileResult r = compile(s, "t.cg", {});
    ASSERT_TRUE(r.ok());
    expected.push_back(r.spirv);
  }
  constexpr int kThreads = 4, kRounds = 3;
  std::vector<int> mismatches(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int round = 0; round < kRounds; ++round)
        for (size_t i = 0; i < sources.size(); ++i)
          mismatches[t] += compile(sources[i], "t.cg", {}).spirv != expected[i];
    });
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

}  // namespace
}  // namespace cgvk
