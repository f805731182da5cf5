// Effects: cgCreateEffect reads a .cgfx file with the effect reader
// (compiler/effects), techniques and passes are handles over what it read,
// and each compile statement becomes a program of the ordinary program API
// when first needed.
#include <algorithm>
#include <fstream>
#include <sstream>

#include "capi/state.h"

namespace cgvk::capi {

const effects::Technique& Technique::technique() const { return effect->read.effect.techniques[index]; }
const effects::Pass& Pass::pass() const { return technique->technique().passes[index]; }

namespace {

// cgvk's profile of each effect domain (effects::Domain order); the
// tessellation domains have none (the reader marks them refused).
constexpr CGprofile kDomainProfiles[] = {CG_PROFILE_SPIRVV, CG_PROFILE_SPIRVF, CG_PROFILE_SPIRVG};

CGeffect createEffect(Context* ctx, const std::string& source, const std::string& fileName, const char** args) {
  // The args are cgc's; their -D and -I reach the reader's preprocessing.
  std::vector<std::string> argv;
  for (const char** a = args; a && *a; ++a) argv.emplace_back(*a);
  argv.insert(argv.end(), {"-profile", "spirvv", fileName});
  std::string why;
  std::optional<cgc::Options> options = cgc::parseCommandLine(argv, &why);
  cgc::Target target;
  if (options && cgc::resolveTarget(*options, &target, &why) != cgc::TargetError::None) options.reset();
  if (!options) {
    ctx->lastListing = "args: " + why + "\n";
    ctx->haveListing = true;
    setError(CG_COMPILER_ERROR, "args: " + why, ctx);
    return nullptr;
  }
  effects::EffectResult read = effects::readEffect(source, fileName, cgc::compileOptions(*options, target));
  ctx->lastListing = renderDiagnostics(read.diagnostics, DiagnosticFormat::Cgc);
  ctx->haveListing = true;
  if (!read.ok()) {
    std::string first = "the effect does not read";
    for (const Diagnostic& d : read.diagnostics)
      if (d.severity == Severity::Error) {
        first = d.code + ": " + d.message;
        break;
      }
    setError(CG_COMPILER_ERROR, first, ctx);
    return nullptr;
  }
  auto e = std::make_unique<Effect>();
  e->context = ctx;
  e->fileName = fileName;
  e->read = std::move(read);
  e->programs.assign(e->read.effect.programs.size(), nullptr);
  e->handle = registerObject(Kind::Effect, e.get());
  buildEffectParams(*e);
  for (size_t t = 0; t < e->read.effect.techniques.size(); ++t) {
    auto tech = std::make_unique<Technique>();
    tech->effect = e.get();
    tech->index = t;
    tech->handle = registerObject(Kind::Technique, tech.get());
    for (size_t p = 0; p < e->read.effect.techniques[t].passes.size(); ++p) {
      auto pass = std::make_unique<Pass>();
      pass->technique = tech.get();
      pass->index = p;
      pass->handle = registerObject(Kind::Pass, pass.get());
      tech->passes.push_back(std::move(pass));
    }
    e->techniques.push_back(std::move(tech));
  }
  buildAnnotations(*e);
  buildStateAssignments(*e);
  ctx->effects.push_back(std::move(e));
  return toHandle(ctx->effects.back().get());
}

// The program of compile statement `k`, made and compiled at its first use;
// nullptr (with the reason recorded) where cgvk cannot make one.
}  // namespace

Program* effectProgram(Effect& e, size_t k) {
  if (e.programs[k]) return e.programs[k];
  const effects::CompileStatement& cs = e.read.effect.programs[k];
  if (!cs.refused.empty() || static_cast<size_t>(cs.domain) >= std::size(kDomainProfiles)) {
    std::string why = "the " + cs.profile + " program '" + cs.entry + "': " +
                      (cs.refused.empty() ? std::string("no cgvk profile for its domain") : cs.refused);
    e.context->lastListing = why + "\n";
    e.context->haveListing = true;
    setError(CG_COMPILER_ERROR, why, e.context);
    return nullptr;
  }
  effects::ProgramSource ps;
  std::string why;
  if (!effects::programSource(e.read, k, &ps, &why)) {
    e.context->lastListing = why + "\n";
    e.context->haveListing = true;
    setError(CG_COMPILER_ERROR, why, e.context);
    return nullptr;
  }
  auto p = std::make_unique<Program>();
  p->context = e.context;
  p->effect = &e;
  p->source = std::move(ps.text);
  p->fileName = e.fileName;
  p->profile = kDomainProfiles[static_cast<size_t>(cs.domain)];
  p->profileName = ps.profile;
  p->entry = ps.entry;
  p->handle = registerObject(Kind::Program, p.get());
  Program* raw = p.get();
  e.context->programs.push_back(std::move(p));
  e.programs[k] = raw;
  // A failure is kept: the program stays, uncompiled.
  if (compileProgram(*raw)) shareEffectValues(e, *raw);
  return raw;
}

int passStatement(const Pass& pass, effects::Domain domain) {
  const effects::Effect& fx = pass.technique->effect->read.effect;
  for (const effects::StateAssignment& s : pass.pass().states)
    if (s.program >= 0 && fx.programs[static_cast<size_t>(s.program)].domain == domain) return s.program;
  return -1;
}

namespace {

template <class T>
T* nextOf(const std::vector<std::unique_ptr<T>>& list, const T* current) {
  for (size_t i = 0; i + 1 < list.size(); ++i)
    if (list[i].get() == current) return list[i + 1].get();
  return nullptr;
}

bool readFile(const char* name, std::string* text) {
  std::ifstream in(name, std::ios::binary);
  std::ostringstream s;
  if (in) s << in.rdbuf();
  *text = s.str();
  return static_cast<bool>(in);
}

}  // namespace

void destroyEffect(Effect* e) {
  if (e->context->currentPass && e->context->currentPass->technique->effect == e) {
    e->context->currentPass = nullptr;
    e->context->passState = e->context->passBase;
  }
  for (Program* p : e->programs)
    if (p) destroyProgram(p);
  for (const auto& t : e->techniques) {
    for (const auto& p : t->passes) unregisterObject(p->handle);
    unregisterObject(t->handle);
  }
  dropStateAssignments(*e);
  dropAnnotations(*e);
  dropEffectParams(*e);
  unregisterObject(e->handle);
  auto& list = e->context->effects;
  list.erase(std::remove_if(list.begin(), list.end(), [&](const auto& x) { return x.get() == e; }), list.end());
}

}  // namespace cgvk::capi

