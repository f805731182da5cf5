// Backends against modules glslangValidator makes at test time, and
// cross-compiled text checked by glslangValidator's GLSL and HLSL front ends.
#include <gtest/gtest.h>

#include <spirv-tools/libspirv.hpp>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "spirv_tools/spirv_tools.h"
#include "cgvk/compiler.h"
#include "diag/diag.h"
#include "preprocess/preprocess.h"
#include "sema/sema.h"
#include "lower/lower.h"
#include "syntax/parser.h"
#include "support/files.h"
#include "support/process.h"

namespace cgvk::spirv_tools {
namespace {

namespace fs = std::filesystem;

// A folder for the test program's sources and modules, removed at its end.
const test::TempDir& scratchDir() {
  static const test::TempDir dir("spirv-tools");
  return dir;
}
fs::path scratch() { return scratchDir().root(); }

// Compiles GLSL (or HLSL with `hlsl`) for Vulkan with glslangValidator.
std::vector<uint32_t> glslang(const std::string& source, const std::string& stage, const std::string& env = "vulkan1.0",
                              bool hlsl = false) {
  std::string options = "-V --target-env " + env + " -S " + stage + (hlsl ? " -D -e main" : "");
  std::string log;
  std::vector<uint32_t> words = test::glslang(source, hlsl ? "hlsl" : stage, options, &log);
  EXPECT_FALSE(words.empty()) << "glslangValidator " << options << "\n" << log;
  return words;
}

// Asks glslangValidator whether it accepts cross-compiled text.
void expectGlslangAccepts(const std::string& text, const std::string& stage, const std::string& extraFlags) {
  static std::atomic<int> n{0};
  fs::path src = scratch() / ("cross" + std::to_string(n++) + "." + stage);
  test::writeFile(src, text);
  std::string log;
  int rc = test::runCommand("glslangValidator " + extraFlags + " -S " + stage + " " + src.string(), &log);
  EXPECT_EQ(rc, 0) << "glslangValidator " << extraFlags << " rejected:\n" << text << "\n" << log;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// C6E3v's shape: two blended positions, a colour and a texture coordinate at
// their Cg attribute locations, a matrix and a scalar in one uniform block,
// and a helper function (so -O1 has something to inline).
const char* kVertex = R"(#version 450
layout(location = 0) in vec4 positionA;
layout(location = 9) in vec4 positionB;
layout(location = 3) in vec4 color;
layout(location = 8) in vec2 texCoord;
layout(location = 3) out vec4 oColor;
layout(location = 8) out vec2 oTexCoord;
layout(set = 0, binding = 0) uniform Globals { mat4 modelViewProj; float keyFrameBlend; } g;
vec4 blendPosition(vec4 a, vec4 b) { vec4 unused = a * 3.0; return mix(a, b, g.keyFrameBlend); }
void main() {
  gl_Position = g.modelViewProj * blendPosition(positionA, positionB);
  oColor = color;
  oTexCoord = texCoord;
}
)";

const char* kFragment = R"(#version 450
layout(location = 3) in vec4 color;
layout(location = 8) in vec2 texCoord;
layout(set = 0, binding = 1) uniform sampler2D decal;
layout(location = 0) out vec4 outColor;
void main() { outColor = color * texture(decal, texCoord); }
)";

// A loop with a constant trip count, for -O3's unrolling.
const char* kLoop = R"(#version 450
layout(location = 0) in vec4 v;
layout(location = 0) out float o;
void main() { float acc = 0.0; for (int i = 0; i < 4; ++i) acc += v[i] * float(i + 1); o = acc; }
)";

// The reflection cgvk would report for kVertex.
Reflection vertexReflection() {
  Reflection r;
  r.stage = Stage::Vertex;
  r.entry = "main";
  auto varying = [](const char* name, const char* semantic, int32_t loc) {
    Varying v;
    v.name = name;
    v.semantic = semantic;
    v.location = loc;
    return v;
  };
  r.inputs = {varying("positionA", "POSITION", 0), varying("positionB", "TEXCOORD1", 9),
              varying("color", "COLOR0", 3), varying("texCoord", "TEXCOORD0", 8)};
  Varying pos = varying("oPosition", "POSITION", -1);
  pos.builtin = "Position";
  r.outputs = {pos, varying("oColor", "COLOR0", 3), varying("oTexCoord", "TEXCOORD0", 8)};
  return r;
}

TEST(BackendsTargetEnv, NamesRoundTrip) {
  EXPECT_EQ(parseTargetEnv("vulkan1.0"), TargetEnv::Vulkan1_0);
  EXPECT_EQ(parseTargetEnv("vulkan1.3"), TargetEnv::Vulkan1_3);
  EXPECT_EQ(parseTargetEnv("vulkan2.0"), std::nullopt);
  EXPECT_EQ(parseTargetEnv("Vulkan1.1"), std::nullopt);
  EXPECT_STREQ(targetEnvName(TargetEnv::Vulkan1_2), "vulkan1.2");
}

TEST(BackendsValidate, AcceptsGlslangModules) {
  for (auto [src, stage] : {std::pair{kVertex, "vert"}, {kFragment, "frag"}, {kLoop, "vert"}}) {
    auto words = glslang(src, stage);
    ASSERT_FALSE(words.empty());
    std::string msg = "untouched";
    EXPECT_TRUE(validate(words, TargetEnv::Vulkan1_0, &msg)) << msg;
    EXPECT_EQ(msg, "untouched");
  }
}

TEST(BackendsValidate, TargetEnvDecidesSpirvVersion) {
  // glslang emits SPIR-V 1.6 for Vulkan 1.3, which Vulkan 1.0 does not accept.
  auto words = glslang(kVertex, "vert", "vulkan1.3");
  ASSERT_FALSE(words.empty());
  std::string msg;
  EXPECT_TRUE(validate(words, TargetEnv::Vulkan1_3, &msg)) << msg;
  EXPECT_FALSE(validate(words, TargetEnv::Vulkan1_0, &msg));
  EXPECT_NE(msg.find("version"), std::string::npos) << msg;
}

TEST(BackendsValidate, RejectsNonModulesWithAMessage) {
  std::string msg;
  EXPECT_FALSE(validate({}, TargetEnv::Vulkan1_0, &msg));
  EXPECT_NE(msg.find("header"), std::string::npos) << msg;
  EXPECT_FALSE(validate({0x07230203u, 0x10000u}, TargetEnv::Vulkan1_0, &msg));
  EXPECT_FALSE(msg.empty());
  auto words = glslang(kVertex, "vert");
  ASSERT_GT(words.size(), 5u);
  words[0] = 0xdeadbeefu;
  EXPECT_FALSE(validate(words, TargetEnv::Vulkan1_0, &msg));
  EXPECT_NE(msg.find("magic"), std::string::npos) << msg;
}

TEST(BackendsValidate, CorruptedModulesNeverCrash) {
  auto good = glslang(kVertex, "vert");
  ASSERT_GT(good.size(), 20u);
  // Truncations and overwritten words at every position of the body.
  for (size_t keep : {good.size() / 2, good.size() - 1, size_t{6}}) {
    std::vector<uint32_t> cut(good.begin(), good.begin() + static_cast<long>(keep));
    std::string msg;
    EXPECT_FALSE(validate(cut, TargetEnv::Vulkan1_0, &msg)) << keep;
    EXPECT_FALSE(msg.empty());
  }
  size_t rejected = 0;
  for (size_t i = 5; i < good.size(); ++i) {
    auto bad = good;
    bad[i] = 0xffffffffu;
    std::string msg;
    if (!validate(bad, TargetEnv::Vulkan1_0, &msg)) {
      ++rejected;
      EXPECT_FALSE(msg.empty()) << i;
    }
  }
  // Most words are opcodes, ids or type operands that 0xffffffff breaks; the
  // rest are string and literal words it may leave valid.
  EXPECT_GT(rejected, (good.size() - 5) * 3 / 4);
}

