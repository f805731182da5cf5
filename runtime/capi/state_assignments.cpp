// State assignments: a pass's `State = value;` lines and a sampler's
// `sampler_state` lines as CGstateassignment handles, the states they assign
// as CGstate handles of the context, and their values evaluated with the
// effect parameters' current values (effects::evaluate), so a state written
// with a parameter follows it.
#include <cmath>
#include <optional>

#include "capi/state.h"
#include "effects/states.h"

namespace cgvk::capi {
namespace {

using StateKind = effects::StateInfo::Kind;

StateAssignment* findAssignment(CGstateassignment handle) {
  auto* s = static_cast<StateAssignment*>(peek(reinterpret_cast<uintptr_t>(handle), Kind::StateAssignment));
  if (!s)
    setError(CG_INVALID_STATE_ASSIGNMENT_HANDLE_ERROR,
             handle ? "the state assignment's effect was destroyed, or the handle was never made"
                    : "the state assignment is NULL");
  return s;
}

State* findState(CGstate handle) {
  auto* s = static_cast<State*>(peek(reinterpret_cast<uintptr_t>(handle), Kind::State));
  if (!s) setError(CG_INVALID_STATE_HANDLE_ERROR, handle ? "the state was never made" : "the state is NULL");
  return s;
}

// The context's state of that name and kind (pass or sampler), made at first use.
State* stateOf(Context& ctx, const effects::StateAssignment& read, bool sampler) {
  const effects::StateInfo* info = read.known ? effects::findState(read.state, sampler) : nullptr;
  for (const auto& s : ctx.states)
    if (s->sampler == sampler && s->info == info && (info || s->name == read.state)) return s.get();
  auto s = std::make_unique<State>();
  s->context = &ctx;
  s->name = info ? info->name : read.state;
  s->info = info;
  s->sampler = sampler;
  s->handle = registerObject(Kind::State, s.get());
  ctx.states.push_back(std::move(s));
  return ctx.states.back().get();
}

// The effect parameters' current values as the evaluator reads them; a
// parameter the API does not offer (a string, a texture) keeps its default.
struct CurrentValues {
  explicit CurrentValues(Effect& e) : effect(e) {}
  const effects::Value* operator()(std::string_view name) {
    auto it = cache.find(std::string(name));
    if (it != cache.end()) return &it->second;
    const Program& block = *effect.parameters;
    const Reflection& r = block.reflection();
    for (size_t i = 0; i < r.uniforms.size(); ++i) {
      if (r.uniforms[i].path != name || r.uniforms[i].arraySize) continue;
      const ValueType& t = r.uniforms[i].type;
      effects::Value v;
      v.type = t.scalar == ScalarKind::Bool                              ? effects::Value::Type::Bool
               : t.scalar == ScalarKind::Int || t.scalar == ScalarKind::UInt ? effects::Value::Type::Int
                                                                        : effects::Value::Type::Float;
      v.rows = uint8_t(t.rows);
      v.columns = uint8_t(t.columns);
      for (double d : block.values[i]) v.scalars.push_back({d, {}});
      return &cache.emplace(std::string(name), std::move(v)).first->second;
    }
    const effects::Parameter* p = effect.read.effect.parameter(name);
    return p ? &p->value : nullptr;
  }
  Effect& effect;
  std::map<std::string, effects::Value> cache;
};

// The assignment's value now; its value at read time where it no longer
// evaluates.
effects::Value currentValue(StateAssignment& s) {
  CurrentValues current(*s.effect);
  effects::Evaluation v = effects::evaluate(s.read->expression, s.state->info, std::ref(current));
  return v.error.empty() ? v.value : s.read->value;
}

// The numbers NVIDIA's OpenGL states give their enumerants: OpenGL's own
// (the OpenGL 4.6 specification's token values). A spelling OpenGL has no
// token for (Direct3D's InvSrcAlpha, Point, Wrap, None, ...) has none here.
struct GlEnumerant {
  std::string_view name;
  int value;
};
constexpr GlEnumerant kGlEnumerants[] = {
    {"Never", 0x0200}, {"Less", 0x0201}, {"Equal", 0x0202}, {"LEqual", 0x0203}, {"LessEqual", 0x0203},
    {"Greater", 0x0204}, {"NotEqual", 0x0205}, {"GEqual", 0x0206}, {"GreaterEqual", 0x0206}, {"Always", 0x0207},
    {"Zero", 0}, {"One", 1}, {"SrcColor", 0x0300}, {"OneMinusSrcColor", 0x0301}, {"SrcAlpha", 0x0302},
    {"OneMinusSrcAlpha", 0x0303}, {"DstAlpha", 0x0304}, {"OneMinusDstAlpha", 0x0305}, {"DestColor", 0x0306},
    {"OneMinusDestColor", 0x0307}, {"SrcAlphaSaturate", 0x0308}, {"ConstantColor", 0x8001},
    {"OneMinusConstantColor", 0x8002}, {"ConstantAlpha", 0x8003}, {"OneMinusConstantAlpha", 0x8004},
    {"FuncAdd", 0x8006}, {"Min", 0x8007}, {"Max", 0x8008}, {"FuncSubtract", 0x800A},
    {"FuncReverseSubtract", 0x800B}, {"Front", 0x0404}, {"Back", 0x0405}, {"FrontAndBack", 0x0408},
    {"CW", 0x0900}, {"CCW", 0x0901}, {"Nearest", 0x2600}, {"Linear", 0x2601}, {"NearestMipMapNearest", 0x2700},
    {"LinearMipMapNearest", 0x2701}, {"NearestMipMapLinear", 0x2702}, {"LinearMipMapLinear", 0x2703},
    {"Clamp", 0x2900}, {"Repeat", 0x2901}, {"ClampToBorder", 0x812D}, {"ClampToEdge", 0x812F},
    {"MirroredRepeat", 0x8370}, {"Keep", 0x1E00}, {"Replace", 0x1E01}, {"Incr", 0x1E02}, {"Decr", 0x1E03},
    {"Invert", 0x150A}, {"IncrWrap", 0x8507}, {"DecrWrap", 0x8508}, {"Flat", 0x1D00}, {"Smooth", 0x1D01},
    {"Line", 0x1B01}, {"Fill", 0x1B02},
};

}  // namespace

effects::Value currentStateValue(StateAssignment& s) { return currentValue(s); }

const char* glEnumerantName(double number) {
  for (const GlEnumerant& g : kGlEnumerants)
    if (g.value == number) return g.name.data();
  return nullptr;
}

namespace {

double numberOf(const effects::Scalar& s) {
  if (s.enumerant.empty()) return s.number;
  for (const GlEnumerant& g : kGlEnumerants)
    if (g.name == s.enumerant) return g.value;
  return s.number;
}

template <typename T>
const T* values(CGstateassignment handle, int* nvalues, StateKind kind, std::vector<T> StateAssignment::*cache,
                T (*convert)(double)) {
  Guard g(apiMutex());
  StateAssignment* s = findAssignment(handle);
  if (nvalues) *nvalues = 0;
  if (!s) return nullptr;
  if (!nvalues) {
    setError(CG_INVALID_PARAMETER_ERROR, "nvalues is NULL", s->effect->context);
    return nullptr;
  }
  if (!s->state->info || s->state->info->kind != kind) {
    setError(CG_STATE_ASSIGNMENT_TYPE_MISMATCH_ERROR,
             "the state " + s->state->name + " is of type " +
                 (s->state->info ? effects::stateTypeName(*s->state->info) : std::string("unknown")),
             s->effect->context);
    return nullptr;
  }
  std::vector<T>& out = s->*cache;
  out.clear();
  for (const effects::Scalar& x : currentValue(*s).scalars) out.push_back(convert(numberOf(x)));
  *nvalues = static_cast<int>(out.size());
  return out.empty() ? nullptr : out.data();
}

float toFloat(double d) { return static_cast<float>(d); }
int toInt(double d) { return static_cast<int>(std::trunc(d)); }
CGbool toBool(double d) { return d != 0 ? CG_TRUE : CG_FALSE; }

std::vector<StateAssignment*> makeAssignments(Effect& e, Pass* pass, Param* sampler,
                                              const std::vector<effects::StateAssignment>& list) {
  std::vector<StateAssignment*> made;
  for (const effects::StateAssignment& read : list) {
    auto s = std::make_unique<StateAssignment>();
    s->effect = &e;
    s->pass = pass;
    s->sampler = sampler;
    s->read = &read;
    s->state = stateOf(*e.context, read, sampler != nullptr);
    s->handle = registerObject(Kind::StateAssignment, s.get());
    made.push_back(s.get());
    e.stateAssignments.push_back(std::move(s));
  }
  return made;
}

// The state assignments of a sampler parameter: an effect sampler's, or none.
const std::vector<StateAssignment*>* samplerAssignments(const Param& q) {
  if (!isEffectParameter(q) || q.parent) return nullptr;
  const auto& map = q.program->effect->samplerStates;
  auto it = map.find(q.name);
  return it == map.end() ? nullptr : &it->second;
}

CGstateassignment named(const std::vector<StateAssignment*>* list, const char* name, Context* ctx) {
  if (!name) {
    setError(CG_INVALID_PARAMETER_ERROR, "the name is NULL", ctx);
    return nullptr;
  }
  if (list)
    for (StateAssignment* s : *list)
      if (effects::equalsNoCase(s->state->name, name)) return toHandle(s);
  return nullptr;
}

CGtype stateType(const State& s) {
  if (!s.info) return CG_UNKNOWN_TYPE;
  switch (s.info->kind) {
    case StateKind::Sampler: return CG_SAMPLER;
    case StateKind::Texture: return CG_TEXTURE;
    case StateKind::Program: return CG_PROGRAM_TYPE;
    default: return typeFromString(effects::stateTypeName(*s.info).c_str());
  }
}

// What a Vulkan sampler takes of a sampler's states: MinFilter's filter and
// mipmaps, MagFilter's filter, MipFilter's mipmaps, the wrap of each axis
// (WrapS/AddressU, WrapT/AddressV, WrapR/AddressW), and BorderColor where it
// is one of Vulkan's fixed borders. Enumerants are the table's canonical
// spellings; those Vulkan has no mode for (MirrorClamp, MirrorOnce) leave the
// axis as it was.
void applySamplerState(const effects::StateInfo& info, const effects::Value& v, Sampling* s) {
  if (v.scalars.empty()) return;
  if (std::string_view(info.name) == "BorderColor") {
    // Vulkan's fixed borders; any other colour reads transparent black.
    auto is = [&](double r, double g, double b, double a) {
      return v.scalars.size() == 4 && v.scalars[0].number == r && v.scalars[1].number == g &&
             v.scalars[2].number == b && v.scalars[3].number == a;
    };
    s->border = is(0, 0, 0, 1) ? Border::OpaqueBlack : is(1, 1, 1, 1) ? Border::OpaqueWhite : Border::TransparentBlack;
    return;
  }
  const std::string& e = v.scalars[0].enumerant;
  std::string_view name = info.name;
  if (name == "MinFilter") {
    s->filter = e.rfind("Nearest", 0) == 0 || e == "Point" ? Filter::Nearest : Filter::Linear;
    s->mipmaps = e.find("MipMap") != std::string::npos;
  } else if (name == "MipFilter") {
    s->mipmaps = !e.empty() && e != "None";
  } else if (name == "MagFilter") {
    s->magnify = e == "Nearest" || e == "Point" ? Filter::Nearest : Filter::Linear;
  } else if (name == "WrapS" || name == "AddressU" || name == "WrapT" || name == "AddressV" || name == "WrapR" ||
             name == "AddressW") {
    std::optional<Wrap> w;
    if (e == "Repeat" || e == "Wrap") w = Wrap::Repeat;
    else if (e == "Clamp" || e == "ClampToEdge") w = Wrap::ClampToEdge;
    else if (e == "ClampToBorder" || e == "Border") w = Wrap::ClampToBorder;
    else if (e == "MirroredRepeat" || e == "Mirror") w = Wrap::MirroredRepeat;
    if (!w) return;
    if (name == "WrapS" || name == "AddressU") s->wrap = *w;
    else if (name == "WrapT" || name == "AddressV") s->wrapV = w;
    else s->wrapW = w;
  }
}

}  // namespace

void buildStateAssignments(Effect& e) {
  for (const auto& t : e.techniques)
    for (const auto& p : t->passes) p->states = makeAssignments(e, p.get(), nullptr, p->pass().states);
  for (const effects::Parameter& p : e.read.effect.parameters) {
    if (p.samplerStates.empty()) continue;
    Param* sampler = nullptr;
    for (Param* root : e.parameters->roots)
      if (root->name == p.name && root->role == Param::Role::Sampler) sampler = root;
    if (sampler) e.samplerStates[p.name] = makeAssignments(e, nullptr, sampler, p.samplerStates);
  }
  for (const auto& t : e.techniques)
    for (const auto& p : t->passes)
      for (StateAssignment* s : p->states) s->siblings = &p->states;
  for (auto& [name, list] : e.samplerStates)
    for (StateAssignment* s : list) s->siblings = &list;
}

void dropStateAssignments(Effect& e) {
  for (const auto& s : e.stateAssignments) unregisterObject(s->handle);
  e.stateAssignments.clear();
  e.samplerStates.clear();
}

void dropStates(Context& ctx) {
  for (const auto& s : ctx.states) unregisterObject(s->handle);
  ctx.states.clear();
}

}  // namespace cgvk::capi

