// The current GL context and the profiles cgGL drives on it:
// cgGLIsProfileSupported, cgGLGetLatestProfile, cgGLEnableProfile,
// cgGLDisableProfile, the optimal options, the debug mode.
#include "cggl/gl_state.h"

#include <dlfcn.h>
#include <epoxy/egl.h>

#include <cstdio>
#include <string_view>
#include <vector>

namespace cgvk::cggl {
namespace {

// The GL version each slot's GLSL needs.
struct SlotEntry {
  Slot slot;
  Stage stage;
  int type;  // a CGGLenum
  CGprofile latest;
  int version;
};
constexpr SlotEntry kSlotTable[] = {
    {Slot::Vertex, Stage::Vertex, CG_GL_VERTEX, CG_PROFILE_GLSLV, 33},
    {Slot::Fragment, Stage::Fragment, CG_GL_FRAGMENT, CG_PROFILE_GLSLF, 33},
    {Slot::Geometry, Stage::Geometry, CG_GL_GEOMETRY, CG_PROFILE_GLSLG, 33},
    {Slot::TessControl, Stage::TessControl, CG_GL_TESSELLATION_CONTROL, CG_PROFILE_GLSLTC, 40},
    {Slot::TessEval, Stage::TessEval, CG_GL_TESSELLATION_EVALUATION, CG_PROFILE_GLSLTE, 40},
};

struct GlslVersionEntry {
  CGGLglslversion version;
  const char* name;
  int number;  // GL_SHADING_LANGUAGE_VERSION's major * 100 + minor
};
constexpr GlslVersionEntry kGlslVersions[] = {
    {CG_GL_GLSL_100, "100", 100}, {CG_GL_GLSL_110, "110", 110}, {CG_GL_GLSL_120, "120", 120}};

// Enables or disables the profile of each domain of a program.
void programProfiles(CGprogram program, bool enable) {
  Program* p = capi::findProgram(program);
  if (!p) return;
  std::vector<Program*> domains;
  if (p->isCombined())
    for (const auto& d : p->domains) domains.push_back(d.get());
  else
    domains.push_back(p);
  for (Program* d : domains) {
    Slot slot;
    if (!slotOf(d->profile, &slot)) return fail(CG_INVALID_PROFILE_ERROR, "not a profile cgGL drives", p->context);
    thread().enabled[int(slot)] = enable;
  }
  activate();
}

const SlotEntry* entryOf(CGprofile profile) {
  const cgc::Profile* p = capi::compileProfile(profile);
  if (!p || p->language != cgc::Language::Glsl) return nullptr;
  for (const SlotEntry& e : kSlotTable)
    if (e.stage == p->stage) return &e;
  return nullptr;
}

}  // namespace

State& state() {
  static State s = [] {
    installObservers();
    return State{};
  }();
  return s;
}

ThreadState& thread() {
  thread_local ThreadState t;
  return t;
}

void* currentContext() {
  if (EGLContext egl = eglGetCurrentContext(); egl != EGL_NO_CONTEXT) return egl;
  using GetCurrent = void* (*)();
  static auto glx = reinterpret_cast<GetCurrent>(dlsym(RTLD_DEFAULT, "glXGetCurrentContext"));
  return glx ? glx() : nullptr;
}

bool contextCurrent() { return currentContext() != nullptr; }

void forgetOtherContexts() {
  ThreadState& t = thread();
  void* now = currentContext();
  if (now == t.glContext) return;
  t.glContext = now;
  t.vertexArray = 0;
  t.pointerBuffers.clear();
}

// 0 where cgGL cannot drive the context: none current, OpenGL ES, or one
// without glProgramUniform* (OpenGL 4.1 or ARB_separate_shader_objects).
int glVersion() {
  if (!contextCurrent() || !epoxy_is_desktop_gl()) return 0;
  const int version = epoxy_gl_version();
  if (version < 33 || (version < 41 && !epoxy_has_gl_extension("GL_ARB_separate_shader_objects"))) return 0;
  return version;
}

bool coreContext() {
  if (glVersion() < 32) return false;
  GLint mask = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
  return (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
}

bool slotOf(CGprofile profile, Slot* slot) {
  const SlotEntry* e = entryOf(profile);
  if (e) *slot = e->slot;
  return e != nullptr;
}

void fail(CGerror error, const std::string& detail, capi::Context* context) { capi::setError(error, detail, context); }

}  // namespace cgvk::cggl

using namespace cgvk;
using namespace cgvk::cggl;

extern "C" {

CGbool cgGLIsProfileSupported(CGprofile profile) {
  capi::Guard g(capi::apiMutex());
  const SlotEntry* e = entryOf(profile);
  return e && glVersion() >= e->version ? CG_TRUE : CG_FALSE;
}

CGprofile cgGLGetLatestProfile(CGGLenum profile_type) {
  capi::Guard g(capi::apiMutex());
  const int type = rawValue(profile_type);
  for (const SlotEntry& e : kSlotTable)
    if (e.type == type) return glVersion() >= e.version ? e.latest : CG_PROFILE_UNKNOWN;
  fail(CG_INVALID_ENUMERANT_ERROR, "CG_GL_VERTEX, CG_GL_FRAGMENT, CG_GL_GEOMETRY or a tessellation profile type");
  return CG_PROFILE_UNKNOWN;
}

void cgGLSetOptimalOptions(CGprofile profile) {
  capi::Guard g(capi::apiMutex());
  Slot slot;
  if (!slotOf(profile, &slot)) fail(CG_INVALID_PROFILE_ERROR, "not a profile cgGL drives");
  // cgvk's GLSL does not depend on the GPU: there is nothing to tune.
}

char const** cgGLGetOptimalOptions(CGprofile profile) {
  static const char* none[] = {nullptr};
  (void)profile;
  return none;
}

void cgGLEnableProfile(CGprofile profile) {
  capi::Guard g(capi::apiMutex());
  Slot slot;
  if (!slotOf(profile, &slot)) return fail(CG_INVALID_PROFILE_ERROR, "not a profile cgGL drives");
  thread().enabled[int(slot)] = true;
  activate();
}

void cgGLDisableProfile(CGprofile profile) {
  capi::Guard g(capi::apiMutex());
  Slot slot;
  if (!slotOf(profile, &slot)) return fail(CG_INVALID_PROFILE_ERROR, "not a profile cgGL drives");
  thread().enabled[int(slot)] = false;
  activate();
}

void cgGLSetContextOptimalOptions(CGcontext context, CGprofile profile) {
  capi::Guard g(capi::apiMutex());
  if (capi::findContext(context)) cgGLSetOptimalOptions(profile);
}

char const** cgGLGetContextOptimalOptions(CGcontext context, CGprofile profile) {
  (void)context;
  return cgGLGetOptimalOptions(profile);
}

void cgGLEnableProgramProfiles(CGprogram program) {
  capi::Guard g(capi::apiMutex());
  programProfiles(program, true);
}

void cgGLDisableProgramProfiles(CGprogram program) {
  capi::Guard g(capi::apiMutex());
  programProfiles(program, false);
}

void cgGLSetContextGLSLVersion(CGcontext context, CGGLglslversion versionEnum) {
  capi::Guard g(capi::apiMutex());
  capi::Context* c = capi::findContext(context);
  if (!c) return;
  const int version = rawValue(versionEnum);
  if (version < CG_GL_GLSL_DEFAULT || version > CG_GL_GLSL_120)
    return fail(CG_INVALID_ENUMERANT_ERROR, "CG_GL_GLSL_DEFAULT, CG_GL_GLSL_100, CG_GL_GLSL_110 or CG_GL_GLSL_120", c);
  state().glslVersions[c->handle] = versionEnum;
}

CGGLglslversion cgGLGetContextGLSLVersion(CGcontext context) {
  capi::Guard g(capi::apiMutex());
  capi::Context* c = capi::findContext(context);
  if (!c) return CG_GL_GLSL_DEFAULT;
  auto it = state().glslVersions.find(c->handle);
  return it == state().glslVersions.end() ? CG_GL_GLSL_DEFAULT : it->second;
}

const char* cgGLGetGLSLVersionString(CGGLglslversion versionEnum) {
  const int version = rawValue(versionEnum);
  for (const GlslVersionEntry& e : kGlslVersions)
    if (e.version == version) return e.name;
  return nullptr;
}

CGGLglslversion cgGLGetGLSLVersion(const char* version_string) {
  if (version_string)
    for (const GlslVersionEntry& e : kGlslVersions)
      if (std::string_view(version_string) == e.name) return e.version;
  return CG_GL_GLSL_DEFAULT;
}

// The newest of the enumerated versions the current context's GLSL reaches.
CGGLglslversion cgGLDetectGLSLVersion(void) {
  capi::Guard g(capi::apiMutex());
  if (!contextCurrent()) return CG_GL_GLSL_DEFAULT;
  const char* text = reinterpret_cast<const char*>(glGetString(GL_SHADING_LANGUAGE_VERSION));
  int major = 0, minor = 0;
  if (!text || std::sscanf(text, "%d.%d", &major, &minor) != 2) return CG_GL_GLSL_DEFAULT;
  CGGLglslversion found = CG_GL_GLSL_DEFAULT;
  for (const GlslVersionEntry& e : kGlslVersions)
    if (major * 100 + minor >= e.number) found = e.version;
  return found;
}

void cgGLSetDebugMode(CGbool debug) {
  capi::Guard g(capi::apiMutex());
  state().debug = debug != CG_FALSE;
}

}  // extern "C"
