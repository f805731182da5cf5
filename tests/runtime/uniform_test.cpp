// Uniform packing from reflection: byte placement on the CPU, then the same
// block read by a GLSL program on lavapipe (struct members, arrays, arrays
// of structs, a non-square row-major matrix, int and bool leaves, and an
// int vertex input).
#include <cmath>
#include <cstring>

#include "program/uniform_block.h"
#include "runtime/support.h"

namespace cgvk {
namespace {

using namespace cgvk::test;

// The std140 layout of the GLSL block below, worked out by hand from the
// std140 rules (vec3 aligns to 16, arrays and structs round to 16).
Reflection blockReflection() {
  Reflection r;
  r.uniformBlockSize = 224;
  r.uniforms = {
      leaf("light.eyePosition", floatN(3), 0),
      leaf("light.lightPosition", floatN(3), 16),
      leaf("light.lightColor", floatN(4), 32),
      leaf("light.specularExponent", float1(), 48),
      leaf("light.ambient", float1(), 52),
      leaf("weights", float1(), 64, 3, 16),
      leaf("offsets", floatN(2), 112, 2, 16),
      leaf("skew", floatRxC(2, 3), 144, 0, 0, 16),  // Cg float2x3: 2 rows of 3
      leaf("count", type(ScalarKind::Int, 1, "int"), 176),
      leaf("enabled", type(ScalarKind::Bool, 1, "bool"), 180),
      leaf("lights[0].color", floatN(4), 192),
      leaf("lights[1].color", floatN(4), 208),
  };
  return r;
}

float floatAt(const program::UniformBlock& b, uint32_t offset) {
  float f;
  std::memcpy(&f, b.bytes().data() + offset, 4);
  return f;
}
int32_t intAt(const program::UniformBlock& b, uint32_t offset) {
  int32_t i;
  std::memcpy(&i, b.bytes().data() + offset, 4);
  return i;
}

TEST(UniformBlock, PlacesLeavesByReflection) {
  program::UniformBlock block(blockReflection());
  ASSERT_EQ(block.bytes().size(), 224u);
  block.set("light.lightPosition", std::vector<float>{4, 5, 6});
  block.set("light.ambient", std::vector<float>{0.25f});
  block.set("weights", std::vector<float>{1, 2, 3});
  block.set("weights[1]", std::vector<float>{20});
  block.set("offsets[1]", std::vector<float>{7, 8});
  block.set("skew", std::vector<float>{1, 2, 3, 4, 5, 6});
  block.set("count", std::vector<int32_t>{-7});
  block.set("enabled", std::vector<int32_t>{5});
  block.set("lights[1].color", std::vector<int32_t>{1, 2, 3, 4});  // ints convert for float leaves
  EXPECT_EQ(floatAt(block, 16), 4);
  EXPECT_EQ(floatAt(block, 24), 6);
  EXPECT_EQ(floatAt(block, 52), 0.25f);
  EXPECT_EQ(floatAt(block, 64), 1);
  EXPECT_EQ(floatAt(block, 80), 20);
  EXPECT_EQ(floatAt(block, 96), 3);
  EXPECT_EQ(floatAt(block, 128), 7);
  EXPECT_EQ(floatAt(block, 132), 8);
  // Row-major: row r at offset + 16 r, its columns consecutive.
  EXPECT_EQ(floatAt(block, 144), 1);
  EXPECT_EQ(floatAt(block, 152), 3);
  EXPECT_EQ(floatAt(block, 160), 4);
  EXPECT_EQ(floatAt(block, 168), 6);
  EXPECT_EQ(intAt(block, 176), -7);
  EXPECT_EQ(intAt(block, 180), 1);  // bool is a 32-bit 0 or 1
  EXPECT_EQ(floatAt(block, 220), 4);
  EXPECT_EQ(floatAt(block, 0), 0);  // never set: zero
}

TEST(UniformBlock, ColumnMajorMatricesAndDefaults) {
  Reflection r;
  r.uniformBlockSize = 64;
  r.uniforms = {leaf("m", floatRxC(2, 3), 0, 0, 0, 16), leaf("scale", float1(), 48), leaf("flags", type(ScalarKind::Int, 2, "int2"), 56)};
  r.uniforms[0].rowMajor = false;  // column c at offset + 16 c
  r.uniforms[1].defaultValue = {2.5};
  r.uniforms[2].defaultValue = {3, -4};
  program::UniformBlock block(r);
  EXPECT_EQ(floatAt(block, 48), 2.5f);
  EXPECT_EQ(intAt(block, 56), 3);
  EXPECT_EQ(intAt(block, 60), -4);
  block.set("m", std::vector<float>{1, 2, 3, 4, 5, 6});
  EXPECT_EQ(floatAt(block, 0), 1);
  EXPECT_EQ(floatAt(block, 4), 4);
  EXPECT_EQ(floatAt(block, 16), 2);
  EXPECT_EQ(floatAt(block, 36), 6);

  r.uniforms[1].defaultValue = {1, 2};
  CGVK_EXPECT_ERROR(program::UniformBlock{r}, "reflection of uniform 'scale' has a default of 2 values; its type needs 1");
  r.uniforms[1].defaultValue.clear();
  r.uniforms[2].offset = 60;
  CGVK_EXPECT_ERROR(program::UniformBlock{r}, "reflection of uniform 'flags' reaches byte 68 of a 64-byte uniform block");
}

TEST(UniformBlock, ErrorsNameThePath) {
  program::UniformBlock block(blockReflection());
  CGVK_EXPECT_ERROR(block.set("light.eyePositon", std::vector<float>{1, 2, 3}), "did you mean 'light.eyePosition'?");
  CGVK_EXPECT_ERROR(block.set("light", std::vector<float>{1}), "unknown uniform 'light'; did you mean 'light.eyePosition'");
  CGVK_EXPECT_ERROR(block.set("light.eyePosition", std::vector<float>{1, 2}),
                    "uniform 'light.eyePosition' (float3) expects 3 values, got 2");
  CGVK_EXPECT_ERROR(block.set("weights", std::vector<float>{1, 2}), "uniform 'weights' (float[3]) expects 3 values, got 2");
  CGVK_EXPECT_ERROR(block.set("offsets", std::vector<float>{1, 2}), "expects 4 values (2 elements of 2), got 2");
  CGVK_EXPECT_ERROR(block.set("weights[3]", std::vector<float>{1}), "uniform 'weights' has 3 elements; index 3 is out of range");
  CGVK_EXPECT_ERROR(block.set("count", std::vector<float>{1}), "uniform 'count' is int: set it with integers");
  CGVK_EXPECT_ERROR(block.set("skew", std::vector<float>(9, 0)), "(float2x3) expects 6 values (2 rows of 3), got 9");
}

const char* kBlockProgram = R"(#version 450
struct Light { vec3 eyePosition; vec3 lightPosition; vec4 lightColor; float specularExponent; float ambient; };
struct Lamp { vec4 color; };
layout(set = 0, binding = 0, std140) uniform Globals {
  Light light;
  float weights[3];
  vec2 offsets[2];
  layout(row_major) mat3x2 skew;  // GLSL's 3 columns x 2 rows: Cg's float2x3
  int count;
  bool enabled;
  Lamp lights[2];
};
layout(location = 0) in vec3 p;      // POSITION
layout(location = 7) in int index;   // BLENDINDICES
layout(xfb_buffer = 0, xfb_stride = 128) out;
out gl_PerVertex { layout(xfb_buffer = 0, xfb_offset = 0) vec4 gl_Position; };
layout(location = 0, xfb_buffer = 0, xfb_offset = 16) out vec4 oA;
layout(location = 1, xfb_buffer = 0, xfb_offset = 32) out vec4 oB;
layout(location = 2, xfb_buffer = 0, xfb_offset = 48) out vec4 oC;
layout(location = 3, xfb_buffer = 0, xfb_offset = 64) out vec4 oD;
layout(location = 4, xfb_buffer = 0, xfb_offset = 80) out vec4 oE;
layout(location = 5, xfb_buffer = 0, xfb_offset = 96) out vec2 oF;
layout(location = 6, xfb_buffer = 0, xfb_offset = 104) flat out ivec2 oG;
layout(location = 7, xfb_buffer = 0, xfb_offset = 112) out vec4 oH;
void main() {
  gl_Position = vec4(p, 1.0);
  oA = vec4(light.eyePosition, light.specularExponent);
  oB = vec4(light.lightPosition, light.ambient);
  oC = light.lightColor;
  oD = vec4(weights[0], weights[1], weights[2], weights[index]);
  oE = vec4(offsets[0], offsets[1]);
  oF = skew * p;
  oG = ivec2(count + index, enabled ? 1 : 0);
  oH = lights[index & 1].color;
}
)";

Reflection blockProgramReflection() {
  Reflection r = blockReflection();
  r.inputs = {varying("p", "POSITION", floatN(3), 0), varying("index", "BLENDINDICES", type(ScalarKind::Int, 1, "int"), 7)};
  r.outputs = {varying("oPosition", "POSITION", floatN(4), -1, 0, "Position"),
               varying("oA", "TEXCOORD0", floatN(4), 8, 16),
               varying("oB", "TEXCOORD1", floatN(4), 9, 32),
               varying("oC", "TEXCOORD2", floatN(4), 10, 48),
               varying("oD", "TEXCOORD3", floatN(4), 11, 64),
               varying("oE", "TEXCOORD4", floatN(4), 12, 80),
               varying("oF", "TEXCOORD5", floatN(2), 13, 96),
               varying("oG", "TEXCOORD6", type(ScalarKind::Int, 2, "int2"), 14, 104),
               varying("oH", "TEXCOORD7", floatN(4), 15, 112)};
  r.captureStride = 128;
  return r;
}

TEST(UniformBlock, DeviceReadsWhatReflectionDescribes) {
  auto device = validatedDevice();
  auto program = VertexProgram::fromCompiled(device, module(kBlockProgram, blockProgramReflection()));
  const std::vector<float> p = {1, 2, 3, -1, 0.5f, 4, 2, -3, 0.25f, 0, 0, 1};
  const std::vector<int32_t> index = {0, 1, 2, 1};
  const float skew[2][3] = {{1, 2, 3}, {-4, 5, 0.5f}};  // not square, not symmetric
  program->setInput("POSITION", p, 3);
  program->setInput("index", index, 1);
  program->setUniform("light.eyePosition", {0.5f, 1.5f, 2.5f});
  program->setUniform("light.lightPosition", {-1, -2, -3});
  program->setUniform("light.lightColor", {0.1f, 0.2f, 0.3f, 0.4f});
  program->setUniform("light.specularExponent", {32});
  program->setUniform("light.ambient", {0.125f});
  program->setUniform("weights", {10, 20, 30});
  program->setUniform("offsets", {1, 2, 3, 4});
  program->setUniform("offsets[0]", {-1, -2});
  program->setUniform("skew", std::vector<float>(&skew[0][0], &skew[0][0] + 6));
  program->setUniform("count", std::vector<int32_t>{100});
  program->setUniform("enabled", std::vector<int32_t>{1});
  program->setUniform("lights[0].color", {1, 0, 0, 1});
  program->setUniform("lights[1].color", {0, 1, 0, 1});
  program->run(4);

  const std::vector<float> oA = program->output("oA"), oB = program->output("oB"), oC = program->output("oC"),
                           oD = program->output("oD"), oE = program->output("oE"), oF = program->output("oF"),
                           oH = program->output("oH");
  const std::vector<int32_t> oG = program->outputInts("oG");
  for (int v = 0; v < 4; ++v) {
    SCOPED_TRACE("vertex " + std::to_string(v));
    EXPECT_EQ(std::vector<float>(oA.begin() + v * 4, oA.begin() + v * 4 + 4), (std::vector<float>{0.5f, 1.5f, 2.5f, 32}));
    EXPECT_EQ(std::vector<float>(oB.begin() + v * 4, oB.begin() + v * 4 + 4), (std::vector<float>{-1, -2, -3, 0.125f}));
    EXPECT_EQ(std::vector<float>(oC.begin() + v * 4, oC.begin() + v * 4 + 4), (std::vector<float>{0.1f, 0.2f, 0.3f, 0.4f}));
    EXPECT_EQ(std::vector<float>(oD.begin() + v * 4, oD.begin() + v * 4 + 4),
              (std::vector<float>{10, 20, 30, 10.0f * (index[v] + 1)}));
    EXPECT_EQ(std::vector<float>(oE.begin() + v * 4, oE.begin() + v * 4 + 4), (std::vector<float>{-1, -2, 3, 4}));
    // mul(skew, p) in Cg: each result component is a row of skew dotted with p.
    for (int r = 0; r < 2; ++r) {
      double want = 0;
      for (int c = 0; c < 3; ++c) want += double(skew[r][c]) * p[v * 3 + c];
      EXPECT_NEAR(oF[v * 2 + r], want, 1e-6 * std::max(1.0, std::fabs(want)));
    }
    EXPECT_EQ(oG[v * 2], 100 + index[v]);
    EXPECT_EQ(oG[v * 2 + 1], 1);
    EXPECT_EQ(oH[v * 4 + 1], (index[v] & 1) ? 1.0f : 0.0f);
    EXPECT_EQ(oH[v * 4], (index[v] & 1) ? 0.0f : 1.0f);
  }
  EXPECT_EQ(program->output("oG")[2], 101.0f);  // int outputs also read as floats

  // Float data for an int input must hold whole numbers.
  program->setInput("BLENDINDICES", std::vector<float>{1, 1, 0, 0}, 1);
  program->setUniform("enabled", std::vector<int32_t>{0});
  program->run(4);
  EXPECT_EQ(program->outputInts("oG"), (std::vector<int32_t>{101, 0, 101, 0, 100, 0, 100, 0}));
  CGVK_EXPECT_ERROR(program->setInput("index", std::vector<float>{1.5f}, 1), "is not a whole number in range for int");
}

}  // namespace
}  // namespace cgvk
