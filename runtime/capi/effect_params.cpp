// Effect parameters: the effect's uniform globals as parameters of a
// program of their own (Effect::parameters, a program no compile made and no
// handle names), so every parameter call works on them as on a program's;
// a value or texture set on one is given to the uniform or sampler of that
// name in each of the effect's programs, and a program made later starts
// with the effect's values (shareEffectValues).
#include <cctype>
#include <string_view>

#include "capi/state.h"

namespace cgvk::capi {
namespace {

struct ScalarName {
  std::string_view name;
  ScalarKind kind;
};
constexpr ScalarName kScalars[] = {{"float", ScalarKind::Float}, {"half", ScalarKind::Half},
                                   {"fixed", ScalarKind::Fixed}, {"int", ScalarKind::Int},
                                   {"uint", ScalarKind::UInt},   {"bool", ScalarKind::Bool}};

struct SamplerName {
  std::string_view name;
  SamplerDim dim;
};
constexpr SamplerName kSamplers[] = {{"sampler", SamplerDim::Dim2D},          {"sampler1D", SamplerDim::Dim1D},
                                     {"sampler2D", SamplerDim::Dim2D},        {"sampler3D", SamplerDim::Dim3D},
                                     {"samplerCUBE", SamplerDim::Cube},       {"samplerRECT", SamplerDim::Rect},
                                     {"sampler1DARRAY", SamplerDim::Array1D}, {"sampler2DARRAY", SamplerDim::Array2D}};

// "float4x4", "int2", "bool" as a value type; false for anything else.
bool valueType(std::string_view spelled, ValueType* out) {
  for (const ScalarName& s : kScalars) {
    if (spelled.substr(0, s.name.size()) != s.name) continue;
    std::string_view rest = spelled.substr(s.name.size());
    ValueType t;
    t.scalar = s.kind;
    t.name = std::string(spelled);
    auto digit = [](char c, uint32_t* n) {
      if (c < '1' || c > '4') return false;
      *n = uint32_t(c - '0');
      return true;
    };
    if (rest.empty()) {
    } else if (rest.size() == 1 && digit(rest[0], &t.columns)) {
    } else if (rest.size() == 3 && rest[1] == 'x' && digit(rest[0], &t.rows) && digit(rest[2], &t.columns)) {
      t.matrix = true;
    } else {
      return false;
    }
    *out = t;
    return true;
  }
  return false;
}

// "float[3]": the element type and the count; the type itself and 0 otherwise.
std::string_view splitArray(std::string_view spelled, uint32_t* count) {
  *count = 0;
  size_t open = spelled.find('[');
  if (open == std::string_view::npos || spelled.back() != ']') return spelled;
  uint32_t n = 0;
  for (char c : spelled.substr(open + 1, spelled.size() - open - 2)) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return spelled;
    n = n * 10 + uint32_t(c - '0');
  }
  *count = n;
  return spelled.substr(0, open);
}

// The programs of the effect that are compiled.
template <typename F>
void forEachEffectProgram(Effect& e, F f) {
  for (Program* p : e.programs)
    if (p && p->compiled) f(*p);
}

void giveUniform(const Program& from, size_t i, Program& to) {
  const Reflection& r = to.reflection();
  const std::string& path = from.reflection().uniforms[i].path;
  for (size_t j = 0; j < r.uniforms.size(); ++j) {
    if (r.uniforms[j].path != path) continue;
    std::vector<double>& dst = to.values[j];
    const std::vector<double>& src = from.values[i];
    for (size_t k = 0; k < dst.size() && k < src.size(); ++k) dst[k] = src[k];
    to.valueStamps[j] = nextStamp();
    if (observers().valueSet) observers().valueSet(to);
  }
}

void giveTexture(const Program& from, size_t i, Program& to) {
  const Reflection& r = to.reflection();
  const std::string& path = from.reflection().samplers[i].path;
  for (size_t j = 0; j < r.samplers.size(); ++j) {
    if (r.samplers[j].path != path) continue;
    to.textures[j] = from.textures[i];
    if (to.textures[j].stamp) to.textures[j].stamp = nextStamp();
  }
}

}  // namespace

