// The effect reader: the preprocessed tokens of a .cgfx file walked once,
// top-level declaration by declaration (grammar/cg.ebnf, "Effects"). Effect
// constructs become the Effect; the tokens programs see are kept, in order.
#pragma once

#include <string>
#include <vector>

#include "diag/diag.h"
#include "effects/effect.h"
#include "lex/token.h"

namespace cgvk::effects {

struct StateInfo;

// How deeply an effect expression may nest (parentheses, braces, unary
// operators, indices): the parser recurses once a level, so a bound keeps a
// hostile file from exhausting the stack; the program parser's bound is the same.
constexpr int kMaxExpressionDepth = 256;

class Reader {
 public:
  Reader(const std::vector<Token>& tokens, const SourceManager& sm, DiagList& diags, EffectResult& out)
      : t_(tokens), sm_(sm), diags_(diags), out_(out) {}

  // effect_file = { technique | declaration | ";" } ;
  void effectFile();
  // The tokens programs see, ending with the file's Eof.
  std::vector<Token> kept;

 private:
  struct SyntaxError {};

  // Tokens.
  const Token& peek(size_t k = 0) const;
  bool is(std::string_view text, size_t k = 0) const { return peek(k).text == text && peek(k).kind != Tok::StringLiteral; }
  bool atEnd() const { return peek().kind == Tok::Eof; }
  const Token& advance();
  bool accept(std::string_view text);
  const Token& expect(std::string_view text, const char* what);
  const Token& identifier(const char* what);
  [[noreturn]] void syntaxError(const char* expected);
  Place place(const Token& t) const;
  void keep(size_t from, size_t to);
  size_t skipBalanced(size_t from) const;  // past the bracket group that starts at `from`
  void recover();                           // to after the next ';' or before the enclosing '}'

  // Effect constructs.
  void technique();
  Pass pass(size_t number);
  void stateAssignment(std::vector<StateAssignment>& into, bool samplerState);
  std::vector<Annotation> annotations();
  int compileStatement(Domain domain);

  // Declarations.
  void declaration();
  void function(size_t start, size_t name);
  void variables(size_t start, size_t name);
  void samplerState(Parameter& p);
  void programInitializer(Parameter& p, Domain domain);

  // expression = conditional expression over effect parameters (grammar/cg.ebnf, effect_expr).
  Expr expression(int minPrecedence = 1);
  Expr unaryExpression();
  Expr primary();
  Expr node(Expr::Kind kind, const Token& at, size_t from);
  void finish(Expr& e, size_t from) const;

  // Checks (after reading).
  void checkState(StateAssignment& s, const Token& name, bool samplerState);
  bool programChoice(StateAssignment& s, const StateInfo& info, const ParameterLookup& lookup, Loc at);
  void checkPrograms();
  void defaultValue(Parameter& p) const;

  const std::vector<Token>& t_;
  const SourceManager& sm_;
  DiagList& diags_;
  EffectResult& out_;
  size_t i_ = 0;
  int depth_ = 0;              // expression nesting, against kMaxExpressionDepth
  bool quiet_ = false;         // an initializer tried as an effect expression: no syntax errors
  bool inAnnotation_ = false;  // '>' ends an annotation block, not a comparison
  std::vector<Loc> programLocs_;  // where each compile statement's entry is named
};

}  // namespace cgvk::effects
