// Binding (cgGLBindProgram, cgGLUnbindProgram) and the link cache: the
// thread's bound programs of enabled profiles are one GL program, linked
// when a set is first made current and kept by the set; its uniforms get the
// C API's values (glProgramUniform*) when it is made current and whenever a
// value of one of its programs is set while it is.
#include <algorithm>
#include <limits>

#include "cggl/gl_state.h"

namespace cgvk::cggl {
namespace {

constexpr uint64_t kNeverSent = std::numeric_limits<uint64_t>::max();

// A uniform's values into the GL program: Cg's row-major matrix is GLSL's
// column-major matrix of its rows (load.cpp declares Cg's RxC as matRxC).
void upload(GLuint program, GLint location, const UniformMember& m, const std::vector<double>& values) {
  const GLsizei count = GLsizei(std::max(m.arraySize, 1u));
  const uint32_t rows = m.type.rows, columns = m.type.columns;
  if (m.type.scalar == ScalarKind::Int || m.type.scalar == ScalarKind::Bool) {
    std::vector<GLint> v(values.begin(), values.end());
    switch (columns) {
      case 1: glProgramUniform1iv(program, location, count, v.data()); break;
      case 2: glProgramUniform2iv(program, location, count, v.data()); break;
      case 3: glProgramUniform3iv(program, location, count, v.data()); break;
      default: glProgramUniform4iv(program, location, count, v.data()); break;
    }
    return;
  }
  if (m.type.scalar == ScalarKind::UInt) {
    std::vector<GLuint> v(values.begin(), values.end());
    switch (columns) {
      case 1: glProgramUniform1uiv(program, location, count, v.data()); break;
      case 2: glProgramUniform2uiv(program, location, count, v.data()); break;
      case 3: glProgramUniform3uiv(program, location, count, v.data()); break;
      default: glProgramUniform4uiv(program, location, count, v.data()); break;
    }
    return;
  }
  std::vector<GLfloat> v(values.begin(), values.end());
  const GLfloat* d = v.data();
  if (!m.type.matrix) {
    switch (columns) {
      case 1: glProgramUniform1fv(program, location, count, d); break;
      case 2: glProgramUniform2fv(program, location, count, d); break;
      case 3: glProgramUniform3fv(program, location, count, d); break;
      default: glProgramUniform4fv(program, location, count, d); break;
    }
    return;
  }
  switch (rows * 10 + columns) {  // glProgramUniformMatrixNxMfv: N columns (Cg's rows) of M
    case 22: glProgramUniformMatrix2fv(program, location, count, GL_FALSE, d); break;
    case 23: glProgramUniformMatrix2x3fv(program, location, count, GL_FALSE, d); break;
    case 24: glProgramUniformMatrix2x4fv(program, location, count, GL_FALSE, d); break;
    case 32: glProgramUniformMatrix3x2fv(program, location, count, GL_FALSE, d); break;
    case 33: glProgramUniformMatrix3fv(program, location, count, GL_FALSE, d); break;
    case 34: glProgramUniformMatrix3x4fv(program, location, count, GL_FALSE, d); break;
    case 42: glProgramUniformMatrix4x2fv(program, location, count, GL_FALSE, d); break;
    case 43: glProgramUniformMatrix4x3fv(program, location, count, GL_FALSE, d); break;
    case 44: glProgramUniformMatrix4fv(program, location, count, GL_FALSE, d); break;
    default: {  // a matrix with a row or column of one: a GLSL vector array
      if (columns == 1 && rows > 1) glProgramUniform1fv(program, location, count * GLsizei(rows), d);
      else
        switch (columns) {
          case 2: glProgramUniform2fv(program, location, count * GLsizei(rows), d); break;
          case 3: glProgramUniform3fv(program, location, count * GLsizei(rows), d); break;
          case 4: glProgramUniform4fv(program, location, count * GLsizei(rows), d); break;
          default: glProgramUniform1fv(program, location, count * GLsizei(rows), d); break;
        }
    }
  }
}

Program* programOf(uintptr_t handle) {
  return static_cast<Program*>(capi::peek(handle, capi::Kind::Program));
}

// Links the set's shaders; nullptr, with the error set, on failure.
Linked* link(const std::array<uintptr_t, kSlots>& members) {
  Linked l;
  l.glContext = currentContext();
  l.members = members;
  l.program = glCreateProgram();
  for (uintptr_t h : members)
    if (h) glAttachShader(l.program, state().loaded.at(h).shader);
  glLinkProgram(l.program);
  GLint ok = GL_FALSE;
  glGetProgramiv(l.program, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(l.program, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetProgramInfoLog(l.program, length, nullptr, log.data());
    glDeleteProgram(l.program);
    fail(CG_PROGRAM_BIND_ERROR, "the GL driver cannot link the bound programs: " + log);
    return nullptr;
  }
  for (int s = 0; s < kSlots; ++s) {
    if (!members[s]) continue;
    const Loaded& loaded = state().loaded.at(members[s]);
    for (const std::string& name : loaded.uniformNames)
      l.locations[s].push_back(name.empty() ? -1 : glGetUniformLocation(l.program, name.c_str()));
    l.sent[s].assign(loaded.uniformNames.size(), kNeverSent);
    for (size_t i = 0; i < loaded.samplerNames.size(); ++i) {
      const GLint at = glGetUniformLocation(l.program, loaded.samplerNames[i].c_str());
      if (at >= 0) glProgramUniform1i(l.program, at, loaded.units[i]);
    }
  }
  return &state().links.emplace(members, std::move(l)).first->second;
}

void valueSet(Program& p) {
  Linked* current = currentLink();
  if (current && std::find(current->members.begin(), current->members.end(), p.handle) != current->members.end())
    sendValues(*current);
}

void programDropped(Program& p) {
  unload(p.handle);
  for (uintptr_t& b : thread().bound)
    if (b == p.handle) b = 0;
}

}  // namespace

void installObservers() {
  capi::observers().valueSet = valueSet;
  capi::observers().programDropped = programDropped;
}

Linked* currentLink() {
  const auto& key = thread().current;
  if (std::all_of(key.begin(), key.end(), [](uintptr_t h) { return h == 0; })) return nullptr;
  auto it = state().links.find(key);
  return it == state().links.end() ? nullptr : &it->second;
}

void sendValues(Linked& l) {
  for (int s = 0; s < kSlots; ++s) {
    Program* p = l.members[s] ? programOf(l.members[s]) : nullptr;
    if (!p) continue;
    const Reflection& r = p->reflection();
    for (size_t i = 0; i < l.locations[s].size() && i < r.uniforms.size(); ++i) {
      if (l.locations[s][i] < 0 || l.sent[s][i] == p->valueStamps[i]) continue;
      upload(l.program, l.locations[s][i], r.uniforms[i], p->values[i]);
      l.sent[s][i] = p->valueStamps[i];
    }
  }
}

void activate() {
  ThreadState& t = thread();
  std::array<uintptr_t, kSlots> members{};
  bool any = false;
  for (int s = 0; s < kSlots; ++s)
    if (t.enabled[s] && t.bound[s] && state().loaded.count(t.bound[s])) members[s] = t.bound[s], any = true;
  if (!any || !contextCurrent()) {
    if (currentLink() && contextCurrent()) glUseProgram(0);
    t.current = {};
    return;
  }
  auto it = state().links.find(members);
  Linked* l = it != state().links.end() ? &it->second : link(members);
  t.current = l ? members : std::array<uintptr_t, kSlots>{};
  if (!l) {
    glUseProgram(0);
    return;
  }
  glUseProgram(l->program);
  for (uintptr_t h : members)
    if (h) state().loaded.at(h).lastSet = members;
  sendValues(*l);
  for (uintptr_t h : members) {
    Program* p = h ? programOf(h) : nullptr;
    if (!p) continue;
    auto manage = state().manageTextures.find(p->context->handle);
    if (manage == state().manageTextures.end() || manage->second) bindTextures(*p, state().loaded.at(h));
  }
}

}  // namespace cgvk::cggl

using namespace cgvk;
using namespace cgvk::cggl;

extern "C" {

void cgGLBindProgram(CGprogram program) {
  capi::Guard g(capi::apiMutex());
  Program* p = capi::findProgram(program);
  if (!p) return;
  // NVIDIA's cgGL binds only loaded programs.
  auto it = state().loaded.find(p->handle);
  if (it == state().loaded.end()) {
    fail(CG_PROGRAM_BIND_ERROR, "the program is not loaded: load it with cgGLLoadProgram first", p->context);
    return;
  }
  thread().bound[int(it->second.slot)] = p->handle;
  activate();
}

void cgGLUnbindProgram(CGprofile profile) {
  capi::Guard g(capi::apiMutex());
  Slot slot;
  if (!slotOf(profile, &slot)) return fail(CG_INVALID_PROFILE_ERROR, "not a profile cgGL drives");
  thread().bound[int(slot)] = 0;
  activate();
}

}  // extern "C"
