// Sampler parameters (cgGLSetTextureParameter and friends): the texture
// object given to each, bound to the sampler's texture unit (load.cpp's
// units: a fragment program's samplers from unit 0 in order, other stages'
// above them)
// when enabled, or, with texture management on (the default), whenever the
// program is made current.
#include "cggl/gl_state.h"

namespace cgvk::cggl {
namespace {

struct TargetEntry {
  SamplerDim dim;
  GLenum target;
};
constexpr TargetEntry kTargets[] = {
    {SamplerDim::Dim1D, GL_TEXTURE_1D},        {SamplerDim::Dim2D, GL_TEXTURE_2D},
    {SamplerDim::Dim3D, GL_TEXTURE_3D},        {SamplerDim::Cube, GL_TEXTURE_CUBE_MAP},
    {SamplerDim::Rect, GL_TEXTURE_RECTANGLE},  {SamplerDim::Array1D, GL_TEXTURE_1D_ARRAY},
    {SamplerDim::Array2D, GL_TEXTURE_2D_ARRAY},
};

GLenum targetOf(const Param& q) {
  const SamplerDim dim = q.program->reflection().samplers[size_t(q.sampler)].dim;
  for (const TargetEntry& e : kTargets)
    if (e.dim == dim) return e.target;
  return GL_TEXTURE_2D;
}

Param* samplerParam(CGparameter handle) {
  Param* q = capi::findParam(handle);
  if (!q) return nullptr;
  if (q->role != Param::Role::Sampler || q->sampler < 0) {
    fail(CG_INVALID_PARAMETER_ERROR, q->name + " is not a sampler", q->program->context);
    return nullptr;
  }
  return q;
}

void bindUnit(const Param& q, GLuint texture) {
  if (!contextCurrent()) return;
  glActiveTexture(GLenum(GL_TEXTURE0 + textureUnit(*q.program, q.sampler)));
  glBindTexture(targetOf(q), texture);
  glActiveTexture(GL_TEXTURE0);
}

bool managed(const Param& q) {
  auto it = state().manageTextures.find(q.program->context->handle);
  return it == state().manageTextures.end() || it->second;
}

}  // namespace

void bindTextures(Program& p, const Loaded&) {
  for (Param* q : p.leaves) {
    if (q->role != Param::Role::Sampler) continue;
    auto it = state().textures.find(q->handle);
    if (it != state().textures.end() && it->second.texture) bindUnit(*q, it->second.texture);
  }
}

}  // namespace cgvk::cggl

using namespace cgvk;
using namespace cgvk::cggl;

extern "C" {

void cgGLSetTextureParameter(CGparameter param, GLuint texobj) {
  capi::Guard g(capi::apiMutex());
  Param* q = samplerParam(param);
  if (!q) return;
  state().textures[q->handle].texture = texobj;
  // A managed texture of a current program is bound now.
  Linked* current = currentLink();
  if (managed(*q) && current)
    for (uintptr_t h : current->members)
      if (h == q->program->handle) bindUnit(*q, texobj);
}

GLuint cgGLGetTextureParameter(CGparameter param) {
  capi::Guard g(capi::apiMutex());
  Param* q = samplerParam(param);
  if (!q) return 0;
  auto it = state().textures.find(q->handle);
  return it == state().textures.end() ? 0 : it->second.texture;
}

void cgGLEnableTextureParameter(CGparameter param) {
  capi::Guard g(capi::apiMutex());
  Param* q = samplerParam(param);
  if (!q) return;
  TextureBinding& t = state().textures[q->handle];
  t.enabled = true;
  bindUnit(*q, t.texture);
}

void cgGLDisableTextureParameter(CGparameter param) {
  capi::Guard g(capi::apiMutex());
  Param* q = samplerParam(param);
  if (!q) return;
  state().textures[q->handle].enabled = false;
  bindUnit(*q, 0);
}

GLenum cgGLGetTextureEnum(CGparameter param) {
  capi::Guard g(capi::apiMutex());
  Param* q = samplerParam(param);
  return q ? GLenum(GL_TEXTURE0 + textureUnit(*q->program, q->sampler)) : GLenum(GL_INVALID_OPERATION);
}

void cgGLSetManageTextureParameters(CGcontext ctx, CGbool flag) {
  capi::Guard g(capi::apiMutex());
  capi::Context* c = capi::findContext(ctx);
  if (c) state().manageTextures[c->handle] = flag != CG_FALSE;
}

CGbool cgGLGetManageTextureParameters(CGcontext ctx) {
  capi::Guard g(capi::apiMutex());
  capi::Context* c = capi::findContext(ctx);
  if (!c) return CG_FALSE;
  auto it = state().manageTextures.find(c->handle);
  return it == state().manageTextures.end() || it->second ? CG_TRUE : CG_FALSE;
}

void cgGLSetupSampler(CGparameter param, GLuint texobj) {
  // The texture, without an effect's sampler_state (cgvk applies none on GL).
  cgGLSetTextureParameter(param, texobj);
}

}  // extern "C"