// Well-formed words, ill-typed instruction: integer add on floats.
const char* kIllTyped = R"(OpCapability Shader
OpMemoryModel Logical GLSL450
OpEntryPoint Vertex %main "main"
%void = OpTypeVoid
%fn = OpTypeFunction %void
%float = OpTypeFloat 32
%one = OpConstant %float 1
%main = OpFunction %void None %fn
%entry = OpLabel
%sum = OpIAdd %float %one %one
OpReturn
OpFunctionEnd
)";

TEST(BackendsValidate, ReportsTheBrokenRule) {
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_0);
  std::vector<uint32_t> words;
  ASSERT_TRUE(tools.Assemble(kIllTyped, &words));
  std::string msg;
  EXPECT_FALSE(validate(words, TargetEnv::Vulkan1_0, &msg));
  EXPECT_NE(msg.find("IAdd"), std::string::npos) << msg;
}

TEST(BackendsOptimize, EveryLevelKeepsTheModuleValid) {
  for (auto [src, stage] : {std::pair{kVertex, "vert"}, {kFragment, "frag"}, {kLoop, "vert"}}) {
    auto input = glslang(src, stage);
    ASSERT_FALSE(input.empty());
    for (int level = 0; level <= kMaxOptimizationLevel; ++level) {
      auto words = input;
      std::string msg;
      ASSERT_TRUE(optimize(words, level, TargetEnv::Vulkan1_0, &msg)) << "-O" << level << ": " << msg;
      EXPECT_TRUE(validate(words, TargetEnv::Vulkan1_0, &msg)) << "-O" << level << ": " << msg;
      if (level == 0) {
        EXPECT_EQ(words, input);
      }
    }
  }
}

// compile() validates the front end's module once and then optimizes it
// without validating the input again: the result must be what optimize()
// gives, and a bad level is still refused.
TEST(BackendsOptimize, OptimizingAValidatedModuleGivesTheSameResult) {
  auto input = glslang(kLoop, "vert");
  ASSERT_FALSE(input.empty());
  for (int level = 0; level <= kMaxOptimizationLevel; ++level) {
    auto checked = input, trusted = input;
    std::string msg;
    ASSERT_TRUE(optimize(checked, level, TargetEnv::Vulkan1_0, &msg)) << msg;
    ASSERT_TRUE(optimizeValidated(trusted, level, TargetEnv::Vulkan1_0, &msg)) << msg;
    EXPECT_EQ(checked, trusted) << "-O" << level;
  }
  auto words = input;
  std::string msg;
  EXPECT_FALSE(optimizeValidated(words, kMaxOptimizationLevel + 1, TargetEnv::Vulkan1_0, &msg));
  EXPECT_NE(msg.find("is not one of"), std::string::npos) << msg;
  EXPECT_EQ(words, input);
}

TEST(BackendsOptimize, LevelsDoWhatTheyPromise) {
  auto input = glslang(kVertex, "vert");
  auto o1 = input;
  std::string msg;
  ASSERT_TRUE(optimize(o1, 1, TargetEnv::Vulkan1_0, &msg)) << msg;
  // glslang leaves blendPosition a function with its dead `unused`; -O1 inlines it and drops both.
  EXPECT_EQ(count(disassemble(input), "OpFunction "), 2u);
  EXPECT_EQ(count(disassemble(o1), "OpFunction "), 1u);
  EXPECT_EQ(count(disassemble(o1), "OpVectorTimesScalar"), 0u);
  EXPECT_LT(o1.size(), input.size());

  auto loop = glslang(kLoop, "vert");
  EXPECT_EQ(count(disassemble(loop), "OpLoopMerge"), 1u);
  auto o3 = loop;
  ASSERT_TRUE(optimize(o3, 3, TargetEnv::Vulkan1_0, &msg)) << msg;
  EXPECT_EQ(count(disassemble(o3), "OpLoopMerge"), 0u) << disassemble(o3);
  // -O2 keeps the loop: it has no unrolling.
  auto o2 = loop;
  ASSERT_TRUE(optimize(o2, 2, TargetEnv::Vulkan1_0, &msg)) << msg;
  EXPECT_EQ(count(disassemble(o2), "OpLoopMerge"), 1u);
}

// The front end gives a place (an OpVariable) only to what the program
// writes: a parameter or local nothing assigns is its value, so -O1 has
// little to turn into SSA. In f, only z is assigned after its declaration.
TEST(BackendsOptimize, FrontEndGivesPlacesOnlyToWrittenVariables) {
  const char* source =
      "float f(float x, float3 v) { float y = x * 2; float z = v.y + y; z += v.x; return z; }\n"
      "float4 main(float4 p : POSITION) : POSITION { return float4(f(p.x, p.xyz), 0, 0, 1); }\n";
  cgvk::CompileOptions options;
  options.optimizationLevel = 0;
  cgvk::CompileResult r = cgvk::compile(source, "places.cg", options);
  ASSERT_TRUE(r.ok());
  std::string text = disassemble(r.spirv);
  size_t begin = text.find("%f = OpFunction");
  ASSERT_NE(begin, std::string::npos) << text;
  std::string f = text.substr(begin, text.find("OpFunctionEnd", begin) - begin);
  EXPECT_EQ(count(f, "OpVariable"), 1u) << f;
  EXPECT_EQ(count(f, "OpStore"), 2u) << f;  // z's initializer and z += v.x
  EXPECT_EQ(count(f, "%x = OpFunctionParameter"), 1u) << f;
  EXPECT_EQ(count(f, "%y = OpFMul"), 1u) << f;  // y is x * 2 itself, named
}

// The compute batch wrapper computes every invocation's vertex, the last
// workgroup's extra invocations the last vertex again, and only its stores
// are behind the branch on the vertex count: llvmpipe runs everything in a
// branch that may diverge under the lanes' mask (docs/performance.md).
TEST(BackendsOptimize, ComputeWrapperBranchesAroundTheStoresOnly) {
  const char* source =
      "void vs(float3 a : POSITION, float4 c : COLOR, uniform float4x4 m, uniform float k,\n"
      "        out float4 p : POSITION, out float4 oc : COLOR) {\n"
      "  p = mul(m, float4(a * k, 1));\n"
      "  oc = c;\n"
      "}\n";
  for (int level : {0, 1, 2}) {
    cgvk::CompileOptions options;
    options.entry = "vs";
    options.optimizationLevel = level;
    options.vertexMode = cgvk::VertexOutputMode::Compute;
    cgvk::CompileResult r = cgvk::compile(source, "batch.cg", options);
    ASSERT_TRUE(r.ok()) << level;
    std::string text = disassemble(r.spirv);
    size_t branch = text.find("OpBranchConditional");
    ASSERT_NE(branch, std::string::npos) << text;
    EXPECT_EQ(count(text, "OpBranchConditional"), 1u) << text;
    EXPECT_LT(text.find("OpVectorTimesMatrix"), branch) << text;
    EXPECT_LT(text.rfind("OpImageFetch"), branch) << text;
    std::string guarded = text.substr(branch, text.find("OpReturn", branch) - branch);
    EXPECT_EQ(count(guarded, "OpStore"), 2u) << guarded;
    EXPECT_EQ(count(guarded, " = Op"), count(guarded, "OpAccessChain") + count(guarded, "OpLabel")) << guarded;
  }
}

