// The uses the entry point reaches: what its own body, the functions it
// calls (transitively) and the static globals' initializers do. Samplers
// are resolved at compile time (lower/lower_samplers.cpp): each use must
// name one. A helper
// the entry never calls may use ddx or discard in a vertex program, as in
// cgc; a reached one may not. These are the user's errors that depend on the
// program's stage and on what the entry reaches, checked here so that
// lowering meets none of them.
#include <functional>
#include <set>

#include "sema/opaque.h"
#include "sema/sema_impl.h"
#include "sema/walk.h"

namespace cgvk {

namespace {

// Whether `e` names a sampler (or a struct holding samplers) that lowering
// can know at compile time: a variable or a field path below one
// (lower_samplers.cpp, samplerSource).
bool namesSampler(const Expr* e) {
  while (e->kind == ExprKind::Member && e->memberKind == MemberKind::Field) e = e->operands[0].get();
  return e->kind == ExprKind::Name && e->var;
}

const VarDecl* rootOf(const Expr* e) {
  while (e->kind == ExprKind::Member) e = e->operands[0].get();
  return e->var;
}

constexpr const char* kSamplerExpression =
    "this sampler expression is not supported; name a sampler variable or a struct member";
constexpr const char* kSamplerValue =
    "a value holding samplers must come from a variable; cgvk resolves samplers at compile time";

}  // namespace

// A local (or parameter) holding samplers stands for those of the value
// assigned to it, which must be named (a global's are resolved by lowering).
void Checker::checkSamplerValue(const Expr* target, const Expr* value) {
  if (!holdsSampler(value->type) || namesSampler(value)) return;
  if (target && (!namesSampler(target) || rootOf(target)->isGlobal)) return;
  diags_.report(DiagId::UnsupportedFeature, value->loc, kSamplerValue, 1);
}

void Checker::checkReachedCall(const Expr* e) {
  const bool fragment = opts_.stage == Stage::Fragment;
  if (e->callKind == CallKind::Function) {
    // A sampler parameter passes its binding; an out or inout one holding
    // samplers would have to write a binding back, which has no meaning.
    for (size_t i = 0; i < e->callee->params.size() && i < e->operands.size(); ++i) {
      const VarDecl* p = e->callee->params[i].get();
      const Expr* a = e->operands[i].get();
      if (!holdsSampler(p->type)) continue;
      if (p->type->kind == TypeKind::Sampler || p->dir == ParamDir::In) {
        // Its samplers are passed as the bindings the argument names.
        if (!namesSampler(a)) diags_.report(DiagId::UnsupportedFeature, a->loc, kSamplerExpression, 1);
        continue;
      }
      diags_.report(DiagId::UnsupportedFeature, a->loc, "out and inout parameters cannot hold samplers", 1);
      break;
    }
    return;
  }
  if (e->callKind != CallKind::Builtin) return;
  auto fn = static_cast<BuiltinFn>(e->builtin);
  if (fn == BuiltinFn::Mul) return;
  if (fn == BuiltinFn::EmitVertex || fn == BuiltinFn::RestartStrip) {
    if (opts_.stage != Stage::Geometry)
      diags_.report(DiagId::GeometryOnly, e->loc,
                    quoted(builtinInfo(fn).name) + " is only available in geometry programs (gp4gp, spirvg)", e->length);
    return;
  }
  if (fn == BuiltinFn::Texture) {
    if (!namesSampler(e->operands[0].get()))
      diags_.report(DiagId::UnsupportedFeature, e->operands[0]->loc, kSamplerExpression, 1);
    auto form = static_cast<TexForm>(e->texForm);
    if (form == TexForm::Bias && !fragment)
      diags_.report(DiagId::SemanticStage, e->loc,
                    "a texture bias needs implicit derivatives, which only fragment programs have", e->length);
    // Derivatives in texels, like the coordinate, would need scaling by the size.
    if (form == TexForm::Grad && e->operands[0]->type->dim == SamplerDim::Rect)
      diags_.report(DiagId::UnsupportedFeature, e->loc, "texRECT with explicit derivatives is not supported", e->length);
    return;
  }
  const BuiltinInfo& info = builtinInfo(fn);
  if ((info.flags & FRAG) && !fragment) {
    diags_.report(DiagId::SemanticStage, e->loc, quoted(info.name) + " is only available in fragment programs",
                  e->length);
  } else if ((info.flags & NOMATRIX) && !e->operands.empty() && e->operands[0]->type->kind == TypeKind::Matrix) {
    diags_.report(DiagId::UnsupportedFeature, e->loc,
                  quoted(info.name) + " of " + quoted(e->operands[0]->type->name) + " is not supported", e->length);
  }
}

void Checker::checkReachedUses(FunctionDecl* entry) {
  std::set<const FunctionDecl*> seen = {entry};
  std::vector<const FunctionDecl*> pending = {entry};
  auto onExpr = [&](const Expr* e) {
    if (e->kind == ExprKind::Assign && e->op == Tok::Assign && holdsSampler(e->operands[0]->type))
      checkSamplerValue(e->operands[0].get(), e->operands[1].get());
    if (e->kind != ExprKind::Call) return true;
    checkReachedCall(e);
    if (e->callKind == CallKind::Function && e->callee->body && seen.insert(e->callee).second)
      pending.push_back(e->callee);
    return true;
  };
  // Static globals are initialized before the entry runs.
  for (TopLevel& top : tu_.order)
    if (top.kind == TopLevel::Kind::Var && !top.var->isUniform) forEachExpr(top.var->init.get(), onExpr);
  const bool fragment = opts_.stage == Stage::Fragment;
  for (size_t i = 0; i < pending.size(); ++i) {
    if (opts_.stage == Stage::Vertex || opts_.stage == Stage::Fragment)
      for (const auto& p : pending[i]->params)
        if (isAttribArray(p.get()))
          diags_.report(DiagId::GeometryOnly, p->typeSpec.loc,
                        "AttribArray<T> holds a geometry or tessellation program's per-vertex inputs; '" + std::string(p->name) +
                            "' of '" + pending[i]->name + "' is in a " + stageName(opts_.stage) + " program",
                        static_cast<uint32_t>(p->typeSpec.name.size()));
    forEachStmt(pending[i]->body.get(), [&](const Stmt* s) {
      if (s->kind == StmtKind::Discard && !fragment)
        diags_.report(DiagId::DiscardInVertex, s->loc, "'discard' is only allowed in fragment programs", 7);
      for (const auto& d : s->decls) {
        if (d->init && d->type && holdsSampler(d->type)) checkSamplerValue(nullptr, d->init.get());
        forEachExpr(d->init.get(), onExpr);
      }
      for (const Expr* x : {s->expr.get(), s->step.get()}) forEachExpr(x, onExpr);
    });
  }
}

}  // namespace cgvk
