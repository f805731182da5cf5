// One case per diagnostic code: a program, the line the diagnostic must point
// at, and words its message must contain. The last test checks that every
// code of grammar/diagnostics.def has a case here and a row in docs/diagnostics.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "cgvk/compiler.h"
#include "diag/diag.h"
#include "support/files.h"

namespace cgvk {
namespace {

struct Case {
  const char* code;
  const char* source;
  uint32_t line;
  const char* words;
  Stage stage = Stage::Vertex;
};

// A vertex program body the cases below extend.
#define ENTRY "float4 main(float4 p : POSITION) : POSITION {\n"

const Case kCases[] = {
    {"C0000", ENTRY "  return p +;\n}\n", 2, "syntax error"},
    {"C0001", ENTRY "  return p; /* never closed\n}\n", 2, "unterminated comment"},
    {"C0002", ENTRY "#include \"unterminated\n  return p;\n}\n", 2, "unterminated string"},
    {"C0003", ENTRY "  return p @ p;\n}\n", 2, "invalid character"},
    {"C0004", ENTRY "  return p * 1.5.5;\n}\n", 2, "malformed"},
    {"C0101", "#error stop here\n" ENTRY "  return p;\n}\n", 1, "stop here"},
    {"C0102", "#include \"no_such_file.cgh\"\n" ENTRY "  return p;\n}\n", 1, "no_such_file.cgh"},
    {"C0103", "#if 1\n" ENTRY "  return p;\n}\n", 1, "#if"},
    {"C0104", "#define F(a, b) a\n" ENTRY "  return F(p);\n}\n", 3, "argument"},
    {"C0109", "#define A 1\n#undef A junk\n" ENTRY "  return p;\n}\n", 2, "extra tokens"},
    {"C0107", "#frobnicate\n" ENTRY "  return p;\n}\n", 1, "frobnicate"},
    {"C1008", ENTRY "  return q;\n}\n", 2, "undefined variable 'q'"},
    {"C1009", ENTRY "  float a; float a;\n  return p;\n}\n", 2, "redefinition of 'a'"},
    {"C1010", ENTRY "  Missing m;\n  return p;\n}\n", 2, "Missing"},
    {"C1011", ENTRY "  return frob(p);\n}\n", 2, "undefined function 'frob'"},
    {"C1012", "struct S { float a; };\n" ENTRY "  S s; s.b = 1;\n  return p;\n}\n", 3, "'b' is not a member"},
    {"C1013", ENTRY "  return p.xyzq;\n}\n", 2, "invalid swizzle"},
    {"C1014", ENTRY "  p.xx = float2(1, 2);\n  return p;\n}\n", 2, "l-value"},
    {"C1020", ENTRY "  float4x4 m; return m + p;\n}\n", 2, "incompatible types"},
    {"C1021", ENTRY "  int n = 3; float a[n];\n  return p;\n}\n", 2, "positive integer constant"},
    {"C1022", ENTRY "  float f; return f[0];\n}\n", 2, "cannot be indexed"},
    {"C1023", ENTRY "  return float4(p.xy, 1);\n}\n", 2, "needs 4 components, got 3"},
    {"C1024", ENTRY "  if (p) return p;\n  return p;\n}\n", 2, "condition"},
    {"C1102", "float f(float4x4 m) { return 1; }\n" ENTRY "  return f(p);\n}\n", 3, "parameter 1"},
    {"C1103", "float f(float a, float b) { return a; }\n" ENTRY "  return f(1);\n}\n", 3, "too few"},
    {"C1104", "float f(float a) { return a; }\n" ENTRY "  return f(1, 2);\n}\n", 3, "too many"},
    {"C1110", "float f(float a) { a = 1; }\n" ENTRY "  return p;\n}\n", 1, "no return statement"},
    {"C1111", "void f() { return 1; }\n" ENTRY "  return p;\n}\n", 1, "returns a value"},
    {"C1115", ENTRY "  return mul(p, p.xyz);\n}\n", 2, "no compatible overloaded function"},
    {"C1116", "float f(int a, float b) { return 1; }\nfloat f(int a, half b) { return 2; }\n" ENTRY
              "  return f(1, 1);\n}\n", 4, "ambiguous"},
    {"C1120", "float g(float x);\nfloat f(float x) { return g(x); }\nfloat g(float x) { return f(x); }\n" ENTRY
              "  return p * f(1);\n}\n", 3, "recursive"},
    {"C1121", ENTRY "  break;\n  return p;\n}\n", 2, "outside a loop"},
    {"C1122", ENTRY "  discard;\n  return p;\n}\n", 2, "fragment programs"},
    {"C3001", "float4 other(float4 p : POSITION) : POSITION { return p; }\n", 1, "entry point 'main' not found"},
    {"C3002", "float4 main(float4 p : FROBNICATE) : POSITION {\n  return p;\n}\n", 1, "unknown semantic 'FROBNICATE'"},
    {"C3003", "void main(float4 p : POSITION, out float4 a : COLOR0, out float4 b : COLOR0, out float4 o : POSITION) {\n"
              "  a = p; b = p; o = p;\n}\n", 1, "both bound to COLOR0"},
    {"C3004", "float4 main(float4 p : POSITION, out float d : DEPTH) : POSITION {\n  d = 0; return p;\n}\n", 1,
     "not available for a vertex program output"},
    {"C3005", "void main(float4 c : COLOR0, out float4 o) {\n  o = c;\n}\n", 1, "no semantic", Stage::Fragment},
    {"C3006", "void main(float4 p : POSITION, out float4 c : COLOR) {\n  c = p;\n}\n", 1, "no POSITION"},
    {"C3007", ENTRY "  switch (1) { }\n  return p;\n}\n", 2, "switch"},
    {"CV102", "uniform float k;\nfloat4 main(float4 p : POSITION,\n            uniform float g = k * 2) : POSITION {\n"
              "  return p * g;\n}\n", 3, "default of uniform 'g' is not a compile-time constant"},
    {"CV103", "uniform float4 far : BUFFER[16];\nfloat4 main(float4 p : POSITION) : POSITION {\n  return p + far;\n}\n", 1,
     "buffers are numbered 0 to 15"},
    {"CV110", ENTRY "  emitVertex(p : POSITION);\n  return p;\n}\n", 2, "only available in geometry programs"},
    {"CV111", "void main(AttribArray<float4> p : POSITION) {\n  emitVertex(p[0] : POSITION);\n}\n", 1,
     "names no input primitive", Stage::Geometry},
    {"CV112", "TRIANGLE void main(AttribArray<float4> p : POSITION) {\n"
              "  for (int i = 0; i < 1025; i++) emitVertex(p[0] : POSITION);\n}\n", 1,
     "emits 1025 vertices; Vulkan devices emit at most 1024", Stage::Geometry},
    {"CV113", "TRIANGLE void main(AttribArray<float4> p : POSITION) {\n  float4 q = p[0];\n  emitVertex(q);\n}\n",
     3, "has no semantic", Stage::Geometry},
    {"CV114", "TRIANGLE void main(float4 p : POSITION) {\n  emitVertex(p : POSITION);\n}\n", 1,
     "declare it AttribArray<float4>", Stage::Geometry},
    {"CV115", "void main(in AttribArray<float4> p : POSITION, out float4 o : POSITION) {\n  o = p[0];\n}\n", 1,
     "names no patch size", Stage::TessControl},
    {"CV116", "PATCH_40\nvoid main(in AttribArray<float4> p : POSITION, out float4 o : POSITION) {\n  o = p[0];\n}\n", 1,
     "a patch has 1 to 32 control points", Stage::TessControl},
    {"CV117", "PATCH_3\nfloat4 main(float3 c : TESSCOORD, AttribArray<float4> p : POSITION) : POSITION {\n"
              "  return p[0] * c.x;\n}\n", 2, "names no domain", Stage::TessEval},
    {"CV118", "PATCH_3 ORDER_CW\nvoid main(in AttribArray<float4> p : POSITION, out float4 o : POSITION) {\n"
              "  o = p[0];\n}\n", 1, "is an evaluation program's winding", Stage::TessControl},
    {"CV119", "TRIANGLES PATCH_3\nfloat4 main(float3 c : TESSCOORD, float4 p : POSITION) : POSITION {\n"
              "  return p * c.x;\n}\n", 2, "declare it AttribArray<float4>", Stage::TessEval},
    {"C7011", ENTRY "  float3 v = p;\n  return p;\n}\n", 2, "truncates"},
    {"CV100", ENTRY "  return fract(p);\n}\n", 2, "Cg calls it frac"},
    {"CV101", ENTRY "  int i = (int)p.x;\n  return p * bitfieldExtract(i, 30, 4);\n}\n", 3, "offset 30 and count 4"},
};

TEST(Diagnostics, EachCodeHasItsMessageAndLine) {
  for (const Case& c : kCases) {
    CompileOptions o;
    o.stage = c.stage;
    CompileResult r = compile(c.source, "case.cg", o);
    const Diagnostic* found = nullptr;
    for (const Diagnostic& d : r.diagnostics)
      if (d.code == c.code) { found = &d; break; }
    ASSERT_NE(found, nullptr) << c.code << " not reported; got:\n"
                              << renderDiagnostics(r.diagnostics, DiagnosticFormat::Cgc);
    EXPECT_EQ(found->location.line, c.line) << c.code << ": " << found->message;
    EXPECT_NE(found->message.find(c.words), std::string::npos) << c.code << ": " << found->message;
    EXPECT_FALSE(found->internal) << c.code;
    if (found->severity == Severity::Error) {
      EXPECT_TRUE(r.spirv.empty()) << c.code << " still produced a module";
    }
  }
}

TEST(Diagnostics, EveryCodeIsTestedAndDocumented) {
  std::set<std::string> tested;
  for (const Case& c : kCases) tested.insert(c.code);
  const std::string text = test::readFile(test::sourcePath("docs/diagnostics.md"));
  ASSERT_FALSE(text.empty()) << "docs/diagnostics.md is missing";
  size_t n = 0;
  const DiagInfo* table = diagTable(&n);
  // Codes tested elsewhere: limits (robustness tests), internal errors, unreadable files (cgc tests),
  // the effect reader's (effects_test.cpp, one case each).
  const std::set<std::string> elsewhere = {"C0100", "C0105", "C0106", "C0108", "C5041", "C7012", "C7013",
                                           "C7014", "CV001", "CV900", "CV200", "CV201", "CV202", "CV203",
                                           "CV204", "CV205", "CV206", "CV207"};
  for (size_t i = 0; i < n; ++i) {
    std::string code = table[i].code;
    EXPECT_NE(text.find("| " + code + " |"), std::string::npos) << code << " is not in docs/diagnostics.md";
    if (!elsewhere.count(code)) {
      EXPECT_TRUE(tested.count(code)) << code << " has no case in kCases";
    }
    EXPECT_TRUE(tested.count(code) || elsewhere.count(code)) << code;
  }
}

TEST(Diagnostics, SeveralErrorsInOneRun) {
  CompileResult r = compile(ENTRY "  float a = x;\n  float b = y;\n  return z;\n}\n", "many.cg", {});
  std::vector<uint32_t> lines;
  for (auto& d : r.diagnostics)
    if (d.code == "C1008") lines.push_back(d.location.line);
  EXPECT_EQ(lines, (std::vector<uint32_t>{2, 3, 4}));
}

// The stage's rules are checked where the entry reaches a use, before any
// code is generated: a vertex program's ddx, discard and texture bias are
// reported beside an error of its interface (an unknown semantic), which
// stops the compile before lowering; a helper nothing calls may use them.
TEST(Diagnostics, StageErrorsBesideInterfaceErrors) {
  const char* source =
      "sampler2D s;\n"
      "float4 unused(float4 p) { discard; return ddx(p); }\n"
      "float4 helper(float4 p) { if (p.x < 0) discard; return tex2Dbias(s, p); }\n"
      "float4 main(float4 p : FROBNICATE) : POSITION {\n"
      "  return ddx(p) + helper(p);\n"
      "}\n";
  CompileResult r = compile(source, "stage.cg", {});
  std::vector<std::string> got;
  for (const Diagnostic& d : r.diagnostics) {
    got.push_back(d.code + ":" + std::to_string(d.location.line));
    EXPECT_FALSE(d.internal) << d.message;
  }
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<std::string>{"C1122:3", "C3002:4", "C3004:3", "C3004:5"}));
  EXPECT_TRUE(r.spirv.empty());
}

TEST(Diagnostics, RenderedInCgcClangAndJsonFormats) {
  CompileResult r = compile(ENTRY "  return q;\n}\n", "f.cg", {});
  EXPECT_EQ(renderDiagnostics(r.diagnostics, DiagnosticFormat::Cgc), "f.cg(2) : error C1008: undefined variable 'q'\n");
  EXPECT_EQ(renderDiagnostics(r.diagnostics, DiagnosticFormat::Clang),
            "f.cg:2:10: error: undefined variable 'q' [C1008]\n  return q;\n         ^\n");
  std::string json = renderDiagnostics(r.diagnostics, DiagnosticFormat::Json);
  EXPECT_NE(json.find("\"code\": \"C1008\""), std::string::npos);
  EXPECT_NE(json.find("\"column\": 10"), std::string::npos);
}

}  // namespace
}  // namespace cgvk
