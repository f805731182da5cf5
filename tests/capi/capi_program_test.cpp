// The Cg C API without a device: contexts, errors, programs, profiles,
// parameters and uniform values, including every misuse path.
#include <cstring>
#include <thread>
#include <vector>

#include "capi/capi_support.h"

using namespace cgvk::test;

namespace {

// A program with structs, arrays of structs, an array leaf, an int vector, a
// non-square matrix and a returned connector struct.
constexpr const char* kAggregates = R"(
struct Light { float3 color; float k; };
struct VOut { float4 pos : POSITION; float4 col : COLOR; };
uniform Light lights[2];
uniform float w[3];
uniform int2 counts;
VOut main(float4 p : POSITION, uniform float3x4 m) {
  VOut o;
  o.pos = p + lights[1].color.xyzz * w[2] + counts.x;
  o.col = mul(m, p).xyzz;
  return o;
}
)";

CGprogram fromText(CGcontext ctx, const char* text, const char** args = nullptr,
                   CGprofile profile = CG_PROFILE_SPIRVV, const char* entry = "main") {
  return cgCreateProgram(ctx, CG_SOURCE, text, profile, entry, args);
}

int callbackCalls = 0;
CGerror callbackSaw = CG_NO_ERROR;
void countingCallback() {
  ++callbackCalls;
  callbackSaw = cgGetError();  // the callback may read (and clear) the error
}

struct HandlerRecord {
  CGcontext context = nullptr;
  CGerror error = CG_NO_ERROR;
  int calls = 0;
};
void recordingHandler(CGcontext context, CGerror error, void* data) {
  auto* r = static_cast<HandlerRecord*>(data);
  r->context = context;
  r->error = error;
  ++r->calls;
}

}  // namespace

