// Contexts and programs: creation, compilation through the cgvk compiler,
// program strings, profiles.
#include <algorithm>
#include <fstream>
#include <sstream>

#include "capi/state.h"
#include "cgc_args/cgc_listing.h"

namespace cgvk::capi {
namespace {

// Options that make cgc write files or stop before code; a program object
// has no use for them, so they are refused rather than silently ignored.
std::string refusedOption(const cgc::Options& o) {
  if (!o.output.empty()) return "-o";
  if (!o.listing.empty()) return "-l";
  if (!o.reflect.empty()) return "-reflect";
  if (o.preprocessOnly) return "-E";
  if (o.deps.any()) return "-M";
  if (o.noCode) return "-nocode";
  if (o.noEntry) return "-noentry";
  if (o.help) return "-help";
  if (o.version) return "-v";
  return {};
}

bool compileFailed(Program& p, const std::string& message) {
  p.context->lastListing = message + "\n";
  p.context->haveListing = true;
  setError(CG_COMPILER_ERROR, message, p.context);
  return false;
}


CGprogram createProgram(CGcontext context, CGenum type, std::string source, std::string fileName, CGprofile profile,
                        const char* entry, const char** args) {
  Context* ctx = findContext(context);
  if (!ctx) return nullptr;
  const char* name = profileName(profile);
  if (!name) {
    setError(CG_UNKNOWN_PROFILE_ERROR, "cgvk's profiles are " + profileNames(), ctx);
    return nullptr;
  }
  auto p = std::make_unique<Program>();
  p->context = ctx;
  p->source = std::move(source);
  p->fileName = std::move(fileName);
  p->profile = profile;
  p->profileName = name;
  p->entry = entry ? entry : "main";
  for (const char** a = args; a && *a; ++a) p->args.emplace_back(*a);
  p->handle = registerObject(Kind::Program, p.get());
  Program* raw = p.get();
  ctx->programs.push_back(std::move(p));
  (void)type;
  if (ctx->autoCompile == CG_COMPILE_IMMEDIATE && !compileProgram(*raw)) {
    destroyProgram(raw);  // as NVIDIA's runtime: a program that fails to compile is not returned
    return nullptr;
  }
  return toHandle(raw);
}

bool checkProgramType(CGenum type, Context* ctx) {
  if (type == CG_SOURCE) return true;
  setError(CG_INVALID_ENUMERANT_ERROR,
           type == CG_OBJECT ? "CG_OBJECT: cgvk compiles programs from source (CG_SOURCE) only"
                             : "the program type must be CG_SOURCE",
           ctx);
  return false;
}

}  // namespace

void destroyProgram(Program* p) {
  while (!p->domains.empty()) destroyProgram(p->domains.back().get());
  dropDeviceState(*p);
  dropParams(*p);
  unregisterObject(p->handle);
  auto& list = p->combinedIn ? p->combinedIn->domains : p->context->programs;
  list.erase(std::remove_if(list.begin(), list.end(), [&](const auto& q) { return q.get() == p; }), list.end());
}

bool compileProgram(Program& p) {
  // The user's args first, so that the profile and entry the call names win.
  std::vector<std::string> argv = p.args;
  if (p.outputVertices > 0) argv.insert(argv.end(), {"-po", "Vertices=" + std::to_string(p.outputVertices)});
  const cgc::Profile* compiled = compileProfile(p.profile);
  argv.insert(argv.end(), {"-profile", compiled ? compiled->name : p.profileName, "-entry", p.entry, p.fileName});
  std::string why;
  std::optional<cgc::Options> options = cgc::parseCommandLine(argv, &why);
  if (!options) return compileFailed(p, "args: " + why);
  std::string refused = refusedOption(*options);
  if (!refused.empty()) return compileFailed(p, "args: " + refused + " has no meaning for a runtime program");
  cgc::Target target;
  if (cgc::resolveTarget(*options, &target, &why) != cgc::TargetError::None) return compileFailed(p, "args: " + why);
  CompileOptions copts = cgc::compileOptions(*options, target);
  copts.targetEnv = spirv_tools::targetEnvName(target.env);
  // The runtime reads a vertex program's outputs through transform feedback.
  if (copts.stage == Stage::Vertex) copts.vertexMode = VertexOutputMode::TransformFeedback;
  CompileResult r = cgvk::compile(p.source, p.fileName, copts);

  // -nowarn=N and -Werror as cgc applies them.
  std::erase_if(r.diagnostics, [&](const Diagnostic& d) {
    return d.severity == Severity::Warning &&
           std::find(options->noWarnCodes.begin(), options->noWarnCodes.end(), d.code) != options->noWarnCodes.end();
  });
  if (options->warningsAsErrors)
    for (Diagnostic& d : r.diagnostics)
      if (d.severity == Severity::Warning) d.severity = Severity::Error;

  Context& ctx = *p.context;
  ctx.lastListing = renderDiagnostics(r.diagnostics, DiagnosticFormat::Cgc);
  ctx.haveListing = true;
  if (!r.ok() || hasErrors(r.diagnostics)) {
    std::string first = "the compiler reported errors";
    for (const Diagnostic& d : r.diagnostics)
      if (d.severity == Severity::Error) {
        first = d.code + ": " + d.message;
        break;
      }
    setError(CG_COMPILER_ERROR, first, &ctx);
    return false;
  }
  dropDeviceState(p);
  dropParams(p);
  p.result = std::move(r);
  p.options = std::move(*options);
  p.compileOptions = std::move(copts);
  p.compiled = true;
  p.compiledText.clear();
  p.bindings.clear();
  buildParams(p);
  return true;
}

CompileResult plainModule(const Program& p) {
  // The runtime runs a capture variant of a vertex module; cgc and OpenGL
  // see the plain one.
  if (p.result.reflection.stage != Stage::Vertex) return p.result;
  cgc::Target target;
  std::string why;
  cgc::resolveTarget(p.options, &target, &why);
  CompileOptions copts = cgc::compileOptions(p.options, target);
  copts.targetEnv = spirv_tools::targetEnvName(target.env);
  CompileResult shown = cgvk::compile(p.source, p.fileName, copts);
  return shown.ok() ? shown : p.result;
}

bool ensureCompiled(Program& p) {
  if (p.compiled) return true;
  if (p.context->autoCompile == CG_COMPILE_LAZY) return compileProgram(p);
  return false;
}

}  // namespace cgvk::capi

