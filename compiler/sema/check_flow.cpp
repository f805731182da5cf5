// Definite assignment of out parameters (C7014): an out parameter not
// written on some path to a return or the end of its function is undefined
// there. The analysis is the usual one: a sequence assigns what any part
// assigns, an if what both branches assign, a loop body that may not run
// nothing; paths that end (return, discard, break, continue) join as "all".
#include <set>

#include "sema/sema_impl.h"

namespace cgvk {

namespace {

// The variable an l-value names: below members, elements and the conversion
// of an out argument of another type (applyArguments).
const VarDecl* rootVar(const Expr* e) {
  while (e && (e->kind == ExprKind::Member || e->kind == ExprKind::Index ||
               (e->kind == ExprKind::Convert && e->isLValue)))
    e = e->operands[0].get();
  return e && e->kind == ExprKind::Name ? e->var : nullptr;
}

// Adds to `out` the variables this expression writes (assignments, ++/--,
// out arguments), in any evaluation.
void writes(const Expr* e, std::set<const VarDecl*>& out) {
  if (!e) return;
  for (auto& o : e->operands) writes(o.get(), out);
  switch (e->kind) {
    case ExprKind::Assign:
    case ExprKind::PreIncDec:
    case ExprKind::PostIncDec:
      if (const VarDecl* v = rootVar(e->operands[0].get())) out.insert(v);
      return;
    case ExprKind::Call:
      if (e->callKind == CallKind::Function && e->callee) {
        for (size_t i = 0; i < e->callee->params.size() && i < e->operands.size(); ++i)
          if (e->callee->params[i]->dir != ParamDir::In)
            if (const VarDecl* v = rootVar(e->operands[i].get())) out.insert(v);
      } else if (e->callKind == CallKind::Builtin) {
        auto fn = static_cast<BuiltinFn>(e->builtin);
        for (size_t i = 0; i < e->operands.size(); ++i)
          if (builtinOutParam(fn, i))
            if (const VarDecl* v = rootVar(e->operands[i].get())) out.insert(v);
      }
      return;
    default:
      return;
  }
}

struct Flow {
  const std::vector<const VarDecl*>& outs;
  std::set<const VarDecl*> missed;  // out parameters found unwritten at some exit

  // State: the set assigned so far; `ended` when no path reaches here.
  struct State {
    std::set<const VarDecl*> assigned;
    bool ended = false;
  };

  void exit(const State& s) {
    if (s.ended) return;
    for (const VarDecl* v : outs)
      if (!s.assigned.count(v)) missed.insert(v);
  }

  static State join(const State& a, const State& b) {
    if (a.ended) return b;
    if (b.ended) return a;
    State r;
    for (const VarDecl* v : a.assigned)
      if (b.assigned.count(v)) r.assigned.insert(v);
    return r;
  }

  State stmt(const Stmt* s, State in) {
    if (!s || in.ended) return in;
    switch (s->kind) {
      case StmtKind::Block:
        for (auto& b : s->body) in = stmt(b.get(), in);
        return in;
      case StmtKind::Decl:
        for (auto& v : s->decls) writes(v->init.get(), in.assigned);
        return in;
      case StmtKind::Expr:
        writes(s->expr.get(), in.assigned);
        return in;
      case StmtKind::If: {
        writes(s->expr.get(), in.assigned);
        State t = stmt(s->then.get(), in);
        State f = s->otherwise ? stmt(s->otherwise.get(), in) : in;
        return join(t, f);
      }
      case StmtKind::For:
      case StmtKind::While: {
        if (s->init) in = stmt(s->init.get(), in);
        writes(s->expr.get(), in.assigned);
        stmt(s->then.get(), in);  // may not run: its returns still count as exits
        return in;
      }
      case StmtKind::DoWhile: {
        State body = stmt(s->then.get(), in);
        if (body.ended) return in;  // left by break or continue only: be conservative
        writes(s->expr.get(), body.assigned);
        return body;
      }
      case StmtKind::Return:
        writes(s->expr.get(), in.assigned);
        exit(in);
        return State{{}, true};
      case StmtKind::Discard:
      case StmtKind::Break:
      case StmtKind::Continue:
        return State{{}, true};
      case StmtKind::Empty:
        return in;
    }
    return in;
  }
};

}  // namespace

void Checker::checkOutputsWritten(FunctionDecl* f) {
  std::vector<const VarDecl*> outs;
  for (auto& p : f->params)
    if (p->dir == ParamDir::Out) outs.push_back(p.get());
  if (outs.empty() || !f->body) return;
  Flow flow{outs, {}};
  flow.exit(flow.stmt(f->body.get(), {}));
  for (const VarDecl* v : outs)
    if (flow.missed.count(v))
      diags_.report(DiagId::UninitializedOut, v->loc,
                    "output parameter '" + std::string(v->name) + "' is not written on every path through '" + f->name + "'",
                    static_cast<uint32_t>(v->name.size()));
}

}  // namespace cgvk
