// Expression rules of the parser: C's precedence climbing (grammar/cg.ebnf).
#include <algorithm>
#include <cstring>
#include <cerrno>
#include <cstdlib>

#include "syntax/parser_impl.h"

namespace cgvk {

namespace {

bool isAssignOp(Tok k) {
  switch (k) {
    case Tok::Assign: case Tok::PlusAssign: case Tok::MinusAssign: case Tok::StarAssign: case Tok::SlashAssign:
    case Tok::PercentAssign: case Tok::AmpAssign: case Tok::PipeAssign: case Tok::CaretAssign:
    case Tok::ShlAssign: case Tok::ShrAssign:
      return true;
    default:
      return false;
  }
}

}  // namespace

bool ChainGuard::link(const Token& at) {
  DepthGuard level(p, at);  // counts and reports as any level does
  bool deep = level.tooDeep();
  ++links;
  ++p.depth_;  // kept past `level`, until the chain's end
  return !deep;
}

ExprPtr Parser::make(ExprKind k, const Token& t) {
  auto e = tu_->makeExpr(k, t.where());
  e->length = static_cast<uint32_t>(std::max<size_t>(1, t.text.size()));
  return e;
}

// expression = assignment_expr { "," assignment_expr } ;
ExprPtr Parser::expression() {
  ExprPtr e = assignmentExpr();
  ChainGuard chain(*this);
  while (e && at(Tok::Comma)) {
    if (!chain.link(peek())) return nullptr;
    auto comma = make(ExprKind::Comma, advance());
    comma->operands.push_back(std::move(e));
    ExprPtr rhs = assignmentExpr();
    if (!rhs) return nullptr;
    comma->operands.push_back(std::move(rhs));
    e = std::move(comma);
  }
  return e;
}

// assignment_expr = conditional_expr [ assign_op assignment_expr ] ;
ExprPtr Parser::assignmentExpr() {
  DepthGuard guard(*this, peek());
  if (guard.tooDeep()) return nullptr;
  ExprPtr lhs = conditionalExpr();
  if (!lhs || !isAssignOp(kind())) return lhs;
  auto a = make(ExprKind::Assign, peek());
  a->op = advance().kind;
  ExprPtr rhs = assignmentExpr();
  if (!rhs) return nullptr;
  a->operands.reserve(2);
  a->operands.push_back(std::move(lhs));
  a->operands.push_back(std::move(rhs));
  return a;
}

// conditional_expr = logical_or_expr [ "?" expression ":" assignment_expr ] ;
ExprPtr Parser::conditionalExpr() {
  ExprPtr c = binaryExpr(1);
  if (!c || !at(Tok::Question)) return c;
  auto q = make(ExprKind::Conditional, advance());
  ExprPtr a = expression();
  if (!a || !expect(Tok::Colon, "in a conditional expression")) return nullptr;
  ExprPtr b = assignmentExpr();
  if (!b) return nullptr;
  q->operands.push_back(std::move(c));
  q->operands.push_back(std::move(a));
  q->operands.push_back(std::move(b));
  return q;
}

// logical_or_expr .. multiplicative_expr: one loop per precedence level,
// tightest first. The rule for level p is "level p+1 { op_p level p+1 }";
// once level p+1 is done the next operator binds no tighter than p, so the
// levels run in one loop from the operator found, without a call per level.
ExprPtr Parser::binaryExpr(int precedence) {
  ExprPtr lhs = unaryExpr();
  for (int level = binaryPrecedence(kind()); lhs && level >= precedence; level = binaryPrecedence(kind())) {
    ChainGuard chain(*this);
    while (binaryPrecedence(kind()) == level) {
      if (!chain.link(peek())) return nullptr;
      auto b = make(ExprKind::Binary, peek());
      b->op = advance().kind;
      ExprPtr rhs = binaryExpr(level + 1);
      if (!rhs) return nullptr;
      b->operands.reserve(2);
      b->operands.push_back(std::move(lhs));
      b->operands.push_back(std::move(rhs));
      lhs = std::move(b);
    }
  }
  return lhs;
}

// unary_expr = postfix_expr | ( "-" | "+" | "!" | "~" | "++" | "--" ) unary_expr | "(" type_spec ")" unary_expr ;
ExprPtr Parser::unaryExpr() {
  DepthGuard guard(*this, peek());
  if (guard.tooDeep()) return nullptr;
  switch (kind()) {
    case Tok::Minus: case Tok::Plus: case Tok::Bang: case Tok::Tilde: {
      auto u = make(ExprKind::Unary, peek());
      u->op = advance().kind;
      ExprPtr operand = unaryExpr();
      if (!operand) return nullptr;
      u->operands.push_back(std::move(operand));
      return u;
    }
    case Tok::PlusPlus: case Tok::MinusMinus: {
      auto u = make(ExprKind::PreIncDec, peek());
      u->op = advance().kind;
      ExprPtr operand = unaryExpr();
      if (!operand) return nullptr;
      u->operands.push_back(std::move(operand));
      return u;
    }
    case Tok::LParen:
      // A cast: "(" type_name ")" — a type name alone in parentheses.
      if (startsType(1) && kind(2) == Tok::RParen) {
        auto c = make(ExprKind::Cast, advance());
        c->castType = castTypeSpec();
        advance();  // ')'
        ExprPtr operand = unaryExpr();
        if (!operand) return nullptr;
        c->operands.push_back(std::move(operand));
        return c;
      }
      break;
    default:
      break;
  }
  return postfixExpr();
}

// postfix_expr = primary_expr { "[" expression "]" | "." identifier | "(" [ arguments ] ")" | "++" | "--" } ;
ExprPtr Parser::postfixExpr() {
  ExprPtr e = primaryExpr();
  ChainGuard chain(*this);
  while (e) {
    if ((at(Tok::LBracket) || at(Tok::Dot) || at(Tok::LParen) || at(Tok::PlusPlus) || at(Tok::MinusMinus)) &&
        !chain.link(peek()))
      return nullptr;
    if (at(Tok::LBracket)) {
      auto ix = make(ExprKind::Index, advance());
      ExprPtr index = expression();
      if (!index || !expect(Tok::RBracket, "closing the index")) return nullptr;
      ix->operands.reserve(2);
      ix->operands.push_back(std::move(e));
      ix->operands.push_back(std::move(index));
      e = std::move(ix);
    } else if (at(Tok::Dot)) {
      advance();
      if (!at(Tok::Identifier)) {
        syntaxError("a member name or swizzle after '.'");
        return nullptr;
      }
      auto m = make(ExprKind::Member, peek());
      m->name = keep(advance().text);
      m->operands.push_back(std::move(e));
      e = std::move(m);
    } else if (at(Tok::LParen) && e->kind == ExprKind::Name) {
      // A call of a named function: the Name becomes the callee.
      auto call = tu_->makeExpr(ExprKind::Call, e->loc);
      call->name = e->name;
      call->length = e->length;
      advance();
      arguments(call.get());
      if (!expect(Tok::RParen, "closing the argument list")) return nullptr;
      e = std::move(call);
    } else if (at(Tok::PlusPlus) || at(Tok::MinusMinus)) {
      auto p = make(ExprKind::PostIncDec, peek());
      p->op = advance().kind;
      p->operands.push_back(std::move(e));
      e = std::move(p);
    } else {
      break;
    }
  }
  return e;
}

// arguments = assignment_expr { "," assignment_expr } ;
void Parser::arguments(Expr* call) {
  if (at(Tok::RParen)) return;
  call->operands.reserve(4);  // most calls and constructors take up to four
  do {
    ExprPtr a = assignmentExpr();
    if (!a) return;
    call->operands.push_back(std::move(a));
    // A geometry program's `emitVertex(p : POSITION, c : COLOR)` binds each
    // argument to a semantic (gp4gp), kept beside the call for sema.
    if (call->name == "emitVertex" && at(Tok::Colon) && kind(1) == Tok::Identifier) {
      std::vector<SemanticSpec>& sems = tu_->argumentSemantics[call];
      sems.resize(call->operands.size());
      semantic(sems.back());
    }
  } while (accept(Tok::Comma));
}

ExprPtr Parser::literal() {
  const Token& t = advance();
  std::string text(t.text);
  if (t.kind == Tok::IntLiteral) {
    auto e = make(ExprKind::IntLit, t);
    // Cg 3.1's integer suffixes ("Constants"): i (int), l (long), s (short),
    // t (char), u (unsigned, alone or before s, t, i or l), and C's ul/lu.
    // Every integer type is 32 bits here, so they say only signed or not.
    size_t cut = text.size();
    while (cut > 0 && std::strchr("uUlLsStTiI", text[cut - 1])) --cut;
    std::string suffix = text.substr(cut);
    for (char& ch : suffix) ch = static_cast<char>(ch | 0x20);
    static const char* const kSuffixes[] = {"", "i", "l", "s", "t", "u", "us", "ut", "ui", "ul", "lu", "ll", "ull"};
    bool known = std::find(std::begin(kSuffixes), std::end(kSuffixes), suffix) != std::end(kSuffixes);
    // A hexadecimal digit may end the number (0x1f): the suffix starts after the digits.
    bool hex = text.size() > 1 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
    text.resize(cut);
    errno = 0;
    char* end = nullptr;
    unsigned long long v = std::strtoull(text.c_str(), &end, 0);
    if (!known || text.empty() || *end != '\0' || errno == ERANGE) {
      diags_.report(DiagId::BadNumber, t.where(), "malformed integer literal '" + std::string(t.text) + "'", e->length);
      v = 0;
    }
    // As in C: an unsigned suffix, or a hexadecimal or octal constant too
    // large for int, is unsigned (0xFFFFFFFF).
    bool octal = text.size() > 1 && text[0] == '0' && !hex;
    if (suffix.find('u') != std::string::npos || ((hex || octal) && v > 0x7FFFFFFFull && v <= 0xFFFFFFFFull))
      e->suffix = 'u';
    e->intValue = static_cast<int64_t>(v);
    return e;
  }
  auto e = make(ExprKind::FloatLit, t);
  char last = text.empty() ? 0 : text.back();
  if (last == 'f' || last == 'F' || last == 'h' || last == 'H' || last == 'x' || last == 'X' || last == 'd' ||
      last == 'D') {
    e->suffix = static_cast<char>(last | 0x20);  // d (double) is float here: no profile has doubles
    text.pop_back();
  }
  char* end = nullptr;
  e->floatValue = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0')
    diags_.report(DiagId::BadNumber, t.where(), "malformed floating-point literal '" + std::string(t.text) + "'",
                  e->length);
  return e;
}

// array_constructor = type_name "[" [ conditional_expr ] "]" "(" [ arguments ] ")" ;
// GLSL's array constructor, accepted with warning CV100 (Cg writes `{...}`).
ExprPtr Parser::arrayConstructor() {
  auto call = make(ExprKind::Call, peek());
  call->castType = castTypeSpec();
  advance();  // '['
  call->arrayCtor = true;
  if (!at(Tok::RBracket)) {
    call->arraySize = conditionalExpr();
    if (!call->arraySize) return nullptr;
  }
  if (!expect(Tok::RBracket, "closing the array size") || !expect(Tok::LParen, "after an array type")) return nullptr;
  call->name = keep(std::string(call->castType->name) + "[]");
  arguments(call.get());
  if (!expect(Tok::RParen, "closing the array constructor")) return nullptr;
  diags_.report(DiagId::GlslSpelling, call->loc,
                "'" + std::string(call->name) + "(...)' is a GLSL array constructor; Cg initializes arrays with '{...}'",
                static_cast<uint32_t>(call->castType->name.size()));
  return call;
}

// primary_expr = identifier | int_literal | float_literal | "true" | "false" | "(" expression ")"
//              | type_name "(" [ arguments ] ")" | array_constructor ;
ExprPtr Parser::primaryExpr() {
  const Token& t = peek();
  switch (t.kind) {
    case Tok::IntLiteral:
    case Tok::FloatLiteral:
      return literal();
    case Tok::KwTrue:
    case Tok::KwFalse: {
      auto e = make(ExprKind::BoolLit, advance());
      e->boolValue = t.kind == Tok::KwTrue;
      return e;
    }
    case Tok::LParen: {
      advance();
      ExprPtr e = expression();
      if (!e || !expect(Tok::RParen, "closing the parenthesis")) return nullptr;
      return e;
    }
    case Tok::Identifier: {
      if (kind(1) == Tok::LBracket && isTypeName(t)) return arrayConstructor();
      if (kind(1) == Tok::LParen && isTypeName(t)) {
        auto call = make(ExprKind::Call, t);
        call->castType = castTypeSpec();
        call->name = call->castType->name;
        advance();  // '('
        arguments(call.get());
        if (!expect(Tok::RParen, "closing the constructor")) return nullptr;
        return call;
      }
      auto e = make(ExprKind::Name, advance());
      e->name = keep(t.text);
      return e;
    }
    default:
      syntaxError("an expression");
      return nullptr;
  }
}

}  // namespace cgvk
