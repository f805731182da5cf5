// The parser's core (token stream, recovery) and its declaration rules.
#include <cctype>
#include <cstdint>
#include <utility>

#include "lex/type_names.h"
#include "syntax/parser_impl.h"

namespace cgvk {

Parser::Parser(std::vector<Token> tokens, DiagList& diags) : toks_(std::move(tokens)), diags_(diags) {
  // The preprocessor sees keywords as identifiers; the parser does not.
  for (Token& t : toks_)
    if (t.kind == Tok::Identifier) t.kind = keywordKind(t.text);
  if (toks_.empty() || toks_.back().kind != Tok::Eof) toks_.push_back(Token{});
}

DepthGuard::DepthGuard(Parser& parser, const Token& at) : p(parser) {
  if (++p.depth_ > kMaxNestingDepth && !p.depthReported_) {
    p.depthReported_ = true;
    p.diags_.report(DiagId::LimitExceeded, at.where(),
                    "nesting is deeper than the limit of " + std::to_string(kMaxNestingDepth) + " levels");
    // The limit ends the parse: recovering at each of the levels unwound
    // would scan the rest of the input once per level.
    p.pos_ = p.toks_.size() - 1;
  }
}

bool Parser::accept(Tok k) {
  if (!at(k)) return false;
  advance();
  return true;
}

bool Parser::expect(Tok k, const char* context) {
  if (accept(k)) return true;
  std::string what = tokenDescription(k);
  if (context && *context) what += std::string(" ") + context;
  syntaxError(what.c_str());
  return false;
}

void Parser::error(const Token& t, const std::string& message) {
  diags_.report(DiagId::SyntaxError, t.where(), message, static_cast<uint32_t>(std::max<size_t>(1, t.text.size())));
}

// cgc's wording: "syntax error at token X"; we add what was expected.
void Parser::syntaxError(const char* expected) {
  if (depthReported_) return;  // the nesting limit ended the parse
  const Token& t = peek();
  // One error per token: recovery often meets the same bad token again.
  if (lastErrorPos_ == pos_) return;
  lastErrorPos_ = pos_;
  std::string near = t.kind == Tok::Eof ? "end of file" : "token \"" + std::string(t.text) + "\"";
  std::string msg = "syntax error at " + near;
  if (expected) msg += ", expected " + std::string(expected);
  error(t, msg);
}

void Parser::syncToStatementEnd() {
  int braces = 0;
  while (!at(Tok::Eof)) {
    if (at(Tok::LBrace)) ++braces;
    if (at(Tok::RBrace)) {
      if (braces == 0) return;
      --braces;
    }
    if (at(Tok::Semicolon) && braces == 0) {
      advance();
      return;
    }
    advance();
  }
}

void Parser::syncToTopLevel() {
  int braces = 0;
  while (!at(Tok::Eof)) {
    if (at(Tok::LBrace)) ++braces;
    if (at(Tok::RBrace)) {
      advance();
      if (--braces <= 0) {
        accept(Tok::Semicolon);
        return;
      }
      continue;
    }
    if (at(Tok::Semicolon) && braces == 0) {
      advance();
      return;
    }
    advance();
  }
}

bool Parser::isTypeName(const Token& t) const {
  if (t.kind == Tok::KwStruct || t.kind == Tok::KwUnsigned) return true;
  if (t.kind != Tok::Identifier) return false;
  return builtinTypeName(t.text).has_value() || typeNames_.count(t.text) > 0 || !glslTypeName(t.text).empty();
}

bool Parser::startsType(size_t ahead) const {
  // AttribArray<T>: a geometry program's per-vertex inputs (gp4gp).
  if (peek(ahead).kind == Tok::Identifier && peek(ahead).text == "AttribArray" && kind(ahead + 1) == Tok::Less)
    return true;
  return isTypeName(peek(ahead));
}

namespace {
struct WordQualifier {
  std::string_view word;
  Interpolation interpolation;
};
constexpr WordQualifier kWordQualifiers[] = {
    {"precise", Interpolation::Default},       {"linear", Interpolation::Default},
    {"flat", Interpolation::Flat},             {"nointerpolation", Interpolation::Flat},
    {"noperspective", Interpolation::NoPerspective}, {"centroid", Interpolation::Centroid},
};
const WordQualifier* wordQualifier(const Token& t) {
  if (t.kind != Tok::Identifier) return nullptr;
  for (const WordQualifier& w : kWordQualifiers)
    if (t.text == w.word) return &w;
  return nullptr;
}
}  // namespace

bool Parser::atWordQualifier(size_t ahead) const {
  if (!wordQualifier(peek(ahead))) return false;
  size_t next = ahead + 1;
  return startsType(next) || isQualifier(kind(next)) || atWordQualifier(next);
}

size_t Parser::functionPrefixWords() const {
  size_t k = 0;
  while (kind(k) == Tok::Identifier && !startsType(k) && !wordQualifier(peek(k))) ++k;
  if (k == 0) return 0;
  // Then qualifiers, a return type, a name and '(': a function.
  size_t t = k;
  while (isQualifier(kind(t)) || atWordQualifier(t)) ++t;
  if (!startsType(t)) return 0;
  return kind(t + 1) == Tok::Identifier && kind(t + 2) == Tok::LParen ? k : 0;
}

bool Parser::isQualifier(Tok k) const {
  switch (k) {
    case Tok::KwUniform: case Tok::KwVarying: case Tok::KwConst: case Tok::KwStatic: case Tok::KwExtern:
    case Tok::KwInline: case Tok::KwIn: case Tok::KwOut: case Tok::KwInout: case Tok::KwPacked:
      return true;
    default:
      return false;
  }
}

std::unique_ptr<TranslationUnit> Parser::run() {
  tu_ = std::make_unique<TranslationUnit>();
  // translation_unit = { top_level } ;
  while (!at(Tok::Eof) && !diags_.full()) {
    size_t before = pos_;
    topLevel();
    if (pos_ == before) advance();  // never loop without progress
  }
  return std::move(tu_);
}

// top_level = struct_decl | typedef_decl | function_or_variable | ";" ;
void Parser::topLevel() {
  if (accept(Tok::Semicolon)) return;
  if (at(Tok::KwTypedef)) return typedefDecl();
  if (at(Tok::KwStruct) && (kind(1) == Tok::LBrace || (kind(1) == Tok::Identifier && kind(2) == Tok::LBrace))) {
    StructDecl* s = structDecl();
    if (!s) return syncToTopLevel();
    if (accept(Tok::Semicolon)) return;
    // struct S { ... } a, b;  declares variables of the new type.
    TypeSpec spec;
    spec.loc = s->loc;
    spec.name = keep(s->name);
    spec.inlineStruct = s;
    Qualifiers q;
    do {
      auto v = declarator(q, spec);
      if (!v) return syncToTopLevel();
      v->isGlobal = true;
      bool poisoned = v->poisoned;
      tu_->order.push_back({TopLevel::Kind::Var, v.get()});
      tu_->globals.push_back(std::move(v));
      if (poisoned) return syncToTopLevel();
    } while (accept(Tok::Comma));
    if (!accept(Tok::Semicolon)) {
      syntaxError("';'");
      syncToTopLevel();
    }
    return;
  }
  switch (kind()) {
    case Tok::KwSwitch: case Tok::KwCase: case Tok::KwDefault: case Tok::KwGoto: case Tok::KwEnum: case Tok::KwUnion:
      diags_.report(DiagId::UnsupportedFeature, peek().where(),
                    "'" + std::string(peek().text) + "' is reserved in Cg and not supported by its profiles");
      return syncToTopLevel();
    default:
      break;
  }
  functionOrVariable();
}

// struct_decl = "struct" [ identifier ] "{" { field_decl } "}" ... ;
StructDecl* Parser::structDecl() {
  // A struct declared inside a member's type nests: `struct A { struct B { ...`.
  DepthGuard guard(*this, peek());
  if (guard.tooDeep()) return nullptr;
  auto s = std::make_unique<StructDecl>();
  s->loc = advance().where();  // 'struct'
  if (at(Tok::Identifier)) {
    s->name = std::string(advance().text);
    // Cg (like C++) gives every struct an automatic typedef of its name.
    typeNames_.insert(s->name);
  }
  if (!accept(Tok::LBrace)) {
    syntaxError("'{'");
    return nullptr;
  }
  return structBody(std::move(s), "'}'");
}

// The members after '{', the closing '}' (`closing` names it in the error),
// and the struct kept in the translation unit; null after a syntax error.
StructDecl* Parser::structBody(std::unique_ptr<StructDecl> s, const char* closing) {
  while (!at(Tok::RBrace) && !at(Tok::Eof) && !diags_.full()) {
    size_t before = pos_;
    fieldDecl(s.get());
    if (pos_ == before) advance();
  }
  if (!accept(Tok::RBrace)) {
    syntaxError(closing);
    return nullptr;
  }
  StructDecl* raw = s.get();
  tu_->order.push_back({TopLevel::Kind::Struct, nullptr, nullptr, raw});
  tu_->structs.push_back(std::move(s));
  return raw;
}

// field_decl = { qualifier } type_spec field_declarator { "," field_declarator } ";" ;
void Parser::fieldDecl(StructDecl* s) {
  Qualifiers q = qualifiers();
  TypeSpec spec;
  if (!typeSpec(spec)) {
    syntaxError("a member type");
    syncToStatementEnd();
    return;
  }
  do {
    if (!at(Tok::Identifier)) {
      syntaxError("a member name");
      syncToStatementEnd();
      return;
    }
    auto v = tu_->makeVarDecl();
    v->loc = peek().where();
    v->name = keep(advance().text);
    v->typeSpec = spec;
    v->isField = true;
    applyQualifiers(*v, q);
    arraySuffixes(v->arrayDims);
    semantic(v->semantic);
    s->fields.push_back(std::move(v));
  } while (accept(Tok::Comma));
  if (!accept(Tok::Semicolon)) {
    syntaxError("';' after a struct member");
    syncToStatementEnd();
  }
}

// typedef_decl = "typedef" type_spec identifier { array_suffix } ";" ;
void Parser::typedefDecl() {
  auto t = std::make_unique<TypedefDecl>(&tu_->nodes);
  t->loc = advance().where();
  if (!typeSpec(t->typeSpec) || !at(Tok::Identifier)) {
    syntaxError("a type and a name after 'typedef'");
    return syncToTopLevel();
  }
  t->name = std::string(advance().text);
  arraySuffixes(t->arrayDims);
  typeNames_.insert(t->name);
  if (!accept(Tok::Semicolon)) {
    syntaxError("';'");
    syncToTopLevel();
  }
  tu_->order.push_back({TopLevel::Kind::Typedef, nullptr, nullptr, nullptr, t.get()});
  tu_->typedefs.push_back(std::move(t));
}

// qualifier = "uniform" | "varying" | "const" | "static" | "extern" | "inline" | "in" | "out" | "inout" | "packed" ;
Parser::Qualifiers Parser::qualifiers() {
  Qualifiers q;
  q.loc = peek().where();
  // `[precise] float4 pos = ...`, the attribute spelling of the gp5 examples.
  if (at(Tok::LBracket) && peek(1).text == "precise" && kind(2) == Tok::RBracket) {
    advance(), advance(), advance();
    q.precise = true;
  }
  while (isQualifier(kind()) || atWordQualifier()) {
    if (const WordQualifier* w = wordQualifier(peek()); w && kind() == Tok::Identifier) {
      advance();
      if (w->word == "precise") q.precise = true;
      else if (w->interpolation != Interpolation::Default) q.interpolation = w->interpolation;
      continue;
    }
    switch (advance().kind) {
      case Tok::KwUniform: q.uniform = true; break;
      case Tok::KwVarying: q.varying = true; break;
      case Tok::KwConst: q.isConst = true; break;
      case Tok::KwStatic: q.isStatic = true; break;
      case Tok::KwExtern: q.isExtern = true; break;
      case Tok::KwInline: q.isInline = true; break;
      case Tok::KwIn: q.dir = q.dir == ParamDir::Out ? ParamDir::InOut : ParamDir::In; q.dirWritten = true; break;
      case Tok::KwOut: q.dir = q.dir == ParamDir::In && q.dirWritten ? ParamDir::InOut : ParamDir::Out; q.dirWritten = true; break;
      case Tok::KwInout: q.dir = ParamDir::InOut; q.dirWritten = true; break;
      default: break;
    }
  }
  return q;
}

void Parser::applyQualifiers(VarDecl& v, const Qualifiers& q) {
  v.isUniform = q.uniform;
  v.isVarying = q.varying;
  v.isConst = q.isConst;
  v.isStatic = q.isStatic;
  v.isExtern = q.isExtern;
  v.isPrecise = q.precise;
  v.interpolation = q.interpolation;
  v.dir = q.dir;
  v.dirWritten = q.dirWritten;
}

// type_spec = [ "unsigned" ] type_name | "struct" [ identifier ] [ "{" { field_decl } "}" ] ;
TypeSpecPtr Parser::castTypeSpec() {
  TypeSpecPtr spec = tu_->makeTypeSpec();
  typeSpec(*spec);
  return spec;
}

bool Parser::typeSpec(TypeSpec& spec) {
  spec.loc = peek().where();
  if (at(Tok::KwStruct)) {
    if (kind(1) == Tok::LBrace || (kind(1) == Tok::Identifier && kind(2) == Tok::LBrace)) {
      StructDecl* s = structDecl();
      if (!s) return false;
      spec.name = keep(s->name);
      spec.inlineStruct = s;
      return true;
    }
    advance();
    if (!at(Tok::Identifier)) return false;
    spec.name = keep(advance().text);
    return true;
  }
  if (atIdent("AttribArray") && kind(1) == Tok::Less) {
    advance();
    advance();
    TypeSpec inner;
    if (!typeSpec(inner) || inner.inlineStruct || !accept(Tok::Greater)) return false;
    spec.name = keep("AttribArray<" + std::string(inner.name) + ">");
    return true;
  }
  if (accept(Tok::KwUnsigned)) {
    // `unsigned`, `unsigned int`, `unsigned int4` (Panda3D's generated
    // Cg), and C's `unsigned char`, `short`, `long`: Cg's unsigned types,
    // all 32 bits here.
    spec.isUnsigned = true;
    spec.name = "int";
    if (at(Tok::Identifier)) {
      std::string_view w = peek().text;
      auto t = builtinTypeName(w);
      if (t && t->kind != BuiltinTypeName::Kind::Sampler && t->kind != BuiltinTypeName::Kind::Void &&
          t->kind != BuiltinTypeName::Kind::String && t->scalar == ScalarKind::Int)
        spec.name = keep(advance().text);
      else if (w == "char" || w == "short" || w == "long")
        advance();
    }
    return true;
  }
  if (!startsType()) return false;
  const Token& t = advance();
  spec.name = keep(t.text);
  if (!typeNames_.count(spec.name)) {
    std::string cg = glslTypeName(spec.name);
    if (!cg.empty()) {
      diags_.report(DiagId::GlslSpelling, t.where(), "'" + std::string(spec.name) + "' is GLSL; Cg calls it " + cg,
                    static_cast<uint32_t>(spec.name.size()));
      spec.name = keep(cg);
    }
  }
  return true;
}

// array_suffix = "[" [ conditional_expr ] "]" ;
void Parser::arraySuffixes(ExprList& dims) {
  while (at(Tok::LBracket)) {
    const Token& open = advance();
    if (at(Tok::RBracket)) {
      dims.push_back(nullptr);  // unsized: sized by its initializer
    } else {
      dims.push_back(conditionalExpr());
    }
    if (!accept(Tok::RBracket)) {
      syntaxError("']'");
      (void)open;
      return;
    }
  }
}

// semantic = ":" identifier [ "(" { any_token } ")" ] ;
void Parser::semantic(SemanticSpec& sem) {
  if (!at(Tok::Colon)) return;
  advance();
  if (!at(Tok::Identifier) && kind() != Tok::KwIn && kind() != Tok::KwOut) {
    syntaxError("a semantic after ':'");
    return;
  }
  sem.loc = peek().where();
  std::string_view name = advance().text;
  // The OpenGL state a uniform binds (arbvp1's `state.matrix.mvp`,
  // `state.light[0].diffuse`): the whole path is the semantic.
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "state" && at(Tok::Dot)) {
    std::string path(name);
    while (at(Tok::Dot) || at(Tok::LBracket)) {
      if (accept(Tok::Dot)) {
        if (!at(Tok::Identifier)) return syntaxError("a name in the state path");
        path += "." + std::string(advance().text);
      } else {
        advance();
        if (!at(Tok::IntLiteral)) return syntaxError("an index in the state path");
        path += "[" + std::string(advance().text) + "]";
        if (!accept(Tok::RBracket)) return syntaxError("']' in the state path");
      }
    }
    sem.text = keep(path);
    return;
  }
  // An index (a Cg buffer's, `BUFFER[2]`): the semantic names it whole.
  if (at(Tok::LBracket) && kind(1) == Tok::IntLiteral) {
    advance();
    std::string text = std::string(name) + "[" + std::string(peek().text) + "]";
    int64_t index = literal()->intValue;
    sem.index = index < 0 ? INT64_MAX : index;  // past 2^63: far out of any range
    if (!accept(Tok::RBracket)) return syntaxError("']'");
    sem.text = keep(text);
    return;
  }
  // TEXCOORD0.FLAT: the interpolation as a suffix of the semantic.
  if (at(Tok::Dot) && kind(1) == Tok::Identifier) {
    advance();
    sem.suffix = keep(advance().text);
    std::string up(sem.suffix);
    for (char& c : up) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    sem.interpolation = up == "FLAT" ? Interpolation::Flat
                        : up == "NOPERSPECTIVE" ? Interpolation::NoPerspective
                        : up == "CENTROID" ? Interpolation::Centroid
                                           : Interpolation::Default;
    if (sem.interpolation == Interpolation::Default && up != "LINEAR")
      diags_.report(DiagId::UnknownSemantic, sem.loc,
                    "unknown interpolation '" + std::string(sem.suffix) + "' after semantic '" + std::string(name) +
                        "': FLAT, NOPERSPECTIVE, CENTROID or LINEAR",
                    static_cast<uint32_t>(name.size() + 1 + sem.suffix.size()));
  }
  if (!at(Tok::LParen)) {
    sem.text = keep(name);
    return;
  }
  // register(c0), TEXUNIT0 and friends: the resource form is kept whole.
  std::string text(name);
  text += "(";
  advance();
  while (!at(Tok::RParen) && !at(Tok::Eof) && !at(Tok::Semicolon)) text += advance().text;
  text += ")";
  sem.text = keep(text);
  if (!accept(Tok::RParen)) syntaxError("')'");
}

