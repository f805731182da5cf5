// Calls lowered in place: the entry's body goes into the wrapper (at every
// level), and with LowerOptions::inlineCalls (-O1 and up) a user function's
// body to its call, so spirv-opt's inliner and dead-function pass have
// nothing left to do.
// Only a function whose block cannot end early qualifies: its one return, if
// any, is its last statement, and nothing before it can close the block
// (a discard or an endless loop at the top, an if whose branches both end).
// Other functions stay functions and spirv-opt inlines them.
#include <functional>

#include "sema/opaque.h"
#include "lower/lower_impl.h"

namespace cgvk {

namespace {

// The most statements and expressions a body inlined in place may grow to.
constexpr size_t kMaxInlinedNodes = 1 << 16;

size_t countReturns(const Stmt* s) {
  if (!s) return 0;
  size_t n = s->kind == StmtKind::Return ? 1 : 0;
  for (const StmtPtr& b : s->body) n += countReturns(b.get());
  return n + countReturns(s->then.get()) + countReturns(s->otherwise.get()) + countReturns(s->init.get());
}

// Whether the block may be closed after `s` (conservatively: true when unsure).
bool mayClose(const Stmt* s) {
  if (!s) return false;
  switch (s->kind) {
    case StmtKind::Return:
    case StmtKind::Discard:
    case StmtKind::Break:
    case StmtKind::Continue: return true;
    case StmtKind::Block:
      for (const StmtPtr& b : s->body)
        if (mayClose(b.get())) return true;
      return false;
    case StmtKind::If: return mayClose(s->then.get()) && s->otherwise && mayClose(s->otherwise.get());
    case StmtKind::For:
    case StmtKind::While: return !s->expr;  // without a condition only a break reaches the merge
    default: return false;
  }
}

bool endsWithReturn(const FunctionDecl* f) {
  const auto& body = f->body->body;
  return !body.empty() && body.back()->kind == StmtKind::Return;
}

// Saturating: sizes past the budget only need to stay past it.
size_t add(size_t a, size_t b) { return a > kMaxInlinedNodes || b > kMaxInlinedNodes ? kMaxInlinedNodes + 1 : a + b; }

}  // namespace

// Statements and expressions of f's body with every call inlined: calls
// nested two to a level double it per level, which a program can make 2^30.
size_t Lowerer::expandedSize(const FunctionDecl* f) {
  if (auto it = expanded_.find(f); it != expanded_.end()) return it->second;
  expanded_[f] = kMaxInlinedNodes + 1;  // Cg has no recursion; a cycle (after errors) stays over
  std::function<size_t(const Expr*)> expr = [&](const Expr* e) -> size_t {
    if (!e) return 0;
    size_t n = 1;
    for (const ExprPtr& o : e->operands) n = add(n, expr(o.get()));
    if (e->kind == ExprKind::Call && e->callKind == CallKind::Function && e->callee)
      n = add(n, expandedSize(e->callee->definition ? e->callee->definition : e->callee));
    return n;
  };
  std::function<size_t(const Stmt*)> stmt = [&](const Stmt* s) -> size_t {
    if (!s) return 0;
    size_t n = add(1, add(expr(s->expr.get()), expr(s->step.get())));
    for (const StmtPtr& b : s->body) n = add(n, stmt(b.get()));
    for (const auto& v : s->decls) n = add(n, expr(v->init.get()));
    return add(n, add(stmt(s->then.get()), add(stmt(s->otherwise.get()), stmt(s->init.get()))));
  };
  size_t n = stmt(f->body.get());
  expanded_[f] = n;
  return n;
}

bool Lowerer::inlinable(const FunctionDecl* f) {
  if (!f->body || f->body->kind != StmtKind::Block) return false;
  // A callee too large once its own calls are inlined stays a function. At
  // -O0 only the wrapper asks (call() lowers every call as a call), and the
  // entry's body moves into its one caller without growing.
  if (opts_.inlineCalls && expandedSize(f) > kMaxInlinedNodes) return false;
  // A user function's samplers arrive as extra pointer parameters (lowerFunction);
  // the entry's resolve to their bindings either way.
  if (f != iface_.entry)
    for (const auto& p : f->params)
      if (holdsSampler(p->type)) return false;
  const auto& body = f->body->body;
  bool finalReturn = endsWithReturn(f);
  if (countReturns(f->body.get()) > (finalReturn ? 1u : 0u)) return false;
  for (size_t i = 0; i + (finalReturn ? 1 : 0) < body.size(); ++i)
    if (mayClose(body[i].get())) return false;
  return true;
}

// `arg`: the value of an in parameter, the pointer of a sampler or of an out
// or inout parameter's place.
LValue Lowerer::paramPlace(const VarDecl* p, uint32_t arg) {
  LValue lv;
  lv.type = lv.resultType = p->type;
  if (p->type->kind == TypeKind::Sampler) {
    lv.storage = spv::StorageClassUniformConstant;
    lv.pointer = arg;
  } else if (p->dir == ParamDir::In && valueOnly(p)) {
    lv.value = arg;
  } else if (p->dir == ParamDir::In) {
    // Parameters are the function's own variables: copy the value in.
    lv.pointer = b_.localVariable(ptr(spv::StorageClassFunction, typeId(p->type)));
    b_.op(spv::OpStore, {lv.pointer, arg});
  } else {
    lv.pointer = arg;
    // Cg leaves an out parameter undefined until written; zero makes runs reproducible.
    if (p->dir == ParamDir::Out) b_.op(spv::OpStore, {lv.pointer, b_.constNull(typeId(p->type))});
  }
  return lv;
}

uint32_t Lowerer::inlineBody(const FunctionDecl* f, const std::vector<uint32_t>& args) {
  for (size_t i = 0; i < f->params.size(); ++i) {
    vars_[f->params[i].get()] = paramPlace(f->params[i].get(), args[i]);
    functionVars_.push_back(f->params[i].get());
  }
  const auto& body = f->body->body;
  bool finalReturn = endsWithReturn(f);
  for (size_t i = 0; i + (finalReturn ? 1 : 0) < body.size(); ++i) stmt(body[i].get());
  if (failed_ || f->type->kind == TypeKind::Void) return 0;
  if (finalReturn && body.back()->expr) return expr(body.back()->expr.get());
  return b_.constNull(typeId(f->type));  // a path without return: sema warned
}

}  // namespace cgvk