// Several vertices an invocation and 64-bit stores: each output's words go
// out together, in as few stores as the packing allows, and only the stores
// and their addresses are behind the branch. By hand: V vertices of a float4
// are 4V words, of a float V words; 64-bit units pair them where their count
// is even; a store writes a vector of up to four units. An input is fetched
// in 4-word texels of its packed words where its V vertices' words fill
// them: the float3's 12 words for 4 vertices in 3 fetches, else a fetch a
// vertex; the float4's always a texel a vertex.
TEST(BackendsOptimize, ComputeShapesStoreEachOutputsWordsTogether) {
  const char* source =
      "void vs(float3 a : POSITION, float4 c : COLOR, uniform float4x4 m, uniform float k,\n"
      "        out float4 p : POSITION, out float4 oc : COLOR, out float f : FOG) {\n"
      "  p = mul(m, float4(a * k, 1));\n"
      "  oc = c;\n"
      "  f = a.x;\n"
      "}\n";
  struct Shape {
    uint32_t vertices;
    bool wide;
    size_t stores;  // p, oc and f together
    bool int64;
    size_t fetches;  // a and c together
    uint32_t texelWords;  // a's
    size_t clamps;  // indices clamped to the last vertex (UMin): one for the packed inputs, one a vertex for the others
  };
  // With one vertex an invocation the packed c's index and a's are the same clamp.
  const Shape shapes[] = {{1, false, 1 + 1 + 1, false, 1 + 1, 3, 1}, {1, true, 1 + 1 + 1, true, 1 + 1, 3, 1},
                          {2, false, 2 + 2 + 1, false, 2 + 2, 3, 1 + 2}, {2, true, 1 + 1 + 1, true, 2 + 2, 3, 1 + 2},
                          {4, false, 4 + 4 + 1, false, 3 + 4, 4, 1}, {4, true, 2 + 2 + 1, true, 3 + 4, 4, 1}};
  for (const Shape& shape : shapes)
    for (int level : {0, 1}) {
      cgvk::CompileOptions options;
      options.entry = "vs";
      options.optimizationLevel = level;
      options.vertexMode = cgvk::VertexOutputMode::Compute;
      options.computeVertices = shape.vertices;
      options.computeWideStores = shape.wide;
      cgvk::CompileResult r = cgvk::compile(source, "batch.cg", options);
      const std::string what = std::to_string(shape.vertices) + (shape.wide ? " wide" : "") + " -O" +
                               std::to_string(level);
      ASSERT_TRUE(r.ok()) << what;
      EXPECT_EQ(r.reflection.computeVertices, shape.vertices) << what;
      EXPECT_EQ(r.reflection.computeInt64, shape.int64) << what;
      std::string text = disassemble(r.spirv);
      EXPECT_EQ(text.find("OpCapability Int64") != std::string::npos, shape.int64) << what;
      EXPECT_EQ(count(text, "OpImageFetch"), shape.fetches) << what;
      EXPECT_EQ(count(text, " UMin "), shape.clamps) << what << "\n" << text;
      EXPECT_EQ(count(text, "= OpSelect "), 0u) << what << "\n" << text;
      // Texel buffers are images (no sampler to take apart), fetched at the unsigned index.
      EXPECT_EQ(count(text, "OpTypeSampledImage"), 0u) << what;
      EXPECT_EQ(count(text, "= OpImage %"), 0u) << what;
      EXPECT_EQ(count(text, "= OpBitcast %int"), 0u) << what;
      ASSERT_EQ(r.reflection.inputs.size(), 2u) << what;
      EXPECT_EQ(r.reflection.inputs[0].computeTexelWords, shape.texelWords) << what;
      EXPECT_EQ(r.reflection.inputs[1].computeTexelWords, 4u) << what;
      size_t branch = text.find("OpBranchConditional");
      ASSERT_NE(branch, std::string::npos) << text;
      EXPECT_EQ(count(text, "OpBranchConditional"), 1u) << text;
      std::string guarded = text.substr(branch, text.find("OpReturn", branch) - branch);
      EXPECT_EQ(count(guarded, "OpStore"), shape.stores) << what << "\n" << guarded;
      EXPECT_EQ(count(guarded, " = Op"), count(guarded, "OpAccessChain") + count(guarded, "OpLabel") +
                                             count(guarded, "OpIMul") + count(guarded, "OpIAdd"))
          << guarded;
    }
  // The workgroup: 64 invocations unless asked for another size.
  for (uint32_t local : {0u, 256u}) {
    cgvk::CompileOptions options;
    options.entry = "vs";
    options.vertexMode = cgvk::VertexOutputMode::Compute;
    options.computeLocalSize = local;
    cgvk::CompileResult r = cgvk::compile(source, "batch.cg", options);
    ASSERT_TRUE(r.ok());
    const uint32_t expected = local == 0 ? 64 : local;
    EXPECT_EQ(r.reflection.computeLocalSize, expected);
    EXPECT_EQ(count(disassemble(r.spirv), "LocalSize " + std::to_string(expected) + " 1 1"), 1u);
  }
  cgvk::CompileOptions options;
  options.entry = "vs";
  options.vertexMode = cgvk::VertexOutputMode::Compute;
  options.computeVertices = 3;
  cgvk::CompileResult r = cgvk::compile(source, "batch.cg", options);
  EXPECT_FALSE(r.ok());
  ASSERT_FALSE(r.diagnostics.empty());
  EXPECT_NE(r.diagnostics[0].message.find("1, 2 or 4"), std::string::npos) << r.diagnostics[0].message;
}

// The front end alone (no spirv-opt), with or without lowering calls in place.
std::vector<uint32_t> lowered(const std::string& source, const char* entry, bool inlineCalls) {
  SourceManager sm;
  DiagList diags(sm);
  uint32_t id = sm.add("inline.cg", source);
  PreprocessResult pp = preprocess(sm, id, {}, diags);
  std::unique_ptr<TranslationUnit> tu = parse(pp.tokens, diags);
  TypeTable types;
  SemaOptions sema;
  sema.entry = entry;
  std::unique_ptr<EntryInterface> iface = check(*tu, types, sema, diags);
  if (!iface || diags.hasErrors()) return {};
  LowerOptions options;
  options.inlineCalls = inlineCalls;
  Reflection reflection;
  return lower(*tu, *iface, types, options, diags, &reflection);
}

// At -O1 the lowering puts the body of the entry and of each function whose
// only return is its last statement where it is called; a function that
// returns early stays a function (spirv-opt's merge-return and inliner take
// it). Out and inout arguments still go back to their places. At -O0 only the
// entry's body moves, into the wrapper, its one caller.
TEST(BackendsOptimize, FrontEndInlinesFunctionsThatEndWithTheirOnlyReturn) {
  const char* source =
      "float twice(float x, inout float n) { n += 1; float y = x * 2; return y; }\n"
      "float clampNeg(float x) { if (x < 0) return 0; return x; }\n"
      "void vs(float4 p : POSITION, out float4 o : POSITION, out float c : TEXCOORD0) {\n"
      "  float n = 0;\n"
      "  float a = twice(p.x, n) + twice(p.y, n);\n"
      "  o = float4(a, clampNeg(p.z), n, 1);\n"
      "  c = n;\n"
      "}\n";
  std::vector<uint32_t> in = lowered(source, "vs", true);
  ASSERT_FALSE(in.empty());
  std::string why;
  EXPECT_TRUE(validate(in, TargetEnv::Vulkan1_0, &why)) << why;
  std::string text = disassemble(in);
  EXPECT_EQ(count(text, "OpFunction "), 2u) << text;  // main and clampNeg
  EXPECT_EQ(count(text, "%clampNeg = OpFunction "), 1u) << text;
  EXPECT_EQ(count(text, "OpFunctionCall"), 1u) << text;
  EXPECT_EQ(count(text, "OpFMul"), 2u) << text;  // twice's body, once per call

  std::vector<uint32_t> calls = lowered(source, "vs", false);
  ASSERT_FALSE(calls.empty());
  std::string callText = disassemble(calls);
  EXPECT_EQ(count(callText, "OpFunction "), 3u) << callText;  // main, twice, clampNeg
  EXPECT_EQ(count(callText, "%vs = OpFunction "), 0u) << callText;
  EXPECT_EQ(count(callText, "OpFunctionCall"), 3u) << callText;
  EXPECT_TRUE(validate(calls, TargetEnv::Vulkan1_0, &why)) << why;

  // An entry that may return early stays a function the wrapper calls.
  std::vector<uint32_t> early = lowered("float4 vs(float4 p : POSITION) : POSITION {\n"
                                        "  if (p.x < 0) return float4(0, 0, 0, 1);\n"
                                        "  return p;\n"
                                        "}\n",
                                        "vs", false);
  ASSERT_FALSE(early.empty());
  std::string earlyText = disassemble(early);
  EXPECT_EQ(count(earlyText, "%vs = OpFunction "), 1u) << earlyText;
  EXPECT_EQ(count(earlyText, "OpFunctionCall"), 1u) << earlyText;
  EXPECT_TRUE(validate(early, TargetEnv::Vulkan1_0, &why)) << why;
}

