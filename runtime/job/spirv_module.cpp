// Modules cgvk did not compile; see spirv_module.h.
#include "job/spirv_module.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>

#include "cgvk/runtime.h"
#include "cgvk/semantics.h"
#include "program/spirv_scan.h"
#include "program/spirv_words.h"
#include "program/varyings.h"

namespace cgvk::run {
namespace {

using json = nlohmann::json;

// Cg's spelling of a value type ("float", "half3", "float4x4", "int2").
ValueType parseType(const std::string& name, const std::string& what) {
  ValueType t;
  if (!parseValueType(name, &t))
    throw Error(what + " has type '" + name + "', which is not a Cg scalar, vector or matrix");
  return t;
}

std::string text(const json& j, const char* key, const std::string& what) {
  if (!j.contains(key) || !j[key].is_string()) throw Error(what + " needs a string '" + key + "'");
  return j[key].get<std::string>();
}

uint32_t count(const json& j, const char* key, const std::string& what) {
  if (!j.contains(key) || !j[key].is_number_unsigned()) throw Error(what + " needs a non-negative integer '" + key + "'");
  return j[key].get<uint32_t>();
}

std::vector<Varying> varyingsOf(const json& list, const std::string& what) {
  std::vector<Varying> out;
  if (!list.is_array()) throw Error("'" + what + "' expects a list");
  for (size_t i = 0; i < list.size(); ++i) {
    const json& j = list[i];
    const std::string at = what + "[" + std::to_string(i) + "]";
    if (!j.is_object()) throw Error(at + " expects an object");
    Varying v;
    v.name = text(j, "name", at);
    v.semantic = j.contains("semantic") && j["semantic"].is_string() ? j["semantic"].get<std::string>() : "";
    v.type = parseType(text(j, "type", at), at);
    if (j.contains("location") && j["location"].is_number_integer()) v.location = j["location"].get<int32_t>();
    if (j.contains("builtin") && j["builtin"].is_string()) v.builtin = j["builtin"].get<std::string>();
    if (v.location < 0 && v.builtin.empty()) throw Error(at + " has neither a location nor a builtin");
    out.push_back(std::move(v));
  }
  return out;
}

// Gives each of the module's varyings the name and semantic of the
// reflection's varying at its location or built-in. Built-ins the
// reflection lacks are dropped: a gl_PerVertex block declares PointSize
// whether or not the program writes it.
void overlayVaryings(std::vector<Varying>& module, const std::vector<Varying>& given, const char* what) {
  std::erase_if(module, [&](const Varying& v) {
    return !v.builtin.empty() &&
           std::none_of(given.begin(), given.end(), [&](const Varying& g) { return g.builtin == v.builtin; });
  });
  for (Varying& v : module) {
    const Varying* match = nullptr;
    for (const Varying& g : given)
      if (v.builtin.empty() ? g.builtin.empty() && g.location == v.location : g.builtin == v.builtin) match = &g;
    if (!match)
      throw Error(std::string("the module's ") + what + " " + program::describeVarying(v) + " at " +
                  (v.builtin.empty() ? "location " + std::to_string(v.location) : "built-in " + v.builtin) +
                  " is not in the reflection");
    if (match->type.components() != v.type.components())
      throw Error(std::string("the reflection's ") + what + " " + program::describeVarying(*match) + " has " +
                  std::to_string(match->type.components()) + " components; the module's has " +
                  std::to_string(v.type.components()));
    v.name = match->name;
    v.semantic = match->semantic;
    v.parameter = match->parameter;
  }
}

// The reflection's inputs that the module does not declare: an optimizer
// removes an input the program never needs (spirv-opt's dead-code pass after
// folding), and a job may still give it. They stay known, and unused.
void keepRemovedInputs(std::vector<Varying>& module, const std::vector<Varying>& given) {
  std::vector<Varying> removed;
  for (const Varying& g : given)
    if (std::none_of(module.begin(), module.end(), [&](const Varying& v) {
          return v.builtin.empty() ? g.builtin.empty() && g.location == v.location : g.builtin == v.builtin;
        }))
      removed.push_back(g);
  module.insert(module.end(), removed.begin(), removed.end());
}

// Checks that every leaf the reflection names is in the module's block at
// the same offset with the same shape, then takes the reflection's leaves.
void overlayUniforms(Reflection& module, const Reflection& given) {
  for (const UniformMember& g : given.uniforms) {
    const UniformMember* m = nullptr;
    for (const UniformMember& u : module.uniforms)
      if (u.offset == g.offset) m = &u;
    const std::string what = "the reflection's uniform '" + g.path + "' at byte " + std::to_string(g.offset);
    // No block at all: the optimizer removed it, as nothing reads a uniform.
    if (!m && module.uniforms.empty() && module.uniformBlockSize == 0) continue;
    if (!m) throw Error(what + " is not a member of the module's uniform block");
    if (m->type.components() != g.type.components() || m->type.matrix != g.type.matrix ||
        m->arraySize != g.arraySize || (g.arraySize && m->arrayStride != g.arrayStride) ||
        (g.type.matrix && (m->rowMajor != g.rowMajor || m->matrixStride != g.matrixStride)))
      throw Error(what + " (" + typeName(g.type) + ") does not match the module's member '" + m->path +
                  "' there (" + typeName(m->type) + ")");
  }
  if (module.uniforms.empty() && module.uniformBlockSize == 0) {
    // The block the reflection describes keeps its binding, which the module no longer uses.
    module.uniformSet = given.uniformSet;
    module.uniformBinding = given.uniformBinding;
  }
  module.uniforms = given.uniforms;
  module.uniformBlockSize = std::max(module.uniformBlockSize, given.uniformBlockSize);
}

}  // namespace

std::vector<uint32_t> readSpirv(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw Error(path + ": cannot read the file: " + std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (bytes.size() < 4 * program::kSpirvHeaderWords || bytes.size() % 4 != 0)
    throw Error(path + ": not a SPIR-V binary (" + std::to_string(bytes.size()) + " bytes, not a whole number of words)");
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  if (words[0] != spv::MagicNumber) throw Error(path + ": not a SPIR-V binary (no magic number)");
  return words;
}

void writeSpirv(const std::string& path, const std::vector<uint32_t>& words) {
  std::ofstream file(path, std::ios::binary);
  file.write(reinterpret_cast<const char*>(words.data()), std::streamsize(words.size() * 4));
  if (!file) throw Error(path + ": cannot write the file: " + std::strerror(errno));
}

Reflection readReflection(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw Error(path + ": cannot read the file: " + std::strerror(errno));
  json doc;
  try {
    doc = json::parse(file);
  } catch (const json::exception& e) {
    throw Error(path + ": malformed JSON: " + e.what());
  }
  try {
    if (!doc.is_object()) throw Error("a reflection is a JSON object");
    Reflection r;
    r.entry = doc.value("entry", "");
    const std::string stage = doc.value("stage", "vertex");
    r.stage = stage == "fragment" ? Stage::Fragment : stage == "geometry" ? Stage::Geometry : Stage::Vertex;
    if (doc.contains("inputs")) r.inputs = varyingsOf(doc["inputs"], "inputs");
    if (doc.contains("outputs")) r.outputs = varyingsOf(doc["outputs"], "outputs");
    if (doc.contains("buffers") && !(doc["buffers"].is_array() && doc["buffers"].empty()))
      throw Error("the reflection lists Cg buffers (BUFFER[n], named uniform blocks); cgvk-run --spirv supports one "
                  "uniform block: run the program's source instead");
    if (doc.contains("uniformBlock") && doc["uniformBlock"].is_object()) {
      const json& b = doc["uniformBlock"];
      r.uniformSet = count(b, "set", "uniformBlock");
      r.uniformBinding = count(b, "binding", "uniformBlock");
      r.uniformBlockSize = count(b, "size", "uniformBlock");
    }
    if (doc.contains("uniforms")) {
      const json& list = doc["uniforms"];
      if (!list.is_array()) throw Error("'uniforms' expects a list");
      for (size_t i = 0; i < list.size(); ++i) {
        const json& j = list[i];
        const std::string at = "uniforms[" + std::to_string(i) + "]";
        if (!j.is_object()) throw Error(at + " expects an object");
        UniformMember u;
        u.path = text(j, "path", at);
        u.type = parseType(text(j, "type", at), at);
        u.offset = count(j, "offset", at);
        u.size = count(j, "size", at);
        u.arraySize = count(j, "arraySize", at);
        u.arrayStride = count(j, "arrayStride", at);
        u.matrixStride = count(j, "matrixStride", at);
        u.rowMajor = j.value("rowMajor", true);
        u.referenced = j.value("referenced", true);
        u.semantic = j.value("semantic", std::string());
        if (j.contains("default")) u.defaultValue = j["default"].get<std::vector<double>>();
        r.uniforms.push_back(std::move(u));
      }
    }
    if (doc.contains("samplers")) {
      for (const json& j : doc["samplers"]) {
        Sampler s;
        s.path = text(j, "path", "samplers");
        s.set = count(j, "set", "sampler '" + s.path + "'");
        s.binding = count(j, "binding", "sampler '" + s.path + "'");
        s.shadow = j.value("shadow", false);
        r.samplers.push_back(std::move(s));
      }
    }
    return r;
  } catch (const json::exception& e) {
    throw Error(path + ": " + e.what());
  } catch (const Error& e) {
    throw Error(path + ": " + e.what());
  }
}

Reflection reflectExternal(const std::vector<uint32_t>& words, const Reflection* given) {
  Reflection r = program::reflectModule(words);
  if (!given) return r;
  if (given->stage != r.stage)
    throw Error(std::string("the reflection describes a ") + stageName(given->stage) + " program; the module is a " +
                stageName(r.stage) + " program");
  overlayVaryings(r.inputs, given->inputs, "input");
  keepRemovedInputs(r.inputs, given->inputs);
  overlayVaryings(r.outputs, given->outputs, "output");
  overlayUniforms(r, *given);
  for (Sampler& s : r.samplers)
    for (const Sampler& g : given->samplers)
      if (g.set == s.set && g.binding == s.binding) s.path = g.path;
  return r;
}

namespace {

// The module's words and reflection (overlaid with the reflection file, if
// one is named), refused unless its entry point is of `stage`.
CompileResult readExternal(const std::string& spirvPath, const std::string& reflectPath, Stage stage,
                           const char* refusal) {
  CompileResult result;
  result.spirv = readSpirv(spirvPath);
  Reflection given;
  if (!reflectPath.empty()) given = readReflection(reflectPath);
  result.reflection = reflectExternal(result.spirv, reflectPath.empty() ? nullptr : &given);
  if (result.reflection.stage != stage && result.reflection.stage == Stage::Geometry)
    throw Error(spirvPath + ": the module's entry point is a geometry shader; draw it with --geometry-spirv");
  if (result.reflection.stage != stage) throw Error(spirvPath + ": " + refusal);
  return result;
}

}  // namespace

CompileResult captureModule(const std::string& spirvPath, const std::string& reflectPath) {
  CompileResult result = readExternal(spirvPath, reflectPath, Stage::Vertex,
                                      "the module's entry point is a fragment shader; --spirv runs vertex modules "
                                      "(draw fragment modules with --fragment-spirv)");
  result.spirv = program::addCapture(result.spirv, result.reflection);
  return result;
}

CompileResult geometryModule(const std::string& spirvPath, const std::string& reflectPath) {
  return readExternal(spirvPath, reflectPath, Stage::Geometry,
                      "the module's entry point is not a geometry shader; --geometry-spirv draws geometry modules");
}

CompileResult fragmentModule(const std::string& spirvPath, const std::string& reflectPath, const Reflection& vertex) {
  CompileResult result = readExternal(spirvPath, reflectPath, Stage::Fragment,
                                      "the module's entry point is a vertex shader; --fragment-spirv draws fragment "
                                      "modules");
  std::map<int32_t, int32_t> moves;
  for (Varying& in : result.reflection.inputs) {
    if (!in.builtin.empty() || in.semantic.empty()) continue;
    for (const Varying& out : vertex.outputs) {
      if (out.location < 0 || canonicalSemantic(out.semantic) != canonicalSemantic(in.semantic)) continue;
      moves[in.location] = out.location;
      in.location = out.location;
      break;
    }
  }
  std::map<int32_t, int32_t> targets;  // COLORn draws into render target n, its location
  for (Varying& out : result.reflection.outputs) {
    if (!out.builtin.empty()) continue;
    std::optional<SemanticInfo> target = resolveSemantic(out.semantic, SemanticUse::FragmentOut);
    if (!target || target->location < 0) continue;
    targets[out.location] = target->location;
    out.location = target->location;
  }
  result.spirv = program::relocateVaryings(program::withoutUserSemantics(result.spirv), moves, targets);
  return result;
}

}  // namespace cgvk::run
