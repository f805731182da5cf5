// cgvk-run's jobs: the JSON that gives a vertex program its uniforms and
// inputs, checked against the program's reflection before anything runs.
//
//   {"uniforms": {"keyFrameBlend": 0.53, "modelViewProj": [[...], ...],
//                 "light": {"eyePosition": [0, 0, 5], ...}},
//    "inputs": {"POSITION": [[x, y, z], ...], "positionB": [...]},
//    "vertexCount": 4}
//
// Uniforms: keys are names; an object is a struct ("light" -> "light.x"),
// a list of objects an array of structs ("lights[1].color"); a leaf takes a
// number, a list of numbers (vector, or array of scalars), a list of rows
// (matrix), or a list of those (array). Int leaves take JSON integers, bool
// leaves true/false (or 0/1). A uniform the job leaves out keeps its
// default initializer, or 0.
// Inputs: keys are semantics or parameter names; each is a list of
// vertices, a vertex a number or a list of up to the input's component
// count (missing components read 0, 0, 0, 1). Every input must be given,
// all with the same number of vertices. vertexCount is optional, needed
// only by programs without inputs (default 1).
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "cgvk/runtime.h"

namespace cgvk::run {

// A job that cannot run; the message names the item, e.g.
// "uniform 'light.eyePosition' expects 3 numbers, got 2".
class JobError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct UniformValue {
  std::string path;  // a leaf, or "leaf[i]" for one element of an array leaf
  bool integers = false;
  std::vector<float> floats;
  std::vector<int32_t> ints;
  bool unsignedInts = false;  // `ints` holds the bits of uint values
};

struct InputValue {
  std::string key;         // as the job spelled it
  size_t varying = 0;      // index into Reflection::inputs
  uint32_t components = 0; // numbers per vertex
  bool integers = false;
  std::vector<float> floats;
  std::vector<int32_t> ints;
  bool unsignedInts = false;  // `ints` holds the bits of uint values
};

struct Job {
  std::vector<UniformValue> uniforms;
  std::vector<InputValue> inputs;
  uint32_t vertexCount = 0;
};

// The most vertices one job may ask for, and the deepest nesting of lists
// and objects its JSON may use (deeper input would only exhaust the stack).
constexpr uint32_t kMaxJobVertices = 1u << 26;
constexpr int kMaxJobDepth = 64;

// Parses and checks `text` against `reflection`; throws JobError.
Job parseJob(std::string_view text, const Reflection& reflection);

// Reads the file and parses it; an unreadable file is a JobError too.
Job readJob(const std::string& path, const Reflection& reflection);

// Sets every uniform and input of `job` on `program`.
void applyJob(const Job& job, VertexProgram& program);

// The bits of a job's uint values (UniformValue/InputValue::unsignedInts) as
// the unsigned numbers they are.
std::span<const uint32_t> asUnsigned(const std::vector<int32_t>& ints);

// The output document: {"device": ..., "outputs": [{"name", "semantic",
// "type", "values"}, ...]}, one vertex per line. Floats print as the
// shortest decimal that reads back as the same float; NaN and infinities,
// which JSON lacks, print as the strings "nan", "inf" and "-inf".
std::string renderOutputs(const VertexProgram& program);

// The same document for outputs read another way (a geometry program's,
// job/emitted.h): `count` vertices of each of `outputs`, read by `read`;
// `members` holds more members (each `  "key": value,\n`) that come before
// "outputs".
struct OutputReader {
  std::function<std::vector<float>(const Varying&)> floats;
  std::function<std::vector<int32_t>(const Varying&)> ints;
};
std::string renderOutputs(const std::string& device, const std::vector<Varying>& outputs, uint32_t count,
                          const OutputReader& read, const std::string& members = {});

}  // namespace cgvk::run
