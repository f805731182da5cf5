// The texture functions in SPIR-V. Vertex programs have no implicit
// derivatives, so their plain and projective lookups read level 0. RECT
// samplers are 2D images addressed in texels: coordinates are divided by the
// level-0 size. Depth-compare lookups return (r, r, r, 1), as OpenGL's
// LUMINANCE depth-texture mode gave Cg programs.
#include "lower/lower_impl.h"

namespace cgvk {

const SamplerImage& samplerImage(SamplerDim d) {
  static const SamplerImage kImages[] = {
#define SAMPLER_DIM(id, suffix, imageDim, arrayed, coords, sizeDims) {spv::Dim##imageDim, arrayed != 0, coords, sizeDims},
#include "sampler_dims.def"
#undef SAMPLER_DIM
  };
  return kImages[static_cast<int>(d)];
}

uint32_t Lowerer::samplerTypeId(const Type* t, bool shadow) {
  if (!shadow) return typeId(t);
  const SamplerImage& image = samplerImage(t->dim);
  return b_.typeSampledImage(b_.typeImage(image.dim, true, image.arrayed));
}

namespace {
// The integer components of a constant expression (literals, constructors, conversions).
bool intConstants(const Expr* e, std::vector<int32_t>* out) {
  switch (e->kind) {
    case ExprKind::IntLit: out->push_back(static_cast<int32_t>(e->intValue)); return true;
    case ExprKind::Unary:
      if (e->op != Tok::Minus || !e->constant) return false;
      out->push_back(static_cast<int32_t>(e->constValue));
      return true;
    case ExprKind::Convert:
      if (e->operands[0]->type->components() != e->type->components()) return false;
      return intConstants(e->operands[0].get(), out);
    case ExprKind::Call:
      if (e->callKind != CallKind::Constructor) return false;
      for (auto& o : e->operands)
        if (!intConstants(o.get(), out)) return false;
      return true;
    default:
      if (!e->constant || e->type->components() != 1) return false;
      out->push_back(static_cast<int32_t>(e->constValue));
      return true;
  }
}
}  // namespace

// Components `comps` of v, a float scalar or vector of type vt.
uint32_t Lowerer::texPart(uint32_t v, const Type* vt, const std::vector<uint32_t>& comps) {
  if (vt->components() == 1) return v;
  const uint32_t f = b_.typeFloat();
  if (comps.size() == 1) return b_.value(spv::OpCompositeExtract, f, {v, comps[0]});
  std::vector<uint32_t> ops = {v, v};
  ops.insert(ops.end(), comps.begin(), comps.end());
  return b_.value(spv::OpVectorShuffle, b_.typeVector(f, static_cast<uint32_t>(comps.size())), ops);
}

uint32_t Lowerer::texVector(const std::vector<uint32_t>& parts) {
  if (parts.size() == 1) return parts[0];
  return b_.value(spv::OpCompositeConstruct, b_.typeVector(b_.typeFloat(), static_cast<uint32_t>(parts.size())),
                  parts);
}

namespace {
std::vector<uint32_t> range(uint32_t first, uint32_t count) {
  std::vector<uint32_t> r;
  for (uint32_t i = 0; i < count; ++i) r.push_back(first + i);
  return r;
}
}  // namespace

// The image of the sampler, for queries and fetches.
uint32_t Lowerer::texImage(const TextureCall& tc) {
  const SamplerImage& image = samplerImage(tc.dim);
  return b_.value(spv::OpImage, b_.typeImage(image.dim, tc.shadowMap, image.arrayed), {tc.si});
}

uint32_t Lowerer::texture(const Expr* e) {
  const Expr* se = e->operands[0].get();
  const Type* st = se->type;
  TextureCall tc;
  tc.e = e;
  tc.form = static_cast<TexForm>(e->texForm);
  tc.dim = st->dim;
  tc.rect = tc.dim == SamplerDim::Rect;
  tc.n = samplerImage(tc.dim).coords;
  // A projective lookup with the extra r component compares only on shadow maps.
  tc.shadowMap = se->var && se->var->shadowSampler;
  tc.projWithRef = tc.form == TexForm::Proj && e->operands[1]->type->components() == tc.n + 2;
  tc.shadow = e->texShadow || (tc.projWithRef && tc.shadowMap);
  tc.si = b_.value(spv::OpLoad, samplerTypeId(st, tc.shadowMap), {lvalue(se).pointer});
  tc.ct = e->operands[1]->type;
  tc.c = expr(e->operands[1].get());
  tc.v4 = b_.typeVector(b_.typeFloat(), 4);
  if (tc.form == TexForm::Size) return textureSize(tc);
  if (tc.rect) textureRectCoordinate(tc);
  tc.zero = b_.constFloat(0);  // level 0 where there are no derivatives
  textureOffset(tc);
  switch (tc.form) {
    case TexForm::Plain: return texturePlain(tc);
    case TexForm::Proj: return textureProj(tc);
    case TexForm::Lod:
    case TexForm::Bias: return textureLevel(tc);
    case TexForm::Grad: return textureGrad(tc);
    case TexForm::Fetch: return textureFetch(tc);
    case TexForm::Size: break;  // above
  }
  return b_.constNull(tc.v4);
}

// (width, height, depth) of level c, 0 past the sampler's dimensions.
uint32_t Lowerer::textureSize(const TextureCall& tc) {
  b_.capability(spv::CapabilityImageQuery);
  uint32_t img = texImage(tc);
  const uint32_t ii = b_.typeInt(true), dims = samplerImage(tc.dim).sizeDims;
  uint32_t size = b_.value(spv::OpImageQuerySizeLod, dims == 1 ? ii : b_.typeVector(ii, dims), {img, tc.c});
  std::vector<uint32_t> parts;
  for (uint32_t i = 0; i < 3; ++i)
    parts.push_back(i >= dims ? b_.constInt(0) : dims == 1 ? size : b_.value(spv::OpCompositeExtract, ii, {size, i}));
  return b_.value(spv::OpCompositeConstruct, b_.typeVector(ii, 3), parts);
}

// texRECT: texel coordinates to normalized ones (x and y only).
void Lowerer::textureRectCoordinate(TextureCall& tc) {
  const uint32_t f = b_.typeFloat();
  b_.capability(spv::CapabilityImageQuery);
  uint32_t img = texImage(tc);  // RECT's image is 2D
  uint32_t iv2 = b_.typeVector(b_.typeInt(true), 2);
  uint32_t size = b_.value(spv::OpImageQuerySizeLod, iv2, {img, b_.constInt(0)});
  uint32_t fsize = b_.value(spv::OpConvertSToF, b_.typeVector(f, 2), {size});
  uint32_t xy = b_.value(spv::OpFDiv, b_.typeVector(f, 2), {texPart(tc.c, tc.ct, {0, 1}), fsize});
  std::vector<uint32_t> parts = {b_.value(spv::OpCompositeExtract, f, {xy, 0}), b_.value(spv::OpCompositeExtract, f, {xy, 1})};
  for (uint32_t i = 2; i < tc.ct->components(); ++i) parts.push_back(b_.value(spv::OpCompositeExtract, f, {tc.c, i}));
  tc.c = texVector(parts);
}

// A texel offset: ConstOffset when constant. Vulkan allows only constant
// offsets on sampling, so any other is added to the coordinate in texels of
// level 0 (fetches take Offset-free integer coordinates the same way).
void Lowerer::textureOffset(TextureCall& tc) {
  const Expr* e = tc.e;
  if (!e->texOffset) return;
  const Expr* oe = e->operands.back().get();
  std::vector<int32_t> k;
  if (intConstants(oe, &k) && k.size() == oe->type->components()) {
    std::vector<uint32_t> ids;
    for (int32_t v : k) ids.push_back(b_.constInt(v));
    tc.offsetId = ids.size() == 1 ? ids[0] : b_.constComposite(typeId(oe->type), ids);
    tc.offsetMask = spv::ImageOperandsConstOffsetMask;
    return;
  }
  tc.dynamicOffset = expr(oe);
  if (samplerImage(tc.dim).arrayed) {
    diags_.report(DiagId::UnsupportedFeature, oe->loc,
                  "a texel offset of a texture array lookup must be a constant (SPIR-V's ConstOffset)", oe->length);
    failed_ = true;
    return;
  }
  if (tc.form == TexForm::Fetch || tc.dim == SamplerDim::Cube) return;
  const uint32_t f = b_.typeFloat(), n = tc.n;
  b_.capability(spv::CapabilityImageQuery);
  uint32_t img = texImage(tc);
  uint32_t ii = b_.typeInt(true);
  uint32_t sizeT = n == 1 ? ii : b_.typeVector(ii, n);
  uint32_t fT = n == 1 ? f : b_.typeVector(f, n);
  uint32_t size = b_.value(spv::OpConvertSToF, fT, {b_.value(spv::OpImageQuerySizeLod, sizeT, {img, b_.constInt(0)})});
  uint32_t delta = b_.value(spv::OpFDiv, fT, {b_.value(spv::OpConvertSToF, fT, {tc.dynamicOffset}), size});
  if (tc.form == TexForm::Proj) {  // the offset applies after the division by q
    uint32_t q = b_.value(spv::OpCompositeExtract, f, {tc.c, tc.ct->components() - 1});
    delta = n == 1 ? b_.value(spv::OpFMul, f, {delta, q}) : b_.value(spv::OpVectorTimesScalar, fT, {delta, q});
  }
  uint32_t moved = b_.value(spv::OpFAdd, fT, {texPart(tc.c, tc.ct, range(0, n)), delta});
  std::vector<uint32_t> parts;
  for (uint32_t i = 0; i < n; ++i) parts.push_back(n == 1 ? moved : b_.value(spv::OpCompositeExtract, f, {moved, i}));
  for (uint32_t i = n; i < tc.ct->components(); ++i) parts.push_back(b_.value(spv::OpCompositeExtract, f, {tc.c, i}));
  tc.c = texVector(parts);
}

// One OpImageSample*: projective or not, with a depth reference or not;
// implicit LOD in fragment programs unless `mask` gives Lod or Grad, else
// level 0 (vertex programs have no derivatives).
uint32_t Lowerer::textureSample(const TextureCall& tc, bool proj, uint32_t coord, uint32_t dref, uint32_t mask,
                                std::vector<uint32_t> extra) {
  const uint32_t explicitMask = spv::ImageOperandsLodMask | spv::ImageOperandsGradMask;
  bool implicit = iface_.stage == Stage::Fragment && !(mask & explicitMask);
  if (!implicit && !(mask & explicitMask)) {
    mask |= spv::ImageOperandsLodMask;
    extra = {tc.zero};
  }
  if (tc.offsetId) {
    mask |= tc.offsetMask;
    extra.push_back(tc.offsetId);
  }
  std::vector<uint32_t> ops = {tc.si, coord};
  if (dref) ops.push_back(dref);
  if (mask) {
    ops.push_back(mask);
    ops.insert(ops.end(), extra.begin(), extra.end());
  }
  spv::Op o;
  if (dref) o = proj ? (implicit ? spv::OpImageSampleProjDrefImplicitLod : spv::OpImageSampleProjDrefExplicitLod)
                     : (implicit ? spv::OpImageSampleDrefImplicitLod : spv::OpImageSampleDrefExplicitLod);
  else o = proj ? (implicit ? spv::OpImageSampleProjImplicitLod : spv::OpImageSampleProjExplicitLod)
                : (implicit ? spv::OpImageSampleImplicitLod : spv::OpImageSampleExplicitLod);
  uint32_t r = b_.value(o, dref ? b_.typeFloat() : tc.v4, ops);
  if (!dref) return r;
  return b_.value(spv::OpCompositeConstruct, tc.v4, {r, r, r, b_.constFloat(1)});
}

// texND(s, c): a depth compare where c carries the reference after the coordinate.
uint32_t Lowerer::texturePlain(const TextureCall& tc) {
  if (tc.shadow) return textureSample(tc, false, texPart(tc.c, tc.ct, range(0, tc.n)), texPart(tc.c, tc.ct, {tc.n}), 0, {});
  return textureSample(tc, false, tc.c, 0, 0, {});
}

uint32_t Lowerer::textureProj(const TextureCall& tc) {
  const uint32_t f = b_.typeFloat(), n = tc.n;
  if (tc.dim == SamplerDim::Cube) {  // SPIR-V has no projective cube lookups: divide by hand
    uint32_t q = b_.value(spv::OpCompositeExtract, f, {tc.c, 3});
    uint32_t xyz = b_.value(spv::OpVectorTimesScalar, b_.typeVector(f, 3),
                            {texPart(tc.c, tc.ct, {0, 1, 2}), b_.value(spv::OpFDiv, f, {b_.constFloat(1), q})});
    return textureSample(tc, false, xyz, 0, 0, {});
  }
  if (!tc.projWithRef) return textureSample(tc, true, tc.c, 0, 0, {});
  // (s, t, r, q): the coordinate is (s, t, q); on a shadow map Dref is r
  // (divided by q too), on a colour texture r is ignored.
  std::vector<uint32_t> comps = range(0, n);
  comps.push_back(n + 1);
  return textureSample(tc, true, texPart(tc.c, tc.ct, comps), tc.shadow ? texPart(tc.c, tc.ct, {n}) : 0, 0, {});
}

// texNDlod and texNDbias: the level or the bias in w.
uint32_t Lowerer::textureLevel(const TextureCall& tc) {
  uint32_t coord = texPart(tc.c, tc.ct, range(0, tc.n));
  uint32_t w = b_.value(spv::OpCompositeExtract, b_.typeFloat(), {tc.c, 3});
  return textureSample(tc, false, coord, 0,
                       tc.form == TexForm::Lod ? spv::ImageOperandsLodMask : spv::ImageOperandsBiasMask, {w});
}

// Explicit derivatives: texNDgrad, or texND(s, c, dx, dy).
uint32_t Lowerer::textureGrad(const TextureCall& tc) {
  uint32_t dx = expr(tc.e->operands[2].get());
  uint32_t dy = expr(tc.e->operands[3].get());
  if (tc.shadow)
    return textureSample(tc, false, texPart(tc.c, tc.ct, range(0, tc.n)), texPart(tc.c, tc.ct, {tc.n}),
                         spv::ImageOperandsGradMask, {dx, dy});
  return textureSample(tc, false, tc.c, 0, spv::ImageOperandsGradMask, {dx, dy});
}

// texNDfetch(s, int4): integer texel coordinates, the level in w.
uint32_t Lowerer::textureFetch(const TextureCall& tc) {
  const uint32_t ii = b_.typeInt(true), n = tc.n;
  std::vector<uint32_t> comps = range(0, n);
  uint32_t coord = 0;
  if (n == 1) {
    coord = b_.value(spv::OpCompositeExtract, ii, {tc.c, 0});
  } else {
    std::vector<uint32_t> ops = {tc.c, tc.c};
    ops.insert(ops.end(), comps.begin(), comps.end());
    coord = b_.value(spv::OpVectorShuffle, b_.typeVector(ii, n), ops);
  }
  if (tc.dynamicOffset) coord = b_.value(spv::OpIAdd, n == 1 ? ii : b_.typeVector(ii, n), {coord, tc.dynamicOffset});
  uint32_t lod = b_.value(spv::OpCompositeExtract, ii, {tc.c, 3});
  uint32_t img = texImage(tc);
  std::vector<uint32_t> ops = {img, coord, spv::ImageOperandsLodMask | tc.offsetMask, lod};
  if (tc.offsetId) ops.push_back(tc.offsetId);
  return b_.value(spv::OpImageFetch, tc.v4, ops);
}

}  // namespace cgvk
