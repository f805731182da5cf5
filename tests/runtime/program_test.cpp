// VertexProgram on lavapipe with a GLSL stand-in for C6E3v_keyFrame: the
// same interface the compiler promises (inputs at the Cg attribute
// locations, one std140 block with a row-major matrix, every output
// captured), checked against the seed's formula computed on the CPU.
#include <cmath>

#include "runtime/support.h"

namespace cgvk {
namespace {

using namespace cgvk::test;

// C6E3v_keyFrame by hand: position = lerp(positionA, positionB, blend);
// oPosition = mul(modelViewProj, float4(position, 1)); the rest passes.
const char* kKeyFrame = R"(#version 450
layout(location = 0) in vec3 positionA;   // POSITION
layout(location = 9) in vec3 positionB;   // TEXCOORD1
layout(location = 3) in vec4 color;       // COLOR0
layout(location = 8) in vec2 texCoord;    // TEXCOORD0
layout(set = 0, binding = 0, std140) uniform Globals {
  float keyFrameBlend;                     // offset 0
  layout(row_major) mat4 modelViewProj;    // offset 16, row r at 16 + 16 r
};
layout(xfb_buffer = 0, xfb_stride = 40) out;
out gl_PerVertex { layout(xfb_buffer = 0, xfb_offset = 0) vec4 gl_Position; };
layout(location = 8, xfb_buffer = 0, xfb_offset = 16) out vec2 oTexCoord;
layout(location = 3, xfb_buffer = 0, xfb_offset = 24) out vec4 oColor;
void main() {
  vec3 position = mix(positionA, positionB, keyFrameBlend);
  gl_Position = modelViewProj * vec4(position, 1.0);
  oTexCoord = texCoord;
  oColor = color;
}
)";

Reflection keyFrameReflection() {
  Reflection r;
  r.entry = "main";
  r.inputs = {varying("positionA", "POSITION", floatN(3), 0), varying("positionB", "TEXCOORD1", floatN(3), 9),
              varying("color", "COLOR0", floatN(4), 3), varying("texCoord", "TEXCOORD0", floatN(2), 8)};
  r.outputs = {varying("oPosition", "POSITION", floatN(4), -1, 0, "Position"),
               varying("oTexCoord", "TEXCOORD0", floatN(2), 8, 16), varying("oColor", "COLOR0", floatN(4), 3, 24)};
  r.uniformBlockSize = 80;
  r.uniforms = {leaf("keyFrameBlend", float1(), 0), leaf("modelViewProj", floatRxC(4, 4), 16, 0, 0, 16)};
  r.captureStride = 40;
  return r;
}

// A perspective-like projection, deliberately not symmetric, so that a
// transposed upload gives different numbers.
const std::vector<float> kProjection = {1.2f, 0.1f,  0.3f,   0.5f,   //
                                        0.0f, 1.6f,  -0.2f,  0.25f,  //
                                        0.0f, 0.0f,  -1.02f, -0.2f,  //
                                        0.0f, 0.05f, -1.0f,  0.0f};
const std::vector<float> kPositionA = {0, 0, 0, 1, 2, 3, -1, 0.5f, 2, 4, -3, -6, 0.25f, 0.75f, -1.5f};
const std::vector<float> kPositionB = {1, 1, 1, -2, 0, 1, 3, 2.5f, -4, 0, 0, -1, 10, -10, 5};
const std::vector<float> kColor = {1, 0, 0, 1, 0, 1, 0, 0.5f, 0, 0, 1, 0.25f, 0.1f, 0.2f, 0.3f, 0.4f, 1, 1, 1, 0};
const std::vector<float> kTexCoord = {0, 0, 1, 0, 0, 1, 1, 1, 0.5f, 0.25f};
constexpr uint32_t kVertices = 5;

// The seed's formula in double precision, on the CPU.
std::vector<double> expectedPositions(const std::vector<float>& m, double blend, uint32_t count) {
  std::vector<double> out;
  for (uint32_t v = 0; v < count; ++v) {
    double p[4] = {0, 0, 0, 1};
    for (int k = 0; k < 3; ++k) p[k] = kPositionA[v * 3 + k] + blend * (kPositionB[v * 3 + k] - kPositionA[v * 3 + k]);
    for (int r = 0; r < 4; ++r) {
      double sum = 0;
      for (int c = 0; c < 4; ++c) sum += double(m[r * 4 + c]) * p[c];
      out.push_back(sum);
    }
  }
  return out;
}

void expectNear(const std::vector<float>& got, const std::vector<double>& want, double tolerance) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i)
    EXPECT_NEAR(got[i], want[i], tolerance * std::max(1.0, std::fabs(want[i]))) << "component " << i;
}

