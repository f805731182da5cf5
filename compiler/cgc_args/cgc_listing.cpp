// Listing header, reflection JSON and dependency rules from a Reflection.
#include "cgc_args/cgc_listing.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>

namespace cgvk::cgc {

namespace {


const char* dimName(SamplerDim d) {
  static const char* const kNames[] = {
#define SAMPLER_DIM(id, suffix, imageDim, arrayed, coords, sizeDims) suffix,
#include "sampler_dims.def"
#undef SAMPLER_DIM
  };
  return kNames[static_cast<int>(d)];
}

std::string resourceOf(const Varying& v) {
  if (!v.builtin.empty()) return "BuiltIn " + v.builtin;
  return "location " + std::to_string(v.location);
}

nlohmann::json varyingJson(const Varying& v) {
  nlohmann::json j = {{"name", v.name}, {"semantic", v.semantic}, {"type", typeName(v.type)}};
  j["location"] = v.location >= 0 ? nlohmann::json(v.location) : nlohmann::json(nullptr);
  j["builtin"] = v.builtin.empty() ? nlohmann::json(nullptr) : nlohmann::json(v.builtin);
  if (v.vertices) j["vertices"] = v.vertices;
  return j;
}

const char* outputSuffix(const Target& target) {
  switch (target.profile ? target.profile->language : Language::Spirv) {
    case Language::Spirv: return ".spv";
    case Language::Glsl:
      switch (target.profile->stage) {
        case Stage::Vertex: return ".vert";
        case Stage::Fragment: return ".frag";
        case Stage::Geometry: return ".geom";
        case Stage::TessControl: return ".tesc";
        case Stage::TessEval: return ".tese";
      }
      return ".vert";
    case Language::Hlsl: return ".hlsl";
    case Language::Msl: return ".metal";
  }
  return ".spv";
}

}  // namespace

std::string listingHeader(const Reflection& r, const Options& options, std::string_view leaderView) {
  const std::string leader(leaderView);
  // Lines with a blank after the leader are prose; the others are cgc's keyword lines.
  std::string args;
  for (const auto& a : options.args) args += (args.empty() ? "" : " ") + a;
  std::string s;
  s += leader + " cgc version " + versionString() + " (cgvk, Cg to SPIR-V)\n";
  s += leader + " command line args: " + args + "\n";
  s += leader + " source file: " + (options.input == "-" ? std::string("<stdin>") : options.input) + "\n";
  s += leader + "vendor cgvk\n";
  s += leader + "version " + versionString() + "\n";
  s += leader + "profile " + options.profileName + "\n";
  s += leader + "program " + r.entry + "\n";
  // cgc numbers an entry function's parameters in declaration order, globals
  // and the return value -1 (Reflection's `parameter`).
  auto var = [&](const std::string& type, const std::string& name, const std::string& binding,
                 const std::string& resource, int number, bool referenced) {
    s += leader + "var " + type + " " + name + " : " + binding + " : " + resource + " : " + std::to_string(number) +
         " : " + (referenced ? "1" : "0") + "\n";
  };
  for (const auto& v : r.inputs)
    var(typeName(v.type), v.name, "$vin." + v.semantic, resourceOf(v), v.parameter, true);
  for (const auto& v : r.outputs)
    var(typeName(v.type), v.name, "$vout." + v.semantic, resourceOf(v), v.parameter, true);
  const std::string block = "set " + std::to_string(r.uniformSet) + " binding " + std::to_string(r.uniformBinding);
  for (const auto& u : r.uniforms) {
    int number = u.parameter;
    // A Cg buffer's member: bound to BUFFER[n], at its offset in that buffer.
    const UniformBuffer* b = r.buffer(u.buffer);
    std::string where = b ? "set " + std::to_string(b->set) + " binding " + std::to_string(b->binding) : block;
    std::string binding = b ? "BUFFER[" + std::to_string(b->index) + "]" : "";
    if (u.arraySize == 0) {
      var(typeName(u.type), u.path, binding, where + " offset " + std::to_string(u.offset), number, u.referenced);
      continue;
    }
    // cgc lists each array element on its own line.
    for (uint32_t i = 0; i < u.arraySize; ++i)
      var(typeName(u.type), u.path + "[" + std::to_string(i) + "]", binding,
          where + " offset " + std::to_string(u.offset + i * u.arrayStride), number, u.referenced);
  }
  for (const auto& smp : r.samplers)
    var(std::string("sampler") + dimName(smp.dim), smp.path, "",
        "set " + std::to_string(smp.set) + " binding " + std::to_string(smp.binding), smp.parameter, true);
  // A geometry program's primitives, in Cg's words, its most vertices
  // emitted and its invocations (gp4gp's PRIMITIVE_IN, PRIMITIVE_OUT,
  // VERTICES_OUT; gp5gp's INVOCATIONS).
  if (r.stage == Stage::Geometry) {
    s += leader + "primitive_in " + primitiveName(r.inputPrimitive) + "\n";
    s += leader + "primitive_out " + primitiveName(r.outputPrimitive) + "\n";
    s += leader + "vertices_out " + std::to_string(r.maxVertices) + "\n";
    s += leader + "invocations " + std::to_string(r.invocations) + "\n";
  }
  return s;
}

std::string reflectionJson(const Reflection& r, const Options& options, const Target& target) {
  nlohmann::json j;
  j["entry"] = r.entry;
  j["stage"] = stageName(r.stage);
  j["profile"] = options.profileName;
  j["targetEnv"] = spirv_tools::targetEnvName(target.env);
  j["inputs"] = nlohmann::json::array();
  for (const auto& v : r.inputs) j["inputs"].push_back(varyingJson(v));
  j["outputs"] = nlohmann::json::array();
  for (const auto& v : r.outputs) j["outputs"].push_back(varyingJson(v));
  j["uniformBlock"] = r.uniformBlockSize == 0 ? nlohmann::json(nullptr)
                                              : nlohmann::json{{"set", r.uniformSet},
                                                               {"binding", r.uniformBinding},
                                                               {"size", r.uniformBlockSize}};
  j["buffers"] = nlohmann::json::array();
  for (const auto& b : r.buffers)
    j["buffers"].push_back({{"name", b.name}, {"index", b.index}, {"set", b.set}, {"binding", b.binding}, {"size", b.size}});
  j["uniforms"] = nlohmann::json::array();
  for (const auto& u : r.uniforms) {
    const UniformBuffer* b = r.buffer(u.buffer);
    nlohmann::json m = {{"path", u.path},           {"type", typeName(u.type)},   {"offset", u.offset},
                        {"size", u.size},           {"arraySize", u.arraySize},   {"arrayStride", u.arrayStride},
                        {"matrixStride", u.matrixStride}, {"rowMajor", u.rowMajor}, {"set", b ? b->set : r.uniformSet},
                        {"binding", b ? b->binding : r.uniformBinding},    {"referenced", u.referenced}};
    if (b) m["buffer"] = b->index;
    if (!u.defaultValue.empty()) m["default"] = u.defaultValue;
    if (!u.semantic.empty()) m["semantic"] = u.semantic;
    j["uniforms"].push_back(m);
  }
  j["samplers"] = nlohmann::json::array();
  for (const auto& smp : r.samplers)
    j["samplers"].push_back(
        {{"path", smp.path}, {"dimension", dimName(smp.dim)}, {"shadow", smp.shadow}, {"set", smp.set}, {"binding", smp.binding}});
  if (r.stage == Stage::Geometry)
    j["geometry"] = {{"inputPrimitive", primitiveName(r.inputPrimitive)},
                     {"outputPrimitive", primitiveName(r.outputPrimitive)},
                     {"maxVertices", r.maxVertices},
                     {"invocations", r.invocations}};
  if (r.stage == Stage::TessControl)
    j["tessellation"] = {{"patchVertices", r.patchVertices}, {"outputControlPoints", r.outputControlPoints}};
  if (r.stage == Stage::TessEval)
    j["tessellation"] = {{"patchVertices", r.patchVertices},
                         {"domain", tessWord(r.domain)},
                         {"spacing", tessWord(r.spacing)},
                         {"order", tessWord(r.order)},
                         {"pointMode", r.pointMode}};
  return j.dump(2) + "\n";
}

bool isSystemPath(std::string_view path) {
  for (std::string_view dir : {"/usr/include/", "/usr/local/include/", "/usr/lib/"})
    if (path.substr(0, dir.size()) == dir) return true;
  return false;
}

std::string dependencyRule(const Options& options, const Target& target, const std::string& mainFile,
                           const std::vector<std::string>& includedFiles) {
  std::string targets;
  for (const auto& t : options.deps.targets) targets += (targets.empty() ? "" : " ") + t;
  if (targets.empty()) {
    // gcc's default target is the object file; cgc's is the program it writes.
    targets = !options.output.empty()
                  ? quoteForMake(options.output)
                  : quoteForMake(std::filesystem::path(mainFile).stem().string() + outputSuffix(target));
  }
  std::vector<std::string> deps;
  if (mainFile != "-") deps.push_back(mainFile);
  for (const auto& f : includedFiles)
    if (!(options.deps.skipSystem && isSystemPath(f)) && std::find(deps.begin(), deps.end(), f) == deps.end())
      deps.push_back(f);
  std::string s = targets + ":";
  for (const auto& d : deps) s += " \\\n " + quoteForMake(d);
  s += "\n";
  if (options.deps.phonyTargets)
    for (size_t i = mainFile != "-" ? 1 : 0; i < deps.size(); ++i) s += "\n" + quoteForMake(deps[i]) + ":\n";
  return s;
}

std::string dependencyFilePath(const Options& options) {
  if (!options.deps.file.empty()) return options.deps.file;
  std::filesystem::path base = !options.output.empty() ? std::filesystem::path(options.output)
                                                       : std::filesystem::path(options.input).filename();
  if (options.input == "-" && options.output.empty()) base = "stdin";
  return base.replace_extension(".d").string();
}

}  // namespace cgvk::cgc

namespace cgvk::cgc {

bool programText(const CompileResult& r, const Options& o, const Target& t, std::string* program, std::string* why) {
  if (t.profile->language == Language::Spirv) {
    std::string text = spirv_tools::disassemble(r.spirv, why);
    if (text.empty()) return false;
    *program = listingHeader(r.reflection, o, ";") + text;
    return true;
  }
  std::string text;
  if (!spirv_tools::crossCompile(r.spirv, t.cross, &r.reflection, &text, why)) {
    *why = "the program cannot be written for profile " + o.profileName + ": " + *why;
    return false;
  }
  // GLSL's #version must come first (glslang insists for ES), so the header follows it.
  size_t afterVersion = 0;
  if (t.profile->language == Language::Glsl && text.rfind("#version", 0) == 0)
    afterVersion = text.find('\n') == std::string::npos ? text.size() : text.find('\n') + 1;
  *program = text.substr(0, afterVersion) + listingHeader(r.reflection, o, "//") + text.substr(afterVersion);
  return true;
}

}  // namespace cgvk::cgc
