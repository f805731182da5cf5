// GLSL for a host that declares a program's interface itself
// (spirv_tools.h, crossCompileForHost): the uniform block and the vertex
// inputs the host does not feed become private variables (privatize.cpp),
// the inputs, outputs and samplers it does feed take its names, locations
// and bindings, and SPIRV-Cross writes the rest as it writes any program.
// The host's declarations go after the #version and #extension lines, its
// prologue at the start of main, with each placeholder replaced by the
// GLSL SPIRV-Cross gave the variable or member (after its renaming of what
// GLSL reserves).
#include <spirv_cross/spirv_glsl.hpp>

#include <map>
#include <sstream>

#include "spirv_tools/cross_names.h"
#include "spirv_tools/spirv_tools.h"

namespace cgvk::spirv_tools {

namespace {

struct HostError {
  std::string message;
};

// A placeholder resolved to ids: a variable and the member indices (and
// array subscripts, kept as text) from it.
struct Place {
  uint32_t var = 0;
  struct Step {
    bool member = true;
    uint32_t type = 0, index = 0;  // member: its struct type and index
    std::string subscript;         // not a member: "[2]"
  };
  std::vector<Step> steps;
};

// The program's uniform block (Reflection::uniformSet/uniformBinding), 0 if the module has none.
uint32_t uniformBlockOf(const spirv_cross::Compiler& c, const spirv_cross::ShaderResources& res, const Reflection& r) {
  for (const auto& u : res.uniform_buffers)
    if (c.get_decoration(u.id, spv::DecorationDescriptorSet) == r.uniformSet &&
        c.get_decoration(u.id, spv::DecorationBinding) == r.uniformBinding)
      return u.id;
  return 0;
}

template <typename T>
const T* findBy(const std::vector<T>& list, uint32_t key, uint32_t T::*field) {
  for (const T& x : list)
    if (x.*field == key) return &x;
  return nullptr;
}

// "IN.video_size", "lights[1].color" against the block variable's type.
Place resolvePath(const spirv_cross::Compiler& c, uint32_t block, const std::string& path) {
  Place p;
  p.var = block;
  uint32_t type = c.get_type_from_variable(block).self;
  size_t at = 0;
  while (at < path.size()) {
    const spirv_cross::SPIRType& t = c.get_type(type);
    if (t.basetype != spirv_cross::SPIRType::Struct) throw HostError{"'" + path + "' goes into a value that has no members"};
    // A member's name may hold dots itself (a connector's uniform member is
    // the root "PASSPREV1.video_size"): the longest name that matches.
    uint32_t index = uint32_t(t.member_types.size());
    size_t end = std::string::npos;
    for (size_t e = path.find_first_of(".[", at);; e = path.find_first_of(".[", e + 1)) {
      const std::string name = path.substr(at, e == std::string::npos ? std::string::npos : e - at);
      for (uint32_t i = 0; i < t.member_types.size(); ++i)
        if (c.get_member_name(t.self, i) == name) index = i, end = e;
      if (e == std::string::npos || path[e] == '[') break;
    }
    if (index == t.member_types.size()) throw HostError{"the program's uniforms have no '" + path + "'"};
    p.steps.push_back({true, t.self, index, {}});
    type = t.member_types[index];
    at = end == std::string::npos ? path.size() : end;
    while (at < path.size() && path[at] == '[') {
      size_t close = path.find(']', at);
      if (close == std::string::npos) throw HostError{"'" + path + "' has an unclosed subscript"};
      p.steps.push_back({false, 0, 0, path.substr(at, close + 1 - at)});
      type = c.get_type(type).parent_type;
      at = close + 1;
    }
    if (at < path.size() && path[at] == '.') ++at;
  }
  return p;
}

std::string glslOf(const spirv_cross::Compiler& c, const Place& p) {
  std::string s = c.get_name(p.var);
  for (const Place::Step& step : p.steps)
    s += step.member ? "." + c.get_member_name(step.type, step.index) : step.subscript;
  return s;
}

// Each line of the prologue with its placeholders resolved; a line naming a
// variable the module no longer has (the optimizer removed what nothing
// read) is left out.
struct Prologue {
  std::vector<std::pair<std::vector<std::string>, std::vector<Place>>> lines;  // text pieces around places
};

Prologue parsePrologue(const spirv_cross::Compiler& c, const std::string& text, uint32_t block,
                       const std::map<uint32_t, uint32_t>& privateInputs) {
  Prologue out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> pieces;
    std::vector<Place> places;
    bool keep = true;
    size_t at = 0;
    for (;;) {
      size_t open = line.find('@', at);
      if (open == std::string::npos) break;
      size_t close = line.find('@', open + 1);
      if (close == std::string::npos) throw HostError{"unclosed placeholder in the prologue: " + line};
      pieces.push_back(line.substr(at, open - at));
      std::string name = line.substr(open + 1, close - open - 1);
      Place p;
      if (name.rfind("in:", 0) == 0) {
        auto it = privateInputs.find(static_cast<uint32_t>(std::stoul(name.substr(3))));
        if (it == privateInputs.end()) keep = false;
        else p.var = it->second;
      } else if (block == 0) {
        keep = false;
      } else {
        p = resolvePath(c, block, name);
      }
      places.push_back(p);
      at = close + 1;
    }
    pieces.push_back(line.substr(at));
    if (keep) out.lines.emplace_back(std::move(pieces), std::move(places));
  }
  return out;
}

std::string render(const spirv_cross::Compiler& c, const Prologue& p) {
  std::string s;
  for (const auto& [pieces, places] : p.lines) {
    s += "    ";
    for (size_t i = 0; i < places.size(); ++i) s += pieces[i] + glslOf(c, places[i]);
    s += pieces.back() + "\n";
  }
  return s;
}

// After the leading #version, #extension and precision lines.
std::string withDeclarations(const std::string& glsl, const std::string& declarations) {
  size_t at = 0;
  while (at < glsl.size() && (glsl.compare(at, 1, "#") == 0 || glsl.compare(at, 1, "\n") == 0)) {
    size_t nl = glsl.find('\n', at);
    if (nl == std::string::npos) break;
    at = nl + 1;
  }
  return glsl.substr(0, at) + declarations + (declarations.empty() ? "" : "\n") + glsl.substr(at);
}

std::string host(std::vector<uint32_t> words, const Reflection& r, const HostInterface& h) {
  if (!r.buffers.empty()) throw HostError{"Cg buffers (BUFFER[n], named uniform blocks) have no place in the host's interface"};
  uint32_t block = 0;
  std::map<uint32_t, uint32_t> privateInputs;  // location -> variable
  std::vector<std::pair<uint32_t, uint32_t>> mergeSamplers;  // from, into
  {
    spirv_cross::Compiler scan(words);
    auto res = scan.get_shader_resources();
    block = uniformBlockOf(scan, res, r);
    // Samplers the host binds to one texture become one.
    std::map<std::string, const spirv_cross::Resource*> byName;
    for (const auto& smp : res.sampled_images) {
      const auto* n = findBy(h.samplers, scan.get_decoration(smp.id, spv::DecorationBinding), &HostInterface::SamplerName::binding);
      if (!n) continue;
      auto [it, fresh] = byName.emplace(n->name, &smp);
      if (fresh) continue;
      if (it->second->type_id != smp.type_id) throw HostError{"two samplers of different types read " + n->name};
      mergeSamplers.emplace_back(smp.id, it->second->id);
    }
    if (r.stage == Stage::Vertex)
      for (const auto& in : res.stage_inputs) {
        if (!scan.has_decoration(in.id, spv::DecorationLocation)) continue;
        uint32_t loc = scan.get_decoration(in.id, spv::DecorationLocation);
        if (!findBy(h.inputs, loc, &HostInterface::Name::location)) privateInputs.emplace(loc, in.id);
      }
  }
  std::string why;
  for (const auto& [from, into] : mergeSamplers)
    if (!mergeVariable(words, from, into, &why)) throw HostError{why};
  std::vector<uint32_t> vars;
  if (block) vars.push_back(block);
  for (const auto& [loc, v] : privateInputs) vars.push_back(v);
  if (!vars.empty() && !makePrivate(words, vars, &why)) throw HostError{why};
  if (!validate(words, TargetEnv::Vulkan1_0, &why))
    throw HostError{"internal compiler error: the module with its interface rewritten is invalid: " + why};

  spirv_cross::CompilerGLSL c(words);
  auto opts = c.get_common_options();
  opts.version = h.glslVersion;
  opts.es = false;
  opts.vulkan_semantics = h.vulkan;
  opts.separate_shader_objects = h.varyingLocations;
  c.set_common_options(opts);
  auto res = c.get_shader_resources();
  auto rename = [&c](uint32_t id, const std::string& name, spv::Decoration d, int32_t value) {
    c.set_name(id, name);
    if (value >= 0) c.set_decoration(id, d, static_cast<uint32_t>(value));
    else c.unset_decoration(id, d);
  };
  auto renameVaryings = [&](const spirv_cross::SmallVector<spirv_cross::Resource>& list,
                            const std::vector<HostInterface::Name>& names) {
    for (const auto& v : list) {
      if (!c.has_decoration(v.id, spv::DecorationLocation)) continue;
      if (const auto* n = findBy(names, c.get_decoration(v.id, spv::DecorationLocation), &HostInterface::Name::location))
        rename(v.id, n->name, spv::DecorationLocation, n->newLocation);
    }
  };
  if (r.stage == Stage::Vertex) renameVaryings(res.stage_inputs, h.inputs);
  else renameVaryings(res.stage_outputs, h.outputs);
  for (const auto& s : res.sampled_images) {
    const auto* n = findBy(h.samplers, c.get_decoration(s.id, spv::DecorationBinding), &HostInterface::SamplerName::binding);
    if (!n) continue;
    rename(s.id, n->name, spv::DecorationBinding, n->newBinding);
    if (n->newBinding < 0) c.unset_decoration(s.id, spv::DecorationDescriptorSet);
  }
  if (!h.vulkan) nameVaryingsBySemantic(c, r);
  Prologue prologue = parsePrologue(c, h.prologue, block, privateInputs);
  avoidReservedWords(c, words);

  std::string glsl = c.compile();
  const std::string mainStart = "void main()\n{\n";
  size_t at = glsl.find(mainStart);
  if (at == std::string::npos) throw HostError{"internal compiler error: SPIRV-Cross wrote no main function"};
  at += mainStart.size();
  glsl = glsl.substr(0, at) + render(c, prologue) + glsl.substr(at);
  return withDeclarations(glsl, h.declarations);
}

}  // namespace

