// Loading a program into the current GL context (cgGLLoadProgram): its
// module as GLSL whose interface the library names (spirv_tools'
// crossCompileForHost): vertex inputs at Cg's attribute locations, fragment
// outputs at their colour numbers, each uniform leaf a plain GL uniform the
// library sets with glUniform*, each sampler a sampler uniform given its
// texture unit; then a GL shader object of it.
#include <algorithm>
#include <cstdio>

#include "cggl/gl_state.h"

namespace cgvk::cggl {
namespace {

struct SlotInfo {
  Slot slot;
  Stage stage;
  GLenum shaderType;
  const char* prefix;  // of the GLSL names, one per stage so that a linked program's never clash
  int firstUnit;       // the texture unit of its first sampler; the others follow in order
  uint32_t glsl;       // the GLSL version it is written in
};
constexpr SlotInfo kSlotInfo[] = {
    {Slot::Vertex, Stage::Vertex, GL_VERTEX_SHADER, "cgvk_v", 16, 330},
    {Slot::Fragment, Stage::Fragment, GL_FRAGMENT_SHADER, "cgvk_f", 0, 330},
    {Slot::Geometry, Stage::Geometry, GL_GEOMETRY_SHADER, "cgvk_g", 32, 330},
    {Slot::TessControl, Stage::TessControl, GL_TESS_CONTROL_SHADER, "cgvk_tc", 40, 400},
    {Slot::TessEval, Stage::TessEval, GL_TESS_EVALUATION_SHADER, "cgvk_te", 44, 400},
};

const SlotInfo* infoOf(Stage stage) {
  for (const SlotInfo& s : kSlotInfo)
    if (s.stage == stage) return &s;
  return nullptr;
}

std::string glslType(const ValueType& t) {
  if (t.matrix) return "mat" + std::to_string(t.rows) + "x" + std::to_string(t.columns);  // Cg's rows are its columns
  const char* scalar = t.scalar == ScalarKind::Int    ? "int"
                       : t.scalar == ScalarKind::UInt ? "uint"
                       : t.scalar == ScalarKind::Bool ? "bool"
                                                      : "float";
  const char* vector = t.scalar == ScalarKind::Int    ? "ivec"
                       : t.scalar == ScalarKind::UInt ? "uvec"
                       : t.scalar == ScalarKind::Bool ? "bvec"
                                                      : "vec";
  return t.columns == 1 ? scalar : vector + std::to_string(t.columns);
}

bool isRead(const std::vector<std::string>& roots, const std::string& path) {
  for (const std::string& root : roots)
    if (path.compare(0, root.size(), root) == 0 &&
        (path.size() == root.size() || path[root.size()] == '.' || path[root.size()] == '['))
      return true;
  return false;
}

// The program's GLSL and the names the library gave its interface; false
// with `why` where the module cannot be written so.
bool writeGlsl(const Program& p, const SlotInfo& info, Loaded& out, std::string* why) {
  const CompileResult module = capi::plainModule(p);
  const Reflection& r = module.reflection;
  // The values are kept by the uniforms of the program's own reflection.
  const auto& own = p.reflection().uniforms;
  if (r.uniforms.size() != own.size() ||
      !std::equal(own.begin(), own.end(), r.uniforms.begin(),
                  [](const UniformMember& a, const UniformMember& b) { return a.path == b.path; })) {
    *why = "internal error: the plain module's uniforms differ from the program's";
    return false;
  }
  const spirv_tools::InterfaceUse use = spirv_tools::interfaceUse(module.spirv, r);
  spirv_tools::HostInterface host;
  host.vulkan = false;
  host.glslVersion = info.glsl;
  host.varyingLocations = true;  // vertex, geometry and fragment programs link by Cg's locations
  const std::string prefix = info.prefix;
  if (r.stage == Stage::Vertex)
    for (const Varying& in : r.inputs)
      if (in.location >= 0 && std::count(use.inputLocations.begin(), use.inputLocations.end(), uint32_t(in.location)))
        host.inputs.push_back({uint32_t(in.location), prefix + "_in" + std::to_string(in.location), in.location});
  if (r.stage == Stage::Fragment)
    for (const Varying& o : r.outputs)
      if (o.location >= 0)
        host.outputs.push_back({uint32_t(o.location), prefix + "_out" + std::to_string(o.location), o.location});
  out.samplerNames.clear();
  out.units.clear();
  for (const Sampler& s : r.samplers) {
    out.samplerNames.push_back(prefix + "_s" + std::to_string(s.binding));
    out.units.push_back(info.firstUnit + int(out.units.size()));
    host.samplers.push_back({s.binding, out.samplerNames.back(), -1});
  }
  out.uniformNames.assign(r.uniforms.size(), "");
  for (size_t i = 0; i < r.uniforms.size(); ++i) {
    const UniformMember& m = r.uniforms[i];
    if (m.buffer >= 0) {
      *why = "uniform '" + m.path + "' is in a Cg buffer (BUFFER[n]), which cgGL does not bind";
      return false;
    }
    if (!isRead(use.uniformRoots, m.path)) continue;
    const std::string name = prefix + "_u" + std::to_string(i);
    out.uniformNames[i] = name;
    host.declarations += "uniform " + glslType(m.type) + " " + name +
                         (m.arraySize ? "[" + std::to_string(m.arraySize) + "]" : "") + ";\n";
    host.prologue += "@" + m.path + "@ = " + name + ";\n";
  }
  return spirv_tools::crossCompileForHost(module.spirv, r, host, &out.glsl, why);
}

}  // namespace

int textureUnit(const Program& p, int sampler) {
  const SlotInfo* info = infoOf(p.reflection().stage);
  return (info ? info->firstUnit : 0) + sampler;
}

Loaded* load(Program& p) {
  auto& loaded = state().loaded;
  if (auto it = loaded.find(p.handle); it != loaded.end()) return &it->second;
  if (p.isCombined()) {
    fail(CG_INVALID_PROGRAM_HANDLE_ERROR, "a combined program: load its domain programs", p.context);
    return nullptr;
  }
  Slot slot;
  if (!slotOf(p.profile, &slot)) {
    fail(CG_INVALID_PROFILE_ERROR,
         std::string("cgGL drives the GLSL profiles and NVIDIA's OpenGL ones, not ") + p.profileName, p.context);
    return nullptr;
  }
  if (!contextCurrent()) {
    fail(CG_PROGRAM_LOAD_ERROR, "no OpenGL context is current on this thread", p.context);
    return nullptr;
  }
  if (!cgGLIsProfileSupported(p.profile)) {
    fail(CG_PROGRAM_LOAD_ERROR,
         "the current context cannot run " + p.profileName +
             " programs: cgGL needs desktop OpenGL 3.3 (4.0 for tessellation) with glProgramUniform "
             "(OpenGL 4.1 or ARB_separate_shader_objects)",
         p.context);
    return nullptr;
  }
  if (!capi::ensureCompiled(p)) {
    if (!p.compiled) fail(CG_PROGRAM_LOAD_ERROR, "the program is not compiled", p.context);
    return nullptr;
  }
  const SlotInfo* info = infoOf(p.reflection().stage);
  Loaded l;
  l.glContext = currentContext();
  l.slot = slot;
  std::string why;
  if (!info || !writeGlsl(p, *info, l, &why)) {
    fail(CG_PROGRAM_LOAD_ERROR, "the program cannot be written as OpenGL GLSL: " + why, p.context);
    return nullptr;
  }
  // The debug mode (cgGLSetDebugMode) shows what the GL driver is given.
  if (state().debug) std::fprintf(stderr, "cgGL: %s program '%s' as GLSL:\n%s\n", p.profileName.c_str(), p.entry.c_str(),
                                  l.glsl.c_str());
  l.shader = glCreateShader(info->shaderType);
  const char* text = l.glsl.c_str();
  glShaderSource(l.shader, 1, &text, nullptr);
  glCompileShader(l.shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(l.shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(l.shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetShaderInfoLog(l.shader, length, nullptr, log.data());
    glDeleteShader(l.shader);
    fail(CG_PROGRAM_LOAD_ERROR, "the GL driver refused the program's GLSL: " + log, p.context);
    return nullptr;
  }
  return &loaded.emplace(p.handle, std::move(l)).first->second;
}

void unload(uintptr_t handle) {
  State& s = state();
  auto it = s.loaded.find(handle);
  if (it == s.loaded.end()) return;
  // GL names of another context (gone, or not current) may name other objects here.
  void* gl = currentContext();
  if (gl && gl == it->second.glContext) glDeleteShader(it->second.shader);
  s.loaded.erase(it);
  for (auto link = s.links.begin(); link != s.links.end();) {
    const auto& members = link->first;
    if (std::find(members.begin(), members.end(), handle) == members.end()) {
      ++link;
      continue;
    }
    if (gl && gl == link->second.glContext) glDeleteProgram(link->second.program);
    link = s.links.erase(link);
  }
}

}  // namespace cgvk::cggl

using namespace cgvk;
using namespace cgvk::cggl;

extern "C" {

void cgGLLoadProgram(CGprogram program) {
  capi::Guard g(capi::apiMutex());
  Program* p = capi::findProgram(program);
  if (!p) return;
  // Loading again makes the GLSL anew (NVIDIA's cgGL reloads too).
  unload(p->handle);
  if (load(*p)) activate();
}

void cgGLUnloadProgram(CGprogram program) {
  capi::Guard g(capi::apiMutex());
  Program* p = capi::findProgram(program);
  if (!p) return;
  unload(p->handle);
  activate();
}

CGbool cgGLIsProgramLoaded(CGprogram program) {
  capi::Guard g(capi::apiMutex());
  Program* p = capi::findProgram(program);
  return p && state().loaded.count(p->handle) ? CG_TRUE : CG_FALSE;
}

GLuint cgGLGetProgramID(CGprogram program) {
  capi::Guard g(capi::apiMutex());
  Program* p = capi::findProgram(program);
  if (!p) return 0;
  // The GL program it is linked in now; else that of the set it was last current in.
  const Linked* current = currentLink();
  if (current && std::find(current->members.begin(), current->members.end(), p->handle) != current->members.end())
    return current->program;
  if (auto l = state().loaded.find(p->handle); l != state().loaded.end())
    if (auto link = state().links.find(l->second.lastSet); link != state().links.end()) return link->second.program;
  if (!state().loaded.count(p->handle)) fail(CG_PROGRAM_NOT_LOADED_ERROR, "the program is not loaded", p->context);
  return 0;
}

}  // extern "C"
