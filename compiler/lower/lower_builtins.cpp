// The standard library in SPIR-V: GLSL.std.450 where its meaning is Cg's,
// spelled out where Cg differs (fmod, lerp, lit, saturate...) or GLSL has no
// instruction. Component-wise functions on matrices apply row by row.
#include <spirv/unified1/GLSL.std.450.h>

#include <array>
#include <cmath>

#include "lower/lower_impl.h"

namespace cgvk {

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

// The families of functions lowering spells out, each a function below;
// the rest are one GLSL.std.450 instruction, floatOp or intOp of their row
// of grammar/stdlib.def.
uint32_t Lowerer::builtin(const Expr* e) {
  auto fn = static_cast<BuiltinFn>(e->builtin);
  if (fn == BuiltinFn::Mul) return mul(e);
  if (fn == BuiltinFn::Texture) return texture(e);
  if (fn == BuiltinFn::EmitVertex || fn == BuiltinFn::RestartStrip) return emitVertex(e);
  using Family = uint32_t (Lowerer::*)(const BuiltinCall&);
  struct Row {
    BuiltinFn fn;
    Family lower;
  };
  static constexpr Row kFamilies[] = {
      {BuiltinFn::All, &Lowerer::builtinReduce},        {BuiltinFn::Any, &Lowerer::builtinReduce},
      {BuiltinFn::Dot, &Lowerer::builtinReduce},        {BuiltinFn::Fmod, &Lowerer::builtinArith},
      {BuiltinFn::Mod, &Lowerer::builtinArith},         {BuiltinFn::Lerp, &Lowerer::builtinArith},
      {BuiltinFn::LerpScalar, &Lowerer::builtinArith},  {BuiltinFn::Mix, &Lowerer::builtinArith},
      {BuiltinFn::MixScalar, &Lowerer::builtinArith},   {BuiltinFn::Saturate, &Lowerer::builtinArith},
      {BuiltinFn::Log10, &Lowerer::builtinArith},       {BuiltinFn::Ldexp, &Lowerer::builtinArith},
      {BuiltinFn::Lit, &Lowerer::builtinArith},         {BuiltinFn::Isnan, &Lowerer::builtinClassify},
      {BuiltinFn::Isinf, &Lowerer::builtinClassify},    {BuiltinFn::Isfinite, &Lowerer::builtinClassify},
      {BuiltinFn::Frexp, &Lowerer::builtinWithOuts},    {BuiltinFn::Modf, &Lowerer::builtinWithOuts},
      {BuiltinFn::Sincos, &Lowerer::builtinWithOuts},   {BuiltinFn::Transpose, &Lowerer::builtinMatrix},
      {BuiltinFn::Inverse, &Lowerer::builtinMatrix},    {BuiltinFn::Determinant, &Lowerer::builtinMatrix},
      {BuiltinFn::FloatToRawIntBits, &Lowerer::builtinBits}, {BuiltinFn::IntBitsToFloat, &Lowerer::builtinBits},
      {BuiltinFn::FloatToIntBits, &Lowerer::builtinBits}, {BuiltinFn::BitCount, &Lowerer::builtinBits},
      {BuiltinFn::BitfieldReverse, &Lowerer::builtinBits}, {BuiltinFn::BitfieldExtract, &Lowerer::builtinBits},
      {BuiltinFn::BitfieldInsert, &Lowerer::builtinBits}, {BuiltinFn::FindMSB, &Lowerer::builtinBits},
      {BuiltinFn::Pack2Half, &Lowerer::builtinPacking}, {BuiltinFn::Pack2Ushort, &Lowerer::builtinPacking},
      {BuiltinFn::Pack4Ubyte, &Lowerer::builtinPacking}, {BuiltinFn::Pack4Byte, &Lowerer::builtinPacking},
      {BuiltinFn::Unpack2Half, &Lowerer::builtinPacking}, {BuiltinFn::Unpack2Ushort, &Lowerer::builtinPacking},
      {BuiltinFn::Unpack4Ubyte, &Lowerer::builtinPacking}, {BuiltinFn::Unpack4Byte, &Lowerer::builtinPacking},
      {BuiltinFn::Ddx, &Lowerer::builtinFragment},      {BuiltinFn::Ddy, &Lowerer::builtinFragment},
      {BuiltinFn::Fwidth, &Lowerer::builtinFragment},   {BuiltinFn::Clip, &Lowerer::builtinFragment},
  };
  static const auto kByFn = [] {
    std::array<Family, static_cast<size_t>(BuiltinFn::Count)> byFn{};
    for (const Row& r : kFamilies) byFn[static_cast<size_t>(r.fn)] = r.lower;
    return byFn;
  }();

  BuiltinCall c{e, fn, e->type, nullptr, {}, {}};
  c.args.reserve(e->operands.size());
  c.argTypes.reserve(e->operands.size());
  for (auto& a : e->operands) {
    c.argTypes.push_back(a->type);
    // Out arguments are places, not values.
    c.args.push_back(builtinOutParam(fn, c.args.size()) ? 0 : expr(a.get()));
  }
  c.a0 = c.argTypes.empty() ? c.t : c.argTypes[0];
  if (Family f = kByFn[static_cast<size_t>(fn)]) return (this->*f)(c);
  const BuiltinInfo& info = builtinInfo(fn);
  uint32_t op = c.a0->isFloatLike() ? info.floatOp : info.intOp;
  if (op != 0) return glsl(c.t, op, c.args, c.argTypes);
  return noLowering(c);
}

uint32_t Lowerer::noLowering(const BuiltinCall& c) {
  // Sema reports the forms cgvk lacks (NOMATRIX in grammar/stdlib.def).
  diags_.internal(c.e->loc, "no lowering for " + quoted(builtinInfo(c.fn).name) + " of " + quoted(c.a0->name));
  failed_ = true;
  return constant(c.t->isNumeric() ? c.t : types_.scalar(ScalarKind::Float), 0);
}

// all, any, dot: a vector (or matrix) to one value.
uint32_t Lowerer::builtinReduce(const BuiltinCall& c) {
  const Type *t = c.t, *a0 = c.a0;
  const auto& args = c.args;
  if (c.fn == BuiltinFn::Dot) {
    if (a0->components() == 1) return binary(Tok::Star, a0, t, args[0], args[1]);
    if (a0->isFloatLike()) return b_.value(spv::OpDot, typeId(t), {args[0], args[1]});
    uint32_t prod = b_.value(spv::OpIMul, typeId(a0), {args[0], args[1]});
    uint32_t sum = b_.value(spv::OpCompositeExtract, typeId(t), {prod, 0});
    for (uint32_t i = 1; i < a0->cols; ++i)
      sum = b_.value(spv::OpIAdd, typeId(t), {sum, b_.value(spv::OpCompositeExtract, typeId(t), {prod, i})});
    return sum;
  }
  const Type* bt = types_.withScalar(a0, ScalarKind::Bool);
  uint32_t v = convertValue(args[0], a0, bt);
  if (a0->components() == 1 && a0->kind != TypeKind::Matrix) return v;
  std::vector<uint32_t> parts = components(v, bt);  // of a matrix: every element
  uint32_t r = parts[0];
  for (size_t i = 1; i < parts.size(); ++i)
    r = b_.value(c.fn == BuiltinFn::All ? spv::OpLogicalAnd : spv::OpLogicalOr, typeId(t), {r, parts[i]});
  return r;
}

// Arithmetic whose Cg meaning no one GLSL instruction has.
uint32_t Lowerer::builtinArith(const BuiltinCall& c) {
  const Type* t = c.t;
  const auto& args = c.args;
  switch (c.fn) {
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
      bool scalarWeight = c.fn == BuiltinFn::LerpScalar || c.fn == BuiltinFn::MixScalar;
      uint32_t w = scalarWeight ? convertValue(args[2], c.argTypes[2], t) : args[2];
      return glsl(t, GLSLstd450FMix, {args[0], args[1], w}, {t, t, t});
    }
    case BuiltinFn::Saturate:
      return glsl(t, GLSLstd450FClamp, {args[0], constant(t, 0), constant(t, 1)}, {t, t, t});
    case BuiltinFn::Log10: {  // log10(x) = log2(x) * log10(2)
      uint32_t l = glsl(t, GLSLstd450Log2, {args[0]}, {t});
      return binary(Tok::Star, t, t, l, constant(t, std::log10(2.0)));
    }
    case BuiltinFn::Ldexp: {  // x * 2^e with a float exponent
      if (t->kind == TypeKind::Matrix) break;
      const Type* it = types_.withScalar(t, ScalarKind::Int);
      return b_.ext(typeId(t), GLSLstd450Ldexp, {args[0], convertValue(args[1], c.argTypes[1], it)});
    }
    case BuiltinFn::Lit: {
      // (1, max(NdotL, 0), NdotL > 0 && NdotH > 0 ? pow(NdotH, m) : 0, 1): the documented meaning.
      const Type* ft = types_.scalar(ScalarKind::Float);
      const uint32_t f = typeId(ft);
      uint32_t nl = args[0], nh = args[1], m = args[2], zero = constant(ft, 0);
      uint32_t diffuse = b_.ext(f, GLSLstd450FMax, {nl, zero});
      const uint32_t bt = typeId(types_.scalar(ScalarKind::Bool));
      uint32_t lit = b_.value(spv::OpLogicalAnd, bt,
                              {b_.value(spv::OpFOrdGreaterThan, bt, {nl, zero}),
                               b_.value(spv::OpFOrdGreaterThan, bt, {nh, zero})});
      uint32_t spec = b_.value(spv::OpSelect, f, {lit, b_.ext(f, GLSLstd450Pow, {nh, m}), zero});
      uint32_t one = constant(ft, 1);
      return b_.value(spv::OpCompositeConstruct, typeId(t), {one, diffuse, spec, one});
    }
    default:
      break;
  }
  return noLowering(c);
}

