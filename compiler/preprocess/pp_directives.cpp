// Preprocessing directives (C99 6.10): conditional inclusion (6.10.1), #define
// and #undef (6.10.3), #line (6.10.4), #error (6.10.5), #pragma (6.10.6) and
// the null directive (6.10.7). #include is in preprocess.cpp.
#include "preprocess/pp_preprocessor.h"

namespace cgvk::pp {

namespace {

std::string spell(const Token* begin, const Token* end) {
  std::string text;
  for (const Token* t = begin; t < end; ++t) {
    if (t > begin && t->leadingSpace) text += ' ';
    text += t->text;
  }
  return text;
}

// The offset of the first byte of the line after a directive whose last
// token is `last`: past its comments and line splices.
uint32_t lineAfter(std::string_view text, const Token& last) {
  size_t i = last.loc.offset + last.text.size();
  while (i < text.size()) {
    if (text.compare(i, 2, "/*") == 0) {
      size_t e = text.find("*/", i + 2);
      if (e == std::string_view::npos) break;
      i = e + 2;
    } else if (text.compare(i, 2, "//") == 0) {
      i = std::min(text.find('\n', i), text.size());
    } else if (text[i] == '\\' && text.compare(i + 1, 1, "\n") == 0) {
      i += 2;
    } else if (text[i] == '\\' && text.compare(i + 1, 2, "\r\n") == 0) {
      i += 3;
    } else if (text[i] == '\n') {
      return static_cast<uint32_t>(i + 1);
    } else {
      ++i;
    }
  }
  return static_cast<uint32_t>(text.size());
}

// The name an include guard tests: `#ifndef X`, `#if !defined X`, `#if !defined(X)`.
std::string_view guardName(std::string_view kind, const Token* b, const Token* e) {
  if (kind == "ifndef") return e - b == 1 && b->is(Tok::Identifier) ? b->text : std::string_view();
  if (kind != "if" || e - b < 3 || !b[0].is(Tok::Bang) || b[1].text != "defined") return {};
  if (e - b == 3 && b[2].is(Tok::Identifier)) return b[2].text;
  if (e - b == 5 && b[2].is(Tok::LParen) && b[3].is(Tok::Identifier) && b[4].is(Tok::RParen)) return b[3].text;
  return {};
}

}  // namespace

Preprocessor::Line Preprocessor::readLine() {
  // A directive is the rest of its line (C99 6.10p2): the lexer marks the
  // first token of each line, and a line splice or comment does not end it.
  const std::vector<Token>& toks = top().src->toks;
  size_t i = top().pos;
  Line line{&toks[i], nullptr, nullptr, nullptr};
  size_t start = ++i;
  while (!toks[i].is(Tok::Eof) && !toks[i].atLineStart) ++i;
  if (start < i) line.name = &toks[start];
  line.begin = line.name ? line.name + 1 : &toks[i];
  line.end = &toks[i];
  top().pos = i;
  return line;
}

void Preprocessor::directive() {
  Line line = readLine();
  const Token& last = line.end[-1];
  flushLexDiags(last.loc.offset + static_cast<uint32_t>(last.text.size()), false);
  bool guardStart = top().guardScan == GuardScan::Start;
  if (top().guardScan != GuardScan::Inside) top().guardScan = GuardScan::None;
  if (!line.name) return;  // the null directive (6.10.7)
  if (line.name->is(Tok::IntLiteral)) {
    // `# 12 "file"`: GCC's line marker, as in a file GCC preprocessed; same as #line.
    lineDirective(Line{line.hash, line.name, line.name, line.end});
    return;
  }
  std::string_view name = line.name->text;
  if (!line.name->is(Tok::Identifier)) {
    st_.diags.report(DiagId::UnknownDirective, line.name->loc, "invalid preprocessor directive '#" + std::string(name) + "'");
  } else if (name == "define") {
    defineMacro(st_, line.begin, line.end, line.hash->loc);
  } else if (name == "undef") {
    undef(line);
  } else if (name == "include") {
    include(line);
  } else if (name == "if" || name == "ifdef" || name == "ifndef") {
    if (guardStart) {
      std::string_view guard = guardName(name, line.begin, line.end);
      if (!guard.empty()) {
        top().guardScan = GuardScan::Inside;
        top().guardName = guard;
        top().guardCond = conds_.size();
      }
    }
    conditional(name, line);
  } else if (name == "elif" || name == "else") {
    elseGroup(name, line);
  } else if (name == "endif") {
    if (conds_.size() == top().condBase) {
      st_.diags.report(DiagId::PreprocessorError, line.name->loc, "#endif without #if");
      return;
    }
    extraTokens(line.begin, line.end, "#endif");
    popCond();
  } else if (name == "line") {
    lineDirective(line);
  } else if (name == "error") {
    std::string text = spell(line.begin, line.end);
    st_.diags.report(DiagId::ErrorDirective, line.hash->loc, text.empty() ? "#error" : "#error " + text);
  } else if (name == "pragma") {
    pragma(line);
  } else {
    st_.diags.report(DiagId::UnknownDirective, line.name->loc, "unknown preprocessor directive '#" + std::string(name) + "'");
  }
}

void Preprocessor::conditional(std::string_view kind, const Line& line) {
  if (conds_.size() >= kMaxConditionalDepth) {
    st_.limit(line.hash->loc, "#if nested more than " + std::to_string(kMaxConditionalDepth) + " deep");
    return;
  }
  bool value = false;
  std::string_view directive = kind == "if" ? "#if" : kind == "ifdef" ? "#ifdef" : "#ifndef";
  if (kind == "if") {
    value = evaluate(line);
  } else if (line.begin == line.end || !line.begin->is(Tok::Identifier)) {
    st_.diags.report(DiagId::PreprocessorError, line.begin < line.end ? line.begin->loc : line.name->loc,
                     std::string(directive) + " needs a macro name");
  } else {
    value = (st_.find(line.begin->text) != nullptr) == (kind == "ifdef");
    extraTokens(line.begin + 1, line.end, directive);
  }
  pushCond(line.hash->loc, directive, value);
  if (!value) skipGroups();
}

void Preprocessor::elseGroup(std::string_view kind, const Line& line) {
  // Reached from a group that was kept, so every later group of this #if is
  // skipped, and #elif's expression is not even evaluated (6.10.1p6).
  if (conds_.size() == top().condBase) {
    st_.diags.report(DiagId::PreprocessorError, line.name->loc, "#" + std::string(kind) + " without #if");
    return;
  }
  Cond& c = conds_.back();
  if (c.sawElse)
    st_.diags.report(DiagId::PreprocessorError, line.name->loc, "#" + std::string(kind) + " after #else");
  if (kind == "else") {
    c.sawElse = true;
    extraTokens(line.begin, line.end, "#else");
  }
  if (top().guardScan == GuardScan::Inside && top().guardCond + 1 == conds_.size()) top().guardScan = GuardScan::None;
  skipGroups();
}

void Preprocessor::skipGroups() {
  // Only directives are looked at in a skipped group, and only the
  // conditional ones are acted on (6.10.1p6); nested #ifs are counted so the
  // right #else, #elif or #endif ends the skip.
  const std::vector<Token>& toks = top().src->toks;
  size_t depth = 0;
  for (;;) {
    size_t& pos = top().pos;
    while (!toks[pos].is(Tok::Eof) && !(toks[pos].is(Tok::Hash) && toks[pos].atLineStart)) ++pos;
    flushLexDiags(toks[pos].loc.offset, true);
    if (toks[pos].is(Tok::Eof)) return;  // endOfFile reports the #if
    Line line = readLine();
    if (!line.name || !line.name->is(Tok::Identifier)) continue;
    std::string_view name = line.name->text;
    if (name == "if" || name == "ifdef" || name == "ifndef") {
      if (conds_.size() + ++depth > kMaxConditionalDepth) {
        st_.limit(line.hash->loc, "#if nested more than " + std::to_string(kMaxConditionalDepth) + " deep");
        return;
      }
    } else if (name == "endif") {
      if (depth > 0) {
        --depth;
        continue;
      }
      extraTokens(line.begin, line.end, "#endif");
      popCond();
      return;
    } else if (depth == 0 && (name == "else" || name == "elif")) {
      Cond& c = conds_.back();
      if (top().guardScan == GuardScan::Inside && top().guardCond + 1 == conds_.size()) top().guardScan = GuardScan::None;
      if (c.sawElse) {
        st_.diags.report(DiagId::PreprocessorError, line.name->loc, "#" + std::string(name) + " after #else");
        continue;
      }
      if (name == "else") {
        c.sawElse = true;
        extraTokens(line.begin, line.end, "#else");
        if (!c.taken) {
          c.taken = true;
          return;
        }
      } else if (!c.taken) {
        const Token& last = line.end[-1];
        flushLexDiags(last.loc.offset + static_cast<uint32_t>(last.text.size()), false);
        if (evaluate(line)) {
          c.taken = true;
          return;
        }
      }
    }
  }
}

bool Preprocessor::evaluate(const Line& line) {
  bool failed = false;
  PTokens toks = expandLine(line.begin, line.end, true, &failed);
  if (failed || st_.fatal) return false;
  // After an error the group is skipped, as GCC and Clang do.
  return evaluateCondition(toks, line.hash->loc, st_.diags).value_or(false);
}

void Preprocessor::pushCond(Loc loc, std::string_view directive, bool taken) {
  conds_.push_back(Cond{loc, directive, taken, false});
}

void Preprocessor::popCond() {
  if (top().guardScan == GuardScan::Inside && top().guardCond + 1 == conds_.size()) top().guardScan = GuardScan::After;
  conds_.pop_back();
}

void Preprocessor::lineDirective(const Line& line) {
  // C99 6.10.4p5: the line is macro-replaced first (GCC's markers are not).
  bool marker = line.begin == line.name;
  PTokens toks;
  if (marker) {
    for (const Token* t = line.begin; t < line.end; ++t) toks.push_back(PTok{*t});
  } else {
    toks = expandLine(line.begin, line.end, false, nullptr);
  }
  Loc at = toks.empty() ? line.name->loc : toks[0].tok.where();
  std::string_view digits = toks.empty() ? std::string_view() : toks[0].tok.text;
  uint64_t number = 0;
  bool ok = !digits.empty() && toks[0].tok.is(Tok::IntLiteral);
  for (char c : digits) {
    ok &= c >= '0' && c <= '9';  // a digit sequence, decimal even with a leading 0 (6.10.4p3)
    number = std::min<uint64_t>(number * 10 + static_cast<uint64_t>(c - '0'), uint64_t{1} << 32);
  }
  if (!ok) {
    st_.diags.report(DiagId::PreprocessorError, at, "#line needs a line number");
    return;
  }
  if (number == 0 || number > 2147483647) {
    st_.diags.report(DiagId::PreprocessorError, at, "#line number must be between 1 and 2147483647");
    return;
  }
  std::string name;
  if (toks.size() > 1) {
    std::string_view s = toks[1].tok.text;
    if (!toks[1].tok.is(Tok::StringLiteral) || s.size() < 2 || s.back() != '"') {
      st_.diags.report(DiagId::PreprocessorError, toks[1].tok.where(), "#line expects a file name in a string literal");
      return;
    }
    for (size_t i = 1; i + 1 < s.size(); ++i) {
      if (s[i] == '\\' && i + 2 < s.size()) ++i;
      name += s[i];
    }
    // GCC's markers end with flags (1 3 ...); #line has nothing more (6.10.4p4).
    if (toks.size() > 2 && !marker)
      st_.diags.report(DiagId::ExtraTokens, toks[2].tok.where(), "extra tokens after #line are ignored");
  }
  const Token& last = line.end[-1];
  uint32_t file = top().src->id;
  uint32_t offset = lineAfter(st_.sm.text(file), last);
  // Without a name the presumed file name stays what an earlier #line made it.
  if (name.empty()) {
    std::string presumed = st_.sm.resolve(line.hash->loc).file;
    if (presumed != st_.sm.name(file)) name = presumed;
  }
  // A file included again meets its #line again: enter each one once, since
  // SourceManager honours the last one entered.
  if (lineDirectives_.emplace(file, offset, static_cast<uint32_t>(number), name).second)
    st_.sm.addLineDirective(file, offset, static_cast<uint32_t>(number), name);
}

void Preprocessor::pragma(const Line& line) {
  // C99 6.10.6: pragmas are not macro-replaced. `once` is ours; the others
  // (`#pragma parameter` ...) are for later phases, which warn about unknown ones.
  if (line.begin < line.end && line.begin->is(Tok::Identifier) && line.begin->text == "once") {
    top().src->once = true;
    extraTokens(line.begin + 1, line.end, "#pragma once");
    return;
  }
  Pragma p;
  p.loc = line.hash->loc;
  p.tokens.assign(line.begin, line.end);
  result_.pragmas.push_back(std::move(p));
}

void Preprocessor::undef(const Line& line) {
  if (line.begin == line.end || !line.begin->is(Tok::Identifier)) {
    st_.diags.report(DiagId::PreprocessorError, line.begin < line.end ? line.begin->loc : line.name->loc,
                     "#undef needs a macro name");
    return;
  }
  std::string_view name = line.begin->text;
  Macro* m = st_.find(name);
  // C99 6.10.8p4: neither `defined` nor a predefined macro can be undefined.
  if (name == "defined" || (m && m->builtin != Builtin::None)) {
    st_.diags.report(DiagId::PreprocessorError, line.begin->loc, "cannot undefine '" + std::string(name) + "'");
    return;
  }
  extraTokens(line.begin + 1, line.end, "#undef");
  if (m) {
    st_.macros.erase(name);
    ++st_.generation;
  }
}

void Preprocessor::extraTokens(const Token* begin, const Token* end, std::string_view directive) {
  if (begin < end)
    st_.diags.report(DiagId::ExtraTokens, begin->loc, "extra tokens after " + std::string(directive) + " are ignored");
}

PTokens Preprocessor::expandLine(const Token* begin, const Token* end, bool ifExpr, bool* failed) {
  SpanSource src(begin, end, begin < end ? end[-1].loc : Loc{});
  Expander expander(st_, src, ifExpr);
  PTokens out;
  out.reserve(static_cast<size_t>(end - begin));
  for (PTok t = expander.next(); !t.tok.is(Tok::Eof); t = expander.next()) out.push_back(t);
  if (failed) *failed = expander.failed();
  return out;
}

}  // namespace cgvk::pp
