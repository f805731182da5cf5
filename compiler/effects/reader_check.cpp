// The effect reader's expressions (grammar/cg.ebnf, effect_expr) and its
// checks: each state assignment against the state table
// (grammar/effect_states.def), each compile statement against the effect's
// functions and cgc's profiles; and readEffect, the phase's entry.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <cerrno>
#include <cstdlib>

#include "effects/reader.h"
#include "effects/states.h"
#include "preprocess/preprocess.h"

namespace cgvk::effects {

namespace {

bool isConstructorName(std::string_view n) {
  for (std::string_view base : {"bool", "int", "float", "half", "fixed", "double"}) {
    if (n.substr(0, base.size()) != base) continue;
    std::string_view rest = n.substr(base.size());
    return rest.empty() || (rest.size() == 1 && rest[0] >= '1' && rest[0] <= '4') ||
           (rest.size() == 3 && rest[1] == 'x' && rest[0] >= '1' && rest[0] <= '4' && rest[2] >= '1' && rest[2] <= '4');
  }
  return false;
}

std::string literalText(std::string_view lit) {
  std::string s;
  for (size_t i = 1; i + 1 < lit.size(); ++i) {
    if (lit[i] == '\\' && i + 2 < lit.size()) {
      char n = lit[++i];
      s += n == 'n' ? '\n' : n == 't' ? '\t' : n;
    } else {
      s += lit[i];
    }
  }
  return s;
}

// A number literal's value with Cg's suffixes (f, h, x; u, l, s, t) dropped.
bool numberValue(const Token& t, double* value, bool* integer) {
  std::string text(t.text);
  *integer = t.kind == Tok::IntLiteral;
  bool hex = text.size() > 1 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
  const char* suffixes = *integer ? "uUlLsStTiI" : "fFhHxXdD";
  while (!text.empty() && std::strchr(suffixes, text.back()) && !(hex && std::isxdigit(static_cast<unsigned char>(text.back()))))
    text.pop_back();
  errno = 0;
  char* end = nullptr;
  *value = *integer ? static_cast<double>(std::strtoll(text.c_str(), &end, 0)) : std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && errno != ERANGE;
}

}  // namespace

// ---------------------------------------------------------------- expressions

Expr Reader::node(Expr::Kind kind, const Token& at, size_t from) {
  Expr e;
  e.kind = kind;
  e.place = place(at);
  (void)from;
  return e;
}

void Reader::finish(Expr& e, size_t from) const {
  e.source.clear();
  for (size_t k = from; k < i_; ++k) {
    if (k > from && t_[k].leadingSpace) e.source += ' ';
    e.source += t_[k].text;
  }
}

// effect_expr = effect_unary { binary_operator effect_unary } ;   (tokens.def precedence)
Expr Reader::expression(int minPrecedence) {
  size_t from = i_;
  Expr left = unaryExpression();
  while (true) {
    const Token& op = peek();
    int level = binaryPrecedence(op.kind);
    if (level == 0 || level < minPrecedence) break;
    if (inAnnotation_ && (op.kind == Tok::Greater || op.kind == Tok::Shr)) break;
    advance();
    Expr right = expression(level + 1);
    Expr b = node(Expr::Kind::Binary, op, from);
    b.text = std::string(op.text);
    b.operands.push_back(std::move(left));
    b.operands.push_back(std::move(right));
    finish(b, from);
    left = std::move(b);
  }
  return left;
}

// effect_unary = ( "-" | "+" | "!" | "~" ) effect_unary | effect_primary { "[" effect_expr "]" } ;
Expr Reader::unaryExpression() {
  struct Level {
    int& depth;
    explicit Level(int& d) : depth(++d) {}
    ~Level() { --depth; }
  } level(depth_);
  if (depth_ > kMaxExpressionDepth) {
    if (!quiet_)
      diags_.report(DiagId::LimitExceeded, peek().where(),
                    "effect expression nested deeper than the limit of " + std::to_string(kMaxExpressionDepth));
    throw SyntaxError{};
  }
  size_t from = i_;
  if (is("-") || is("+") || is("!") || is("~")) {
    const Token& op = advance();
    Expr u = node(Expr::Kind::Unary, op, from);
    u.text = std::string(op.text);
    u.operands.push_back(unaryExpression());
    finish(u, from);
    return u;
  }
  Expr e = primary();
  while (is("[")) {
    const Token& open = advance();
    Expr x = node(Expr::Kind::Index, open, from);
    x.operands.push_back(std::move(e));
    x.operands.push_back(expression());
    expect("]", "']'");
    finish(x, from);
    e = std::move(x);
  }
  return e;
}

// effect_primary = number | "true" | "false" | "NULL" | string { string } | "(" effect_expr ")"
//         | "{" [ effect_expr { "," effect_expr } [ "," ] ] "}" | "<" identifier ">"
//         | identifier [ "(" [ effect_expr { "," effect_expr } ] ")" ] ;
Expr Reader::primary() {
  size_t from = i_;
  const Token& t = peek();
  Expr e;
  if (t.kind == Tok::IntLiteral || t.kind == Tok::FloatLiteral) {
    e = node(Expr::Kind::Number, t, from);
    if (!numberValue(t, &e.number, &e.integer)) syntaxError("a number");
    advance();
  } else if (t.kind == Tok::StringLiteral) {
    e = node(Expr::Kind::String, t, from);
    while (peek().kind == Tok::StringLiteral) e.text += literalText(advance().text);
  } else if (is("true") || is("false")) {
    e = node(Expr::Kind::Bool, t, from);
    e.number = is("true") ? 1 : 0;
    advance();
  } else if (is("NULL")) {
    e = node(Expr::Kind::Null, t, from);
    advance();
  } else if (is("(")) {
    advance();
    e = expression();
    expect(")", "')'");
  } else if (is("{")) {
    e = node(Expr::Kind::List, advance(), from);
    while (!is("}")) {
      e.operands.push_back(expression());
      if (!accept(",")) break;
    }
    expect("}", "'}' to close the list");
  } else if (is("<")) {  // <texture>: a reference to a texture parameter
    advance();
    e = node(Expr::Kind::Name, peek(), from);
    e.text = std::string(identifier("a parameter's name inside '<' '>'").text);
    expect(">", "'>' after the parameter's name");
  } else if (t.kind == Tok::Identifier) {
    advance();
    if (is("(")) {
      e = node(isConstructorName(t.text) ? Expr::Kind::Construct : Expr::Kind::Call, t, from);
      e.text = std::string(t.text);
      advance();
      if (!is(")")) {
        do e.operands.push_back(expression());
        while (accept(","));
      }
      expect(")", "')' after the arguments");
    } else {
      e = node(Expr::Kind::Name, t, from);
      e.text = std::string(t.text);
    }
  } else {
    syntaxError("a value");
  }
  finish(e, from);
  return e;
}

// ---------------------------------------------------------------- checks

void Reader::defaultValue(Parameter& p) const {
  bool opaque = p.type.rfind("sampler", 0) == 0 || p.type.rfind("texture", 0) == 0;
  if (opaque) {
    p.value.type = Value::Type::Reference;
    p.value.text = p.name;
    return;
  }
  if (!p.initializer) return;
  Evaluation v = evaluate(*p.initializer, nullptr, [&](std::string_view n) -> const Value* {
    const Parameter* q = out_.effect.parameter(n);
    return q ? &q->value : nullptr;
  });
  if (!v.error.empty()) return;
  p.value = std::move(v.value);
  // The default has the parameter's type: `float Scale = 2;` is 2.0.
  Value::Type base = p.type.rfind("bool", 0) == 0   ? Value::Type::Bool
                     : p.type.rfind("int", 0) == 0  ? Value::Type::Int
                     : p.type.rfind("float", 0) == 0 || p.type.rfind("half", 0) == 0 || p.type.rfind("fixed", 0) == 0
                         ? Value::Type::Float
                         : Value::Type::None;
  bool numeric = p.value.type == Value::Type::Bool || p.value.type == Value::Type::Int || p.value.type == Value::Type::Float;
  if (base == Value::Type::None || !numeric) return;
  p.value.type = base;
  // A matrix's default, written as a flat list, is kept row by row: float2x3 = {1, 2, 3, 4, 5, 6}.
  size_t x = p.type.find('x');
  if (x != std::string::npos && x >= 1 && x + 1 < p.type.size() && std::isdigit(static_cast<unsigned char>(p.type[x - 1])) &&
      std::isdigit(static_cast<unsigned char>(p.type[x + 1]))) {
    size_t rows = static_cast<size_t>(p.type[x - 1] - '0'), columns = static_cast<size_t>(p.type[x + 1] - '0');
    if (p.value.scalars.size() == rows * columns) {
      p.value.rows = static_cast<uint8_t>(rows);
      p.value.columns = static_cast<uint8_t>(columns);
    }
  }
  for (Scalar& s : p.value.scalars) {
    if (base == Value::Type::Bool) s.number = s.number != 0 ? 1 : 0;
    if (base == Value::Type::Int) s.number = static_cast<double>(static_cast<int64_t>(s.number));
  }
}

// A state's value checked against the table: the state known (else CV200, and
// kept as the application's), an index only on arrays (CV203), enumerants of
// the state's set or effect parameters (CV202), and the type and number of
// values (CV201).
void Reader::checkState(StateAssignment& s, const Token& name, bool samplerState) {
  const StateInfo* info = findState(s.state, samplerState);
  Loc at = name.where();
  auto lookup = [&](std::string_view n) -> const Value* {
    const Parameter* p = out_.effect.parameter(n);
    return p ? &p->value : nullptr;
  };
  if (!info) {
    s.known = false;
    diags_.report(DiagId::UnknownState, at,
                  std::string("unknown ") + (samplerState ? "sampler state '" : "state '") + s.state +
                      "'; it is kept for an application that defines it (cgCreateState)",
                  static_cast<uint32_t>(name.text.size()));
    if (s.program < 0) s.value = evaluate(s.expression, nullptr, lookup).value;
    return;
  }
  s.state = info->name;
  if (s.index) {
    if (!info->indexed)
      diags_.report(DiagId::StateIndex, at, "state '" + s.state + "' is not an array; it takes no index");
    Evaluation x = evaluate(*s.index, nullptr, lookup);
    if (!x.error.empty()) diags_.report(DiagId::UnknownStateValue, at, "the index of '" + s.state + "': " + x.error);
  }
  using K = StateInfo::Kind;
  if (info->kind == K::Program) {
    if (s.program >= 0) {
      out_.effect.programs[static_cast<size_t>(s.program)].domain = info->domain;
      return;
    }
    if (s.expression.kind == Expr::Kind::Null) {
      s.value.type = Value::Type::Null;
      return;
    }
    if (programChoice(s, *info, lookup, at)) return;
    diags_.report(DiagId::StateValueType, at, "state '" + s.state + "' takes a compile statement or NULL, not '" +
                                                  s.expression.source + "'");
    return;
  }
  if (s.program >= 0) {
    diags_.report(DiagId::StateValueType, at, "state '" + s.state + "' takes " + stateTypeName(*info) +
                                                  ", not a compile statement");
    return;
  }
  Evaluation v = evaluate(s.expression, info, lookup);
  if (!v.error.empty()) {
    diags_.report(DiagId::UnknownStateValue, at, "state '" + s.state + "': " + v.error);
    return;
  }
  if (info->kind == K::Sampler || info->kind == K::Texture) {
    const char* want = info->kind == K::Sampler ? "sampler" : "texture";
    const Parameter* p = v.value.type == Value::Type::Reference ? out_.effect.parameter(v.value.text) : nullptr;
    if (!p || p->type.rfind(want, 0) != 0)
      diags_.report(DiagId::StateValueType, at, "state '" + s.state + "' takes a " + want + " parameter, not '" +
                                                    s.expression.source + "'");
    s.value = std::move(v.value);
    return;
  }
  Value& value = v.value;
  bool numeric = value.type == Value::Type::Bool || value.type == Value::Type::Int || value.type == Value::Type::Float;
  size_t n = value.scalars.size();
  if (!numeric || n < info->minValues || n > info->maxValues) {
    std::string got = numeric ? std::to_string(n) + (n == 1 ? " value" : " values") : std::string("a ") + valueTypeName(value.type);
    std::string want = info->minValues == info->maxValues ? std::to_string(info->maxValues)
                                                          : std::to_string(info->minValues) + " to " + std::to_string(info->maxValues);
    diags_.report(DiagId::StateValueType, at, "state '" + s.state + "' takes " + stateTypeName(*info) + " (" + want +
                                                  (info->maxValues == 1 ? " value" : " values") + "), got " + got);
    return;
  }
  value.type = info->kind == K::Bool ? Value::Type::Bool : info->kind == K::Int ? Value::Type::Int : Value::Type::Float;
  for (Scalar& sc : value.scalars) {
    if (value.type == Value::Type::Bool) sc.number = sc.number != 0 ? 1 : 0;
    if (value.type == Value::Type::Int && sc.enumerant.empty()) sc.number = static_cast<double>(static_cast<int64_t>(sc.number));
  }
  if (n != 1 && value.rows == 1) value.columns = static_cast<uint8_t>(n);
  s.value = std::move(value);
}

// `VertexProgram = Torus[select];` (or `= Torus;`): a program parameter of
// the state's domain, its element chosen by the index's value with the
// parameters' defaults; a runtime chooses again when the index changes.
bool Reader::programChoice(StateAssignment& s, const StateInfo& info, const ParameterLookup& lookup, Loc at) {
  const Expr* e = &s.expression;
  const Expr* index = nullptr;
  if (e->kind == Expr::Kind::Index) {
    index = &e->operands[1];
    e = &e->operands[0];
  }
  if (e->kind != Expr::Kind::Name) return false;
  const Parameter* p = out_.effect.parameter(e->text);
  if (!p || p->programs.empty()) return false;
  Domain d = out_.effect.programs[static_cast<size_t>(p->programs[0])].domain;
  if (d != info.domain) {
    diags_.report(DiagId::StateValueType, at, "state '" + s.state + "' takes " + domainName(info.domain) +
                                                      " programs; '" + p->name + "' holds " + domainName(d) + " programs");
    return true;
  }
  s.programArray = p->name;
  s.choices = p->programs;
  if (!index) {
    s.program = p->programs[0];
    return true;
  }
  Evaluation x = evaluate(*index, nullptr, lookup);
  if (!x.error.empty() || x.value.scalars.size() != 1) return true;  // chosen when the index has a value
  auto k = static_cast<int64_t>(x.value.scalars[0].number);
  if (k < 0 || static_cast<size_t>(k) >= p->programs.size()) {
    diags_.report(DiagId::UnknownStateValue, at, "index " + std::to_string(k) + " is outside '" + p->name +
                                                         "', which holds " + std::to_string(p->programs.size()) + " programs");
    return true;
  }
  s.program = p->programs[static_cast<size_t>(k)];
  return true;
}

// Each compile statement names a function of the effect (CV204) with at least
// as many uniform parameters as it binds (CV206), and a profile of its
// domain (CV205); tessellation without cgvk's profiles is refused, not an error.
void Reader::checkPrograms() {
  for (size_t k = 0; k < out_.effect.programs.size(); ++k) {
    CompileStatement& c = out_.effect.programs[k];
    Loc at = programLocs_[k];
    std::string error;
    if (!resolveProfile(c, &error)) diags_.report(DiagId::EffectProfile, at, error);
    const Function* f = entryFunction(out_.functions, c);
    if (!f) {
      diags_.report(DiagId::UndefinedEntry, at, "compile of '" + c.entry + "', which the effect does not define",
                    static_cast<uint32_t>(c.entry.size()));
      continue;
    }
    size_t uniforms = static_cast<size_t>(std::count_if(f->params.begin(), f->params.end(),
                                                        [](const Function::Param& p) { return p.uniform; }));
    if (c.arguments.size() > uniforms)
      diags_.report(DiagId::CompileArguments, at,
                    "compile of '" + c.entry + "' binds " + std::to_string(c.arguments.size()) +
                        " arguments, but it has " + std::to_string(uniforms) + " uniform parameters");
  }
}

// ---------------------------------------------------------------- the entry

const Parameter* Effect::parameter(std::string_view name) const {
  for (const Parameter& p : parameters)
    if (p.name == name) return &p;
  return nullptr;
}

EffectResult readEffect(std::string_view source, std::string_view fileName, const CompileOptions& options) {
  EffectResult out;
  SourceManager sm;
  DiagList diags{sm};
  diags.noWarnings = options.noWarnings;
  diags.warningsAsErrors = options.warningsAsErrors;
  uint32_t file = 0;
  if (source.size() > SourceManager::kMaxFileBytes) {
    file = sm.add(std::string(fileName), std::string());
    diags.report(DiagId::LimitExceeded, Loc{},
                 "source file is larger than the limit of " + std::to_string(SourceManager::kMaxFileBytes >> 20) + " MiB");
  } else {
    file = sm.add(std::string(fileName), std::string(source));
  }
  PreprocessOptions pp;
  pp.defines = options.defines;
  pp.includeDirs = options.includeDirs;
  PreprocessResult tokens = preprocess(sm, file, pp, diags);
  out.includedFiles = tokens.includedFiles;
  if (!diags.hasErrors()) {
    Reader reader(tokens.tokens, sm, diags, out);
    reader.effectFile();
    out.programText = tokensToText(sm, reader.kept, true);
  }
  out.diagnostics = diags.take();
  return out;
}

}  // namespace cgvk::effects
