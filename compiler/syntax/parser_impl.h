// The parser's shared state; the rules live in parser_decl.cpp,
// parser_stmt.cpp and parser_expr.cpp, split by grammar area.
#pragma once

#include <cstdint>
#include <set>
#include <string>

#include "lex/lexer.h"
#include "syntax/parser.h"

namespace cgvk {

// Deepest nesting of expressions, statements and blocks the parser accepts.
// Recursive descent uses stack per level; this bound keeps a hostile
// 200,000-deep parenthesis an error instead of a stack overflow.
constexpr int kMaxNestingDepth = 256;

class Parser {
 public:
  Parser(std::vector<Token> tokens, DiagList& diags);
  ~Parser() { keepTokenBuffer(std::move(toks_)); }
  std::unique_ptr<TranslationUnit> run();

 private:
  friend struct DepthGuard;
  friend struct ChainGuard;
  // ---- token stream
  const Token& peek(size_t ahead = 0) const {
    size_t i = pos_ + ahead;
    return i < toks_.size() ? toks_[i] : toks_.back();
  }
  Tok kind(size_t ahead = 0) const { return peek(ahead).kind; }
  bool at(Tok k) const { return kind() == k; }
  bool atIdent(std::string_view text) const { return at(Tok::Identifier) && peek().text == text; }
  const Token& advance() {
    const Token& t = peek();
    if (pos_ + 1 < toks_.size()) ++pos_;
    return t;
  }
  bool accept(Tok k);
  bool expect(Tok k, const char* context);
  void error(const Token& t, const std::string& message);
  void syntaxError(const char* expected);
  void syncToStatementEnd();
  void syncToTopLevel();

  // ---- types
  bool isTypeName(const Token& t) const;
  bool startsType(size_t ahead = 0) const;
  bool isQualifier(Tok k) const;

  // ---- declarations (parser_decl.cpp)
  void topLevel();
  StructDecl* structDecl();
  StructDecl* structBody(std::unique_ptr<StructDecl> s, const char* closing);
  void fieldDecl(StructDecl* s);
  void typedefDecl();
  void functionOrVariable();
  struct Qualifiers {
    bool uniform = false, varying = false, isConst = false, isStatic = false, isExtern = false, isInline = false;
    bool precise = false;
    Interpolation interpolation = Interpolation::Default;
    bool dirWritten = false;
    ParamDir dir = ParamDir::In;
    Loc loc;
  };
  Qualifiers qualifiers();
  void uniformBlock(const Qualifiers& q);
  // `precise`, `flat`, `noperspective`, `centroid`, `nointerpolation`, `linear`:
  // qualifiers spelled as identifiers, so they stay usable as names; one is a
  // qualifier where a type or another qualifier follows.
  bool atWordQualifier(size_t ahead = 0) const;
  // How many words before a function's return type are its profile and stage
  // attributes (`gp5tcp PATCH_4 void main(...)`); 0 if none.
  size_t functionPrefixWords() const;
  bool typeSpec(TypeSpec& spec);
  // The type written in a cast or constructor, as a node of the arena.
  TypeSpecPtr castTypeSpec();
  void arraySuffixes(ExprList& dims);
  void semantic(SemanticSpec& sem);
  void skipAnnotation();
  ExprPtr initializer();
  void param(FunctionDecl* f);
  VarDeclPtr declarator(const Qualifiers& q, const TypeSpec& spec);
  void applyQualifiers(VarDecl& v, const Qualifiers& q);

  // ---- statements (parser_stmt.cpp)
  StmtPtr block();
  StmtPtr statement();
  StmtPtr declarationStmt();
  StmtPtr ifStmt();
  StmtPtr forStmt();
  StmtPtr whileStmt();
  StmtPtr doStmt();
  bool startsDeclaration() const;

  // ---- expressions (parser_expr.cpp)
  ExprPtr expression();
  ExprPtr assignmentExpr();
  ExprPtr conditionalExpr();
  ExprPtr binaryExpr(int precedence);
  ExprPtr unaryExpr();
  ExprPtr postfixExpr();
  ExprPtr primaryExpr();
  ExprPtr arrayConstructor();
  void arguments(Expr* call);
  ExprPtr literal();
  ExprPtr make(ExprKind k, const Token& t);
  // A spelling kept in the node arena, as long as the tree.
  std::string_view keep(std::string_view text) { return tu_->nodes.text(text); }

  std::vector<Token> toks_;  // keywords classified
  DiagList& diags_;
  size_t pos_ = 0;
  size_t lastErrorPos_ = SIZE_MAX;
  int depth_ = 0;
  bool depthReported_ = false;
  std::unique_ptr<TranslationUnit> tu_;
  std::set<std::string, std::less<>> typeNames_;  // struct and typedef names seen so far
};

// Counts one level of nesting; reports once when kMaxNestingDepth is passed.
struct DepthGuard {
  DepthGuard(Parser& p, const Token& at);
  ~DepthGuard() { --p.depth_; }
  bool tooDeep() const { return p.depth_ > kMaxNestingDepth; }
  Parser& p;
};

// Counts the levels a loop adds to the tree it builds: `a + b + c` is two
// Binary nodes deep, `f().x[0]` three. Later phases recurse on such a chain
// as on parentheses (a million `+ 1` would overflow their stack), so each
// link is one level of nesting too, until the loop's rule returns.
struct ChainGuard {
  explicit ChainGuard(Parser& parser) : p(parser) {}
  ~ChainGuard() { p.depth_ -= links; }
  // Adds a level; false once past kMaxNestingDepth (reported once).
  bool link(const Token& at);
  Parser& p;
  int links = 0;
};

}  // namespace cgvk