// Within a block the front end forwards a local's stored value to its loads
// (ModuleBuilder), so -O1 needs no load-store pass for straight-line code; a
// store through a chain with constant indices (v.y = 7) stores the whole
// value with the member replaced, and is forwarded too; one through a
// dynamic index (w[i] = 7) makes the next read a load again.
TEST(BackendsOptimize, FrontEndForwardsStoredLocalsWithinABlock) {
  const char* source =
      "float4 vs(float4 p : POSITION, uniform int i) : POSITION {\n"
      "  float4 a = p; a = a * 2; float4 b = a + 1; b = b * a;\n"
      "  float4 v = p; v.y = 7; v = v * 2;\n"
      "  float4 w = p; w[i] = 7; w = w * 2;\n"
      "  return a + b + v + w;\n"
      "}\n";
  for (bool inlineCalls : {false, true}) {
    std::vector<uint32_t> m = lowered(source, "vs", inlineCalls);
    ASSERT_FALSE(m.empty());
    std::string why;
    EXPECT_TRUE(validate(m, TargetEnv::Vulkan1_0, &why)) << why;
    std::string text = disassemble(m);
    EXPECT_EQ(count(text, "OpLoad %v4float %a"), 0u) << text;
    EXPECT_EQ(count(text, "OpLoad %v4float %b"), 0u) << text;
    EXPECT_EQ(count(text, "OpLoad %v4float %v"), 0u) << text;
    EXPECT_EQ(count(text, "OpAccessChain %_ptr_Function_float %v"), 0u) << text;
    EXPECT_EQ(count(text, "OpStore %v %"), 3u) << text;  // whole stores stay (dead-code elimination's)
    EXPECT_EQ(count(text, "OpLoad %v4float %w"), 1u) << text;  // after the store to w[i]
    EXPECT_EQ(count(text, "OpAccessChain %_ptr_Function_float %w"), 1u) << text;
  }
}

// A struct local set member by member and returned (libretro's `out_vertex
// OUT; OUT.color = ...; return OUT;`) is values only: no load, no chain, and
// at -O1 no variable; the module is straight-line (cgvk's own passes).
TEST(BackendsOptimize, StructLocalsSetByMemberAreForwarded) {
  const char* source =
      "struct vout { float4 pos : POSITION; float2 uv : TEXCOORD0; float4 col : COLOR0; };\n"
      "vout vs(float4 p : POSITION, float2 t : TEXCOORD0) {\n"
      "  vout o; o.pos = p; o.uv = t * 2; o.col = p.zyxw; o.col.w = 1; o.uv.y = o.uv.x;\n"
      "  return o;\n"
      "}\n";
  std::vector<uint32_t> m = lowered(source, "vs", true);
  ASSERT_FALSE(m.empty());
  std::string why;
  EXPECT_TRUE(validate(m, TargetEnv::Vulkan1_0, &why)) << why;
  std::string text = disassemble(m);
  EXPECT_EQ(count(text, "OpLoad %vout %o"), 0u) << text;
  EXPECT_EQ(count(text, "OpAccessChain %_ptr_Function"), 0u) << text;
  std::vector<uint32_t> o1 = m;
  ASSERT_TRUE(optimize(o1, 1, TargetEnv::Vulkan1_0, &why)) << why;
  std::string optimized = disassemble(o1);
  EXPECT_EQ(count(optimized, "OpVariable %_ptr_Function"), 0u) << optimized;
}

// At -O0 the entry's out parameters are temporaries of the wrapper's own:
// written, and read back only by loads the builder forwarded. Those go with
// their stores, and so do the pointer types and constants only they used.
// A temporary read in another block (after an if), and a local the program
// names, stay.
TEST(BackendsOptimize, FrontEndDropsTemporariesNothingReads) {
  std::string keyFrame = test::readFile(test::sourcePath("samples/keyframe/C6E3v_keyFrame.cg"));
  std::vector<uint32_t> m = lowered(keyFrame, "C6E3v_keyFrame", false);
  ASSERT_FALSE(m.empty());
  std::string why;
  EXPECT_TRUE(validate(m, TargetEnv::Vulkan1_0, &why)) << why;
  std::string text = disassemble(m);
  EXPECT_EQ(count(text, "OpVariable %_ptr_Function"), 0u) << text;
  EXPECT_EQ(count(text, "OpTypePointer Function"), 0u) << text;
  EXPECT_EQ(count(text, "OpConstantNull"), 0u) << text;
  EXPECT_EQ(count(text, "OpStore"), 3u) << text;  // the three outputs

  const char* source =
      "void vs(float4 p : POSITION, out float4 o : POSITION, out float4 c : COLOR, out float4 t : TEXCOORD0) {\n"
      "  float4 kept;\n"
      "  t = p;\n"
      "  if (p.x > 0) t = p * 2;\n"  // read after the if, in the merge block
      "  kept = p * 3;\n"
      "  o = p;\n"
      "  c = o * 2;\n"  // read back in the block that wrote it: forwarded
      "}\n";
  for (bool inlineCalls : {false, true}) {
    std::vector<uint32_t> b = lowered(source, "vs", inlineCalls);
    ASSERT_FALSE(b.empty());
    EXPECT_TRUE(validate(b, TargetEnv::Vulkan1_0, &why)) << why;
    std::string bt = disassemble(b);
    // t's temporary and the named local stay; o's and c's go.
    EXPECT_EQ(count(bt, "OpVariable %_ptr_Function_v4float Function"), 2u) << bt;
    EXPECT_EQ(count(bt, "%kept = OpVariable"), 1u) << bt;
    EXPECT_EQ(count(bt, "OpStore %kept"), 2u) << bt;  // zero, then p * 3
    EXPECT_EQ(count(bt, "OpConstantNull %v4float"), 1u) << bt;  // stored to t and kept, too
  }
}

