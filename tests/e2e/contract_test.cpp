// The compiler/runtime contract on real Cg: programs compiled in process
// with VertexProgram::fromSource, whose uniforms (defaults, arrays,
// non-square row-major matrices, arrays of structs, int and bool) and
// inputs (float and int) travel only through the compiler's reflection.
// Expected values come from the Cg semantics, computed on the CPU.
#include <cmath>

#include "runtime/support.h"

namespace cgvk {
namespace {

using namespace cgvk::test;

const char* kRich = R"(
struct Lamp { float3 color; float power; };
uniform float scale = 2.0;  // a default the test never overrides
void main(float3 p : POSITION,
          int index : BLENDINDICES,
          out float4 oPosition : POSITION,
          out float4 oA : TEXCOORD0,
          out float2 oSkew : TEXCOORD1,
          out float4 oLamp : TEXCOORD2,
          out int2 oInts : TEXCOORD3,
          uniform float weights[3],
          uniform float2x3 skew,
          uniform float3x4 tall,
          uniform Lamp lamps[2],
          uniform int count,
          uniform bool enabled)
{
  oPosition = float4(p * scale, 1);
  oA = float4(weights[0], weights[1], weights[index], mul(tall, float4(p, 1)).y);
  oSkew = mul(skew, p);
  oLamp = float4(lamps[index & 1].color, lamps[0].power);
  oInts = int2(count + index, enabled ? 1 : 0);
}
)";

TEST(Contract, UniformsAndInputsThroughReflection) {
  auto device = validatedDevice();
  CompileOptions options;
  options.entry = "main";
  auto program = VertexProgram::fromSource(device, kRich, "rich.cg", options);
  const std::vector<float> p = {1, 2, 3, -1, 0.5f, 4, 2, -3, 0.25f};
  const std::vector<int32_t> index = {0, 1, 2};
  const float skew[2][3] = {{1, 2, 3}, {-4, 5, 0.5f}};
  const float tall[3][4] = {{1, 0, 0, 0}, {0.5f, -1, 2, 0.25f}, {9, 9, 9, 9}};
  program->setInput("POSITION", p, 3);
  program->setInput("index", index, 1);
  program->setUniform("weights", {10, 20, 30});
  program->setUniform("skew", std::vector<float>(&skew[0][0], &skew[0][0] + 6));
  program->setUniform("tall", std::vector<float>(&tall[0][0], &tall[0][0] + 12));
  program->setUniform("lamps[0].color", {1, 0, 0});
  program->setUniform("lamps[0].power", {7});
  program->setUniform("lamps[1].color", {0, 1, 0});
  program->setUniform("lamps[1].power", {8});
  program->setUniform("count", std::vector<int32_t>{100});
  program->setUniform("enabled", std::vector<int32_t>{1});
  program->run(3);

  std::vector<float> position = program->output("oPosition"), a = program->output("oA"), s = program->output("oSkew"),
                     lamp = program->output("oLamp");
  std::vector<int32_t> ints = program->outputInts("oInts");
  for (int v = 0; v < 3; ++v) {
    SCOPED_TRACE("vertex " + std::to_string(v));
    const float* pv = &p[v * 3];
    for (int k = 0; k < 3; ++k) EXPECT_EQ(position[v * 4 + k], 2 * pv[k]);  // scale's default, 2
    EXPECT_EQ(position[v * 4 + 3], 1);
    EXPECT_EQ(a[v * 4 + 0], 10);
    EXPECT_EQ(a[v * 4 + 1], 20);
    EXPECT_EQ(a[v * 4 + 2], 10.0f * (index[v] + 1));
    double tallY = 0.5 * pv[0] - 1 * pv[1] + 2 * pv[2] + 0.25;  // row 1 of tall dotted with float4(p, 1)
    EXPECT_NEAR(a[v * 4 + 3], tallY, 1e-6 * std::max(1.0, std::fabs(tallY)));
    for (int r = 0; r < 2; ++r) {
      double want = skew[r][0] * pv[0] + skew[r][1] * pv[1] + skew[r][2] * pv[2];
      EXPECT_NEAR(s[v * 2 + r], want, 1e-6 * std::max(1.0, std::fabs(want)));
    }
    EXPECT_EQ(lamp[v * 4 + 0], (index[v] & 1) ? 0.0f : 1.0f);
    EXPECT_EQ(lamp[v * 4 + 1], (index[v] & 1) ? 1.0f : 0.0f);
    EXPECT_EQ(lamp[v * 4 + 3], 7);
    EXPECT_EQ(ints[v * 2], 100 + index[v]);
    EXPECT_EQ(ints[v * 2 + 1], 1);
  }
  program->setUniform("enabled", std::vector<int32_t>{0});
  program->setUniform("scale", {-1});
  program->run(1);
  EXPECT_EQ(program->outputInts("oInts")[1], 0);
  EXPECT_EQ(program->output("oPosition")[1], -2);
}

TEST(Contract, ReturnValueAndStructOutputsAreCaptured) {
  const char* source = R"(
struct VertexOut { float4 position : POSITION; float3 color : COLOR0; float fog : FOG; };
VertexOut main(float4 position : POSITION, float3 color : DIFFUSE, uniform float4x4 m)
{
  VertexOut o;
  o.position = mul(m, position);
  o.color = color * 0.5;
  o.fog = position.x + position.w;
  return o;
}
)";
  auto program = VertexProgram::fromSource(validatedDevice(), source, "struct.cg", CompileOptions{});
  const std::vector<float> m = {0, 1, 0, 0, /**/ 1, 0, 0, 0, /**/ 0, 0, 1, 3, /**/ 0, 0, 0, 1};  // swaps x and y, moves z
  program->setInput("POSITION", std::vector<float>{1, 2, 3, 1, -4, 5, 6, 2}, 4);
  program->setInput("COLOR", std::vector<float>{1, 2, 4, 8, 16, 32}, 3);  // COLOR and DIFFUSE are COLOR0
  program->setUniform("m", m);
  program->run(2);
  EXPECT_EQ(program->output("POSITION"), (std::vector<float>{2, 1, 6, 1, 5, -4, 12, 2}));
  EXPECT_EQ(program->output("COLOR0"), (std::vector<float>{0.5f, 1, 2, 4, 8, 16}));
  EXPECT_EQ(program->output("FOG"), (std::vector<float>{2, -2}));
  EXPECT_EQ(program->reflection().outputs.size(), 3u);
}

