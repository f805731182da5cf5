// The texture functions: tex1D, tex2D, tex3D, texCUBE, texRECT, each with
// proj, lod, bias and grad forms, and the shadow forms whose coordinate
// carries the depth reference (Cg 3.1 standard library, "Texture map
// functions"). Each returns a float4, but texNDsize(s, lod), which returns
// the level's size as an int3 (width, height, depth; 0 where the sampler
// has no such dimension).
#include <cstring>

#include "sema/sema_impl.h"

namespace cgvk {

namespace {

struct TexDim {
  const char* name;
  SamplerDim dim;
  uint32_t coords;  // coordinate components of a plain lookup, an array's layer counted
  bool arrayed;
  uint32_t place() const { return coords - (arrayed ? 1 : 0); }  // the layer not counted: offsets, derivatives
};

const TexDim kDims[] = {
#define SAMPLER_DIM(id, suffix, imageDim, arrayed, coords, sizeDims) {suffix, SamplerDim::id, coords, arrayed != 0},
#include "sampler_dims.def"
#undef SAMPLER_DIM
};

struct TexSuffix {
  const char* name;
  TexForm form;
};

const TexSuffix kSuffixes[] = {{"", TexForm::Plain},    {"proj", TexForm::Proj}, {"lod", TexForm::Lod},
                               {"bias", TexForm::Bias},  {"grad", TexForm::Grad}, {"fetch", TexForm::Fetch},
                               {"size", TexForm::Size}};

}  // namespace

bool Checker::resolveTexture(Expr* e) {
  std::string_view n = e->name;
  if (n.compare(0, 3, "tex") != 0) return false;
  const TexDim* dim = nullptr;
  const TexSuffix* suffix = nullptr;
  for (const TexDim& d : kDims) {
    size_t len = std::strlen(d.name);
    if (n.compare(3, len, d.name) != 0) continue;
    for (const TexSuffix& s : kSuffixes)
      if (n.substr(3 + len) == s.name) dim = &d, suffix = &s;
  }
  if (!dim) return false;

  auto fail = [&](const std::string& why) {
    diags_.report(DiagId::NoOverload, e->loc, "no compatible overloaded function for '" + std::string(n) + "': " + why, e->length);
    e->type = types_.error();
    return true;
  };
  size_t argc = e->operands.size();
  if (argc < 2) return fail(suffix->form == TexForm::Size ? "it takes (sampler, int lod)" : "it takes a sampler and a coordinate");
  const Type* st = e->operands[0]->type;
  if (st->kind != TypeKind::Sampler || st->dim != dim->dim)
    return fail("the first argument must be a 'sampler" + std::string(dim->name) + "', not '" + st->name + "'");
  for (size_t i = 1; i < argc; ++i)
    if (!e->operands[i]->type->isNumeric() || e->operands[i]->type->kind == TypeKind::Matrix)
      return fail("coordinates must be float scalars or vectors");
  if (suffix->form == TexForm::Size) {
    if (argc != 2 || !e->operands[1]->type->isScalarLike()) return fail("it takes (sampler, int lod)");
    e->operands[1] = convert(std::move(e->operands[1]), types_.scalar(ScalarKind::Int), "a level of detail");
    e->callKind = CallKind::Builtin;
    e->builtin = static_cast<uint16_t>(BuiltinFn::Texture);
    e->texForm = static_cast<uint8_t>(TexForm::Size);
    e->type = types_.vector(ScalarKind::Int, 3);
    return true;
  }

  uint32_t c = e->operands[1]->type->components();
  uint32_t want = dim->coords;
  TexForm form = suffix->form;
  bool fetch = form == TexForm::Fetch;
  // A trailing integer argument is a texel offset (Cg 2.2's offset forms).
  size_t base = form == TexForm::Grad || (form == TexForm::Plain && argc >= 4) ? 4 : 2;
  bool offset = argc == base + 1 && !e->operands[argc - 1]->type->isFloatLike();
  if (offset && e->operands[argc - 1]->type->components() > dim->place())
    return fail("the texel offset has too many components");
  if (dim->arrayed && form == TexForm::Proj) {
    diags_.report(DiagId::UnsupportedFeature, e->loc,
                  "'" + std::string(n) + "': projective lookups of texture arrays are not supported (SPIR-V has none; "
                  "divide the coordinate, not the layer, and call tex" + std::string(dim->name) + ")",
                  e->length);
    e->type = types_.error();
    return true;
  }
  if (offset && dim->dim == SamplerDim::Cube) return fail("cube maps take no texel offset");
  size_t lookupArgs = offset ? argc - 1 : argc;
  bool shadow = false;
  switch (form) {
    case TexForm::Plain:
      if (lookupArgs == 4) {  // tex2D(s, uv, dx, dy): explicit derivatives
        form = TexForm::Grad;
        if (c == want + 1 && dim->dim != SamplerDim::Dim3D) shadow = true;
        else if (c != want) return fail("the coordinate needs " + std::to_string(want) + " components");
        break;
      }
      if (lookupArgs != 2) return fail("it takes (sampler, coordinate[, ddx, ddy][, offset])");
      if (c == want + 1 && dim->dim != SamplerDim::Dim3D) shadow = true;
      else if (c != want) return fail("the coordinate needs " + std::to_string(want) + " components");
      break;
    case TexForm::Proj:
      if (lookupArgs != 2) return fail("it takes (sampler, coordinate[, offset])");
      // (s, t, r, q) on a 2D sampler: a depth compare if the sampler is a shadow
      // map (used with a plain compare lookup too), else a projective colour
      // lookup of (s, t, q) as OpenGL did for colour textures. Lowering decides.
      if (c == want + 2 && dim->dim != SamplerDim::Dim3D && dim->dim != SamplerDim::Cube) break;
      if (c != want + 1) return fail("the coordinate needs " + std::to_string(want + 1) + " components");
      break;
    case TexForm::Lod:
    case TexForm::Bias:
      if (lookupArgs != 2 || c != 4) return fail("it takes (sampler, float4[, offset]) with the level in w");
      break;
    case TexForm::Grad:
      if (lookupArgs != 4) return fail("it takes (sampler, coordinate, ddx, ddy[, offset])");
      if (c == want + 1 && dim->dim != SamplerDim::Dim3D) shadow = true;
      else if (c != want) return fail("the coordinate needs " + std::to_string(want) + " components");
      break;
    case TexForm::Size:
      break;  // handled above
    case TexForm::Fetch:
      // texNDfetch(s, int4 xyzw): integer texel coordinates, the level in w.
      if (lookupArgs != 2 || c != 4 || e->operands[1]->type->isFloatLike())
        return fail("it takes (sampler, int4[, offset]) with the level in w");
      if (dim->dim == SamplerDim::Cube) return fail("cube maps cannot be fetched by texel");
      break;
  }
  if (form == TexForm::Grad)
    for (size_t i = 2; i < 4; ++i)
      if (e->operands[i]->type->components() != dim->place())
        return fail("the derivatives need " + std::to_string(dim->place()) + " components");

  // The sampler must be a variable: depth-compare use changes its type.
  const Expr* s = e->operands[0].get();
  if (shadow) {
    if (s->kind != ExprKind::Name || !s->var)
      return fail("a depth-compare lookup needs a sampler variable");
    s->var->shadowSampler = true;
  }
  for (size_t i = 1; i < lookupArgs; ++i) {
    ScalarKind k = fetch && i == 1 ? ScalarKind::Int : ScalarKind::Float;
    const Type* to = types_.withScalar(e->operands[i]->type, k);  // before the move
    e->operands[i] = convert(std::move(e->operands[i]), to, "a texture coordinate");
  }
  if (offset) {
    uint32_t n = dim->place();
    const Type* ot = n == 1 ? types_.scalar(ScalarKind::Int) : types_.vector(ScalarKind::Int, n);
    e->operands[argc - 1] = convert(std::move(e->operands[argc - 1]), ot, "a texel offset");
  }
  e->texOffset = offset;
  e->callKind = CallKind::Builtin;
  e->builtin = static_cast<uint16_t>(BuiltinFn::Texture);
  e->texForm = static_cast<uint8_t>(form);
  e->texShadow = shadow;
  e->type = types_.vector(ScalarKind::Float, 4);
  return true;
}

}  // namespace cgvk