class KeyFrameProgram : public ::testing::Test {
 protected:
  void SetUp() override {
    device = validatedDevice();
    program = VertexProgram::fromCompiled(device, module(kKeyFrame, keyFrameReflection()));
  }
  void bindAll() {
    program->setInput("POSITION", kPositionA, 3);
    program->setInput("positionB", kPositionB, 3);
    program->setInput("color", kColor, 4);
    program->setInput("TEXCOORD0", kTexCoord, 2);
    program->setUniform("modelViewProj", kProjection);
    program->setUniform("keyFrameBlend", {0.53f});
  }
  std::shared_ptr<Device> device;
  std::shared_ptr<VertexProgram> program;
};

TEST_F(KeyFrameProgram, MatchesTheSeedFormula) {
  bindAll();
  program->run(kVertices);
  EXPECT_EQ(program->vertexCount(), kVertices);
  // Float arithmetic of a few terms against a double reference.
  expectNear(program->output("oPosition"), expectedPositions(kProjection, 0.53f, kVertices), 1e-5);
  EXPECT_EQ(program->output("POSITION"), program->output("oPosition"));  // by semantic or name
  EXPECT_EQ(program->output("oColor"), kColor);                          // passed through exactly
  EXPECT_EQ(program->output("texcoord"), kTexCoord);                     // TEXCOORD means TEXCOORD0
  EXPECT_TRUE(device->validationMessages().empty());
}

// Inputs and outputs by the other spellings of their semantics
// (grammar/semantics.def's aliases; cg-facts, "Output semantics").
TEST_F(KeyFrameProgram, AliasesOfASemanticNameItsVarying) {
  program->setInput("position0", kPositionA, 3);  // POSITION
  program->setInput("TEX1", kPositionB, 3);       // TEXCOORD1
  program->setInput("DIFFUSE", kColor, 4);        // COLOR0
  program->setInput("tex0", kTexCoord, 2);        // TEXCOORD0
  program->setUniform("modelViewProj", kProjection);
  program->setUniform("keyFrameBlend", {0.53f});
  program->run(kVertices);
  expectNear(program->output("POSITION0"), expectedPositions(kProjection, 0.53f, kVertices), 1e-5);
  EXPECT_EQ(program->output("HPOS"), program->output("oPosition"));
  EXPECT_EQ(program->output("COL0"), kColor);
  EXPECT_EQ(program->output("TEX0"), kTexCoord);
}

TEST_F(KeyFrameProgram, RerunsWithNewUniformsAndMoreVertices) {
  bindAll();
  program->run(3);
  expectNear(program->output("oPosition"), expectedPositions(kProjection, 0.53f, 3), 1e-5);
  program->setUniform("keyFrameBlend", {0.25f});
  program->run(3);  // only the uniform changed
  expectNear(program->output("oPosition"), expectedPositions(kProjection, 0.25f, 3), 1e-5);
  program->run(kVertices);  // the capture buffer grows
  expectNear(program->output("oPosition"), expectedPositions(kProjection, 0.25f, kVertices), 1e-5);
  program->run(0);
  EXPECT_TRUE(program->output("oColor").empty());
}

