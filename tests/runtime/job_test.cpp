// cgvk-run's job parsing: what a good job becomes, and the one message each
// kind of bad job gets.
#include "job/job.h"
#include "runtime/support.h"

namespace cgvk {
namespace {

using namespace cgvk::test;

// C6E4v_litKeyFrame's interface, plus an int, a bool, arrays and an array
// of structs so that every job shape has a leaf to land on.
Reflection litReflection() {
  Reflection r;
  r.inputs = {varying("positionA", "POSITION", floatN(3), 0), varying("normalA", "NORMAL", floatN(3), 2),
              varying("positionB", "TEXCOORD1", floatN(3), 9), varying("normalB", "TEXCOORD2", floatN(3), 10),
              varying("texCoord", "TEXCOORD0", floatN(2), 8),
              varying("bone", "BLENDINDICES", type(ScalarKind::Int, 1, "int"), 7)};
  r.outputs = {varying("oPosition", "POSITION", floatN(4), -1, 0, "Position")};
  r.uniformBlockSize = 256;
  r.uniforms = {leaf("keyFrameBlend", float1(), 0),
                leaf("light.eyePosition", floatN(3), 16),
                leaf("light.lightPosition", floatN(3), 32),
                leaf("light.lightColor", floatN(4), 48),
                leaf("light.specularExponent", float1(), 64),
                leaf("light.ambient", float1(), 68),
                leaf("modelViewProj", floatRxC(4, 4), 80, 0, 0, 16),
                leaf("count", type(ScalarKind::Int, 1, "int"), 144),
                leaf("enabled", type(ScalarKind::Bool, 1, "bool"), 148),
                leaf("weights", float1(), 160, 2, 16),
                leaf("lamps[0].color", floatN(3), 192),
                leaf("lamps[1].color", floatN(3), 208)};
  return r;
}

const char* kGoodJob = R"({
  "uniforms": {
    "keyFrameBlend": 0.53,
    "modelViewProj": [[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12], [13, 14, 15, 16]],
    "light": {"eyePosition": [0, 0, 5], "lightColor": [1, 1, 1, 1], "specularExponent": 8},
    "count": 3, "enabled": true, "weights": [0.5, 0.25],
    "lamps": [{"color": [1, 0, 0]}, {"color": [0, 1, 0]}],
    "weights[1]": 2
  },
  "inputs": {
    "POSITION": [[0, 0, 0], [1, 1, 1]], "normal": [[0, 0, 1], [0, 1, 0]],
    "positionB": [[1, 2, 3], [4, 5, 6]], "TEXCOORD2": [[1, 0, 0], [0, 0, 1]],
    "texcoord0": [[0.5], [1]], "bone": [0, 1]
  }
})";

TEST(Job, GoodJobBecomesAssignments) {
  run::Job job = run::parseJob(kGoodJob, litReflection());
  EXPECT_EQ(job.vertexCount, 2u);
  ASSERT_EQ(job.uniforms.size(), 11u);
  std::map<std::string, const run::UniformValue*> byPath;
  for (const auto& u : job.uniforms) byPath[u.path] = &u;
  EXPECT_EQ(byPath.at("keyFrameBlend")->floats, std::vector<float>{0.53f});
  EXPECT_EQ(byPath.at("modelViewProj")->floats.size(), 16u);
  EXPECT_EQ(byPath.at("modelViewProj")->floats[4], 5.0f);  // rows in order
  EXPECT_EQ(byPath.at("light.eyePosition")->floats, (std::vector<float>{0, 0, 5}));
  EXPECT_EQ(byPath.at("count")->ints, std::vector<int32_t>{3});
  EXPECT_TRUE(byPath.at("enabled")->integers);
  EXPECT_EQ(byPath.at("enabled")->ints, std::vector<int32_t>{1});
  EXPECT_EQ(byPath.at("lamps[1].color")->floats, (std::vector<float>{0, 1, 0}));
  EXPECT_EQ(byPath.at("weights[1]")->floats, std::vector<float>{2});
  ASSERT_EQ(job.inputs.size(), 6u);
  for (const auto& in : job.inputs) {
    if (in.key == "texcoord0") {
      EXPECT_EQ(in.components, 1u);  // fewer than the input's 2: the rest read 0
      EXPECT_EQ(in.varying, 4u);
    }
    if (in.key == "bone") {
      EXPECT_EQ(in.ints, (std::vector<int32_t>{0, 1}));
    }
  }
}