// A uniform struct passed by value is loaded whole, in its block layout
// type, and rebuilt in its value type from the loaded value; a scalar widened
// twice in one block (each lerp's weight) is constructed once; and Matrix,
// which Shader implies, is not declared. C6E4v at -O0, in numbers: three
// chains into the block (the float, the struct, the matrix) instead of eight.
TEST(BackendsOptimize, FrontEndLoadsUniformStructsWhole) {
  std::string litKeyFrame = test::readFile(test::sourcePath("samples/keyframe/C6E4v_litKeyFrame.cg"));
  std::vector<uint32_t> m = lowered(litKeyFrame, "C6E4v_litKeyFrame", false);
  ASSERT_FALSE(m.empty());
  std::string why;
  EXPECT_TRUE(validate(m, TargetEnv::Vulkan1_0, &why)) << why;
  std::string text = disassemble(m);
  EXPECT_EQ(count(text, "OpAccessChain"), 3u) << text;
  EXPECT_EQ(count(text, "OpLoad %Light_std140"), 1u) << text;
  EXPECT_EQ(count(text, "OpCompositeConstruct %Light "), 1u) << text;
  EXPECT_EQ(count(text, "OpCapability Matrix"), 0u) << text;
  EXPECT_EQ(count(text, "OpCapability Shader"), 1u) << text;
  // keyFrameBlend widened to float3 for both lerps: one construct.
  EXPECT_EQ(count(text, "= OpCompositeConstruct %v3float"), 1u) << text;

  // In each of two branches the widening is made again: the one made in
  // `then` does not dominate `else` (spirv-val would reject its reuse).
  const char* twoBlocks =
      "void vs(float4 p : POSITION, uniform float w, out float4 o : POSITION) {\n"
      "  float3 a = p.xyz;\n"
      "  if (p.x > 0) a = lerp(a, p.zyx, w); else a = lerp(p.zyx, a, w);\n"
      "  o = float4(a, 1);\n"
      "}\n";
  std::vector<uint32_t> b = lowered(twoBlocks, "vs", false);
  ASSERT_FALSE(b.empty());
  EXPECT_TRUE(validate(b, TargetEnv::Vulkan1_0, &why)) << why;
  std::string bt = disassemble(b);
  EXPECT_EQ(count(bt, "= OpCompositeConstruct %v3float"), 2u) << bt;
}

// Calls nested two to a level double the inlined code per level: 24 levels
// would be 2^24 copies of f0. The lowering leaves a callee whose inlined
// body passes its limit a function, and -O1 and -O2 leave calls whose
// inlining would pass theirs, so the compile ends, with the calls kept.
TEST(BackendsOptimize, InliningStopsAtItsLimits) {
  std::string source = "float f0(float x) { return x * 2; }\n";
  for (int i = 1; i < 24; ++i)
    source += "float f" + std::to_string(i) + "(float x) { return f" + std::to_string(i - 1) + "(x) + f" +
              std::to_string(i - 1) + "(x + 1); }\n";
  source += "float4 main(float4 p : POSITION) : POSITION { return float4(f23(p.x), 0, 0, 1); }\n";
  for (int level : {1, 2}) {
    cgvk::CompileOptions options;
    options.optimizationLevel = level;
    cgvk::CompileResult r = cgvk::compile(source, "nested.cg", options);
    ASSERT_TRUE(r.ok()) << level;
    std::string text = disassemble(r.spirv);
    EXPECT_GT(count(text, "OpFunctionCall"), 0u) << level;
    EXPECT_LT(r.spirv.size(), 4u << 20) << level;  // words; inlined, f0 alone would be 2^23 copies
  }
  // Below the limits everything is inlined: 6 levels are 64 copies of f0's multiply.
  std::string small = "float f0(float x) { return x * 2; }\n";
  for (int i = 1; i < 7; ++i)
    small += "float f" + std::to_string(i) + "(float x) { return f" + std::to_string(i - 1) + "(x) + f" +
             std::to_string(i - 1) + "(x + 1); }\n";
  small += "float4 main(float4 p : POSITION) : POSITION { return float4(f6(p.x), 0, 0, 1); }\n";
  std::vector<uint32_t> in = lowered(small, "main", true);
  ASSERT_FALSE(in.empty());
  std::string text = disassemble(in);
  EXPECT_EQ(count(text, "OpFunctionCall"), 0u) << text;
  EXPECT_EQ(count(text, "OpFMul"), 64u);
}

