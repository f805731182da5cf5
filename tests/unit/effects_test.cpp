// The effect reader (compiler/effects/): the Effect it builds from a .cgfx
// text, each value worked out by hand from the text; expressions evaluated
// again with a parameter's new value; the program a compile statement binds;
// and one case per effect diagnostic (CV200-CV207).
#include <gtest/gtest.h>

#include <string>

#include <filesystem>

#include "cgvk/compiler.h"
#include "effects/effect.h"
#include "support/files.h"

namespace cgvk::effects {
namespace {

EffectResult read(const std::string& text) { return readEffect(text, "t.cgfx", CompileOptions{}); }

const char* kEffect =
    "float4x4 Mvp : WORLDVIEWPROJECTION <string UIName = \"Transform\";>;\n"  // 1
    "int Mode = 3;\n"                                                         // 2
    "float Bias <float UIMin = -1; bool Hidden = true;> = 0.25;\n"            // 3
    "texture Tex;\n"                                                          // 4
    "sampler2D Samp = sampler_state { Texture = <Tex>; WrapS = ClampToEdge; };\n"  // 5
    "float4 vs(float4 p : POSITION, uniform float4x4 m, uniform float b) : POSITION { return mul(m, p) + b; }\n"
    "float4 fs() : COLOR { return 1; }\n"                                     // 7
    "technique T {\n"                                                         // 8
    "  pass P <int Order = 2;> {\n"                                           // 9
    "    StencilFunc = {Equal, Mode, ~0};\n"                                  // 10
    "    BlendColor = float4(1, 0.5, Bias * 2, 1);\n"                         // 11
    "    VertexProgram = compile vp40 vs(Mvp, Bias + 1);\n"                   // 12
    "    FragmentProgram = compile latest fs();\n"                            // 13
    "  }\n"
    "  pass { CullFaceEnable = false; }\n"
    "}\n";

TEST(Effects, ReadsParametersTechniquesPassesAndStates) {
  EffectResult r = read(kEffect);
  ASSERT_TRUE(r.ok()) << renderDiagnostics(r.diagnostics, DiagnosticFormat::Cgc);
  const Effect& e = r.effect;
  ASSERT_EQ(e.parameters.size(), 5u);
  EXPECT_EQ(e.parameters[0].name, "Mvp");
  EXPECT_EQ(e.parameters[0].semantic, "WORLDVIEWPROJECTION");
  ASSERT_EQ(e.parameters[0].annotations.size(), 1u);
  EXPECT_EQ(e.parameters[0].annotations[0].value.text, "Transform");
  EXPECT_EQ(e.parameters[1].value.type, Value::Type::Int);
  EXPECT_EQ(e.parameters[1].value.scalars[0].number, 3);
  const Parameter& bias = e.parameters[2];
  EXPECT_EQ(bias.value.type, Value::Type::Float);
  EXPECT_EQ(bias.value.scalars[0].number, 0.25);
  ASSERT_EQ(bias.annotations.size(), 2u);
  EXPECT_EQ(bias.annotations[0].value.scalars[0].number, -1);
  EXPECT_EQ(bias.annotations[1].value.type, Value::Type::Bool);
  EXPECT_TRUE(e.parameters[3].effectOnly);
  const Parameter& samp = e.parameters[4];
  ASSERT_EQ(samp.samplerStates.size(), 2u);
  EXPECT_EQ(samp.samplerStates[0].value.type, Value::Type::Reference);
  EXPECT_EQ(samp.samplerStates[0].value.text, "Tex");
  EXPECT_EQ(samp.samplerStates[1].value.scalars[0].enumerant, "ClampToEdge");

  ASSERT_EQ(e.techniques.size(), 1u);
  ASSERT_EQ(e.techniques[0].passes.size(), 2u);
  const Pass& p = e.techniques[0].passes[0];
  EXPECT_EQ(p.name, "P");
  EXPECT_EQ(p.annotations[0].value.scalars[0].number, 2);
  ASSERT_EQ(p.states.size(), 4u);
  // StencilFunc = {Equal, Mode, ~0}: the enumerant, Mode's 3, and ~0 = -1.
  const Value& stencil = p.states[0].value;
  ASSERT_EQ(stencil.scalars.size(), 3u);
  EXPECT_EQ(stencil.scalars[0].enumerant, "Equal");
  EXPECT_EQ(stencil.scalars[1].number, 3);
  EXPECT_EQ(stencil.scalars[2].number, -1);
  // BlendColor = float4(1, 0.5, Bias * 2, 1) = (1, 0.5, 0.5, 1).
  const Value& blend = p.states[1].value;
  ASSERT_EQ(blend.scalars.size(), 4u);
  EXPECT_EQ(blend.scalars[2].number, 0.5);
  EXPECT_EQ(p.states[2].program, 0);
  EXPECT_EQ(p.states[3].program, 1);
  EXPECT_TRUE(e.techniques[0].passes[1].name.empty());

  ASSERT_EQ(e.programs.size(), 2u);
  EXPECT_EQ(e.programs[0].domain, Domain::Vertex);
  EXPECT_EQ(e.programs[0].targetProfile, "spirvv");
  EXPECT_EQ(e.programs[0].arguments[1].source, "Bias + 1");
  EXPECT_EQ(e.programs[1].domain, Domain::Fragment);
  EXPECT_EQ(e.programs[1].targetProfile, "spirvf");
}

// A state written with a parameter has its value again when the parameter changes.
TEST(Effects, StatesEvaluateAgainWithNewParameterValues) {
  EffectResult r = read(kEffect);
  ASSERT_TRUE(r.ok());
  const StateAssignment& blend = r.effect.techniques[0].passes[0].states[1];
  Value bias;
  bias.type = Value::Type::Float;
  bias.scalars.push_back({2.0, {}});
  Evaluation v = evaluate(blend.expression, nullptr, [&](std::string_view n) -> const Value* {
    return n == "Bias" ? &bias : nullptr;
  });
  ASSERT_TRUE(v.error.empty()) << v.error;
  ASSERT_EQ(v.value.scalars.size(), 4u);
  EXPECT_EQ(v.value.scalars[2].number, 4.0);
  Evaluation missing = evaluate(blend.expression, nullptr, [](std::string_view) -> const Value* { return nullptr; });
  EXPECT_NE(missing.error.find("'Bias' is not an effect parameter"), std::string::npos) << missing.error;
}

// The program of a compile statement: the declarations without the effect's
// constructs, and an entry that binds the arguments and compiles to a module.
TEST(Effects, ProgramsBindTheirArguments) {
  EffectResult r = read(kEffect);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.programText.find("technique"), std::string::npos);
  EXPECT_EQ(r.programText.find("sampler_state"), std::string::npos);
  EXPECT_EQ(r.programText.find("UIName"), std::string::npos);
  ProgramSource ps;
  std::string error;
  ASSERT_TRUE(programSource(r, 0, &ps, &error)) << error;
  EXPECT_EQ(ps.entry, "vs_compiled_0");
  EXPECT_EQ(ps.profile, "spirvv");
  EXPECT_NE(ps.text.find("vs_compiled_0(float4 p : POSITION) : POSITION { return vs(p, (Mvp), (Bias + 1)); }"),
            std::string::npos)
      << ps.text;
  CompileOptions o;
  o.entry = ps.entry;
  CompileResult c = compile(ps.text, "t.cgfx", o);
  EXPECT_TRUE(c.ok()) << renderDiagnostics(c.diagnostics, DiagnosticFormat::Cgc);
  ASSERT_TRUE(programSource(r, 1, &ps, &error)) << error;
  EXPECT_EQ(ps.entry, "fs");
  o.entry = ps.entry;
  o.stage = Stage::Fragment;
  EXPECT_TRUE(compile(ps.text, "t.cgfx", o).ok());
}

struct Case {
  const char* code;
  const char* text;
  uint32_t line;
  const char* words;
};

#define FX "float4 vs(float4 p : POSITION, uniform float k) : POSITION { return p * k; }\n"

const Case kCases[] = {
    {"CV200", FX "technique t { pass { FooState = 1; } }\n", 2, "unknown state 'FooState'"},
    {"CV201", FX "technique t { pass { BlendFunc = 1; } }\n", 2, "takes int2 (2 values), got 1 value"},
    {"CV202", FX "technique t { pass { CullFace = Sideways; } }\n", 2, "'Sideways' is neither a value of CullFace"},
    {"CV203", FX "technique t { pass { CullFace[1] = Back; } }\n", 2, "not an array"},
    {"CV204", FX "technique t { pass { VertexProgram = compile vp40 nope(); } }\n", 2, "'nope'"},
    {"CV205", FX "technique t { pass { PixelShader = compile vs_3_0 vs(); } }\n", 2,
     "profile 'vs_3_0' does not compile fragment programs"},
    {"CV206", FX "technique t { pass { VertexProgram = compile latest vs(1, 2); } }\n", 2, "binds 2 arguments"},
    {"CV207", FX "technique t { pass p { } pass p { } }\n", 2, "two passes called 'p'"},
    {"C0000", FX "technique t { pass { CullFace = ; } }\n", 2, "expected a value"},
};

TEST(Effects, EachDiagnosticHasItsMessageAndLine) {
  for (const Case& c : kCases) {
    EffectResult r = read(c.text);
    const Diagnostic* found = nullptr;
    for (const Diagnostic& d : r.diagnostics)
      if (d.code == c.code) found = &d;
    ASSERT_NE(found, nullptr) << c.code << ": " << renderDiagnostics(r.diagnostics, DiagnosticFormat::Cgc);
    EXPECT_EQ(found->location.line, c.line) << c.code;
    EXPECT_NE(found->message.find(c.words), std::string::npos) << c.code << ": " << found->message;
    EXPECT_FALSE(found->internal);
  }
}

// Malformed effects end in diagnostics, never a crash or a hang.
TEST(Effects, TruncatedInputsEndInDiagnostics) {
  std::string text = kEffect;
  for (size_t cut = 0; cut < text.size(); cut += 7) {
    EffectResult r = read(text.substr(0, cut));
    for (const Diagnostic& d : r.diagnostics) EXPECT_FALSE(d.internal) << cut << ": " << d.message;
  }
}

// The inputs that once crashed fuzz_effect (tests/fuzz/regressions/effect/),
// through what the target runs: no exception, no internal error.
TEST(Effects, FuzzRegressionsReadWithoutCrashing) {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(test::sourcePath("tests/fuzz/regressions/effect"));
  size_t n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    EffectResult r = read(test::readFile(entry.path().string()));
    for (const Diagnostic& d : r.diagnostics) EXPECT_FALSE(d.internal) << entry.path() << ": " << d.message;
    std::vector<std::string> none(r.effect.programs.size());
    for (size_t k = 0; k < r.effect.programs.size(); ++k) {
      ProgramSource ps;
      std::string error;
      (void)programSource(r, k, &ps, &error);
    }
    EXPECT_FALSE(effectJson(r, none, none).empty()) << entry.path();
    ++n;
  }
  EXPECT_GT(n, 0u);
}

// kMaxExpressionDepth: an expression nested past the limit is C0108, not a
// stack overflow; one at the limit reads.
TEST(Effects, ExpressionNestingLimit) {
  auto nested = [](int levels) {
    return "technique t { pass { DepthBias = " + std::string(static_cast<size_t>(levels), '(') + "1" +
           std::string(static_cast<size_t>(levels), ')') + "; } }\n";
  };
  EffectResult ok = read(nested(200));
  EXPECT_TRUE(ok.ok()) << renderDiagnostics(ok.diagnostics, DiagnosticFormat::Cgc);
  EffectResult deep = read(nested(100000));
  bool limit = false;
  for (const Diagnostic& d : deep.diagnostics) limit |= d.code == "C0108";
  EXPECT_TRUE(limit) << renderDiagnostics(deep.diagnostics, DiagnosticFormat::Cgc);
}

}  // namespace
}  // namespace cgvk::effects