// isnan, isinf, isfinite.
uint32_t Lowerer::builtinClassify(const BuiltinCall& c) {
  if (c.a0->kind == TypeKind::Matrix) return noLowering(c);
  uint32_t bt = typeId(c.t), x = c.args[0];
  if (c.fn == BuiltinFn::Isnan) return b_.value(spv::OpIsNan, bt, {x});
  if (c.fn == BuiltinFn::Isinf) return b_.value(spv::OpIsInf, bt, {x});
  uint32_t bad = b_.value(spv::OpLogicalOr, bt, {b_.value(spv::OpIsNan, bt, {x}), b_.value(spv::OpIsInf, bt, {x})});
  return b_.value(spv::OpLogicalNot, bt, {bad});
}

// frexp, modf, sincos: results through out arguments, each stored back to
// its place as sema converted it (storeOut).
uint32_t Lowerer::builtinWithOuts(const BuiltinCall& c) {
  const Type* t = c.t;
  const Expr* e = c.e;
  auto storeTo = [&](size_t i, uint32_t v) { storeOut(e->operands[i].get(), outPlace(e->operands[i].get()), v); };
  switch (c.fn) {
    case BuiltinFn::Frexp: {
      if (t->kind == TypeKind::Matrix) break;
      const Type* it = types_.withScalar(t, ScalarKind::Int);
      uint32_t tmp = b_.localVariable(ptr(spv::StorageClassFunction, typeId(it)));
      uint32_t m = b_.ext(typeId(t), GLSLstd450Frexp, {c.args[0], tmp});
      storeTo(1, convertValue(b_.value(spv::OpLoad, typeId(it), {tmp}), it, t));  // Cg's exponent is a T
      return m;
    }
    case BuiltinFn::Modf: {
      if (t->kind == TypeKind::Matrix) break;
      uint32_t tmp = b_.localVariable(ptr(spv::StorageClassFunction, typeId(t)));
      uint32_t frac = b_.ext(typeId(t), GLSLstd450Modf, {c.args[0], tmp});
      storeTo(1, b_.value(spv::OpLoad, typeId(t), {tmp}));
      return frac;
    }
    case BuiltinFn::Sincos: {
      const Type* xt = c.argTypes[0];
      storeTo(1, glsl(xt, GLSLstd450Sin, {c.args[0]}, {xt}));
      storeTo(2, glsl(xt, GLSLstd450Cos, {c.args[0]}, {xt}));
      return 0;
    }
    default:
      break;
  }
  return noLowering(c);
}