void buildEffectParams(Effect& e) {
  auto block = std::make_unique<Program>();
  block->context = e.context;
  block->effect = &e;
  block->compiled = true;
  block->profileName = "effect";
  Reflection& r = block->result.reflection;
  std::vector<std::pair<std::string, std::string>> semantics;
  for (const effects::Parameter& ep : e.read.effect.parameters) {
    if (!ep.isUniform || ep.effectOnly) continue;
    uint32_t count = 0;
    std::string_view element = splitArray(ep.type, &count);
    ValueType t;
    if (valueType(element, &t)) {
      UniformMember m;
      m.path = ep.name;
      m.type = t;
      m.arraySize = count;
      for (const effects::Scalar& s : ep.value.scalars) m.defaultValue.push_back(s.number);
      r.uniforms.push_back(std::move(m));
    } else if (count == 0) {
      for (const SamplerName& s : kSamplers)
        if (element == s.name) r.samplers.push_back({ep.name, s.dim, -1, false, 0, 0});
      if (r.samplers.empty() || r.samplers.back().path != ep.name) continue;
    } else {
      continue;  // an array of samplers or of structs: not offered
    }
    semantics.emplace_back(ep.name, ep.semantic);
  }
  e.parameters = std::move(block);
  buildParams(*e.parameters);
  for (Param* root : e.parameters->roots)
    for (const auto& [name, semantic] : semantics)
      if (root->name == name) root->semantic = semantic;
}

void dropEffectParams(Effect& e) {
  if (e.parameters) dropParams(*e.parameters);
  e.parameters.reset();
}

bool isEffectParameter(const Param& q) { return q.program->effect && q.program == q.program->effect->parameters.get(); }

void shareEffectValue(const Param& q) {
  Effect& e = *q.program->effect;
  if (q.uniform >= 0)
    forEachEffectProgram(e, [&](Program& p) { giveUniform(*e.parameters, size_t(q.uniform), p); });
  if (q.sampler >= 0)
    forEachEffectProgram(e, [&](Program& p) { giveTexture(*e.parameters, size_t(q.sampler), p); });
}

void shareEffectValues(Effect& e, Program& p) {
  const Program& from = *e.parameters;
  for (size_t i = 0; i < from.reflection().uniforms.size(); ++i) giveUniform(from, i, p);
  for (size_t i = 0; i < from.reflection().samplers.size(); ++i) giveTexture(from, i, p);
}

}  // namespace cgvk::capi

using namespace cgvk::capi;

extern "C" {

CGparameter cgGetFirstEffectParameter(CGeffect effect) {
  Guard g(apiMutex());
  Effect* e = findEffect(effect);
  return e && !e->parameters->roots.empty() ? toHandle(e->parameters->roots.front()) : nullptr;
}

CGparameter cgGetNamedEffectParameter(CGeffect effect, const char* name) {
  Guard g(apiMutex());
  Effect* e = findEffect(effect);
  if (!e) return nullptr;
  if (!name) {
    setError(CG_INVALID_PARAMETER_ERROR, "the name is NULL", e->context);
    return nullptr;
  }
  for (const auto& q : e->parameters->params)
    if (q->name == name) return toHandle(q.get());
  return nullptr;
}

CGparameter cgGetEffectParameterBySemantic(CGeffect effect, const char* semantic) {
  Guard g(apiMutex());
  Effect* e = findEffect(effect);
  if (!e) return nullptr;
  if (!semantic) {
    setError(CG_INVALID_PARAMETER_ERROR, "the semantic is NULL", e->context);
    return nullptr;
  }
  // Semantics are names without case (Cg 3.1: `ModelViewProjection` is `MODELVIEWPROJECTION`).
  auto same = [](std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i])))
        return false;
    return true;
  };
  if (!*semantic) return nullptr;
  for (Param* q : e->parameters->roots)
    if (same(q->semantic, semantic)) return toHandle(q);
  return nullptr;
}

CGeffect cgGetParameterEffect(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q && isEffectParameter(*q) ? toHandle(q->program->effect) : nullptr;
}

}  // extern "C"
