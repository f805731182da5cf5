// Geometry programs through the public API (cgvk::compile with
// Stage::Geometry): the Reflection a host builds its pipeline from (the
// primitives, OutputVertices, Invocations, each AttribArray input with the
// primitive's vertices, the emitted outputs by semantic at the vertex
// program's locations), and the cross-compiler's answer for each language.
#include <gtest/gtest.h>

#include "spirv_tools/spirv_tools.h"
#include "cgvk/compiler.h"

namespace cgvk {
namespace {

const char* kShadow =
    "TRIANGLE_ADJ LINE_OUT void main(AttribArray<float4> position : POSITION,\n"
    "                                AttribArray<float3> light : TEXCOORD1, uniform float4 yellow) {\n"
    "  emitVertex(position[0], yellow : COLOR);\n"
    "  emitVertex(position[2], light[2] : TEXCOORD1);\n"
    "  restartStrip();\n"
    "  emitVertex(position[4], yellow : COLOR);\n"
    "}\n";

CompileResult compileGeometry(const char* source, CompileOptions o = {}) {
  o.stage = Stage::Geometry;
  return compile(source, "g.cg", o);
}

TEST(Geometry, ReflectionSaysThePrimitivesAndTheMaximum) {
  CompileResult r = compileGeometry(kShadow);
  ASSERT_TRUE(r.ok()) << renderDiagnostics(r.diagnostics, DiagnosticFormat::Cgc);
  const Reflection& f = r.reflection;
  EXPECT_EQ(f.stage, Stage::Geometry);
  EXPECT_STREQ(stageName(f.stage), "geometry");
  EXPECT_EQ(f.inputPrimitive, InputPrimitive::TriangleAdj);
  EXPECT_EQ(f.outputPrimitive, OutputPrimitive::Line);
  EXPECT_EQ(f.maxVertices, 3u);  // three emitVertex calls in straight-line code
  EXPECT_EQ(f.invocations, 1u);
  // Inputs: each AttribArray one varying of the primitive's 6 vertices;
  // TEXCOORD1 where a vertex program's TEXCOORD1 output is (location 3).
  ASSERT_EQ(f.inputs.size(), 2u);
  EXPECT_EQ(f.inputs[0].name, "position");
  EXPECT_EQ(f.inputs[0].builtin, "Position");
  EXPECT_EQ(f.inputs[0].vertices, 6u);
  EXPECT_EQ(f.inputs[1].semantic, "TEXCOORD1");
  EXPECT_EQ(f.inputs[1].location, 3);
  EXPECT_EQ(f.inputs[1].vertices, 6u);
  EXPECT_EQ(typeName(f.inputs[1].type), "float3");
  // Outputs: one per semantic emitted, in the order first emitted; COLOR0 at
  // 0 and TEXCOORD1 at 3, where a fragment program reads them.
  ASSERT_EQ(f.outputs.size(), 3u);
  EXPECT_EQ(f.outputs[0].builtin, "Position");
  EXPECT_EQ(f.outputs[1].semantic, "COLOR0");
  EXPECT_EQ(f.outputs[1].location, 0);
  EXPECT_EQ(f.outputs[2].semantic, "TEXCOORD1");
  EXPECT_EQ(f.outputs[2].location, 3);
  EXPECT_EQ(f.outputs[2].vertices, 0u);
  ASSERT_EQ(f.uniforms.size(), 1u);
  EXPECT_EQ(f.uniforms[0].path, "yellow");
}

TEST(Geometry, OptionsGiveTheMaximumTheInstancesAndTheMissingPrimitive) {
  CompileOptions o;
  o.geometryVertices = 16;
  o.geometryInvocations = 4;
  o.geometryInput = InputPrimitive::Point;  // the entry names TRIANGLE_ADJ: its word wins
  CompileResult r = compileGeometry(kShadow, o);
  ASSERT_TRUE(r.ok()) << renderDiagnostics(r.diagnostics, DiagnosticFormat::Cgc);
  EXPECT_EQ(r.reflection.maxVertices, 16u);
  EXPECT_EQ(r.reflection.invocations, 4u);
  EXPECT_EQ(r.reflection.inputPrimitive, InputPrimitive::TriangleAdj);

  CompileOptions lines;
  lines.geometryInput = InputPrimitive::Line;
  CompileResult l = compileGeometry("void main(AttribArray<float4> p : POSITION) {\n"
                                    "  for (int i = 0; i < p.length; i++) emitVertex(p[i] : POSITION);\n}\n",
                                    lines);
  ASSERT_TRUE(l.ok()) << renderDiagnostics(l.diagnostics, DiagnosticFormat::Cgc);
  EXPECT_EQ(l.reflection.inputPrimitive, InputPrimitive::Line);
  EXPECT_EQ(l.reflection.outputPrimitive, OutputPrimitive::Line);  // lines make line strips
  EXPECT_EQ(l.reflection.inputs[0].vertices, 2u);
  EXPECT_EQ(l.reflection.maxVertices, 2u);  // p.length trips of one vertex
}

TEST(Geometry, PrimitiveTable) {
  EXPECT_EQ(primitiveVertices(InputPrimitive::Point), 1u);
  EXPECT_EQ(primitiveVertices(InputPrimitive::Line), 2u);
  EXPECT_EQ(primitiveVertices(InputPrimitive::LineAdj), 4u);
  EXPECT_EQ(primitiveVertices(InputPrimitive::Triangle), 3u);
  EXPECT_EQ(primitiveVertices(InputPrimitive::TriangleAdj), 6u);
  EXPECT_STREQ(primitiveName(InputPrimitive::LineAdj), "LINE_ADJ");
  EXPECT_STREQ(primitiveName(OutputPrimitive::Triangle), "TRIANGLE_OUT");
}

// SPIRV-Cross 2021.01 writes geometry shaders as GLSL only; the others are
// refused with the reason, not with SPIRV-Cross's "Unsupported shader stage".
TEST(Geometry, CrossCompilesToGlslAndSaysWhyNotToHlslOrMetal) {
  CompileResult r = compileGeometry(kShadow);
  ASSERT_TRUE(r.ok());
  spirv_tools::CrossOptions o;
  std::string text, message;
  o.target = spirv_tools::CrossTarget::Glsl;
  ASSERT_TRUE(spirv_tools::crossCompile(r.spirv, o, &r.reflection, &text, &message)) << message;
  EXPECT_NE(text.find("layout(max_vertices = 3, line_strip) out;"), std::string::npos) << text;
  EXPECT_NE(text.find("EndPrimitive();"), std::string::npos) << text;
  o.target = spirv_tools::CrossTarget::Hlsl;
  EXPECT_FALSE(spirv_tools::crossCompile(r.spirv, o, &r.reflection, &text, &message));
  EXPECT_NE(message.find("writes no HLSL geometry shaders"), std::string::npos) << message;
  o.target = spirv_tools::CrossTarget::Msl;
  EXPECT_FALSE(spirv_tools::crossCompile(r.spirv, o, &r.reflection, &text, &message));
  EXPECT_NE(message.find("Metal has no geometry stage"), std::string::npos) << message;
}

}  // namespace
}  // namespace cgvk
