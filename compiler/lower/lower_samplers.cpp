// Samplers inside structs, and samplers assigned to variables. Vulkan has no
// sampler values in structs or in function memory, so cgvk resolves every
// sampler at compile time, as cgc did when it inlined the program: a struct
// holding samplers keeps a placeholder int in each sampler's place, and the
// samplers themselves are known per variable and field path — the binding of
// a uniform input, a pointer parameter of the function (one per sampler leaf
// of a struct parameter), or the sampler last assigned to a local or a global
// (docs/language.md, "Samplers in structs").
#include "sema/opaque.h"
#include "sema/walk.h"
#include "lower/lower_impl.h"

namespace cgvk {

namespace {
// The sampler `leaf` fields below `k`.
SamplerKey below(SamplerKey k, const std::vector<int>& leaf) {
  k.second.insert(k.second.end(), leaf.begin(), leaf.end());
  return k;
}
}  // namespace

bool Lowerer::samplerSource(const Expr* e, SamplerKey* key) {
  switch (e->kind) {
    case ExprKind::Name:
      if (!e->var) return false;
      key->first = e->var;
      key->second.clear();
      return true;
    case ExprKind::Member:
      if (e->memberKind != MemberKind::Field || !samplerSource(e->operands[0].get(), key)) return false;
      key->second.push_back(e->fieldIndex);
      return true;
    default:
      return false;  // arrays of samplers, calls and conditionals have no compile-time sampler
  }
}

uint32_t Lowerer::resolveSampler(const SamplerKey& key, Loc loc) {
  if (key.second.empty()) {
    auto v = vars_.find(key.first);
    if (v != vars_.end() && v->second.storage == spv::StorageClassUniformConstant) return v->second.pointer;
  }
  if (auto it = samplerAt_.find(key); it != samplerAt_.end()) return it->second;
  if (auto it = bindingAt_.find(key); it != bindingAt_.end()) return it->second;
  if (!failed_)
    diags_.report(DiagId::UnsupportedFeature, loc,
                  "sampler in '" + std::string(key.first->name) +
                      "' is not known at compile time; assign it a uniform sampler before using it");
  failed_ = true;
  return 0;
}

uint32_t Lowerer::placeholder(const Type* t) {
  return t->kind == TypeKind::Sampler ? b_.constInt(0) : b_.constNull(typeId(t));
}

uint32_t Lowerer::samplerPointer(const Expr* e) {
  SamplerKey key;
  if (!samplerSource(e, &key)) {  // sema lets only named samplers through (check_stage.cpp)
    diags_.internal(e->loc, "a sampler expression that names no variable");
    failed_ = true;
    return 0;
  }
  return resolveSampler(key, e->loc);
}

void Lowerer::aliasSamplers(const Expr* target, const Expr* source) {
  SamplerKey to;
  if (!samplerSource(target, &to)) return;
  if (!to.first->isGlobal) return aliasSamplers(to, source);
  // Globals were resolved before lowering (resolveGlobalSamplers).
  if (unresolvedGlobalSamplers_.count(source)) {
    if (!failed_)
      diags_.report(DiagId::UnsupportedFeature, source->loc,
                    "a global holding samplers can only be assigned a uniform input of the entry function", 1);
    failed_ = true;
  }
}

void Lowerer::aliasSamplers(const SamplerKey& to, const Expr* source) {
  SamplerKey from;
  if (!samplerSource(source, &from)) {  // sema lets only named values through (check_stage.cpp)
    diags_.internal(source->loc, "a value holding samplers that names no variable");
    failed_ = true;
    return;
  }
  for (const std::vector<int>& leaf : samplerLeaves(source->type))
    samplerAt_[below(to, leaf)] = resolveSampler(below(from, leaf), source->loc);
}

// A global sampler the program assigns (`s0_global = REFERENCE.texture;`,
// read by other functions) stands for the uniform sampler assigned to it,
// whichever function assigns it: every assignment must name the same one.
void Lowerer::resolveGlobalSamplers() {
  std::map<SamplerKey, const Expr*> assignedBy;
  auto assign = [&](const SamplerKey& to, const Expr* rhs, const Expr* site) {
    SamplerKey from;
    bool ok = samplerSource(rhs, &from) && (from.first->isGlobal || from.first->isParam);
    for (const std::vector<int>& leaf : samplerLeaves(rhs->type)) {
      SamplerKey t = below(to, leaf), f = below(from, leaf);
      uint32_t pointer = 0;  // another assigned global's, or a uniform input's binding
      if (auto it = samplerAt_.find(f); ok && it != samplerAt_.end()) pointer = it->second;
      else if (auto bt = bindingAt_.find(f); ok && bt != bindingAt_.end()) pointer = bt->second;
      if (!pointer) {  // reported if the assignment is lowered (functions the entry never calls are not)
        unresolvedGlobalSamplers_.insert(rhs);
        return;
      }
      auto [prev, fresh] = samplerAt_.emplace(t, pointer);
      if (!fresh && prev->second != pointer) {
        size_t d = diags_.report(DiagId::UnsupportedFeature, site->loc,
                                 "'" + std::string(to.first->name) +
                                     "' is assigned two different samplers; cgvk resolves samplers at compile time",
                                 1);
        diags_.note(d, assignedBy[t]->loc, "the other assignment is here");
        failed_ = true;
      }
      assignedBy[t] = site;
    }
  };
  bool samplerGlobals = false;
  for (const auto& g : tu_.globals) {
    if (!g->type || !holdsSampler(g->type)) continue;
    samplerGlobals = true;
    if (g->init) assign(SamplerKey{g.get(), {}}, g->init.get(), g->init.get());
  }
  // Only assignments to such globals are resolved here: without any, the
  // functions are not walked (a whole pass over the program's expressions).
  if (!samplerGlobals) return;
  for (const auto& fn : tu_.functions)
    forEachExpr(fn->body.get(), [&](const Expr* e) {
      if (e->kind != ExprKind::Assign || e->op != Tok::Assign) return true;
      const Expr* lhs = e->operands[0].get();
      SamplerKey to;
      if (lhs->type && holdsSampler(lhs->type) && samplerSource(lhs, &to) && to.first->isGlobal)
        assign(to, e->operands[1].get(), e);
      return true;
    });
}

// The index of field `field` of `st` in its uniform-block form, which leaves
// out the members holding only samplers.
uint32_t Lowerer::blockField(const Type* st, int field) {
  uint32_t n = 0;
  for (int i = 0; i < field; ++i) n += holdsData(st->fields[i]) ? 1 : 0;
  return n;
}

}  // namespace cgvk