// transpose, inverse and determinant, with the matrices SPIR-V cannot hold
// (int, bool, one row or column) as arrays of rows.
uint32_t Lowerer::builtinMatrix(const BuiltinCall& c) {
  const Type *t = c.t, *a0 = c.a0;
  uint32_t m = c.args[0];
  switch (c.fn) {
    case BuiltinFn::Determinant:  // of a float1x1: its element
      return nativeMatrix(a0) ? b_.ext(typeId(t), GLSLstd450Determinant, {m}) : components(m, a0)[0];
    case BuiltinFn::Transpose: {
      if (nativeMatrix(a0)) return b_.value(spv::OpTranspose, typeId(t), {m});
      std::vector<uint32_t> parts = components(m, a0), out;
      for (uint32_t r = 0; r < t->rows; ++r)
        for (uint32_t col = 0; col < t->cols; ++col) out.push_back(parts[col * a0->cols + r]);
      return matrixFromComponents(t, out);
    }
    case BuiltinFn::Inverse: {
      // Cg's matrices are SPIR-V's transposed, and the inverse of the
      // transpose is the transpose of the inverse: MatrixInverse as it is.
      if (nativeMatrix(a0)) return b_.ext(typeId(t), GLSLstd450MatrixInverse, {m});
      const Type* ft = types_.scalar(ScalarKind::Float);  // a float1x1: 1 / x
      uint32_t x = components(m, a0)[0];
      return matrixFromComponents(t, {b_.value(spv::OpFDiv, typeId(ft), {constant(ft, 1), x})});
    }
    default:
      break;
  }
  return noLowering(c);
}