// Skinning-style data: an array of row-major float3x4 matrices, a half
// vector (32-bit float in memory), a bool vector and an int vector array.
TEST(Contract, MatrixArraysAndSmallTypes) {
  const char* source = R"(
void main(float4 p : POSITION, float2 w : BLENDWEIGHT, out float4 o : POSITION, out float3 n : TEXCOORD0,
          uniform float3x4 bones[2], uniform half3 tint, uniform bool2 flags, uniform int3 ids[2])
{
  o = float4(mul(bones[0], p) * w.x + mul(bones[1], p) * w.y, 1);
  n = tint * (flags.y ? 2 : 1) + ids[1];
}
)";
  auto program = VertexProgram::fromSource(validatedDevice(), source, "bones.cg", CompileOptions{});
  const float bones[2][3][4] = {{{1, 0, 0, 1}, {0, 2, 0, 0}, {0, 0, 1, -1}}, {{0, 1, 0, 0}, {-1, 0, 0, 3}, {0.5f, 0, 0, 0}}};
  const std::vector<float> p = {1, 2, 3, 1, -2, 0.5f, 4, 1}, w = {0.25f, 0.75f, 1, 0};
  program->setUniform("bones", std::vector<float>(&bones[0][0][0], &bones[0][0][0] + 24));
  program->setUniform("tint", {0.5f, 1, 1.5f});
  program->setUniform("flags", std::vector<int32_t>{0, 1});
  program->setUniform("ids[1]", std::vector<int32_t>{10, 20, -30});
  program->setInput("POSITION", p, 4);
  program->setInput("w", w, 2);
  program->run(2);
  const std::vector<float> o = program->output("o"), n = program->output("TEXCOORD0");
  for (int v = 0; v < 2; ++v) {
    SCOPED_TRACE("vertex " + std::to_string(v));
    for (int r = 0; r < 3; ++r) {
      double want = 0;
      for (int b = 0; b < 2; ++b) {
        double row = 0;
        for (int c = 0; c < 4; ++c) row += double(bones[b][r][c]) * p[v * 4 + c];
        want += row * w[v * 2 + b];
      }
      EXPECT_NEAR(o[v * 4 + r], want, 1e-6 * std::max(1.0, std::fabs(want))) << "row " << r;
    }
    EXPECT_EQ(o[v * 4 + 3], 1);
    EXPECT_EQ(n[v * 3 + 0], 0.5f * 2 + 10);
    EXPECT_EQ(n[v * 3 + 1], 1.0f * 2 + 20);
    EXPECT_EQ(n[v * 3 + 2], 1.5f * 2 - 30);
  }
}

}  // namespace
}  // namespace cgvk
