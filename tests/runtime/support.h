// Helpers for the runtime tests: GLSL stand-ins for compiled Cg programs
// (glslangValidator writes SPIR-V with the same interface the compiler's
// TransformFeedback mode promises) and reflection builders.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "cgvk/runtime.h"
#include "support/device.h"
#include "support/files.h"
#include "support/process.h"

namespace cgvk::test {

// Compiles a GLSL vertex shader to SPIR-V words with glslangValidator.
// Fails the test (and returns nothing) when the tool fails.
inline std::vector<uint32_t> compileGlsl(const std::string& source) {
  static std::map<std::string, std::vector<uint32_t>> cache;
  if (auto it = cache.find(source); it != cache.end()) return it->second;
  std::string log;
  std::vector<uint32_t> words = glslang(source, "vert", "-V --quiet", &log);
  EXPECT_FALSE(words.empty()) << "glslangValidator failed (it comes with Debian's glslang-tools):\n" << log;
  cache[source] = words;
  return words;
}

inline ValueType type(ScalarKind scalar, uint32_t columns, const char* name, uint32_t rows = 1, bool matrix = false) {
  ValueType t;
  t.scalar = scalar;
  t.rows = rows;
  t.columns = columns;
  t.matrix = matrix;
  t.name = name;
  return t;
}
inline ValueType float1() { return type(ScalarKind::Float, 1, "float"); }
inline ValueType floatN(uint32_t n) { return type(ScalarKind::Float, n, n == 2 ? "float2" : n == 3 ? "float3" : "float4"); }
inline ValueType floatRxC(uint32_t r, uint32_t c) {
  ValueType t = type(ScalarKind::Float, c, "", r, true);
  t.name = "float" + std::to_string(r) + "x" + std::to_string(c);
  return t;
}

inline Varying varying(const std::string& name, const std::string& semantic, ValueType t, int32_t location,
                       uint32_t captureOffset = 0, const std::string& builtin = "") {
  Varying v;
  v.name = name;
  v.semantic = semantic;
  v.type = t;
  v.location = location;
  v.captureOffset = captureOffset;
  v.builtin = builtin;
  return v;
}

inline UniformMember leaf(const std::string& path, ValueType t, uint32_t offset, uint32_t arraySize = 0,
                          uint32_t arrayStride = 0, uint32_t matrixStride = 0) {
  UniformMember m;
  m.path = path;
  m.type = t;
  m.offset = offset;
  m.arraySize = arraySize;
  m.arrayStride = arrayStride;
  m.matrixStride = matrixStride;
  m.rowMajor = true;
  m.size = 4 * t.components();
  return m;
}

// A CompileResult as the compiler would return it for `reflection`.
inline CompileResult module(const std::string& glsl, Reflection reflection) {
  CompileResult r;
  r.spirv = compileGlsl(glsl);
  r.reflection = std::move(reflection);
  return r;
}

// EXPECT_THROW that also checks the message contains `part`.
#define CGVK_EXPECT_ERROR(statement, part)                                                   \
  do {                                                                                       \
    try {                                                                                    \
      statement;                                                                             \
      ADD_FAILURE() << "expected cgvk::Error containing '" << (part) << "'";                 \
    } catch (const ::cgvk::Error& e) {                                                       \
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << "message: " << e.what(); \
    }                                                                                        \
  } while (0)

}  // namespace cgvk::test