TEST_F(CgTest, ContextsAreCheckedHandles) {
  EXPECT_TRUE(cgIsContext(ctx));
  CGcontext other = cgCreateContext();
  EXPECT_NE(other, ctx);
  cgDestroyContext(other);
  EXPECT_NO_CG_ERROR();
  EXPECT_FALSE(cgIsContext(other));
  cgDestroyContext(other);  // stale: detected, not followed
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  EXPECT_FALSE(cgIsContext(nullptr));
  EXPECT_EQ(cgGetLastListing(nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  EXPECT_EQ(cgGetLastListing(reinterpret_cast<CGcontext>(uintptr_t(0xdeadbeef))), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  EXPECT_EQ(cgGetLastListing(ctx), nullptr);  // nothing compiled yet
  EXPECT_NO_CG_ERROR();
}

TEST_F(CgTest, GetErrorReturnsTheLastErrorAndClearsIt) {
  EXPECT_EQ(cgGetError(), CG_NO_ERROR);
  cgDestroyProgram(nullptr);
  cgGetParameterName(nullptr);
  EXPECT_EQ(cgGetFirstError(), CG_INVALID_PROGRAM_HANDLE_ERROR);
  EXPECT_EQ(cgGetError(), CG_INVALID_PARAM_HANDLE_ERROR);
  EXPECT_EQ(cgGetError(), CG_NO_ERROR);

  cgGetNamedParameter(nullptr, "x");
  CGerror e = CG_NO_ERROR;
  std::string text = cgGetLastErrorString(&e);
  EXPECT_EQ(e, CG_INVALID_PROGRAM_HANDLE_ERROR);
  EXPECT_NE(text.find("NULL"), std::string::npos) << text;  // the detail, not just the code's text
  EXPECT_EQ(cgGetError(), CG_NO_ERROR);                     // cleared like cgGetError
  EXPECT_STRNE(cgGetErrorString(CG_COMPILER_ERROR), cgGetErrorString(CG_NO_ERROR));
  EXPECT_STRNE(cgGetErrorString(static_cast<CGerror>(999)), "");
}

TEST_F(CgTest, ErrorCallbackAndHandlerRunOnEachError) {
  callbackCalls = 0;
  cgSetErrorCallback(countingCallback);
  EXPECT_EQ(cgGetErrorCallback(), countingCallback);
  HandlerRecord record;
  cgSetErrorHandler(recordingHandler, &record);
  void* data = nullptr;
  EXPECT_EQ(cgGetErrorHandler(&data), recordingHandler);
  EXPECT_EQ(data, &record);

  cgSetAutoCompile(ctx, CG_SOURCE);  // not a compile mode
  EXPECT_EQ(callbackCalls, 1);
  EXPECT_EQ(callbackSaw, CG_INVALID_ENUMERANT_ERROR);
  EXPECT_EQ(record.calls, 1);
  EXPECT_EQ(record.context, ctx);
  EXPECT_EQ(record.error, CG_INVALID_ENUMERANT_ERROR);

  cgSetErrorCallback(nullptr);
  cgSetErrorHandler(nullptr, nullptr);
  cgDestroyProgram(nullptr);
  EXPECT_EQ(callbackCalls, 1);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
}

TEST_F(CgTest, ErrorsArePerThread) {
  cgDestroyProgram(nullptr);
  CGerror seenByOther = CG_COMPILER_ERROR;
  std::thread([&] { seenByOther = cgGetError(); }).join();
  EXPECT_EQ(seenByOther, CG_NO_ERROR);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
}

TEST_F(CgTest, ProfilesAreSpirvvAndSpirvf) {
  EXPECT_EQ(cgGetProfile("spirvv"), CG_PROFILE_SPIRVV);
  EXPECT_EQ(cgGetProfile("spirvf"), CG_PROFILE_SPIRVF);
  EXPECT_EQ(cgGetProfile("vs_1_1"), CG_PROFILE_UNKNOWN);
  EXPECT_EQ(cgGetProfile(nullptr), CG_PROFILE_UNKNOWN);
  EXPECT_STREQ(cgGetProfileString(CG_PROFILE_SPIRVF), "spirvf");
  EXPECT_STREQ(cgGetProfileString(CG_PROFILE_UNKNOWN), "");
  EXPECT_TRUE(cgIsProfileSupported(CG_PROFILE_SPIRVV));
  EXPECT_FALSE(cgIsProfileSupported(CG_PROFILE_UNKNOWN));
  EXPECT_EQ(fromText(ctx, kAggregates, nullptr, CG_PROFILE_UNKNOWN), nullptr);
  EXPECT_CG_ERROR(CG_UNKNOWN_PROFILE_ERROR);
}

TEST_F(CgTest, ProgramFromFileKeepsItsStrings) {
  CGprogram p = seed("C6E3v_keyFrame.cg", "C6E3v_keyFrame");
  ASSERT_TRUE(p);
  EXPECT_TRUE(cgIsProgram(p));
  EXPECT_TRUE(cgIsProgramCompiled(p));
  EXPECT_EQ(cgGetProgramContext(p), ctx);
  EXPECT_EQ(cgGetProgramProfile(p), CG_PROFILE_SPIRVV);
  EXPECT_EQ(cgGetProgramString(p, CG_PROGRAM_SOURCE), readFile(seedPath("C6E3v_keyFrame.cg")));
  EXPECT_STREQ(cgGetProgramString(p, CG_PROGRAM_ENTRY), "C6E3v_keyFrame");
  EXPECT_STREQ(cgGetProgramString(p, CG_PROGRAM_PROFILE), "spirvv");
  std::string compiled = cgGetProgramString(p, CG_COMPILED_PROGRAM);
  EXPECT_NE(compiled.find(";var float4x4 modelViewProj"), std::string::npos) << compiled;
  EXPECT_NE(compiled.find(";var float3 positionB : $vin.TEXCOORD1"), std::string::npos) << compiled;
  EXPECT_NE(compiled.find("OpEntryPoint Vertex"), std::string::npos);
  EXPECT_STREQ(cgGetProgramString(p, CG_UNIFORM), "");
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  EXPECT_STREQ(cgGetLastListing(ctx), "");  // compiled cleanly: no messages
  EXPECT_EQ(cgGetFirstProgram(ctx), p);
  EXPECT_EQ(cgGetNextProgram(p), nullptr);
  EXPECT_NO_CG_ERROR();

  EXPECT_EQ(cgCreateProgramFromFile(ctx, CG_SOURCE, "/nonexistent/x.cg", CG_PROFILE_SPIRVV, "main", nullptr), nullptr);
  EXPECT_CG_ERROR(CG_FILE_READ_ERROR);
  EXPECT_EQ(cgCreateProgramFromFile(ctx, CG_SOURCE, nullptr, CG_PROFILE_SPIRVV, "main", nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgCreateProgram(ctx, CG_OBJECT, kAggregates, CG_PROFILE_SPIRVV, "main", nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  EXPECT_EQ(cgCreateProgram(ctx, CG_SOURCE, nullptr, CG_PROFILE_SPIRVV, "main", nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgCreateProgram(nullptr, CG_SOURCE, kAggregates, CG_PROFILE_SPIRVV, "main", nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
}

TEST_F(CgTest, CompileErrorsGoToTheListing) {
  EXPECT_EQ(fromText(ctx, "float4 main() : POSITION { return undefinedThing; }"), nullptr);
  EXPECT_CG_ERROR(CG_COMPILER_ERROR);
  std::string listing = cgGetLastListing(ctx);
  EXPECT_NE(listing.find("error C1008"), std::string::npos) << listing;
  EXPECT_NE(listing.find("undefinedThing"), std::string::npos) << listing;
  EXPECT_EQ(cgGetFirstProgram(ctx), nullptr);  // a failed program is not kept
  // No entry point of that name.
  EXPECT_EQ(fromText(ctx, kAggregates, nullptr, CG_PROFILE_SPIRVV, "nosuch"), nullptr);
  EXPECT_CG_ERROR(CG_COMPILER_ERROR);
}

TEST_F(CgTest, ArgsAreCgcOptions) {
  constexpr const char* kScaled = "float4 main(float4 p : POSITION) : POSITION { return p * SCALE; }";
  const char* define[] = {"-DSCALE=2", "-O2", nullptr};
  CGprogram p = fromText(ctx, kScaled, define);
  EXPECT_TRUE(p) << cgGetLastListing(ctx);
  EXPECT_NO_CG_ERROR();
  EXPECT_EQ(fromText(ctx, kScaled), nullptr);  // SCALE undefined without the -D
  EXPECT_CG_ERROR(CG_COMPILER_ERROR);
  const char* bogus[] = {"-bogus", nullptr};
  EXPECT_EQ(fromText(ctx, kScaled, bogus), nullptr);
  EXPECT_CG_ERROR(CG_COMPILER_ERROR);
  EXPECT_NE(std::string(cgGetLastListing(ctx)).find("-bogus"), std::string::npos) << cgGetLastListing(ctx);
  const char* output[] = {"-DSCALE=1", "-o", "x.spv", nullptr};
  EXPECT_EQ(fromText(ctx, kScaled, output), nullptr);
  EXPECT_CG_ERROR(CG_COMPILER_ERROR);
  EXPECT_NE(std::string(cgGetLastListing(ctx)).find("-o"), std::string::npos);
}

TEST_F(CgTest, ManualAndLazyCompilation) {
  cgSetAutoCompile(ctx, CG_COMPILE_MANUAL);
  EXPECT_EQ(cgGetAutoCompile(ctx), CG_COMPILE_MANUAL);
  CGprogram p = fromText(ctx, kAggregates);
  ASSERT_TRUE(p);
  EXPECT_FALSE(cgIsProgramCompiled(p));
  EXPECT_EQ(cgGetNamedParameter(p, "w"), nullptr);
  EXPECT_STREQ(cgGetProgramString(p, CG_COMPILED_PROGRAM), "");
  cgCompileProgram(p);
  EXPECT_TRUE(cgIsProgramCompiled(p));
  EXPECT_NE(cgGetNamedParameter(p, "w"), nullptr);

  CGprogram bad = fromText(ctx, "float4 main() : POSITION { return nope; }");
  ASSERT_TRUE(bad);  // manual mode keeps it until compiled
  EXPECT_NO_CG_ERROR();
  cgCompileProgram(bad);
  EXPECT_CG_ERROR(CG_COMPILER_ERROR);
  EXPECT_FALSE(cgIsProgramCompiled(bad));

  cgSetAutoCompile(ctx, CG_COMPILE_LAZY);
  CGprogram lazy = fromText(ctx, kAggregates);
  EXPECT_FALSE(cgIsProgramCompiled(lazy));
  EXPECT_NE(cgGetNamedParameter(lazy, "counts"), nullptr);  // compiles on first use
  EXPECT_TRUE(cgIsProgramCompiled(lazy));
  EXPECT_EQ(cgGetFirstProgram(ctx), p);
  EXPECT_EQ(cgGetNextProgram(p), bad);
  EXPECT_EQ(cgGetNextProgram(bad), lazy);
  cgSetAutoCompile(nullptr, CG_COMPILE_LAZY);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  EXPECT_EQ(cgGetAutoCompile(nullptr), CG_UNKNOWN);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
}

TEST_F(CgTest, SeedParametersInDeclarationOrder) {
  CGprogram p = seed("C6E4v_litKeyFrame.cg", "C6E4v_litKeyFrame");
  ASSERT_TRUE(p);
  // Entry parameters as C6E4v declares them.
  std::vector<std::string> top;
  for (CGparameter q = cgGetFirstParameter(p, CG_PROGRAM); q; q = cgGetNextParameter(q)) top.push_back(cgGetParameterName(q));
  EXPECT_EQ(top, (std::vector<std::string>{"positionA", "normalA", "positionB", "normalB", "texCoord", "oPosition",
                                           "oTexCoord", "color", "keyFrameBlend", "light", "modelViewProj"}));
  std::vector<std::string> leaves;
  for (CGparameter q = cgGetFirstLeafParameter(p, CG_PROGRAM); q; q = cgGetNextLeafParameter(q))
    leaves.push_back(cgGetParameterName(q));
  EXPECT_EQ(leaves.size(), 15u);
  EXPECT_EQ(leaves[9], "light.eyePosition");
  EXPECT_EQ(leaves[13], "light.ambient");
  EXPECT_EQ(cgGetFirstParameter(p, CG_GLOBAL), nullptr);  // no shared parameters in cgvk
  EXPECT_EQ(cgGetFirstParameter(p, CG_UNIFORM), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
  EXPECT_EQ(cgGetFirstLeafParameter(p, CG_IN), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);

  CGparameter light = named(p, "light");
  EXPECT_EQ(cgGetParameterType(light), CG_STRUCT);
  EXPECT_EQ(cgGetParameterClass(light), CG_PARAMETERCLASS_STRUCT);
  EXPECT_EQ(cgGetParameterVariability(light), CG_UNIFORM);
  EXPECT_EQ(cgGetParameterResource(light), CG_UNDEFINED);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  const CGtype memberTypes[] = {CG_FLOAT3, CG_FLOAT3, CG_FLOAT4, CG_FLOAT, CG_FLOAT};
  int i = 0;
  for (CGparameter m = cgGetFirstStructParameter(light); m; m = cgGetNextParameter(m), ++i) {
    ASSERT_LT(i, 5);
    EXPECT_EQ(cgGetParameterType(m), memberTypes[i]) << cgGetParameterName(m);
  }
  EXPECT_EQ(i, 5);
  EXPECT_EQ(cgGetNamedParameter(p, "light.eyePosition"), cgGetFirstStructParameter(light));
  EXPECT_EQ(cgGetNamedStructParameter(light, "ambient"), named(p, "light.ambient"));
  EXPECT_EQ(cgGetNamedStructParameter(light, "nope"), nullptr);
  EXPECT_EQ(cgGetFirstStructParameter(named(p, "keyFrameBlend")), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);

  CGparameter posB = named(p, "positionB");
  EXPECT_STREQ(cgGetParameterSemantic(posB), "TEXCOORD1");
  EXPECT_EQ(cgGetParameterResource(posB), CG_TEXCOORD1);
  EXPECT_EQ(cgGetParameterResourceIndex(posB), 1u);
  EXPECT_EQ(cgGetParameterResource(named(p, "normalA")), CG_NORMAL0);
  EXPECT_EQ(cgGetParameterVariability(posB), CG_VARYING);
  EXPECT_EQ(cgGetParameterDirection(posB), CG_IN);
  EXPECT_EQ(cgGetParameterDirection(named(p, "oPosition")), CG_OUT);
  EXPECT_EQ(cgGetParameterResource(named(p, "color")), CG_COLOR0);
  EXPECT_EQ(cgGetParameterType(named(p, "oTexCoord")), CG_FLOAT2);

  CGparameter mvp = named(p, "modelViewProj");
  EXPECT_EQ(cgGetParameterType(mvp), CG_FLOAT4x4);
  EXPECT_EQ(cgGetParameterBaseType(mvp), CG_FLOAT);
  EXPECT_EQ(cgGetParameterClass(mvp), CG_PARAMETERCLASS_MATRIX);
  EXPECT_EQ(cgGetParameterRows(mvp), 4);
  EXPECT_EQ(cgGetParameterColumns(mvp), 4);
  EXPECT_EQ(cgGetParameterVariability(mvp), CG_UNIFORM);
  EXPECT_EQ(cgGetParameterDirection(mvp), CG_IN);
  EXPECT_EQ(cgGetParameterResource(mvp), CG_C);
  // std140: keyFrameBlend at 0; Light aligned to 16 with its members at 16,
  // 32, 48, 64 and 68, padded to end at 80; the matrix at 80, slot 5.
  EXPECT_EQ(cgGetParameterResourceIndex(mvp), 5u);
  EXPECT_EQ(cgGetParameterResourceIndex(named(p, "light.lightColor")), 3u);
  EXPECT_STREQ(cgGetParameterSemantic(mvp), "");
  EXPECT_TRUE(cgIsParameterReferenced(mvp));
  EXPECT_EQ(cgGetParameterOrdinalNumber(mvp), 14);
  EXPECT_EQ(cgGetParameterProgram(mvp), p);
  EXPECT_EQ(cgGetParameterContext(mvp), ctx);
  EXPECT_NO_CG_ERROR();
}

TEST_F(CgTest, PathsThroughStructsAndArrays) {
  CGprogram p = fromText(ctx, kAggregates);
  ASSERT_TRUE(p) << cgGetLastListing(ctx);
  CGparameter lights = named(p, "lights");
  EXPECT_EQ(cgGetParameterType(lights), CG_ARRAY);
  EXPECT_EQ(cgGetParameterClass(lights), CG_PARAMETERCLASS_ARRAY);
  EXPECT_EQ(cgGetArrayDimension(lights), 1);
  EXPECT_EQ(cgGetArraySize(lights, 0), 2);
  EXPECT_EQ(cgGetArrayTotalSize(lights), 2);
  CGparameter second = cgGetArrayParameter(lights, 1);
  EXPECT_STREQ(cgGetParameterName(second), "lights[1]");
  EXPECT_EQ(second, named(p, "lights[1]"));
  EXPECT_EQ(cgGetParameterType(second), CG_STRUCT);
  CGparameter color = cgGetFirstStructParameter(second);
  EXPECT_EQ(color, named(p, "lights[1].color"));
  EXPECT_EQ(cgGetNamedSubParameter(lights, "[1].k"), named(p, "lights[1].k"));
  EXPECT_EQ(cgGetParameterBaseType(lights), CG_FLOAT);
  EXPECT_NO_CG_ERROR();

  EXPECT_EQ(cgGetArrayParameter(lights, 2), nullptr);
  EXPECT_CG_ERROR(CG_OUT_OF_ARRAY_BOUNDS_ERROR);
  EXPECT_EQ(cgGetArrayParameter(lights, -1), nullptr);
  EXPECT_CG_ERROR(CG_OUT_OF_ARRAY_BOUNDS_ERROR);
  EXPECT_EQ(cgGetArrayParameter(color, 0), nullptr);
  EXPECT_CG_ERROR(CG_ARRAY_PARAM_ERROR);
  EXPECT_EQ(cgGetArraySize(color, 0), 0);
  EXPECT_CG_ERROR(CG_ARRAY_PARAM_ERROR);
  EXPECT_EQ(cgGetArraySize(lights, 1), 0);
  EXPECT_CG_ERROR(CG_INVALID_DIMENSION_ERROR);
  EXPECT_EQ(cgGetArrayDimension(color), 0);
  EXPECT_CG_ERROR(CG_ARRAY_PARAM_ERROR);

  // An array leaf's elements are the leaves.
  CGparameter w = named(p, "w");
  EXPECT_EQ(cgGetArraySize(w, 0), 3);
  EXPECT_EQ(cgGetArrayParameter(w, 2), named(p, "w[2]"));
  EXPECT_EQ(cgGetParameterType(named(p, "w[2]")), CG_FLOAT);
  EXPECT_EQ(cgGetParameterType(named(p, "counts")), CG_INT2);
  EXPECT_EQ(cgGetParameterType(named(p, "m")), CG_FLOAT3x4);
  EXPECT_EQ(cgGetParameterRows(named(p, "m")), 3);
  EXPECT_EQ(cgGetParameterColumns(named(p, "m")), 4);
  // A returned struct is a connector: its members carry the semantics.
  EXPECT_EQ(cgGetParameterDirection(named(p, "return")), CG_OUT);
  EXPECT_STREQ(cgGetParameterSemantic(named(p, "return.col")), "COLOR0");

  // Unknown names give NULL and no error, as NVIDIA's runtime does.
  for (const char* unknown : {"nope", "lights[2]", "lights[1].nope", "w[3]", "lights.color", ""})
    EXPECT_EQ(cgGetNamedParameter(p, unknown), nullptr) << unknown;
  EXPECT_NO_CG_ERROR();
  EXPECT_EQ(cgGetNamedParameter(p, nullptr), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  EXPECT_EQ(cgGetNamedParameter(nullptr, "w"), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
}

TEST_F(CgTest, VectorAndScalarValues) {
  CGprogram p = fromText(ctx, kAggregates);
  ASSERT_TRUE(p);
  CGparameter color = named(p, "lights[0].color");
  float v[4] = {9, 9, 9, 9};
  cgSetParameter3f(color, 1.5f, -2.0f, 4.0f);
  EXPECT_EQ(cgGetParameterValuefr(color, 4, v), 3);
  EXPECT_EQ(v[0], 1.5f);
  EXPECT_EQ(v[1], -2.0f);
  EXPECT_EQ(v[2], 4.0f);
  EXPECT_EQ(v[3], 9.0f);  // untouched beyond the parameter's three values
  cgSetParameter1f(color, 7.0f);  // sets x only
  cgGetParameterValuefr(color, 3, v);
  EXPECT_EQ(v[0], 7.0f);
  EXPECT_EQ(v[1], -2.0f);
  const double d[4] = {0.25, 0.5, 0.75, 100.0};  // the fourth is ignored
  cgSetParameter4dv(color, d);
  double back[3];
  EXPECT_EQ(cgGetParameterValuedr(color, 3, back), 3);
  EXPECT_EQ(back[2], 0.75);

  CGparameter counts = named(p, "counts");
  cgSetParameter2i(counts, 3, -4);
  int ints[2];
  cgGetParameterValueir(counts, 2, ints);
  EXPECT_EQ(ints[0], 3);
  EXPECT_EQ(ints[1], -4);
  cgSetParameter2f(counts, 2.7f, -1.5f);  // ints truncate toward zero
  cgGetParameterValueir(counts, 2, ints);
  EXPECT_EQ(ints[0], 2);
  EXPECT_EQ(ints[1], -1);

  const float all[3] = {1, 2, 3};
  cgSetParameterValuefr(named(p, "w"), 3, all);
  float w1 = 0;
  cgGetParameterValuefr(named(p, "w[1]"), 1, &w1);
  EXPECT_EQ(w1, 2.0f);
  cgSetParameter1i(named(p, "w[2]"), 5);
  float wAll[3];
  EXPECT_EQ(cgGetParameterValuefc(named(p, "w"), 3, wAll), 3);
  EXPECT_EQ(wAll[2], 5.0f);
  EXPECT_NO_CG_ERROR();

  // Misuse.
  cgSetParameterValuefr(named(p, "w"), 2, all);
  EXPECT_CG_ERROR(CG_NOT_ENOUGH_DATA_ERROR);
  EXPECT_EQ(cgGetParameterValuefr(named(p, "w"), 2, wAll), 0);
  EXPECT_CG_ERROR(CG_NOT_ENOUGH_DATA_ERROR);
  cgSetParameterValuefr(named(p, "lights[0]"), 4, all);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgSetParameter1f(named(p, "lights"), 1.0f);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgSetParameter4f(named(p, "p"), 1, 2, 3, 4);  // varying
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgSetParameterValuefr(named(p, "p"), 4, v);
  EXPECT_CG_ERROR(CG_CANNOT_SET_NON_UNIFORM_PARAMETER_ERROR);
  EXPECT_EQ(cgGetParameterValuefr(named(p, "p"), 4, v), 0);
  EXPECT_CG_ERROR(CG_CANNOT_SET_NON_UNIFORM_PARAMETER_ERROR);
  cgSetParameter3fv(color, nullptr);
  EXPECT_CG_ERROR(CG_INVALID_POINTER_ERROR);
  cgSetParameter4f(named(p, "m"), 1, 2, 3, 4);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
  cgSetParameter1f(nullptr, 1.0f);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
}

TEST_F(CgTest, MatrixValuesRowAndColumnMajor) {
  CGprogram p = fromText(ctx, kAggregates);
  ASSERT_TRUE(p);
  CGparameter m = named(p, "m");  // float3x4
  float rows[12];
  for (int i = 0; i < 12; ++i) rows[i] = float(i + 1);  // row r, column c holds 4r + c + 1
  cgSetMatrixParameterfr(m, rows);
  float cols[12];
  cgGetMatrixParameterfc(m, cols);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(cols[c * 3 + r], float(4 * r + c + 1)) << r << "," << c;
  // Column-major in, row-major out.
  double colsD[12];
  for (int i = 0; i < 12; ++i) colsD[i] = cols[i] * 2.0;
  cgSetMatrixParameterdc(m, colsD);
  int back[12];
  cgGetMatrixParameterir(m, back);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(back[i], 2 * (i + 1));
  const int identity[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
  cgSetMatrixParameterir(m, identity);
  float values[12];
  EXPECT_EQ(cgGetParameterValuefr(m, 12, values), 12);
  EXPECT_EQ(values[5], 1.0f);
  EXPECT_EQ(values[4], 0.0f);
  EXPECT_NO_CG_ERROR();

  cgSetMatrixParameterfr(named(p, "counts"), rows);
  EXPECT_CG_ERROR(CG_NOT_MATRIX_PARAM_ERROR);
  cgGetMatrixParameterfr(named(p, "w[0]"), values);
  EXPECT_CG_ERROR(CG_NOT_MATRIX_PARAM_ERROR);
  cgSetMatrixParameterfr(m, nullptr);
  EXPECT_CG_ERROR(CG_INVALID_POINTER_ERROR);
  cgSetMatrixParameterfc(named(p, "p"), rows);
  EXPECT_CG_ERROR(CG_INVALID_PARAMETER_ERROR);
}

TEST_F(CgTest, StaleAndForeignHandlesAreDetected) {
  CGprogram p = fromText(ctx, kAggregates);
  ASSERT_TRUE(p);
  CGparameter w = named(p, "w");
  CGparameter leaf = cgGetFirstLeafParameter(p, CG_PROGRAM);
  cgDestroyProgram(p);
  EXPECT_NO_CG_ERROR();
  EXPECT_FALSE(cgIsProgram(p));
  EXPECT_FALSE(cgIsParameter(w));
  EXPECT_EQ(cgGetParameterName(w), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
  EXPECT_EQ(cgGetNextLeafParameter(leaf), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
  cgSetParameter1f(w, 1.0f);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
  EXPECT_STREQ(cgGetProgramString(p, CG_PROGRAM_SOURCE), "");
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
  cgCompileProgram(p);
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);
  EXPECT_FALSE(cgIsProgramCompiled(p));
  EXPECT_CG_ERROR(CG_INVALID_PROGRAM_HANDLE_ERROR);

  // Handles of one kind passed as another, and numbers never handed out.
  CGprogram q = fromText(ctx, kAggregates);
  EXPECT_EQ(cgGetParameterType(reinterpret_cast<CGparameter>(q)), CG_UNKNOWN_TYPE);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
  EXPECT_EQ(cgGetFirstProgram(reinterpret_cast<CGcontext>(q)), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_CONTEXT_HANDLE_ERROR);
  for (uintptr_t junk : {uintptr_t(1), uintptr_t(0x7), uintptr_t(0x12345678), ~uintptr_t(0)}) {
    EXPECT_EQ(cgGetParameterVariability(reinterpret_cast<CGparameter>(junk)), CG_ERROR);
    EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
  }

  // Destroying the context ends its programs and their parameters.
  CGparameter counts = named(q, "counts");
  cgDestroyContext(ctx);
  EXPECT_FALSE(cgIsProgram(q));
  EXPECT_FALSE(cgIsParameter(counts));
  EXPECT_EQ(cgGetParameterDirection(counts), CG_ERROR);
  EXPECT_CG_ERROR(CG_INVALID_PARAM_HANDLE_ERROR);
}

TEST_F(CgTest, FragmentProgramsHaveParameters) {
  CGprogram f = fromText(ctx, "float4 main(float2 uv : TEXCOORD0, uniform float4 tint) : COLOR { return tint * uv.x; }",
                         nullptr, CG_PROFILE_SPIRVF);
  ASSERT_TRUE(f) << cgGetLastListing(ctx);
  EXPECT_EQ(cgGetProgramProfile(f), CG_PROFILE_SPIRVF);
  EXPECT_EQ(cgGetParameterResource(named(f, "uv")), CG_TEXCOORD0);
  cgSetParameter4f(named(f, "tint"), 1, 0.5f, 0.25f, 1);
  float tint[4];
  cgGetParameterValuefr(named(f, "tint"), 4, tint);
  EXPECT_EQ(tint[2], 0.25f);
  EXPECT_NE(std::string(cgGetProgramString(f, CG_COMPILED_PROGRAM)).find("OpEntryPoint Fragment"), std::string::npos);
  EXPECT_NO_CG_ERROR();
}

TEST(CgNames, TypesResourcesAndEnums) {
  EXPECT_STREQ(cgGetTypeString(CG_FLOAT4), "float4");
  EXPECT_STREQ(cgGetTypeString(CG_FLOAT4x4), "float4x4");
  EXPECT_STREQ(cgGetTypeString(CG_HALF1), "half1");
  EXPECT_STREQ(cgGetTypeString(CG_INT2x3), "int2x3");
  EXPECT_STREQ(cgGetTypeString(CG_STRUCT), "struct");
  EXPECT_STREQ(cgGetTypeString(CG_SAMPLER2D), "sampler2D");
  EXPECT_EQ(cgGetType("float3x4"), CG_FLOAT3x4);
  EXPECT_EQ(cgGetType("bool4"), CG_BOOL4);
  EXPECT_EQ(cgGetType("uint"), CG_UINT);
  EXPECT_EQ(cgGetType("float5"), CG_UNKNOWN_TYPE);
  EXPECT_EQ(cgGetType(nullptr), CG_UNKNOWN_TYPE);
  EXPECT_STREQ(cgGetResourceString(CG_TEXCOORD3), "TEXCOORD3");
  EXPECT_STREQ(cgGetResourceString(CG_TEX4), "TEX4");
  EXPECT_STREQ(cgGetResourceString(CG_TEX1), "TEX1");
  EXPECT_STREQ(cgGetResourceString(CG_C), "C");
  EXPECT_EQ(cgGetResource("COLOR1"), CG_COLOR1);
  EXPECT_EQ(cgGetResource("TEX3"), CG_TEX3);
  EXPECT_EQ(cgGetResource("HPOS"), CG_HPOS);
  EXPECT_EQ(cgGetResource("bogus"), CG_UNDEFINED);
  // A semantic that is no resource name stands for its canonical spelling's
  // resource (VPOS is WPOS, DEPR DEPTH); digits past any run name none.
  EXPECT_EQ(cgGetResource("vpos"), CG_WPOS);
  EXPECT_EQ(cgGetResource("DEPR"), CG_DEPTH0);
  EXPECT_EQ(cgGetResource("FOGC"), CG_FOG0);
  EXPECT_EQ(cgGetResource("TEXCOORD99999999999"), CG_UNDEFINED);
  EXPECT_STREQ(cgGetEnumString(CG_UNIFORM), "CG_UNIFORM");
  EXPECT_STREQ(cgGetEnumString(CG_COLUMN_MAJOR), "CG_COLUMN_MAJOR");
  EXPECT_EQ(cgGetEnumString(static_cast<CGenum>(1)), nullptr);
  EXPECT_NE(std::string(cgGetString(CG_VERSION)).find("cgvk"), std::string::npos);
  EXPECT_EQ(cgGetString(CG_IN), nullptr);
  EXPECT_CG_ERROR(CG_INVALID_ENUMERANT_ERROR);
}

// libretro's connectors: a varying struct whose `uniform` members are
// uniforms and whose sampler is its own parameter, and a uniform struct
// holding a sampler, all reached by path.
TEST_F(CgTest, SamplerAndUniformMembersOfConnectorsByPath) {
  CGprogram f = fromText(ctx, R"(
struct orig { float2 tex_coord : TEXCOORD1; uniform float2 video_size; uniform sampler2D texture; };
struct prev { float2 video_size; sampler2D texture; };
float4 main(orig ORIG, uniform prev PASSPREV3) : COLOR {
  return tex2D(ORIG.texture, ORIG.tex_coord) * ORIG.video_size.x + tex2D(PASSPREV3.texture, ORIG.tex_coord);
})",
                         nullptr, CG_PROFILE_SPIRVF);
  ASSERT_TRUE(f) << cgGetLastListing(ctx);
  EXPECT_EQ(cgGetParameterVariability(named(f, "ORIG.tex_coord")), CG_VARYING);
  EXPECT_EQ(cgGetParameterResource(named(f, "ORIG.tex_coord")), CG_TEXCOORD1);
  CGparameter size = named(f, "ORIG.video_size");
  EXPECT_EQ(cgGetParameterVariability(size), CG_UNIFORM);
  cgSetParameter2f(size, 0.5f, 2);
  float v[2];
  cgGetParameterValuefr(size, 2, v);
  EXPECT_EQ(v[1], 2.0f);
  EXPECT_EQ(cgGetParameterType(named(f, "ORIG.texture")), CG_SAMPLER2D);
  EXPECT_EQ(cgGetParameterType(named(f, "PASSPREV3.texture")), CG_SAMPLER2D);
  EXPECT_EQ(cgGetParameterVariability(named(f, "PASSPREV3.video_size")), CG_UNIFORM);
  EXPECT_NO_CG_ERROR();
}

// A global uniform's initializer and a uniform parameter's default are the
// value until set (cgGetParameterValue*) and stay the default after
// (cgGetParameterDefaultValue*, Cg 2.1), row- or column-major for matrices.
TEST_F(CgTest, UniformDefaultsAreTheValueUntilSet) {
  CGprogram p = fromText(ctx, R"(
uniform float3 tint = float3(0.5, 0.25, 2);
uniform float plain;
float4 main(float4 v : POSITION, uniform float gain = 1.5, uniform int n = -3,
            uniform float2x2 m = float2x2(1, 2, 3, 4)) : POSITION {
  return v * gain * n * plain + tint.xyzx + mul(m, v.xy).xyxy;
}
)");
  ASSERT_TRUE(p);
  float v[4] = {9, 9, 9, 9};
  EXPECT_EQ(cgGetParameterValuefr(named(p, "tint"), 4, v), 3);
  EXPECT_EQ(v[0], 0.5f);
  EXPECT_EQ(v[2], 2.0f);
  EXPECT_EQ(cgGetParameterValuefr(named(p, "gain"), 1, v), 1);
  EXPECT_EQ(v[0], 1.5f);
  int i = 0;
  EXPECT_EQ(cgGetParameterValueir(named(p, "n"), 1, &i), 1);
  EXPECT_EQ(i, -3);
  float rows[4], cols[4];
  EXPECT_EQ(cgGetParameterDefaultValuefr(named(p, "m"), 4, rows), 4);
  EXPECT_EQ(cgGetParameterDefaultValuefc(named(p, "m"), 4, cols), 4);
  EXPECT_EQ(rows[1], 2.0f);  // row 0, column 1
  EXPECT_EQ(cols[1], 3.0f);  // row 1, column 0
  EXPECT_EQ(cgGetParameterDefaultValuefr(named(p, "plain"), 1, v), 1);
  EXPECT_EQ(v[0], 0.0f);  // no initializer: 0

  cgSetParameter1f(named(p, "gain"), 4.0f);
  cgGetParameterValuefr(named(p, "gain"), 1, v);
  EXPECT_EQ(v[0], 4.0f);
  double d = 0;
  EXPECT_EQ(cgGetParameterDefaultValuedr(named(p, "gain"), 1, &d), 1);
  EXPECT_EQ(d, 1.5);
  EXPECT_NO_CG_ERROR();

  EXPECT_EQ(cgGetParameterDefaultValuefr(named(p, "tint"), 2, v), 0);
  EXPECT_CG_ERROR(CG_NOT_ENOUGH_DATA_ERROR);
  EXPECT_EQ(cgGetParameterDefaultValueir(named(p, "n"), 1, nullptr), 0);
  EXPECT_CG_ERROR(CG_INVALID_POINTER_ERROR);
}
