// The preprocessor's entry point, its files and #include (C99 6.10.2).
//
// The main file's tokens pass through Preprocessor::next (directives carried
// out, skipped groups left out) and then the macro expander; the result is the
// program's tokens. Included files push onto a stack of open files and pop at
// their end, where their unterminated conditionals are reported.
#include "preprocess/preprocess.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "preprocess/pp_preprocessor.h"
#include "lex/lexer.h"

namespace cgvk {

namespace fs = std::filesystem;

namespace pp {

namespace {

// The macros every program sees. `__cgvk__` tells a program it is compiled by
// cgvk; the Cg toolkit's own version macros are left out on purpose, since a
// program testing them expects cgc's profiles and extensions.
constexpr const char* kBuiltinText = "#define __cgvk__ 1\n";

bool isIdentifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace

PreprocessResult Preprocessor::run(uint32_t mainFile) {
  // __LINE__ and __FILE__ change with their place, so they are macros of their own kind (C99 6.10.8).
  for (auto [name, kind] : {std::pair{"__LINE__", Builtin::Line}, std::pair{"__FILE__", Builtin::File}}) {
    Macro m;
    m.name = name;
    m.builtin = kind;
    st_.storage.push_back(m);
    st_.enter(&st_.storage.back());
  }

  // The built-in definitions, then those of the command line, each a little
  // file of directives read before the main file (every line is a directive,
  // so no token comes out of them).
  std::string commandLine = predefines();
  for (auto [name, text] : {std::pair{"<built-in>", std::string(kBuiltinText)}, std::pair{"<command line>", commandLine}}) {
    if (text.empty()) continue;
    unnamed_.push_back(lexFile(st_.sm.add(name, text)));
    enterFile(unnamed_.back().get(), {});
    while (!next().tok.is(Tok::Eof)) {
    }
    endOfFile();
  }

  // The main file is known by its path too, so that it can include itself
  // under #pragma once or a guard; its path is resolved at the first
  // #include (canonical paths cost system calls a small program never needs).
  mainOwned_ = lexFile(mainFile);
  mainFile_ = mainFile;
  SourceFile* main = mainOwned_.get();
  enterFile(main, {});

  // Most shaders use no directive and no macro: such a main file's tokens
  // are the program's as they are, handed over instead of passed one by one
  // through the expander into a second vector.
  if (passesThrough(*main)) {
    if (main->toks.capacity() <= kKeptTokens) {
      result_.tokens = std::move(main->toks);
    } else {
      // Past what a thread keeps: copied whole into a vector of exactly
      // its size, the block the long way would fill (see passesThrough).
      result_.tokens = tokenBuffer(main->toks.size());
      result_.tokens.insert(result_.tokens.end(), main->toks.begin(), main->toks.end());
    }
    endOfFile();
    result_.arena = st_.arena;
    return std::move(result_);
  }

  Expander expander(st_, *this);
  Token eof = main->toks.back();
  // About the main file's tokens: a vector grown by doubling copies and
  // faults in each bigger block, the bulk of a large program's preprocessing.
  result_.tokens = tokenBuffer(std::min(main->toks.size(), kMaxOutputTokens) + 1);
  for (;;) {
    PTok t = expander.next();
    if (st_.fatal) break;
    if (t.tok.is(Tok::Eof)) {
      bool last = open_.size() == 1;
      endOfFile();
      if (last) break;
      continue;
    }
    if (t.tok.is(Tok::Identifier) && t.tok.text == "_Pragma" && !t.noExpand) {
      pragmaOperator(expander, t);
      continue;
    }
    if (result_.tokens.size() >= kMaxOutputTokens) {
      st_.limit(t.tok.where(), "the preprocessed program has more than " + std::to_string(kMaxOutputTokens) + " tokens");
      break;
    }
    result_.tokens.push_back(t.tok);
  }
  result_.tokens.push_back(eof);
  result_.arena = st_.arena;
  return std::move(result_);
}

void Preprocessor::pragmaOperator(Expander& expander, const PTok& use) {
  // C99 6.10.9: _Pragma ( string-literal ) is the #pragma its destringized
  // literal spells. Seen in the output, so it works from macro expansions too.
  PTok open = expander.next();
  PTok str = open.tok.is(Tok::LParen) ? expander.next() : open;
  PTok close = str.tok.is(Tok::StringLiteral) ? expander.next() : str;
  if (!open.tok.is(Tok::LParen) || !str.tok.is(Tok::StringLiteral) || !close.tok.is(Tok::RParen) ||
      str.tok.text.size() < 2) {
    st_.diags.report(DiagId::PreprocessorError, use.tok.where(), "_Pragma takes a parenthesized string literal");
    // Drop the rest of a parenthesized operand too.
    for (PTok t = close; open.tok.is(Tok::LParen) && !t.tok.is(Tok::RParen) && !t.tok.is(Tok::Eof);) t = expander.next();
    return;
  }
  std::string text;
  std::string_view s = str.tok.text.substr(1, str.tok.text.size() - 2);
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size() && (s[i + 1] == '"' || s[i + 1] == '\\')) ++i;
    text += s[i];
  }
  SourceManager scratch;
  DiagList held(scratch);
  std::vector<Token> toks = lex(scratch, scratch.add("<_Pragma>", text), held);
  Pragma p;
  p.loc = use.tok.where();
  for (const Token& t : toks) {
    if (t.is(Tok::Eof)) break;
    std::optional<std::string_view> spelled = st_.make(std::string(t.text), p.loc);
    if (!spelled) return;
    Token k = madeToken(str.tok, t.kind, *spelled);
    k.leadingSpace = t.leadingSpace;
    k.atLineStart = false;
    p.tokens.push_back(k);
  }
  if (p.tokens.size() == 1 && p.tokens[0].text == "once") {
    top().src->once = true;
    return;
  }
  result_.pragmas.push_back(std::move(p));
}

std::unique_ptr<Preprocessor::SourceFile> Preprocessor::lexFile(uint32_t id) {
  auto f = std::make_unique<SourceFile>();
  f->id = id;
  DiagList held(st_.sm);
  f->toks = lex(st_.sm, id, held);

  if (held.all().empty()) return f;
  // Diagnostics carry line and column; turn them back into offsets.
  std::string_view text = st_.sm.text(id);
  std::vector<uint32_t> lineStarts{0};
  for (uint32_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') lineStarts.push_back(i + 1);
  size_t count = 0;
  const DiagInfo* table = diagTable(&count);
  for (const Diagnostic& d : held.all()) {
    DiagId diag = DiagId::InternalError;
    for (size_t k = 0; k < count; ++k)
      if (d.code == table[k].code) diag = static_cast<DiagId>(k);
    uint32_t line = std::clamp<uint32_t>(d.location.line, 1, static_cast<uint32_t>(lineStarts.size()));
    uint32_t offset = lineStarts[line - 1] + (d.location.column > 0 ? d.location.column - 1 : 0);
    f->lexDiags.push_back({diag, offset, d.length, d.message});
  }
  std::stable_sort(f->lexDiags.begin(), f->lexDiags.end(),
                   [](const LexDiag& a, const LexDiag& b) { return a.offset < b.offset; });
  return f;
}

// What the main loop would copy unchanged: no directive, no name of a macro
// (nor _Pragma), no lexer diagnostic to place, no more tokens than the
// output may hold. A file past what a thread keeps (kKeptTokens) is copied
// into a vector of exactly its size, as the main loop's would be: handing
// over the lexer's, a third larger than most files fill, made a
// 116,666-line program's lowering fault 7,000 pages in again on every
// compile (glibc keeps freed memory mapped or not by the sizes of the
// blocks freed before it; docs/performance.md).
bool Preprocessor::passesThrough(const SourceFile& f) const {
  if (st_.fatal || st_.diags.full() || !f.lexDiags.empty() || f.toks.size() > kMaxOutputTokens) return false;
  for (const Token& t : f.toks) {
    if (t.is(Tok::Hash) && t.atLineStart) return false;
    if (t.is(Tok::Identifier) && (st_.find(t.text) || t.text == "_Pragma")) return false;
  }
  return true;
}

void Preprocessor::enterFile(SourceFile* f, Loc includedAt) {
  OpenFile o;
  o.src = f;
  o.condBase = conds_.size();
  o.generation = st_.generation;
  o.includedAt = includedAt;
  open_.push_back(o);
}

void Preprocessor::endOfFile() {
  OpenFile& f = top();
  flushLexDiags(UINT32_MAX, false);
  // C99 6.10p1: an if-section ends in the file it begins in.
  for (size_t i = conds_.size(); i > f.condBase; --i)
    st_.diags.report(DiagId::UnterminatedIf, conds_[i - 1].loc, std::string(conds_[i - 1].directive) + " without #endif");
  conds_.resize(f.condBase);
  if (f.guardScan == GuardScan::After) f.src->guard = f.guardName;
  open_.pop_back();
}

void Preprocessor::flushLexDiags(uint32_t upTo, bool skipped) {
  OpenFile& f = top();
  std::vector<LexDiag>& held = f.src->lexDiags;
  while (f.diagPos < held.size() && held[f.diagPos].offset < upTo) {
    LexDiag& d = held[f.diagPos++];
    // Comments are gone before groups are skipped (C99 5.1.1.2 phase 3), so
    // an unterminated one is an error even there.
    if (d.reported || (skipped && d.id != DiagId::UnterminatedComment)) continue;
    d.reported = true;
    st_.diags.report(d.id, Loc{f.src->id, d.offset}, d.message, d.length);
  }
}

PTok Preprocessor::next() {
  for (;;) {
    if (st_.diags.full()) st_.fatal = true;  // past 100 errors nothing more is said: stop
    const Token& t = current();
    if (st_.fatal) {
      PTok end;
      end.tok.loc = Loc{top().src->id, static_cast<uint32_t>(st_.sm.text(top().src->id).size())};
      return end;
    }
    if (t.is(Tok::Eof)) return PTok{t};
    if (t.is(Tok::Hash) && t.atLineStart) {
      directive();
      continue;
    }
    ++top().pos;
    flushLexDiags(t.loc.offset + static_cast<uint32_t>(t.text.size()), false);
    if (top().guardScan != GuardScan::Inside) top().guardScan = GuardScan::None;
    return PTok{t};
  }
}

bool Preprocessor::nextIsLParen() {
  // A directive line between a function-like macro's name and '(' ends the
  // macro use; so does the end of a file (an invocation stays in its file).
  return current().is(Tok::LParen);
}

std::string Preprocessor::predefines() {
  std::string text;
  for (const Define& d : options_.defines) {
    std::string name = oneLine(d.name);
    std::string_view bare = std::string_view(name).substr(0, name.find('('));
    if (!isIdentifier(bare) || (d.undefine && bare.size() != name.size())) {
      st_.diags.report(DiagId::PreprocessorError, {}, "'" + name + "' is not a valid macro name for -D or -U");
      continue;
    }
    // A space ends the value so a trailing backslash cannot join the next line.
    text += d.undefine ? "#undef " + name + "\n" : "#define " + name + " " + oneLine(d.value) + " \n";
  }
  return text;
}

void Preprocessor::include(const Line& line) {
  const Token* t = line.begin;
  std::string name;
  bool angled = false;
  bool extra = false;
  Loc at = t < line.end ? t->loc : line.name->loc;
  if (t < line.end && t->is(Tok::StringLiteral)) {
    // A header name keeps its backslashes: no escapes (C99 6.4.7).
    if (t->text.size() >= 2 && t->text.back() == '"') name = std::string(t->text.substr(1, t->text.size() - 2));
    extra = t + 1 < line.end;
  } else if (t < line.end && t->is(Tok::Less)) {
    // <file>: the characters up to '>', as written.
    const Token* close = t + 1;
    while (close < line.end && close->text.front() != '>') ++close;
    if (close == line.end) {
      st_.diags.report(DiagId::PreprocessorError, t->loc, "missing '>' after the #include file name");
      return;
    }
    std::string_view text = st_.sm.text(t->loc.file);
    name = std::string(text.substr(t->loc.offset + 1, close->loc.offset - t->loc.offset - 1));
    angled = true;
    extra = close + 1 < line.end;
  } else {
    // C99 6.10.2p4: otherwise the line is macro-replaced and must then match one of the forms.
    PTokens toks = expandLine(line.begin, line.end, false, nullptr);
    size_t i = 0;
    if (!toks.empty() && toks[0].tok.is(Tok::StringLiteral) && toks[0].tok.text.size() >= 2) {
      name = std::string(toks[0].tok.text.substr(1, toks[0].tok.text.size() - 2));
      i = 1;
    } else if (!toks.empty() && toks[0].tok.is(Tok::Less)) {
      for (i = 1; i < toks.size() && !toks[i].tok.is(Tok::Greater); ++i)
        name += std::string(i > 1 && toks[i].tok.leadingSpace ? " " : "") + std::string(toks[i].tok.text);
      if (i == toks.size()) {
        st_.diags.report(DiagId::PreprocessorError, at, "missing '>' after the #include file name");
        return;
      }
      angled = true;
      ++i;
    } else {
      st_.diags.report(DiagId::PreprocessorError, at, "#include expects \"file\" or <file>");
      return;
    }
    extra = i < toks.size();
  }
  if (extra)
    st_.diags.report(DiagId::ExtraTokens, line.hash->loc, "extra tokens after the file name of #include are ignored");
  if (name.empty()) {
    st_.diags.report(DiagId::PreprocessorError, at, "empty file name in #include");
    return;
  }
  std::optional<std::string> path = findInclude(name, angled, top().src->id);
  if (!path) {
    st_.diags.report(DiagId::IncludeNotFound, at, "include file '" + name + "' not found");
    return;
  }
  enterInclude(*path, at);
}

std::optional<std::string> Preprocessor::findInclude(const std::string& name, bool angled, uint32_t includer) const {
  // Only regular files: a folder or /dev/zero named by #include is not found
  // rather than read forever.
  auto usable = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  };
  fs::path p(name);
  if (p.is_absolute()) return usable(p) ? std::optional(p.lexically_normal().string()) : std::nullopt;
  fs::path here = fs::path(st_.sm.name(includer)).parent_path();
  // "file": the including file's folder, then the -I folders. <file>: the -I
  // folders, then the including file's folder too, for compatibility: Cg
  // programs written for cgc include their own headers both ways.
  std::vector<fs::path> dirs;
  if (!angled) dirs.push_back(here);
  for (const std::string& d : options_.includeDirs) dirs.emplace_back(d);
  if (angled) dirs.push_back(here);
  for (const fs::path& d : dirs) {
    fs::path candidate = d.empty() ? p : d / p;
    if (usable(candidate)) return candidate.lexically_normal().string();
  }
  return std::nullopt;
}

// The key of byPath_: the canonical path where the file exists.
static std::string canonicalKey(const std::string& path) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(path, ec);
  return ec ? path : canonical.string();
}

