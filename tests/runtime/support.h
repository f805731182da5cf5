// Helpers for the runtime tests: GLSL stand-ins for compiled Cg programs
// (glslangValidator writes SPIR-V with the same interface the compiler's
// TransformFeedback mode promises), reflection builders, and a validated
// lavapipe device.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cgvk/runtime.h"

namespace cgvk::testing {

// Validation on and fatal, as every runtime test wants.
inline DeviceOptions validatedOptions() {
  DeviceOptions o;
  o.validation = true;
  o.failOnValidation = true;
  return o;
}

inline std::shared_ptr<Device> validatedDevice() { return Device::create(validatedOptions()); }

// Runs a shell command; returns its exit status and (through `output`)
// what it printed on stdout and stderr.
inline int runCommand(const std::string& command, std::string* output = nullptr) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::string text;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) text.append(buffer, n);
  int status = pclose(pipe);
  if (output) *output = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A fresh directory under $TMPDIR for one test's files.
inline std::string tempDir() {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/cgvk-test-XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  if (!mkdtemp(buf.data())) return {};
  return buf.data();
}

inline void writeFile(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Compiles a GLSL vertex shader to SPIR-V words with glslangValidator.
// Fails the test (and returns nothing) when the tool fails.
inline std::vector<uint32_t> compileGlsl(const std::string& source) {
  static std::map<std::string, std::vector<uint32_t>> cache;
  if (auto it = cache.find(source); it != cache.end()) return it->second;
  std::string dir = tempDir();
  EXPECT_FALSE(dir.empty()) << "cannot make a temporary directory";
  writeFile(dir + "/shader.vert", source);
  std::string log;
  int status = runCommand("glslangValidator -V --quiet -o " + dir + "/shader.spv " + dir + "/shader.vert", &log);
  EXPECT_EQ(status, 0) << "glslangValidator failed (it comes with Debian's glslang-tools):\n" << log;
  std::string bytes = readFile(dir + "/shader.spv");
  runCommand("rm -rf " + dir);
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), words.size() * 4);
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

}  // namespace cgvk::testing
