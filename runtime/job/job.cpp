// Parsing and checking cgvk-run jobs; see job.h.
#include "job/job.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "program/uniform_block.h"
#include "program/varyings.h"

namespace cgvk::run {
namespace {

using json = nlohmann::json;
using program::describeVarying;
using program::isIntegerKind;

std::string kindOf(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "a list";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "an integer";
    case json::value_t::number_float: return "a number";
    default: return "something else";
  }
}

std::string plural(size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

// Rejects nesting deeper than kMaxJobDepth before the recursive parser sees it.
void checkDepth(std::string_view text) {
  int depth = 0;
  bool inString = false, escaped = false;
  for (char c : text) {
    if (inString) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJobDepth) throw JobError("lists and objects nest deeper than " + std::to_string(kMaxJobDepth) + " levels");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

// The numbers of one value, as floats or as 32-bit integers.
struct Numbers {
  bool integers = false;
  std::vector<float> floats;
  std::vector<int32_t> ints;
  size_t size() const { return integers ? ints.size() : floats.size(); }
};

// Appends one JSON number to `out`, as the scalar kind demands. `what`
// names the value for messages ("uniform 'light.ambient'").
void number(const json& v, ScalarKind kind, const std::string& what, Numbers& out) {
  if (kind == ScalarKind::Bool) {
    if (v.is_boolean()) out.ints.push_back(v.get<bool>() ? 1 : 0);
    else if (v.is_number_integer() && (v.get<int64_t>() == 0 || v.get<int64_t>() == 1)) out.ints.push_back(int32_t(v.get<int64_t>()));
    else throw JobError(what + " is bool: expects true or false, got " + (v.is_primitive() ? v.dump() : kindOf(v)));
    return;
  }
  if (!v.is_number()) throw JobError(what + " expects a number, got " + kindOf(v));
  if (isIntegerKind(kind)) {
    if (!v.is_number_integer())
      throw JobError(what + " is " + scalarName(kind) + ": expects an integer, got " + v.dump());
    int64_t lo = kind == ScalarKind::UInt ? 0 : std::numeric_limits<int32_t>::min();
    int64_t hi = kind == ScalarKind::UInt ? std::numeric_limits<uint32_t>::max() : std::numeric_limits<int32_t>::max();
    bool fits = v.is_number_unsigned() ? v.get<uint64_t>() <= uint64_t(hi) : (v.get<int64_t>() >= lo && v.get<int64_t>() <= hi);
    if (!fits) throw JobError(what + ": " + v.dump() + " is out of range for " + scalarName(kind));
    out.ints.push_back(static_cast<int32_t>(static_cast<uint32_t>(v.is_number_unsigned() ? v.get<uint64_t>() : uint64_t(v.get<int64_t>()))));
    return;
  }
  double d = v.get<double>();
  if (!(std::fabs(d) <= double(std::numeric_limits<float>::max())))
    throw JobError(what + ": " + v.dump() + " is out of range for float");
  out.floats.push_back(static_cast<float>(d));
}

// A list of exactly `n` numbers (a vector or a matrix row).
void numberList(const json& v, uint32_t n, ScalarKind kind, const std::string& what, Numbers& out) {
  if (!v.is_array()) throw JobError(what + " expects a list of " + plural(n, "number", "numbers") + ", got " + kindOf(v));
  if (v.size() != n) throw JobError(what + " expects " + plural(n, "number", "numbers") + ", got " + std::to_string(v.size()));
  for (size_t i = 0; i < v.size(); ++i) number(v[i], kind, what, out);
}

// One element of a leaf's type: a scalar, a vector, or a matrix as rows.
void element(const json& v, const ValueType& type, const std::string& what, Numbers& out) {
  if (type.matrix) {
    std::string shape = plural(type.rows, "row", "rows") + " of " + plural(type.columns, "number", "numbers");
    if (!v.is_array()) throw JobError(what + " expects " + shape + ", got " + kindOf(v));
    if (v.size() != type.rows) throw JobError(what + " expects " + shape + ", got " + plural(v.size(), "row", "rows"));
    for (size_t r = 0; r < v.size(); ++r) numberList(v[r], type.columns, type.scalar, what + " row " + std::to_string(r), out);
  } else if (type.columns > 1) {
    numberList(v, type.columns, type.scalar, what, out);
  } else {
    number(v, type.scalar, what, out);
  }
}

bool hasPrefix(const std::vector<UniformMember>& members, const std::string& prefix) {
  return std::any_of(members.begin(), members.end(),
                     [&](const UniformMember& m) { return m.path.compare(0, prefix.size(), prefix) == 0; });
}

// Whether `path` is a leaf or "leaf[i]" of an array leaf (locateUniform
// then gives it, or a clear error about the index).
bool namesLeaf(const std::vector<UniformMember>& members, const std::string& path) {
  for (const UniformMember& m : members) {
    if (m.answersTo(path)) return true;
    if (m.arraySize && path.size() > m.path.size() + 2 && path.compare(0, m.path.size(), m.path) == 0 &&
        path[m.path.size()] == '[' && path.back() == ']')
      return true;
  }
  return false;
}

// Elements of the struct array `path` ("lights" when leaves are "lights[i].x").
uint32_t structArrayLength(const std::vector<UniformMember>& members, const std::string& path) {
  uint32_t length = 0;
  for (const UniformMember& m : members) {
    if (m.path.compare(0, path.size() + 1, path + "[") != 0) continue;
    uint32_t index = static_cast<uint32_t>(std::strtoul(m.path.c_str() + path.size() + 1, nullptr, 10));
    length = std::max(length, index + 1);
  }
  return length;
}

void uniform(const json& v, const std::string& path, const std::vector<UniformMember>& members, Job& job) {
  const std::string what = "uniform '" + path + "'";
  if (namesLeaf(members, path)) {
    program::UniformTarget target;
    try {
      target = program::locateUniform(members, path);
    } catch (const Error& e) {
      throw JobError(e.what());
    }
    const UniformMember& m = *target.member;
    Numbers out;
    out.integers = isIntegerKind(m.type.scalar);
    if (m.arraySize && target.elementCount == m.arraySize && path == m.path) {
      if (!v.is_array()) throw JobError(what + " is an array: expects a list of " + std::to_string(m.arraySize) + ", got " + kindOf(v));
      if (v.size() != m.arraySize)
        throw JobError(what + " expects " + plural(m.arraySize, "element", "elements") + ", got " + std::to_string(v.size()));
      for (size_t i = 0; i < v.size(); ++i) element(v[i], m.type, "uniform '" + path + "[" + std::to_string(i) + "]'", out);
    } else {
      element(v, m.type, what, out);
    }
    job.uniforms.push_back(
        {path, out.integers, std::move(out.floats), std::move(out.ints), m.type.scalar == ScalarKind::UInt});
    return;
  }
  bool isStruct = hasPrefix(members, path + ".");
  bool isArray = hasPrefix(members, path + "[");
  if (isStruct) {
    if (!v.is_object()) throw JobError(what + " is a struct: expects an object, got " + kindOf(v));
    for (const auto& [key, value] : v.items()) uniform(value, path + "." + key, members, job);
  } else if (isArray) {
    uint32_t length = structArrayLength(members, path);
    if (!v.is_array()) throw JobError(what + " is an array: expects a list of " + std::to_string(length) + ", got " + kindOf(v));
    if (v.size() != length)
      throw JobError(what + " expects " + plural(length, "element", "elements") + ", got " + std::to_string(v.size()));
    for (size_t i = 0; i < v.size(); ++i) uniform(v[i], path + "[" + std::to_string(i) + "]", members, job);
  } else {
    throw JobError("unknown uniform '" + path + "'; " + program::nearbyUniformNames(members, path));
  }
}

InputValue input(const std::string& key, const json& v, size_t index, const Varying& varying) {
  const std::string what = "input '" + key + "'";
  const uint32_t width = varying.type.components();
  if (!v.is_array()) throw JobError(what + " expects a list of vertices, got " + kindOf(v));
  if (v.empty()) throw JobError(what + " has no vertices");
  if (v.size() > kMaxJobVertices) throw JobError(what + " has more than " + std::to_string(kMaxJobVertices) + " vertices");
  InputValue in;
  in.key = key;
  in.varying = index;
  in.integers = isIntegerKind(varying.type.scalar);
  in.unsignedInts = varying.type.scalar == ScalarKind::UInt;
  Numbers out;
  out.integers = in.integers;
  for (size_t i = 0; i < v.size(); ++i) {
    const std::string at = what + " vertex " + std::to_string(i);
    // A matrix input's vertex may be written as its rows: [[1, 0], [0, 1]].
    json rows;
    const bool asRows = varying.type.matrix && v[i].is_array() && !v[i].empty() && v[i][0].is_array();
    if (asRows) {
      if (v[i].size() != varying.type.rows)
        throw JobError(at + " has " + plural(v[i].size(), "row", "rows") + "; a " +
                       typeName(varying.type) + " has " + std::to_string(varying.type.rows));
      rows = json::array();
      for (const json& row : v[i]) {
        if (!row.is_array() || row.size() != varying.type.columns)
          throw JobError(at + ": each row of a " + typeName(varying.type) + " is a list of " +
                         plural(varying.type.columns, "number", "numbers"));
        for (const json& x : row) rows.push_back(x);
      }
    }
    const json& vertex = asRows ? rows : v[i];
    uint32_t n = vertex.is_array() ? static_cast<uint32_t>(std::min<size_t>(vertex.size(), 1u << 30)) : 1;
    if (vertex.is_array() && n == 0) throw JobError(at + " is an empty list");
    if (n > width)
      throw JobError(what + " (" + typeName(varying.type) + ") takes at most " + plural(width, "number", "numbers") +
                     " per vertex; vertex " + std::to_string(i) + " has " + std::to_string(n));
    if (i == 0) in.components = n;
    else if (n != in.components)
      throw JobError(at + " has " + plural(n, "number", "numbers") + "; vertex 0 has " + std::to_string(in.components));
    if (vertex.is_array())
      for (const json& x : vertex) number(x, varying.type.scalar, at, out);
    else
      number(vertex, varying.type.scalar, at, out);
  }
  in.floats = std::move(out.floats);
  in.ints = std::move(out.ints);
  return in;
}

}  // namespace

Job parseJob(std::string_view text, const Reflection& reflection) {
  checkDepth(text);
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    // parse_error for syntax, out_of_range for numbers too large for a
    // double ("1e999").
    std::string msg = e.what();
    size_t cut = msg.find("] ");  // drop nlohmann's "[json.exception.parse_error.101] "
    throw JobError("malformed JSON: " + (cut == std::string::npos ? msg : msg.substr(cut + 2)));
  }
  if (!doc.is_object()) throw JobError("a job is a JSON object, got " + kindOf(doc));
  for (const auto& [key, value] : doc.items())
    if (key != "uniforms" && key != "inputs" && key != "vertexCount")
      throw JobError("unknown key '" + key + "'; a job has 'uniforms', 'inputs' and 'vertexCount'");

  Job job;
  if (doc.contains("uniforms")) {
    const json& u = doc["uniforms"];
    if (!u.is_object()) throw JobError("'uniforms' expects an object, got " + kindOf(u));
    for (const auto& [key, value] : u.items()) uniform(value, key, reflection.uniforms, job);
  }

  // Which job key covers each reflection input; inputs that alias a
  // semantic are covered together.
  std::map<size_t, std::string> coveredBy;
  if (doc.contains("inputs")) {
    const json& in = doc["inputs"];
    if (!in.is_object()) throw JobError("'inputs' expects an object, got " + kindOf(in));
    for (const auto& [key, value] : in.items()) {
      std::vector<size_t> found = program::findVaryings(reflection.inputs, key);
      if (found.empty())
        throw JobError("unknown input '" + key + "'; the inputs are " + program::describeVaryings(reflection.inputs));
      for (size_t i : found) {
        auto [it, fresh] = coveredBy.emplace(i, key);
        if (!fresh)
          throw JobError("input " + describeVarying(reflection.inputs[i]) + " is given twice, as '" + it->second +
                         "' and as '" + key + "'");
      }
      job.inputs.push_back(input(key, value, found[0], reflection.inputs[found[0]]));
    }
  }
  std::string missing;
  for (size_t i = 0; i < reflection.inputs.size(); ++i)
    if (!coveredBy.count(i)) missing += (missing.empty() ? "" : ", ") + describeVarying(reflection.inputs[i]);
  if (!missing.empty()) throw JobError("missing input: " + missing);

  for (const InputValue& in : job.inputs) {
    const InputValue& first = job.inputs.front();
    size_t n = in.integers ? in.ints.size() : in.floats.size(), n0 = first.integers ? first.ints.size() : first.floats.size();
    if (n / in.components != n0 / first.components)
      throw JobError("input '" + in.key + "' has " + plural(n / in.components, "vertex", "vertices") + "; input '" +
                     first.key + "' has " + std::to_string(n0 / first.components));
  }
  if (!job.inputs.empty()) {
    const InputValue& first = job.inputs.front();
    job.vertexCount = static_cast<uint32_t>((first.integers ? first.ints.size() : first.floats.size()) / first.components);
  }
  if (doc.contains("vertexCount")) {
    const json& c = doc["vertexCount"];
    if (!c.is_number_integer() || c.get<int64_t>() < 0 || c.get<int64_t>() > int64_t(kMaxJobVertices))
      throw JobError("'vertexCount' expects an integer from 0 to " + std::to_string(kMaxJobVertices) + ", got " +
                     (c.is_primitive() ? c.dump() : kindOf(c)));
    uint32_t count = static_cast<uint32_t>(c.get<int64_t>());
    if (!job.inputs.empty() && count != job.vertexCount)
      throw JobError("'vertexCount' is " + std::to_string(count) + " but the inputs have " +
                     plural(job.vertexCount, "vertex", "vertices"));
    job.vertexCount = count;
  } else if (job.inputs.empty()) {
    job.vertexCount = 1;
  }
  return job;
}

Job readJob(const std::string& path, const Reflection& reflection) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw JobError(std::string("cannot read the file: ") + std::strerror(errno));
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw JobError(std::string("cannot read the file: ") + std::strerror(errno));
  return parseJob(text.str(), reflection);
}

std::span<const uint32_t> asUnsigned(const std::vector<int32_t>& ints) {
  return {reinterpret_cast<const uint32_t*>(ints.data()), ints.size()};
}

void applyJob(const Job& job, VertexProgram& program) {
  for (const UniformValue& u : job.uniforms) {
    if (u.unsignedInts) program.setUniform(u.path, asUnsigned(u.ints));
    else if (u.integers) program.setUniform(u.path, std::span<const int32_t>(u.ints));
    else program.setUniform(u.path, std::span<const float>(u.floats));
  }
  for (const InputValue& in : job.inputs) {
    // Bind by parameter name: the job's key may be a semantic that several
    // aliasing inputs share, and the name picks the one parseJob checked.
    const std::string& name = program.reflection().inputs[in.varying].name;
    if (in.unsignedInts) program.setInput(name, asUnsigned(in.ints), in.components);
    else if (in.integers) program.setInput(name, std::span<const int32_t>(in.ints), in.components);
    else program.setInput(name, std::span<const float>(in.floats), in.components);
  }
}

}  // namespace cgvk::run
