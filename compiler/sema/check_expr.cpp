// Expressions: names, operators with Cg's component-wise meaning, members,
// swizzles, indexing, casts, and constant folding for sizes and indices.
#include <cmath>

#include "sema/opaque.h"
#include "sema/sema_impl.h"

namespace cgvk {

namespace {

std::string opSpelling(Tok op) {
  std::string d = tokenDescription(op);
  return d;
}

bool isArithmetic(Tok op) {
  return op == Tok::Plus || op == Tok::Minus || op == Tok::Star || op == Tok::Slash || op == Tok::Percent;
}
bool isComparison(Tok op) {
  return op == Tok::Less || op == Tok::Greater || op == Tok::LessEqual || op == Tok::GreaterEqual ||
         op == Tok::EqualEqual || op == Tok::NotEqual;
}
bool isLogical(Tok op) { return op == Tok::AmpAmp || op == Tok::PipePipe; }

Tok compoundBase(Tok op) {
  switch (op) {
    case Tok::PlusAssign: return Tok::Plus;
    case Tok::MinusAssign: return Tok::Minus;
    case Tok::StarAssign: return Tok::Star;
    case Tok::SlashAssign: return Tok::Slash;
    case Tok::PercentAssign: return Tok::Percent;
    case Tok::AmpAssign: return Tok::Amp;
    case Tok::PipeAssign: return Tok::Pipe;
    case Tok::CaretAssign: return Tok::Caret;
    case Tok::ShlAssign: return Tok::Shl;
    case Tok::ShrAssign: return Tok::Shr;
    default: return Tok::Eof;
  }
}

// Swizzle letters: xyzw or rgba, one set per swizzle; GLSL's stpq is the
// third set, accepted with warning CV100.
constexpr int kGlslSwizzleSet = 2;
int swizzleIndex(char c, int* set) {
  static const char* const kSets[] = {"xyzw", "rgba", "stpq"};
  for (int s = 0; s < 3; ++s)
    for (int i = 0; i < 4; ++i)
      if (c == kSets[s][i]) {
        if (*set >= 0 && *set != s) return -1;
        *set = s;
        return i;
      }
  return -1;
}

}  // namespace

void Checker::foldConstant(Expr* e) {
  auto allConst = [&] {
    for (auto& o : e->operands)
      if (!o->constant) return false;
    return !e->operands.empty();
  };
  switch (e->kind) {
    case ExprKind::Unary:
      if (!allConst() || e->type->components() != 1) return;
      e->constant = true;
      e->constValue = e->op == Tok::Minus ? -e->operands[0]->constValue
                      : e->op == Tok::Bang ? (e->operands[0]->constValue == 0)
                                           : e->operands[0]->constValue;
      return;
    case ExprKind::Binary: {
      if (!allConst() || e->type->components() != 1) return;
      double a = e->operands[0]->constValue, b = e->operands[1]->constValue;
      bool isInt = e->operands[0]->type->scalar == ScalarKind::Int;
      double v = 0;
      switch (e->op) {
        case Tok::Plus: v = a + b; break;
        case Tok::Minus: v = a - b; break;
        case Tok::Star: v = a * b; break;
        case Tok::Slash:
          if (b == 0) return;
          v = isInt ? std::trunc(a / b) : a / b;
          break;
        case Tok::Percent:
          if (b == 0) return;
          v = std::fmod(a, b);
          break;
        case Tok::Less: v = a < b; break;
        case Tok::Greater: v = a > b; break;
        case Tok::LessEqual: v = a <= b; break;
        case Tok::GreaterEqual: v = a >= b; break;
        case Tok::EqualEqual: v = a == b; break;
        case Tok::NotEqual: v = a != b; break;
        case Tok::AmpAmp: v = a != 0 && b != 0; break;
        case Tok::PipePipe: v = a != 0 || b != 0; break;
        case Tok::Shl: v = static_cast<double>(static_cast<int64_t>(a) << (static_cast<int64_t>(b) & 31)); break;
        case Tok::Shr: v = static_cast<double>(static_cast<int64_t>(a) >> (static_cast<int64_t>(b) & 31)); break;
        case Tok::Amp: v = static_cast<double>(static_cast<int64_t>(a) & static_cast<int64_t>(b)); break;
        case Tok::Pipe: v = static_cast<double>(static_cast<int64_t>(a) | static_cast<int64_t>(b)); break;
        case Tok::Caret: v = static_cast<double>(static_cast<int64_t>(a) ^ static_cast<int64_t>(b)); break;
        default: return;
      }
      e->constant = true;
      e->constValue = v;
      return;
    }
    case ExprKind::Conditional:
      if (!allConst() || e->type->components() != 1) return;
      e->constant = true;
      e->constValue = e->operands[0]->constValue != 0 ? e->operands[1]->constValue : e->operands[2]->constValue;
      return;
    default:
      return;
  }
}

void Checker::checkName(Expr* e) {
  VarDecl* v = lookup(e->name);
  if (!v) {
    diags_.report(DiagId::UndefinedVariable, e->loc, "undefined variable '" + std::string(e->name) + "'", e->length);
    e->type = types_.error();
    return;
  }
  e->var = v;
  e->type = v->type;
  v->referenced = true;
  // Global uniforms and constants are read-only; parameters (uniform ones
  // too) are the function's own copies.
  // Constants are read-only; uniforms (global ones too, as cgc allowed) can
  // be written: the program then works on its own copy.
  e->isLValue = !v->isConst;
  if (v->isConstant && e->type->components() == 1) {
    e->constant = true;
    e->constValue = v->constValue;
  }
}

void Checker::requireLValue(Expr* e, const char* what) {
  if (e->type->isError() || e->isLValue) return;
  std::string why = e->var && e->var->isGlobal && e->var->isUniform ? " (uniform variables are read-only)"
                    : e->var && e->var->isConst                     ? " (it is const)"
                                                                     : "";
  diags_.report(DiagId::NotAssignable, e->loc, std::string(what) + " needs an assignable l-value" + why, e->length);
}

void Checker::markWritten(Expr* e) {
  while (e && (e->kind == ExprKind::Member || e->kind == ExprKind::Index)) e = e->operands[0].get();
  if (e && e->var) e->var->written = true;
}

void Checker::checkUnary(ExprPtr& ep) {
  Expr* e = ep.get();
  checkExpr(e->operands[0]);
  const Type* t = e->operands[0]->type;
  if (t->isError()) { e->type = t; return; }
  if (!t->isNumeric()) {
    diags_.report(DiagId::IncompatibleTypes, e->loc, "operator " + opSpelling(e->op) + " cannot take '" + t->name + "'", 1);
    e->type = types_.error();
    return;
  }
  switch (e->op) {
    case Tok::Bang:
      e->type = types_.withScalar(t, ScalarKind::Bool);
      break;
    case Tok::Tilde:
      e->type = types_.withScalar(t, ScalarKind::Int);
      if (t->isFloatLike()) {
        diags_.report(DiagId::IncompatibleTypes, e->loc, "operator '~' needs integer operands, not '" + t->name + "'", 1);
        e->type = types_.error();
        return;
      }
      break;
    default:  // + and -: bool promotes to int
      e->type = t->scalar == ScalarKind::Bool ? types_.withScalar(t, ScalarKind::Int) : t;
      break;
  }
  e->operands[0] = convert(std::move(e->operands[0]), e->type, "a unary operator");
  foldConstant(e);
}

void Checker::checkIncDec(Expr* e) {
  checkExpr(e->operands[0]);
  const Type* t = e->operands[0]->type;
  e->type = t;
  if (t->isError()) return;
  if (!t->isNumeric() || t->scalar == ScalarKind::Bool) {
    diags_.report(DiagId::IncompatibleTypes, e->loc, "operator " + opSpelling(e->op) + " cannot take '" + t->name + "'", 2);
    e->type = types_.error();
    return;
  }
  requireLValue(e->operands[0].get(), "increment or decrement");
  markWritten(e->operands[0].get());
}

void Checker::checkBinary(ExprPtr& ep) {
  Expr* e = ep.get();
  checkExpr(e->operands[0]);
  checkExpr(e->operands[1]);
  const Type* a = e->operands[0]->type;
  const Type* b = e->operands[1]->type;
  if (a->isError() || b->isError()) { e->type = types_.error(); return; }
  bool truncated = false;
  const Type* common = commonType(a, b, e->loc, &truncated);
  if (common->isError()) {
    diags_.report(DiagId::IncompatibleTypes, e->loc,
                  "incompatible types '" + a->name + "' and '" + b->name + "' for operator " + opSpelling(e->op),
                  e->length);
    e->type = common;
    return;
  }
  const char* what = "a binary operator";
  if (isLogical(e->op)) {
    // && and || are component-wise and evaluate both sides (Cg 3.1, "Operators").
    common = types_.withScalar(common, ScalarKind::Bool);
    e->type = common;
  } else if (isComparison(e->op)) {
    e->type = types_.withScalar(common, ScalarKind::Bool);
    // Ordering compares bools as numbers, true 1 and false 0 (Cg 3.1,
    // "Operators"); == and != compare them as they are.
    if (common->scalar == ScalarKind::Bool && e->op != Tok::EqualEqual && e->op != Tok::NotEqual)
      common = types_.withScalar(common, ScalarKind::Int);
  } else if (isArithmetic(e->op)) {
    if (common->scalar == ScalarKind::Bool) common = types_.withScalar(common, ScalarKind::Int);
    e->type = common;
  } else {  // & | ^ << >>
    if (common->isFloatLike()) {
      diags_.report(DiagId::IncompatibleTypes, e->loc,
                    "operator " + opSpelling(e->op) + " needs integer operands, not '" + common->name + "'", e->length);
      e->type = types_.error();
      return;
    }
    if (common->scalar == ScalarKind::Bool && e->op != Tok::Amp && e->op != Tok::Pipe && e->op != Tok::Caret)
      common = types_.withScalar(common, ScalarKind::Int);
    e->type = common;
  }
  e->operands[0] = convert(std::move(e->operands[0]), common, what);
  e->operands[1] = convert(std::move(e->operands[1]), common, what);
  foldConstant(e);
}

void Checker::checkAssign(ExprPtr& ep) {
  Expr* e = ep.get();
  checkExpr(e->operands[0]);
  checkExpr(e->operands[1]);
  Expr* lhs = e->operands[0].get();
  e->type = lhs->type;
  if (lhs->type->isError() || e->operands[1]->type->isError()) return;
  requireLValue(lhs, "assignment");
  markWritten(lhs);
  if (e->op != Tok::Assign) {
    Tok base = compoundBase(e->op);
    if (!lhs->type->isNumeric()) {
      diags_.report(DiagId::IncompatibleTypes, e->loc, "compound assignment to '" + lhs->type->name + "'", e->length);
      e->type = types_.error();
      return;
    }
    if ((base == Tok::Amp || base == Tok::Pipe || base == Tok::Caret || base == Tok::Shl || base == Tok::Shr) &&
        lhs->type->isFloatLike()) {
      diags_.report(DiagId::IncompatibleTypes, e->loc, "bitwise assignment needs an integer l-value", e->length);
      e->type = types_.error();
      return;
    }
    // `a op= b` is `a = (T)(a op b)` with the operation done in the usual
    // arithmetic conversions (C99 6.5.16.2): `int i = 7; i *= 0.5;` is 3. The
    // right side takes the operation's type; lowering converts `a` to it and
    // the result back. Bitwise operators and shifts keep the left side's
    // type (they take integers only).
    const Type* rhs = e->operands[1]->type;
    if (isArithmetic(base) && rhs->isNumeric() && rhs->scalar != lhs->type->scalar) {
      bool truncated = false;
      const Type* common = commonType(lhs->type, rhs, e->loc, &truncated);
      if (!common->isError() && common->scalar != ScalarKind::Bool && common->scalar != lhs->type->scalar) {
        const Type* opType = types_.withScalar(lhs->type, common->scalar);
        e->operands[1] = convert(std::move(e->operands[1]), opType, "a compound assignment");
        return;
      }
    }
  }
  e->operands[1] = convert(std::move(e->operands[1]), lhs->type, "an assignment");
}

void Checker::checkConditional(ExprPtr& ep) {
  Expr* e = ep.get();
  for (auto& o : e->operands) checkExpr(o);
  const Type* c = e->operands[0]->type;
  const Type* a = e->operands[1]->type;
  const Type* b = e->operands[2]->type;
  if (c->isError() || a->isError() || b->isError()) { e->type = types_.error(); return; }
  const Type* result = nullptr;
  if (a == b) {
    result = a;
  } else {
    bool truncated = false;
    result = commonType(a, b, e->loc, &truncated);
    if (result->isError()) {
      diags_.report(DiagId::IncompatibleTypes, e->loc,
                    "the branches of '?:' have incompatible types '" + a->name + "' and '" + b->name + "'", 1);
      e->type = result;
      return;
    }
  }
  // A vector condition with scalar branches selects per component: the
  // branches smear to the condition's size, as scalars do everywhere.
  if (c->isNumeric() && c->components() > 1 && result->isNumeric() && result->isScalarLike() &&
      c->kind == TypeKind::Vector)
    result = types_.vector(result->scalar, c->components());
  e->type = result;
  if (!c->isNumeric()) {
    diags_.report(DiagId::BadCondition, e->operands[0]->loc, "the condition of '?:' must be numeric", 1);
    return;
  }
  // A vector condition selects per component (Cg 3.1, "Operators").
  const Type* condType = c->components() == 1 ? types_.scalar(ScalarKind::Bool)
                                               : types_.withScalar(result, ScalarKind::Bool);
  if (c->components() != 1 && (!result->isNumeric() || result->components() != c->components())) {
    diags_.report(DiagId::IncompatibleTypes, e->operands[0]->loc,
                  "a '" + c->name + "' condition selects components of a vector of the same size, not '" +
                      result->name + "'",
                  1);
    return;
  }
  e->operands[0] = convert(std::move(e->operands[0]), condType, "a '?:' condition");
  if (result->isNumeric()) {
    e->operands[1] = convert(std::move(e->operands[1]), result, "a '?:' branch");
    e->operands[2] = convert(std::move(e->operands[2]), result, "a '?:' branch");
  }
  foldConstant(e);
}

void Checker::checkMember(Expr* e) {
  checkExpr(e->operands[0]);
  const Type* t = e->operands[0]->type;
  e->type = types_.error();
  if (t->isError()) return;
  e->isLValue = e->operands[0]->isLValue;
  if (t->kind == TypeKind::Struct) {
    for (size_t i = 0; i < t->fieldNames.size(); ++i)
      if (t->fieldNames[i] == e->name) {
        e->memberKind = MemberKind::Field;
        e->fieldIndex = static_cast<int>(i);
        e->type = t->fields[i];
        return;
      }
    diags_.report(DiagId::NotAMember, e->loc, "'" + std::string(e->name) + "' is not a member of '" + t->name + "'", e->length);
    return;
  }
  auto bad = [&](const std::string& why) {
    diags_.report(DiagId::BadSwizzle, e->loc, "invalid swizzle '" + std::string(e->name) + "' of '" + t->name + "': " + why,
                  e->length);
  };
  if (t->kind == TypeKind::Scalar || t->kind == TypeKind::Vector) {
    uint32_t size = t->components();
    if (e->name.size() > 4) return bad("at most 4 components");
    int set = -1;
    for (char ch : e->name) {
      int i = swizzleIndex(ch, &set);
      if (i < 0) return bad("use one of the sets xyzw or rgba");
      if (static_cast<uint32_t>(i) >= size) return bad(std::string("component '") + ch + "' is out of range");
      e->swizzle.push_back(static_cast<uint32_t>(i));
    }
    if (set == kGlslSwizzleSet) {
      std::string cg;
      for (uint32_t i : e->swizzle) cg += "xyzw"[i];
      diags_.report(DiagId::GlslSpelling, e->loc,
                    "swizzle '" + std::string(e->name) + "' uses GLSL's stpq set; Cg writes it '" + cg + "'", e->length);
    }
    for (size_t i = 0; i < e->swizzle.size(); ++i)
      for (size_t j = i + 1; j < e->swizzle.size(); ++j)
        if (e->swizzle[i] == e->swizzle[j]) e->isLValue = false;  // repeats can be read, not written
    e->memberKind = MemberKind::Swizzle;
    e->type = e->swizzle.size() == 1 ? types_.scalar(t->scalar) : types_.vector(t->scalar, e->swizzle.size());
    return;
  }
  if (t->kind == TypeKind::Matrix) {
    // _m00 (zero-based) and _11 (one-based) element selectors, repeated.
    std::string_view s = e->name;
    size_t i = 0;
    while (i < s.size()) {
      if (s[i] != '_') return bad("matrix swizzles are _mRC or _RC sequences");
      bool zeroBased = i + 1 < s.size() && s[i + 1] == 'm';
      size_t p = i + (zeroBased ? 2 : 1);
      if (p + 2 > s.size()) return bad("incomplete element selector");
      int r = s[p] - '0', c = s[p + 1] - '0';
      if (!zeroBased) { --r; --c; }
      if (r < 0 || c < 0 || static_cast<uint32_t>(r) >= t->rows || static_cast<uint32_t>(c) >= t->cols)
        return bad("element out of range");
      if (e->swizzle.size() == 4) return bad("1 to 4 elements");
      e->swizzle.push_back(static_cast<uint32_t>(r * 4 + c));
      i = p + 2;
    }
    if (e->swizzle.empty()) return bad("1 to 4 elements");
    e->memberKind = MemberKind::MatrixSwizzle;
    e->type = e->swizzle.size() == 1 ? types_.scalar(t->scalar) : types_.vector(t->scalar, e->swizzle.size());
    return;
  }
  // `a.length` is the number of elements of an array (Cg 3.1, "Arrays"): a
  // constant int, so the array expression itself is not evaluated.
  if (t->kind == TypeKind::Array && e->name == "length" && t->arraySize > 0) {
    e->kind = ExprKind::IntLit;
    e->intValue = t->arraySize;
    e->operands.clear();
    e->isLValue = false;
    e->type = types_.scalar(ScalarKind::Int);
    e->constant = true;
    e->constValue = t->arraySize;
    return;
  }
  diags_.report(DiagId::NotAMember, e->loc, "'" + t->name + "' has no members", e->length);
}

void Checker::checkIndex(Expr* e) {
  checkExpr(e->operands[0]);
  checkExpr(e->operands[1]);
  const Type* t = e->operands[0]->type;
  const Type* it = e->operands[1]->type;
  e->type = types_.error();
  if (t->isError() || it->isError()) return;
  if (!it->isNumeric() || it->components() != 1) {
    diags_.report(DiagId::BadIndex, e->operands[1]->loc, "an index must be a scalar, not '" + it->name + "'", 1);
    return;
  }
  e->operands[1] = convert(std::move(e->operands[1]), types_.scalar(ScalarKind::Int), "an index");
  uint32_t bound = 0;
  switch (t->kind) {
    case TypeKind::Array: e->type = t->element; bound = t->arraySize; break;
    case TypeKind::Vector: e->type = types_.scalar(t->scalar); bound = t->cols; break;
    case TypeKind::Matrix: e->type = types_.vector(t->scalar, t->cols); bound = t->rows; break;  // m[i] is row i
    default:
      diags_.report(DiagId::BadIndex, e->loc, "'" + t->name + "' cannot be indexed", 1);
      return;
  }
  // An unsized array is an AttribArray outside a geometry program, which
  // is an error where the entry reaches it (check_stage.cpp).
  if (e->operands[1]->constant && !(t->kind == TypeKind::Array && bound == 0)) {
    double i = e->operands[1]->constValue;
    const Expr* base = e->operands[0].get();
    const bool attribArray = base->kind == ExprKind::Name && base->var && isAttribArray(base->var);
    std::string message =
        "index " + std::to_string(static_cast<int64_t>(i)) + " is out of range for '" + t->name + "'";
    if ((i < 0 || i >= bound) && attribArray && current_)
      attribIndexes_.push_back({current_, e->operands[1]->loc, std::move(message)});  // demoteUnreached
    else if (i < 0 || i >= bound)
      diags_.report(DiagId::BadIndex, e->operands[1]->loc, message, 1);
  }
  e->isLValue = e->operands[0]->isLValue;
}

void Checker::checkCast(ExprPtr& ep) {
  Expr* e = ep.get();
  const Type* to = resolveType(*e->castType, nullptr, e->loc);
  checkExpr(e->operands[0]);
  const Type* from = e->operands[0]->type;
  if (to->isError() || from->isError()) { ep->type = types_.error(); return; }
  // A scalar cast to a struct sets each member to it, as cgc and HLSL did
  // (libretro's `out_vertex OUT = (out_vertex)0;`).
  bool smearStruct = to->kind == TypeKind::Struct && from->isScalarLike() && !holdsSampler(to);
  bool ok = from == to || smearStruct || explicitlyConverts(from, to);
  if (!ok) {
    diags_.report(DiagId::IncompatibleTypes, e->loc, "cannot cast '" + from->name + "' to '" + to->name + "'", 1);
    ep->type = types_.error();
    return;
  }
  // An explicit cast truncates silently: replace the Cast by a Convert.
  ExprPtr operand = std::move(e->operands[0]);
  if (from == to) { ep = std::move(operand); return; }
  auto c = tu_.makeExpr(ExprKind::Convert, e->loc);
  c->type = to;
  c->constant = operand->constant && to->isNumeric() && to->components() == 1;
  c->constValue = constantAs(operand->constValue, to->scalar);
  c->operands.push_back(std::move(operand));
  ep = std::move(c);
}

void Checker::checkExpr(ExprPtr& e) {
  if (!e) return;
  if (e->type) return;  // already checked (shared by a recovery path)
  switch (e->kind) {
    case ExprKind::IntLit:
      e->type = types_.scalar(e->suffix == 'u' ? ScalarKind::UInt : ScalarKind::Int);
      e->constant = true;
      e->constValue = static_cast<double>(e->intValue);
      if (e->suffix == 'u' ? e->intValue > int64_t(UINT32_MAX) : e->intValue > INT32_MAX + 1LL)
        diags_.report(DiagId::BadNumber, e->loc,
                      std::string("integer literal is too large for '") + (e->suffix == 'u' ? "unsigned int" : "int") +
                          "'",
                      e->length);
      return;
    case ExprKind::FloatLit:
      e->type = types_.scalar(e->suffix == 'h' ? ScalarKind::Half : e->suffix == 'x' ? ScalarKind::Fixed : ScalarKind::Float);
      e->constant = true;
      e->constValue = e->floatValue;
      return;
    case ExprKind::BoolLit:
      e->type = types_.scalar(ScalarKind::Bool);
      e->constant = true;
      e->constValue = e->boolValue ? 1 : 0;
      return;
    case ExprKind::Name: return checkName(e.get());
    case ExprKind::Unary: return checkUnary(e);
    case ExprKind::PreIncDec:
    case ExprKind::PostIncDec: return checkIncDec(e.get());
    case ExprKind::Binary: return checkBinary(e);
    case ExprKind::Assign: return checkAssign(e);
    case ExprKind::Conditional: return checkConditional(e);
    case ExprKind::Comma:
      checkExpr(e->operands[0]);
      checkExpr(e->operands[1]);
      e->type = e->operands[1]->type;
      return;
    case ExprKind::Call: return checkCall(e);
    case ExprKind::Cast: return checkCast(e);
    case ExprKind::Member: return checkMember(e.get());
    case ExprKind::Index: return checkIndex(e.get());
    case ExprKind::InitList:
      diags_.report(DiagId::SyntaxError, e->loc, "an initializer list can only initialize a declaration", 1);
      e->type = types_.error();
      return;
    case ExprKind::Convert:
      return;
  }
}

}  // namespace cgvk