TEST_F(KeyFrameProgram, MissingComponentsReadZeroZeroZeroOne) {
  bindAll();
  // Three numbers per colour and one per texture coordinate, as
  // glVertexAttribPointer with a smaller size would feed them.
  std::vector<float> rgb, s;
  for (uint32_t v = 0; v < kVertices; ++v) {
    for (int k = 0; k < 3; ++k) rgb.push_back(kColor[v * 4 + k]);
    s.push_back(kTexCoord[v * 2]);
  }
  program->setInput("COLOR", rgb, 3);
  program->setInput("texCoord", s, 1);
  program->run(kVertices);
  std::vector<float> color = program->output("COLOR0"), tex = program->output("oTexCoord");
  for (uint32_t v = 0; v < kVertices; ++v) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(color[v * 4 + k], kColor[v * 4 + k]);
    EXPECT_EQ(color[v * 4 + 3], 1.0f);
    EXPECT_EQ(tex[v * 2], kTexCoord[v * 2]);
    EXPECT_EQ(tex[v * 2 + 1], 0.0f);
  }
}

TEST_F(KeyFrameProgram, BadInputsAreNamed) {
  CGVK_EXPECT_ERROR(program->setInput("NORMAL", kPositionA, 3),
                    "unknown varying input 'NORMAL'; the inputs are positionA (POSITION), positionB (TEXCOORD1)");
  CGVK_EXPECT_ERROR(program->setInput("positionA", kColor, 4), "positionA (POSITION, float3) takes 1 to 3 components");
  CGVK_EXPECT_ERROR(program->setInput("positionA", std::vector<float>{1, 2, 3, 4}, 3), "not a whole number of vertices");
  program->setInput("POSITION", kPositionA, 3);
  program->setInput("TEXCOORD1", kPositionB, 3);
  program->setInput("COLOR0", kColor, 4);
  CGVK_EXPECT_ERROR(program->run(kVertices), "varying input texCoord (TEXCOORD0, float2) is not bound");
  program->setInput("TEXCOORD0", std::vector<float>(kTexCoord.begin(), kTexCoord.begin() + 4), 2);
  CGVK_EXPECT_ERROR(program->run(kVertices), "texCoord (TEXCOORD0, float2) has 2 vertices; the run needs 5");
  CGVK_EXPECT_ERROR(program->output("oColor"), "call run() before");
  program->run(2);
  CGVK_EXPECT_ERROR(program->output("oNormal"), "unknown output 'oNormal'; the outputs are oPosition (POSITION)");
  CGVK_EXPECT_ERROR(program->outputInts("oColor"), "holds floats");
}

TEST_F(KeyFrameProgram, BadUniformsAreNamed) {
  CGVK_EXPECT_ERROR(program->setUniform("keyFrameBlnd", {0.5f}), "unknown uniform 'keyFrameBlnd'; did you mean 'keyFrameBlend'?");
  CGVK_EXPECT_ERROR(program->setUniform("zzz", {0.5f}), "unknown uniform 'zzz'; the uniforms are keyFrameBlend, modelViewProj");
  CGVK_EXPECT_ERROR(program->setUniform("keyFrameBlend", {0.5f, 1}), "uniform 'keyFrameBlend' (float) expects 1 value, got 2");
  CGVK_EXPECT_ERROR(program->setUniform("modelViewProj", std::vector<float>(9, 1.0f)),
                    "uniform 'modelViewProj' (float4x4) expects 16 values (4 rows of 4), got 9");
}

