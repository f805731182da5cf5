// The entry interface check() builds: varyings by semantic with the Cg
// attribute table's locations (../shared/docs/cg-facts.md, "Varying input
// semantics -> generic attributes", from NVIDIA's vp40/gp4vp profile pages),
// connector structs, the std140 uniform block with offsets worked by hand
// (Vulkan specification, "Offset and Stride Assignment", std140 rules), and
// the samplers' bindings (docs/language.md: the block at binding 0, samplers
// at 1, 2, ... in declaration order).
#include <gtest/gtest.h>

#include "sema_harness.h"

namespace cgvk::test {
namespace {

using Codes = std::vector<std::string>;

TEST(SemaInterface, InputsTakeTheAttributeTableLocations) {
  Checked c(
      "void main(float4 pos : POSITION, float3 n : NORMAL, float4 c0 : COLOR0, float4 c1 : SPECULAR,\n"
      "          float2 uv : TEXCOORD0, float2 uv1 : texcoord1, float3 t : TANGENT, float4 a5 : ATTR5,\n"
      "          float w : BLENDWEIGHT, out float4 o : POSITION) {\n"
      "  o = pos + float4(n + t, w) + c0 + c1 + float4(uv, uv1) + a5;\n}\n");
  ASSERT_EQ(c.codes(), Codes{});
  // POSITION 0, BLENDWEIGHT 1, NORMAL 2, COLOR0 3, SPECULAR (COLOR1) 4,
  // TEXCOORD0 8, TEXCOORD1 9 (semantics are case-insensitive), TANGENT 14, ATTR5 5.
  // The semantic's name is checked where the table has one spelling only ("" skips it).
  const struct {
    const char* path;
    const char* semantic;
    int32_t location;
  } expected[] = {{"pos", "POSITION", 0}, {"w", "BLENDWEIGHT", 1}, {"n", "NORMAL", 2},     {"c0", "", 3},
                  {"c1", "", 4},          {"uv", "TEXCOORD0", 8},  {"uv1", "TEXCOORD1", 9}, {"t", "", 14},
                  {"a5", "", 5}};
  for (const auto& e : expected) {
    SCOPED_TRACE(e.path);
    const InterfaceVar* v = c.input(e.path);
    EXPECT_EQ(v->location, e.location);
    if (*e.semantic) {
      EXPECT_EQ(v->semantic, e.semantic);
    }
  }
  ASSERT_NE(c.interface(), nullptr);
  EXPECT_EQ(c.interface()->inputs.size(), std::size(expected));
}

TEST(SemaInterface, TheSeedsKeyFrameProgramReadsLocations0983) {
  // cg-facts, "The seed's programs" and the attribute table: C6E3v_keyFrame's
  // positionA : POSITION, positionB : TEXCOORD1, color : COLOR, texCoord : TEXCOORD0.
  Checked c(
      "void main(float3 positionA : POSITION, float3 positionB : TEXCOORD1, float4 color : COLOR,\n"
      "          float2 texCoord : TEXCOORD0, out float4 oPosition : POSITION, out float4 oColor : COLOR,\n"
      "          out float2 oTexCoord : TEXCOORD0, uniform float keyFrameBlend, uniform float4x4 modelViewProj) {\n"
      "  float3 position = lerp(positionA, positionB, keyFrameBlend);\n"
      "  oPosition = mul(modelViewProj, float4(position, 1));\n"
      "  oTexCoord = texCoord;\n  oColor = color;\n}\n");
  ASSERT_EQ(c.codes(), Codes{});
  EXPECT_EQ(c.input("positionA")->location, 0);
  EXPECT_EQ(c.input("positionB")->location, 9);
  EXPECT_EQ(c.input("color")->location, 3);
  EXPECT_EQ(c.input("texCoord")->location, 8);
  EXPECT_EQ(c.input("color")->semantic, "COLOR0");  // COLOR is COLOR0
}

TEST(SemaInterface, PositionOutputIsTheBuiltIn) {
  Checked c("float4 main(float4 p : POSITION) : POSITION { return p; }\n");
  ASSERT_EQ(c.codes(), Codes{});
  const InterfaceVar* out = c.output("return");
  EXPECT_EQ(out->builtin, "Position");  // cg-facts, "Output semantics"
  EXPECT_EQ(out->param, -1);
}

TEST(SemaInterface, ConnectorStructsAreVaryingsByMemberPath) {
  Checked c(
      "struct VIn { float4 position : POSITION; float3 normal : NORMAL; };\n"
      "struct VOut { float4 position : POSITION; float4 color : COLOR0; float2 uv : TEXCOORD2; };\n"
      "VOut main(VIn IN) {\n  VOut o;\n  o.position = IN.position;\n"
      "  o.color = float4(IN.normal, 1);\n  o.uv = IN.position.xy;\n  return o;\n}\n");
  ASSERT_EQ(c.codes(), Codes{});
  EXPECT_EQ(c.input("IN.position")->location, 0);
  EXPECT_EQ(c.input("IN.normal")->location, 2);
  EXPECT_EQ(c.output("return.position")->builtin, "Position");
  EXPECT_EQ(c.output("return.color")->semantic, "COLOR0");
  EXPECT_EQ(c.output("return.uv")->semantic, "TEXCOORD2");
}

TEST(SemaInterface, VertexOutputsAndFragmentInputsOfOneSemanticMeet) {
  // cg-facts, "Output semantics": the programs are compiled apart and joined
  // by semantic, so a semantic's location is the same on both sides.
  Checked vertex("void main(float4 p : POSITION, out float4 o : POSITION, out float2 uv : TEXCOORD3,\n"
                 "          out float4 c : COLOR1) {\n  o = p;\n  uv = p.xy;\n  c = p;\n}\n");
  SemaOptions fragmentOptions;
  fragmentOptions.stage = Stage::Fragment;
  Checked fragment("float4 main(float2 uv : TEXCOORD3, float4 c : COLOR1) : COLOR { return c * uv.x; }\n",
                   fragmentOptions);
  ASSERT_EQ(vertex.codes(), Codes{});
  ASSERT_EQ(fragment.codes(), Codes{});
  EXPECT_EQ(vertex.output("uv")->location, fragment.input("uv")->location);
  EXPECT_EQ(vertex.output("c")->location, fragment.input("c")->location);
  EXPECT_NE(vertex.output("uv")->location, vertex.output("c")->location);
}

TEST(SemaInterface, AVaryingWithoutASemanticIsAnError) {
  // A fragment program's output needs COLORn or DEPTH (docs/language.md; C3005).
  SemaOptions fragmentOptions;
  fragmentOptions.stage = Stage::Fragment;
  Checked c("float4 main(float4 c : COLOR0) { return c; }\n", fragmentOptions);
  EXPECT_EQ(c.codes(), Codes{"C3005"});
}

TEST(SemaInterface, OutputsMayNotShareASemantic) {
  // cg-facts, "Language rules": input semantics may alias, output semantics may not (C3003).
  Checked c("void main(float4 p : POSITION, out float4 o : POSITION, out float4 a : TEXCOORD0,\n"
            "          out float4 b : TEXCOORD0) {\n  o = p;\n  a = p;\n  b = p;\n}\n");
  EXPECT_EQ(c.codes(), Codes{"C3003"});
}

TEST(SemaInterface, UniformOffsetsFollowStd140) {
  // By hand, std140: a scalar aligns to 4, a float2 to 8, a float3 or float4 to
  // 16; a matrix's rows and an array's elements each take 16 bytes.
  //   a      float      0
  //   b      float3     16 (aligned up from 4), ends at 28
  //   c      float      28 (fits after b)
  //   d      float2     32
  //   m      float4x4   48, 64 bytes, rows 16 apart
  //   e      float[3]   112, elements 16 apart, 48 bytes
  //   f      float      160
  Checked c(
      "uniform float a;\nuniform float3 b;\nuniform float c;\nuniform float2 d;\nuniform float4x4 m;\n"
      "uniform float e[3];\nuniform float f;\n"
      "float4 main(float4 p : POSITION) : POSITION {\n"
      "  return mul(m, p) * a + float4(b, c) + float4(d, e[0] + e[1], e[2]) * f;\n}\n");
  ASSERT_EQ(c.codes(), Codes{});
  const struct {
    const char* path;
    uint32_t offset;
  } expected[] = {{"a", 0}, {"b", 16}, {"c", 28}, {"d", 32}, {"m", 48}, {"e", 112}, {"f", 160}};
  for (const auto& e : expected) {
    SCOPED_TRACE(e.path);
    EXPECT_EQ(c.uniform(e.path)->offset, e.offset);
  }
  EXPECT_EQ(c.uniform("m")->matrixStride, 16u);
  EXPECT_EQ(c.uniform("e")->arraySize, 3u);
  EXPECT_EQ(c.uniform("e")->arrayStride, 16u);
  ASSERT_NE(c.interface(), nullptr);
  EXPECT_GE(c.interface()->blockSize, 164u);
}

TEST(SemaInterface, StructUniformsLayOutTheirMembers) {
  // The seed's Light (cg-facts, C6E4v_litKeyFrame) after a float: a struct
  // aligns to 16, so light starts at 16; inside it, eyePosition 0,
  // lightPosition 16, lightColor 32 (float4), specularExponent 48, ambient 52.
  Checked c(
      "struct Light { float3 eyePosition; float3 lightPosition; float4 lightColor; float specularExponent;\n"
      "  float ambient; };\n"
      "uniform float blend;\nuniform Light light;\n"
      "float4 main(float4 p : POSITION) : POSITION {\n"
      "  return p * blend + float4(light.eyePosition + light.lightPosition, light.specularExponent)\n"
      "    + light.lightColor * light.ambient;\n}\n");
  ASSERT_EQ(c.codes(), Codes{});
  const struct {
    const char* path;
    uint32_t offset;
  } expected[] = {{"blend", 0},
                  {"light.eyePosition", 16},
                  {"light.lightPosition", 32},
                  {"light.lightColor", 48},
                  {"light.specularExponent", 64},
                  {"light.ambient", 68}};
  for (const auto& e : expected) {
    SCOPED_TRACE(e.path);
    EXPECT_EQ(c.uniform(e.path)->offset, e.offset);
  }
}

TEST(SemaInterface, UniformParametersFollowTheGlobals) {
  // docs/language.md: global uniforms in declaration order, then uniform parameters.
  Checked c("uniform float4 g;\n"
            "float4 main(float4 p : POSITION, uniform float s, uniform float4 t) : POSITION {\n"
            "  return p * s + g + t;\n}\n");
  ASSERT_EQ(c.codes(), Codes{});
  EXPECT_EQ(c.uniform("g")->offset, 0u);
  EXPECT_EQ(c.uniform("s")->offset, 16u);
  EXPECT_EQ(c.uniform("t")->offset, 32u);  // a float4 aligns to 16: 20 rounds up to 32
  EXPECT_EQ(c.uniform("s")->parameter, 1);
  EXPECT_EQ(c.uniform("g")->parameter, -1);
}

TEST(SemaInterface, SamplersTakeBindingsFromOneInDeclarationOrder) {
  SemaOptions fragmentOptions;
  fragmentOptions.stage = Stage::Fragment;
  Checked c("uniform sampler2D decal;\nuniform samplerCUBE environment;\n"
            "float4 main(float2 uv : TEXCOORD0, uniform sampler2D detail) : COLOR {\n"
            "  return tex2D(decal, uv) + texCUBE(environment, float3(uv, 1)) + tex2D(detail, uv);\n}\n",
            fragmentOptions);
  ASSERT_EQ(c.codes(), Codes{});
  EXPECT_EQ(c.sampler("decal")->binding, 1u);
  EXPECT_EQ(c.sampler("environment")->binding, 2u);
  EXPECT_EQ(c.sampler("detail")->binding, 3u);
  ASSERT_NE(c.sampler("environment")->type, nullptr);
  EXPECT_EQ(c.sampler("environment")->type->name, "samplerCUBE");
}

}  // namespace
}  // namespace cgvk::test