using namespace cgvk;
using namespace cgvk::capi;

extern "C" {

CGcontext cgCreateContext(void) {
  Guard g(apiMutex());
  auto* c = new Context;
  c->handle = registerObject(Kind::Context, c);
  return toHandle(c);
}

void cgDestroyContext(CGcontext context) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c) return;
  while (!c->effects.empty()) destroyEffect(c->effects.back().get());
  while (!c->programs.empty()) destroyProgram(c->programs.back().get());
  while (!c->buffers.empty()) destroyBuffer(c->buffers.back().get());
  dropStates(*c);
  unregisterObject(c->handle);
  delete c;
}

CGbool cgIsContext(CGcontext context) {
  Guard g(apiMutex());
  return peek(reinterpret_cast<uintptr_t>(context), Kind::Context) ? CG_TRUE : CG_FALSE;
}

const char* cgGetLastListing(CGcontext context) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c || !c->haveListing) return nullptr;
  return c->lastListing.c_str();
}

void cgSetAutoCompile(CGcontext context, CGenum mode) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c) return;
  if (mode != CG_COMPILE_MANUAL && mode != CG_COMPILE_IMMEDIATE && mode != CG_COMPILE_LAZY) {
    setError(CG_INVALID_ENUMERANT_ERROR, "CG_COMPILE_MANUAL, CG_COMPILE_IMMEDIATE or CG_COMPILE_LAZY", c);
    return;
  }
  c->autoCompile = mode;
}

CGenum cgGetAutoCompile(CGcontext context) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  return c ? c->autoCompile : CG_UNKNOWN;
}

void cgSetParameterSettingMode(CGcontext context, CGenum mode) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c) return;
  if (mode != CG_IMMEDIATE_PARAMETER_SETTING && mode != CG_DEFERRED_PARAMETER_SETTING) {
    setError(CG_INVALID_ENUMERANT_ERROR, "CG_IMMEDIATE_PARAMETER_SETTING or CG_DEFERRED_PARAMETER_SETTING", c);
    return;
  }
  c->parameterSetting = mode;
}

CGenum cgGetParameterSettingMode(CGcontext context) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  return c ? c->parameterSetting : CG_UNKNOWN;
}

// The values are the program's own and every draw reads them; a layer that
// sends them itself (cgGL) is told to send them now.
void cgUpdateProgramParameters(CGprogram program) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (!p) return;
  if (observers().valueSet) observers().valueSet(*p);
}

CGprogram cgCreateProgram(CGcontext context, CGenum program_type, const char* program, CGprofile profile,
                          const char* entry, const char** args) {
  Guard g(apiMutex());
  Context* ctx = findContext(context);
  if (!ctx || !checkProgramType(program_type, ctx)) return nullptr;
  if (!program) {
    setError(CG_INVALID_PARAMETER_ERROR, "the program text is NULL", ctx);
    return nullptr;
  }
  // Quoted includes of a program given as text are searched from the
  // current folder, as the name has no folder.
  return createProgram(context, program_type, program, "program.cg", profile, entry, args);
}

