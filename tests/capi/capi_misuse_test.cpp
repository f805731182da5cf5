// Every C API function that takes a handle, called with NULL and with a
// handle whose object is gone: each records the matching error, returns its
// neutral value and does not crash.
#include <functional>
#include <vector>

#include "capi/capi_support.h"

using namespace cgvk::test;

namespace {

struct Call {
  const char* name;
  std::function<void()> call;
};

struct Handles {
  CGcontext context;
  CGprogram program;
  CGparameter param;
};

std::vector<Call> contextCalls(CGcontext c) {
  return {
      {"cgDestroyContext", [=] { cgDestroyContext(c); }},
      {"cgGetLastListing", [=] { EXPECT_EQ(cgGetLastListing(c), nullptr); }},
      {"cgSetAutoCompile", [=] { cgSetAutoCompile(c, CG_COMPILE_LAZY); }},
      {"cgGetAutoCompile", [=] { EXPECT_EQ(cgGetAutoCompile(c), CG_UNKNOWN); }},
      {"cgCreateProgram",
       [=] { EXPECT_EQ(cgCreateProgram(c, CG_SOURCE, "void main() {}", CG_PROFILE_SPIRVV, "main", nullptr), nullptr); }},
      {"cgCreateProgramFromFile",
       [=] {
         EXPECT_EQ(cgCreateProgramFromFile(c, CG_SOURCE, seedPath("C6E3v_keyFrame.cg").c_str(), CG_PROFILE_SPIRVV,
                                           "C6E3v_keyFrame", nullptr),
                   nullptr);
       }},
      {"cgGetFirstProgram", [=] { EXPECT_EQ(cgGetFirstProgram(c), nullptr); }},
      {"cgVKSetDevice", [=] { cgVKSetDevice(c, "0"); }},
      {"cgVKSetValidation", [=] { cgVKSetValidation(c, CG_TRUE); }},
      {"cgVKGetDeviceString", [=] { EXPECT_EQ(cgVKGetDeviceString(c), nullptr); }},
  };
}

std::vector<Call> programCalls(CGprogram p) {
  return {
      {"cgDestroyProgram", [=] { cgDestroyProgram(p); }},
      {"cgCompileProgram", [=] { cgCompileProgram(p); }},
      {"cgIsProgramCompiled", [=] { EXPECT_FALSE(cgIsProgramCompiled(p)); }},
      {"cgGetProgramString", [=] { EXPECT_STREQ(cgGetProgramString(p, CG_PROGRAM_SOURCE), ""); }},
      {"cgGetProgramProfile", [=] { EXPECT_EQ(cgGetProgramProfile(p), CG_PROFILE_UNKNOWN); }},
      {"cgGetProgramContext", [=] { EXPECT_EQ(cgGetProgramContext(p), nullptr); }},
      {"cgGetNextProgram", [=] { EXPECT_EQ(cgGetNextProgram(p), nullptr); }},
      {"cgGetNamedParameter", [=] { EXPECT_EQ(cgGetNamedParameter(p, "positionA"), nullptr); }},
      {"cgGetFirstParameter", [=] { EXPECT_EQ(cgGetFirstParameter(p, CG_PROGRAM), nullptr); }},
      {"cgGetFirstLeafParameter", [=] { EXPECT_EQ(cgGetFirstLeafParameter(p, CG_PROGRAM), nullptr); }},
      {"cgVKRunVertexProgram", [=] { cgVKRunVertexProgram(p, 3); }},
      {"cgVKGetVertexCount", [=] { EXPECT_EQ(cgVKGetVertexCount(p), 0); }},
  };
}

std::vector<Call> paramCalls(CGparameter q) {
  static float f[16];
  static double d[16];
  static int i[16];
  std::vector<Call> calls = {
      {"cgGetNamedSubParameter", [=] { EXPECT_EQ(cgGetNamedSubParameter(q, "x"), nullptr); }},
      {"cgGetNamedStructParameter", [=] { EXPECT_EQ(cgGetNamedStructParameter(q, "x"), nullptr); }},
      {"cgGetNextParameter", [=] { EXPECT_EQ(cgGetNextParameter(q), nullptr); }},
      {"cgGetNextLeafParameter", [=] { EXPECT_EQ(cgGetNextLeafParameter(q), nullptr); }},
      {"cgGetFirstStructParameter", [=] { EXPECT_EQ(cgGetFirstStructParameter(q), nullptr); }},
      {"cgGetArrayParameter", [=] { EXPECT_EQ(cgGetArrayParameter(q, 0), nullptr); }},
      {"cgGetArrayDimension", [=] { EXPECT_EQ(cgGetArrayDimension(q), 0); }},
      {"cgGetArraySize", [=] { EXPECT_EQ(cgGetArraySize(q, 0), 0); }},
      {"cgGetArrayTotalSize", [=] { EXPECT_EQ(cgGetArrayTotalSize(q), 0); }},
      {"cgGetParameterProgram", [=] { EXPECT_EQ(cgGetParameterProgram(q), nullptr); }},
      {"cgGetParameterContext", [=] { EXPECT_EQ(cgGetParameterContext(q), nullptr); }},
      {"cgGetParameterName", [=] { EXPECT_EQ(cgGetParameterName(q), nullptr); }},
      {"cgGetParameterSemantic", [=] { EXPECT_EQ(cgGetParameterSemantic(q), nullptr); }},
      {"cgGetParameterType", [=] { EXPECT_EQ(cgGetParameterType(q), CG_UNKNOWN_TYPE); }},
      {"cgGetParameterBaseType", [=] { EXPECT_EQ(cgGetParameterBaseType(q), CG_UNKNOWN_TYPE); }},
      {"cgGetParameterClass", [=] { EXPECT_EQ(cgGetParameterClass(q), CG_PARAMETERCLASS_UNKNOWN); }},
      {"cgGetParameterRows", [=] { EXPECT_EQ(cgGetParameterRows(q), 0); }},
      {"cgGetParameterColumns", [=] { EXPECT_EQ(cgGetParameterColumns(q), 0); }},
      {"cgGetParameterVariability", [=] { EXPECT_EQ(cgGetParameterVariability(q), CG_ERROR); }},
      {"cgGetParameterDirection", [=] { EXPECT_EQ(cgGetParameterDirection(q), CG_ERROR); }},
      {"cgGetParameterResource", [=] { EXPECT_EQ(cgGetParameterResource(q), CG_UNDEFINED); }},
      {"cgGetParameterResourceIndex", [=] { EXPECT_EQ(cgGetParameterResourceIndex(q), 0u); }},
      {"cgIsParameterReferenced", [=] { EXPECT_FALSE(cgIsParameterReferenced(q)); }},
      {"cgGetParameterOrdinalNumber", [=] { EXPECT_EQ(cgGetParameterOrdinalNumber(q), 0); }},
      {"cgVKSetParameterPointer", [=] { cgVKSetParameterPointer(q, 3, 0, f); }},
      {"cgVKGetParameterOutput", [=] { cgVKGetParameterOutput(q, 4, 0, f); }},
  };
  // Every value setter and getter, generated the way the API names them.
#define CGVK_VALUE_CALLS(S, T, buf)                                                                              \
  calls.push_back({"cgSetParameter1" #S, [=] { cgSetParameter1##S(q, T(1)); }});                                \
  calls.push_back({"cgSetParameter2" #S, [=] { cgSetParameter2##S(q, T(1), T(2)); }});                          \
  calls.push_back({"cgSetParameter3" #S, [=] { cgSetParameter3##S(q, T(1), T(2), T(3)); }});                    \
  calls.push_back({"cgSetParameter4" #S, [=] { cgSetParameter4##S(q, T(1), T(2), T(3), T(4)); }});              \
  calls.push_back({"cgSetParameter1" #S "v", [=] { cgSetParameter1##S##v(q, buf); }});                          \
  calls.push_back({"cgSetParameter2" #S "v", [=] { cgSetParameter2##S##v(q, buf); }});                          \
  calls.push_back({"cgSetParameter3" #S "v", [=] { cgSetParameter3##S##v(q, buf); }});                          \
  calls.push_back({"cgSetParameter4" #S "v", [=] { cgSetParameter4##S##v(q, buf); }});                          \
  calls.push_back({"cgSetMatrixParameter" #S "r", [=] { cgSetMatrixParameter##S##r(q, buf); }});                \
  calls.push_back({"cgSetMatrixParameter" #S "c", [=] { cgSetMatrixParameter##S##c(q, buf); }});                \
  calls.push_back({"cgGetMatrixParameter" #S "r", [=] { cgGetMatrixParameter##S##r(q, buf); }});                \
  calls.push_back({"cgGetMatrixParameter" #S "c", [=] { cgGetMatrixParameter##S##c(q, buf); }});                \
  calls.push_back({"cgSetParameterValue" #S "r", [=] { cgSetParameterValue##S##r(q, 16, buf); }});              \
  calls.push_back({"cgSetParameterValue" #S "c", [=] { cgSetParameterValue##S##c(q, 16, buf); }});              \
  calls.push_back({"cgGetParameterValue" #S "r", [=] { EXPECT_EQ(cgGetParameterValue##S##r(q, 16, buf), 0); }}); \
  calls.push_back({"cgGetParameterValue" #S "c", [=] { EXPECT_EQ(cgGetParameterValue##S##c(q, 16, buf), 0); }});
  CGVK_VALUE_CALLS(f, float, f)
  CGVK_VALUE_CALLS(d, double, d)
  CGVK_VALUE_CALLS(i, int, i)
#undef CGVK_VALUE_CALLS
  return calls;
}

void expectAll(const std::vector<Call>& calls, CGerror expected) {
  for (const Call& c : calls) {
    cgGetError();
    c.call();
    EXPECT_EQ(cgGetError(), expected) << c.name;
  }
}

Handles liveHandles() {
  Handles h;
  h.context = cgCreateContext();
  h.program = cgCreateProgramFromFile(h.context, CG_SOURCE, seedPath("C6E3v_keyFrame.cg").c_str(), CG_PROFILE_SPIRVV,
                                      "C6E3v_keyFrame", nullptr);
  h.param = cgGetNamedParameter(h.program, "modelViewProj");
  EXPECT_TRUE(h.param);
  return h;
}

}  // namespace

TEST(CgMisuse, NullHandles) {
  expectAll(contextCalls(nullptr), CG_INVALID_CONTEXT_HANDLE_ERROR);
  expectAll(programCalls(nullptr), CG_INVALID_PROGRAM_HANDLE_ERROR);
  expectAll(paramCalls(nullptr), CG_INVALID_PARAM_HANDLE_ERROR);
  EXPECT_FALSE(cgIsContext(nullptr));
  EXPECT_FALSE(cgIsProgram(nullptr));
  EXPECT_FALSE(cgIsParameter(nullptr));
  EXPECT_EQ(cgGetError(), CG_NO_ERROR);  // the cgIs* functions record nothing
}

TEST(CgMisuse, HandlesOfDestroyedObjects) {
  Handles h = liveHandles();
  cgDestroyContext(h.context);  // ends the program and its parameters too
  ASSERT_EQ(cgGetError(), CG_NO_ERROR);
  expectAll(contextCalls(h.context), CG_INVALID_CONTEXT_HANDLE_ERROR);
  expectAll(programCalls(h.program), CG_INVALID_PROGRAM_HANDLE_ERROR);
  expectAll(paramCalls(h.param), CG_INVALID_PARAM_HANDLE_ERROR);
}

TEST(CgMisuse, HandlesOfTheWrongKind) {
  Handles h = liveHandles();
  expectAll(contextCalls(reinterpret_cast<CGcontext>(h.program)), CG_INVALID_CONTEXT_HANDLE_ERROR);
  expectAll(programCalls(reinterpret_cast<CGprogram>(h.param)), CG_INVALID_PROGRAM_HANDLE_ERROR);
  expectAll(paramCalls(reinterpret_cast<CGparameter>(h.context)), CG_INVALID_PARAM_HANDLE_ERROR);
  EXPECT_TRUE(cgIsParameter(h.param));  // the real objects are untouched
  EXPECT_TRUE(cgIsProgram(h.program));
  cgDestroyContext(h.context);
}
