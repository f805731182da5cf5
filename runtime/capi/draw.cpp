// Cg/cgVK.h: drawing a vertex+fragment pair (or a combined program's
// vertex, tessellation, geometry and fragment domains) into the context's
// framebuffer and reading its pixels, over cgvk::RenderProgram
// (runtime/render); and drawing with an effect pass's programs and render
// state (cgVKDrawPass).
//
// A vertex program keeps one RenderProgram per geometry and fragment
// program it was drawn with (DrawPair), made at the first draw; later draws
// send it only the uniforms, inputs and textures whose stamps changed. A
// uniform or sampler that several programs declare by one name is one
// binding in the RenderProgram, so of their values the one set last is sent.
#include <algorithm>
#include <cstring>

#include "Cg/cgVK.h"
#include "capi/state.h"
#include "capi/upload.h"

namespace cgvk::capi {
namespace {

// The largest framebuffer or texture side: Vulkan guarantees 4096 for 2D
// images (maxImageDimension2D); lavapipe and desktop GPUs allow 16384.
constexpr int kMaxImageSide = 16384;

// The primitives of a draw, and the geometry program input each feeds
// (CG_PATCH feeds tessellation programs, never a geometry program).
struct PrimitiveEntry {
  CGenum cg;
  Primitive primitive;
  InputPrimitive reads;
  const char* name;
};
constexpr PrimitiveEntry kPrimitives[] = {
    {CG_TRIANGLE, Primitive::Triangles, InputPrimitive::Triangle, "CG_TRIANGLE"},
    {CG_LINE, Primitive::Lines, InputPrimitive::Line, "CG_LINE"},
    {CG_POINT, Primitive::Points, InputPrimitive::Point, "CG_POINT"},
    {CG_LINE_ADJ, Primitive::LinesAdjacency, InputPrimitive::LineAdj, "CG_LINE_ADJ"},
    {CG_TRIANGLE_ADJ, Primitive::TrianglesAdjacency, InputPrimitive::TriangleAdj, "CG_TRIANGLE_ADJ"},
    {CG_PATCH, Primitive::Patches, InputPrimitive::Triangle, "CG_PATCH"}};

bool checkSize(int width, int height, const char* what, Context* ctx) {
  if (width >= 1 && height >= 1 && width <= kMaxImageSide && height <= kMaxImageSide) return true;
  setError(CG_INVALID_PARAMETER_ERROR,
           std::string(what) + " of " + std::to_string(width) + " x " + std::to_string(height) +
               " pixels: each side must be 1 to " + std::to_string(kMaxImageSide),
           ctx);
  return false;
}

// The sampler leaf behind `handle` that can take a texture, or nullptr
// with the error recorded.
Param* textureParam(CGparameter handle) {
  Param* q = findParam(handle);
  if (!q) return nullptr;
  Context* ctx = q->program->context;
  if (q->shape != Param::Shape::Leaf || q->role != Param::Role::Sampler) {
    setError(CG_INVALID_PARAMETER_TYPE_ERROR, q->name + " is not a sampler: only samplers take textures", ctx);
    return nullptr;
  }
  return q;
}

// `layers` pictures of width x height texels, one after another in `rgba`.
// Whether they fit the sampler (six square faces for a samplerCUBE, one row
// for a sampler1D, ...) is checked when a draw binds them.
template <typename T>
void setTexture(CGparameter param, int width, int height, int layers, const T* rgba, float scale) {
  Guard g(apiMutex());
  Param* q = textureParam(param);
  if (!q) return;
  Context* ctx = q->program->context;
  if (!checkSize(width, height, "a texture", ctx)) return;
  if (layers < 1 || layers > 2048) {
    setError(CG_INVALID_SIZE_ERROR, "a texture has 1 to 2048 layers; " + std::to_string(layers) + " given", ctx);
    return;
  }
  if (!rgba) {
    setError(CG_INVALID_POINTER_ERROR, "the texel pointer is NULL", ctx);
    return;
  }
  guarded(ctx, [&] {
    TextureData texture{{}, nextStamp(), q->program->textures[size_t(q->sampler)].sampling};
    const size_t texels = size_t(width) * size_t(height) * 4;
    for (int layer = 0; layer < layers; ++layer) {
      Image picture{uint32_t(width), uint32_t(height)};
      std::vector<float>& out = picture.data();
      const T* in = rgba + texels * size_t(layer);
      for (size_t i = 0; i < out.size(); ++i) out[i] = float(in[i]) * scale;
      texture.pictures.push_back(std::move(picture));
    }
    q->program->textures[size_t(q->sampler)] = std::move(texture);
    if (isEffectParameter(*q)) shareEffectValue(*q);
  });
}

// Of program `p`'s uniforms, those that `other` also declares, mapped to
// the index there.
std::map<size_t, size_t> sharedUniforms(const Program& p, const Program& other) {
  std::map<std::string_view, size_t> theirs;
  for (size_t i = 0; i < other.reflection().uniforms.size(); ++i) theirs[other.reflection().uniforms[i].path] = i;
  std::map<size_t, size_t> shared;
  for (size_t i = 0; i < p.reflection().uniforms.size(); ++i) {
    auto it = theirs.find(p.reflection().uniforms[i].path);
    if (it != theirs.end()) shared[i] = it->second;
  }
  return shared;
}

// The programs of one draw: vertex, tessellation control and evaluation
// (or none), geometry (or none) and fragment.
struct DrawStages {
  Program* vertex = nullptr;
  Program* tessControl = nullptr;
  Program* tessEval = nullptr;
  Program* geometry = nullptr;
  Program* fragment = nullptr;
  bool tessellated() const { return tessControl != nullptr; }
  std::vector<const Program*> all() const {
    std::vector<const Program*> list;
    for (const Program* p : {vertex, tessControl, tessEval, geometry, fragment})
      if (p) list.push_back(p);
    return list;
  }
};

// Sends `p`'s uniforms to the draw, leaving out those whose namesake in
// another program of it was set later.
void sendDrawUniforms(const Program& p, const DrawStages& stages, RenderProgram& render, Uploaded& held) {
  std::vector<std::pair<const Program*, std::map<size_t, size_t>>> shared;
  for (const Program* other : stages.all())
    if (other != &p) shared.emplace_back(other, sharedUniforms(p, *other));
  sendUniforms(p, render, held, [&](size_t i) {
    for (const auto& [other, map] : shared) {
      auto it = map.find(i);
      if (it != map.end() && other->valueStamps[it->second] > p.valueStamps[i]) return true;
    }
    return false;
  });
}

// Sends `p`'s textures set since the draw's last one, the same way.
void sendTextures(const Program& p, const DrawStages& stages, RenderProgram& render, Uploaded& held) {
  const auto& samplers = p.reflection().samplers;
  held.textures.resize(samplers.size(), 0);
  for (size_t i = 0; i < samplers.size(); ++i) {
    const TextureData& t = p.textures[i];
    if (t.stamp == held.textures[i]) continue;
    bool newerThere = false;
    for (const Program* other : stages.all()) {
      if (other == &p) continue;
      const auto& theirs = other->reflection().samplers;
      for (size_t j = 0; j < theirs.size(); ++j)
        newerThere = newerThere || (theirs[j].path == samplers[i].path && other->textures[j].stamp > t.stamp);
    }
    if (newerThere) continue;
    render.setTexture(samplers[i].path, t.pictures, t.sampling);
    held.textures[i] = t.stamp;
  }
}

// The draw of `s`, made at its first draw (or again when the framebuffer
// format changed), kept by the vertex program.
DrawPair& pairFor(const DrawStages& s) {
  Program& v = *s.vertex;
  Context& ctx = *v.context;
  std::unique_ptr<DrawPair>& slot = v.pairs[{s.geometry ? s.geometry->handle : 0, s.fragment->handle}];
  if (slot && slot->format == ctx.format) return *slot;
  slot.reset();
  const std::shared_ptr<Device>& device = contextDevice(ctx);
  CompileOptions options = v.compileOptions;
  options.vertexMode = VertexOutputMode::Graphics;
  CompileResult vertex = cgvk::compile(v.source, v.fileName, options);
  if (!vertex.ok() || hasErrors(vertex.diagnostics))
    throw Error("the vertex program does not compile for drawing:\n" +
                renderDiagnostics(vertex.diagnostics, DiagnosticFormat::Cgc));
  RenderOptions render;
  render.color = ctx.format == CG_VK_RGBA32F ? ColorFormat::RGBA32F : ColorFormat::RGBA8;
  auto pair = std::make_unique<DrawPair>();
  if (s.tessellated()) {
    RenderStages stages;
    stages.vertex = std::move(vertex);
    stages.tessControl = s.tessControl->result;
    stages.tessEval = s.tessEval->result;
    if (s.geometry) stages.geometry = s.geometry->result;
    stages.fragment = s.fragment->result;
    pair->render = RenderProgram::fromCompiled(device, std::move(stages), render);
  } else {
    pair->render = s.geometry ? RenderProgram::fromCompiled(device, std::move(vertex), s.geometry->result,
                                                            s.fragment->result, render)
                              : RenderProgram::fromCompiled(device, std::move(vertex), s.fragment->result, render);
  }
  pair->format = ctx.format;
  slot = std::move(pair);
  return *slot;
}

// Checks a program named in a draw: compiled, of the stage it is drawn as.
bool drawable(Program& p, Stage stage) {
  if (!ensureCompiled(p)) {
    if (!p.compiled)
      setError(CG_PROGRAM_NOT_LOADED_ERROR, "the program is not compiled: call cgCompileProgram", p.context);
    return false;
  }
  if (p.reflection().stage == stage) return true;
  setError(CG_INVALID_PROFILE_ERROR,
           stage == Stage::Vertex ? "the first program of a draw must be a vertex program (spirvv) or a combined "
                                    "program with one"
                                  : "the second program of a draw must be a fragment program (spirvf)",
           p.context);
  return false;
}

// The programs that cgVKDrawPrograms's two arguments name: a vertex
// program and a fragment program, or a combined program (its vertex,
// tessellation, geometry and fragment domains) and NULL, or a combined
// program without a fragment domain and a fragment program. False, with the
// error recorded, for any other set.
bool drawStages(CGprogram first, CGprogram second, DrawStages* s) {
  Program* v = findProgram(first);
  if (!v) return false;
  Context* ctx = v->context;
  if (v->isCombined()) {
    s->vertex = domainOf(*v, Stage::Vertex);
    s->tessControl = domainOf(*v, Stage::TessControl);
    s->tessEval = domainOf(*v, Stage::TessEval);
    s->geometry = domainOf(*v, Stage::Geometry);
    s->fragment = domainOf(*v, Stage::Fragment);
    if (!s->vertex) {
      setError(CG_INVALID_PROFILE_ERROR, "the combined program has no vertex domain program to draw with", ctx);
      return false;
    }
    if (!s->tessControl != !s->tessEval) {
      setError(CG_INVALID_PROFILE_ERROR,
               std::string("the combined program has a tessellation ") +
                   (s->tessControl ? "control program (spirvtc) but no evaluation program (spirvte)"
                                   : "evaluation program (spirvte) but no control program (spirvtc)") +
                   ": tessellation takes both",
               ctx);
      return false;
    }
    if (s->fragment && second) {
      setError(CG_INVALID_PARAMETER_ERROR,
               "the combined program has a fragment domain program: pass NULL as the fragment program", ctx);
      return false;
    }
    if (s->fragment) return true;
    if (!second) {
      setError(CG_INVALID_PARAMETER_ERROR,
               "the combined program has no fragment domain program: name a fragment program to draw with", ctx);
      return false;
    }
  } else {
    s->vertex = v;
  }
  Program* f = findProgram(second);
  if (!f) return false;
  if (f->context != ctx) {
    setError(CG_INVALID_PARAMETER_ERROR, "the vertex and fragment programs belong to different contexts", ctx);
    return false;
  }
  if (f->isCombined()) {
    setError(CG_INVALID_PROFILE_ERROR,
             "the second program of a draw must be a fragment program (spirvf); a combined program goes first", ctx);
    return false;
  }
  s->fragment = f;
  return drawable(*s->vertex, Stage::Vertex) && drawable(*f, Stage::Fragment);
}

// Whether `count` vertices of `primitive` may feed the draw's stages; if
// not, records the error. After tessellation programs the runtime checks
// that a geometry program reads the primitives the tessellator makes.
bool primitiveFits(const DrawStages& s, Primitive primitive, CGenum cg, int count) {
  Context* ctx = s.vertex->context;
  if (s.tessellated()) {
    const uint32_t n = s.tessControl->reflection().patchVertices;
    if (primitive != Primitive::Patches) {
      setError(CG_INVALID_ENUMERANT_ERROR,
               "a draw with tessellation programs takes CG_PATCH (patches of the control program's " +
                   std::to_string(n) + " control points)",
               ctx);
      return false;
    }
    if (count % int(n) != 0) {
      setError(CG_INVALID_PARAMETER_ERROR,
               "patches of " + std::to_string(n) + " control points (PATCH_" + std::to_string(n) +
                   ") take a multiple of " + std::to_string(n) + " vertices; " + std::to_string(count) + " given",
               ctx);
      return false;
    }
    return true;
  }
  if (primitive == Primitive::Patches) {
    setError(CG_INVALID_ENUMERANT_ERROR,
             "CG_PATCH feeds tessellation programs: draw it with a combined program that has a control (spirvtc) "
             "and an evaluation (spirvte) program",
             ctx);
    return false;
  }
  if (s.geometry) {
    const InputPrimitive reads = s.geometry->reflection().inputPrimitive;
    for (const PrimitiveEntry& e : kPrimitives)
      if (e.primitive != Primitive::Patches && e.reads == reads && e.primitive != primitive) {
        setError(CG_INVALID_ENUMERANT_ERROR,
                 std::string("the geometry program reads ") + primitiveName(reads) + " primitives: draw it with " +
                     e.name,
                 ctx);
        return false;
      }
    return true;
  }
  if (cg == CG_LINE_ADJ || cg == CG_TRIANGLE_ADJ) {
    setError(CG_INVALID_ENUMERANT_ERROR,
             "CG_LINE_ADJ and CG_TRIANGLE_ADJ feed a geometry program: draw them with a combined program that has one",
             ctx);
    return false;
  }
  return true;
}

// Draws the picture of `render` into the context's framebuffer: into a
// fresh one (auto-clear), or onto the target that holds the last picture.
void drawPicture(Context& ctx, RenderProgram& render, Primitive primitive, uint32_t count, bool hadPicture) {
  const uint32_t w = uint32_t(ctx.width), h = uint32_t(ctx.height);
  if (ctx.autoClear) {
    ctx.picture = render.draw(primitive, count, w, h, ctx.clear);
    ctx.targetHolds = false;
    return;
  }
  const ColorFormat format = ctx.format == CG_VK_RGBA32F ? ColorFormat::RGBA32F : ColorFormat::RGBA8;
  if (!ctx.targetHolds) {
    // The picture so far (an auto-cleared draw's, or cgVKClear's colour) is
    // what the draw goes onto; without one the target is cleared.
    if (hadPicture && ctx.picture.width() == w && ctx.picture.height() == h) {
      ctx.target = RenderTarget::fromImage(render.device(), ctx.picture, format);
      render.drawOnto(*ctx.target, primitive, count);
    } else {
      ctx.target = RenderTarget::create(render.device(), w, h, format);
      render.drawInto(*ctx.target, primitive, count, ctx.clear);
    }
  } else {
    render.drawOnto(*ctx.target, primitive, count);
  }
  ctx.targetHolds = true;
  ctx.picture = ctx.target->read();
}

void drawWith(DrawStages& stages, int count, const unsigned int* indices, bool indexed, CGenum primitive,
              const RenderState& state) {
  Program* v = stages.vertex;
  Context* ctx = v->context;
  const PrimitiveEntry* prim = nullptr;
  for (const PrimitiveEntry& e : kPrimitives) prim = e.cg == primitive ? &e : prim;
  if (!prim) {
    setError(CG_INVALID_ENUMERANT_ERROR,
             "the primitive must be CG_TRIANGLE, CG_LINE or CG_POINT (or, for a geometry program, CG_TRIANGLE_ADJ or "
             "CG_LINE_ADJ; for tessellation programs, CG_PATCH)",
             ctx);
    return;
  }
  if (count < 1) {
    setError(CG_INVALID_PARAMETER_ERROR,
             std::string(indexed ? "the index count " : "the vertex count ") + std::to_string(count) +
                 " is less than 1",
             ctx);
    return;
  }
  if (!primitiveFits(stages, prim->primitive, primitive, count)) return;
  if (indexed && !indices) {
    setError(CG_INVALID_POINTER_ERROR, "the index pointer is NULL", ctx);
    return;
  }
  if (ctx->width == 0) {
    setError(CG_INVALID_PARAMETER_ERROR, "the context has no framebuffer: call cgVKSetFramebufferSize", ctx);
    return;
  }
  if (!inputsBound(*v)) return;
  for (const Program* p : stages.all())
    for (size_t i = 0; i < p->textures.size(); ++i)
      if (p->textures[i].stamp == 0) {
        setError(CG_INVALID_PARAMETER_ERROR,
                 "sampler " + p->reflection().samplers[i].path + " has no texture: set it with cgVKSetTextureParameter",
                 ctx);
        return;
      }
  const uint32_t vertices = indexed ? *std::max_element(indices, indices + count) + 1u : uint32_t(count);
  const bool hadPicture = ctx->havePicture;
  ctx->havePicture = false;
  guarded(ctx, [&] {
    DrawPair& pair = pairFor(stages);
    RenderProgram& render = *pair.render;
    render.setIndices(indexed ? std::span<const uint32_t>(indices, size_t(count)) : std::span<const uint32_t>());
    const std::pair<Program*, Uploaded*> held[] = {{stages.vertex, &pair.vertex},
                                                   {stages.tessControl, &pair.tessControl},
                                                   {stages.tessEval, &pair.tessEval},
                                                   {stages.geometry, &pair.geometry},
                                                   {stages.fragment, &pair.fragment}};
    for (const auto& [p, uploaded] : held) {
      if (!p) continue;
      sendDrawUniforms(*p, stages, render, *uploaded);
      sendTextures(*p, stages, render, *uploaded);
      sendBuffers(*p, p->reflection().stage, render, *uploaded);
    }
    sendInputs(*v, render, pair.vertex, vertices);
    render.setRenderState(state);
    drawPicture(*ctx, render, prim->primitive, uint32_t(count), hadPicture);
    ctx->havePicture = true;
  });
}

void draw(CGprogram vertex, CGprogram fragment, int count, const unsigned int* indices, bool indexed,
          CGenum primitive) {
  DrawStages stages;
  if (drawStages(vertex, fragment, &stages)) drawWith(stages, count, indices, indexed, primitive, RenderState{});
}

// The programs of a pass (cgGetPassProgram's), each compiled, or false
// with the error recorded.
bool passStages(Pass& pass, DrawStages* s) {
  Effect& e = *pass.technique->effect;
  Context* ctx = e.context;
  if (ctx->currentPass != &pass) {
    setError(CG_INVALID_PARAMETER_ERROR, "the pass is not the current one: call cgSetPassState first", ctx);
    return false;
  }
  const std::pair<effects::Domain, Program**> domains[] = {{effects::Domain::Vertex, &s->vertex},
                                                           {effects::Domain::Geometry, &s->geometry},
                                                           {effects::Domain::Fragment, &s->fragment}};
  for (const auto& [domain, slot] : domains) {
    const int k = passStatement(pass, domain);
    if (k < 0) continue;
    Program* p = effectProgram(e, size_t(k));
    if (!p || !ensureCompiled(*p)) {
      setError(CG_INVALID_PROGRAM_HANDLE_ERROR,
               std::string("the pass's ") + effects::domainName(domain) + " program does not compile", ctx);
      return false;
    }
    *slot = p;
  }
  if (!s->vertex || !s->fragment) {
    setError(CG_INVALID_PROGRAM_HANDLE_ERROR,
             std::string("the pass has no ") + (s->vertex ? "fragment" : "vertex") + " program to draw with", ctx);
    return false;
  }
  return true;
}

void drawPass(CGpass handle, int count, const unsigned int* indices, bool indexed, CGenum primitive) {
  Pass* pass = findPass(handle);
  if (!pass) return;
  DrawStages stages;
  if (passStages(*pass, &stages))
    drawWith(stages, count, indices, indexed, primitive, pass->technique->effect->context->passState);
}

// The context behind `context` with a picture to read into `data`, or nullptr.
Context* pictureContext(CGcontext context, const void* data) {
  Context* c = findContext(context);
  if (!c) return nullptr;
  if (!data) {
    setError(CG_INVALID_POINTER_ERROR, "the pixel pointer is NULL", c);
    return nullptr;
  }
  if (!c->havePicture) {
    setError(CG_INVALID_PARAMETER_ERROR, "there is no picture: draw with cgVKDrawPrograms first", c);
    return nullptr;
  }
  return c;
}

}  // namespace
}  // namespace cgvk::capi

