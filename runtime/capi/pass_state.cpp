// Pass state: a pass's state assignments, evaluated with the effect
// parameters' current values, as the RenderState cgVKDrawPass draws with
// (grammar/effect_states.def says per state whether it is mapped, ignored
// or refused; docs/effects.md, "The state table"), and cgSetPassState /
// cgResetPassState, which make a pass the context's current one.
#include <optional>
#include <string>
#include <vector>

#include "capi/state.h"
#include "effects/states.h"

namespace cgvk::capi {
namespace {

using Vulkan = effects::StateInfo::Vulkan;

// Enumerant spellings (the state table's canonical ones, any set) and what
// each means to the pipeline.
template <typename T>
struct Spelling {
  std::string_view name;
  T value;
};
constexpr Spelling<CompareOp> kCompare[] = {
    {"Never", CompareOp::Never},     {"Less", CompareOp::Less},          {"Equal", CompareOp::Equal},
    {"LEqual", CompareOp::LessEqual}, {"LessEqual", CompareOp::LessEqual}, {"Greater", CompareOp::Greater},
    {"NotEqual", CompareOp::NotEqual}, {"GEqual", CompareOp::GreaterEqual}, {"GreaterEqual", CompareOp::GreaterEqual},
    {"Always", CompareOp::Always}};
constexpr Spelling<BlendFactor> kFactors[] = {
    {"Zero", BlendFactor::Zero},
    {"One", BlendFactor::One},
    {"SrcColor", BlendFactor::SrcColor},
    {"OneMinusSrcColor", BlendFactor::OneMinusSrcColor},
    {"InvSrcColor", BlendFactor::OneMinusSrcColor},
    {"DestColor", BlendFactor::DstColor},
    {"OneMinusDestColor", BlendFactor::OneMinusDstColor},
    {"InvDestColor", BlendFactor::OneMinusDstColor},
    {"SrcAlpha", BlendFactor::SrcAlpha},
    {"OneMinusSrcAlpha", BlendFactor::OneMinusSrcAlpha},
    {"InvSrcAlpha", BlendFactor::OneMinusSrcAlpha},
    {"DstAlpha", BlendFactor::DstAlpha},
    {"OneMinusDstAlpha", BlendFactor::OneMinusDstAlpha},
    {"InvDestAlpha", BlendFactor::OneMinusDstAlpha},
    {"ConstantColor", BlendFactor::ConstantColor},
    {"BlendFactor", BlendFactor::ConstantColor},
    {"OneMinusConstantColor", BlendFactor::OneMinusConstantColor},
    {"InvBlendFactor", BlendFactor::OneMinusConstantColor},
    {"ConstantAlpha", BlendFactor::ConstantAlpha},
    {"OneMinusConstantAlpha", BlendFactor::OneMinusConstantAlpha},
    {"SrcAlphaSaturate", BlendFactor::SrcAlphaSaturate},
    {"SrcAlphaSat", BlendFactor::SrcAlphaSaturate}};
constexpr Spelling<BlendOp> kBlendOps[] = {
    {"FuncAdd", BlendOp::Add},   {"Add", BlendOp::Add}, {"FuncSubtract", BlendOp::Subtract},
    {"Subtract", BlendOp::Subtract}, {"FuncReverseSubtract", BlendOp::ReverseSubtract},
    {"ReverseSubtract", BlendOp::ReverseSubtract}, {"RevSubtract", BlendOp::ReverseSubtract},
    {"Min", BlendOp::Min},       {"Max", BlendOp::Max}};
constexpr Spelling<StencilOp> kStencilOps[] = {
    {"Keep", StencilOp::Keep},         {"Zero", StencilOp::Zero},       {"Replace", StencilOp::Replace},
    {"Incr", StencilOp::IncrementClamp}, {"IncrSat", StencilOp::IncrementClamp},
    {"Decr", StencilOp::DecrementClamp}, {"DecrSat", StencilOp::DecrementClamp}, {"Invert", StencilOp::Invert},
    {"IncrWrap", StencilOp::IncrementWrap}, {"DecrWrap", StencilOp::DecrementWrap}};
// Direct3D's D3DSTENCILOP numbers, which StencilFail, StencilZFail and
// StencilPass take (the table gives them no enumerants).
constexpr StencilOp kD3DStencilOps[] = {StencilOp::Keep,           StencilOp::Keep,          StencilOp::Zero,
                                        StencilOp::Replace,        StencilOp::IncrementClamp, StencilOp::DecrementClamp,
                                        StencilOp::Invert,         StencilOp::IncrementWrap, StencilOp::DecrementWrap};
constexpr Spelling<PolygonMode> kPolygonModes[] = {{"Fill", PolygonMode::Fill},      {"Solid", PolygonMode::Fill},
                                                   {"Line", PolygonMode::Line},      {"Wireframe", PolygonMode::Line},
                                                   {"Point", PolygonMode::Point}};

// The spelling of one value: its enumerant, or the one OpenGL numbers so.
std::string_view spellingOf(const effects::Scalar& s) {
  if (!s.enumerant.empty()) return s.enumerant;
  const char* name = glEnumerantName(s.number);
  return name ? name : "";
}

// The state being gathered: RenderState, and what OpenGL and Direct3D keep
// apart until the pass is done (which face CullFace culls and whether it
// is enabled; Direct3D's colour and alpha blend settings; which polygon
// modes are offset).
struct Gather {
  RenderState s;
  bool cullEnable = false;
  CullMode cullFace = CullMode::Back;
  std::optional<bool> d3dCullClockwise;  // CullMode CW (true) or CCW (false); None clears cullEnable
  bool separateAlpha = false;
  std::optional<BlendFactor> d3dSrc, d3dDst, d3dSrcAlpha, d3dDstAlpha;
  std::optional<BlendOp> d3dOp, d3dOpAlpha;
  bool offsetFill = false, offsetLine = false, offsetPoint = false, d3dBias = false;
  std::string why;  // a value the pipeline cannot take
};

template <typename T, size_t N>
bool lookup(const Spelling<T> (&table)[N], const effects::Scalar& v, T* out, Gather& g, std::string_view state) {
  const std::string_view name = spellingOf(v);
  for (const Spelling<T>& e : table)
    if (effects::equalsNoCase(e.name, name)) {
      *out = e.value;
      return true;
    }
  if (g.why.empty())
    g.why = std::string(state) + " = " + (name.empty() ? std::to_string(v.number) : std::string(name)) +
            ": not a value Vulkan's pipeline takes for it";
  return false;
}

// The faces a Front, Back or FrontAndBack value names.
std::vector<StencilFace*> faces(RenderState& s, const effects::Scalar& v) {
  const std::string_view f = spellingOf(v);
  if (f == "Front") return {&s.front};
  if (f == "Back") return {&s.back};
  return {&s.front, &s.back};
}

bool flag(const effects::Scalar& v) { return v.number != 0; }
uint32_t bits(const effects::Scalar& v) { return uint32_t(int64_t(v.number)) & 0xFFu; }

// One mapped state's value onto the gathered state.
void apply(std::string_view name, const std::vector<effects::Scalar>& v, Gather& g) {
  RenderState& s = g.s;
  const size_t n = v.size();
  auto both = [&](auto member, auto value) {
    s.front.*member = value;
    s.back.*member = value;
  };
  if (name == "DepthTestEnable" || name == "ZEnable") s.depthTest = flag(v[0]);
  else if (name == "DepthMask" || name == "ZWriteEnable") s.depthWrite = flag(v[0]);
  else if (name == "DepthFunc" || name == "ZFunc") lookup(kCompare, v[0], &s.depthCompare, g, name);
  else if (name == "StencilEnable" || name == "StencilTestEnable") s.stencilTest = flag(v[0]);
  else if (name == "StencilFunc") {
    CompareOp op{};
    if (lookup(kCompare, v[0], &op, g, name)) both(&StencilFace::compare, op);
    if (n > 1) both(&StencilFace::reference, bits(v[1]));
    if (n > 2) both(&StencilFace::compareMask, bits(v[2]));
  } else if (name == "StencilFuncSeparate") {
    CompareOp op{};
    if (!lookup(kCompare, v[1], &op, g, name)) return;
    for (StencilFace* f : faces(s, v[0])) f->compare = op, f->reference = bits(v[2]), f->compareMask = bits(v[3]);
  } else if (name == "StencilRef") both(&StencilFace::reference, bits(v[0]));
  else if (name == "StencilMask" || name == "StencilWriteMask") both(&StencilFace::writeMask, bits(v[0]));
  else if (name == "StencilMaskSeparate") {
    for (StencilFace* f : faces(s, v[0])) f->writeMask = bits(v[1]);
  } else if (name == "StencilOp" || name == "StencilOpSeparate") {
    const size_t first = name == "StencilOp" ? 0 : 1;
    StencilOp ops[3]{};
    for (size_t i = 0; i < 3; ++i)
      if (!lookup(kStencilOps, v[first + i], &ops[i], g, name)) return;
    std::vector<StencilFace*> list = first ? faces(s, v[0]) : std::vector<StencilFace*>{&s.front, &s.back};
    for (StencilFace* f : list) f->fail = ops[0], f->depthFail = ops[1], f->pass = ops[2];
  } else if (name == "StencilFail" || name == "StencilZFail" || name == "StencilPass") {
    const int k = int(v[0].number);
    if (k < 1 || k > 8) {
      g.why = std::string(name) + " = " + std::to_string(k) + ": Direct3D's stencil operations are 1 to 8";
      return;
    }
    auto member = name == "StencilFail" ? &StencilFace::fail : name == "StencilZFail" ? &StencilFace::depthFail
                                                                                        : &StencilFace::pass;
    both(member, kD3DStencilOps[k]);
  } else if (name == "BlendEnable" || name == "AlphaBlendEnable") s.blend = flag(v[0]);
  else if (name == "BlendFunc") {
    BlendFactor src{}, dst{};
    if (lookup(kFactors, v[0], &src, g, name) && lookup(kFactors, v[1], &dst, g, name))
      s.srcColor = s.srcAlpha = src, s.dstColor = s.dstAlpha = dst;
  } else if (name == "BlendFuncSeparate") {
    BlendFactor f[4]{};
    for (size_t i = 0; i < 4; ++i)
      if (!lookup(kFactors, v[i], &f[i], g, name)) return;
    s.srcColor = f[0], s.dstColor = f[1], s.srcAlpha = f[2], s.dstAlpha = f[3];
  } else if (name == "BlendEquation") {
    BlendOp op{};
    if (lookup(kBlendOps, v[0], &op, g, name)) s.colorOp = s.alphaOp = op;
  } else if (name == "BlendEquationSeparate") {
    lookup(kBlendOps, v[0], &s.colorOp, g, name);
    lookup(kBlendOps, v[1], &s.alphaOp, g, name);
  } else if (name == "BlendColor") {
    for (size_t i = 0; i < 4 && i < n; ++i) s.blendConstant[i] = float(v[i].number);
  } else if (name == "SrcBlend" || name == "DestBlend" || name == "SrcBlendAlpha" || name == "DestBlendAlpha") {
    BlendFactor f{};
    if (!lookup(kFactors, v[0], &f, g, name)) return;
    (name == "SrcBlend" ? g.d3dSrc : name == "DestBlend" ? g.d3dDst : name == "SrcBlendAlpha" ? g.d3dSrcAlpha
                                                                                              : g.d3dDstAlpha) = f;
  } else if (name == "BlendOp" || name == "BlendOpAlpha") {
    BlendOp op{};
    if (lookup(kBlendOps, v[0], &op, g, name)) (name == "BlendOp" ? g.d3dOp : g.d3dOpAlpha) = op;
  } else if (name == "SeparateAlphaBlendEnable") g.separateAlpha = flag(v[0]);
  else if (name == "ColorMask" || name == "ColorWriteEnable") {
    for (size_t i = 0; i < 4 && i < n; ++i) s.colorWrite[i] = flag(v[i]);
  } else if (name == "CullFaceEnable") g.cullEnable = flag(v[0]);
  else if (name == "CullFace") {
    const std::string_view f = spellingOf(v[0]);
    g.cullFace = f == "Front" ? CullMode::Front : f == "Back" ? CullMode::Back : CullMode::FrontAndBack;
  } else if (name == "CullMode") {
    const std::string_view m = spellingOf(v[0]);
    if (m == "CW" || m == "CCW") g.d3dCullClockwise = m == "CW";
    else if (m == "None") g.d3dCullClockwise.reset(), g.cullEnable = false;
    else g.cullEnable = true, g.cullFace = m == "Front" ? CullMode::Front : m == "Back" ? CullMode::Back
                                                                                          : CullMode::FrontAndBack;
  } else if (name == "FrontFace") s.frontFace = spellingOf(v[0]) == "CW" ? FrontFace::Clockwise
                                                                         : FrontFace::CounterClockwise;
  else if (name == "FillMode") lookup(kPolygonModes, v[0], &s.polygon, g, name);
  else if (name == "PolygonMode") lookup(kPolygonModes, v[n - 1], &s.polygon, g, name);
  else if (name == "LineWidth") s.lineWidth = float(v[0].number);
  else if (name == "PolygonOffset") s.depthBiasSlope = float(v[0].number), s.depthBiasConstant = float(v[1].number);
  else if (name == "PolygonOffsetFillEnable") g.offsetFill = flag(v[0]);
  else if (name == "PolygonOffsetLineEnable") g.offsetLine = flag(v[0]);
  else if (name == "PolygonOffsetPointEnable") g.offsetPoint = flag(v[0]);
  else if (name == "DepthBias") s.depthBiasConstant = float(v[0].number), g.d3dBias = true;
  else if (name == "SlopScaleDepthBias") s.depthBiasSlope = float(v[0].number), g.d3dBias = true;
}

// What OpenGL and Direct3D decide once every state is known.
void finish(Gather& g) {
  RenderState& s = g.s;
  if (g.d3dCullClockwise) {
    // Cull the faces of that winding as the picture shows them.
    const bool frontIsClockwise = s.frontFace == FrontFace::Clockwise;
    s.cull = *g.d3dCullClockwise == frontIsClockwise ? CullMode::Front : CullMode::Back;
  } else {
    s.cull = g.cullEnable ? g.cullFace : CullMode::None;
  }
  if (g.d3dSrc) s.srcColor = *g.d3dSrc;
  if (g.d3dDst) s.dstColor = *g.d3dDst;
  if (g.d3dOp) s.colorOp = *g.d3dOp;
  if (g.d3dSrc || g.d3dDst || g.d3dOp) {
    s.srcAlpha = g.separateAlpha && g.d3dSrcAlpha ? *g.d3dSrcAlpha : s.srcColor;
    s.dstAlpha = g.separateAlpha && g.d3dDstAlpha ? *g.d3dDstAlpha : s.dstColor;
    s.alphaOp = g.separateAlpha && g.d3dOpAlpha ? *g.d3dOpAlpha : s.colorOp;
  }
  const bool offset = s.polygon == PolygonMode::Fill    ? g.offsetFill
                      : s.polygon == PolygonMode::Line ? g.offsetLine
                                                       : g.offsetPoint;
  s.depthBias = offset || (g.d3dBias && (s.depthBiasConstant != 0 || s.depthBiasSlope != 0));
}

// Whether a Refused state's value is its accepted one (OpenGL's initial).
bool accepted(const effects::StateInfo& info, const effects::Value& v) {
  const std::string_view ok = info.accepted;
  if (ok.empty() || v.scalars.size() != 1) return false;
  if (ok == "false") return v.scalars[0].number == 0 && v.scalars[0].enumerant.empty();
  return effects::equalsNoCase(spellingOf(v.scalars[0]), ok);
}

std::string where(const StateAssignment& s) {
  const effects::Place& p = s.read->place;
  const std::string& pass = s.pass->pass().name;
  return p.file + "(" + std::to_string(p.line) + "): pass " + (pass.empty() ? std::string("(unnamed)") : pass) +
         ": " + s.state->name;
}

}  // namespace

bool passRenderState(Pass& pass, const RenderState& base, RenderState* state, std::string* why) {
  Gather g;
  g.s = base;
  g.cullEnable = base.cull != CullMode::None;
  if (g.cullEnable) g.cullFace = base.cull;
  for (StateAssignment* s : pass.states) {
    const effects::StateInfo* info = s->state->info;
    if (!info || info->vulkan != Vulkan::Mapped) continue;
    const effects::Value v = currentStateValue(*s);
    if (v.scalars.size() < info->minValues) continue;  // an assignment the reader kept without a value
    apply(info->name, v.scalars, g);
    // A blend equation OpenGL gives logic ops through: Vulkan has none here.
    if (g.why.empty() && (std::string_view(info->name) == "BlendEquation") &&
        spellingOf(v.scalars[0]) == "LogicOp")
      g.why = "BlendEquation = LogicOp: the device is not made with the logicOp feature";
    if (!g.why.empty()) {
      *why = where(*s) + ": " + g.why;
      return false;
    }
  }
  finish(g);
  *state = g.s;
  return true;
}

std::vector<std::string> refusedStates(Pass& pass) {
  std::vector<std::string> lines;
  for (StateAssignment* s : pass.states) {
    const effects::StateInfo* info = s->state->info;
    if (!info || info->vulkan != Vulkan::Refused) continue;
    if (accepted(*info, currentStateValue(*s))) continue;
    lines.push_back(where(*s) + ": " + info->how);
  }
  RenderState state;
  std::string why;
  if (!passRenderState(pass, RenderState::openGL(), &state, &why)) lines.push_back(why);
  return lines;
}

}  // namespace cgvk::capi

