// The state table (grammar/effect_states.def) and its lookups.
#include "effects/states.h"

#include <cctype>
#include <string>

namespace cgvk::effects {

namespace {

namespace sets {
#define ENUMS(set, spellings) constexpr const char* set = spellings;
#define STATE(name, kind, min, max, indexed, set, vulkan, how, accepted)
#define SAMPLER_STATE(name, kind, min, max, indexed, set, vulkan, how, accepted)
#define PROGRAM_STATE(name, domain)
#include "effect_states.def"
#undef ENUMS
#undef STATE
#undef SAMPLER_STATE
#undef PROGRAM_STATE
constexpr const char* None = "";
}  // namespace sets

using K = StateInfo::Kind;
using V = StateInfo::Vulkan;

constexpr StateInfo kPassStates[] = {
#define ENUMS(set, spellings)
#define STATE(name, kind, min, max, indexed, set, vulkan, how, accepted) \
  {name, K::kind, min, max, indexed, sets::set, Domain::Vertex, V::vulkan, how, accepted},
#define SAMPLER_STATE(name, kind, min, max, indexed, set, vulkan, how, accepted)
#define PROGRAM_STATE(name, domain) {name, K::Program, 1, 1, false, "", Domain::domain, V::Program, "", ""},
#include "effect_states.def"
#undef ENUMS
#undef STATE
#undef SAMPLER_STATE
#undef PROGRAM_STATE
};

constexpr StateInfo kSamplerStates[] = {
#define ENUMS(set, spellings)
#define STATE(name, kind, min, max, indexed, set, vulkan, how, accepted)
#define SAMPLER_STATE(name, kind, min, max, indexed, set, vulkan, how, accepted) \
  {name, K::kind, min, max, indexed, sets::set, Domain::Vertex, V::vulkan, how, accepted},
#define PROGRAM_STATE(name, domain)
#include "effect_states.def"
#undef ENUMS
#undef STATE
#undef SAMPLER_STATE
#undef PROGRAM_STATE
};

}  // namespace

bool equalsNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

const StateInfo* findState(std::string_view name, bool samplerState) {
  if (samplerState) {
    for (const StateInfo& s : kSamplerStates)
      if (equalsNoCase(s.name, name)) return &s;
    return nullptr;
  }
  for (const StateInfo& s : kPassStates)
    if (equalsNoCase(s.name, name)) return &s;
  return nullptr;
}

std::string_view findEnumerant(const StateInfo& state, std::string_view name) {
  std::string_view all = state.enumerants;
  while (!all.empty()) {
    size_t space = all.find(' ');
    std::string_view word = all.substr(0, space);
    if (equalsNoCase(word, name)) return word;
    if (space == std::string_view::npos) break;
    all.remove_prefix(space + 1);
  }
  return {};
}

std::string stateTypeName(const StateInfo& s) {
  const char* base = s.kind == K::Bool ? "bool" : s.kind == K::Int ? "int" : s.kind == K::Float ? "float"
                     : s.kind == K::Sampler ? "sampler" : s.kind == K::Texture ? "texture" : "compile";
  std::string t = base;
  if (s.maxValues == 16) return t + "4x4";
  if (s.maxValues == 12) return t + "4x3";
  if (s.maxValues > 1) t += std::to_string(s.maxValues);
  return t;
}

const char* domainName(Domain d) {
  switch (d) {
    case Domain::Vertex: return "vertex";
    case Domain::Fragment: return "fragment";
    case Domain::Geometry: return "geometry";
    case Domain::TessControl: return "tessellation control";
    case Domain::TessEval: return "tessellation evaluation";
  }
  return "vertex";
}

const char* valueTypeName(Value::Type t) {
  switch (t) {
    case Value::Type::None: return "none";
    case Value::Type::Bool: return "bool";
    case Value::Type::Int: return "int";
    case Value::Type::Float: return "float";
    case Value::Type::String: return "string";
    case Value::Type::Reference: return "reference";
    case Value::Type::Null: return "null";
  }
  return "none";
}

}  // namespace cgvk::effects