// A job names an input by any spelling of its semantic (grammar/semantics.def's
// aliases): POSITION0 is POSITION, TEX1 TEXCOORD1, tex0 TEXCOORD0.
TEST(Job, InputsByAnAliasOfTheirSemantic) {
  run::Job job = run::parseJob(R"({"inputs": {"POSITION0": [[0, 0, 0]], "TEX1": [[1, 2, 3]], "tex0": [[0, 1]],
                                              "normalA": [[0, 0, 1]], "TEXCOORD2": [[1, 0, 0]], "bone": [0]}})",
                               litReflection());
  std::map<std::string, size_t> varying;
  for (const auto& in : job.inputs) varying[in.key] = in.varying;
  EXPECT_EQ(varying.at("POSITION0"), 0u);  // positionA
  EXPECT_EQ(varying.at("TEX1"), 2u);       // positionB
  EXPECT_EQ(varying.at("tex0"), 4u);       // texCoord
}

// The single message a bad job gets.
std::string jobError(const std::string& text) {
  try {
    run::parseJob(text, litReflection());
  } catch (const run::JobError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kInputs = R"("inputs": {"POSITION": [[0,0,0]], "NORMAL": [[0,0,1]], "TEXCOORD1": [[1,1,1]],
                                    "TEXCOORD2": [[0,1,0]], "TEXCOORD0": [[0,0]], "bone": [0]})";

std::string withUniforms(const std::string& uniforms) { return "{\"uniforms\": {" + uniforms + "}, " + kInputs + "}"; }

TEST(Job, BadUniformsAreNamed) {
  EXPECT_EQ(jobError(withUniforms(R"("light": {"eyePosition": [1, 2]})")),
            "uniform 'light.eyePosition' expects 3 numbers, got 2");
  EXPECT_EQ(jobError(withUniforms(R"("keyFrameBlnd": 0.5)")), "unknown uniform 'keyFrameBlnd'; did you mean 'keyFrameBlend'?");
  EXPECT_EQ(jobError(withUniforms(R"("light": {"colour": [1, 1, 1, 1]})")).substr(0, 31), "unknown uniform 'light.colour';");
  EXPECT_EQ(jobError(withUniforms(R"("keyFrameBlend": "half")")), "uniform 'keyFrameBlend' expects a number, got a string");
  EXPECT_EQ(jobError(withUniforms(R"("modelViewProj": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]])")),
            "uniform 'modelViewProj' expects 4 rows of 4 numbers, got 3 rows");
  EXPECT_EQ(jobError(withUniforms(R"("modelViewProj": [[1, 0, 0, 0], [0, 1, 0], [0, 0, 1, 0], [0, 0, 0, 1]])")),
            "uniform 'modelViewProj' row 1 expects 4 numbers, got 3");
  EXPECT_EQ(jobError(withUniforms(R"("light": [1, 2, 3])")), "uniform 'light' is a struct: expects an object, got a list");
  EXPECT_EQ(jobError(withUniforms(R"("count": 2.5)")), "uniform 'count' is int: expects an integer, got 2.5");
  EXPECT_EQ(jobError(withUniforms(R"("count": 4294967296)")), "uniform 'count': 4294967296 is out of range for int");
  EXPECT_EQ(jobError(withUniforms(R"("enabled": "yes")")), "uniform 'enabled' is bool: expects true or false, got \"yes\"");
  EXPECT_EQ(jobError(withUniforms(R"("weights": [1, 2, 3])")), "uniform 'weights' expects 2 elements, got 3");
  EXPECT_EQ(jobError(withUniforms(R"("weights[2]": 1)")), "uniform 'weights' has 2 elements; index 2 is out of range");
  EXPECT_EQ(jobError(withUniforms(R"("lamps": {"color": [1, 0, 0]})")),
            "uniform 'lamps' is an array: expects a list of 2, got an object");
  EXPECT_EQ(jobError(withUniforms(R"("keyFrameBlend": 1e300)")), "uniform 'keyFrameBlend': 1e+300 is out of range for float");
}