using namespace cgvk;
using namespace cgvk::capi;

extern "C" {

CGeffect cgCreateEffect(CGcontext context, const char* code, const char** args) {
  Guard g(apiMutex());
  Context* ctx = findContext(context);
  if (!ctx) return nullptr;
  if (!code) {
    setError(CG_INVALID_PARAMETER_ERROR, "the effect text is NULL", ctx);
    return nullptr;
  }
  return createEffect(ctx, code, "effect.cgfx", args);
}

CGeffect cgCreateEffectFromFile(CGcontext context, const char* filename, const char** args) {
  Guard g(apiMutex());
  Context* ctx = findContext(context);
  if (!ctx) return nullptr;
  if (!filename) {
    setError(CG_INVALID_PARAMETER_ERROR, "the file name is NULL", ctx);
    return nullptr;
  }
  std::string text;
  if (!readFile(filename, &text)) {
    setError(CG_FILE_READ_ERROR, std::string("cannot read '") + filename + "'", ctx);
    return nullptr;
  }
  return createEffect(ctx, text, filename, args);
}

void cgDestroyEffect(CGeffect effect) {
  Guard g(apiMutex());
  if (Effect* e = findEffect(effect)) destroyEffect(e);
}

CGcontext cgGetEffectContext(CGeffect effect) {
  Guard g(apiMutex());
  Effect* e = findEffect(effect);
  return e ? toHandle(e->context) : nullptr;
}

CGbool cgIsEffect(CGeffect effect) {
  Guard g(apiMutex());
  return peek(reinterpret_cast<uintptr_t>(effect), Kind::Effect) ? CG_TRUE : CG_FALSE;
}

CGeffect cgGetFirstEffect(CGcontext context) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  return c && !c->effects.empty() ? toHandle(c->effects.front().get()) : nullptr;
}

CGeffect cgGetNextEffect(CGeffect effect) {
  Guard g(apiMutex());
  Effect* e = findEffect(effect);
  return e ? toHandle(nextOf(e->context->effects, e)) : nullptr;
}

CGtechnique cgGetFirstTechnique(CGeffect effect) {
  Guard g(apiMutex());
  Effect* e = findEffect(effect);
  return e && !e->techniques.empty() ? toHandle(e->techniques.front().get()) : nullptr;
}

CGtechnique cgGetNextTechnique(CGtechnique tech) {
  Guard g(apiMutex());
  Technique* t = findTechnique(tech);
  return t ? toHandle(nextOf(t->effect->techniques, t)) : nullptr;
}

CGtechnique cgGetNamedTechnique(CGeffect effect, const char* name) {
  Guard g(apiMutex());
  Effect* e = findEffect(effect);
  if (!e) return nullptr;
  if (!name) {
    setError(CG_INVALID_PARAMETER_ERROR, "the name is NULL", e->context);
    return nullptr;
  }
  for (const auto& t : e->techniques)
    if (t->technique().name == name) return toHandle(t.get());
  return nullptr;
}