using namespace cgvk;
using namespace cgvk::capi;

extern "C" {

void cgVKSetFramebufferSize(CGcontext context, int width, int height) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c || !checkSize(width, height, "a framebuffer", c)) return;
  c->width = width;
  c->height = height;
  c->havePicture = false;
  c->targetHolds = false;
}

void cgVKGetFramebufferSize(CGcontext context, int* width, int* height) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (width) *width = c ? c->width : 0;
  if (height) *height = c ? c->height : 0;
}

void cgVKSetFramebufferFormat(CGcontext context, CGVKenum format) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c) return;
  if (format != CG_VK_RGBA8 && format != CG_VK_RGBA32F) {
    setError(CG_INVALID_ENUMERANT_ERROR, "the framebuffer format must be CG_VK_RGBA8 or CG_VK_RGBA32F", c);
    return;
  }
  c->format = format;
  c->havePicture = false;
  c->targetHolds = false;
}

void cgVKSetAutoClear(CGcontext context, CGbool autoClear) {
  Guard g(apiMutex());
  if (Context* c = findContext(context)) c->autoClear = autoClear != CG_FALSE;
}

CGbool cgVKGetAutoClear(CGcontext context) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  return c && c->autoClear ? CG_TRUE : CG_FALSE;
}

void cgVKClear(CGcontext context) {
  Guard g(apiMutex());
  Context* c = findContext(context);
  if (!c) return;
  if (c->width == 0) {
    setError(CG_INVALID_PARAMETER_ERROR, "the context has no framebuffer: call cgVKSetFramebufferSize", c);
    return;
  }
  // The next draw onto the picture starts from this colour, depth 1 and stencil 0.
  c->picture = Image(uint32_t(c->width), uint32_t(c->height), c->clear);
  c->havePicture = true;
  c->targetHolds = false;
}

