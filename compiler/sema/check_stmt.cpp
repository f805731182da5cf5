// Statements: scopes, conditions, loops, returns, discard.
#include <algorithm>

#include "sema/sema_impl.h"

namespace cgvk {

void Checker::checkCondition(ExprPtr& e, const char* what) {
  checkExpr(e);
  if (e->type->isError()) return;
  if (!e->type->isNumeric() || e->type->components() != 1) {
    diags_.report(DiagId::BadCondition, e->loc,
                  std::string("the condition of ") + what + " must be a scalar, not '" + e->type->name + "'", e->length);
    return;
  }
  e = convert(std::move(e), types_.scalar(ScalarKind::Bool), what);
}

void Checker::warnUnused() {
  std::vector<VarDecl*> unused;
  for (auto& [name, v] : scopes_.back())
    if (!v->isParam && !v->isGlobal && !v->referenced) unused.push_back(v);
  std::sort(unused.begin(), unused.end(), [](VarDecl* a, VarDecl* b) { return a->loc.offset < b->loc.offset; });
  for (VarDecl* v : unused)
    diags_.report(DiagId::UnusedVariable, v->loc, "variable '" + std::string(v->name) + "' is never used",
                  static_cast<uint32_t>(v->name.size()));
}

void Checker::checkStmt(Stmt* s) {
  if (!s) return;
  switch (s->kind) {
    case StmtKind::Block:
      push();
      for (auto& b : s->body) checkStmt(b.get());
      warnUnused();
      pop();
      return;
    case StmtKind::Decl:
      for (auto& v : s->decls) {
        checkVarDecl(v.get());
        if (v->isUniform)
          diags_.report(DiagId::IncompatibleTypes, v->loc, "a local variable cannot be uniform",
                        static_cast<uint32_t>(v->name.size()));
        declare(v.get());
      }
      return;
    case StmtKind::Expr:
      checkExpr(s->expr);
      return;
    case StmtKind::If:
      checkCondition(s->expr, "'if'");
      push();
      checkStmt(s->then.get());
      pop();
      push();
      checkStmt(s->otherwise.get());
      pop();
      return;
    case StmtKind::For:
      push();
      checkStmt(s->init.get());
      if (s->expr) checkCondition(s->expr, "'for'");
      if (s->step) checkExpr(s->step);
      ++loopDepth_;
      checkStmt(s->then.get());
      --loopDepth_;
      pop();
      return;
    case StmtKind::While:
    case StmtKind::DoWhile:
      checkCondition(s->expr, s->kind == StmtKind::While ? "'while'" : "'do-while'");
      ++loopDepth_;
      push();
      checkStmt(s->then.get());
      pop();
      --loopDepth_;
      return;
    case StmtKind::Break:
    case StmtKind::Continue:
      if (loopDepth_ == 0)
        diags_.report(DiagId::BreakOutsideLoop, s->loc,
                      std::string(s->kind == StmtKind::Break ? "'break'" : "'continue'") + " outside a loop",
                      s->kind == StmtKind::Break ? 5 : 8);
      return;
    case StmtKind::Return: {
      const Type* want = current_ ? current_->type : types_.voidType();
      if (s->expr) {
        checkExpr(s->expr);
        if (want->kind == TypeKind::Void) {
          diags_.report(DiagId::ReturnMismatch, s->loc, "void function '" + current_->name + "' returns a value", 6);
          return;
        }
        s->expr = convert(std::move(s->expr), want, "a return statement");
        sawReturnValue_ = true;
      } else if (want->kind != TypeKind::Void && !want->isError()) {
        diags_.report(DiagId::ReturnMismatch, s->loc,
                      "function '" + current_->name + "' must return a value of type '" + want->name + "'", 6);
      }
      return;
    }
    case StmtKind::Discard:  // only in fragment programs: checked where the entry reaches it (check_stage.cpp)
      return;
    case StmtKind::Empty:
      return;
  }
}

}  // namespace cgvk
