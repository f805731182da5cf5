// Statements as structured control flow, and functions.
#include "sema/opaque.h"
#include "lower/lower_impl.h"
#include "sema/walk.h"

namespace cgvk {

// Code after return, break, continue or discard is never emitted: SPIR-V
// would need unreachable blocks for it, which spirv-opt's merge-return
// refuses. A merge block no branch reaches holds only OpUnreachable.
void Lowerer::unreachableMerge(uint32_t merge) {
  b_.label(merge);
  b_.op(spv::OpUnreachable);
}

namespace {

bool holdsArray(const Type* t) {
  if (t->kind == TypeKind::Array) return true;
  for (const Type* f : t->fields)
    if (holdsArray(f)) return true;
  return false;
}

}  // namespace

// An array needs a place for its dynamic indexing; a sampler, its aliases.
bool Lowerer::valueOnly(const VarDecl* v) {
  return !v->written && !holdsSampler(v->type) && !holdsArray(v->type);
}

// A value may stand for several variables (float3 b = a;) or be a constant;
// it takes the first name only.
void Lowerer::nameValue(uint32_t id, std::string_view name) {
  if (namedValues_.insert(id).second) b_.name(id, name);
}

void Lowerer::declareLocal(const VarDecl* v) {
  // `precise`: the arithmetic computing its value is not contracted.
  PreciseScope precise(this, v->isPrecise);
  if (holdsSampler(v->type)) {
    // Its samplers are those of the initializer, known at compile time.
    if (v->init) aliasSamplers(SamplerKey{v, {}}, v->init.get());
    if (!holdsData(v->type)) return;
  }
  LValue lv;
  lv.type = lv.resultType = v->type;
  // A static the function writes keeps its value from call to call; one it
  // only reads (`static const float k = max(a, b)`, crt-royale's) has the
  // same value at every call, so it is an ordinary local.
  if (v->isStatic && v->written) return declareStaticLocal(v);
  if (v->init && valueOnly(v)) {
    // Written once, here: the initializer's value is the variable.
    lv.value = initList(v->init.get(), v->type);
    if (!v->init->constant) nameValue(lv.value, v->name);
    vars_[v] = lv;
    functionVars_.push_back(v);
    return;
  }
  lv.storage = spv::StorageClassFunction;
  lv.pointer = b_.localVariable(ptr(spv::StorageClassFunction, typeId(v->type)));
  b_.name(lv.pointer, v->name);
  vars_[v] = lv;
  functionVars_.push_back(v);
  if (v->init) {
    b_.op(spv::OpStore, {lv.pointer, initList(v->init.get(), v->type)});
  } else {
    // Cg leaves uninitialised locals undefined; zero makes runs reproducible.
    b_.op(spv::OpStore, {lv.pointer, b_.constNull(typeId(v->type))});
  }
}

// A static local the function writes keeps its value across calls within
// one vertex or fragment, as in C, HLSL and glslang: one Private variable
// for every call and every inlined copy (made by makeStaticLocals), set to
// its initializer (a compile-time constant) before the entry runs.
void Lowerer::declareStaticLocal(const VarDecl* v) {
  auto it = staticLocals_.find(v);
  if (it == staticLocals_.end()) {
    diags_.internal(v->loc, "static local '" + std::string(v->name) + "' was not made before its function");
    failed_ = true;
    return;
  }
  vars_[v] = it->second.place;
  functionVars_.push_back(v);
}

// The static locals of every checked function, before the wrappers run
// initStatics (the compute form runs several vertices in one invocation, and
// each starts afresh).
void Lowerer::makeStaticLocals() {
  for (const auto& fn : tu_.functions) {
    if (!fn->body || !fn->type) continue;  // another stage's, or a prototype
    forEachStmt(fn->body.get(), [&](const Stmt* s) {
      for (const auto& d : s->decls) {
        const VarDecl* v = d.get();
        if (!v->isStatic || !v->written || !v->type || v->type->isError() || !holdsData(v->type) ||
            staticLocals_.count(v))
          continue;
        uint32_t init = v->init ? constantInit(v->init.get(), v->type) : b_.constNull(typeId(v->type));
        if (!init && v->init && v->init->constant && v->type->components() == 1 && v->type->kind != TypeKind::Matrix)
          init = constant(v->type, v->init->constValue);
        if (!init) {
          diags_.report(DiagId::NonConstantDefault, v->init->loc,
                        "the initializer of static local '" + std::string(v->name) +
                            "' is not a compile-time constant (it is set once, before the program runs)",
                        v->init->length);
          failed_ = true;
          continue;
        }
        LValue lv;
        lv.type = lv.resultType = v->type;
        lv.storage = spv::StorageClassPrivate;
        lv.pointer = b_.globalVariable(ptr(spv::StorageClassPrivate, typeId(v->type)), spv::StorageClassPrivate, init);
        b_.name(lv.pointer, v->name);
        staticLocals_[v] = {lv, init};
      }
    });
  }
}

void Lowerer::ifStmt(const Stmt* s) {
  // A condition sema folded (a static const, a literal comparison): only the
  // branch taken becomes code, as cgc compiled it. Large programs choose
  // their variant this way (crt-royale's aa_level), and the other variants
  // would be lowered, inlined and validated only for spirv-opt to drop them.
  if (s->expr->constant) {
    if (const Stmt* taken = s->expr->constValue != 0 ? s->then.get() : s->otherwise.get()) stmt(taken);
    return;
  }
  uint32_t c = expr(s->expr.get());
  uint32_t lt = b_.id(), merge = b_.id();
  uint32_t lf = s->otherwise ? b_.id() : merge;
  b_.op(spv::OpSelectionMerge, {merge, 0});
  b_.op(spv::OpBranchConditional, {c, lt, lf});
  b_.label(lt);
  stmt(s->then.get());
  bool reached = !s->otherwise;  // the false edge goes straight to the merge
  if (b_.blockOpen()) b_.op(spv::OpBranch, {merge}), reached = true;
  if (s->otherwise) {
    b_.label(lf);
    stmt(s->otherwise.get());
    if (b_.blockOpen()) b_.op(spv::OpBranch, {merge}), reached = true;
  }
  if (reached) b_.label(merge);
  else unreachableMerge(merge);
}

namespace {

// Whether `s` is a counted for loop: its condition compares the variable its
// step increments or decrements (`for (i = 0; i < n; i++)`, `i += 2`).
bool countedLoop(const Stmt* s) {
  if (s->kind != StmtKind::For || !s->expr || !s->step || s->expr->kind != ExprKind::Binary) return false;
  auto name = [](const Expr* e) -> const VarDecl* {
    while (e && e->kind == ExprKind::Convert && !e->operands.empty()) e = e->operands[0].get();
    return e && e->kind == ExprKind::Name ? e->var : nullptr;
  };
  const VarDecl* v = name(s->expr->operands[0].get());
  const Expr* step = s->step.get();
  bool steps = step->kind == ExprKind::PreIncDec || step->kind == ExprKind::PostIncDec ||
               (step->kind == ExprKind::Assign && (step->op == Tok::PlusAssign || step->op == Tok::MinusAssign) && step->operands.size() == 2 &&
                step->operands[1]->constant);
  return v && steps && !step->operands.empty() && name(step->operands[0].get()) == v;
}

}  // namespace

// In vertex programs every loop but a counted one stops after
// kMaxVertexLoopIterations trips (docs/language.md): NVIDIA's driver runs the
// loops of a vertex program in a variant whose inputs it left unread, where
// `while (r < 10) r *= 2;` never ends (docs/testing.md, "On a GPU").
uint32_t Lowerer::loopGuard(uint32_t guard, uint32_t condition) {
  uint32_t intT = b_.typeInt(true);
  uint32_t next = b_.value(spv::OpIAdd, intT, {b_.value(spv::OpLoad, intT, {guard}), b_.constInt(1)});
  b_.op(spv::OpStore, {guard, next});
  uint32_t within = b_.value(spv::OpSLessThanEqual, b_.typeBool(), {next, b_.constInt(kMaxVertexLoopIterations)});
  return condition ? b_.value(spv::OpLogicalAnd, b_.typeBool(), {condition, within}) : within;
}

void Lowerer::loop(const Stmt* s) {
  // header: OpLoopMerge; check: the condition; body; continue: the step.
  if (s->kind == StmtKind::For && s->init) stmt(s->init.get());
  uint32_t guard = 0;
  if (iface_.stage == Stage::Vertex && !countedLoop(s)) {
    guard = b_.localVariable(ptr(spv::StorageClassFunction, b_.typeInt(true)));
    // The trips made: a do loop's first is made before its first check.
    b_.op(spv::OpStore, {guard, b_.constInt(s->kind == StmtKind::DoWhile ? 1 : 0)});
  }
  uint32_t header = b_.id(), check = b_.id(), body = b_.id(), cont = b_.id(), merge = b_.id();
  b_.op(spv::OpBranch, {header});
  b_.label(header);
  b_.op(spv::OpLoopMerge, {merge, cont, 0});
  b_.op(spv::OpBranch, {s->kind == StmtKind::DoWhile ? body : check});
  b_.label(check);
  if (s->kind != StmtKind::DoWhile && (s->expr || guard)) {
    uint32_t c = s->expr ? expr(s->expr.get()) : 0;
    if (guard) c = loopGuard(guard, c);
    b_.op(spv::OpBranchConditional, {c, body, merge});
  } else {
    b_.op(spv::OpBranch, {body});
  }
  b_.label(body);
  loops_.push_back({merge, cont, false});
  stmt(s->then.get());
  bool broke = loops_.back().broke;
  loops_.pop_back();
  if (b_.blockOpen()) b_.op(spv::OpBranch, {cont});
  b_.label(cont);
  if (s->kind == StmtKind::DoWhile) {
    uint32_t c = expr(s->expr.get());
    if (guard) c = loopGuard(guard, c);
    b_.op(spv::OpBranchConditional, {c, header, merge});
  } else {
    if (s->step) expr(s->step.get());
    b_.op(spv::OpBranch, {header});
  }
  bool reached = broke || guard || s->kind == StmtKind::DoWhile || s->expr;
  if (reached) b_.label(merge);
  else unreachableMerge(merge);
}

void Lowerer::stmt(const Stmt* s) {
  if (!s || failed_ || !b_.blockOpen()) return;  // no code after a terminator
  switch (s->kind) {
    case StmtKind::Block:
      for (auto& b : s->body) stmt(b.get());
      return;
    case StmtKind::Decl:
      for (auto& v : s->decls) declareLocal(v.get());
      return;
    case StmtKind::Expr:
      expr(s->expr.get());
      return;
    case StmtKind::If:
      return ifStmt(s);
    case StmtKind::For:
    case StmtKind::While:
    case StmtKind::DoWhile:
      return loop(s);
    case StmtKind::Break:
      loops_.back().broke = true;
      b_.op(spv::OpBranch, {loops_.back().merge});
      return;
    case StmtKind::Continue:
      b_.op(spv::OpBranch, {loops_.back().cont});
      return;
    case StmtKind::Return:
      if (inlineReturn_.active) {  // a tail return of an inlined body (inlineBody)
        if (s->expr) {
          uint32_t v = expr(s->expr.get());
          if (inlineReturn_.pointer) b_.op(spv::OpStore, {inlineReturn_.pointer, v});
        }
        return;
      }
      if (s->expr) {
        uint32_t v = expr(s->expr.get());
        b_.op(spv::OpReturnValue, {v});
      } else {
        b_.op(spv::OpReturn);
      }
      return;
    case StmtKind::Discard:  // sema allows it in fragment programs alone
      b_.op(spv::OpKill);
      return;
    case StmtKind::Empty:
      return;
  }
}

uint32_t Lowerer::function(const FunctionDecl* f) {
  auto it = fnIds_.find(f);
  if (it != fnIds_.end()) return it->second;
  uint32_t id = b_.id();
  fnIds_[f] = id;
  pendingFns_.push_back(f);
  return id;
}

void Lowerer::lowerFunction(const FunctionDecl* f, uint32_t id) {
  currentFn_ = f;
  inlineReturn_ = {};
  std::vector<uint32_t> paramTypes;
  paramTypes.reserve(f->params.size());
  // A struct parameter holding samplers is followed by one pointer per
  // sampler; the entry's resolve to their bindings instead (lower_samplers.cpp).
  std::vector<std::vector<std::vector<int>>> samplerParams(f->params.size());
  for (size_t i = 0; i < f->params.size(); ++i) {
    const VarDecl* p = f->params[i].get();
    if (p->type->kind == TypeKind::Sampler) {
      paramTypes.push_back(ptr(spv::StorageClassUniformConstant, samplerTypeId(p->type, p->shadowSampler)));
      continue;
    }
    paramTypes.push_back(p->dir == ParamDir::In ? typeId(p->type) : ptr(spv::StorageClassFunction, typeId(p->type)));
    if (f == iface_.entry || p->dir != ParamDir::In) continue;
    samplerParams[i] = samplerLeaves(p->type);
    for (const std::vector<int>& leaf : samplerParams[i]) {
      const Type* t = p->type;
      for (int k : leaf) t = t->fields[k];
      paramTypes.push_back(ptr(spv::StorageClassUniformConstant, samplerTypeId(t, false)));
    }
  }
  uint32_t ret = typeId(f->type);
  b_.beginFunction(id, ret, b_.typeFunction(ret, paramTypes));
  b_.name(id, f->name);
  std::vector<uint32_t> allIds, paramIds;
  allIds.reserve(paramTypes.size());
  paramIds.reserve(f->params.size());
  for (uint32_t t : paramTypes) allIds.push_back(b_.functionParameter(t));
  for (size_t i = 0, k = 0; i < f->params.size(); ++i) {
    paramIds.push_back(allIds[k++]);
    for (const std::vector<int>& leaf : samplerParams[i]) samplerAt_[SamplerKey{f->params[i].get(), leaf}] = allIds[k++];
  }
  b_.label(b_.id());
  for (size_t i = 0; i < f->params.size(); ++i) {
    const VarDecl* p = f->params[i].get();
    LValue& place = vars_[p] = paramPlace(p, paramIds[i]);
    functionVars_.push_back(p);
    if (place.value) namedValues_.insert(paramIds[i]);
    b_.name(paramIds[i], p->name);
  }
  stmt(f->body.get());
  if (b_.blockOpen()) {
    if (f->type->kind == TypeKind::Void) b_.op(spv::OpReturn);
    else b_.op(spv::OpReturnValue, {b_.constNull(ret)});  // a path without return: sema warned or it is dead
  }
  b_.endFunction();
  currentFn_ = nullptr;
  // Out of scope now: the map stays the size of one function, not of the program.
  for (const VarDecl* v : functionVars_) vars_.erase(v);
  functionVars_.clear();
}

}  // namespace cgvk
