// The effect reader's walk over the tokens: techniques, passes, state
// assignments, annotations, compile statements and the top-level
// declarations around them. Each function names its rule of grammar/cg.ebnf
// ("Effects"). A syntax error inside an effect construct is C0000 and the
// walk resumes after the next ';' (or at the enclosing '}').
#include "effects/reader.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "effects/states.h"

namespace cgvk::effects {

namespace {

// Storage qualifiers: left out of a parameter's type as the JSON gives it.
constexpr std::string_view kQualifiers[] = {"uniform", "static", "const", "extern", "volatile", "shared", "varying"};

// Types only effects have: programs never see their parameters.
constexpr std::string_view kEffectTypes[] = {"texture", "texture1D", "texture2D", "texture3D", "textureCUBE",
                                             "textureRECT", "string"};

// Program parameters (`vertexshader Torus[6] = { compile ..., ... };`) and the
// domain their compile statements compile for.
struct ProgramType {
  std::string_view name;
  Domain domain;
};
constexpr ProgramType kProgramTypes[] = {
    {"vertexshader", Domain::Vertex},     {"vertexprogram", Domain::Vertex},   {"pixelshader", Domain::Fragment},
    {"fragmentprogram", Domain::Fragment}, {"geometryshader", Domain::Geometry}, {"geometryprogram", Domain::Geometry}};

const ProgramType* programType(std::string_view w) {
  for (const ProgramType& p : kProgramTypes)
    if (p.name == w) return &p;
  return nullptr;
}

template <size_t N>
bool oneOf(std::string_view word, const std::string_view (&list)[N]) {
  return std::find(std::begin(list), std::end(list), word) != std::end(list);
}

bool isTechnique(std::string_view w) { return w == "technique" || w == "technique10" || w == "technique11"; }

// A string literal's text without its quotes, with C's simple escapes.
std::string stringText(std::string_view lit) {
  std::string s;
  for (size_t i = 1; i + 1 < lit.size(); ++i) {
    char c = lit[i];
    if (c == '\\' && i + 2 < lit.size()) {
      char n = lit[++i];
      s += n == 'n' ? '\n' : n == 't' ? '\t' : n;
    } else {
      s += c;
    }
  }
  return s;
}

}  // namespace

// ---------------------------------------------------------------- tokens

const Token& Reader::peek(size_t k) const { return t_[std::min(i_ + k, t_.size() - 1)]; }

const Token& Reader::advance() {
  const Token& t = peek();
  if (i_ + 1 < t_.size()) ++i_;
  return t;
}

bool Reader::accept(std::string_view text) {
  if (!is(text)) return false;
  advance();
  return true;
}

const Token& Reader::expect(std::string_view text, const char* what) {
  if (!is(text)) syntaxError(what);
  return advance();
}

const Token& Reader::identifier(const char* what) {
  if (peek().kind != Tok::Identifier) syntaxError(what);
  return advance();
}

void Reader::syntaxError(const char* expected) {
  if (quiet_) throw SyntaxError{};
  const Token& t = peek();
  std::string got = t.kind == Tok::Eof ? "end of file" : "'" + std::string(t.text) + "'";
  diags_.report(DiagId::SyntaxError, t.where(), "syntax error: expected " + std::string(expected) + ", found " + got,
                static_cast<uint32_t>(std::max<size_t>(1, t.text.size())));
  throw SyntaxError{};
}

Place Reader::place(const Token& t) const {
  SourceLocation l = sm_.resolve(t.where());
  return {l.file, l.line};
}

void Reader::keep(size_t from, size_t to) {
  for (size_t k = from; k < to && k + 1 < t_.size(); ++k) kept.push_back(t_[k]);
}

size_t Reader::skipBalanced(size_t from) const {
  int depth = 0;
  for (size_t k = from; k + 1 < t_.size(); ++k) {
    std::string_view w = t_[k].text;
    if (t_[k].kind == Tok::StringLiteral) continue;
    if (w == "(" || w == "[" || w == "{") ++depth;
    if (w == ")" || w == "]" || w == "}") {
      if (--depth <= 0) return k + 1;
    }
  }
  return t_.size() - 1;
}

void Reader::recover() {
  int depth = 0;
  while (!atEnd()) {
    if (is("{")) ++depth;
    if (is("}")) {
      if (depth == 0) return;
      --depth;
    }
    if (is(";") && depth == 0) {
      advance();
      return;
    }
    advance();
  }
}

// ---------------------------------------------------------------- the file

// effect_file = { technique | effect_declaration | ";" } ;
void Reader::effectFile() {
  while (!atEnd()) {
    size_t before = i_;
    try {
      if (peek().kind == Tok::Identifier && isTechnique(peek().text)) technique();
      else if (is(";")) keep(i_, i_ + 1), advance();
      else declaration();
    } catch (const SyntaxError&) {
      recover();
      if (is("}")) advance();
    }
    if (i_ == before) advance();  // never loop on a token nothing takes
  }
  kept.push_back(t_.back());
  checkPrograms();
}

// technique = ("technique" | "technique10" | "technique11") [ identifier ] [ annotations ]
//             "{" { pass } "}" ;
void Reader::technique() {
  Technique tech;
  tech.place = place(advance());
  Loc at = peek().where();
  if (peek().kind == Tok::Identifier) tech.name = std::string(advance().text);
  for (const Technique& other : out_.effect.techniques)
    if (!tech.name.empty() && other.name == tech.name)
      diags_.report(DiagId::DuplicateEffectName, at, "a second technique called '" + tech.name + "'");
  if (is("<")) tech.annotations = annotations();
  expect("{", "'{' to open the technique");
  out_.effect.techniques.push_back(std::move(tech));
  while (!is("}") && !atEnd()) {
    try {
      if (!is("pass")) syntaxError("'pass' or '}'");
      size_t number = out_.effect.techniques.back().passes.size();
      Loc at = peek(1).where();
      Pass p = pass(number);
      Technique& owner = out_.effect.techniques.back();
      for (const Pass& other : owner.passes)
        if (!p.name.empty() && other.name == p.name)
          diags_.report(DiagId::DuplicateEffectName, at, "technique '" + owner.name + "' has two passes called '" +
                                                             p.name + "'");
      owner.passes.push_back(std::move(p));
    } catch (const SyntaxError&) {
      recover();
      if (is("}") && !is("}", 1) && !atEnd()) advance();  // the pass's brace; the technique's follows
    }
  }
  expect("}", "'}' to close the technique");
}

// pass = "pass" [ identifier ] [ annotations ] "{" { state_assignment } "}" ;
Pass Reader::pass(size_t number) {
  Pass p;
  p.place = place(advance());
  (void)number;
  if (peek().kind == Tok::Identifier) p.name = std::string(advance().text);
  if (is("<")) p.annotations = annotations();
  expect("{", "'{' to open the pass");
  while (!is("}") && !atEnd()) {
    try {
      stateAssignment(p.states, false);
    } catch (const SyntaxError&) {
      recover();
    }
  }
  expect("}", "'}' to close the pass");
  return p;
}

// state_assignment = identifier [ "[" effect_expr "]" ] "=" ( compile_statement | effect_expr ) ";" ;
void Reader::stateAssignment(std::vector<StateAssignment>& into, bool samplerState) {
  StateAssignment s;
  const Token& name = identifier("a state name");
  s.state = std::string(name.text);
  s.place = place(name);
  if (accept("[")) {
    s.index = expression();
    expect("]", "']' after the state's index");
  }
  expect("=", "'=' after the state's name");
  const StateInfo* info = findState(s.state, samplerState);
  if (is("compile")) {
    Domain d = info && info->kind == StateInfo::Kind::Program ? info->domain : Domain::Vertex;
    size_t from = i_;
    s.program = compileStatement(d);
    s.expression = node(Expr::Kind::Name, t_[from], from);
    s.expression.text = "compile";
    finish(s.expression, from);
  } else {
    s.expression = expression();
  }
  expect(";", "';' after the state assignment");
  checkState(s, name, samplerState);
  into.push_back(std::move(s));
}

// compile_statement = "compile" identifier { string_literal } identifier "(" [ effect_expr { "," effect_expr } ] ")" ;
int Reader::compileStatement(Domain domain) {
  CompileStatement c;
  c.place = place(advance());
  c.domain = domain;
  c.profile = std::string(identifier("a profile after 'compile'").text);
  while (peek().kind == Tok::StringLiteral) c.options += stringText(advance().text);
  const Token& entry = identifier("the entry function's name");
  c.entry = std::string(entry.text);
  expect("(", "'(' after the entry's name");
  if (!is(")")) {
    do c.arguments.push_back(expression());
    while (accept(","));
  }
  expect(")", "')' after the compile statement's arguments");
  out_.effect.programs.push_back(std::move(c));
  programLocs_.push_back(entry.where());
  return static_cast<int>(out_.effect.programs.size() - 1);
}

// annotations = "<" { type_name identifier "=" effect_expr ";" } ">" ;
std::vector<Annotation> Reader::annotations() {
  std::vector<Annotation> list;
  expect("<", "'<'");
  bool outer = inAnnotation_;
  inAnnotation_ = true;
  while (!is(">") && !atEnd()) {
    Annotation a;
    const Token& type = identifier("an annotation's type");
    a.type = std::string(type.text);
    a.place = place(type);
    a.name = std::string(identifier("an annotation's name").text);
    expect("=", "'=' after the annotation's name");
    Expr e = expression();
    expect(";", "';' after the annotation");
    Evaluation v = evaluate(e, nullptr, [&](std::string_view n) -> const Value* {
      const Parameter* p = out_.effect.parameter(n);
      return p ? &p->value : nullptr;
    });
    if (!v.error.empty()) diags_.report(DiagId::UnknownStateValue, type.where(), "annotation '" + a.name + "': " + v.error);
    a.value = std::move(v.value);
    list.push_back(std::move(a));
  }
  inAnnotation_ = outer;
  expect(">", "'>' to close the annotations");
  return list;
}

// ---------------------------------------------------------------- declarations

// effect_declaration = { qualifier } type_spec identifier ( function_rest | effect_variables )
//                    | ( "struct" | "interface" | "typedef" ) ... ";" ;   (kept whole for the program)
// The words before the name are the type and its qualifiers, whatever they
// are (uniform, precise, TRIANGLE_ADJ LINE_OUT, gp5tcp PATCH_16): the name
// is the identifier a '(' follows (a function) or the last before '[', ':',
// '=', ',', ';' or an annotation's '<'.
void Reader::declaration() {
  size_t start = i_;
  size_t k = i_;
  while (true) {
    const Token& w = t_[k];
    if (w.kind != Tok::Identifier) {
      i_ = k;
      syntaxError("a declaration");
    }
    if (w.text == "struct" || w.text == "interface" || w.text == "typedef") break;
    std::string_view next = t_[k + 1].kind == Tok::StringLiteral ? "" : t_[k + 1].text;
    if (next == "(") {
      i_ = k;
      return function(start, k);
    }
    if (t_[k + 1].kind == Tok::Identifier) {
      ++k;
      continue;
    }
    if (next == "<") {  // vector<float, 4> v (a template) or v <annotations>
      size_t m = k + 1;
      for (int depth = 0; m + 1 < t_.size(); ++m) {
        if (t_[m].text == "<") ++depth;
        if (t_[m].text == ">" && --depth == 0) break;
      }
      if (m + 2 < t_.size() && t_[m + 1].kind == Tok::Identifier) {
        k = m + 1;
        continue;
      }
    }
    if (next == "{") break;  // a named uniform block: uniform Material { ... };
    i_ = k;
    return variables(start, k);
  }
  // Kept whole: to the ';' after the body (or the declaration's end).
  while (k + 1 < t_.size() && t_[k].text != ";") k = t_[k].text == "{" ? skipBalanced(k) : k + 1;
  i_ = std::min(k + 1, t_.size() - 1);
  keep(start, i_);
}

// function_rest = "(" parameters ")" [ ":" semantic ] ( block | ";" ) ;
void Reader::function(size_t start, size_t name) {
  Function f;
  f.name = std::string(t_[name].text);
  for (size_t k = start; k < name; ++k) f.head += (k > start ? " " : "") + std::string(t_[k].text);
  size_t close = skipBalanced(name + 1);
  // Parameters: split at the commas outside brackets.
  size_t from = name + 2;
  int depth = 0;
  for (size_t k = from; k < close; ++k) {
    std::string_view w = t_[k].text;
    if (w == "(" || w == "[" || w == "<") ++depth;
    if (w == ")" || w == "]" || w == ">") --depth;
    if ((w == "," && depth == 0) || (k + 1 == close)) {
      Function::Param p;
      size_t nameAt = k;
      for (size_t j = from; j < k; ++j) {
        p.text += (j > from ? " " : "") + std::string(t_[j].text);
        p.uniform |= t_[j].text == "uniform";
        std::string_view n = t_[j].text;
        if (t_[j].kind == Tok::Identifier && nameAt == k && (j + 1 == k || t_[j + 1].text == ":" ||
                                                             t_[j + 1].text == "[" || t_[j + 1].text == "="))
          nameAt = j, p.name = std::string(n);
      }
      if (!p.text.empty() && p.text != "void") f.params.push_back(std::move(p));
      from = k + 1;
    }
  }
  size_t k = close;
  while (k + 1 < t_.size() && t_[k].text != "{" && t_[k].text != ";") {
    f.semantic += (f.semantic.empty() ? "" : " ") + std::string(t_[k].text);
    ++k;
  }
  size_t end = t_[k].text == "{" ? skipBalanced(k) : k + 1;
  keep(start, end);
  i_ = std::min(end, t_.size() - 1);
  out_.functions.push_back(std::move(f));
}

// effect_variables = effect_declarator { "," effect_declarator } ";" ;
// effect_declarator = identifier { "[" [ effect_expr ] "]" } [ ":" identifier ] [ annotations ]
//                     [ "=" ( "sampler_state" sampler_state | initializer ) ] ;
void Reader::variables(size_t start, size_t name) {
  std::string type;
  bool uniform = true, effectOnly = false;
  const ProgramType* program = nullptr;
  for (size_t k = start; k < name; ++k) {
    std::string_view w = t_[k].text;
    uniform &= w != "static" && w != "const";
    if (!program) program = programType(w);
    effectOnly |= oneOf(w, kEffectTypes) || program;
    if (!oneOf(w, kQualifiers)) type += std::string(w) + (t_[k].kind == Tok::Identifier && k + 1 < name && t_[k + 1].kind == Tok::Identifier ? " " : "");
  }
  if (!effectOnly) keep(start, name);
  while (true) {
    Parameter p;
    const Token& name = identifier("a variable's name");
    p.name = std::string(name.text);
    p.place = place(name);
    p.type = type;
    p.isUniform = uniform;
    p.effectOnly = effectOnly;
    size_t keepFrom = i_ - 1;
    while (is("[")) {
      size_t close = skipBalanced(i_);
      for (size_t k = i_; k < close; ++k) p.type += std::string(t_[k].text);
      i_ = close;
    }
    if (is(":")) {  // TEXCOORD0, register(c0), ARB's state.matrix.mvp: to the annotations or the end
      advance();
      while (!atEnd() && !is("<") && !is("=") && !is(",") && !is(";")) {
        if (is("(") || is("[")) {
          size_t close = skipBalanced(i_);
          for (size_t k = i_; k < close; ++k) p.semantic += t_[k].text;
          i_ = close;
        } else {
          p.semantic += advance().text;
        }
      }
    }
    if (!effectOnly) keep(keepFrom, i_);
    if (is("<")) p.annotations = annotations();
    if (accept("=")) {
      if (program) {
        programInitializer(p, program->domain);
      } else if (is("sampler_state")) {
        advance();
        samplerState(p);
      } else {
        size_t from = i_;
        // The initializer is the program's; read as an effect expression where it is one.
        int depth = 0;
        size_t k = i_;
        for (; k + 1 < t_.size(); ++k) {
          std::string_view w = t_[k].text;
          if (t_[k].kind == Tok::StringLiteral) continue;
          if (w == "(" || w == "[" || w == "{") ++depth;
          if (w == ")" || w == "]" || w == "}") --depth;
          if (depth == 0 && (w == "," || w == ";")) break;
        }
        // Not an effect expression (a cast, say): the program reads it; no error of ours.
        quiet_ = true;
        try {
          Expr e = expression();
          if (i_ == k) p.initializer = std::move(e);
        } catch (const SyntaxError&) {
        }
        quiet_ = false;
        i_ = k;
        if (!effectOnly) {
          kept.push_back(t_[from - 1]);
          keep(from, k);
        }
      }
    }
    if (uniform) {
      defaultValue(p);
      out_.effect.parameters.push_back(std::move(p));
    }
    if (accept(",")) {
      if (!effectOnly) kept.push_back(t_[i_ - 1]);
      continue;
    }
    const Token& semi = expect(";", "';' after the declaration");
    if (!effectOnly) kept.push_back(semi);
    break;
  }
}

// program_initializer = compile_statement | "{" compile_statement { "," compile_statement } [ "," ] "}" ;
void Reader::programInitializer(Parameter& p, Domain domain) {
  if (!accept("{")) {
    p.programs.push_back(compileStatement(domain));
    return;
  }
  while (!is("}")) {
    if (!is("compile")) syntaxError("a compile statement");
    p.programs.push_back(compileStatement(domain));
    if (!accept(",")) break;
  }
  expect("}", "'}' to close the programs");
}

// sampler_state = "{" { state_assignment } "}" ;
void Reader::samplerState(Parameter& p) {
  expect("{", "'{' after sampler_state");
  while (!is("}") && !atEnd()) {
    try {
      stateAssignment(p.samplerStates, true);
    } catch (const SyntaxError&) {
      recover();
    }
  }
  expect("}", "'}' to close the sampler_state");
}

}  // namespace cgvk::effects