// The opcodes of a module's instructions, counted, names and the header left out.
std::map<std::string, int> opcodeCounts(const std::vector<uint32_t>& words) {
  std::map<std::string, int> n;
  std::istringstream lines(disassemble(words));
  for (std::string line; std::getline(lines, line);) {
    std::istringstream in(line);
    std::vector<std::string> t{std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
    size_t op = 0;
    while (op < t.size() && t[op].rfind("Op", 0) != 0) ++op;
    if (op == t.size() || t[op] == "OpName" || t[op] == "OpMemberName") continue;
    // OpExtInst %type %set Name ...: counted by the instruction's name.
    ++n[t[op] == "OpExtInst" && op + 3 < t.size() ? t[op + 3] : t[op]];
  }
  return n;
}

// spirv-opt's simplification and aggressive dead-code passes, the two that
// -O1 would run on a straight-line module, run by the spirv-opt program.
std::vector<uint32_t> spirvOptSimplifyAndDce(const std::vector<uint32_t>& words) {
  static std::atomic<int> n{0};
  int id = n++;
  fs::path in = scratch() / ("sl_in" + std::to_string(id) + ".spv"), out = scratch() / ("sl_out" + std::to_string(id) + ".spv");
  test::writeWords(in, words);
  std::string log;
  std::string cmd = "spirv-opt --target-env=vulkan1.0 --simplify-instructions --eliminate-dead-code-aggressive " +
                    in.string() + " -o " + out.string();
  EXPECT_EQ(test::runCommand(cmd, &log), 0) << cmd << "\n" << log;
  return test::readWords(out);
}

// The values of a module's scalar constants, as spirv-dis spells them.
std::multiset<std::string> constantValues(const std::vector<uint32_t>& words) {
  std::multiset<std::string> values;
  std::istringstream lines(disassemble(words));
  for (std::string line; std::getline(lines, line);)
    if (line.find("OpConstant ") != std::string::npos) values.insert(line.substr(line.rfind(' ') + 1));
  return values;
}

// Where every function is one block and no local is read back, -O1 is
// cgvk's own passes (straight_line.cpp). Their result has the
// instructions spirv-opt's passes make of the same module, opcode for
// opcode: the seed programs, a struct of uniforms whose members are
// forwarded, multiply-adds and both kinds of multiply-subtract fused into
// Fma, an input and a uniform nothing reads, nested structs, and
// arithmetic on constant vectors and conversions of constants folded
// (with a constant negated into an Fma's addend).
TEST(BackendsOptimize, StraightLinePassesDoWhatSpirvOptDoes) {
  std::string keyFrame = test::readFile(test::sourcePath("samples/keyframe/C6E3v_keyFrame.cg"));
  std::string litKeyFrame = test::readFile(test::sourcePath("samples/keyframe/C6E4v_litKeyFrame.cg"));
  const char* fused =
      "struct L { float3 a; float k; float4 c; };\n"
      "void vs(float4 p : POSITION, float4 q : TEXCOORD0, float unused : TEXCOORD1, uniform L l, uniform float u,\n"
      "        out float4 o : POSITION, out float4 r : TEXCOORD0, out float3 s : TEXCOORD1) {\n"
      "  float4 v = float4(p.xy, q.zw);\n"
      "  o = p * q + l.c;\n"
      "  r = float4(p.x * q.x - l.k, l.k - p.y * q.y, v.z, v.y);\n"
      "  s = l.a * p.z;\n"
      "}\n";
  const char* nested =
      "struct S { float3 a; float b; };\n"
      "struct T { S s; float4 c; };\n"
      "void vs(float4 p : POSITION, float4 q : TEXCOORD0, out float4 o : POSITION) {\n"
      "  T t = T(S(p.xyz, q.w), q);\n"
      "  o = float4(t.s.a.y, t.s.b, t.c.x, t.s.a.z);\n"
      "}\n";
  const char* constants =
      "void vs(float4 p : POSITION, out float4 o : POSITION, out float3 c : COLOR) {\n"
      "  float3 young = float3(0.85, 0.95, 1), old = float3(0.1, 0.3, 0.9);\n"
      "  c = lerp(young, old, p.x);\n"
      "  o = float4(p.xy * 2 - 1, -p.z * 3, float2(2, 3).y - 1);\n"
      "}\n";
  // Locals the front end forwards leave conversions of constants, which
  // both fold (int(-2.75) is -2, uint(2.5) is 2).
  const char* conversions =
      "void vs(float4 p : POSITION, out float4 o : POSITION) {\n"
      "  int k = 3; uint u = 7; float f = -2.75, g = 2.5;\n"
      "  o = float4(p.x * k, p.y + u, int(f), uint(g));\n"
      "}\n";
  // Constant factors and divisors merged as spirv-opt's rules merge them,
  // a division by a constant made a product.
  const char* scaled =
      "void vs(float4 p : POSITION, out float4 o : POSITION, out float4 t : TEXCOORD0) {\n"
      "  o = float4(p.x / 4 * 3, 2 * (p.y * 5), 6 / (p.z * 2), 3 * (2 / p.w));\n"
      "  t = float4(8 / (p.x / 2), 8 / (2 / p.y), (p.z / 3) * 6, p.w / 0.5);\n"
      "}\n";
  // Negations merged into a constant operand (of a product, quotient, sum
  // or difference, and the one a fused multiply-subtract makes), and
  // shuffles of a vector built from parts, which spirv-opt leaves.
  const char* negated =
      "float4 parts(float2 a, float2 b) { return float4(sin(a), cos(b)); }\n"
      "void vs(float4 p : POSITION, out float4 o : POSITION, out float4 t : TEXCOORD0, out float4 s : TEXCOORD1) {\n"
      "  o = float4(-(p.x * 3), -(2 / p.y), -(p.z + 2), -(p.w - 5));\n"
      "  t = float4(-(4 - p.x), -(3 + p.y), p.x * p.y - 2 / p.z, p.w - (p.x + 1) * p.y);\n"
      "  float4 sc = parts(p.xy, p.zw);\n"
      "  s = float4(sc.xy * sc.zw, sc.zw);\n"
      "}\n";
  // Sums with 0, products with 1 and 0, quotients by 1: spirv-opt's Redundant* rules.
  const char* identities =
      "void vs(float4 p : POSITION, float4 q : TEXCOORD0, out float4 o : POSITION, out float4 t : TEXCOORD0) {\n"
      "  o = float4(2 * 3, p.y * 1, p.z + 0, 1 * p.w);\n"
      "  t = float4(0 + q.x, q.y - 0, q.z / 1, (q.w * p.x) * 0) + float4(0, 0, 0, 1) * q;\n"
      "}\n";
  // Transcendental calls and integer quotients on constants folded (each
  // value computed in double and rounded, as spirv-opt does), products of
  // constant matrices left as spirv-opt leaves them, and a negated operand
  // with no constant beside it kept.
  const char* calls =
      "void vs(float4 p : POSITION, out float4 o : POSITION, out float4 t : TEXCOORD0, out float2 m : TEXCOORD1) {\n"
      "  int half = 29 / 2; uint third = 31u / 3u;\n"
      "  o = float4(sin(2.0) * p.x, pow(2.0, 0.5) * p.y, sqrt(3.0) + p.z, atan2(1.0, 2.0) * p.w);\n"
      "  t = float4(p.x * (28 - half), exp(1.5) - p.y, -p.z - p.x * p.y, -p.w - p.z * cos(0.25) * float(third));\n"
      "  m = mul(mul(float2x2(1, 2, 3, 4), float2x2(5, 6, 7, 8)), p.xy);\n"
      "}\n";
  // Constants along a chain of sums and differences merged into one
  // (spirv-opt's MergeAddAdd, MergeAddSub, MergeSubAdd, MergeSubSub), for
  // floats and integers; a constant with a zero component over a value,
  // scaled, left as spirv-opt leaves it and fused into a multiply-add.
  const char* chains =
      "void vs(float4 p : POSITION, out float4 o : POSITION, out float4 t : TEXCOORD0, out float4 u : TEXCOORD1) {\n"
      "  o = float4((p.x + 2) + 3, (p.y + 2) - 3, 3 - (p.z + 2), (p.w - 2) + 3);\n"
      "  t = float4((2 - p.x) + 3, (p.y - 2) - 3, 3 - (p.z - 2), (2 - p.w) - 3);\n"
      "  int k = int(p.x);\n"
      "  float2 dx = float2(1, 0) / p.zw;\n"
      "  u = float4(p.xy + 2.0 * dx, float((k - 2) - 3), float(5 - (7 - k)));\n"
      "}\n";
  struct Case { const std::string source; const char* entry; bool folds; };
  for (const Case& c : {Case{keyFrame, "C6E3v_keyFrame", false}, Case{litKeyFrame, "C6E4v_litKeyFrame", true},
                        Case{fused, "vs", true}, Case{nested, "vs", true}, Case{constants, "vs", true},
                        Case{conversions, "vs", true}, Case{scaled, "vs", true}, Case{negated, "vs", true},
                        Case{identities, "vs", true}, Case{calls, "vs", true},
                        Case{chains, "vs", true}}) {
    SCOPED_TRACE(c.entry);
    std::vector<uint32_t> in = lowered(c.source, c.entry, true);
    ASSERT_FALSE(in.empty());
    std::string why;
    ASSERT_TRUE(validate(in, TargetEnv::Vulkan1_0, &why)) << why;
    std::vector<uint32_t> own = in;
    ASSERT_TRUE(simplifyStraightLine(own));
    EXPECT_TRUE(validate(own, TargetEnv::Vulkan1_0, &why)) << why << "\n" << disassemble(own);
    std::vector<uint32_t> peer = spirvOptSimplifyAndDce(in);
    EXPECT_EQ(opcodeCounts(own), opcodeCounts(peer)) << disassemble(own) << "\nspirv-opt:\n" << disassemble(peer);
    EXPECT_EQ(constantValues(own), constantValues(peer)) << disassemble(own) << "\nspirv-opt:\n" << disassemble(peer);
    // Each case but C6E3v has something to fold; C6E3v's lerp is one FMix
    // already, and its module goes through unchanged.
    if (c.folds) EXPECT_NE(opcodeCounts(own), opcodeCounts(in));
    else EXPECT_EQ(own, in);
    // compile() at -O1 takes this way.
    cgvk::CompileOptions options;
    options.entry = c.entry;
    cgvk::CompileResult r = cgvk::compile(c.source, "straight.cg", options);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.spirv, own);
  }
  std::string text = disassemble(lowered(fused, "vs", true));
  std::vector<uint32_t> own = lowered(fused, "vs", true);
  ASSERT_TRUE(simplifyStraightLine(own));
  std::string after = disassemble(own);
  EXPECT_EQ(count(after, "Fma"), 3u) << after;
  EXPECT_EQ(count(after, "OpFNegate"), 2u) << after;
  EXPECT_EQ(count(after, "OpVariable %_ptr_Function"), 0u) << after;
  EXPECT_EQ(count(after, "in_unused"), 0u) << after;
  EXPECT_GT(count(text, "in_unused"), 0u) << text;
  // The negations are gone into constants; the shuffles of the built vector stay.
  std::string before = disassemble(lowered(negated, "vs", true));
  std::vector<uint32_t> folded = lowered(negated, "vs", true);
  ASSERT_TRUE(simplifyStraightLine(folded));
  std::string negatedAfter = disassemble(folded);
  EXPECT_GE(count(before, "OpFNegate"), 6u) << before;
  EXPECT_EQ(count(negatedAfter, "OpFNegate"), 0u) << negatedAfter;
  EXPECT_GT(count(before, "OpVectorShuffle"), 0u) << before;
  EXPECT_GT(count(negatedAfter, "OpVectorShuffle"), 0u) << negatedAfter;
}