// The bit functions: one SPIR-V instruction each, signed or unsigned as the
// first argument is (gp5's bitfieldExtract sign-extends from an int; findMSB
// of a negative int is its highest zero bit), and floatToIntBits's one NaN.
uint32_t Lowerer::builtinBits(const BuiltinCall& c) {
  struct Instruction {
    BuiltinFn fn;
    spv::Op op, uintOp;
  };
  static constexpr Instruction kInstructions[] = {
      {BuiltinFn::FloatToRawIntBits, spv::OpBitcast, spv::OpBitcast},
      {BuiltinFn::IntBitsToFloat, spv::OpBitcast, spv::OpBitcast},
      {BuiltinFn::BitCount, spv::OpBitCount, spv::OpBitCount},
      {BuiltinFn::BitfieldReverse, spv::OpBitReverse, spv::OpBitReverse},
      {BuiltinFn::BitfieldExtract, spv::OpBitFieldSExtract, spv::OpBitFieldUExtract},
      {BuiltinFn::BitfieldInsert, spv::OpBitFieldInsert, spv::OpBitFieldInsert},
  };
  const Type* t = c.t;
  bool u = c.a0->scalar == ScalarKind::UInt;
  for (const Instruction& i : kInstructions)
    if (i.fn == c.fn) return b_.value(u ? i.uintOp : i.op, typeId(t), c.args);
  if (c.fn == BuiltinFn::FindMSB) return b_.ext(typeId(t), u ? GLSLstd450FindUMsb : GLSLstd450FindSMsb, c.args);
  if (c.fn != BuiltinFn::FloatToIntBits) return noLowering(c);
  // Every NaN as 0x7fc00000 (Cg's reference page).
  uint32_t bits = b_.value(spv::OpBitcast, typeId(t), {c.args[0]});
  uint32_t nan = b_.value(spv::OpIsNan, typeId(types_.withScalar(c.a0, ScalarKind::Bool)), {c.args[0]});
  return b_.value(spv::OpSelect, typeId(t), {nan, constant(t, 0x7fc00000), bits});
}

