// A harness for sema's tests: a source string preprocessed, parsed and
// checked as compile() does (compiler/compile.cpp), then looked at through
// check()'s results alone: the diagnostics by code, the checked tree (a
// variable's type, its initializer with the Convert nodes sema put in, the
// function a call resolved to) and the entry interface. Nothing here reaches
// into sema's own files, so the tests hold however sema is divided.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "diag/diag.h"
#include "preprocess/preprocess.h"
#include "sema/sema.h"
#include "sema/types.h"
#include "syntax/ast.h"
#include "syntax/parser.h"

namespace cgvk::test {

class Checked {
 public:
  // Checks `source` for the entry `options.entry` (main) as a vertex program by default.
  explicit Checked(const std::string& source, SemaOptions options = {}) : options_(std::move(options)) {
    uint32_t file = sm_.add("t.cg", source);
    PreprocessResult pp = preprocess(sm_, file, PreprocessOptions{}, diags_);
    tu_ = parse(std::move(pp.tokens), diags_);
    if (diags_.hasErrors()) options_.checkEntry = false;  // as compile() does after syntax errors
    iface_ = check(*tu_, types_, options_, diags_);
  }
  Checked(const Checked&) = delete;
  Checked& operator=(const Checked&) = delete;

  // ---- Diagnostics
  std::vector<std::string> codes() const {
    std::vector<std::string> out;
    for (const Diagnostic& d : diags_.all()) out.push_back(d.code);
    return out;
  }
  // The first diagnostic with `code`. The lookups below fail the test where
  // nothing matches and give an empty stand-in, so that a test goes on to
  // report its other expectations instead of crashing.
  const Diagnostic* diagnostic(std::string_view code) const {
    for (const Diagnostic& d : diags_.all())
      if (d.code == code) return &d;
    return missing<Diagnostic>("diagnostic", code);
  }
  bool clean() const { return diags_.all().empty(); }

  // ---- The checked tree
  // The variable named `name` (a global, a parameter or a local), the first
  // in source order; null when there is none.
  const VarDecl* var(std::string_view name) const {
    for (const VarDeclPtr& g : tu_->globals)
      if (g->name == name) return g.get();
    for (const auto& f : tu_->functions) {
      for (const VarDeclPtr& p : f->params)
        if (p->name == name) return p.get();
      if (const VarDecl* v = findIn(f->body.get(), name)) return v;
    }
    return nullptr;
  }
  // The type sema gave the variable, as Cg spells it; "" when there is none.
  std::string typeOf(std::string_view name) const {
    const VarDecl* v = var(name);
    return v && v->type ? v->type->name : "";
  }
  // The variable's initializer as sema left it (Convert nodes included); null when it has none.
  const Expr* init(std::string_view name) const {
    const VarDecl* v = var(name);
    return v ? v->init.get() : nullptr;
  }
  // The user function the call in `name`'s initializer resolved to, written
  // as its name and parameter types ("f(float, int)"); "" for anything else.
  std::string called(std::string_view name) const {
    const Expr* e = init(name);
    while (e && e->kind == ExprKind::Convert) e = e->operands[0].get();
    if (!e || e->kind != ExprKind::Call || e->callKind != CallKind::Function || !e->callee) return "";
    std::string s = e->callee->name + "(";
    for (size_t i = 0; i < e->callee->params.size(); ++i)
      s += (i ? ", " : "") + (e->callee->params[i]->type ? e->callee->params[i]->type->name : "?");
    return s + ")";
  }
  // The checked tree as printAst prints it, with sema's types.
  std::string printed() const { return printAst(*tu_, sm_, printedTypeName); }

  // ---- The entry interface (null after errors)
  const EntryInterface* interface() const { return iface_.get(); }
  const InterfaceVar* input(std::string_view path) const {
    return find(iface_ ? &iface_->inputs : nullptr, path, "input");
  }
  const InterfaceVar* output(std::string_view path) const {
    return find(iface_ ? &iface_->outputs : nullptr, path, "output");
  }
  // The uniform block's leaf by path ("light.color", "m"), as reflection reports it.
  const UniformMember* uniform(std::string_view path) const {
    if (iface_)
      for (const UniformMember& m : iface_->uniformLeaves)
        if (m.path == path) return &m;
    return missing<UniformMember>("uniform", path);
  }
  const SamplerBinding* sampler(std::string_view path) const {
    if (iface_)
      for (const SamplerBinding& s : iface_->samplers)
        if (s.path == path) return &s;
    return missing<SamplerBinding>("sampler", path);
  }

 private:
  template <typename T>
  static const T* missing(const char* what, std::string_view name) {
    ADD_FAILURE() << "no " << what << " '" << name << "'";
    static const T empty{};
    return &empty;
  }
  static const InterfaceVar* find(const std::vector<InterfaceVar>* vars, std::string_view path, const char* what) {
    if (vars)
      for (const InterfaceVar& v : *vars)
        if (v.path == path) return &v;
    return missing<InterfaceVar>(what, path);
  }
  static const VarDecl* findIn(const Stmt* s, std::string_view name) {
    if (!s) return nullptr;
    for (const VarDeclPtr& d : s->decls)
      if (d->name == name) return d.get();
    for (const StmtPtr& b : s->body)
      if (const VarDecl* v = findIn(b.get(), name)) return v;
    for (const Stmt* child : {s->init.get(), s->then.get(), s->otherwise.get()})
      if (const VarDecl* v = findIn(child, name)) return v;
    return nullptr;
  }

  SemaOptions options_;
  SourceManager sm_;
  DiagList diags_{sm_};
  std::unique_ptr<TranslationUnit> tu_;
  TypeTable types_;
  std::unique_ptr<EntryInterface> iface_;
};

// The kind and type of an expression and of what it converts, for checking
// Convert nodes: "Convert float3 (IntLit int)", "Name float".
inline std::string shape(const Expr* e) {
  if (!e) return "(none)";
  static const char* const kKinds[] = {"IntLit", "FloatLit", "BoolLit", "Name", "Unary", "PreIncDec", "PostIncDec",
                                       "Binary", "Assign", "Conditional", "Comma", "Call", "Cast", "Member",
                                       "Index", "InitList", "Convert"};
  std::string s = std::string(kKinds[static_cast<size_t>(e->kind)]) + " " + (e->type ? e->type->name : "?");
  if (e->kind == ExprKind::Convert) s += " (" + shape(e->operands[0].get()) + ")";
  return s;
}

}  // namespace cgvk::test