// Cg buffers are drawn by the graphics path (RenderProgram): vertex runs
// refuse them by name, and the compute wrapper does not compile them.
TEST(VertexProgram, BuffersGoToTheGraphicsPath) {
  auto device = validatedDevice();
  const char* source =
      "struct T { float4 scale; };\n"
      "void main(float4 p : POSITION, out float4 o : POSITION, out float4 c : TEXCOORD0, uniform T t : BUFFER[2]) {\n"
      "  o = p; c = p * t.scale;\n"
      "}\n";
  CompileOptions options;
  CGVK_EXPECT_ERROR(VertexProgram::fromSource(device, source, "buffer.cg", options),
                    "the program reads buffer 't' (BUFFER[2]); Cg buffers are drawn by the graphics path");
  options.vertexMode = VertexOutputMode::Compute;
  CompileResult compute = compile(source, "buffer.cg", options);
  EXPECT_FALSE(compute.ok());
  EXPECT_NE(renderDiagnostics(compute.diagnostics, DiagnosticFormat::Cgc)
                .find("error C3007: buffer 't' (BUFFER[2]) is not supported in compute batch mode"),
            std::string::npos)
      << renderDiagnostics(compute.diagnostics, DiagnosticFormat::Cgc);
}

TEST(VertexProgram, RejectsModulesItCannotRun) {
  auto device = validatedDevice();
  CompileResult failed;
  Diagnostic d;
  d.location.file = "bad.cg";
  d.location.line = 3;
  d.code = "C1008";
  d.message = "undefined variable 'q'";
  failed.diagnostics.push_back(d);
  CGVK_EXPECT_ERROR(VertexProgram::fromCompiled(device, failed), "bad.cg(3) : error C1008: undefined variable 'q'");

  // The same shader without transform feedback: outputs could not be read.
  std::string graphics = kKeyFrame;
  for (const char* cut : {"layout(xfb_buffer = 0, xfb_stride = 40) out;", "layout(xfb_buffer = 0, xfb_offset = 0) ",
                          "xfb_buffer = 0, xfb_offset = 16", "xfb_buffer = 0, xfb_offset = 24"}) {
    size_t at = graphics.find(cut);
    ASSERT_NE(at, std::string::npos) << cut;
    graphics.erase(at, std::string(cut).size());
  }
  for (size_t at; (at = graphics.find("location = 8, )")) != std::string::npos;) graphics.replace(at, 15, "location = 8)");
  for (size_t at; (at = graphics.find("location = 3, )")) != std::string::npos;) graphics.replace(at, 15, "location = 3)");
  CGVK_EXPECT_ERROR(VertexProgram::fromCompiled(device, module(graphics, keyFrameReflection())),
                    "compile it with VertexOutputMode::TransformFeedback");

  Reflection matrixInput = keyFrameReflection();
  matrixInput.inputs[0].type = floatRxC(4, 4);
  matrixInput.inputs[0].type.scalar = ScalarKind::Int;  // float matrices take one attribute a row; others none
  CGVK_EXPECT_ERROR(VertexProgram::fromCompiled(device, module(kKeyFrame, matrixInput)),
                    "only scalar, vector and float matrix inputs are supported");
  Reflection badOffset = keyFrameReflection();
  badOffset.outputs[2].captureOffset = 32;
  CGVK_EXPECT_ERROR(VertexProgram::fromCompiled(device, module(kKeyFrame, badOffset)), "outside the 40-byte capture record");
  CGVK_EXPECT_ERROR(VertexProgram::fromCompiled(nullptr, module(kKeyFrame, keyFrameReflection())), "no device");
}

// A reflection that leaves out an input the shader reads makes an invalid
// pipeline; the validation layer's message must surface as an Error.
TEST(VertexProgram, ValidationMessagesBecomeErrors) {
  Reflection missing = keyFrameReflection();
  missing.inputs.pop_back();  // texCoord at location 8 gets no attribute
  auto device = validatedDevice();
  try {
    VertexProgram::fromCompiled(device, module(kKeyFrame, missing));
    ADD_FAILURE() << "an invalid pipeline passed validation";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("Vulkan validation failed during pipeline creation"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(device->validationMessages().empty());

  DeviceOptions lenient = validatedOptions();
  lenient.failOnValidation = false;
  auto quiet = Device::create(lenient);
  EXPECT_NO_THROW(VertexProgram::fromCompiled(quiet, module(kKeyFrame, missing)));
  EXPECT_FALSE(quiet->validationMessages().empty());
}

}  // namespace
}  // namespace cgvk