// annotation = "<" { any_token } ">" ;  CgFX annotations carry no meaning for a program.
void Parser::skipAnnotation() {
  if (!at(Tok::Less)) return;
  advance();
  while (!at(Tok::Greater) && !at(Tok::Eof)) advance();
  accept(Tok::Greater);
}

// initializer = assignment_expr | "{" initializer { "," initializer } [ "," ] "}" ;
ExprPtr Parser::initializer() {
  if (!at(Tok::LBrace)) return assignmentExpr();
  DepthGuard guard(*this, peek());
  if (guard.tooDeep()) return nullptr;
  auto list = make(ExprKind::InitList, advance());
  while (!at(Tok::RBrace) && !at(Tok::Eof)) {
    auto e = initializer();
    if (!e) return nullptr;
    list->operands.push_back(std::move(e));
    if (!accept(Tok::Comma)) break;
  }
  if (!accept(Tok::RBrace)) {
    syntaxError("'}' closing the initializer list");
    return nullptr;
  }
  return list;
}

// declarator = identifier { array_suffix } [ semantic ] [ annotation ] [ "=" initializer ] ;
VarDeclPtr Parser::declarator(const Qualifiers& q, const TypeSpec& spec) {
  if (!at(Tok::Identifier)) {
    syntaxError("a name");
    return nullptr;
  }
  auto v = tu_->makeVarDecl();
  v->loc = peek().where();
  v->name = keep(advance().text);
  v->typeSpec = spec;
  applyQualifiers(*v, q);
  arraySuffixes(v->arrayDims);
  semantic(v->semantic);
  skipAnnotation();
  if (accept(Tok::Assign)) {
    v->init = initializer();
    v->poisoned = !v->init;  // the caller resynchronises; the name stays declared
  }
  return v;
}

