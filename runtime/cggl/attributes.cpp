// Varying inputs (cgGLSetParameterPointer, cgGLEnableClientState,
// cgGLDisableClientState): the generic vertex attribute at the location
// Cg's semantic gives the input (grammar/semantics.def), which load.cpp
// keeps in the GLSL. On a core context with no vertex array object bound the
// library binds its own; client memory there is copied into a buffer the
// library owns, as many vertices as cgGLSetPointerVertexCount said.
#include "cggl/gl_state.h"

namespace cgvk::cggl {
namespace {

struct TypeEntry {
  GLenum type;
  GLsizei bytes;
  bool integer;
};
constexpr TypeEntry kTypes[] = {
    {GL_FLOAT, 4, false},         {GL_DOUBLE, 8, false},        {GL_HALF_FLOAT, 2, false},
    {GL_BYTE, 1, true},           {GL_UNSIGNED_BYTE, 1, true},  {GL_SHORT, 2, true},
    {GL_UNSIGNED_SHORT, 2, true}, {GL_INT, 4, true},            {GL_UNSIGNED_INT, 4, true},
};

const TypeEntry* typeOf(GLenum type) {
  for (const TypeEntry& t : kTypes)
    if (t.type == type) return &t;
  return nullptr;
}

// The location of a vertex program's varying input, or -1 with the error set.
GLint locationOf(CGparameter handle, Param** out = nullptr) {
  Param* q = capi::findParam(handle);
  if (!q) return -1;
  if (q->role != Param::Role::Varying || q->input < 0 || q->program->reflection().stage != Stage::Vertex) {
    fail(CG_INVALID_PARAMETER_ERROR, q->name + " is not a varying input of a vertex program", q->program->context);
    return -1;
  }
  const GLint location = q->program->reflection().inputs[size_t(q->input)].location;
  if (location < 0) fail(CG_INVALID_PARAMETER_ERROR, q->name + " is a built-in input, not a vertex attribute",
                         q->program->context);
  if (!contextCurrent()) {
    fail(CG_INVALID_PARAMETER_ERROR, "no OpenGL context is current on this thread", q->program->context);
    return -1;
  }
  if (out) *out = q;
  return location;
}

// Core contexts draw from a vertex array object: the library's where the
// application has none bound.
void ensureVertexArray() {
  forgetOtherContexts();
  if (!coreContext()) return;
  GLint bound = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &bound);
  if (bound) return;
  ThreadState& t = thread();
  if (!t.vertexArray) glGenVertexArrays(1, &t.vertexArray);
  glBindVertexArray(t.vertexArray);
}

}  // namespace
}  // namespace cgvk::cggl

using namespace cgvk;
using namespace cgvk::cggl;

extern "C" {

void cgGLSetPointerVertexCount(GLsizei vertices) {
  capi::Guard g(capi::apiMutex());
  if (vertices < 0) return fail(CG_INVALID_VALUE_TYPE_ERROR, "a vertex count is not negative");
  thread().pointerVertices = vertices;
}

void cgGLSetParameterPointer(CGparameter param, GLint fsize, GLenum type, GLsizei stride, const GLvoid* pointer) {
  capi::Guard g(capi::apiMutex());
  Param* q = nullptr;
  const GLint location = locationOf(param, &q);
  if (location < 0) return;
  const TypeEntry* t = typeOf(type);
  if (!t || fsize < 1 || fsize > 4 || stride < 0)
    return fail(CG_INVALID_PARAMETER_ERROR, "fsize is 1 to 4, stride not negative, type a GL scalar type",
                q->program->context);
  ensureVertexArray();
  // Integer data normalized for colours, as glColorPointer reads it.
  const bool normalized = t->integer && q->semantic.rfind("COLOR", 0) == 0;
  const bool integerInput = q->type.scalar == ScalarKind::Int || q->type.scalar == ScalarKind::UInt;
  auto attribPointer = [&](const void* at) {
    if (integerInput && t->integer) glVertexAttribIPointer(GLuint(location), fsize, type, stride, at);
    else glVertexAttribPointer(GLuint(location), fsize, type, normalized ? GL_TRUE : GL_FALSE, stride, at);
  };
  GLint arrayBuffer = 0;
  glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer);
  if (arrayBuffer || !coreContext() || !pointer) return attribPointer(pointer);  // an offset, or client memory GL reads
  ThreadState& th = thread();
  if (th.pointerVertices <= 0)
    return fail(CG_INVALID_PARAMETER_ERROR,
                "client memory on a core context: say how many vertices it holds with cgGLSetPointerVertexCount",
                q->program->context);
  const GLsizei vertexBytes = fsize * t->bytes, step = stride ? stride : vertexBytes;
  const GLsizeiptr bytes = GLsizeiptr(th.pointerVertices - 1) * step + vertexBytes;
  GLuint& buffer = th.pointerBuffers[GLuint(location)];
  if (!buffer) glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, bytes, pointer, GL_STREAM_DRAW);
  attribPointer(nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void cgGLEnableClientState(CGparameter param) {
  capi::Guard g(capi::apiMutex());
  const GLint location = locationOf(param);
  if (location < 0) return;
  ensureVertexArray();
  glEnableVertexAttribArray(GLuint(location));
}

void cgGLDisableClientState(CGparameter param) {
  capi::Guard g(capi::apiMutex());
  const GLint location = locationOf(param);
  if (location < 0) return;
  ensureVertexArray();
  glDisableVertexAttribArray(GLuint(location));
}

}  // extern "C"
