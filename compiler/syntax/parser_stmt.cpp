// Statement rules of the parser.
#include "syntax/parser_impl.h"

namespace cgvk {

bool Parser::startsDeclaration() const {
  if (isQualifier(kind()) || atWordQualifier()) return true;
  if (kind() == Tok::LBracket && peek(1).text == "precise" && kind(2) == Tok::RBracket) return true;
  if (kind() == Tok::KwStruct) return true;
  // `float4 x` or `Light l` declares; `float4(...)` and `x.y` are expressions.
  // `Name x` where Name is no type declares too, with an undefined type: the
  // declaration is kept so that sema reports C1010 once and x, poisoned,
  // nothing more.
  if (!startsType()) return kind() == Tok::Identifier && kind(1) == Tok::Identifier;
  if (kind() == Tok::KwUnsigned) return true;
  return kind(1) == Tok::Identifier;
}

// block = "{" { statement } "}" ;
StmtPtr Parser::block() {
  DepthGuard guard(*this, peek());
  auto b = tu_->makeStmt(StmtKind::Block, advance().where());
  if (guard.tooDeep()) {
    syncToTopLevel();
    return b;
  }
  while (!at(Tok::RBrace) && !at(Tok::Eof) && !diags_.full()) {
    size_t before = pos_;
    if (auto s = statement()) b->body.push_back(std::move(s));
    if (pos_ == before) advance();
  }
  if (!accept(Tok::RBrace)) syntaxError("'}'");
  return b;
}

// statement = block | declaration_stmt | if_stmt | for_stmt | while_stmt | do_stmt
//           | "break" ";" | "continue" ";" | "return" [ expression ] ";" | "discard" ";" | [ expression ] ";" ;
StmtPtr Parser::statement() {
  DepthGuard guard(*this, peek());
  if (guard.tooDeep()) {
    syncToStatementEnd();
    return nullptr;
  }
  const Token& t = peek();
  switch (t.kind) {
    case Tok::LBrace: return block();
    case Tok::KwIf: return ifStmt();
    case Tok::KwFor: return forStmt();
    case Tok::KwWhile: return whileStmt();
    case Tok::KwDo: return doStmt();
    case Tok::Semicolon: advance(); return tu_->makeStmt(StmtKind::Empty, t.where());
    case Tok::KwBreak:
    case Tok::KwContinue:
    case Tok::KwDiscard: {
      advance();
      auto s = tu_->makeStmt(t.kind == Tok::KwBreak      ? StmtKind::Break
                             : t.kind == Tok::KwContinue ? StmtKind::Continue
                                                         : StmtKind::Discard,
                             t.where());
      if (!expect(Tok::Semicolon, "")) syncToStatementEnd();
      return s;
    }
    case Tok::KwReturn: {
      auto s = tu_->makeStmt(StmtKind::Return, advance().where());
      if (!at(Tok::Semicolon)) {
        s->expr = expression();
        if (!s->expr) return syncToStatementEnd(), nullptr;
      }
      if (!expect(Tok::Semicolon, "after the return value")) syncToStatementEnd();
      return s;
    }
    case Tok::KwSwitch: case Tok::KwCase: case Tok::KwDefault: case Tok::KwGoto:
      diags_.report(DiagId::UnsupportedFeature, t.where(),
                    "'" + std::string(t.text) + "' is reserved in Cg and not supported by its profiles");
      syncToStatementEnd();
      return nullptr;
    default:
      break;
  }
  if (startsDeclaration()) return declarationStmt();
  auto s = tu_->makeStmt(StmtKind::Expr, t.where());
  s->expr = expression();
  if (!s->expr) {
    syncToStatementEnd();
    return nullptr;
  }
  if (!accept(Tok::Semicolon)) {
    syntaxError("';'");
    syncToStatementEnd();
  }
  return s;
}

// declaration_stmt = { qualifier } type_spec declarator_list ";" ;
StmtPtr Parser::declarationStmt() {
  auto s = tu_->makeStmt(StmtKind::Decl, peek().where());
  Qualifiers q = qualifiers();
  TypeSpec spec;
  if (at(Tok::Identifier) && !startsType() && kind(1) == Tok::Identifier) {
    spec.loc = peek().where();
    spec.name = keep(advance().text);  // undefined: sema reports C1010
  } else if (!typeSpec(spec)) {
    if (at(Tok::Identifier))
      diags_.report(DiagId::UndefinedType, peek().where(), "undefined type '" + std::string(peek().text) + "'",
                    static_cast<uint32_t>(peek().text.size()));
    else
      syntaxError("a type");
    syncToStatementEnd();
    return nullptr;
  }
  if (at(Tok::Semicolon) && spec.inlineStruct) {  // a local struct definition alone
    advance();
    return tu_->makeStmt(StmtKind::Empty, s->loc);
  }
  do {
    auto v = declarator(q, spec);
    if (!v) {
      syncToStatementEnd();
      return nullptr;
    }
    bool poisoned = v->poisoned;
    s->decls.push_back(std::move(v));
    if (poisoned) {
      syncToStatementEnd();
      return s;
    }
  } while (accept(Tok::Comma));
  if (!accept(Tok::Semicolon)) {
    syntaxError("';' after a declaration");
    syncToStatementEnd();
  }
  return s;
}

// if_stmt = "if" "(" expression ")" statement [ "else" statement ] ;
StmtPtr Parser::ifStmt() {
  auto s = tu_->makeStmt(StmtKind::If, advance().where());
  if (!expect(Tok::LParen, "after 'if'")) return syncToStatementEnd(), nullptr;
  s->expr = expression();
  if (!s->expr || !expect(Tok::RParen, "closing the condition")) return syncToStatementEnd(), nullptr;
  s->then = statement();
  if (accept(Tok::KwElse)) s->otherwise = statement();
  return s;
}

// for_stmt = "for" "(" ( declaration_stmt | [ expression ] ";" ) [ expression ] ";" [ expression ] ")" statement ;
StmtPtr Parser::forStmt() {
  auto s = tu_->makeStmt(StmtKind::For, advance().where());
  if (!expect(Tok::LParen, "after 'for'")) return syncToStatementEnd(), nullptr;
  if (startsDeclaration()) {
    s->init = declarationStmt();
    if (!s->init) return nullptr;
  } else if (!accept(Tok::Semicolon)) {
    auto init = tu_->makeStmt(StmtKind::Expr, peek().where());
    init->expr = expression();
    if (!init->expr || !expect(Tok::Semicolon, "after the loop initializer")) return syncToStatementEnd(), nullptr;
    s->init = std::move(init);
  }
  if (!at(Tok::Semicolon)) {
    s->expr = expression();
    if (!s->expr) return syncToStatementEnd(), nullptr;
  }
  if (!expect(Tok::Semicolon, "after the loop condition")) return syncToStatementEnd(), nullptr;
  if (!at(Tok::RParen)) {
    s->step = expression();
    if (!s->step) return syncToStatementEnd(), nullptr;
  }
  if (!expect(Tok::RParen, "closing the loop header")) return syncToStatementEnd(), nullptr;
  s->then = statement();
  return s;
}

// while_stmt = "while" "(" expression ")" statement ;
StmtPtr Parser::whileStmt() {
  auto s = tu_->makeStmt(StmtKind::While, advance().where());
  if (!expect(Tok::LParen, "after 'while'")) return syncToStatementEnd(), nullptr;
  s->expr = expression();
  if (!s->expr || !expect(Tok::RParen, "closing the condition")) return syncToStatementEnd(), nullptr;
  s->then = statement();
  return s;
}

// do_stmt = "do" statement "while" "(" expression ")" ";" ;
StmtPtr Parser::doStmt() {
  auto s = tu_->makeStmt(StmtKind::DoWhile, advance().where());
  s->then = statement();
  if (!expect(Tok::KwWhile, "after the body of 'do'") || !expect(Tok::LParen, "after 'while'"))
    return syncToStatementEnd(), nullptr;
  s->expr = expression();
  if (!s->expr || !expect(Tok::RParen, "closing the condition") || !expect(Tok::Semicolon, ""))
    return syncToStatementEnd(), nullptr;
  return s;
}

}  // namespace cgvk
