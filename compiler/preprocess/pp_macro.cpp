// #define (C99 6.10.3): parsing a definition, checking its constraints, and
// comparing a redefinition with the macro it replaces.
#include <algorithm>

#include "preprocess/pp_internal.h"
#include "lex/lexer.h"

namespace cgvk::pp {

std::optional<std::string_view> State::make(std::string text, Loc where) {
  madeBytes += text.size();
  if (madeBytes > kMaxMadeTextBytes) {
    limit(where, "the preprocessor made more than " + std::to_string(kMaxMadeTextBytes >> 20) +
                     " MiB of text with # and ##");
    return std::nullopt;
  }
  arena->push_back(std::move(text));
  return std::string_view(arena->back());
}

void State::limit(Loc where, std::string message) {
  if (!fatal) diags.report(DiagId::LimitExceeded, where, std::move(message));
  fatal = true;
}

Token madeToken(const Token& like, Tok kind, std::string_view text) {
  Token t = like;
  t.kind = kind;
  t.text = text;
  return t;
}

Relexed lexOneToken(std::string_view text) {
  // The lexer is the one authority on what a token is; a scratch source
  // manager keeps the attempt out of the program's files and diagnostics.
  SourceManager scratch;
  uint32_t id = scratch.add("<paste>", std::string(text));
  DiagList held(scratch);
  std::vector<Token> toks = lex(scratch, id, held);
  Relexed r;
  if (toks.size() != 2 || toks[0].text.size() != text.size()) return r;
  r.kind = toks[0].kind;
  // One token the lexer still complains about (an identifier over its length limit).
  if (!held.all().empty()) {
    size_t count = 0;
    const DiagInfo* table = diagTable(&count);
    for (size_t k = 0; k < count; ++k)
      if (held.all()[0].code == table[k].code) r.error = static_cast<DiagId>(k);
    r.message = held.all()[0].message;
    if (!r.error) r.kind.reset();
  }
  return r;
}

std::string quote(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  out += '"';
  return out;
}

namespace {

// `...` is three '.' tokens to the lexer; only three adjacent ones spell it.
bool isEllipsis(const Token* t, const Token* end) {
  if (end - t < 3) return false;
  for (int i = 0; i < 3; ++i)
    if (!t[i].is(Tok::Dot) || t[i].loc.file != t[0].loc.file || t[i].loc.offset != t[0].loc.offset + i) return false;
  return true;
}

// C99 6.10.3p1-2: the same kind, parameters and replacement list, with white
// space between the same tokens (leading and trailing white space aside).
bool sameDefinition(const Macro& a, const Macro& b) {
  if (a.functionLike != b.functionLike || a.variadic != b.variadic || a.params != b.params ||
      a.body.size() != b.body.size())
    return false;
  for (size_t i = 0; i < a.body.size(); ++i) {
    if (a.body[i].text != b.body[i].text) return false;
    if (i > 0 && a.body[i].leadingSpace != b.body[i].leadingSpace) return false;
  }
  return true;
}

void error(State& st, Loc where, std::string message) {
  st.diags.report(DiagId::PreprocessorError, where, std::move(message));
}

// Parses `( params )` after a function-like macro's name; `t` is just past
// the '('. Returns the token after ')' or nullptr after an error.
const Token* parseParams(State& st, Macro& m, const Token* t, const Token* end, Loc directive) {
  if (t < end && t->is(Tok::RParen)) return t + 1;
  for (;;) {
    if (isEllipsis(t, end)) {
      m.variadic = true;
      m.params.push_back("__VA_ARGS__");
      t += 3;
      if (t < end && t->is(Tok::RParen)) return t + 1;
      error(st, t < end ? t->loc : directive, "expected ')' after '...' in a macro parameter list");
      return nullptr;
    }
    if (t >= end || !t->is(Tok::Identifier)) {
      error(st, t < end ? t->loc : directive, "expected a parameter name in a macro parameter list");
      return nullptr;
    }
    if (t->text == "__VA_ARGS__") {
      error(st, t->loc, "'__VA_ARGS__' cannot be a macro parameter name");
      return nullptr;
    }
    if (std::find(m.params.begin(), m.params.end(), t->text) != m.params.end()) {
      error(st, t->loc, "duplicate macro parameter '" + std::string(t->text) + "'");
      return nullptr;
    }
    m.params.push_back(t->text);
    ++t;
    if (t < end && t->is(Tok::RParen)) return t + 1;
    if (t < end && t->is(Tok::Comma)) {
      ++t;
      continue;
    }
    error(st, t < end ? t->loc : directive, "expected ',' or ')' in a macro parameter list");
    return nullptr;
  }
}

// The constraints on a replacement list: C99 6.10.3p5 (__VA_ARGS__),
// 6.10.3.2p1 (# names a parameter), 6.10.3.3p1 (## not at either end).
bool checkBody(State& st, Macro& m) {
  size_t n = m.body.size();
  m.paramOf.assign(n, -1);
  for (size_t i = 0; i < n; ++i) {
    const Token& t = m.body[i];
    if (!t.is(Tok::Identifier)) continue;
    auto p = std::find(m.params.begin(), m.params.end(), t.text);
    if (p != m.params.end()) {
      m.paramOf[i] = static_cast<int>(p - m.params.begin());
    } else if (t.text == "__VA_ARGS__") {
      error(st, t.loc, "'__VA_ARGS__' can only appear in the body of a variadic macro");
      return false;
    }
  }
  if (n > 0 && (m.body.front().is(Tok::HashHash) || m.body.back().is(Tok::HashHash))) {
    error(st, m.body.front().is(Tok::HashHash) ? m.body.front().loc : m.body.back().loc,
          "'##' cannot appear at either end of a macro body");
    return false;
  }
  if (m.functionLike) {
    for (size_t i = 0; i < n; ++i) {
      if (m.body[i].is(Tok::Hash) && (i + 1 >= n || m.paramOf[i + 1] < 0)) {
        error(st, m.body[i].loc, "'#' is not followed by a macro parameter");
        return false;
      }
    }
  }
  return true;
}

}  // namespace

void defineMacro(State& st, const Token* t, const Token* end, Loc directive) {
  if (t >= end) {
    error(st, directive, "#define needs a macro name");
    return;
  }
  if (!t->is(Tok::Identifier)) {
    error(st, t->loc, "macro name must be an identifier");
    return;
  }
  // C99 6.10.8p4: `defined` and the predefined macros cannot be (re)defined.
  if (t->text == "defined") {
    error(st, t->loc, "'defined' cannot be used as a macro name");
    return;
  }
  Macro* old = st.find(t->text);
  if (old && old->builtin != Builtin::None) {
    error(st, t->loc, "cannot redefine the built-in macro '" + std::string(t->text) + "'");
    return;
  }
  Macro m;
  m.name = t->text;
  m.defined = t->loc;
  ++t;
  // A '(' touching the name makes a function-like macro (C99 6.10.3p10).
  if (t < end && t->is(Tok::LParen) && !t->leadingSpace) {
    m.functionLike = true;
    t = parseParams(st, m, t + 1, end, directive);
    if (!t) return;
  }
  m.body.assign(t, end);
  if (!m.body.empty()) m.body.front().leadingSpace = false;
  if (!checkBody(st, m)) return;

  if (old && !sameDefinition(*old, m)) {
    size_t d = st.diags.report(DiagId::MacroRedefined, m.defined,
                               "macro '" + std::string(m.name) + "' redefined differently");
    st.diags.note(d, old->defined, "the previous definition is here");
  }
  st.storage.push_back(std::move(m));
  st.enter(&st.storage.back());
  ++st.generation;
}

}  // namespace cgvk::pp