void Preprocessor::enterInclude(const std::string& path, Loc at) {
  if (mainOwned_) byPath_[canonicalKey(st_.sm.name(mainFile_))] = std::move(mainOwned_);
  std::string key = canonicalKey(path);
  SourceFile* f = nullptr;
  if (auto it = byPath_.find(key); it != byPath_.end()) {
    f = it->second.get();
    // #pragma once, or an include guard that is defined: nothing to read.
    if (f->once || (!f->guard.empty() && st_.find(f->guard))) return;
  }
  // Entered again at the same macro state as its innermost open copy, a file
  // would repeat what it did then: for ever. Any #define or #undef in between
  // (an include guard) may end the recursion, which the depth limit bounds.
  for (size_t k = open_.size(); f && k-- > 0;) {
    if (open_[k].src != f) continue;
    if (open_[k].generation != st_.generation) break;
    size_t d = st_.diags.report(DiagId::LimitExceeded, at, "#include cycle: '" + path + "' includes itself");
    for (size_t j = k + 1; j < open_.size(); ++j)
      st_.diags.note(d, open_[j].includedAt, "'" + st_.sm.name(open_[j].src->id) + "' is included here");
    return;
  }
  if (open_.size() > kMaxIncludeDepth) {
    st_.diags.report(DiagId::LimitExceeded, at, "#include nested more than " + std::to_string(kMaxIncludeDepth) + " deep");
    return;
  }
  if (++includes_ > kMaxIncludeCount) {
    st_.limit(at, "more than " + std::to_string(kMaxIncludeCount) + " files entered by #include");
    return;
  }
  if (!f) {
    std::optional<uint32_t> id = st_.sm.load(path);
    if (!id) {
      st_.diags.report(DiagId::IncludeNotFound, at, "include file '" + path + "' cannot be read");
      return;
    }
    std::unique_ptr<SourceFile> owned = lexFile(*id);
    f = owned.get();
    byPath_[key] = std::move(owned);
    result_.includedFiles.push_back(path);
  }
  enterFile(f, at);
}

}  // namespace pp

PreprocessResult preprocess(SourceManager& sm, uint32_t mainFile, const PreprocessOptions& options, DiagList& diags) {
  return pp::Preprocessor(sm, options, diags).run(mainFile);
}

}  // namespace cgvk