// param = { qualifier } type_spec identifier { array_suffix } [ semantic ] [ "=" initializer ] ;
void Parser::param(FunctionDecl* f) {
  Qualifiers q = qualifiers();
  TypeSpec spec;
  if (!typeSpec(spec)) {
    syntaxError("a parameter type");
    return;
  }
  auto v = declarator(q, spec);
  if (!v || v->poisoned) return;
  v->isParam = true;
  f->params.push_back(std::move(v));
}

// function_or_variable = { qualifier } type_spec
//     ( identifier "(" [ param_list ] ")" [ semantic ] ( block | ";" ) | declarator_list ";" ) ;
void Parser::functionOrVariable() {
  std::vector<std::string_view> prefixes;
  Loc prefixLoc = peek().where();
  for (size_t n = functionPrefixWords(); n > 0; --n) prefixes.push_back(keep(advance().text));
  Qualifiers q = qualifiers();
  if (q.uniform && at(Tok::Identifier) && kind(1) == Tok::LBrace) return uniformBlock(q);
  TypeSpec spec;
  if (!typeSpec(spec)) {
    if (at(Tok::Identifier))
      diags_.report(DiagId::UndefinedType, peek().where(), "undefined type '" + std::string(peek().text) + "'",
                    static_cast<uint32_t>(peek().text.size()));
    else
      syntaxError("a declaration");
    return syncToTopLevel();
  }
  if (at(Tok::Identifier) && kind(1) == Tok::LParen) {
    auto f = std::make_unique<FunctionDecl>();
    f->loc = peek().where();
    f->name = std::string(advance().text);
    f->returnType = spec;
    f->isInline = q.isInline;
    f->prefixes = std::move(prefixes);
    f->prefixLoc = prefixLoc;
    advance();  // '('
    // param_list = "void" | param { "," param } ;
    if (atIdent("void") && kind(1) == Tok::RParen) advance();
    if (!at(Tok::RParen)) {
      do {
        size_t before = pos_;
        param(f.get());
        if (pos_ == before) break;
      } while (accept(Tok::Comma));
    }
    if (!accept(Tok::RParen)) {
      syntaxError("')' closing the parameter list");
      return syncToTopLevel();
    }
    semantic(f->semantic);
    if (at(Tok::LBrace)) {
      size_t errorsBefore = diags_.errorCount();
      f->body = block();
      f->hasSyntaxErrors = diags_.errorCount() > errorsBefore;
    } else if (!accept(Tok::Semicolon)) {
      syntaxError("a function body or ';'");
      return syncToTopLevel();
    }
    tu_->order.push_back({TopLevel::Kind::Function, nullptr, f.get()});
    tu_->functions.push_back(std::move(f));
    return;
  }
  do {
    auto v = declarator(q, spec);
    if (!v) return syncToTopLevel();
    v->isGlobal = true;
    bool poisoned = v->poisoned;
    tu_->order.push_back({TopLevel::Kind::Var, v.get()});
    tu_->globals.push_back(std::move(v));
    if (poisoned) return syncToTopLevel();
  } while (accept(Tok::Comma));
  if (!accept(Tok::Semicolon)) {
    syntaxError("';' after a declaration");
    syncToTopLevel();
  }
}