CGprogram cgCreateProgramFromFile(CGcontext context, CGenum program_type, const char* program_file, CGprofile profile,
                                  const char* entry, const char** args) {
  Guard g(apiMutex());
  Context* ctx = findContext(context);
  if (!ctx || !checkProgramType(program_type, ctx)) return nullptr;
  if (!program_file) {
    setError(CG_INVALID_PARAMETER_ERROR, "the file name is NULL", ctx);
    return nullptr;
  }
  std::ifstream in(program_file, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in) {
    setError(CG_FILE_READ_ERROR, std::string("cannot read '") + program_file + "'", ctx);
    return nullptr;
  }
  return createProgram(context, program_type, text.str(), program_file, profile, entry, args);
}

void cgDestroyProgram(CGprogram program) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (p && p->combinedIn) {
    setError(CG_INVALID_PARAMETER_ERROR, "a domain program goes with its combined program: destroy that one",
             p->context);
    return;
  }
  if (p && p->effect) {
    setError(CG_INVALID_PARAMETER_ERROR, "an effect's program goes with its effect: destroy that one", p->context);
    return;
  }
  if (p) destroyProgram(p);
}

CGbool cgIsProgram(CGprogram program) {
  Guard g(apiMutex());
  return peek(reinterpret_cast<uintptr_t>(program), Kind::Program) ? CG_TRUE : CG_FALSE;
}

void cgCompileProgram(CGprogram program) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (p && !p->compiled) compileProgram(*p);  // a combined program's domains are compiled when combined
}

CGbool cgIsProgramCompiled(CGprogram program) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  return p && p->compiled ? CG_TRUE : CG_FALSE;
}

const char* cgGetProgramString(CGprogram program, CGenum pname) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  if (!p) return "";
  if (p->isCombined() && pname == CG_COMPILED_PROGRAM && p->compiledText.empty()) {
    // Each domain's listing in turn.
    for (const auto& d : p->domains) p->compiledText += cgGetProgramString(toHandle(d.get()), CG_COMPILED_PROGRAM);
    return p->compiledText.c_str();
  }
  switch (pname) {
    case CG_PROGRAM_SOURCE: return p->source.c_str();
    case CG_PROGRAM_ENTRY: return p->entry.c_str();
    case CG_PROGRAM_PROFILE: return p->profileName.c_str();
    case CG_COMPILED_PROGRAM: {
      if (!ensureCompiled(*p)) return "";
      if (p->compiledText.empty()) {
        // What cgc prints for the program: its listing header and the
        // disassembly of the module it writes, or the text of its language.
        cgc::Target target;
        std::string why;
        cgc::resolveTarget(p->options, &target, &why);
        if (!cgc::programText(plainModule(*p), p->options, target, &p->compiledText, &why)) {
          setError(CG_COMPILER_ERROR, why, p->context);
          p->compiledText.clear();
          return "";
        }
      }
      return p->compiledText.c_str();
    }
    default:
      setError(CG_INVALID_ENUMERANT_ERROR,
               "CG_PROGRAM_SOURCE, CG_PROGRAM_ENTRY, CG_PROGRAM_PROFILE or CG_COMPILED_PROGRAM", p->context);
      return "";
  }
}

CGprofile cgGetProgramProfile(CGprogram program) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  return p ? p->profile : CG_PROFILE_UNKNOWN;
}

CGcontext cgGetProgramContext(CGprogram program) {
  Guard g(apiMutex());
  Program* p = findProgram(program);
  return p ? toHandle(p->context) : nullptr;
}

CGprogram cgGetFirstProgram(CGcontext context) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  return c && !c->programs.empty() ? toHandle(c->programs.front().get()) : nullptr;
}

CGprogram cgGetNextProgram(CGprogram current) {
  Guard g(apiMutex());
  Program* p = findProgram(current);
  if (!p) return nullptr;
  auto& list = p->context->programs;
  for (size_t i = 0; i + 1 < list.size(); ++i)
    if (list[i].get() == p) return toHandle(list[i + 1].get());
  return nullptr;
}

CGprofile cgGetProfile(const char* profile_string) {
  return profile_string ? profileNamed(profile_string) : CG_PROFILE_UNKNOWN;
}

const char* cgGetProfileString(CGprofile profile) {
  const char* name = profileName(profile);
  return name ? name : "";
}

CGbool cgIsProfileSupported(CGprofile profile) { return profileName(profile) ? CG_TRUE : CG_FALSE; }

}  // extern "C"