// An extract with several indices (the front end emits chains of single
// ones; other producers do not) goes into the member it names.
TEST(BackendsOptimize, StraightLinePassesForwardThroughSeveralIndices) {
  const char* text = R"(OpCapability Shader
OpMemoryModel Logical GLSL450
OpEntryPoint Vertex %main "main" %in %out
OpName %v "v"
OpDecorate %in Location 0
OpDecorate %out Location 0
%void = OpTypeVoid
%fn = OpTypeFunction %void
%float = OpTypeFloat 32
%v3 = OpTypeVector %float 3
%S = OpTypeStruct %v3 %float
%pin = OpTypePointer Input %v3
%pout = OpTypePointer Output %float
%in = OpVariable %pin Input
%out = OpVariable %pout Output
%main = OpFunction %void None %fn
%l = OpLabel
%v = OpLoad %v3 %in
%x = OpCompositeExtract %float %v 0
%s = OpCompositeConstruct %S %v %x
%y = OpCompositeExtract %float %s 0 2
OpStore %out %y
OpReturn
OpFunctionEnd
)";
  fs::path src = scratch() / "several.spvasm", spv = scratch() / "several.spv";
  test::writeFile(src, text);
  std::string log;
  ASSERT_EQ(test::runCommand("spirv-as --target-env vulkan1.0 -o " + spv.string() + " " + src.string(), &log), 0) << log;
  std::vector<uint32_t> in = test::readWords(spv);
  std::vector<uint32_t> own = in;
  ASSERT_TRUE(simplifyStraightLine(own));
  std::string why;
  EXPECT_TRUE(validate(own, TargetEnv::Vulkan1_0, &why)) << why << "\n" << disassemble(own);
  std::string after = disassemble(own);
  EXPECT_EQ(count(after, "OpCompositeConstruct"), 0u) << after;
  EXPECT_EQ(count(after, "OpCompositeExtract %float %v 2"), 1u) << after;
  EXPECT_EQ(opcodeCounts(own), opcodeCounts(spirvOptSimplifyAndDce(in))) << after;
}

// Constants and identities spirv-opt's simplification folds are left to it:
// the passes decline the module, and compile() gives spirv-opt's result.
TEST(BackendsOptimize, StraightLinePassesLeaveFoldingToSpirvOpt) {
  const char* sources[] = {
      // A chain of constants added to a quotient (merged by spirv-opt, not by mergeChain).
      "float4 vs(float4 p : POSITION) : POSITION { return p / p.wzyx + 1 + 2; }\n",
      // Products with a factor in common, added, also once a member is forwarded.
      "float4 vs(float4 p : POSITION) : POSITION { float s = p.x; return float4(s * p.y + s * p.z, p.w, 1, 0); }\n",
      "float4 vs(float4 p : POSITION) : POSITION { float2 c = float2(2, 2); return float4(c.x * p.y + c.y * p.z, 0, 0, 1); }\n",
      "float4 vs(float4 p : POSITION) : POSITION { return -(-p); }\n",
      "float4 vs(float4 p : POSITION) : POSITION { float4 v = p.wzyx; return v.wzyx; }\n",
      // mix(x, y, 0) is x: spirv-opt's RedundantFMix.
      "float4 vs(float4 p : POSITION) : POSITION { return lerp(p, p.wzyx, 0.0); }\n",
      // A constant beside a negated operand: -a + c is c - a.
      "float4 vs(float4 p : POSITION) : POSITION { return float4(-p.x + 2, p.yzw); }\n",
  };
  for (const char* source : sources) {
    SCOPED_TRACE(source);
    std::vector<uint32_t> in = lowered(source, "vs", true);
    ASSERT_FALSE(in.empty());
    std::vector<uint32_t> own = in;
    EXPECT_FALSE(simplifyStraightLine(own));
    EXPECT_EQ(own, in);
    cgvk::CompileOptions options;
    options.entry = "vs";
    cgvk::CompileResult r = cgvk::compile(source, "fold.cg", options);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(opcodeCounts(r.spirv), opcodeCounts(spirvOptSimplifyAndDce(in))) << disassemble(r.spirv);
  }
  // Not a module: nothing done.
  std::vector<uint32_t> junk = {0x07230203u, 0x10000, 0, 100, 0, 0xffff0001u};
  auto before = junk;
  EXPECT_FALSE(simplifyStraightLine(junk));
  EXPECT_EQ(junk, before);
  std::vector<uint32_t> hugeBound = lowered(sources[0], "vs", true);
  hugeBound[3] = 0xfffffff0u;
  before = hugeBound;
  EXPECT_FALSE(simplifyStraightLine(hugeBound));
  EXPECT_EQ(hugeBound, before);
}

TEST(BackendsOptimize, UnrollingStopsAtTheGrowthLimit) {
  // 4096 iterations of a body of a few instructions: unrolled, hundreds of times the input.
  auto loop = glslang(R"(#version 450
layout(location = 0) in vec4 v;
layout(location = 0) out float o;
void main() { float acc = 0.0; for (int i = 0; i < 4096; ++i) acc = acc * v.x + float(i); o = acc; }
)", "vert");
  ASSERT_FALSE(loop.empty());
  auto o2 = loop, o3 = loop;
  std::string msg;
  ASSERT_TRUE(optimize(o2, 2, TargetEnv::Vulkan1_0, &msg)) << msg;
  ASSERT_TRUE(optimize(o3, 3, TargetEnv::Vulkan1_0, &msg)) << msg;
  EXPECT_LE(o3.size(), kMaxUnrollGrowth * loop.size());
  EXPECT_EQ(o3, o2);
  EXPECT_EQ(count(disassemble(o3), "OpLoopMerge"), 1u);
  // The hint -O3 sets for the unroller does not stay behind.
  EXPECT_EQ(count(disassemble(o3), "Unroll"), 0u) << disassemble(o3);
}

TEST(BackendsOptimize, RefusesBadLevelsAndInvalidModules) {
  auto words = glslang(kVertex, "vert");
  std::string msg;
  EXPECT_FALSE(optimize(words, 4, TargetEnv::Vulkan1_0, &msg));
  EXPECT_NE(msg.find("0..3"), std::string::npos) << msg;
  EXPECT_FALSE(optimize(words, -1, TargetEnv::Vulkan1_0, &msg));
  auto bad = words;
  bad.resize(bad.size() / 2);
  auto before = bad;
  EXPECT_FALSE(optimize(bad, 2, TargetEnv::Vulkan1_0, &msg));
  EXPECT_NE(msg.find("invalid before optimization"), std::string::npos) << msg;
  EXPECT_EQ(bad, before);
}