void cgVKSetClearColor(CGcontext context, float red, float green, float blue, float alpha) {
  Guard g(apiMutex());
  if (Context* c = findContext(context)) c->clear = {red, green, blue, alpha};
}

void cgVKSetTextureParameter(CGparameter param, int width, int height, const float* rgba) {
  setTexture(param, width, height, 1, rgba, 1.0f);
}

void cgVKSetTextureParameterub(CGparameter param, int width, int height, const unsigned char* rgba) {
  setTexture(param, width, height, 1, rgba, 1.0f / 255.0f);
}

void cgVKSetSamplerState(CGparameter param, CGVKenum filter, CGVKenum wrap, CGVKenum border) {
  Guard g(apiMutex());
  Param* q = textureParam(param);
  if (!q) return;
  Context* ctx = q->program->context;
  Sampling s;
  if (filter < CG_VK_LINEAR || filter > CG_VK_NEAREST_MIPMAP_NEAREST) {
    setError(CG_INVALID_ENUMERANT_ERROR,
             "the filter must be CG_VK_LINEAR, CG_VK_NEAREST, CG_VK_LINEAR_MIPMAP_LINEAR or CG_VK_NEAREST_MIPMAP_NEAREST",
             ctx);
    return;
  }
  s.filter = filter == CG_VK_NEAREST || filter == CG_VK_NEAREST_MIPMAP_NEAREST ? Filter::Nearest : Filter::Linear;
  s.mipmaps = filter == CG_VK_LINEAR_MIPMAP_LINEAR || filter == CG_VK_NEAREST_MIPMAP_NEAREST;
  if (wrap < CG_VK_REPEAT || wrap > CG_VK_MIRRORED_REPEAT) {
    setError(CG_INVALID_ENUMERANT_ERROR,
             "the wrap mode must be CG_VK_REPEAT, CG_VK_CLAMP_TO_EDGE, CG_VK_CLAMP_TO_BORDER or CG_VK_MIRRORED_REPEAT", ctx);
    return;
  }
  s.wrap = Wrap(wrap - CG_VK_REPEAT);  // the enumerants follow Wrap's order
  if (border < CG_VK_BORDER_TRANSPARENT_BLACK || border > CG_VK_BORDER_OPAQUE_WHITE) {
    setError(CG_INVALID_ENUMERANT_ERROR,
             "the border colour must be CG_VK_BORDER_TRANSPARENT_BLACK, CG_VK_BORDER_OPAQUE_BLACK or CG_VK_BORDER_OPAQUE_WHITE",
             ctx);
    return;
  }
  s.border = Border(border - CG_VK_BORDER_TRANSPARENT_BLACK);  // and Border's
  TextureData& t = q->program->textures[size_t(q->sampler)];
  t.sampling = s;
  if (t.stamp) t.stamp = nextStamp();  // the pictures go again, with the new state
  if (isEffectParameter(*q)) shareEffectValue(*q);
}