// uniform_block = "uniform" identifier "{" { field_decl } "}" [ identifier ] [ semantic ] ";" ;
//
// Cg 3.1's named uniform blocks (`uniform Lights { ... } lights : BUFFER[1];`).
// With an instance name the block is one global uniform of an unnamed struct
// type; without one its members are global uniforms. Either way each keeps
// the block's name and semantic, which places them in one buffer.
void Parser::uniformBlock(const Qualifiers& q) {
  Loc loc = peek().where();
  std::string_view blockName = keep(advance().text);
  int depth = 0;  // is an instance name written after the closing brace?
  size_t close = pos_;
  for (; close < toks_.size() && toks_[close].kind != Tok::Eof; ++close) {
    if (toks_[close].kind == Tok::LBrace) ++depth;
    if (toks_[close].kind == Tok::RBrace && --depth == 0) break;
  }
  bool instance = close + 1 < toks_.size() && toks_[close + 1].kind == Tok::Identifier;
  std::vector<VarDecl*> made;
  if (instance) {
    auto st = std::make_unique<StructDecl>();
    st->loc = loc;
    st->name = std::string(blockName);
    advance();  // '{'
    StructDecl* raw = structBody(std::move(st), "'}' closing the uniform block");
    if (!raw) return;
    TypeSpec spec;
    spec.loc = loc;
    spec.inlineStruct = raw;
    auto v = declarator(q, spec);
    if (!v) return syncToTopLevel();
    made.push_back(v.get());
    tu_->order.push_back({TopLevel::Kind::Var, v.get()});
    tu_->globals.push_back(std::move(v));
  } else {
    advance();  // '{'
    while (!at(Tok::RBrace) && !at(Tok::Eof) && !diags_.full()) {
      Qualifiers fq = qualifiers();
      fq.uniform = true;
      TypeSpec spec;
      if (!typeSpec(spec)) {
        syntaxError("a member type");
        syncToStatementEnd();
        continue;
      }
      do {
        auto v = declarator(fq, spec);
        if (!v) break;
        made.push_back(v.get());
        tu_->order.push_back({TopLevel::Kind::Var, v.get()});
        tu_->globals.push_back(std::move(v));
      } while (accept(Tok::Comma));
      if (!accept(Tok::Semicolon)) {
        syntaxError("';' after a member of the uniform block");
        syncToStatementEnd();
      }
    }
    if (!accept(Tok::RBrace)) return syntaxError("'}' closing the uniform block");
    // Without an instance the block's semantic is each member's.
    SemanticSpec sem;
    semantic(sem);
    for (VarDecl* v : made) v->semantic = sem;
  }
  for (VarDecl* v : made) {
    v->isGlobal = true;
    v->uniformBlock = blockName;
  }
  if (!accept(Tok::Semicolon)) {
    syntaxError("';' after the uniform block");
    syncToTopLevel();
  }
}

std::unique_ptr<TranslationUnit> parse(std::vector<Token> tokens, DiagList& diags) {
  return Parser(std::move(tokens), diags).run();
}

}  // namespace cgvk