// CompileOptions::validate off: the module is not checked at all, and a
// valid program gives the same words at every level as with validation.
TEST(BackendsOptimize, WithoutValidationNothingIsChecked) {
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_0);
  std::vector<uint32_t> illTyped;
  ASSERT_TRUE(tools.Assemble(kIllTyped, &illTyped));
  auto words = illTyped;
  std::string msg;
  bool invalid = false;
  EXPECT_FALSE(validateAndOptimize(words, 0, TargetEnv::Vulkan1_0, &msg, &invalid));
  EXPECT_TRUE(invalid);
  EXPECT_TRUE(optimizeUnvalidated(words, 0, TargetEnv::Vulkan1_0, &msg)) << msg;
  EXPECT_EQ(words, illTyped);
  EXPECT_FALSE(optimizeUnvalidated(words, kMaxOptimizationLevel + 1, TargetEnv::Vulkan1_0, &msg));
  EXPECT_NE(msg.find("is not one of"), std::string::npos) << msg;

  // The seed (straight-line: cgvk's own -O1) and a program with a loop and
  // a call (spirv-opt at every level).
  std::string keyFrame = test::readFile(test::sourcePath("samples/keyframe/C6E3v_keyFrame.cg"));
  const char* looping =
      "float f(float x) { float s = 0; for (int i = 0; i < 4; i++) s += x * i; return s; }\n"
      "float4 main(float4 p : POSITION, uniform float k) : POSITION {\n"
      "  float a = p.x; if (k > 1) a = f(a); return float4(a, p.y, f(p.z), 1); }\n";
  for (auto [source, entry] : {std::pair{keyFrame.c_str(), "C6E3v_keyFrame"}, {looping, "main"}}) {
    for (int level = 0; level <= kMaxOptimizationLevel; ++level) {
      cgvk::CompileOptions options;
      options.entry = entry;
      options.optimizationLevel = level;
      cgvk::CompileResult checked = cgvk::compile(source, "p.cg", options);
      options.validate = false;
      cgvk::CompileResult trusted = cgvk::compile(source, "p.cg", options);
      ASSERT_TRUE(checked.ok() && trusted.ok()) << entry << " -O" << level;
      EXPECT_EQ(trusted.spirv, checked.spirv) << entry << " -O" << level;
      EXPECT_TRUE(validate(trusted.spirv, TargetEnv::Vulkan1_0, &msg)) << msg;
    }
  }
}

TEST(BackendsDisassemble, FriendlyNamesAndIndentation) {
  auto words = glslang(kVertex, "vert");
  std::string text = disassemble(words);
  EXPECT_NE(text.find("OpEntryPoint Vertex %main \"main\""), std::string::npos) << text;
  EXPECT_NE(text.find("%positionA = OpVariable"), std::string::npos) << text;
  EXPECT_NE(text.find("               OpCapability Shader"), std::string::npos) << text;
  std::string msg;
  EXPECT_EQ(disassemble({1, 2, 3}, &msg), "");
  EXPECT_FALSE(msg.empty());
  words[5] = (0xffffu << 16) | (words[5] & 0xffffu);  // first instruction runs past the end
  msg.clear();
  EXPECT_EQ(disassemble(words, &msg), "");
  EXPECT_FALSE(msg.empty());
}

struct GlslCase {
  uint32_t version;
  bool es;
};

TEST(BackendsCross, GlslThatGlslangAccepts) {
  auto vert = glslang(kVertex, "vert");
  auto frag = glslang(kFragment, "frag");
  for (GlslCase c : {GlslCase{450, false}, {330, false}, {120, false}, {100, true}, {300, true}, {310, true}}) {
    CrossOptions o;
    o.target = CrossTarget::Glsl;
    o.glslVersion = c.version;
    o.glslEs = c.es;
    // ESSL 1.00 is spelled without "es" (ESSL 3.00 section 3.3).
    std::string version = "#version " + std::to_string(c.version) + (c.es && c.version >= 300 ? " es" : "");
    for (auto [words, stage] : {std::pair{&vert, "vert"}, {&frag, "frag"}}) {
      std::string text, msg;
      ASSERT_TRUE(crossCompile(*words, o, nullptr, &text, &msg)) << version << " " << stage << ": " << msg;
      EXPECT_EQ(text.rfind(version, 0), 0u) << text;
      expectGlslangAccepts(text, stage, "");
    }
  }
}

TEST(BackendsCross, GlslVaryingsAreNamedBySemantic) {
  auto vert = glslang(kVertex, "vert");
  Reflection r = vertexReflection();
  std::string text, msg;
  ASSERT_TRUE(crossCompile(vert, {CrossTarget::Glsl, 330}, &r, &text, &msg)) << msg;
  EXPECT_NE(text.find("out vec4 cg_COLOR0;"), std::string::npos) << text;
  EXPECT_NE(text.find("out vec2 cg_TEXCOORD0;"), std::string::npos) << text;
  expectGlslangAccepts(text, "vert", "");
}

TEST(BackendsCross, HlslThatGlslangAccepts) {
  auto vert = glslang(kVertex, "vert");
  auto frag = glslang(kFragment, "frag");
  for (uint32_t sm : {30u, 40u, 50u}) {
    CrossOptions o;
    o.target = CrossTarget::Hlsl;
    o.hlslShaderModel = sm;
    for (auto [words, stage] : {std::pair{&vert, "vert"}, {&frag, "frag"}}) {
      std::string text, msg;
      ASSERT_TRUE(crossCompile(*words, o, nullptr, &text, &msg)) << sm << " " << stage << ": " << msg;
      expectGlslangAccepts(text, stage, "-V -D -e main -o /dev/null");
    }
  }
}

TEST(BackendsCross, HlslCarriesCgSemantics) {
  auto vert = glslang(kVertex, "vert");
  Reflection r = vertexReflection();
  CrossOptions o;
  o.target = CrossTarget::Hlsl;
  std::string text, msg;
  ASSERT_TRUE(crossCompile(vert, o, &r, &text, &msg)) << msg;
  EXPECT_NE(text.find("positionA : POSITION;"), std::string::npos) << text;
  EXPECT_NE(text.find("positionB : TEXCOORD1;"), std::string::npos) << text;
  EXPECT_NE(text.find("color : COLOR0;"), std::string::npos) << text;
  EXPECT_NE(text.find(" : SV_Position;"), std::string::npos) << text;
  EXPECT_NE(text.find("oColor : COLOR0;"), std::string::npos) << text;
  EXPECT_NE(text.find("oTexCoord : TEXCOORD0;"), std::string::npos) << text;
  EXPECT_EQ(text.find("TEXCOORD8"), std::string::npos) << text;
  expectGlslangAccepts(text, "vert", "-V -D -e main -o /dev/null");
}

TEST(BackendsCross, Msl) {
  auto vert = glslang(kVertex, "vert");
  CrossOptions o;
  o.target = CrossTarget::Msl;
  o.mslMajor = 2;
  o.mslMinor = 1;
  std::string text, msg;
  ASSERT_TRUE(crossCompile(vert, o, nullptr, &text, &msg)) << msg;
  EXPECT_NE(text.find("#include <metal_stdlib>"), std::string::npos) << text;
  EXPECT_NE(text.find("vertex main0_out main0("), std::string::npos) << text;
  EXPECT_NE(text.find("[[attribute(9)]]"), std::string::npos) << text;
  EXPECT_NE(text.find("[[position]]"), std::string::npos) << text;
}

TEST(BackendsCross, InvalidModulesGiveAMessage) {
  auto vert = glslang(kVertex, "vert");
  vert.resize(vert.size() - 4);
  for (CrossTarget t : {CrossTarget::Glsl, CrossTarget::Hlsl, CrossTarget::Msl}) {
    CrossOptions o;
    o.target = t;
    std::string text = "untouched", msg;
    EXPECT_FALSE(crossCompile(vert, o, nullptr, &text, &msg));
    EXPECT_EQ(text, "untouched");
    EXPECT_NE(msg.find("invalid module"), std::string::npos) << msg;
  }
}

TEST(BackendsCross, UnsupportedFeaturesGiveAMessage) {
  // Legacy GLSL (ESSL 1.00, GLSL 1.10) has no unsigned integers; SPIRV-Cross refuses them.
  auto frag = glslang(R"(#version 450
layout(location = 0) flat in uint count;
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(float(count)); }
)", "frag");
  for (GlslCase c : {GlslCase{100, true}, {110, false}}) {
    CrossOptions o;
    o.target = CrossTarget::Glsl;
    o.glslVersion = c.version;
    o.glslEs = c.es;
    std::string text, msg;
    EXPECT_FALSE(crossCompile(frag, o, nullptr, &text, &msg)) << text;
    EXPECT_NE(msg.find("SPIRV-Cross: "), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace cgvk::spirv_tools