using namespace cgvk;
using namespace cgvk::capi;

extern "C" {

void cgSetPassState(CGpass handle) {
  Guard g(apiMutex());
  Pass* pass = findPass(handle);
  if (!pass) return;
  Technique& t = *pass->technique;
  Context* ctx = t.effect->context;
  if (!t.validated && !cgValidateTechnique(reinterpret_cast<CGtechnique>(t.handle))) {
    setError(CG_INVALID_TECHNIQUE_ERROR,
             "technique " + t.technique().name + " does not validate (cgGetLastListing says why)", ctx);
    return;
  }
  RenderState state;
  std::string why;
  if (!passRenderState(*pass, ctx->passBase, &state, &why)) {
    // An effect parameter changed since validation to a value the pipeline cannot take.
    setError(CG_INVALID_TECHNIQUE_ERROR, why, ctx);
    return;
  }
  ctx->currentPass = pass;
  ctx->passState = state;
  // The effect's samplers take their sampler_state blocks, as OpenGL's
  // runtime sets the sampler states of the textures a pass binds.
  for (const auto& [name, list] : t.effect->samplerStates)
    if (!list.empty() && list.front()->sampler) cgSetSamplerState(toHandle(list.front()->sampler));
}

void cgResetPassState(CGpass handle) {
  Guard g(apiMutex());
  Pass* pass = findPass(handle);
  if (!pass) return;
  Technique& t = *pass->technique;
  if (!t.validated) {
    setError(CG_INVALID_TECHNIQUE_ERROR, "technique " + t.technique().name + " has not been validated",
             t.effect->context);
    return;
  }
  Context* ctx = t.effect->context;
  if (ctx->currentPass != pass) return;
  ctx->currentPass = nullptr;
  ctx->passState = ctx->passBase;
}

void cgVKSetPassDepthTest(CGcontext context, CGbool enable) {
  Guard g(apiMutex());
  if (Context* c = findContext(context)) c->passBase.depthTest = enable != CG_FALSE;
}

}  // extern "C"
