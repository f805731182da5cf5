// Walks over a function body's expressions, for the passes that look at
// the whole body at once (what the entry reads, which globals are assigned).
#pragma once

#include <functional>

#include "syntax/ast.h"

namespace cgvk {

// Calls `f` on every expression of `e`, outermost first; `f` returns
// whether to go on into that expression's operands.
inline void forEachExpr(const Expr* e, const std::function<bool(const Expr*)>& f) {
  if (!e || !f(e)) return;
  for (const ExprPtr& o : e->operands) forEachExpr(o.get(), f);
}

// Calls `f` on `s` and every statement below it, outermost first.
inline void forEachStmt(const Stmt* s, const std::function<void(const Stmt*)>& f) {
  if (!s) return;
  f(s);
  for (const StmtPtr& b : s->body) forEachStmt(b.get(), f);
  for (const Stmt* c : {s->then.get(), s->otherwise.get(), s->init.get()}) forEachStmt(c, f);
}

// The same for every expression of a statement and its sub-statements.
inline void forEachExpr(const Stmt* s, const std::function<bool(const Expr*)>& f) {
  if (!s) return;
  for (const StmtPtr& b : s->body) forEachExpr(b.get(), f);
  for (const auto& d : s->decls) forEachExpr(d->init.get(), f);
  for (const Expr* e : {s->expr.get(), s->step.get()}) forEachExpr(e, f);
  for (const Stmt* c : {s->then.get(), s->otherwise.get(), s->init.get()}) forEachExpr(c, f);
}

}  // namespace cgvk
