// Cg's implicit conversions (Cg 3.1 specification, "Type conversions"):
// scalar kinds convert freely, a scalar smears to any vector or matrix, and
// a vector or matrix truncates to a smaller one with a warning.
#include "sema/opaque.h"
#include "sema/sema_impl.h"

namespace cgvk {

namespace {

// The shape of a numeric type, with 1-vectors counted as scalars.
struct Shape {
  TypeKind kind;
  uint32_t rows, cols;
};

Shape shapeOf(const Type* t) {
  if (t->isScalarLike()) return {TypeKind::Scalar, 1, 1};
  return {t->kind, t->rows, t->cols};
}

constexpr int kTruncationCost = 8;
constexpr int kSmearCost = 4;
constexpr int kReshapeCost = 2;

// float1x3 and float3x1 hold a float3's components as a matrix, and float1x1
// a scalar's: they convert into each other both ways (nedi's shaders write
// `float3 c = mul(float1x2(a), x)`).
bool reshapes(const Type* a, const Type* b) {
  auto line = [](const Type* t) { return t->kind == TypeKind::Matrix && (t->rows == 1 || t->cols == 1); };
  return ((line(a) && !b->isError() && b->kind != TypeKind::Matrix) || (line(b) && a->kind != TypeKind::Matrix)) &&
         a->components() == b->components();
}

// Where an expression starts: its leftmost operand (`p.x` starts at `p`).
Loc startOf(const Expr* e) {
  while (!e->operands.empty() &&
         (e->kind == ExprKind::Member || e->kind == ExprKind::Index || e->kind == ExprKind::Binary ||
          e->kind == ExprKind::Assign || e->kind == ExprKind::Conditional || e->kind == ExprKind::PostIncDec ||
          e->kind == ExprKind::Comma || e->kind == ExprKind::Convert))
    e = e->operands[0].get();
  return e->loc;
}

}  // namespace

// bool < int < fixed < half < float: the result of mixing two kinds is the higher.
int Checker::scalarRank(ScalarKind k) {
  switch (k) {
    case ScalarKind::Bool: return 0;
    case ScalarKind::Int: return 1;
    case ScalarKind::UInt: return 1;
    case ScalarKind::Fixed: return 2;
    case ScalarKind::Half: return 3;
    case ScalarKind::Float: return 4;
  }
  return 4;
}

int Checker::conversionCost(const Type* from, const Type* to) const {
  if (from == to || from->isError() || to->isError()) return 0;
  if (!from->isNumeric() || !to->isNumeric()) return kNoConversion;
  int kindCost = 0;
  if (from->scalar != to->scalar) {
    int rf = scalarRank(from->scalar), rt = scalarRank(to->scalar);
    kindCost = (rf == 0 || rt == 0) ? 3 : rt > rf ? 1 : 2;
  }
  Shape f = shapeOf(from), t = shapeOf(to);
  if (f.kind == TypeKind::Scalar && t.kind == TypeKind::Scalar) return kindCost;
  if (reshapes(from, to)) return kReshapeCost + kindCost;
  if (f.kind == TypeKind::Scalar) return kSmearCost + kindCost;
  if (f.kind == t.kind && f.rows == t.rows && f.cols == t.cols) return kindCost;
  if (f.kind == TypeKind::Vector && t.kind == TypeKind::Scalar) return kTruncationCost + kindCost;
  // A matrix to a scalar selects element (0, 0); a matrix and a vector of
  // the same total size convert into each other, row by row (Cg 3.1's
  // conversion table: allowed, with a warning when implicit).
  if (f.kind == TypeKind::Matrix && t.kind == TypeKind::Scalar) return kTruncationCost + kindCost;
  if (f.kind != t.kind && from->components() == to->components()) return kTruncationCost + kindCost;
  if (f.kind == TypeKind::Vector && t.kind == TypeKind::Vector && t.cols < f.cols) return kTruncationCost + kindCost;
  if (f.kind == TypeKind::Matrix && t.kind == TypeKind::Matrix && t.rows <= f.rows && t.cols <= f.cols)
    return kTruncationCost + kindCost;
  return kNoConversion;
}

ExprPtr Checker::convert(ExprPtr e, const Type* to, const char* what) {
  if (!e || !e->type || e->type == to || e->type->isError() || to->isError()) return e;
  int cost = conversionCost(e->type, to);
  if (cost >= kNoConversion) {
    diags_.report(DiagId::IncompatibleTypes, e->loc,
                  "cannot convert '" + e->type->name + "' to '" + to->name + "' in " + what, e->length);
    e->type = types_.error();
    return e;
  }
  Shape f = shapeOf(e->type), t = shapeOf(to);
  bool truncates = (f.kind != TypeKind::Scalar && t.kind == TypeKind::Scalar && e->type->components() > 1) ||
                   (f.kind == t.kind && (t.cols < f.cols || t.rows < f.rows));
  bool reshaped = f.kind != t.kind && f.kind != TypeKind::Scalar && t.kind != TypeKind::Scalar &&
                  !reshapes(e->type, to);
  if (truncates)
    diags_.report(DiagId::ImplicitTruncation, startOf(e.get()),
                  "implicit cast from '" + e->type->name + "' to '" + to->name + "' truncates in " + what, e->length);
  if (reshaped)
    diags_.report(DiagId::ImplicitTruncation, startOf(e.get()),
                  "implicit cast from '" + e->type->name + "' to '" + to->name + "' reshapes it in " + what +
                      "; write a cast if it is meant",
                  e->length);
  bool narrows = e->type->isFloatLike() && (to->scalar == ScalarKind::Int || to->scalar == ScalarKind::UInt) &&
                 !(e->constant && e->constValue == static_cast<double>(static_cast<int64_t>(e->constValue)));
  if (narrows)
    diags_.report(DiagId::ImplicitNarrowing, startOf(e.get()),
                  "implicit conversion from '" + e->type->name + "' to '" + to->name + "' in " + what +
                      " loses precision; write a cast if it is meant",
                  e->length);
  auto c = tu_.makeExpr(ExprKind::Convert, e->loc);
  c->length = e->length;
  c->type = to;
  c->constant = e->constant;
  c->constValue = constantAs(e->constValue, to->scalar);
  c->operands.push_back(std::move(e));
  return c;
}

// The casts Cg allows only when written (Cg 3.1's conversion table, E):
// a struct to another of as many members that convert one by one, or to the
// type of its first member; an array to another of as many elements that
// convert; a vector and an array of as many scalars; a matrix and an array
// of its rows.
bool Checker::explicitlyConverts(const Type* from, const Type* to) {
  if (from == to) return true;
  if (holdsSampler(from) || holdsSampler(to)) return false;
  if (conversionCost(from, to) < kNoConversion) return true;
  if (from->kind == TypeKind::Struct && to->kind == TypeKind::Struct) {
    if (from->fields.size() != to->fields.size()) return false;
    for (size_t i = 0; i < from->fields.size(); ++i)
      if (!explicitlyConverts(from->fields[i], to->fields[i])) return false;
    return true;
  }
  if (from->kind == TypeKind::Struct) return !from->fields.empty() && explicitlyConverts(from->fields[0], to);
  if (from->kind == TypeKind::Array && to->kind == TypeKind::Array)
    return from->arraySize == to->arraySize && from->arraySize > 0 &&
           conversionCost(from->element, to->element) < kNoConversion;
  auto arrayOf = [](const Type* a, TypeKind elementKind, uint32_t count) {
    return a->kind == TypeKind::Array && a->arraySize == count &&
           (elementKind == TypeKind::Scalar ? a->element->isScalarLike() : a->element->kind == elementKind);
  };
  if (from->kind == TypeKind::Vector && arrayOf(to, TypeKind::Scalar, from->cols))
    return conversionCost(types_.scalar(from->scalar), to->element) < kNoConversion;
  if (to->kind == TypeKind::Vector && arrayOf(from, TypeKind::Scalar, to->cols))
    return conversionCost(from->element, types_.scalar(to->scalar)) < kNoConversion;
  if (from->kind == TypeKind::Matrix && arrayOf(to, TypeKind::Vector, from->rows))
    return to->element->cols == from->cols && conversionCost(types_.vector(from->scalar, from->cols), to->element) < kNoConversion;
  if (to->kind == TypeKind::Matrix && arrayOf(from, TypeKind::Vector, to->rows))
    return from->element->cols == to->cols && conversionCost(from->element, types_.vector(to->scalar, to->cols)) < kNoConversion;
  return false;
}

const Type* Checker::commonType(const Type* a, const Type* b, Loc loc, bool* truncated) {
  *truncated = false;
  if (a->isError() || b->isError()) return types_.error();
  if (!a->isNumeric() || !b->isNumeric()) return types_.error();
  ScalarKind k = scalarRank(a->scalar) >= scalarRank(b->scalar) ? a->scalar : b->scalar;
  Shape sa = shapeOf(a), sb = shapeOf(b);
  if (sa.kind == TypeKind::Scalar && sb.kind == TypeKind::Scalar)
    return types_.withScalar(a->kind == TypeKind::Vector ? a : b, k);
  if (sa.kind == TypeKind::Scalar) return types_.withScalar(b, k);
  if (sb.kind == TypeKind::Scalar) return types_.withScalar(a, k);
  if (sa.kind != sb.kind) return types_.error();
  if (sa.kind == TypeKind::Vector) {
    *truncated = sa.cols != sb.cols;
    return types_.vector(k, std::min(sa.cols, sb.cols));
  }
  *truncated = sa.rows != sb.rows || sa.cols != sb.cols;
  return types_.matrix(k, std::min(sa.rows, sb.rows), std::min(sa.cols, sb.cols));
  (void)loc;
}

}  // namespace cgvk