const char* cgGetTechniqueName(CGtechnique tech) {
  Guard g(apiMutex());
  Technique* t = findTechnique(tech);
  return t ? t->technique().name.c_str() : nullptr;
}

CGbool cgIsTechnique(CGtechnique tech) {
  Guard g(apiMutex());
  return peek(reinterpret_cast<uintptr_t>(tech), Kind::Technique) ? CG_TRUE : CG_FALSE;
}

CGbool cgValidateTechnique(CGtechnique tech) {
  Guard g(apiMutex());
  Technique* t = findTechnique(tech);
  if (!t) return CG_FALSE;
  // Why it fails, for the listing: each program that does not compile (its
  // listing), then each state Vulkan cannot express.
  Context* ctx = t->effect->context;
  std::string why;
  for (const effects::Pass& pass : t->technique().passes)
    for (const effects::StateAssignment& s : pass.states) {
      if (s.program < 0) continue;
      const bool made = t->effect->programs[static_cast<size_t>(s.program)] != nullptr;
      Program* p = effectProgram(*t->effect, static_cast<size_t>(s.program));
      if (p && p->compiled) continue;
      const effects::CompileStatement& cs = t->effect->read.effect.programs[static_cast<size_t>(s.program)];
      why += made ? cs.place.file + "(" + std::to_string(cs.place.line) + "): the " + cs.profile + " program '" +
                        cs.entry + "' does not compile\n"
                  : ctx->lastListing;
    }
  for (const auto& pass : t->passes)
    for (const std::string& line : refusedStates(*pass)) why += line + "\n";
  const bool ok = why.empty();
  if (!ok) {
    ctx->lastListing = why;
    ctx->haveListing = true;
  }
  t->validated = ok;
  return ok ? CG_TRUE : CG_FALSE;
}

CGbool cgIsTechniqueValidated(CGtechnique tech) {
  Guard g(apiMutex());
  Technique* t = findTechnique(tech);
  return t && t->validated ? CG_TRUE : CG_FALSE;
}

CGeffect cgGetTechniqueEffect(CGtechnique tech) {
  Guard g(apiMutex());
  Technique* t = findTechnique(tech);
  return t ? toHandle(t->effect) : nullptr;
}

CGpass cgGetFirstPass(CGtechnique tech) {
  Guard g(apiMutex());
  Technique* t = findTechnique(tech);
  return t && !t->passes.empty() ? toHandle(t->passes.front().get()) : nullptr;
}

CGpass cgGetNamedPass(CGtechnique tech, const char* name) {
  Guard g(apiMutex());
  Technique* t = findTechnique(tech);
  if (!t) return nullptr;
  if (!name) {
    setError(CG_INVALID_PARAMETER_ERROR, "the name is NULL", t->effect->context);
    return nullptr;
  }
  for (const auto& p : t->passes)
    if (p->pass().name == name) return toHandle(p.get());
  return nullptr;
}

CGpass cgGetNextPass(CGpass pass) {
  Guard g(apiMutex());
  Pass* p = findPass(pass);
  return p ? toHandle(nextOf(p->technique->passes, p)) : nullptr;
}

CGbool cgIsPass(CGpass pass) {
  Guard g(apiMutex());
  return peek(reinterpret_cast<uintptr_t>(pass), Kind::Pass) ? CG_TRUE : CG_FALSE;
}

const char* cgGetPassName(CGpass pass) {
  Guard g(apiMutex());
  Pass* p = findPass(pass);
  return p ? p->pass().name.c_str() : nullptr;
}

CGtechnique cgGetPassTechnique(CGpass pass) {
  Guard g(apiMutex());
  Pass* p = findPass(pass);
  return p ? toHandle(p->technique) : nullptr;
}

CGprogram cgGetPassProgram(CGpass pass, CGdomain domain) {
  Guard g(apiMutex());
  Pass* p = findPass(pass);
  if (!p) return nullptr;
  effects::Domain d;
  switch (domain) {
    case CG_VERTEX_DOMAIN: d = effects::Domain::Vertex; break;
    case CG_FRAGMENT_DOMAIN: d = effects::Domain::Fragment; break;
    case CG_GEOMETRY_DOMAIN: d = effects::Domain::Geometry; break;
    default:
      setError(CG_INVALID_ENUMERANT_ERROR, "CG_VERTEX_DOMAIN, CG_FRAGMENT_DOMAIN or CG_GEOMETRY_DOMAIN",
               p->technique->effect->context);
      return nullptr;
  }
  int k = passStatement(*p, d);
  return k < 0 ? nullptr : toHandle(effectProgram(*p->technique->effect, static_cast<size_t>(k)));
}

}  // extern "C"
