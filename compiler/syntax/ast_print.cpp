// The AST as indented text: one node a line, children indented two spaces,
// with the line:column of each node. Used by golden tests.
#include <sstream>

#include "syntax/ast.h"

namespace cgvk {

namespace {

const char* exprKindName(ExprKind k) {
  switch (k) {
    case ExprKind::IntLit: return "IntLit";
    case ExprKind::FloatLit: return "FloatLit";
    case ExprKind::BoolLit: return "BoolLit";
    case ExprKind::Name: return "Name";
    case ExprKind::Unary: return "Unary";
    case ExprKind::PreIncDec: return "PreIncDec";
    case ExprKind::PostIncDec: return "PostIncDec";
    case ExprKind::Binary: return "Binary";
    case ExprKind::Assign: return "Assign";
    case ExprKind::Conditional: return "Conditional";
    case ExprKind::Comma: return "Comma";
    case ExprKind::Call: return "Call";
    case ExprKind::Cast: return "Cast";
    case ExprKind::Member: return "Member";
    case ExprKind::Index: return "Index";
    case ExprKind::InitList: return "InitList";
    case ExprKind::Convert: return "Convert";
  }
  return "?";
}

const char* stmtKindName(StmtKind k) {
  switch (k) {
    case StmtKind::Block: return "Block";
    case StmtKind::Decl: return "Decl";
    case StmtKind::Expr: return "ExprStmt";
    case StmtKind::If: return "If";
    case StmtKind::For: return "For";
    case StmtKind::While: return "While";
    case StmtKind::DoWhile: return "DoWhile";
    case StmtKind::Break: return "Break";
    case StmtKind::Continue: return "Continue";
    case StmtKind::Return: return "Return";
    case StmtKind::Discard: return "Discard";
    case StmtKind::Empty: return "Empty";
  }
  return "?";
}

class Printer {
 public:
  Printer(const SourceManager& sm, TypeNamer typeName) : sm_(sm), typeName_(typeName) {}

  void line(int depth, const std::string& text, Loc loc) {
    out_ << std::string(depth * 2, ' ') << text;
    SourceLocation l = sm_.resolve(loc);
    if (l.line) out_ << " <" << l.line << ":" << l.column << ">";
    out_ << "\n";
  }

  std::string typeText(const TypeSpec& t) {
    std::string s = t.isUnsigned ? "unsigned " : "";
    s += t.name.empty() ? "struct" : t.name;
    return s;
  }

  void expr(const Expr* e, int d) {
    if (!e) return line(d, "<null>", Loc{});
    std::string s = exprKindName(e->kind);
    switch (e->kind) {
      case ExprKind::IntLit: s += " " + std::to_string(e->intValue); break;
      case ExprKind::FloatLit: {
        std::ostringstream v;
        v << e->floatValue;
        s += " " + v.str();
        if (e->suffix) s += std::string(" suffix ") + e->suffix;
        break;
      }
      case ExprKind::BoolLit: s += e->boolValue ? " true" : " false"; break;
      case ExprKind::Name: case ExprKind::Member: case ExprKind::Call: s.append(" ").append(e->name); break;
      case ExprKind::Unary: case ExprKind::PreIncDec: case ExprKind::PostIncDec: case ExprKind::Binary:
      case ExprKind::Assign:
        s += std::string(" ") + tokenDescription(e->op);
        break;
      case ExprKind::Cast: s += " " + typeText(*e->castType); break;
      default: break;
    }
    if (e->type && typeName_) s += " : " + typeName_(*e->type);
    line(d, s, e->loc);
    if (e->arraySize) expr(e->arraySize.get(), d + 1);  // float[N](...): N first
    for (auto& o : e->operands) expr(o.get(), d + 1);
  }

  void var(const VarDecl* v, int d, const char* what) {
    std::string s = std::string(what) + " " + std::string(v->name) + " : ";
    if (v->isUniform) s += "uniform ";
    if (v->isStatic) s += "static ";
    if (v->isConst) s += "const ";
    if (v->dirWritten) s += v->dir == ParamDir::In ? "in " : v->dir == ParamDir::Out ? "out " : "inout ";
    s += typeText(v->typeSpec);
    if (v->semantic.present()) s += " semantic " + std::string(v->semantic.text);
    line(d, s, v->loc);
    for (auto& dim : v->arrayDims) {
      line(d + 1, "ArraySize", v->loc);
      if (dim) expr(dim.get(), d + 2);
    }
    if (v->init) expr(v->init.get(), d + 1);
  }

  void stmt(const Stmt* s, int d) {
    if (!s) return line(d, "<null>", Loc{});
    line(d, stmtKindName(s->kind), s->loc);
    for (auto& v : s->decls) var(v.get(), d + 1, "Var");
    if (s->init) stmt(s->init.get(), d + 1);
    if (s->expr) expr(s->expr.get(), d + 1);
    if (s->step) expr(s->step.get(), d + 1);
    for (auto& b : s->body) stmt(b.get(), d + 1);
    if (s->then) stmt(s->then.get(), d + 1);
    if (s->otherwise) {
      line(d + 1, "Else", s->otherwise->loc);
      stmt(s->otherwise.get(), d + 2);
    }
  }

  void unit(const TranslationUnit& tu) {
    for (const TopLevel& t : tu.order) {
      switch (t.kind) {
        case TopLevel::Kind::Var: var(t.var, 0, "Global"); break;
        case TopLevel::Kind::Struct:
          line(0, "Struct " + (t.structDecl->name.empty() ? std::string("<anonymous>") : t.structDecl->name),
               t.structDecl->loc);
          for (auto& f : t.structDecl->fields) var(f.get(), 1, "Field");
          break;
        case TopLevel::Kind::Typedef:
          line(0, "Typedef " + t.typedefDecl->name + " : " + typeText(t.typedefDecl->typeSpec), t.typedefDecl->loc);
          break;
        case TopLevel::Kind::Function: {
          const FunctionDecl* f = t.function;
          std::string s = "Function " + f->name + " : " + typeText(f->returnType);
          if (f->semantic.present()) s += " semantic " + std::string(f->semantic.text);
          if (!f->body) s += " (prototype)";
          line(0, s, f->loc);
          for (auto& p : f->params) var(p.get(), 1, "Param");
          if (f->body) stmt(f->body.get(), 1);
          break;
        }
      }
    }
  }

  std::string str() const { return out_.str(); }

 private:
  const SourceManager& sm_;
  TypeNamer typeName_;
  std::ostringstream out_;
};

}  // namespace

std::string printAst(const TranslationUnit& tu, const SourceManager& sm, TypeNamer typeName) {
  Printer p(sm, typeName);
  p.unit(tu);
  return p.str();
}

}  // namespace cgvk
