// The preprocessor's parts, shared between its files (not a public header).
//
//   pp_macro.cpp      #define parsing, the macro table, text the preprocessor makes
//   pp_expand.cpp     macro replacement and rescanning (C99 6.10.3)
//   pp_expr.cpp       #if expressions (C99 6.10.1)
//   preprocess.cpp    the entry point, files and #include (C99 6.10.2)
//   pp_directives.cpp the other directives and conditional inclusion (C99 6.10)
//   pp_text.cpp       tokens back to text (cgc -E)
#pragma once

#include <bitset>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "diag/diag.h"
#include "lex/token.h"

namespace cgvk::pp {

// ---- Limits. Each ends the input that reaches it with C0108, never with a crash,
// a hang or memory exhaustion (issue 9). C99 5.2.4.1 sets the minimums we exceed.

// #include nesting (C99 requires 15). Deeper than real shader libraries go, shallow
// enough that a self-including file stops at once.
constexpr size_t kMaxIncludeDepth = 64;
// Files entered by #include in one run: a header included twice by each of 30
// nested unguarded headers would otherwise be entered 2^30 times.
constexpr size_t kMaxIncludeCount = 10000;
// Nesting of #if groups, active or skipped (C99 requires 63). Bounds the
// conditional stack that 10,000 nested #ifs would build.
constexpr size_t kMaxConditionalDepth = 1024;
// Macro expansions open at once plus argument pre-expansions nested in one
// another (f(f(f(...)))): bounds the C++ recursion of argument expansion, and
// the copies of nested arguments alive at once. Real programs nest a dozen.
constexpr size_t kMaxMacroDepth = 128;
// Tokens produced by macro replacement, or collected as macro arguments, in
// one run: `#define` doubling 40 times asks for 2^40 tokens; 1M tokens is far
// beyond any real program (Cg programs are a few thousand tokens).
constexpr size_t kMaxExpandedTokens = size_t{1} << 20;
// Bytes of text made by # and ## in one run: repeated pasting can double a
// token's length at each level of nesting.
constexpr size_t kMaxMadeTextBytes = size_t{8} << 20;
// Tokens in the preprocessor's output (a file included over and over, a huge
// file): 2M tokens are about 100 MiB, from some 10 MiB of dense source, and
// leave room for the parser's own hostile tests (200,000-deep expressions).
constexpr size_t kMaxOutputTokens = size_t{2} << 20;
// Nesting of parentheses and operators in one #if expression: the evaluator
// recurses once per level.
constexpr int kMaxExpressionDepth = 256;

// A token while macros are replaced: `noExpand` is the "painted blue" mark of
// C99 6.10.3.4p2, kept for good once a macro's own name is met in its
// replacement; `placemarker` stands for an empty argument next to ## (6.10.3.3p2).
struct PTok {
  Token tok;
  bool noExpand = false;
  bool placemarker = false;
};
using PTokens = std::vector<PTok>;

enum class Builtin : uint8_t { None, Line, File };

struct Macro {
  std::string_view name;  // points into a file's text, which outlives the run
  bool functionLike = false;
  bool variadic = false;  // the last parameter is __VA_ARGS__
  Builtin builtin = Builtin::None;
  std::vector<std::string_view> params;
  std::vector<Token> body;
  std::vector<int> paramOf;  // per body token: the parameter it names, or -1
  Loc defined;
  bool disabled = false;  // its replacement is being rescanned (C99 6.10.3.4p2)
};

// What every part of the preprocessor shares in one run.
struct State {
  State(SourceManager& s, DiagList& d) : sm(s), diags(d), arena(std::make_shared<std::deque<std::string>>()) {}

  SourceManager& sm;
  DiagList& diags;
  std::shared_ptr<std::deque<std::string>> arena;
  // Macros are never freed during a run (#undef only unlinks them), so a
  // replacement being rescanned can never lose its macro.
  std::deque<Macro> storage;
  std::unordered_map<std::string_view, Macro*> macros;
  uint64_t generation = 0;  // bumped by every #define and #undef (include cycles)
  size_t expandedTokens = 0;
  size_t madeBytes = 0;
  size_t depth = 0;  // open expansions plus nested argument pre-expansions
  bool fatal = false;  // a limit was reached: preprocessing stops

  // First characters of every name defined in this run (#undef leaves them):
  // most identifiers start with none of them and need no look-up.
  std::bitset<256> firstChars;

