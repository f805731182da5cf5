// Expressions and l-values.
#include <cmath>

#include "sema/opaque.h"
#include "lower/lower_impl.h"

namespace cgvk {

bool Lowerer::addressable(const Expr* e) const {
  switch (e->kind) {
    case ExprKind::Name: return true;
    case ExprKind::Member: return addressable(e->operands[0].get());
    case ExprKind::Index: {
      const Expr* base = e->operands[0].get();
      // An index into a swizzle is read from the value.
      if (base->kind == ExprKind::Member && base->memberKind != MemberKind::Field) return false;
      return addressable(base);
    }
    default: return false;
  }
}

LValue Lowerer::lvalue(const Expr* e) {
  if (e->type && e->type->kind == TypeKind::Sampler) {  // resolved at compile time (lower_samplers.cpp)
    LValue lv;
    lv.storage = spv::StorageClassUniformConstant;
    lv.type = lv.resultType = e->type;
    lv.pointer = samplerPointer(e);
    return lv;
  }
  switch (e->kind) {
    case ExprKind::Name: {
      auto it = vars_.find(e->var);
      if (it != vars_.end()) return it->second;
      auto bm = blockMember_.find(e->var);
      if (bm != blockMember_.end()) return uniformPlace(*bm->second);
      auto sv = samplerVars_.find(e->var);
      if (sv != samplerVars_.end()) {
        LValue lv;
        lv.storage = spv::StorageClassUniformConstant;
        lv.type = lv.resultType = e->var->type;
        lv.pointer = sv->second;
        return lv;
      }
      diags_.internal(e->loc, "variable '" + std::string(e->name) + "' has no storage");
      failed_ = true;
      LValue lv;
      lv.type = lv.resultType = e->type;
      lv.pointer = b_.localVariable(ptr(spv::StorageClassFunction, typeId(e->type)));
      return lv;
    }
    case ExprKind::Member: {
      LValue base = lvalue(e->operands[0].get());
      if (e->memberKind == MemberKind::Field) {
        const Type* ft = e->type;
        LValue lv = base;
        lv.type = lv.resultType = ft;
        if (base.value) {
          lv.value = b_.value(spv::OpCompositeExtract, typeId(ft), {base.value, static_cast<uint32_t>(e->fieldIndex)});
          return lv;
        }
        uint32_t pt = ptr(base.storage, base.block ? blockTypeId(ft, base.layout) : typeId(ft));
        int field = base.block ? static_cast<int>(blockField(base.type, e->fieldIndex)) : e->fieldIndex;
        lv.pointer = b_.value(spv::OpAccessChain, pt, {base.pointer, b_.constInt(field)});
        return lv;
      }
      if (e->memberKind == MemberKind::MatrixSwizzle) {
        base.matrixElems = e->swizzle;
        base.resultType = e->type;
        return base;
      }
      if (!base.swizzle.empty()) {  // v.zyx.xy: compose the selections
        Swizzle composed;
        for (uint32_t i : e->swizzle) composed.push_back(base.swizzle[i]);
        base.swizzle = composed;
      } else {
        base.swizzle = e->swizzle;
      }
      base.resultType = e->type;
      return base;
    }
    case ExprKind::Index: {
      LValue base = lvalue(e->operands[0].get());
      uint32_t index = expr(e->operands[1].get());
      // A one-component vector (a row of float3x1) is its own element 0.
      if (e->operands[0]->type->kind == TypeKind::Vector && e->operands[0]->type->cols == 1) return base;
      LValue lv = base;
      lv.type = lv.resultType = e->type;
      if (base.value) {
        const Expr* idx = e->operands[1].get();
        const Type* bt = e->operands[0]->type;
        if (idx->constant) {
          lv.value = b_.value(spv::OpCompositeExtract, typeId(e->type), {base.value, static_cast<uint32_t>(idx->constValue)});
          return lv;
        }
        if (bt->kind == TypeKind::Vector) {
          lv.value = b_.value(spv::OpVectorExtractDynamic, typeId(e->type), {base.value, index});
          return lv;
        }
        // A matrix row chosen at run time: from a copy in a variable.
        lv.value = 0;
        base.pointer = b_.localVariable(ptr(spv::StorageClassFunction, typeId(bt)));
        b_.op(spv::OpStore, {base.pointer, base.value});
      }
      // A component of a vector or a row of a matrix is stored as it is,
      // whatever the block's layout (a register holds a vector whole).
      const Type* bt = e->operands[0]->type;
      if (bt->kind == TypeKind::Vector || bt->kind == TypeKind::Matrix) lv.layout = BlockLayout::Std140;
      uint32_t pt = ptr(base.storage, base.block ? blockTypeId(e->type, lv.layout) : typeId(e->type));
      lv.pointer = b_.value(spv::OpAccessChain, pt, {base.pointer, index});
      return lv;
    }
    default: {
      // Not addressable: a temporary holding the value.
      uint32_t v = expr(e);
      LValue lv;
      lv.type = lv.resultType = e->type;
      lv.pointer = b_.localVariable(ptr(spv::StorageClassFunction, typeId(e->type)));
      b_.op(spv::OpStore, {lv.pointer, v});
      return lv;
    }
  }
}

LValue Lowerer::uniformPlace(const UniformRoot& r) {
  LValue lv;
  lv.storage = spv::StorageClassUniform;
  lv.block = true;
  lv.layout = r.buffer >= 0 ? BlockLayout::Registers : BlockLayout::Std140;
  lv.type = lv.resultType = r.type;
  lv.pointer = b_.value(spv::OpAccessChain, ptr(spv::StorageClassUniform, blockTypeId(r.type, lv.layout)),
                        {blockVars_[size_t(r.buffer + 1)], b_.constInt(static_cast<int32_t>(r.member))});
  return lv;
}

uint32_t Lowerer::loadBlock(uint32_t pointer, const Type* t, BlockLayout layout) {
  return fromBlock(b_.value(spv::OpLoad, blockTypeId(t, layout), {pointer}), t, layout);
}

uint32_t Lowerer::fromBlock(uint32_t v, const Type* t, BlockLayout layout) {
  if (layout == BlockLayout::Registers && t->kind == TypeKind::Matrix) return fromBlock(v, t, BlockLayout::Std140);
  bool rows = t->kind == TypeKind::Matrix && !nativeMatrix(t);
  if (t->kind == TypeKind::Struct || t->kind == TypeKind::Array || rows) {
    // Layout and value types differ: the value is rebuilt from the loaded
    // aggregate member by member (a matrix held as an array: row by row), one
    // load for the whole rather than an access chain and a load per leaf.
    std::vector<uint32_t> parts;
    uint32_t n = t->kind == TypeKind::Struct ? static_cast<uint32_t>(t->fields.size()) : rows ? t->rows : t->arraySize;
    for (uint32_t i = 0; i < n; ++i) {
      const Type* et = t->kind == TypeKind::Struct ? t->fields[i] : rows ? rowType(t) : t->element;
      if (!holdsData(et)) {  // samplers only: placeholders (lower_samplers.cpp)
        parts.push_back(placeholder(et));
        continue;
      }
      uint32_t index = t->kind == TypeKind::Struct ? blockField(t, static_cast<int>(i)) : i;
      parts.push_back(fromBlock(b_.value(spv::OpCompositeExtract, blockTypeId(et, layout), {v, index}), et, layout));
    }
    return b_.value(spv::OpCompositeConstruct, typeId(t), parts);
  }
  if (layout == BlockLayout::Registers && t->cols < 4) {  // the value's components of its register
    const Type* stored = t->scalar == ScalarKind::Bool ? types_.withScalar(t, ScalarKind::UInt) : t;
    if (t->kind == TypeKind::Scalar || t->cols == 1) {
      v = b_.value(spv::OpCompositeExtract, typeId(stored), {v, 0});
    } else {
      std::vector<uint32_t> operands = {v, v};
      for (uint32_t i = 0; i < t->cols; ++i) operands.push_back(i);
      v = b_.value(spv::OpVectorShuffle, typeId(stored), operands);
    }
  }
  if (t->scalar == ScalarKind::Bool) v = convertValue(v, types_.withScalar(t, ScalarKind::UInt), t);
  return v;
}

uint32_t Lowerer::load(const LValue& lv) {
  uint32_t v = lv.value   ? lv.value
               : lv.block ? loadBlock(lv.pointer, lv.type, lv.layout)
                          : b_.value(spv::OpLoad, typeId(lv.type), {lv.pointer});
  if (!lv.swizzle.empty()) {
    if (lv.type->isScalarLike()) {
      if (lv.swizzle.size() == 1) return v;
      return b_.value(spv::OpCompositeConstruct, typeId(lv.resultType), std::vector<uint32_t>(lv.swizzle.size(), v));
    }
    if (lv.swizzle.size() == 1) return b_.value(spv::OpCompositeExtract, typeId(lv.resultType), {v, lv.swizzle[0]});
    std::vector<uint32_t> ops = {v, v};
    ops.insert(ops.end(), lv.swizzle.begin(), lv.swizzle.end());
    return b_.value(spv::OpVectorShuffle, typeId(lv.resultType), ops);
  }
  if (!lv.matrixElems.empty()) {
    uint32_t st = scalarTypeId(lv.type->scalar);
    std::vector<uint32_t> parts;
    for (uint32_t rc : lv.matrixElems) {
      std::vector<uint32_t> ops = {v};
      for (uint32_t i : elementIndices(lv.type, rc / 4, rc % 4)) ops.push_back(i);
      parts.push_back(b_.value(spv::OpCompositeExtract, st, ops));
    }
    if (parts.size() == 1) return parts[0];
    return b_.value(spv::OpCompositeConstruct, typeId(lv.resultType), parts);
  }
  return v;
}

void Lowerer::store(const LValue& lv, uint32_t value) {
  if (lv.block || lv.value) {
    diags_.internal(Loc{}, lv.block ? "store into the uniform block" : "store into a variable nothing writes");
    failed_ = true;
    return;
  }
  auto storeParts = [&](const Swizzle& places, bool matrix) {
    uint32_t st = scalarTypeId(lv.type->scalar);
    for (size_t i = 0; i < places.size(); ++i) {
      uint32_t part = places.size() == 1 ? value : b_.value(spv::OpCompositeExtract, st, {value, static_cast<uint32_t>(i)});
      std::vector<uint32_t> chain = {lv.pointer};
      if (matrix) {
        for (uint32_t k : elementIndices(lv.type, places[i] / 4, places[i] % 4))
          chain.push_back(b_.constInt(static_cast<int32_t>(k)));
      } else {
        chain.push_back(b_.constInt(static_cast<int32_t>(places[i])));
      }
      uint32_t p = b_.value(spv::OpAccessChain, ptr(lv.storage, st), chain);
      b_.op(spv::OpStore, {p, part});
    }
  };
  if (!lv.swizzle.empty()) {
    if (lv.type->isScalarLike()) {
      b_.op(spv::OpStore, {lv.pointer, value});
      return;
    }
    storeParts(lv.swizzle, false);
    return;
  }
  if (!lv.matrixElems.empty()) {
    storeParts(lv.matrixElems, true);
    return;
  }
  b_.op(spv::OpStore, {lv.pointer, value});
}

uint32_t Lowerer::perRow(const Type* t, const std::function<uint32_t(const Type*, uint32_t)>& f) {
  const Type* row = types_.vector(t->scalar, t->cols);
  std::vector<uint32_t> rows;
  for (uint32_t r = 0; r < t->rows; ++r) rows.push_back(f(row, r));
  return b_.value(spv::OpCompositeConstruct, typeId(t), rows);
}

uint32_t Lowerer::contracted(uint32_t id) {
  if (precise_) b_.decorate(id, spv::DecorationNoContraction);
  return id;
}

uint32_t Lowerer::componentwise(spv::Op op, const Type* t, uint32_t a, uint32_t b, const Type* result) {
  if (!result) result = t;
  bool arithmetic = op == spv::OpFAdd || op == spv::OpFSub || op == spv::OpFMul || op == spv::OpFDiv;
  auto apply = [&](uint32_t type, uint32_t x, uint32_t y) {
    uint32_t id = b_.value(op, type, {x, y});
    return arithmetic ? contracted(id) : id;
  };
  if (t->kind != TypeKind::Matrix) return apply(typeId(result), a, b);
  const Type* row = rowType(t);
  return perRow(result, [&](const Type* resultRow, uint32_t r) {
    uint32_t ra = b_.value(spv::OpCompositeExtract, typeId(row), {a, r});
    uint32_t rb = b_.value(spv::OpCompositeExtract, typeId(row), {b, r});
    return apply(typeId(resultRow), ra, rb);
  });
}

uint32_t Lowerer::rowwise(spv::Op op, const Type* t, uint32_t v) {
  if (t->kind != TypeKind::Matrix) return b_.value(op, typeId(t), {v});
  return perRow(t, [&](const Type* row, uint32_t r) {
    return b_.value(op, typeId(row), {b_.value(spv::OpCompositeExtract, typeId(row), {v, r})});
  });
}

uint32_t Lowerer::binary(Tok op, const Type* t, const Type* result, uint32_t a, uint32_t b) {
  bool f = t->isFloatLike();
  bool u = t->scalar == ScalarKind::UInt;
  bool bl = t->scalar == ScalarKind::Bool;
  spv::Op o = spv::OpNop;
  switch (op) {
    case Tok::Plus: o = f ? spv::OpFAdd : spv::OpIAdd; break;
    case Tok::Minus: o = f ? spv::OpFSub : spv::OpISub; break;
    case Tok::Star: o = f ? spv::OpFMul : spv::OpIMul; break;
    case Tok::Slash: o = f ? spv::OpFDiv : u ? spv::OpUDiv : spv::OpSDiv; break;
    case Tok::Percent:
      if (!f && !u) return signedRemainder(t, result, a, b);
      o = f ? spv::OpFRem : spv::OpUMod;  // OpFRem: C's sign of the dividend
      break;
    case Tok::Less: o = f ? spv::OpFOrdLessThan : u ? spv::OpULessThan : spv::OpSLessThan; break;
    case Tok::Greater: o = f ? spv::OpFOrdGreaterThan : u ? spv::OpUGreaterThan : spv::OpSGreaterThan; break;
    case Tok::LessEqual: o = f ? spv::OpFOrdLessThanEqual : u ? spv::OpULessThanEqual : spv::OpSLessThanEqual; break;
    case Tok::GreaterEqual:
      o = f ? spv::OpFOrdGreaterThanEqual : u ? spv::OpUGreaterThanEqual : spv::OpSGreaterThanEqual;
      break;
    case Tok::EqualEqual: o = f ? spv::OpFOrdEqual : bl ? spv::OpLogicalEqual : spv::OpIEqual; break;
    case Tok::NotEqual: o = f ? spv::OpFUnordNotEqual : bl ? spv::OpLogicalNotEqual : spv::OpINotEqual; break;
    case Tok::AmpAmp: o = spv::OpLogicalAnd; break;
    case Tok::PipePipe: o = spv::OpLogicalOr; break;
    case Tok::Amp: o = bl ? spv::OpLogicalAnd : spv::OpBitwiseAnd; break;
    case Tok::Pipe: o = bl ? spv::OpLogicalOr : spv::OpBitwiseOr; break;
    case Tok::Caret: o = bl ? spv::OpLogicalNotEqual : spv::OpBitwiseXor; break;
    case Tok::Shl: o = spv::OpShiftLeftLogical; break;
    case Tok::Shr: o = u ? spv::OpShiftRightLogical : spv::OpShiftRightArithmetic; break;
    default: break;
  }
  return componentwise(o, t, a, b, result);
}

// C's remainder of signed ints, the sign of the dividend: a - b * (a / b),
// OpSDiv truncating toward zero. Not OpSRem: Vulkan leaves OpSRem and OpSMod
// undefined where an operand is negative ("Precision and Operation of SPIR-V
// Instructions"), and NVIDIA's driver gives (1, 1, 7, -7) for C's
// (1, -1, 1, -1) of 7 % 2, -7 % 2, 7 % -2, -7 % -2.
uint32_t Lowerer::signedRemainder(const Type* t, const Type* result, uint32_t a, uint32_t b) {
  uint32_t quotient = componentwise(spv::OpSDiv, t, a, b, result);
  return componentwise(spv::OpISub, t, a, componentwise(spv::OpIMul, t, b, quotient, result), result);
}

uint32_t Lowerer::unary(const Expr* e) {
  uint32_t v = expr(e->operands[0].get());
  const Type* t = e->type;
  switch (e->op) {
    case Tok::Minus: return rowwise(t->isFloatLike() ? spv::OpFNegate : spv::OpSNegate, t, v);
    case Tok::Bang: return rowwise(spv::OpLogicalNot, t, v);
    case Tok::Tilde: return rowwise(spv::OpNot, t, v);
    default: return v;
  }
}

uint32_t Lowerer::incDec(const Expr* e) {
  LValue lv = lvalue(e->operands[0].get());
  uint32_t old = load(lv);
  const Type* t = e->type;
  uint32_t one = constant(t, 1);
  uint32_t now = binary(e->op == Tok::PlusPlus ? Tok::Plus : Tok::Minus, t, t, old, one);
  store(lv, now);
  return e->kind == ExprKind::PreIncDec ? now : old;
}

uint32_t Lowerer::assign(const Expr* e) {
  const Expr* lhs = e->operands[0].get();
  const Expr* root = lhs;
  while (root->kind == ExprKind::Member || root->kind == ExprKind::Index) root = root->operands[0].get();
  PreciseScope precise(this, root->kind == ExprKind::Name && root->var && root->var->isPrecise);
  if (e->op == Tok::Assign && holdsSampler(lhs->type)) {
    aliasSamplers(lhs, e->operands[1].get());
    if (!holdsData(lhs->type)) return 0;  // a sampler assignment has no value at run time
  }
  LValue lv = lvalue(lhs);
  if (e->op == Tok::Assign) {
    uint32_t v = expr(e->operands[1].get());
    store(lv, v);
    return v;
  }
  Tok base = Tok::Eof;
  switch (e->op) {
    case Tok::PlusAssign: base = Tok::Plus; break;
    case Tok::MinusAssign: base = Tok::Minus; break;
    case Tok::StarAssign: base = Tok::Star; break;
    case Tok::SlashAssign: base = Tok::Slash; break;
    case Tok::PercentAssign: base = Tok::Percent; break;
    case Tok::AmpAssign: base = Tok::Amp; break;
    case Tok::PipeAssign: base = Tok::Pipe; break;
    case Tok::CaretAssign: base = Tok::Caret; break;
    case Tok::ShlAssign: base = Tok::Shl; break;
    case Tok::ShrAssign: base = Tok::Shr; break;
    default: break;
  }
  uint32_t old = load(lv);
  uint32_t rhs = expr(e->operands[1].get());
  // Sema gives the right side the operation's type (`int i; i *= 0.5` works
  // in float): the old value converts to it and the result back.
  const Type* opType = e->operands[1]->type;
  if (opType->scalar == lhs->type->scalar) opType = lhs->type;
  if (opType != lhs->type) old = convertValue(old, lhs->type, opType);
  uint32_t v = binary(base, opType, opType, old, rhs);
  if (opType != lhs->type) v = convertValue(v, opType, lhs->type);
  store(lv, v);
  return v;
}

uint32_t Lowerer::conditional(const Expr* e) {
  // Both branches are evaluated (Cg's ?: does not short-circuit), except
  // that a condition sema folded takes its operand alone when the other has
  // no effect to keep (ifStmt says why it matters).
  if (const Expr* cond = e->operands[0].get(); cond->constant) {
    const Expr* taken = e->operands[cond->constValue != 0 ? 1 : 2].get();
    const Expr* other = e->operands[cond->constValue != 0 ? 2 : 1].get();
    if (effectFree(other)) return expr(taken);
  }
  uint32_t c = expr(e->operands[0].get());
  uint32_t a = expr(e->operands[1].get());
  uint32_t b = expr(e->operands[2].get());
  const Type* t = e->type;
  const Type* ct = e->operands[0]->type;
  if (t->isNumeric() && t->kind != TypeKind::Matrix) {
    if (ct->components() == 1 && t->components() > 1)  // SPIR-V 1.0: the condition matches the result's size
      c = b_.value(spv::OpCompositeConstruct, boolType(t), std::vector<uint32_t>(t->components(), c));
    return b_.value(spv::OpSelect, typeId(t), {c, a, b});
  }
  // Matrices, structs and arrays: a branch storing the chosen value.
  uint32_t tmp = b_.localVariable(ptr(spv::StorageClassFunction, typeId(t)));
  uint32_t lt = b_.id(), lf = b_.id(), merge = b_.id();
  b_.op(spv::OpSelectionMerge, {merge, 0});
  b_.op(spv::OpBranchConditional, {c, lt, lf});
  b_.label(lt);
  b_.op(spv::OpStore, {tmp, a});
  b_.op(spv::OpBranch, {merge});
  b_.label(lf);
  b_.op(spv::OpStore, {tmp, b});
  b_.op(spv::OpBranch, {merge});
  b_.label(merge);
  return b_.value(spv::OpLoad, typeId(t), {tmp});
}

uint32_t Lowerer::member(const Expr* e) {
  if (addressable(e)) return load(lvalue(e));
  const Expr* base = e->operands[0].get();
  uint32_t v = expr(base);
  if (e->memberKind == MemberKind::Field)
    return b_.value(spv::OpCompositeExtract, typeId(e->type), {v, static_cast<uint32_t>(e->fieldIndex)});
  LValue lv;  // apply the selection to the value with load()'s selection logic
  lv.type = base->type;
  lv.resultType = e->type;
  lv.value = v;
  if (e->memberKind == MemberKind::Swizzle) lv.swizzle = e->swizzle;
  else lv.matrixElems = e->swizzle;
  return load(lv);
}

uint32_t Lowerer::index(const Expr* e) {
  if (addressable(e)) return load(lvalue(e));
  const Expr* base = e->operands[0].get();
  const Expr* idx = e->operands[1].get();
  uint32_t v = expr(base);
  if (base->type->kind == TypeKind::Vector && base->type->cols == 1) return v;  // as in lvalue()
  if (idx->constant)
    return b_.value(spv::OpCompositeExtract, typeId(e->type), {v, static_cast<uint32_t>(idx->constValue)});
  uint32_t i = expr(idx);
  if (base->type->kind == TypeKind::Vector) return b_.value(spv::OpVectorExtractDynamic, typeId(e->type), {v, i});
  uint32_t tmp = b_.localVariable(ptr(spv::StorageClassFunction, typeId(base->type)));
  b_.op(spv::OpStore, {tmp, v});
  uint32_t p = b_.value(spv::OpAccessChain, ptr(spv::StorageClassFunction, typeId(e->type)), {tmp, i});
  return b_.value(spv::OpLoad, typeId(e->type), {p});
}

std::vector<uint32_t> Lowerer::components(uint32_t v, const Type* t) {
  if (t->components() == 1 && t->kind != TypeKind::Matrix) return {v};
  uint32_t st = scalarTypeId(t->scalar);
  std::vector<uint32_t> out;
  if (t->kind == TypeKind::Vector) {
    for (uint32_t i = 0; i < t->cols; ++i) out.push_back(b_.value(spv::OpCompositeExtract, st, {v, i}));
    return out;
  }
  for (uint32_t r = 0; r < t->rows; ++r)
    for (uint32_t c = 0; c < t->cols; ++c) {
      std::vector<uint32_t> ops = {v};
      for (uint32_t i : elementIndices(t, r, c)) ops.push_back(i);
      out.push_back(b_.value(spv::OpCompositeExtract, st, ops));
    }
  return out;
}

uint32_t Lowerer::matrixFromComponents(const Type* t, const std::vector<uint32_t>& parts) {
  std::vector<uint32_t> rows;
  for (uint32_t r = 0; r < t->rows; ++r) {
    std::vector<uint32_t> comps(parts.begin() + r * t->cols, parts.begin() + (r + 1) * t->cols);
    rows.push_back(t->cols == 1 ? comps[0] : b_.value(spv::OpCompositeConstruct, typeId(rowType(t)), comps));
  }
  return b_.value(spv::OpCompositeConstruct, typeId(t), rows);
}

uint32_t Lowerer::constructor(const Expr* e) {
  const Type* t = e->type;
  if (t->kind == TypeKind::Struct) {  // members in order, converted by sema
    std::vector<uint32_t> members;
    for (auto& a : e->operands) members.push_back(expr(a.get()));
    return b_.value(spv::OpCompositeConstruct, typeId(t), members);
  }
  std::vector<uint32_t> parts;
  if (t->kind == TypeKind::Array) {  // GLSL's float[N](...): sema converted each element
    for (auto& a : e->operands) parts.push_back(expr(a.get()));
    return b_.value(spv::OpCompositeConstruct, typeId(t), parts);
  }
  if (e->operands.size() == 1) {
    const Expr* a = e->operands[0].get();
    return convertValue(expr(a), a->type, t);
  }
  if (t->kind == TypeKind::Vector) {
    // Vectors may be built from scalars and vectors directly; matrices
    // (float4(m2x2), float3(m1x1, v)) give their elements.
    for (auto& a : e->operands) {
      if (a->type->kind != TypeKind::Matrix) {
        parts.push_back(expr(a.get()));
        continue;
      }
      std::vector<uint32_t> c = components(expr(a.get()), a->type);
      parts.insert(parts.end(), c.begin(), c.end());
    }
    return b_.value(spv::OpCompositeConstruct, typeId(t), parts);
  }
  for (auto& a : e->operands) {
    std::vector<uint32_t> c = components(expr(a.get()), a->type);
    parts.insert(parts.end(), c.begin(), c.end());
  }
  if (t->kind != TypeKind::Matrix) return parts.empty() ? constant(t, 0) : parts[0];
  return matrixFromComponents(t, parts);
}

uint32_t Lowerer::initList(const Expr* e, const Type* t) {
  if (e->kind != ExprKind::InitList) return convertValue(expr(e), e->type, t);
  std::vector<uint32_t> parts;
  if (t->kind == TypeKind::Array || t->kind == TypeKind::Struct) {
    for (size_t i = 0; i < e->operands.size(); ++i)
      parts.push_back(initList(e->operands[i].get(), t->kind == TypeKind::Array ? t->element : t->fields[i]));
    return b_.value(spv::OpCompositeConstruct, typeId(t), parts);
  }
  for (auto& o : e->operands) {
    const Type* ot = o->kind == ExprKind::InitList ? o->type : o->type;
    uint32_t v = o->kind == ExprKind::InitList ? initList(o.get(), ot) : expr(o.get());
    std::vector<uint32_t> c = components(v, ot);
    parts.insert(parts.end(), c.begin(), c.end());
  }
  if (t->kind == TypeKind::Matrix) return matrixFromComponents(t, parts);
  if (t->kind == TypeKind::Scalar || t->components() == 1) return parts[0];
  return b_.value(spv::OpCompositeConstruct, typeId(t), parts);
}

namespace {
const Expr* placeOf(const Expr* a) {
  return a->kind == ExprKind::Convert && a->isLValue ? a->operands[0].get() : a;
}
}  // namespace

LValue Lowerer::outPlace(const Expr* a) { return lvalue(placeOf(a)); }

uint32_t Lowerer::loadOut(const Expr* a, const LValue& place) {
  uint32_t v = load(place);
  return placeOf(a) == a ? v : convertValue(v, placeOf(a)->type, a->type);
}

void Lowerer::storeOut(const Expr* a, const LValue& place, uint32_t value) {
  store(place, placeOf(a) == a ? value : convertValue(value, a->type, placeOf(a)->type));
}

uint32_t Lowerer::call(const Expr* e) {
  if (e->callKind == CallKind::Constructor) return constructor(e);
  if (e->callKind == CallKind::Builtin) return builtin(e);
  const FunctionDecl* f = e->callee->definition ? e->callee->definition : e->callee;
  bool inlined = opts_.inlineCalls && inlinable(f);  // at -O0 a call stays a call
  std::vector<uint32_t> args;
  struct CopyBack {
    const Expr* arg;
    LValue place;
    uint32_t temp;
  };
  std::vector<CopyBack> copies;
  for (size_t i = 0; i < f->params.size(); ++i) {
    const VarDecl* p = f->params[i].get();
    // A parameter past the arguments takes its default (sema allows it only
    // for in parameters with one), evaluated here as the argument would be.
    const Expr* a = i < e->operands.size() ? e->operands[i].get() : p->init.get();
    if (p->type->kind == TypeKind::Sampler) {
      args.push_back(lvalue(a).pointer);
      continue;
    }
    if (p->dir == ParamDir::In) {
      args.push_back(expr(a));
      // Each sampler of a struct argument follows it as a pointer (lowerFunction).
      std::vector<std::vector<int>> leaves = samplerLeaves(p->type);
      SamplerKey key;
      if (!leaves.empty() && !samplerSource(a, &key)) {
        args.push_back(samplerPointer(a));  // reports the unsupported expression
        continue;
      }
      for (const std::vector<int>& leaf : leaves) {
        SamplerKey k = key;
        k.second.insert(k.second.end(), leaf.begin(), leaf.end());
        args.push_back(resolveSampler(k, a->loc));
      }
      continue;
    }
    if (holdsSampler(p->type)) {  // sema refuses these (check_stage.cpp)
      diags_.internal(a->loc, "an out or inout parameter holds samplers");
      failed_ = true;
      return 0;
    }
    LValue place = outPlace(a);
    uint32_t temp = b_.localVariable(ptr(spv::StorageClassFunction, typeId(a->type)));
    if (p->dir == ParamDir::InOut) b_.op(spv::OpStore, {temp, loadOut(a, place)});
    args.push_back(temp);
    copies.push_back({a, place, temp});
  }
  uint32_t r = 0;
  if (inlined) {
    r = inlineBody(f, args);
  } else {
    std::vector<uint32_t> ops = {function(f)};
    ops.insert(ops.end(), args.begin(), args.end());
    r = b_.value(spv::OpFunctionCall, typeId(f->type), ops);
  }
  for (const CopyBack& c : copies) storeOut(c.arg, c.place, b_.value(spv::OpLoad, typeId(c.arg->type), {c.temp}));
  return r;
}

namespace {

// Whether the literal `o` converted to `to` is exactly `*value` in `to`'s
// scalar kind, so the conversion can be a constant (float4(p, 1) needs no
// OpConvertSToF): integers that float represents exactly, any literal to
// bool, float literals to float-like types.
bool literalConverts(const Expr* o, const Type* to, double* value) {
  bool toFloat = to->isFloatLike();
  switch (o->kind) {
    case ExprKind::BoolLit: *value = o->boolValue ? 1 : 0; return true;
    case ExprKind::IntLit: {
      double v = static_cast<double>(o->intValue);
      *value = v;
      if (to->scalar == ScalarKind::Bool) return true;
      if (toFloat) return std::fabs(v) <= 16777216.0;
      if (to->scalar == ScalarKind::Int) return v >= -2147483648.0 && v <= 2147483647.0;
      return to->scalar == ScalarKind::UInt && v >= 0 && v <= 4294967295.0;
    }
    case ExprKind::FloatLit:
      *value = o->floatValue;
      return toFloat || to->scalar == ScalarKind::Bool;
    default: return false;
  }
}

}  // namespace

uint32_t Lowerer::expr(const Expr* e) {
  switch (e->kind) {
    case ExprKind::IntLit: return constant(e->type, static_cast<double>(e->intValue));
    case ExprKind::FloatLit: return constant(e->type, e->floatValue);
    case ExprKind::BoolLit: return constant(e->type, e->boolValue ? 1 : 0);
    case ExprKind::Name: return load(lvalue(e));
    case ExprKind::Unary: return unary(e);
    case ExprKind::PreIncDec:
    case ExprKind::PostIncDec: return incDec(e);
    case ExprKind::Binary:
      return binary(e->op, e->operands[0]->type, e->type, expr(e->operands[0].get()), expr(e->operands[1].get()));
    case ExprKind::Assign: return assign(e);
    case ExprKind::Conditional: return conditional(e);
    case ExprKind::Comma:
      expr(e->operands[0].get());
      return expr(e->operands[1].get());
    case ExprKind::Call: return call(e);
    case ExprKind::Member: return member(e);
    case ExprKind::Index: return index(e);
    case ExprKind::Convert: {
      const Expr* o = e->operands[0].get();
      double folded = 0;
      if (e->type->isNumeric() && literalConverts(o, e->type, &folded)) return constant(e->type, folded);
      uint32_t v = expr(o);
      if (e->type->isNumeric() && o->type->isNumeric()) return convertValue(v, o->type, e->type);
      if (!o->type->isScalarLike()) return castValue(v, o->type, e->type);
      // (out_vertex)0: the scalar converted to every member (checkCast).
      std::function<uint32_t(const Type*)> fill = [&](const Type* t) -> uint32_t {
        if (t->isNumeric()) return convertValue(v, o->type, t);
        std::vector<uint32_t> parts;
        size_t n = t->kind == TypeKind::Struct ? t->fields.size() : t->arraySize;
        for (size_t i = 0; i < n; ++i) parts.push_back(fill(t->kind == TypeKind::Struct ? t->fields[i] : t->element));
        return b_.value(spv::OpCompositeConstruct, typeId(t), parts);
      };
      return fill(e->type);
    }
    case ExprKind::InitList: return initList(e, e->type);
    case ExprKind::Cast: break;  // sema turns casts into Converts
  }
  diags_.internal(e->loc, "unexpected expression in lowering");
  failed_ = true;
  return constant(types_.scalar(ScalarKind::Float), 0);
}

}  // namespace cgvk
