// The texture functions in SPIR-V. Vertex programs have no implicit
// derivatives, so their plain and projective lookups read level 0. RECT
// samplers are 2D images addressed in texels: coordinates are divided by the
// level-0 size. Depth-compare lookups return (r, r, r, 1), as OpenGL's
// LUMINANCE depth-texture mode gave Cg programs.
#include "lower/lower_impl.h"

namespace cgvk {

namespace {
// Each SamplerDim's image: RECT samplers are 2D images.
constexpr spv::Dim kImageDims[] = {spv::Dim1D, spv::Dim2D, spv::Dim3D, spv::DimCube, spv::Dim2D};
}  // namespace

uint32_t Lowerer::samplerTypeId(const Type* t, bool shadow) {
  if (!shadow) return typeId(t);
  return b_.typeSampledImage(b_.typeImage(kImageDims[static_cast<int>(t->dim)], true, false));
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

uint32_t Lowerer::texture(const Expr* e) {
  const Expr* se = e->operands[0].get();
  const Type* st = se->type;
  auto form = static_cast<TexForm>(e->texForm);
  // A projective lookup with the extra r component compares only on shadow maps.
  bool shadowMap = se->var && se->var->shadowSampler;
  bool projWithRef = form == TexForm::Proj && e->operands[1]->type->components() == (st->dim == SamplerDim::Dim1D ? 3u : 4u);
  bool shadow = e->texShadow || (projWithRef && shadowMap);
  bool frag = iface_.stage == Stage::Fragment;
  SamplerDim dim = st->dim;
  bool rect = dim == SamplerDim::Rect;
  uint32_t n = dim == SamplerDim::Dim1D ? 1 : (dim == SamplerDim::Dim2D || rect) ? 2 : 3;

  uint32_t si = b_.value(spv::OpLoad, samplerTypeId(st, shadowMap), {lvalue(se).pointer});
  // The image of the sampler, for queries and fetches.
  auto image = [&] { return b_.value(spv::OpImage, b_.typeImage(kImageDims[static_cast<int>(dim)], shadowMap, false), {si}); };
  const Type* ct = e->operands[1]->type;
  uint32_t c = expr(e->operands[1].get());
  uint32_t f = b_.typeFloat();
  uint32_t v4 = b_.typeVector(f, 4);
  if (form == TexForm::Size) {  // (width, height, depth) of level c, 0 past the sampler's dimensions
    b_.capability(spv::CapabilityImageQuery);
    uint32_t img = image();
    const uint32_t ii = b_.typeInt(true), dims = dim == SamplerDim::Dim1D ? 1 : dim == SamplerDim::Dim3D ? 3 : 2;
    uint32_t size = b_.value(spv::OpImageQuerySizeLod, dims == 1 ? ii : b_.typeVector(ii, dims), {img, c});
    std::vector<uint32_t> parts;
    for (uint32_t i = 0; i < 3; ++i)
      parts.push_back(i >= dims ? b_.constInt(0) : dims == 1 ? size : b_.value(spv::OpCompositeExtract, ii, {size, i}));
    return b_.value(spv::OpCompositeConstruct, b_.typeVector(ii, 3), parts);
  }

  // Components [first, first+count) of c (or of any float vector value).
  auto part = [&](uint32_t v, const Type* vt, std::vector<uint32_t> comps) -> uint32_t {
    if (vt->components() == 1) return v;
    if (comps.size() == 1) return b_.value(spv::OpCompositeExtract, f, {v, comps[0]});
    std::vector<uint32_t> ops = {v, v};
    ops.insert(ops.end(), comps.begin(), comps.end());
    return b_.value(spv::OpVectorShuffle, b_.typeVector(f, static_cast<uint32_t>(comps.size())), ops);
  };
  auto range = [](uint32_t first, uint32_t count) {
    std::vector<uint32_t> r;
    for (uint32_t i = 0; i < count; ++i) r.push_back(first + i);
    return r;
  };
  auto vecOf = [&](const std::vector<uint32_t>& parts) {
    if (parts.size() == 1) return parts[0];
    return b_.value(spv::OpCompositeConstruct, b_.typeVector(f, static_cast<uint32_t>(parts.size())), parts);
  };
  // texRECT: texel coordinates to normalized ones (x and y only).
  if (rect) {
    b_.capability(spv::CapabilityImageQuery);
    uint32_t img = image();  // RECT's image is 2D
    uint32_t iv2 = b_.typeVector(b_.typeInt(true), 2);
    uint32_t size = b_.value(spv::OpImageQuerySizeLod, iv2, {img, b_.constInt(0)});
    uint32_t fsize = b_.value(spv::OpConvertSToF, b_.typeVector(f, 2), {size});
    uint32_t xy = b_.value(spv::OpFDiv, b_.typeVector(f, 2), {part(c, ct, {0, 1}), fsize});
    std::vector<uint32_t> parts = {b_.value(spv::OpCompositeExtract, f, {xy, 0}), b_.value(spv::OpCompositeExtract, f, {xy, 1})};
    for (uint32_t i = 2; i < ct->components(); ++i) parts.push_back(b_.value(spv::OpCompositeExtract, f, {c, i}));
    c = vecOf(parts);
  }
  uint32_t zero = b_.constFloat(0);
  // A texel offset: ConstOffset when constant, else Offset (needs ImageGatherExtended).
  // Vulkan allows only constant offsets on sampling: a constant one becomes
  // ConstOffset; any other is added to the coordinate in texels of level 0
  // (fetches take Offset-free integer coordinates the same way).
  uint32_t offsetId = 0, offsetMask = 0;
  uint32_t dynamicOffset = 0;
  if (e->texOffset) {
    const Expr* oe = e->operands.back().get();
    std::vector<int32_t> k;
    if (intConstants(oe, &k) && k.size() == oe->type->components()) {
      std::vector<uint32_t> ids;
      for (int32_t v : k) ids.push_back(b_.constInt(v));
      offsetId = ids.size() == 1 ? ids[0] : b_.constComposite(typeId(oe->type), ids);
      offsetMask = spv::ImageOperandsConstOffsetMask;
    } else {
      dynamicOffset = expr(oe);
    }
  }
  if (dynamicOffset && form != TexForm::Fetch && dim != SamplerDim::Cube) {
    b_.capability(spv::CapabilityImageQuery);
    uint32_t img = image();
    uint32_t ii = b_.typeInt(true);
    uint32_t sizeT = n == 1 ? ii : b_.typeVector(ii, n);
    uint32_t fT = n == 1 ? f : b_.typeVector(f, n);
    uint32_t size = b_.value(spv::OpConvertSToF, fT, {b_.value(spv::OpImageQuerySizeLod, sizeT, {img, b_.constInt(0)})});
    uint32_t delta = b_.value(spv::OpFDiv, fT, {b_.value(spv::OpConvertSToF, fT, {dynamicOffset}), size});
    if (form == TexForm::Proj) {  // the offset applies after the division by q
      uint32_t q = b_.value(spv::OpCompositeExtract, f, {c, ct->components() - 1});
      delta = n == 1 ? b_.value(spv::OpFMul, f, {delta, q}) : b_.value(spv::OpVectorTimesScalar, fT, {delta, q});
    }
    uint32_t moved = b_.value(spv::OpFAdd, fT, {part(c, ct, range(0, n)), delta});
    std::vector<uint32_t> parts;
    for (uint32_t i = 0; i < n; ++i) parts.push_back(n == 1 ? moved : b_.value(spv::OpCompositeExtract, f, {moved, i}));
    for (uint32_t i = n; i < ct->components(); ++i) parts.push_back(b_.value(spv::OpCompositeExtract, f, {c, i}));
    c = vecOf(parts);
  }
  if (form == TexForm::Fetch) {
    const Type* it = e->operands[1]->type;
    uint32_t ii = b_.typeInt(true);
    std::vector<uint32_t> comps = range(0, n);
    uint32_t coord = comps.size() == 1 ? b_.value(spv::OpCompositeExtract, ii, {c, 0})
                                       : b_.value(spv::OpVectorShuffle, b_.typeVector(ii, n), [&] {
                                           std::vector<uint32_t> ops = {c, c};
                                           ops.insert(ops.end(), comps.begin(), comps.end());
                                           return ops;
                                         }());
    (void)it;
    if (dynamicOffset) coord = b_.value(spv::OpIAdd, n == 1 ? ii : b_.typeVector(ii, n), {coord, dynamicOffset});
    uint32_t lod = b_.value(spv::OpCompositeExtract, ii, {c, 3});
    uint32_t img = image();
    std::vector<uint32_t> ops = {img, coord, spv::ImageOperandsLodMask | offsetMask, lod};
    if (offsetId) ops.push_back(offsetId);
    return b_.value(spv::OpImageFetch, v4, ops);
  }
  auto sample = [&](bool proj, uint32_t coord, uint32_t dref, uint32_t mask, std::vector<uint32_t> extra) -> uint32_t {
    bool implicit = frag && !(mask & (spv::ImageOperandsLodMask | spv::ImageOperandsGradMask));
    if (!implicit && !(mask & (spv::ImageOperandsLodMask | spv::ImageOperandsGradMask))) {
      mask |= spv::ImageOperandsLodMask;
      extra = {zero};
    }
    if (offsetId) {
      mask |= offsetMask;
      extra.push_back(offsetId);
    }
    std::vector<uint32_t> ops = {si, coord};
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
    uint32_t r = b_.value(o, dref ? f : v4, ops);
    if (!dref) return r;
    return b_.value(spv::OpCompositeConstruct, v4, {r, r, r, b_.constFloat(1)});
  };

  switch (form) {
    case TexForm::Plain:
      if (shadow) return sample(false, part(c, ct, range(0, n)), part(c, ct, {n}), 0, {});
      return sample(false, c, 0, 0, {});
    case TexForm::Proj:
      if (dim == SamplerDim::Cube) {  // SPIR-V has no projective cube lookups: divide by hand
        uint32_t q = b_.value(spv::OpCompositeExtract, f, {c, 3});
        uint32_t xyz = b_.value(spv::OpVectorTimesScalar, b_.typeVector(f, 3),
                                {part(c, ct, {0, 1, 2}), b_.value(spv::OpFDiv, f, {b_.constFloat(1), q})});
        return sample(false, xyz, 0, 0, {});
      }
      if (shadow) {  // (s, t, ref, q): the coordinate is (s, t, q), Dref is ref (divided by q too)
        std::vector<uint32_t> comps = range(0, n);
        comps.push_back(n + 1);
        return sample(true, part(c, ct, comps), part(c, ct, {n}), 0, {});
      }
      if (projWithRef) {  // a colour texture: (s, t, q), r ignored
        std::vector<uint32_t> comps = range(0, n);
        comps.push_back(n + 1);
        return sample(true, part(c, ct, comps), 0, 0, {});
      }
      return sample(true, c, 0, 0, {});
    case TexForm::Fetch:
    case TexForm::Size:
      break;  // handled above
    case TexForm::Lod:
    case TexForm::Bias: {
      uint32_t coord = part(c, ct, range(0, n));
      uint32_t w = b_.value(spv::OpCompositeExtract, f, {c, 3});
      return sample(false, coord, 0, form == TexForm::Lod ? spv::ImageOperandsLodMask : spv::ImageOperandsBiasMask, {w});
    }
    case TexForm::Grad: {
      uint32_t dx = expr(e->operands[2].get());
      uint32_t dy = expr(e->operands[3].get());
      if (shadow) return sample(false, part(c, ct, range(0, n)), part(c, ct, {n}), spv::ImageOperandsGradMask, {dx, dy});
      return sample(false, c, 0, spv::ImageOperandsGradMask, {dx, dy});
    }
  }
  return b_.constNull(v4);
}

}  // namespace cgvk