TEST(Job, BadInputsAreNamed) {
  const std::string rest = R"("NORMAL": [[0,0,1]], "TEXCOORD1": [[1,1,1]], "TEXCOORD2": [[0,1,0]], "TEXCOORD0": [[0,0]], "bone": [0])";
  auto job = [&](const std::string& position) { return "{\"inputs\": {" + position + ", " + rest + "}}"; };
  EXPECT_EQ(jobError(R"({"inputs": {"POSITION": [[0,0,0]]}})").substr(0, 43), "missing input: normalA (NORMAL, float3), po");
  EXPECT_EQ(jobError(job(R"("POSITION": [[0,0,0], [1,1,1]])")), "input 'POSITION' has 2 vertices; input 'NORMAL' has 1");
  EXPECT_EQ(jobError(job(R"("POSITION": [[0,0,0,1]])")),
            "input 'POSITION' (float3) takes at most 3 numbers per vertex; vertex 0 has 4");
  EXPECT_EQ(jobError(job(R"("POSITION": [[0,0,0], [1,1]])")), "input 'POSITION' vertex 1 has 2 numbers; vertex 0 has 3");
  EXPECT_EQ(jobError(job(R"("POSITION": [[0,"x",0]])")), "input 'POSITION' vertex 0 expects a number, got a string");
  EXPECT_EQ(jobError(job(R"("POSITION": [[0,0,0]], "positionA": [[1,1,1]])")),
            "input positionA (POSITION, float3) is given twice, as 'POSITION' and as 'positionA'");
  EXPECT_EQ(jobError(job(R"("POSITION": [[0,0,0]], "TANGENT": [[1,1,1]])")).substr(0, 30), "unknown input 'TANGENT'; the i");
  EXPECT_EQ(jobError(job(R"("POSITION": [])")), "input 'POSITION' has no vertices");
  EXPECT_EQ(jobError(job(R"("POSITION": {"x": 1})")), "input 'POSITION' expects a list of vertices, got an object");
  EXPECT_EQ(jobError("{\"inputs\": {\"POSITION\": [[0,0,0]], " + std::string(R"("NORMAL": [[0,0,1]], "TEXCOORD1": [[1,1,1]], "TEXCOORD2": [[0,1,0]], "TEXCOORD0": [[0,0]], "bone": [0.5]})") + "}"),
            "input 'bone' vertex 0 is int: expects an integer, got 0.5");
}

TEST(Job, BadDocumentsAreNamed) {
  EXPECT_EQ(jobError("{\"uniforms\": {").substr(0, 38), "malformed JSON: parse error at line 1,");
  EXPECT_EQ(jobError(R"({"uniforms": {"keyFrameBlend": 4E444}})"), "malformed JSON: number overflow parsing '4E444'");
  EXPECT_EQ(jobError("[1, 2]"), "a job is a JSON object, got a list");
  EXPECT_EQ(jobError(R"({"unifroms": {}})"), "unknown key 'unifroms'; a job has 'uniforms', 'inputs' and 'vertexCount'");
  EXPECT_EQ(jobError(R"({"uniforms": [1]})"), "'uniforms' expects an object, got a list");
  EXPECT_EQ(jobError(std::string(100000, '[') + std::string(100000, ']')), "lists and objects nest deeper than 64 levels");
  EXPECT_EQ(jobError(std::string("{") + kInputs + ", \"vertexCount\": 3}"), "'vertexCount' is 3 but the inputs have 1 vertex");
  try {
    run::readJob("/nonexistent/job.json", litReflection());
    ADD_FAILURE() << "an unreadable job was read";
  } catch (const run::JobError& e) {
    EXPECT_STREQ(e.what(), "cannot read the file: No such file or directory");
  }
}

// uint values from 2^31 to 2^32 - 1 reach the program as themselves, for
// uniforms and inputs alike (the job keeps their bits in `ints`).
TEST(Job, UnsignedValuesKeepTheirWholeRange) {
  auto device = validatedDevice();
  CompileOptions options;
  auto program = VertexProgram::fromSource(
      device,
      "void main(uint u : TEXCOORD0, float4 p : POSITION, uniform uint k, out float4 oPos : POSITION,\n"
      "          out uint ou : TEXCOORD0) { oPos = p; ou = u / 2u + k % 7u; }\n",
      "uints.cg", options);
  run::Job job = run::parseJob(R"({"uniforms": {"k": 4294967295},
      "inputs": {"TEXCOORD0": [4000000000, 3], "POSITION": [[0, 0, 0, 1], [0, 0, 0, 1]]}})",
                               program->reflection());
  run::applyJob(job, *program);
  program->run(job.vertexCount);
  // By hand: 4294967295 % 7 = 3; 4000000000 / 2 + 3; 3 / 2 + 3.
  EXPECT_EQ(program->outputInts("ou"), (std::vector<int32_t>{int32_t(2000000003u), 4}));
  EXPECT_TRUE(device->validationMessages().empty());
}

}  // namespace
}  // namespace cgvk