  Macro* find(std::string_view name) const {
    if (name.empty() || !firstChars[static_cast<unsigned char>(name[0])]) return nullptr;
    auto it = macros.find(name);
    return it == macros.end() ? nullptr : it->second;
  }
  // Makes `m` the definition of its name.
  void enter(Macro* m) {
    macros[m->name] = m;
    if (!m->name.empty()) firstChars.set(static_cast<unsigned char>(m->name[0]));
  }
  // Keeps text the preprocessor made (##, #, __LINE__); nullopt past the limit.
  std::optional<std::string_view> make(std::string text, Loc where);
  // Reports that a limit was reached and stops preprocessing.
  void limit(Loc where, std::string message);
};

// Parses the tokens after `#define` (C99 6.10.3) and enters the macro,
// warning about a different redefinition (C0105).
void defineMacro(State& st, const Token* begin, const Token* end, Loc directive);
// A token that spells `text`, made by the preprocessor at `like`'s place.
Token madeToken(const Token& like, Tok kind, std::string_view text);
// Re-lexes pasted text (C99 6.10.3.3p3): its kind when it is exactly one
// token, and the lexer's complaint about that token, if any (a limit).
struct Relexed {
  std::optional<Tok> kind;
  std::optional<DiagId> error;
  std::string message;
};
Relexed lexOneToken(std::string_view text);
// The spelling of a string literal with `text` inside: " and \ escaped.
std::string quote(std::string_view text);

// Where the macro expander reads from: a file (through the directives) or a
// list of tokens (an argument, a directive's line).
class TokenSource {
 public:
  virtual ~TokenSource() = default;
  virtual PTok next() = 0;          // Tok::Eof at the end, again and again
  virtual bool nextIsLParen() = 0;  // without consuming anything
};

// A directive's line, straight from its file's tokens.
class SpanSource final : public TokenSource {
 public:
  SpanSource(const Token* begin, const Token* end, Loc endLoc) : pos_(begin), end_(end) { eof_.tok.loc = endLoc; }
  PTok next() override { return pos_ < end_ ? PTok{*pos_++} : eof_; }
  bool nextIsLParen() override { return pos_ < end_ && pos_->is(Tok::LParen); }

 private:
  const Token* pos_;
  const Token* end_;
  PTok eof_;
};

class ListSource final : public TokenSource {
 public:
  ListSource(const PTokens& toks, Loc end) : toks_(toks) { eof_.tok.loc = end; }
  PTok next() override { return pos_ < toks_.size() ? toks_[pos_++] : eof_; }
  bool nextIsLParen() override { return pos_ < toks_.size() && toks_[pos_].tok.is(Tok::LParen); }

 private:
  const PTokens& toks_;
  size_t pos_ = 0;
  PTok eof_;
};

// Macro replacement over a token source: next() yields tokens with every macro
// replaced and rescanned (C99 6.10.3.4). Replacements being rescanned form a
// stack; a macro is disabled while its replacement is on it, and a context
// leaves the stack only once a token is needed from below it, so a macro's name
// at the very end of its own replacement is still painted.
class Expander {
 public:
  // `ifExpr`: evaluates `defined X` and `defined(X)` as #if wants (C99 6.10.1p1).
  // `outerUse`: for an argument's pre-expansion, the macro use it belongs to.
  Expander(State& st, TokenSource& base, bool ifExpr = false, Loc outerUse = {})
      : st_(st), base_(base), ifExpr_(ifExpr), outerUse_(outerUse) {}
  ~Expander();
  Expander(const Expander&) = delete;
  Expander& operator=(const Expander&) = delete;

  PTok next();
  // A `defined` without a name was seen (already reported).
  bool failed() const { return failed_; }

 private:
  struct Context {
    Macro* macro;
    PTokens toks;
    size_t pos = 0;
  };

  PTok rawNext(Macro** macro = nullptr);
  bool peekLParen();
  Macro* paint(PTok& t) const;
  void popContext();
  void expand(Macro& m, const PTok& use);
  bool collectArgs(Macro& m, const PTok& use, std::vector<PTokens>& args);
  PTokens substitute(const Macro& m, const std::vector<PTokens>& args, const PTok& use);
  PTokens preExpand(const PTokens& arg, Loc where);
  PTok stringize(const PTokens& arg, const Token& hash, Loc where);
  void paste(PTokens& out, const PTokens& right, Loc where);
  PTok builtinToken(const Macro& m, const PTok& use);
  PTok definedOperator(const PTok& use);
  PTok eofToken() const;

  State& st_;
  TokenSource& base_;
  bool ifExpr_;
  Loc outerUse_;
  bool failed_ = false;
  std::vector<Context> stack_;
  // An expansion to nothing passes its place's spacing on to the next token.
  bool pendingSpace_ = false;
  bool pendingLineStart_ = false;
};

// Evaluates the macro-replaced tokens of #if or #elif (C99 6.10.1, 6.6);
// nullopt after an error, which is reported. `where` is the directive.
std::optional<bool> evaluateCondition(const PTokens& toks, Loc where, DiagList& diags);

}  // namespace cgvk::pp