// The packing functions of the NV fragment profiles.
uint32_t Lowerer::builtinPacking(const BuiltinCall& c) {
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
  const Type *t = c.t, *a0 = c.a0;
  const uint32_t u = b_.typeInt(false);
  for (const Packing& p : kPackings) {
    if (p.fn != c.fn) continue;
    if (p.pack) return b_.value(spv::OpBitcast, typeId(t), {b_.ext(u, p.op, {c.args[0]})});
    return b_.ext(typeId(t), p.op, {b_.value(spv::OpBitcast, u, {c.args[0]})});
  }
  if (c.fn == BuiltinFn::Pack4Byte) {
    // PK4B: each component clamped to [-128/127, 1] and stored biased,
    // round(127 v + 128), x in the low byte; not GLSL's two's-complement
    // packSnorm4x8.
    const Type* ut = types_.vector(ScalarKind::UInt, 4);
    uint32_t v = b_.ext(typeId(a0), GLSLstd450FClamp, {c.args[0], constant(a0, -128.0 / 127.0), constant(a0, 1)});
    uint32_t biased = b_.ext(typeId(a0), GLSLstd450Fma, {v, constant(a0, 127), constant(a0, 128)});
    uint32_t bytes = b_.value(spv::OpConvertFToU, typeId(ut), {b_.ext(typeId(a0), GLSLstd450Round, {biased})});
    uint32_t word = b_.value(spv::OpCompositeExtract, u, {bytes, 0});
    for (uint32_t k = 1; k < 4; ++k) {
      uint32_t byte = b_.value(spv::OpCompositeExtract, u, {bytes, k});
      word = b_.value(spv::OpBitwiseOr, u, {word, b_.value(spv::OpShiftLeftLogical, u, {byte, b_.constUint(8 * k)})});
    }
    return b_.value(spv::OpBitcast, typeId(t), {word});
  }
  if (c.fn != BuiltinFn::Unpack4Byte) return noLowering(c);
  // UP4B: (byte - 128) / 127, x from the low byte.
  const uint32_t f = typeId(types_.scalar(ScalarKind::Float));
  uint32_t word = b_.value(spv::OpBitcast, u, {c.args[0]});
  std::vector<uint32_t> parts;
  for (uint32_t k = 0; k < 4; ++k) {
    uint32_t byte = b_.value(spv::OpBitwiseAnd, u,
                             {b_.value(spv::OpShiftRightLogical, u, {word, b_.constUint(8 * k)}), b_.constUint(0xff)});
    uint32_t value = b_.value(spv::OpConvertUToF, f, {byte});
    parts.push_back(b_.value(spv::OpFDiv, f, {b_.value(spv::OpFSub, f, {value, b_.constFloat(128)}), b_.constFloat(127)}));
  }
  return b_.value(spv::OpCompositeConstruct, typeId(t), parts);
}

// ddx, ddy, fwidth (row by row for matrices) and clip: fragment programs
// alone reach them (sema, check_stage.cpp).
uint32_t Lowerer::builtinFragment(const BuiltinCall& c) {
  switch (c.fn) {
    case BuiltinFn::Ddx: return rowwise(spv::OpDPdx, c.t, c.args[0]);
    case BuiltinFn::Ddy: return rowwise(spv::OpDPdy, c.t, c.args[0]);
    case BuiltinFn::Fwidth: return rowwise(spv::OpFwidth, c.t, c.args[0]);
    case BuiltinFn::Clip: {  // discards the fragment when any component is below zero
      const Type* a0 = c.a0;
      const Type* bt = types_.withScalar(a0, ScalarKind::Bool);
      uint32_t below = b_.value(spv::OpFOrdLessThan, typeId(bt), {c.args[0], constant(a0, 0)});
      if (a0->components() > 1) below = b_.value(spv::OpAny, typeId(types_.scalar(ScalarKind::Bool)), {below});
      uint32_t kill = b_.id(), merge = b_.id();
      b_.op(spv::OpSelectionMerge, {merge, 0});
      b_.op(spv::OpBranchConditional, {below, kill, merge});
      b_.label(kill);
      b_.op(spv::OpKill);
      b_.label(merge);
      return 0;
    }
    default:
      return noLowering(c);
  }
}

}  // namespace cgvk