void cgVKSetTextureParameterLayers(CGparameter param, int width, int height, int layers, const float* rgba) {
  setTexture(param, width, height, layers, rgba, 1.0f);
}

void cgVKSetTextureParameterLayersub(CGparameter param, int width, int height, int layers, const unsigned char* rgba) {
  setTexture(param, width, height, layers, rgba, 1.0f / 255.0f);
}

void cgVKDrawPrograms(CGprogram vertex, CGprogram fragment, int vertexCount, CGenum primitive) {
  Guard g(apiMutex());
  draw(vertex, fragment, vertexCount, nullptr, false, primitive);
}

void cgVKDrawProgramsIndexed(CGprogram vertex, CGprogram fragment, int indexCount, const unsigned int* indices,
                             CGenum primitive) {
  Guard g(apiMutex());
  draw(vertex, fragment, indexCount, indices, true, primitive);
}

void cgVKDrawPass(CGpass pass, int vertexCount, CGenum primitive) {
  Guard g(apiMutex());
  drawPass(pass, vertexCount, nullptr, false, primitive);
}

void cgVKDrawPassIndexed(CGpass pass, int indexCount, const unsigned int* indices, CGenum primitive) {
  Guard g(apiMutex());
  drawPass(pass, indexCount, indices, true, primitive);
}

void cgVKReadPixels(CGcontext context, float* rgba) {
  Guard g(apiMutex());
  Context* c = pictureContext(context, rgba);
  if (!c) return;
  std::memcpy(rgba, c->picture.data().data(), c->picture.data().size() * sizeof(float));
}

void cgVKReadPixelsub(CGcontext context, unsigned char* rgba) {
  Guard g(apiMutex());
  Context* c = pictureContext(context, rgba);
  if (!c) return;
  for (uint32_t y = 0; y < c->picture.height(); ++y)
    for (uint32_t x = 0; x < c->picture.width(); ++x) {
      std::array<uint8_t, 4> p = c->picture.pixel8(x, y);
      std::memcpy(rgba + (size_t(y) * c->picture.width() + x) * 4, p.data(), 4);
    }
}

}  // extern "C"
