// Macro replacement (C99 6.10.3): argument collection, substitution with # and
// ##, and rescanning with the "painted blue" rule of 6.10.3.4p2.
//
// Instead of Prosser's hide sets, a macro is disabled while its replacement is
// being rescanned, as GCC and Clang do: any token naming a disabled macro is
// painted and never replaced again. Arguments are replaced completely before
// substitution, as if they were the rest of the file (6.10.3.1p1).
#include "preprocess/pp_internal.h"

namespace cgvk::pp {

Expander::~Expander() {
  // An expander left early (a limit) must not leave macros disabled.
  while (!stack_.empty()) popContext();
}

PTok Expander::eofToken() const {
  PTok t;
  t.tok.kind = Tok::Eof;
  return t;
}

Macro* Expander::paint(PTok& t) const {
  if (!t.tok.is(Tok::Identifier) || t.noExpand) return nullptr;
  Macro* m = st_.find(t.tok.text);
  if (m && m->disabled) t.noExpand = true;
  return m;
}

void Expander::popContext() {
  stack_.back().macro->disabled = false;
  stack_.pop_back();
  --st_.depth;
}

// The next token before replacement; `macro` gets the macro it names.
PTok Expander::rawNext(Macro** macro) {
  Macro* m = nullptr;
  PTok t = eofToken();
  if (!st_.fatal) {
    while (!stack_.empty() && stack_.back().pos == stack_.back().toks.size()) popContext();
    t = stack_.empty() ? base_.next() : stack_.back().toks[stack_.back().pos++];
    m = paint(t);
  }
  if (macro) *macro = m;
  return t;
}

bool Expander::peekLParen() {
  for (auto c = stack_.rbegin(); c != stack_.rend(); ++c)
    if (c->pos < c->toks.size()) return c->toks[c->pos].tok.is(Tok::LParen);
  return base_.nextIsLParen();
}

PTok Expander::next() {
  for (;;) {
    Macro* m = nullptr;
    PTok t = rawNext(&m);
    if (t.tok.is(Tok::Identifier) && !t.noExpand) {
      if (ifExpr_ && t.tok.text == "defined") {
        t = definedOperator(t);
      } else if (m) {
        if (m->builtin != Builtin::None) {
          t = builtinToken(*m, t);
        } else if (!m->functionLike || peekLParen()) {
          // A function-like macro's name without '(' is an ordinary identifier (6.10.3p10).
          expand(*m, t);
          continue;
        }
      }
    }
    if (pendingSpace_) t.tok.leadingSpace = true;
    if (pendingLineStart_) t.tok.atLineStart = true;
    pendingSpace_ = pendingLineStart_ = false;
    return t;
  }
}

PTok Expander::definedOperator(const PTok& use) {
  // C99 6.10.1p1: `defined identifier` or `defined ( identifier )`; the name
  // is not replaced, so it is read raw.
  PTok name = rawNext();
  bool paren = name.tok.is(Tok::LParen);
  if (paren) name = rawNext();
  bool ok = name.tok.is(Tok::Identifier);
  if (!ok) {
    st_.diags.report(DiagId::PreprocessorError, use.tok.where(), "'defined' needs a macro name");
  } else if (paren && !rawNext().tok.is(Tok::RParen)) {
    st_.diags.report(DiagId::PreprocessorError, name.tok.where(), "expected ')' after the name in 'defined('");
    ok = false;
  }
  if (!ok) failed_ = true;
  bool value = ok && st_.find(name.tok.text) != nullptr;
  PTok r;
  r.tok = madeToken(use.tok, Tok::IntLiteral, value ? "1" : "0");
  return r;
}

PTok Expander::builtinToken(const Macro& m, const PTok& use) {
  // C99 6.10.8: the presumed line and file of the use; through macros that
  // is the outermost macro use, the place diagnostics point at, even for an
  // argument that spans lines.
  Loc where = outerUse_.valid() ? outerUse_ : use.tok.where();
  SourceLocation at = st_.sm.resolve(where);
  bool line = m.builtin == Builtin::Line;
  std::optional<std::string_view> text = st_.make(line ? std::to_string(at.line) : quote(at.file), where);
  PTok r = use;
  r.tok = madeToken(use.tok, line ? Tok::IntLiteral : Tok::StringLiteral, text.value_or(line ? "0" : "\"\""));
  r.tok.expansion = where;
  return r;
}

bool Expander::collectArgs(Macro& m, const PTok& use, std::vector<PTokens>& args) {
  rawNext();  // the '(' that peekLParen saw
  size_t named = m.params.size() - (m.variadic ? 1 : 0);
  args.assign(1, {});
  int depth = 0;
  for (;;) {
    PTok t = rawNext();
    if (t.tok.is(Tok::Eof)) {
      if (!st_.fatal)
        st_.diags.report(DiagId::MacroArgs, use.tok.where(),
                         "unterminated argument list invoking macro '" + std::string(m.name) + "'");
      return false;
    }
    if (t.tok.is(Tok::LParen)) {
      ++depth;
    } else if (t.tok.is(Tok::RParen)) {
      if (depth == 0) break;
      --depth;
    } else if (t.tok.is(Tok::Comma) && depth == 0 && !(m.variadic && args.size() > named)) {
      // Commas inside parentheses, and those among the variable arguments, separate nothing (6.10.3p11-12).
      args.emplace_back();
      continue;
    }
    if (++st_.expandedTokens > kMaxExpandedTokens) {
      st_.limit(use.tok.where(), "macro expansion produced more than " + std::to_string(kMaxExpandedTokens) + " tokens");
      return false;
    }
    // A new line inside an argument is white space (6.10.3p10).
    if (t.tok.atLineStart) {
      t.tok.atLineStart = false;
      t.tok.leadingSpace = true;
    }
    args.back().push_back(t);
  }
  // `f()` gives one empty argument, which a macro without parameters takes as none.
  if (m.params.empty() && args.size() == 1 && args[0].empty()) args.clear();
  // An absent variable argument is empty, as C2x and every compiler allow.
  if (m.variadic && args.size() == named) args.emplace_back();
  if (args.size() != m.params.size()) {
    size_t want = named;
    auto plural = [](size_t n) { return std::to_string(n) + (n == 1 ? " argument" : " arguments"); };
    std::string message = "macro '" + std::string(m.name) + "' expects " + (m.variadic ? "at least " : "") +
                          plural(want) + " but " + std::to_string(args.size()) +
                          (args.size() == 1 ? " was given" : " were given");
    size_t d = st_.diags.report(DiagId::MacroArgs, use.tok.where(), message);
    st_.diags.note(d, m.defined, "macro '" + std::string(m.name) + "' is defined here");
    return false;
  }
  return true;
}

PTokens Expander::preExpand(const PTokens& arg, Loc where) {
  bool anyName = false;
  for (const PTok& t : arg) anyName |= t.tok.is(Tok::Identifier) && !t.noExpand;
  if (!anyName) return arg;
  // Counted with the open expansions: expand() checks the limit before each level.
  ++st_.depth;
  ListSource src(arg, where);
  Expander sub(st_, src, ifExpr_, outerUse_.valid() ? outerUse_ : where);
  PTokens out;
  for (PTok t = sub.next(); !t.tok.is(Tok::Eof); t = sub.next()) out.push_back(t);
  failed_ |= sub.failed();
  --st_.depth;
  return out;
}

PTok Expander::stringize(const PTokens& arg, const Token& hash, Loc where) {
  // C99 6.10.3.2p2: spellings joined by single spaces where there was white
  // space, with " and \ escaped inside string literals.
  std::string text = "\"";
  for (size_t i = 0; i < arg.size(); ++i) {
    const Token& t = arg[i].tok;
    if (i > 0 && (t.leadingSpace || t.atLineStart)) text += ' ';
    if (t.is(Tok::StringLiteral)) {
      std::string q = quote(t.text);
      text.append(q, 1, q.size() - 2);
    } else {
      text += t.text;
    }
  }
  text += '"';
  PTok r;
  r.tok = madeToken(hash, Tok::StringLiteral, st_.make(std::move(text), where).value_or("\"\""));
  return r;
}

void Expander::paste(PTokens& out, const PTokens& right, Loc where) {
  // C99 6.10.3.3: the left operand is the last token so far, the right one the
  // first of `right`; a placemarker on either side leaves the other as it is.
  if (right.empty()) return;
  PTok& left = out.back();
  if (left.placemarker || right.front().placemarker) {
    if (left.placemarker) left = right.front();
  } else {
    std::string text = std::string(left.tok.text) + std::string(right.front().tok.text);
    if (st_.madeBytes + text.size() > kMaxMadeTextBytes) {
      st_.make(std::move(text), where);  // reports the limit
      return;
    }
    Relexed relexed = lexOneToken(text);
    if (relexed.error) st_.diags.report(*relexed.error, where, relexed.message);
    if (!relexed.kind) {
      st_.diags.report(DiagId::PreprocessorError, where,
                       "pasting '" + std::string(left.tok.text) + "' and '" + std::string(right.front().tok.text) +
                           "' does not give a valid token");
      out.push_back(right.front());  // both stay, as GCC keeps them
    } else {
      std::optional<std::string_view> spelled = st_.make(std::move(text), where);
      if (!spelled) return;
      left.tok = madeToken(left.tok, *relexed.kind, *spelled);
      left.noExpand = false;  // a new token: it may name a macro (6.10.3.3p3)
    }
  }
  out.insert(out.end(), right.begin() + 1, right.end());
}

PTokens Expander::substitute(const Macro& m, const std::vector<PTokens>& args, const PTok& use) {
  Loc where = use.tok.where();
  std::vector<std::optional<PTokens>> expanded(args.size());
  const std::vector<Token>& body = m.body;
  size_t n = body.size();
  PTokens out;
  PTokens one(1);            // a piece of one token, without an allocation each time
  bool pasteBefore = false;  // the previous piece is the left operand of ##
  for (size_t i = 0; i < n && !st_.fatal;) {
    const PTokens* piece = &one;
    const Token& b = body[i];
    bool fromParam = false;
    if (m.functionLike && b.is(Tok::Hash) && i + 1 < n && m.paramOf[i + 1] >= 0) {
      one[0] = stringize(args[m.paramOf[i + 1]], b, where);
      i += 2;
    } else if (m.paramOf[i] >= 0) {
      // An operand of # or ## is the argument as written; otherwise the
      // argument with its macros replaced (6.10.3.1p1).
      int p = m.paramOf[i];
      if (pasteBefore || (i + 1 < n && body[i + 1].is(Tok::HashHash))) {
        piece = &args[p];
      } else {
        if (!expanded[p]) expanded[p] = preExpand(args[p], where);
        piece = &*expanded[p];
      }
      fromParam = true;
      i += 1;
    } else {
      one[0] = PTok{b};
      i += 1;
    }
    bool pasteAfter = i < n && body[i].is(Tok::HashHash);
    if (piece->empty() && (pasteBefore || pasteAfter)) {
      one[0] = PTok{};
      one[0].placemarker = true;
      piece = &one;
    }
    size_t first = out.size();
    if (pasteBefore) {
      paste(out, *piece, where);
    } else {
      out.insert(out.end(), piece->begin(), piece->end());
      // An argument takes the white space before its parameter.
      if (fromParam && first < out.size()) out[first].tok.leadingSpace = b.leadingSpace;
    }
    pasteBefore = pasteAfter;
    if (pasteAfter) ++i;
  }
  std::erase_if(out, [](const PTok& t) { return t.placemarker; });
  return out;
}

void Expander::expand(Macro& m, const PTok& use) {
  Loc where = use.tok.where();
  if (st_.depth >= kMaxMacroDepth) {
    st_.limit(where, "macro expansions nested more than " + std::to_string(kMaxMacroDepth) + " deep");
    return;
  }
  std::vector<PTokens> args;
  if (m.functionLike && !collectArgs(m, use, args)) return;
  PTokens out = substitute(m, args, use);
  if (st_.fatal) return;
  for (PTok& t : out) {
    t.tok.expansion = where;
    t.tok.atLineStart = false;
  }
  if (out.empty()) {
    pendingSpace_ |= use.tok.leadingSpace;
    pendingLineStart_ |= use.tok.atLineStart;
    return;
  }
  out.front().tok.leadingSpace = use.tok.leadingSpace;
  out.front().tok.atLineStart = use.tok.atLineStart;
  st_.expandedTokens += out.size();
  if (st_.expandedTokens > kMaxExpandedTokens) {
    st_.limit(where, "macro expansion produced more than " + std::to_string(kMaxExpandedTokens) + " tokens");
    return;
  }
  ++st_.depth;
  m.disabled = true;
  stack_.push_back(Context{&m, std::move(out)});
}

}  // namespace cgvk::pp
