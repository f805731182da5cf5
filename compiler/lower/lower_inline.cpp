// Calls lowered in place: the entry's body goes into the wrapper (at every
// level), and with LowerOptions::inlineCalls (-O1 and up) a user function's
// body to its call, so spirv-opt's inliner and dead-function pass have
// nothing left to do.
// Only a function whose block cannot end early qualifies: its returns, if
// any, are in tail position (its last statement, or the last statements of
// the branches of an if that is its last statement, and so on down), and
// nothing before them can close the block (a discard or an endless loop at
// the top, an if whose branches both end). Other functions stay functions
// and spirv-opt inlines them.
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

// Whether every return in the statements `body` is in tail position and
// nothing before the last statement can close the block.
bool tailReturnsOnly(const std::pmr::vector<StmtPtr>& body);

bool tailReturn(const Stmt* s) {
  switch (s->kind) {
    case StmtKind::Return: return true;
    case StmtKind::Block: return tailReturnsOnly(s->body);
    case StmtKind::If: return tailReturn(s->then.get()) && (!s->otherwise || tailReturn(s->otherwise.get()));
    default: return countReturns(s) == 0 && !mayClose(s);
  }
}

bool tailReturnsOnly(const std::pmr::vector<StmtPtr>& body) {
  for (size_t i = 0; i + 1 < body.size(); ++i)
    if (countReturns(body[i].get()) || mayClose(body[i].get())) return false;
  return body.empty() || tailReturn(body.back().get());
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

namespace {

// The variable an assignment's target writes (through members, swizzles and
// indices), or null for anything else.
const VarDecl* writtenVar(const Expr* e) {
  while (e && (e->kind == ExprKind::Member || e->kind == ExprKind::Index || e->kind == ExprKind::Convert))
    e = e->operands.empty() ? nullptr : e->operands[0].get();
  return e && e->kind == ExprKind::Name ? e->var : nullptr;
}

// emitVertex and restartStrip: they write a geometry program's outputs.
bool emits(const Expr* e) {
  auto fn = static_cast<BuiltinFn>(e->builtin);
  return e->kind == ExprKind::Call && e->callKind == CallKind::Builtin &&
         (fn == BuiltinFn::EmitVertex || fn == BuiltinFn::RestartStrip);
}

// `f`'s own variables: its parameters (in ones are copies) and non-static locals.
bool ownVariable(const VarDecl* v) { return v && !v->isGlobal && !v->isStatic && (!v->isParam || v->dir == ParamDir::In); }

}  // namespace

bool Lowerer::effectFree(const Expr* e) {
  if (!e) return true;
  switch (e->kind) {
    case ExprKind::PreIncDec:
    case ExprKind::PostIncDec:
    case ExprKind::Assign: return false;  // of the caller's variables: a callee's are checked below
    case ExprKind::Call:
      if (e->callKind == CallKind::Function && e->callee &&
          !effectFree(e->callee->definition ? e->callee->definition : e->callee))
        return false;
      if (emits(e)) return false;  // a geometry program's output
      break;
    default: break;
  }
  for (const ExprPtr& o : e->operands)
    if (!effectFree(o.get())) return false;
  return true;
}

bool Lowerer::effectFree(const FunctionDecl* f) {
  if (auto it = effectFree_.find(f); it != effectFree_.end()) return it->second;
  effectFree_[f] = false;  // a cycle (after errors) or a body still being looked at: assume effects
  bool free = f->body != nullptr;
  for (const auto& p : f->params) free &= p->dir == ParamDir::In;
  // Assignments to the function's own variables are free; anything else is checked as the caller's.
  std::function<bool(const Expr*)> expr = [&](const Expr* e) -> bool {
    if (!e) return true;
    if (e->kind == ExprKind::Assign || e->kind == ExprKind::PreIncDec || e->kind == ExprKind::PostIncDec) {
      if (e->operands.empty() || !ownVariable(writtenVar(e->operands[0].get()))) return false;
      for (const ExprPtr& o : e->operands)
        if (!expr(o.get())) return false;
      return true;
    }
    if (e->kind == ExprKind::Call && e->callKind == CallKind::Function) return effectFree(e);
    if (emits(e)) return false;
    for (const ExprPtr& o : e->operands)
      if (!expr(o.get())) return false;
    return true;
  };
  std::function<bool(const Stmt*)> stmt = [&](const Stmt* s) -> bool {
    if (!s) return true;
    if (!expr(s->expr.get()) || !expr(s->step.get())) return false;
    for (const auto& v : s->decls)
      if (v->isStatic || !expr(v->init.get())) return false;
    for (const StmtPtr& b : s->body)
      if (!stmt(b.get())) return false;
    return stmt(s->then.get()) && stmt(s->otherwise.get()) && stmt(s->init.get());
  };
  free = free && stmt(f->body.get());
  effectFree_[f] = free;
  return free;
}

bool Lowerer::inlinable(const FunctionDecl* f) {
  if (!f->body || f->body->kind != StmtKind::Block) return false;
  // A callee too large once its own calls are inlined stays a function. At
  // -O0 only the wrapper asks (call() lowers every call as a call), and the
  // entry's body moves into its one caller without growing.
  if (opts_.inlineCalls && expandedSize(f) > kMaxInlinedNodes) return false;
  // A sampler parameter takes its argument's pointer (paramPlace); the
  // samplers inside a struct argument arrive as extra pointer parameters
  // (lowerFunction), so such a function stays a function. The entry's
  // resolve to their bindings either way.
  if (f != iface_.entry)
    for (const auto& p : f->params)
      if (p->type->kind != TypeKind::Sampler && holdsSampler(p->type)) return false;
  return tailReturnsOnly(f->body->body);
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
  bool isVoid = f->type->kind == TypeKind::Void;
  InlineReturn saved = inlineReturn_;
  uint32_t value = 0;
  if (countReturns(f->body.get()) > (finalReturn ? 1u : 0u)) {
    // Returns in the branches of a final if: each stores the value, and the
    // branches meet at the if's merge, where the value is loaded. A path
    // without return (sema warned) gives zero, as below.
    inlineReturn_ = {true, isVoid ? 0 : b_.localVariable(ptr(spv::StorageClassFunction, typeId(f->type)))};
    if (!isVoid) b_.op(spv::OpStore, {inlineReturn_.pointer, b_.constNull(typeId(f->type))});
    for (const StmtPtr& st : body) stmt(st.get());
    if (!failed_ && !isVoid) value = b_.value(spv::OpLoad, typeId(f->type), {inlineReturn_.pointer});
  } else {
    // The common case, one return at the end: its value is the call's. A
    // return of an enclosing inlined body is not this body's.
    inlineReturn_ = {};
    for (size_t i = 0; i + (finalReturn ? 1 : 0) < body.size(); ++i) stmt(body[i].get());
    if (!failed_ && !isVoid)
      value = finalReturn && body.back()->expr ? expr(body.back()->expr.get())
                                               : b_.constNull(typeId(f->type));  // a path without return: sema warned
  }
  inlineReturn_ = saved;
  return value;
}

}  // namespace cgvk
