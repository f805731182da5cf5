// The standard library in SPIR-V: GLSL.std.450 where its meaning is Cg's,
// spelled out where Cg differs (fmod, lerp, lit, saturate...) or GLSL has no
// instruction. Component-wise functions on matrices apply row by row.
#include <spirv/unified1/GLSL.std.450.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "lower/lower_impl.h"

namespace cgvk {

namespace {

// 'name', built by appending: GCC 12 at -O3 warns (-Wrestrict, falsely) of
// "'" + std::string(name).
std::string quoted(std::string_view name) {
  std::string s;
  s.reserve(name.size() + 2);
  s += '\'';
  s += name;
  s += '\'';
  return s;
}

}  // namespace

uint32_t Lowerer::glsl(const Type* t, uint32_t inst, const std::vector<uint32_t>& args,
                       const std::vector<const Type*>& argTypes) {
  if (t->kind != TypeKind::Matrix) return b_.ext(typeId(t), inst, args);
  return perRow(t, [&](const Type* row, uint32_t r) {
    std::vector<uint32_t> rowArgs;
    for (size_t i = 0; i < args.size(); ++i) {
      const Type* at = argTypes[i];
      rowArgs.push_back(at->kind == TypeKind::Matrix
                            ? b_.value(spv::OpCompositeExtract, typeId(types_.vector(at->scalar, at->cols)), {args[i], r})
                            : convertValue(args[i], at, row));
    }
    return b_.ext(typeId(row), inst, rowArgs);
  });
}

uint32_t Lowerer::mulByComponents(const Type* a, const Type* b, const Type* result, uint32_t va, uint32_t vb) {
  // The matrix product written out, C[i][j] = sum over k of A[i][k] * B[k][j],
  // with a vector on the left a row (1 x n) and on the right a column (n x 1):
  // for matrices SPIR-V cannot hold (int, bool, one row or one column).
  bool am = a->kind == TypeKind::Matrix, bm = b->kind == TypeKind::Matrix;
  uint32_t rows = am ? a->rows : 1, inner = am ? a->cols : a->components(), cols = bm ? b->cols : 1;
  std::vector<uint32_t> ca = components(va, a), cb = components(vb, b);
  const Type* st = types_.scalar(result->scalar);
  std::vector<uint32_t> out;
  for (uint32_t i = 0; i < rows; ++i)
    for (uint32_t j = 0; j < cols; ++j) {
      uint32_t sum = 0;
      for (uint32_t k = 0; k < inner; ++k) {
        uint32_t p = binary(Tok::Star, st, st, ca[i * inner + k], cb[k * cols + j]);
        sum = k == 0 ? p : binary(Tok::Plus, st, st, sum, p);
      }
      out.push_back(sum);
    }
  if (result->kind == TypeKind::Matrix) return matrixFromComponents(result, out);
  return out.size() == 1 ? out[0] : b_.value(spv::OpCompositeConstruct, typeId(result), out);
}

uint32_t Lowerer::mul(const Expr* e) {
  const Type* a = e->operands[0]->type;
  const Type* b = e->operands[1]->type;
  uint32_t va = expr(e->operands[0].get());
  uint32_t vb = expr(e->operands[1].get());
  uint32_t rt = typeId(e->type);
  bool am = a->kind == TypeKind::Matrix, bm = b->kind == TypeKind::Matrix;
  if ((am && !nativeMatrix(a)) || (bm && !nativeMatrix(b)) || (e->type->kind == TypeKind::Matrix && !nativeMatrix(e->type)))
    return mulByComponents(a, b, e->type, va, vb);
  // Stored transposed (each SPIR-V column is a Cg row): see lower_impl.h.
  if (am && bm) return b_.value(spv::OpMatrixTimesMatrix, rt, {vb, va});
  if (am) return b_.value(spv::OpVectorTimesMatrix, rt, {vb, va});
  if (bm) return b_.value(spv::OpMatrixTimesVector, rt, {vb, va});
  if (a->isScalarLike() && b->isScalarLike()) return binary(Tok::Star, a, e->type, va, vb);
  if (a->isScalarLike() || b->isScalarLike()) {
    const Type* other = a->isScalarLike() ? b : a;
    uint32_t s = a->isScalarLike() ? va : vb;
    uint32_t v = a->isScalarLike() ? vb : va;
    if (!other->isFloatLike()) return binary(Tok::Star, other, e->type, v, convertValue(s, types_.scalar(other->scalar), other));
    return b_.value(other->kind == TypeKind::Matrix ? spv::OpMatrixTimesScalar : spv::OpVectorTimesScalar, rt, {v, s});
  }
  return b_.value(spv::OpDot, rt, {va, vb});  // mul(v, v): the inner product
}

uint32_t Lowerer::builtin(const Expr* e) {
  auto fn = static_cast<BuiltinFn>(e->builtin);
  if (fn == BuiltinFn::Mul) return mul(e);
  if (fn == BuiltinFn::Texture) return texture(e);
  const BuiltinInfo& info = builtinInfo(fn);
  const Type* t = e->type;
  std::vector<uint32_t> args;
  std::vector<const Type*> argTypes;
  args.reserve(e->operands.size());
  argTypes.reserve(e->operands.size());
  for (auto& a : e->operands) {
    argTypes.push_back(a->type);
    // Out arguments are places, not values.
    args.push_back(builtinOutParam(fn, args.size()) ? 0 : expr(a.get()));
  }
  const Type* a0 = argTypes.empty() ? t : argTypes[0];
  bool isInt = !a0->isFloatLike();
  uint32_t op = isInt ? info.intOp : info.floatOp;
  if (fn == BuiltinFn::Determinant && !nativeMatrix(a0)) return components(args[0], a0)[0];  // of a float1x1
  if (op != 0) return glsl(t, op, args, argTypes);

  auto zero = [&](const Type* ty) { return constant(ty, 0); };
  auto one = [&](const Type* ty) { return constant(ty, 1); };
  switch (fn) {
    case BuiltinFn::All:
    case BuiltinFn::Any: {
      const Type* bt = types_.withScalar(a0, ScalarKind::Bool);
      uint32_t v = convertValue(args[0], a0, bt);
      if (a0->components() == 1 && a0->kind != TypeKind::Matrix) return v;
      std::vector<uint32_t> parts = components(v, bt);  // of a matrix: every element
      uint32_t r = parts[0];
      for (size_t i = 1; i < parts.size(); ++i)
        r = b_.value(fn == BuiltinFn::All ? spv::OpLogicalAnd : spv::OpLogicalOr, typeId(t), {r, parts[i]});
      return r;
    }
    case BuiltinFn::Dot:
      if (a0->components() == 1) return binary(Tok::Star, a0, t, args[0], args[1]);
      if (a0->isFloatLike()) return b_.value(spv::OpDot, typeId(t), {args[0], args[1]});
      {
        uint32_t prod = b_.value(spv::OpIMul, typeId(a0), {args[0], args[1]});
        uint32_t sum = b_.value(spv::OpCompositeExtract, typeId(t), {prod, 0});
        for (uint32_t i = 1; i < a0->cols; ++i)
          sum = b_.value(spv::OpIAdd, typeId(t), {sum, b_.value(spv::OpCompositeExtract, typeId(t), {prod, i})});
        return sum;
      }
    case BuiltinFn::Fmod:  // the sign of x, like C's fmod: OpFRem, not GLSL's mod
      return componentwise(spv::OpFRem, t, args[0], args[1]);
    case BuiltinFn::Mod: {  // GLSL's mod: x - y * floor(x / y), the sign of y
      uint32_t q = glsl(t, GLSLstd450Floor, {binary(Tok::Slash, t, t, args[0], args[1])}, {t});
      return binary(Tok::Minus, t, t, args[0], binary(Tok::Star, t, t, args[1], q));
    }
    case BuiltinFn::Lerp:
    case BuiltinFn::LerpScalar:
    case BuiltinFn::Mix:
    case BuiltinFn::MixScalar: {
      // a + w * (b - a), which GLSL's mix and SPIR-V's FMix compute too; FMix
      // as glslang and DXC emit HLSL's lerp: the driver picks its own best
      // form (llvmpipe runs a vertex of C6E3v's batch in one instruction
      // fewer than with FSub and Fma), and -O0 modules are two instructions
      // shorter a lerp.
      bool scalarWeight = fn == BuiltinFn::LerpScalar || fn == BuiltinFn::MixScalar;
      uint32_t w = scalarWeight ? convertValue(args[2], argTypes[2], t) : args[2];
      return glsl(t, GLSLstd450FMix, {args[0], args[1], w}, {t, t, t});
    }
    case BuiltinFn::Saturate:
      return glsl(t, GLSLstd450FClamp, {args[0], zero(t), one(t)}, {t, t, t});
    case BuiltinFn::Log10: {  // log10(x) = log2(x) * log10(2)
      uint32_t l = glsl(t, GLSLstd450Log2, {args[0]}, {t});
      return binary(Tok::Star, t, t, l, constant(t, std::log10(2.0)));
    }
    case BuiltinFn::Isnan:
    case BuiltinFn::Isinf:
    case BuiltinFn::Isfinite: {
      if (a0->kind == TypeKind::Matrix) break;
      uint32_t bt = typeId(t);
      if (fn == BuiltinFn::Isnan) return b_.value(spv::OpIsNan, bt, {args[0]});
      if (fn == BuiltinFn::Isinf) return b_.value(spv::OpIsInf, bt, {args[0]});
      uint32_t bad = b_.value(spv::OpLogicalOr, bt,
                              {b_.value(spv::OpIsNan, bt, {args[0]}), b_.value(spv::OpIsInf, bt, {args[0]})});
      return b_.value(spv::OpLogicalNot, bt, {bad});
    }
    case BuiltinFn::Ldexp: {  // x * 2^e with a float exponent
      const Type* it = types_.withScalar(t, ScalarKind::Int);
      if (t->kind == TypeKind::Matrix) break;
      return b_.ext(typeId(t), GLSLstd450Ldexp, {args[0], convertValue(args[1], argTypes[1], it)});
    }
    case BuiltinFn::Frexp: {
      if (t->kind == TypeKind::Matrix) break;
      const Type* it = types_.withScalar(t, ScalarKind::Int);
      uint32_t tmp = b_.localVariable(ptr(spv::StorageClassFunction, typeId(it)));
      uint32_t m = b_.ext(typeId(t), GLSLstd450Frexp, {args[0], tmp});
      uint32_t ex = b_.value(spv::OpLoad, typeId(it), {tmp});
      storeOut(e->operands[1].get(), outPlace(e->operands[1].get()), convertValue(ex, it, t));  // Cg's exponent is a T
      return m;
    }
    case BuiltinFn::Modf: {
      if (t->kind == TypeKind::Matrix) break;
      uint32_t tmp = b_.localVariable(ptr(spv::StorageClassFunction, typeId(t)));
      uint32_t frac = b_.ext(typeId(t), GLSLstd450Modf, {args[0], tmp});
      storeOut(e->operands[1].get(), outPlace(e->operands[1].get()), b_.value(spv::OpLoad, typeId(t), {tmp}));
      return frac;
    }
    case BuiltinFn::Sincos: {
      const Type* xt = argTypes[0];
      storeOut(e->operands[1].get(), outPlace(e->operands[1].get()), glsl(xt, GLSLstd450Sin, {args[0]}, {xt}));
      storeOut(e->operands[2].get(), outPlace(e->operands[2].get()), glsl(xt, GLSLstd450Cos, {args[0]}, {xt}));
      return 0;
    }
    case BuiltinFn::Lit: {
      // (1, max(NdotL, 0), NdotL > 0 && NdotH > 0 ? pow(NdotH, m) : 0, 1): the documented meaning.
      const Type* ft = types_.scalar(ScalarKind::Float);
      const Type* bt = types_.scalar(ScalarKind::Bool);
      uint32_t f = typeId(ft);
      uint32_t nl = args[0], nh = args[1], m = args[2];
      uint32_t diffuse = b_.ext(f, GLSLstd450FMax, {nl, zero(ft)});
      uint32_t lit = b_.value(spv::OpLogicalAnd, typeId(bt),
                              {b_.value(spv::OpFOrdGreaterThan, typeId(bt), {nl, zero(ft)}),
                               b_.value(spv::OpFOrdGreaterThan, typeId(bt), {nh, zero(ft)})});
      uint32_t spec = b_.value(spv::OpSelect, f, {lit, b_.ext(f, GLSLstd450Pow, {nh, m}), zero(ft)});
      return b_.value(spv::OpCompositeConstruct, typeId(t), {one(ft), diffuse, spec, one(ft)});
    }
    case BuiltinFn::Transpose: {
      if (nativeMatrix(a0)) return b_.value(spv::OpTranspose, typeId(t), {args[0]});
      std::vector<uint32_t> parts = components(args[0], a0), out;
      for (uint32_t r = 0; r < t->rows; ++r)
        for (uint32_t c = 0; c < t->cols; ++c) out.push_back(parts[c * a0->cols + r]);
      return matrixFromComponents(t, out);
    }

    case BuiltinFn::Inverse: {
      // Cg's matrices are SPIR-V's transposed, and the inverse of the
      // transpose is the transpose of the inverse: MatrixInverse as it is.
      if (nativeMatrix(a0)) return b_.ext(typeId(t), GLSLstd450MatrixInverse, {args[0]});
      const Type* ft = types_.scalar(ScalarKind::Float);  // a float1x1: 1 / x
      uint32_t x = components(args[0], a0)[0];
      return matrixFromComponents(t, {b_.value(spv::OpFDiv, typeId(ft), {one(ft), x})});
    }
    case BuiltinFn::Clip: {  // discards the fragment when any component is below zero
      const Type* bt = types_.withScalar(a0, ScalarKind::Bool);
      uint32_t below = b_.value(spv::OpFOrdLessThan, typeId(bt), {args[0], zero(a0)});
      if (a0->components() > 1) below = b_.value(spv::OpAny, typeId(types_.scalar(ScalarKind::Bool)), {below});
      uint32_t kill = b_.id(), merge = b_.id();
      b_.op(spv::OpSelectionMerge, {merge, 0});
      b_.op(spv::OpBranchConditional, {below, kill, merge});
      b_.label(kill);
      b_.op(spv::OpKill);
      b_.label(merge);
      return 0;
    }
    case BuiltinFn::FloatToRawIntBits:
    case BuiltinFn::IntBitsToFloat:
      return b_.value(spv::OpBitcast, typeId(t), {args[0]});
    case BuiltinFn::FloatToIntBits: {  // every NaN as 0x7fc00000 (Cg's reference page)
      uint32_t bits = b_.value(spv::OpBitcast, typeId(t), {args[0]});
      uint32_t nan = b_.value(spv::OpIsNan, typeId(types_.withScalar(a0, ScalarKind::Bool)), {args[0]});
      return b_.value(spv::OpSelect, typeId(t), {nan, constant(t, 0x7fc00000), bits});
    }
    case BuiltinFn::BitCount:
      return b_.value(spv::OpBitCount, typeId(t), {args[0]});
    case BuiltinFn::BitfieldReverse:
      return b_.value(spv::OpBitReverse, typeId(t), {args[0]});
    case BuiltinFn::BitfieldExtract:  // sign-extended from an int, as ARB_gpu_shader5's
      return b_.value(a0->scalar == ScalarKind::UInt ? spv::OpBitFieldUExtract : spv::OpBitFieldSExtract, typeId(t),
                      {args[0], args[1], args[2]});
    case BuiltinFn::BitfieldInsert:
      return b_.value(spv::OpBitFieldInsert, typeId(t), {args[0], args[1], args[2], args[3]});
    case BuiltinFn::FindLSB:
      return b_.ext(typeId(t), GLSLstd450FindILsb, {args[0]});
    case BuiltinFn::FindMSB:  // of a negative int, the highest zero bit
      return b_.ext(typeId(t), a0->scalar == ScalarKind::UInt ? GLSLstd450FindUMsb : GLSLstd450FindSMsb, {args[0]});
    case BuiltinFn::Pack2Half:
    case BuiltinFn::Pack2Ushort:
    case BuiltinFn::Pack4Ubyte:
    case BuiltinFn::Unpack2Half:
    case BuiltinFn::Unpack2Ushort:
    case BuiltinFn::Unpack4Ubyte: {
      // GLSL.std.450's packing is NV_fragment_program's PK2H, PK2US and
      // PK4UB: x in the low bits, unsigned values round(clamp(v, 0, 1) * max).
      struct Packing {
        BuiltinFn fn;
        GLSLstd450 op;
        bool pack;  // a float holding the bits (else the values from one)
      };
      static constexpr Packing kPackings[] = {
          {BuiltinFn::Pack2Half, GLSLstd450PackHalf2x16, true},
          {BuiltinFn::Pack2Ushort, GLSLstd450PackUnorm2x16, true},
          {BuiltinFn::Pack4Ubyte, GLSLstd450PackUnorm4x8, true},
          {BuiltinFn::Unpack2Half, GLSLstd450UnpackHalf2x16, false},
          {BuiltinFn::Unpack2Ushort, GLSLstd450UnpackUnorm2x16, false},
          {BuiltinFn::Unpack4Ubyte, GLSLstd450UnpackUnorm4x8, false},
      };
      const Packing& p = *std::find_if(std::begin(kPackings), std::end(kPackings),
                                       [&](const Packing& k) { return k.fn == fn; });
      const uint32_t u = b_.typeInt(false);
      if (p.pack) return b_.value(spv::OpBitcast, typeId(t), {b_.ext(u, p.op, {args[0]})});
      return b_.ext(typeId(t), p.op, {b_.value(spv::OpBitcast, u, {args[0]})});
    }
    case BuiltinFn::Pack4Byte: {
      // PK4B: each component clamped to [-128/127, 1] and stored biased,
      // round(127 v + 128), x in the low byte; not GLSL's two's-complement
      // packSnorm4x8.
      const Type* ut = types_.vector(ScalarKind::UInt, 4);
      uint32_t v = b_.ext(typeId(a0), GLSLstd450FClamp, {args[0], constant(a0, -128.0 / 127.0), constant(a0, 1)});
      uint32_t biased = b_.ext(typeId(a0), GLSLstd450Fma, {v, constant(a0, 127), constant(a0, 128)});
      uint32_t bytes = b_.value(spv::OpConvertFToU, typeId(ut), {b_.ext(typeId(a0), GLSLstd450Round, {biased})});
      const uint32_t u = b_.typeInt(false);
      uint32_t word = b_.value(spv::OpCompositeExtract, u, {bytes, 0});
      for (uint32_t k = 1; k < 4; ++k) {
        uint32_t byte = b_.value(spv::OpCompositeExtract, u, {bytes, k});
        word = b_.value(spv::OpBitwiseOr, u, {word, b_.value(spv::OpShiftLeftLogical, u, {byte, b_.constUint(8 * k)})});
      }
      return b_.value(spv::OpBitcast, typeId(t), {word});
    }
    case BuiltinFn::Unpack4Byte: {  // UP4B: (byte - 128) / 127, x from the low byte
      const uint32_t u = b_.typeInt(false), f = typeId(types_.scalar(ScalarKind::Float));
      uint32_t word = b_.value(spv::OpBitcast, u, {args[0]});
      std::vector<uint32_t> parts;
      for (uint32_t k = 0; k < 4; ++k) {
        uint32_t byte = b_.value(spv::OpBitwiseAnd, u,
                                 {b_.value(spv::OpShiftRightLogical, u, {word, b_.constUint(8 * k)}), b_.constUint(0xff)});
        uint32_t value = b_.value(spv::OpConvertUToF, f, {byte});
        parts.push_back(b_.value(spv::OpFDiv, f, {b_.value(spv::OpFSub, f, {value, b_.constFloat(128)}), b_.constFloat(127)}));
      }
      return b_.value(spv::OpCompositeConstruct, typeId(t), parts);
    }

    case BuiltinFn::Ddx:
    case BuiltinFn::Ddy:
    case BuiltinFn::Fwidth: {
      spv::Op o = fn == BuiltinFn::Ddx ? spv::OpDPdx : fn == BuiltinFn::Ddy ? spv::OpDPdy : spv::OpFwidth;
      if (t->kind != TypeKind::Matrix) return b_.value(o, typeId(t), {args[0]});
      return perRow(t, [&](const Type* row, uint32_t r) {
        return b_.value(o, typeId(row), {b_.value(spv::OpCompositeExtract, typeId(row), {args[0], r})});
      });
    }
    default:
      break;
  }
  // Sema reports the forms cgvk lacks (NOMATRIX in grammar/stdlib.def).
  diags_.internal(e->loc, "no lowering for " + quoted(info.name) + " of " + quoted(a0->name));
  failed_ = true;
  return constant(t->isNumeric() ? t : types_.scalar(ScalarKind::Float), 0);
}

}  // namespace cgvk
