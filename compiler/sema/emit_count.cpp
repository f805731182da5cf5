// How many vertices a geometry program emits: the emitVertex calls its entry
// runs at least and at most, where loops have constant trip counts. The
// most is the program's OutputVertices when -po Vertices=N does not give
// one (NVIDIA's compiler detected the same bound); the least, past N, is an
// error (Cg 3.1, gp4gp: vertices past the maximum are discarded).
#include <algorithm>
#include <map>

#include "sema/builtins.h"
#include "sema/sema_impl.h"
#include "sema/walk.h"

namespace cgvk {

namespace {

constexpr uint64_t kUnbounded = UINT64_MAX;

uint64_t add(uint64_t a, uint64_t b) { return a > kUnbounded - b ? kUnbounded : a + b; }
uint64_t times(uint64_t n, uint64_t a) { return n != 0 && a > kUnbounded / n ? kUnbounded : n * a; }

// A statement's count, and whether it may leave the enclosing block early
// (a return anywhere in it; break and continue within a loop's body).
struct Count {
  uint64_t least = 0, most = 0;
  bool leaves = false;
};

bool isEmit(const Expr* e) {
  return e->kind == ExprKind::Call && e->callKind == CallKind::Builtin &&
         static_cast<BuiltinFn>(e->builtin) == BuiltinFn::EmitVertex;
}

class Counter {
 public:
  EmitCount function(const FunctionDecl* f) {
    if (f->definition) f = f->definition;
    if (auto it = done_.find(f); it != done_.end()) return it->second;
    done_[f] = {0, kUnbounded};  // recursion (reported elsewhere): unbounded
    Count c = stmt(f->body.get());
    return done_[f] = {c.least, c.most};
  }

 private:
  // Cg's operators all evaluate their operands, so an expression's emits all run.
  Count expr(const Expr* e) {
    Count c;
    forEachExpr(e, [&](const Expr* x) {
      if (isEmit(x)) {
        c.least = add(c.least, 1);
        c.most = add(c.most, 1);
      } else if (x->kind == ExprKind::Call && x->callKind == CallKind::Function && x->callee) {
        EmitCount f = function(x->callee);
        c.least = add(c.least, f.least);
        c.most = add(c.most, f.most);
      }
      return true;
    });
    return c;
  }

  static void then(Count& a, const Count& b) {
    if (!a.leaves) a.least = add(a.least, b.least);
    a.most = add(a.most, b.most);
    a.leaves |= b.leaves;
  }

  Count stmt(const Stmt* s) {
    Count c;
    if (!s) return c;
    switch (s->kind) {
      case StmtKind::Block:
        for (const StmtPtr& b : s->body) then(c, stmt(b.get()));
        return c;
      case StmtKind::Decl:
        for (const auto& d : s->decls) then(c, expr(d->init.get()));
        return c;
      case StmtKind::Expr: return expr(s->expr.get());
      case StmtKind::Return:
        c = expr(s->expr.get());
        c.leaves = true;
        return c;
      case StmtKind::Break:
      case StmtKind::Continue:
        c.leaves = true;  // within the loop's body; the loop itself goes on after it
        return c;
      case StmtKind::If: {
        c = expr(s->expr.get());
        Count a = stmt(s->then.get()), b = stmt(s->otherwise.get());
        Count branch{std::min(a.least, b.least), std::max(a.most, b.most), a.leaves || b.leaves};
        then(c, branch);
        return c;
      }
      case StmtKind::For:
      case StmtKind::While:
      case StmtKind::DoWhile: return loop(s);
      default: return c;
    }
  }

  Count loop(const Stmt* s) {
    Count body = stmt(s->then.get());
    Count cond = expr(s->expr.get()), step = expr(s->step.get());
    then(body, step);
    Count c;
    if (s->init) c = stmt(s->init.get());
    bool returns = false;
    forEachStmt(s->then.get(), [&](const Stmt* x) { returns |= x->kind == StmtKind::Return; });
    uint64_t trips = 0;
    if (tripCount(s, &trips)) {
      Count all{body.leaves ? 0 : times(trips, body.least), times(trips, body.most), returns};
      then(all, Count{times(trips + 1, cond.least), times(trips + 1, cond.most), false});
      then(c, all);
      return c;
    }
    // Runs an unknown number of times: unbounded where the body emits.
    bool emits = body.most != 0 || cond.most != 0;
    Count once = s->kind == StmtKind::DoWhile ? body : Count{};
    then(c, Count{body.leaves ? 0 : once.least, emits ? kUnbounded : 0, returns});
    return c;
  }

  // `for (int i = A; i < B; i++)` (or <=, ++i, i += 1, i = i + 1) with A and
  // B constant and i written nowhere else: B - A trips (B - A + 1 for <=).
  static bool tripCount(const Stmt* s, uint64_t* trips) {
    if (s->kind != StmtKind::For || !s->init || !s->expr || !s->step) return false;
    const VarDecl* i = nullptr;
    double from = 0;
    if (s->init->kind == StmtKind::Decl && s->init->decls.size() == 1) {
      const VarDecl* d = s->init->decls[0].get();
      if (!d->init || !d->init->constant) return false;
      i = d;
      from = d->init->constValue;
    } else if (s->init->kind == StmtKind::Expr && s->init->expr && s->init->expr->kind == ExprKind::Assign &&
               s->init->expr->op == Tok::Assign) {
      const Expr* a = s->init->expr.get();
      if (a->operands[0]->kind != ExprKind::Name || !a->operands[1]->constant) return false;
      i = a->operands[0]->var;
      from = a->operands[1]->constValue;
    }
    if (!i) return false;
    const Expr* cond = s->expr.get();
    if (cond->kind != ExprKind::Binary || (cond->op != Tok::Less && cond->op != Tok::LessEqual)) return false;
    auto names = [i](const Expr* e) {
      while (e->kind == ExprKind::Convert) e = e->operands[0].get();
      return e->kind == ExprKind::Name && e->var == i;
    };
    if (!names(cond->operands[0].get()) || !cond->operands[1]->constant) return false;
    double to = cond->operands[1]->constValue + (cond->op == Tok::LessEqual ? 1 : 0);
    if (!stepsByOne(s->step.get(), names)) return false;
    bool written = false;
    forEachExpr(s->then.get(), [&](const Expr* e) {
      if ((e->kind == ExprKind::Assign || e->kind == ExprKind::PreIncDec || e->kind == ExprKind::PostIncDec) &&
          names(e->operands[0].get()))
        written = true;
      return true;
    });
    if (written) return false;
    *trips = to > from ? static_cast<uint64_t>(to - from) : 0;
    return to - from < 1e9;
  }

  template <class Names>
  static bool stepsByOne(const Expr* e, Names names) {
    if ((e->kind == ExprKind::PreIncDec || e->kind == ExprKind::PostIncDec) && e->op == Tok::PlusPlus)
      return names(e->operands[0].get());
    if (e->kind == ExprKind::Assign && e->op == Tok::PlusAssign)
      return names(e->operands[0].get()) && e->operands[1]->constant && e->operands[1]->constValue == 1;
    return false;
  }

  std::map<const FunctionDecl*, EmitCount> done_;
};

}  // namespace

EmitCount countEmits(const FunctionDecl* f) { return Counter().function(f); }

}  // namespace cgvk
