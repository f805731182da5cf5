// cgvk-run's output document: one entry per output with name, semantic and
// type; vectors as lists, scalars as plain numbers, ints as JSON integers,
// floats as their shortest round-tripping decimal.
#include <nlohmann/json.hpp>

#include "job/job.h"
#include "runtime/support.h"

namespace cgvk {
namespace {

using namespace cgvk::test;

const char* kProgram = R"(#version 450
layout(location = 1) in float weight;   // BLENDWEIGHT
layout(location = 7) in int index;      // BLENDINDICES
layout(set = 0, binding = 0, std140) uniform Globals { float scale; };
layout(xfb_buffer = 0, xfb_stride = 28) out;
out gl_PerVertex { layout(xfb_buffer = 0, xfb_offset = 0) vec4 gl_Position; };
layout(location = 0, xfb_buffer = 0, xfb_offset = 16) out float oScaled;
layout(location = 1, xfb_buffer = 0, xfb_offset = 20) flat out int oNext;
layout(location = 2, xfb_buffer = 0, xfb_offset = 24) out float oNonFinite;
void main() {
  gl_Position = vec4(weight, 0.0, 0.0, 1.0);
  oScaled = weight * scale;
  oNext = index + 1;
  oNonFinite = uintBitsToFloat(0x7f800000u);  // +inf
}
)";

Reflection reflection() {
  Reflection r;
  r.inputs = {varying("weight", "BLENDWEIGHT", float1(), 1),
              varying("index", "BLENDINDICES", type(ScalarKind::Int, 1, "int"), 7)};
  r.outputs = {varying("oPosition", "POSITION", floatN(4), -1, 0, "Position"),
               varying("oScaled", "TEXCOORD0", float1(), 8, 16),
               varying("oNext", "TEXCOORD1", type(ScalarKind::Int, 1, "int"), 9, 20),
               varying("oNonFinite", "TEXCOORD2", float1(), 10, 24)};
  r.uniformBlockSize = 16;
  r.uniforms = {leaf("scale", float1(), 0)};
  r.uniforms[0].defaultValue = {2.0};  // a default initializer the job leaves alone
  r.captureStride = 28;
  return r;
}

TEST(Report, PrintsEveryOutputWithItsShape) {
  auto program = VertexProgram::fromCompiled(validatedDevice(), module(kProgram, reflection()));
  run::Job job = run::parseJob(R"({"inputs": {"BLENDWEIGHT": [0.265, 1.5, -2], "index": [[4], [5], [-7]]}})",
                               program->reflection());
  run::applyJob(job, *program);
  program->run(job.vertexCount);
  std::string text = run::renderOutputs(*program);
  nlohmann::json doc = nlohmann::json::parse(text);
  EXPECT_EQ(doc["device"].get<std::string>(), program->device()->info().name);
  ASSERT_EQ(doc["outputs"].size(), 4u);
  const nlohmann::json& position = doc["outputs"][0];
  EXPECT_EQ(position["name"], "oPosition");
  EXPECT_EQ(position["semantic"], "POSITION");
  EXPECT_EQ(position["type"], "float4");
  EXPECT_EQ(position["values"], nlohmann::json::parse("[[0.265, 0, 0, 1], [1.5, 0, 0, 1], [-2, 0, 0, 1]]"));
  // 0.265f * 2 is 0.53f, which prints as 0.53 rather than 0.5299999713897705.
  EXPECT_NE(text.find("0.53,"), std::string::npos) << text;
  EXPECT_EQ(doc["outputs"][1]["values"], nlohmann::json::parse("[0.53, 3, -4]"));
  const nlohmann::json& next = doc["outputs"][2]["values"];
  EXPECT_EQ(next, nlohmann::json::parse("[5, 6, -6]"));
  EXPECT_TRUE(next[0].is_number_integer());
  EXPECT_EQ(doc["outputs"][2]["type"], "int");
  EXPECT_EQ(doc["outputs"][3]["values"][0], "inf");  // JSON has no infinity
}

}  // namespace
}  // namespace cgvk