using namespace cgvk;
using namespace cgvk::capi;

extern "C" {

CGstateassignment cgGetFirstStateAssignment(CGpass pass) {
  Guard g(apiMutex());
  Pass* p = findPass(pass);
  return p && !p->states.empty() ? toHandle(p->states.front()) : nullptr;
}

CGstateassignment cgGetNamedStateAssignment(CGpass pass, const char* name) {
  Guard g(apiMutex());
  Pass* p = findPass(pass);
  return p ? named(&p->states, name, p->technique->effect->context) : nullptr;
}

CGstateassignment cgGetNextStateAssignment(CGstateassignment sa) {
  Guard g(apiMutex());
  StateAssignment* s = findAssignment(sa);
  if (!s) return nullptr;
  const std::vector<StateAssignment*>& list = *s->siblings;
  for (size_t i = 0; i + 1 < list.size(); ++i)
    if (list[i] == s) return toHandle(list[i + 1]);
  return nullptr;
}

CGbool cgIsStateAssignment(CGstateassignment sa) {
  Guard g(apiMutex());
  return peek(reinterpret_cast<uintptr_t>(sa), Kind::StateAssignment) ? CG_TRUE : CG_FALSE;
}

CGpass cgGetStateAssignmentPass(CGstateassignment sa) {
  Guard g(apiMutex());
  StateAssignment* s = findAssignment(sa);
  return s ? toHandle(s->pass) : nullptr;
}

CGparameter cgGetSamplerStateAssignmentParameter(CGstateassignment sa) {
  Guard g(apiMutex());
  StateAssignment* s = findAssignment(sa);
  return s ? toHandle(s->sampler) : nullptr;
}

CGstate cgGetStateAssignmentState(CGstateassignment sa) {
  Guard g(apiMutex());
  StateAssignment* s = findAssignment(sa);
  return s && !s->sampler ? toHandle(s->state) : nullptr;
}

CGstate cgGetSamplerStateAssignmentState(CGstateassignment sa) {
  Guard g(apiMutex());
  StateAssignment* s = findAssignment(sa);
  return s && s->sampler ? toHandle(s->state) : nullptr;
}

int cgGetStateAssignmentIndex(CGstateassignment sa) {
  Guard g(apiMutex());
  StateAssignment* s = findAssignment(sa);
  if (!s || !s->read->index) return 0;
  CurrentValues current(*s->effect);
  effects::Evaluation v = effects::evaluate(*s->read->index, nullptr, std::ref(current));
  return v.error.empty() && !v.value.scalars.empty() ? static_cast<int>(v.value.scalars[0].number) : 0;
}

const float* cgGetFloatStateAssignmentValues(CGstateassignment sa, int* nvalues) {
  return values(sa, nvalues, StateKind::Float, &StateAssignment::floats, toFloat);
}

const int* cgGetIntStateAssignmentValues(CGstateassignment sa, int* nvalues) {
  return values(sa, nvalues, StateKind::Int, &StateAssignment::ints, toInt);
}

const CGbool* cgGetBoolStateAssignmentValues(CGstateassignment sa, int* nvalues) {
  return values(sa, nvalues, StateKind::Bool, &StateAssignment::bools, toBool);
}

// No standard state holds a string; an application's state written with one does.
const char* cgGetStringStateAssignmentValue(CGstateassignment sa) {
  Guard g(apiMutex());
  StateAssignment* s = findAssignment(sa);
  if (!s) return nullptr;
  if (s->read->value.type != effects::Value::Type::String) {
    setError(CG_STATE_ASSIGNMENT_TYPE_MISMATCH_ERROR, "the state " + s->state->name + " holds no string",
             s->effect->context);
    return nullptr;
  }
  return s->read->value.text.c_str();
}

CGprogram cgGetProgramStateAssignmentValue(CGstateassignment sa) {
  Guard g(apiMutex());
  StateAssignment* s = findAssignment(sa);
  if (!s) return nullptr;
  if (!s->state->info || s->state->info->kind != StateKind::Program) {
    setError(CG_STATE_ASSIGNMENT_TYPE_MISMATCH_ERROR, "the state " + s->state->name + " is no program state",
             s->effect->context);
    return nullptr;
  }
  if (s->read->program < 0) return nullptr;  // `VertexProgram = NULL;`
  return toHandle(effectProgram(*s->effect, static_cast<size_t>(s->read->program)));
}

CGparameter cgGetSamplerStateAssignmentValue(CGstateassignment sa) {
  Guard g(apiMutex());
  StateAssignment* s = findAssignment(sa);
  if (!s) return nullptr;
  if (!s->state->info || s->state->info->kind != StateKind::Sampler) {
    setError(CG_STATE_ASSIGNMENT_TYPE_MISMATCH_ERROR, "the state " + s->state->name + " is no sampler state",
             s->effect->context);
    return nullptr;
  }
  for (Param* root : s->effect->parameters->roots)
    if (root->name == s->read->value.text && root->role == Param::Role::Sampler) return toHandle(root);
  return nullptr;
}

// `Texture = <decalTexture>;` names a texture global, which the API does not
// offer as a parameter: NULL, without an error, for a texture state.
CGparameter cgGetTextureStateAssignmentValue(CGstateassignment sa) {
  Guard g(apiMutex());
  StateAssignment* s = findAssignment(sa);
  if (!s) return nullptr;
  if (!s->state->info || s->state->info->kind != StateKind::Texture)
    setError(CG_STATE_ASSIGNMENT_TYPE_MISMATCH_ERROR, "the state " + s->state->name + " is no texture state",
             s->effect->context);
  return nullptr;
}

CGbool cgIsState(CGstate state) {
  Guard g(apiMutex());
  return peek(reinterpret_cast<uintptr_t>(state), Kind::State) ? CG_TRUE : CG_FALSE;
}

const char* cgGetStateName(CGstate state) {
  Guard g(apiMutex());
  State* s = findState(state);
  return s ? s->name.c_str() : nullptr;
}

CGtype cgGetStateType(CGstate state) {
  Guard g(apiMutex());
  State* s = findState(state);
  return s ? stateType(*s) : CG_UNKNOWN_TYPE;
}

CGcontext cgGetStateContext(CGstate state) {
  Guard g(apiMutex());
  State* s = findState(state);
  return s ? toHandle(s->context) : nullptr;
}

CGstateassignment cgGetFirstSamplerStateAssignment(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return nullptr;
  const std::vector<StateAssignment*>* list = samplerAssignments(*q);
  return list && !list->empty() ? toHandle(list->front()) : nullptr;
}

void cgSetSamplerState(CGparameter param) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  if (!q) return;
  if (q->role != Param::Role::Sampler || q->shape != Param::Shape::Leaf) {
    setError(CG_INVALID_PARAMETER_TYPE_ERROR, q->name + " is not a sampler", q->program->context);
    return;
  }
  const std::vector<StateAssignment*>* list = samplerAssignments(*q);
  if (!list) return;
  TextureData& t = q->program->textures[size_t(q->sampler)];
  for (StateAssignment* s : *list)
    if (s->state->info) applySamplerState(*s->state->info, currentValue(*s), &t.sampling);
  if (t.stamp) t.stamp = nextStamp();  // the pictures go again, with the new state
  shareEffectValue(*q);
}

CGstateassignment cgGetNamedSamplerStateAssignment(CGparameter param, const char* name) {
  Guard g(apiMutex());
  Param* q = findParam(param);
  return q ? named(samplerAssignments(*q), name, q->program->context) : nullptr;
}

}  // extern "C"
