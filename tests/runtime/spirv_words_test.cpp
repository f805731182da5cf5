// The SPIR-V walk that the runtime's readers (program/spirv_scan) and
// rewrites (render/spirv_patch) share: modules built word by word as the
// SPIR-V 1.6 specification lays them out (2.3, "Physical Layout"; literal
// strings 2.2.1), and the one message each kind of malformed module gets.
#include <spirv/unified1/spirv.hpp>

#include <functional>
#include <initializer_list>
#include <string>

#include "program/spirv_scan.h"
#include "program/spirv_words.h"
#include "program/varyings.h"
#include "render/spirv_patch.h"
#include "runtime/support.h"

namespace cgvk {
namespace {

// A module written instruction by instruction.
struct Words {
  std::vector<uint32_t> w{spv::MagicNumber, 0x00010000, 0, 100, 0};

  // An instruction: its operands, then a literal string if `text` is given,
  // then `after`.
  Words& op(spv::Op code, std::initializer_list<uint32_t> operands, const char* text = nullptr,
            std::initializer_list<uint32_t> after = {}) {
    std::vector<uint32_t> inst{0};
    inst.insert(inst.end(), operands);
    if (text) {
      const std::string s(text);
      for (size_t i = 0; i <= s.size(); i += 4) {  // <=: the NUL takes a word of its own when s fills its last
        uint32_t word = 0;
        for (size_t b = 0; b < 4 && i + b < s.size(); ++b) word |= uint32_t(uint8_t(s[i + b])) << (8 * b);
        inst.push_back(word);
      }
    }
    inst.insert(inst.end(), after);
    inst[0] = (uint32_t(inst.size()) << 16) | uint32_t(code);
    w.insert(w.end(), inst.begin(), inst.end());
    return *this;
  }
};

// Ids of the modules below.
enum : uint32_t { kMain = 1, kFloat, kVec4, kInPtr, kOutPtr, kOutFloatPtr, kCoord, kDepth, kColor, kTex, kVoid, kFn };

// A fragment shader's interface: FragCoord spelled VPOS, FragDepth spelled
// DEPR, an input at location 1 spelled TEX1 and an output at location 2
// without a semantic string, as glslang's HLSL front end decorates them
// (SPV_GOOGLE_hlsl_functionality1's UserSemantic).
Words fragmentModule() {
  Words m;
  m.op(spv::OpCapability, {spv::CapabilityShader})
      .op(spv::OpExtension, {}, "SPV_GOOGLE_hlsl_functionality1")
      .op(spv::OpMemoryModel, {spv::AddressingModelLogical, spv::MemoryModelGLSL450})
      .op(spv::OpEntryPoint, {spv::ExecutionModelFragment, kMain}, "main", {kCoord, kDepth, kColor, kTex})
      .op(spv::OpName, {kTex}, "uv")
      .op(spv::OpDecorate, {kCoord, spv::DecorationBuiltIn, spv::BuiltInFragCoord})
      .op(spv::OpDecorateString, {kCoord, spv::DecorationUserSemantic}, "VPOS")
      .op(spv::OpDecorate, {kDepth, spv::DecorationBuiltIn, spv::BuiltInFragDepth})
      .op(spv::OpDecorateString, {kDepth, spv::DecorationUserSemantic}, "DEPR")
      .op(spv::OpDecorate, {kColor, spv::DecorationLocation, 2})
      .op(spv::OpDecorate, {kTex, spv::DecorationLocation, 1})
      .op(spv::OpDecorateString, {kTex, spv::DecorationUserSemantic}, "tex1")
      .op(spv::OpTypeFloat, {kFloat, 32})
      .op(spv::OpTypeVector, {kVec4, kFloat, 4})
      .op(spv::OpTypePointer, {kInPtr, spv::StorageClassInput, kVec4})
      .op(spv::OpTypePointer, {kOutPtr, spv::StorageClassOutput, kVec4})
      .op(spv::OpTypePointer, {kOutFloatPtr, spv::StorageClassOutput, kFloat})
      .op(spv::OpVariable, {kInPtr, kCoord, spv::StorageClassInput})
      .op(spv::OpVariable, {kOutFloatPtr, kDepth, spv::StorageClassOutput})
      .op(spv::OpVariable, {kOutPtr, kColor, spv::StorageClassOutput})
      .op(spv::OpVariable, {kInPtr, kTex, spv::StorageClassInput});
  return m;
}

// A vertex shader whose Position output's semantic string is POSITION0.
Words vertexModule() {
  Words m;
  m.op(spv::OpCapability, {spv::CapabilityShader})
      .op(spv::OpMemoryModel, {spv::AddressingModelLogical, spv::MemoryModelGLSL450})
      .op(spv::OpEntryPoint, {spv::ExecutionModelVertex, kMain}, "vmain", {kCoord})
      .op(spv::OpDecorate, {kCoord, spv::DecorationBuiltIn, spv::BuiltInPosition})
      .op(spv::OpDecorateString, {kCoord, spv::DecorationUserSemantic}, "POSITION0")
      .op(spv::OpTypeFloat, {kFloat, 32})
      .op(spv::OpTypeVector, {kVec4, kFloat, 4})
      .op(spv::OpTypePointer, {kOutPtr, spv::StorageClassOutput, kVec4})
      .op(spv::OpVariable, {kOutPtr, kCoord, spv::StorageClassOutput});
  return m;
}

const Varying* named(const std::vector<Varying>& list, const std::string& name) {
  for (const Varying& v : list)
    if (v.name == name) return &v;
  return nullptr;
}

TEST(SpirvScan, SemanticStringsAndBuiltinsTakeTheirCanonicalSpelling) {
  Reflection r = program::reflectModule(fragmentModule().w);
  EXPECT_EQ(r.stage, Stage::Fragment);
  EXPECT_EQ(r.entry, "main");
  ASSERT_EQ(r.inputs.size(), 2u);
  EXPECT_EQ(r.inputs[0].builtin, "FragCoord");
  EXPECT_EQ(r.inputs[0].semantic, "WPOS");  // written VPOS
  const Varying* uv = named(r.inputs, "uv");
  ASSERT_TRUE(uv);
  EXPECT_EQ(uv->semantic, "TEXCOORD1");  // written tex1
  EXPECT_EQ(uv->location, 1);
  ASSERT_EQ(r.outputs.size(), 2u);
  EXPECT_EQ(r.outputs[0].builtin, "FragDepth");
  EXPECT_EQ(r.outputs[0].semantic, "DEPTH");  // written DEPR
  EXPECT_EQ(r.outputs[1].semantic, "COLOR2");  // render target 2, from its location
  // The runtime finds them by any spelling of their semantic.
  EXPECT_EQ(program::findVaryings(r.inputs, "VPOS"), std::vector<size_t>{0});
  EXPECT_EQ(program::findVaryings(r.outputs, "depr"), std::vector<size_t>{0});
  EXPECT_EQ(program::findVaryings(r.outputs, "COL2"), std::vector<size_t>{1});

  Reflection v = program::reflectModule(vertexModule().w);
  ASSERT_EQ(v.outputs.size(), 1u);
  EXPECT_EQ(v.outputs[0].semantic, "POSITION");  // written POSITION0
  EXPECT_EQ(program::findVaryings(v.outputs, "HPOS"), std::vector<size_t>{0});
  EXPECT_EQ(program::scanModule(vertexModule().w).vertexEntry, "vmain");
  EXPECT_EQ(render::entryPointName(vertexModule().w), "vmain");
}

TEST(SpirvScan, RewritesKeepEveryOtherWord) {
  const std::vector<uint32_t> words = fragmentModule().w;
  std::vector<uint32_t> plain = program::withoutUserSemantics(words);
  // Three UserSemantic decorations (5 words each: 4 characters take a word,
  // their NUL another) and the extension (30 characters: 8 words, and 1) go.
  EXPECT_EQ(plain.size(), words.size() - 5 * 3 - 9);
  Reflection r = program::reflectModule(plain);
  EXPECT_EQ(r.inputs[0].semantic, "WPOS");  // from the built-in now
  std::vector<uint32_t> moved = program::relocateVaryings(words, {{1, 5}}, {{2, 0}});
  Reflection m = program::reflectModule(moved);
  EXPECT_EQ(named(m.inputs, "uv")->location, 5);
  EXPECT_EQ(m.outputs[1].location, 0);
  EXPECT_EQ(render::moveDescriptorSet(words, 0, 1), words);  // no DescriptorSet to move
  EXPECT_EQ(render::interfaceComponents(words, spv::StorageClassInput),
            (std::map<uint32_t, uint32_t>{{1, 4}}));
}

// Every reader and rewrite, each over the same malformed module.
struct Walk {
  const char* name;
  std::function<void(const std::vector<uint32_t>&)> run;
  const char* notModule;
  const char* malformed;
};

const char* kScanNotModule = "the program's code is not a SPIR-V module";
const char* kScanMalformed = "the program's SPIR-V module is truncated or malformed";
const char* kPatchNotModule = "internal error: not a SPIR-V module";
const char* kPatchMalformed = "internal error: malformed SPIR-V module";

std::vector<Walk> walks() {
  return {
      {"scanModule", [](const auto& w) { program::scanModule(w); }, kScanNotModule, kScanMalformed},
      {"reflectModule", [](const auto& w) { program::reflectModule(w); }, kScanNotModule, kScanMalformed},
      {"withoutUserSemantics", [](const auto& w) { program::withoutUserSemantics(w); }, kScanNotModule,
       kScanMalformed},
      {"entryPointName", [](const auto& w) { render::entryPointName(w); }, kPatchNotModule, kPatchMalformed},
      {"interfaceComponents", [](const auto& w) { render::interfaceComponents(w, spv::StorageClassOutput); },
       kPatchNotModule, kPatchMalformed},
      {"remapClipDepth", [](const auto& w) { render::remapClipDepth(w); }, kPatchNotModule, kPatchMalformed},
      {"moveDescriptorSet", [](const auto& w) { render::moveDescriptorSet(w, 0, 1); }, kPatchNotModule,
       kPatchMalformed},
      {"privatizeOutputs", [](const auto& w) { render::privatizeOutputs(w, {}); }, kPatchNotModule,
       kPatchMalformed},
      {"fitFragmentInputs", [](const auto& w) { render::fitFragmentInputs(w, {}); }, kPatchNotModule,
       kPatchMalformed},
      {"relocateVaryings", [](const auto& w) { program::relocateVaryings(w, {}, {}); }, kScanNotModule,
       kScanMalformed},
      {"addCapture",
       [](const auto& w) {
         Reflection r;
         program::addCapture(w, r);
       },
       kScanNotModule, kScanMalformed},
  };
}

std::string errorOf(const Walk& walk, const std::vector<uint32_t>& w) {
  try {
    walk.run(w);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SpirvWalk, MalformedModulesGetTheirMessage) {
  const std::vector<uint32_t> good = vertexModule().w;
  std::vector<uint32_t> zeroCount = good, truncated = good, badMagic = good;
  zeroCount[program::kSpirvHeaderWords + 2] &= 0xffffu;  // OpMemoryModel's word count: 0
  truncated.resize(truncated.size() - 1);               // the last OpVariable lacks its storage class
  badMagic[0] = 0x03022307;                            // the magic number's bytes swapped
  const std::vector<uint32_t> header(good.begin(), good.begin() + 4);  // the schema word missing
  // An entry point whose name fills its words without a NUL: the interface
  // id that should follow it becomes part of the string.
  Words unterminated;
  unterminated.op(spv::OpCapability, {spv::CapabilityShader})
      .op(spv::OpEntryPoint, {spv::ExecutionModelVertex, kMain, 0x6e69616d /* "main" without its NUL */});
  for (const Walk& walk : walks()) {
    EXPECT_EQ(errorOf(walk, zeroCount), walk.malformed) << walk.name << ", a word count of 0";
    EXPECT_EQ(errorOf(walk, truncated), walk.malformed) << walk.name << ", the last instruction cut";
    EXPECT_EQ(errorOf(walk, badMagic), walk.notModule) << walk.name << ", no magic number";
    EXPECT_EQ(errorOf(walk, header), walk.notModule) << walk.name << ", half a header";
    EXPECT_EQ(errorOf(walk, {}), walk.notModule) << walk.name << ", no words";
  }
  for (const char* name : {"scanModule", "reflectModule", "entryPointName", "interfaceComponents"}) {
    for (const Walk& walk : walks()) {
      if (std::string(walk.name) != name) continue;
      EXPECT_EQ(errorOf(walk, unterminated.w), walk.malformed) << walk.name << ", a name without its NUL";
    }
  }
}

TEST(SpirvWalk, InstructionsReadOnlyTheirOwnWords) {
  Words m;
  m.op(spv::OpName, {7}, "abcd");  // four bytes fill a word: the NUL takes one of its own
  m.op(spv::OpCapability, {spv::CapabilityShader});
  std::vector<std::string> names;
  std::vector<uint32_t> counts;
  program::forEachInstruction(m.w, {"not", "malformed"}, [&](const program::Instruction& in) {
    counts.push_back(in.count());
    if (in.op() == spv::OpName) {
      uint32_t next = 0;
      names.push_back(in.string(2, &next));
      EXPECT_EQ(next, in.count());
      EXPECT_THROW(in.word(in.count()), Error);  // past the instruction: the next one's first word
    }
  });
  EXPECT_EQ(names, std::vector<std::string>{"abcd"});
  EXPECT_EQ(counts, (std::vector<uint32_t>{4, 2}));
  EXPECT_EQ(program::instructionWord(spv::OpCapability, 2), 0x00020011u);  // OpCapability: opcode 17
}


// A geometry module as cgc writes it: the Geometry model is a stage of its
// own, each AttribArray an Input array whose element is the varying, and
// the execution modes give the primitives and counts. The OpenGL depth
// rewrite touches only the Position output (the input array is decorated
// Position too).
TEST(SpirvScan, GeometryModulesReadAsGeometryPrograms) {
  CompileOptions o;
  o.entry = "g";
  o.stage = Stage::Geometry;
  CompileResult c = compile(
      "LINE LINE_OUT void g(AttribArray<float4> p : POSITION, AttribArray<float2> uv : TEXCOORD1) {\n"
      "  for (int i = 0; i < 2; i++) emitVertex(p[i] : POSITION, uv[i] : TEXCOORD1);\n"
      "}\n",
      "g.cg", o);
  ASSERT_TRUE(c.ok());
  Reflection r = program::reflectModule(c.spirv);
  EXPECT_EQ(r.stage, Stage::Geometry);
  EXPECT_EQ(r.inputPrimitive, InputPrimitive::Line);
  EXPECT_EQ(r.outputPrimitive, OutputPrimitive::Line);
  EXPECT_EQ(r.maxVertices, 2u);
  EXPECT_EQ(r.invocations, 1u);
  const Varying* uv = nullptr;
  for (const Varying& in : r.inputs) uv = in.location == 3 ? &in : uv;  // TEXCOORD1
  ASSERT_TRUE(uv);
  EXPECT_EQ(uv->vertices, 2u);
  EXPECT_EQ(uv->type.components(), 2u);
  bool position = false;
  for (const Varying& out : r.outputs) position = position || out.builtin == "Position";
  EXPECT_TRUE(position);

  auto adds = [](const std::vector<uint32_t>& w) {
    size_t n = 0;
    program::forEachInstruction(w, {"not a module", "malformed"},
                                [&](const program::Instruction& in) { n += in.op() == spv::OpFAdd; });
    return n;
  };
  const std::vector<uint32_t> remapped = render::remapClipDepth(c.spirv);
  EXPECT_GT(adds(remapped), adds(c.spirv));  // a (z + w) / 2 before each store of the output
  EXPECT_EQ(program::reflectModule(remapped).inputs.size(), r.inputs.size());
}

}  // namespace
}  // namespace cgvk