InterfaceUse interfaceUse(const std::vector<uint32_t>& spirv, const Reflection& r) {
  InterfaceUse out;
  try {
    spirv_cross::Compiler c(spirv);
    auto res = c.get_shader_resources();
    if (uint32_t block = uniformBlockOf(c, res, r)) {
      const uint32_t type = c.get_type_from_variable(block).self;
      for (const spirv_cross::BufferRange& range : c.get_active_buffer_ranges(block))
        out.uniformRoots.push_back(c.get_member_name(type, range.index));
    }
    for (const auto& in : res.stage_inputs)
      if (c.has_decoration(in.id, spv::DecorationLocation))
        out.inputLocations.push_back(c.get_decoration(in.id, spv::DecorationLocation));
  } catch (const std::exception&) {
    out = {};  // not a module SPIRV-Cross reads: crossCompileForHost says why
  }
  return out;
}

bool crossCompileForHost(const std::vector<uint32_t>& spirv, const Reflection& reflection, const HostInterface& h,
                         std::string* text, std::string* message) {
  try {
    std::string out = host(spirv, reflection, h);
    if (text) *text = std::move(out);
    return true;
  } catch (const HostError& e) {
    if (message) *message = e.message;
  } catch (const std::exception& e) {
    if (message) *message = std::string("SPIRV-Cross: ") + e.what();
  }
  return false;
}

}  // namespace cgvk::spirv_tools
