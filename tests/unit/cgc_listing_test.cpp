// The listing header, reflection JSON and make rules, from a Reflection
// written out by hand for C6E3v_keyFrame (the seed's key-frame program).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cgc_args/cgc_listing.h"

namespace cgvk::cgc {
namespace {

ValueType type(const char* name, uint32_t rows, uint32_t columns, bool matrix) {
  ValueType t;
  t.name = name;
  t.rows = rows;
  t.columns = columns;
  t.matrix = matrix;
  return t;
}

Varying varying(const char* name, const char* semantic, ValueType t, int32_t location, int32_t parameter,
                const char* builtin = "") {
  Varying v;
  v.parameter = parameter;
  v.name = name;
  v.semantic = semantic;
  v.type = std::move(t);
  v.location = location;
  v.builtin = builtin;
  return v;
}

// void C6E3v_keyFrame(float3 positionA : POSITION, float3 positionB : TEXCOORD1,
//   float4 color : COLOR, float2 texCoord : TEXCOORD0, out float4 oPosition : POSITION,
//   out float4 oColor : COLOR, out float2 oTexCoord : TEXCOORD0,
//   uniform float keyFrameBlend, uniform float4x4 modelViewProj)
Reflection keyFrame() {
  Reflection r;
  r.stage = Stage::Vertex;
  r.entry = "C6E3v_keyFrame";
  r.inputs = {varying("positionA", "POSITION", type("float3", 1, 3, false), 0, 0),
              varying("positionB", "TEXCOORD1", type("float3", 1, 3, false), 9, 1),
              varying("color", "COLOR0", type("float4", 1, 4, false), 3, 2),
              varying("texCoord", "TEXCOORD0", type("float2", 1, 2, false), 8, 3)};
  r.outputs = {varying("oPosition", "POSITION", type("float4", 1, 4, false), -1, 4, "Position"),
               varying("oColor", "COLOR0", type("float4", 1, 4, false), 0, 5),
               varying("oTexCoord", "TEXCOORD0", type("float2", 1, 2, false), 2, 6)};
  r.uniformBlockSize = 80;
  UniformMember blend;
  blend.path = "keyFrameBlend";
  blend.type = type("float", 1, 1, false);
  blend.offset = 0;
  blend.size = 4;
  blend.parameter = 7;
  UniformMember mvp;
  mvp.path = "modelViewProj";
  mvp.type = type("float4x4", 4, 4, true);
  mvp.offset = 16;
  mvp.size = 64;
  mvp.matrixStride = 16;
  mvp.parameter = 8;
  r.uniforms = {blend, mvp};
  return r;
}

Options options(std::vector<std::string> args) {
  std::string error;
  auto o = parseCommandLine(args, &error);
  EXPECT_TRUE(o) << error;
  return o.value_or(Options{});
}

Target target(const Options& o) {
  Target t;
  std::string error;
  EXPECT_EQ(resolveTarget(o, &t, &error), TargetError::None) << error;
  return t;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) out.push_back(text.substr(start, nl - start));
  if (start < text.size()) out.push_back(text.substr(start));
  return out;
}

TEST(CgcListing, TypeNames) {
  EXPECT_EQ(typeName(type("float4x4", 4, 4, true)), "float4x4");
  ValueType unnamed;
  unnamed.scalar = ScalarKind::Int;
  unnamed.columns = 2;
  EXPECT_EQ(typeName(unnamed), "int2");
  unnamed.matrix = true;
  unnamed.rows = 3;
  unnamed.scalar = ScalarKind::Half;
  EXPECT_EQ(typeName(unnamed), "half3x2");
}

TEST(CgcListing, HeaderHasCgcsLinesAndOneVarPerParameter) {
  Options o = options({"-profile", "glslv", "-entry", "C6E3v_keyFrame", "keyframe.cg"});
  auto l = lines(listingHeader(keyFrame(), o, "//"));
  ASSERT_EQ(l.size(), 16u);
  EXPECT_EQ(l[0].rfind("// cgc version ", 0), 0u);
  EXPECT_EQ(l[1], "// command line args: -profile glslv -entry C6E3v_keyFrame keyframe.cg");
  EXPECT_EQ(l[2], "// source file: keyframe.cg");
  EXPECT_EQ(l[5], "//profile glslv");
  EXPECT_EQ(l[6], "//program C6E3v_keyFrame");
  EXPECT_EQ(l[7], "//var float3 positionA : $vin.POSITION : location 0 : 0 : 1");
  EXPECT_EQ(l[8], "//var float3 positionB : $vin.TEXCOORD1 : location 9 : 1 : 1");
  EXPECT_EQ(l[9], "//var float4 color : $vin.COLOR0 : location 3 : 2 : 1");
  EXPECT_EQ(l[10], "//var float2 texCoord : $vin.TEXCOORD0 : location 8 : 3 : 1");
  EXPECT_EQ(l[11], "//var float4 oPosition : $vout.POSITION : BuiltIn Position : 4 : 1");
  EXPECT_EQ(l[12], "//var float4 oColor : $vout.COLOR0 : location 0 : 5 : 1");
  EXPECT_EQ(l[13], "//var float2 oTexCoord : $vout.TEXCOORD0 : location 2 : 6 : 1");
  EXPECT_EQ(l[14], "//var float keyFrameBlend :  : set 0 binding 0 offset 0 : 7 : 1");
  EXPECT_EQ(l[15], "//var float4x4 modelViewProj :  : set 0 binding 0 offset 16 : 8 : 1");
}

TEST(CgcListing, LeadersStructsArraysSamplersAndTheReturnValue) {
  Reflection r;
  r.stage = Stage::Fragment;
  r.entry = "main";
  r.inputs = {varying("IN.color", "COLOR0", type("float4", 1, 4, false), 0, 0),
              varying("IN.uv", "TEXCOORD0", type("float2", 1, 2, false), 2, 0)};
  r.outputs = {varying("return", "COLOR0", type("float4", 1, 4, false), 0, -1)};
  UniformMember w;
  w.path = "light.weights";
  w.type = type("float", 1, 1, false);
  w.offset = 32;
  w.arraySize = 3;
  w.arrayStride = 16;
  w.referenced = false;
  w.parameter = 1;
  r.uniforms = {w};
  Sampler s;
  s.path = "decal";
  s.dim = SamplerDim::Cube;
  s.binding = 1;
  s.parameter = 2;
  r.samplers = {s};
  auto l = lines(listingHeader(r, options({"-profile", "spirvf", "f.cg"}), "#"));
  ASSERT_EQ(l.size(), 14u);
  EXPECT_EQ(l[5], "#profile spirvf");
  EXPECT_EQ(l[7], "#var float4 IN.color : $vin.COLOR0 : location 0 : 0 : 1");
  EXPECT_EQ(l[8], "#var float2 IN.uv : $vin.TEXCOORD0 : location 2 : 0 : 1");  // one parameter, IN
  EXPECT_EQ(l[9], "#var float4 return : $vout.COLOR0 : location 0 : -1 : 1");
  EXPECT_EQ(l[10], "#var float light.weights[0] :  : set 0 binding 0 offset 32 : 1 : 0");
  EXPECT_EQ(l[12], "#var float light.weights[2] :  : set 0 binding 0 offset 64 : 1 : 0");
  EXPECT_EQ(l[13], "#var samplerCUBE decal :  : set 0 binding 1 : 2 : 1");
  auto semi = lines(listingHeader(r, options({"-"}), ";"));
  EXPECT_EQ(semi[2], "; source file: <stdin>");
  EXPECT_EQ(semi[6], ";program main");
}

TEST(CgcListing, ReflectionJsonFieldByField) {
  Options o = options({"-profile", "hlslv", "-po", "target-env=vulkan1.1", "-entry", "C6E3v_keyFrame", "k.cg"});
  auto j = nlohmann::json::parse(reflectionJson(keyFrame(), o, target(o)));
  EXPECT_EQ(j["entry"], "C6E3v_keyFrame");
  EXPECT_EQ(j["stage"], "vertex");
  EXPECT_EQ(j["profile"], "hlslv");
  EXPECT_EQ(j["targetEnv"], "vulkan1.1");
  ASSERT_EQ(j["inputs"].size(), 4u);
  EXPECT_EQ(j["inputs"][1], nlohmann::json::parse(R"({"name": "positionB", "semantic": "TEXCOORD1", "type": "float3",
                                                        "location": 9, "builtin": null})"));
  ASSERT_EQ(j["outputs"].size(), 3u);
  EXPECT_EQ(j["outputs"][0]["location"], nullptr);
  EXPECT_EQ(j["outputs"][0]["builtin"], "Position");
  EXPECT_EQ(j["uniformBlock"], nlohmann::json::parse(R"({"set": 0, "binding": 0, "size": 80})"));
  ASSERT_EQ(j["uniforms"].size(), 2u);
  EXPECT_EQ(j["uniforms"][1], nlohmann::json::parse(R"({"path": "modelViewProj", "type": "float4x4", "offset": 16,
      "size": 64, "arraySize": 0, "arrayStride": 0, "matrixStride": 16, "rowMajor": true, "set": 0, "binding": 0,
      "referenced": true})"));
  EXPECT_TRUE(j["samplers"].empty());
}

TEST(CgcListing, ReflectionJsonWithoutUniformsAndWithSamplers) {
  Reflection r;
  r.stage = Stage::Fragment;
  r.entry = "main";
  Sampler s;
  s.path = "shadowMap";
  s.dim = SamplerDim::Dim2D;
  s.shadow = true;
  s.binding = 1;
  s.parameter = 2;
  r.samplers = {s};
  Options o = options({"-profile", "spirvf", "f.cg"});
  auto j = nlohmann::json::parse(reflectionJson(r, o, target(o)));
  EXPECT_EQ(j["uniformBlock"], nullptr);
  EXPECT_EQ(j["stage"], "fragment");
  EXPECT_EQ(j["samplers"][0], nlohmann::json::parse(R"({"path": "shadowMap", "dimension": "2D", "shadow": true,
                                                          "set": 0, "binding": 1})"));
}

TEST(CgcDepfile, RuleTargetsFollowGcc) {
  std::vector<std::string> inc = {"inc/light.cgh", "/usr/include/cg/std.cgh", "inc/light.cgh", "my dir/x.cgh"};
  Options o = options({"-MD", "-o", "out/k.spv", "k.cg"});
  EXPECT_EQ(dependencyRule(o, target(o), "k.cg", inc),
            "out/k.spv: \\\n k.cg \\\n inc/light.cgh \\\n /usr/include/cg/std.cgh \\\n my\\ dir/x.cgh\n");
  Options mm = options({"-MM", "-MP", "-profile", "glslf", "src/k.cg"});
  EXPECT_EQ(dependencyRule(mm, target(mm), "src/k.cg", inc),
            "k.frag: \\\n src/k.cg \\\n inc/light.cgh \\\n my\\ dir/x.cgh\n\ninc/light.cgh:\n\nmy\\ dir/x.cgh:\n");
  Options mt = options({"-M", "-MT", "a", "-MQ", "b c", "-profile", "hlslv", "k.cg"});
  EXPECT_EQ(dependencyRule(mt, target(mt), "k.cg", {}), "a b\\ c: \\\n k.cg\n");
  Options msl = options({"-M", "-profile", "mslv", "k.cg"});
  EXPECT_EQ(dependencyRule(msl, target(msl), "k.cg", {}), "k.metal: \\\n k.cg\n");
}

TEST(CgcDepfile, FilePathFollowsGcc) {
  EXPECT_EQ(dependencyFilePath(options({"-MD", "-o", "out/k.spv", "src/k.cg"})), "out/k.d");
  EXPECT_EQ(dependencyFilePath(options({"-MD", "src/k.cg"})), "k.d");
  EXPECT_EQ(dependencyFilePath(options({"-MD", "-MF", "deps/x.dep", "src/k.cg"})), "deps/x.dep");
  EXPECT_EQ(dependencyFilePath(options({"-MD", "-"})), "stdin.d");
  EXPECT_TRUE(isSystemPath("/usr/include/x.h"));
  EXPECT_FALSE(isSystemPath("/usr/includes/x.h"));
  EXPECT_FALSE(isSystemPath("usr/include/x.h"));
}

}  // namespace
}  // namespace cgvk::cgc
