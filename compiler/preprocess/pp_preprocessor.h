// The preprocessor proper (not a public header): the stack of open files, the
// directives read from them, and the conditional groups they skip. It is the
// token source of the main macro expander: next() yields a file's tokens with
// the directives carried out and the skipped groups left out.
#pragma once

#include <set>
#include <tuple>

#include "preprocess/pp_internal.h"
#include "preprocess/preprocess.h"
#include "lex/lexer.h"

namespace cgvk::pp {

class Preprocessor final : public TokenSource {
 public:
  Preprocessor(SourceManager& sm, const PreprocessOptions& options, DiagList& diags)
      : st_(sm, diags), options_(options) {}

  PreprocessResult run(uint32_t mainFile);

  PTok next() override;
  bool nextIsLParen() override;

 private:
  // A lexer diagnostic, held back until the preprocessor knows whether its
  // place is in a skipped group (C99 6.10.1p6: skipped groups are only
  // scanned for directives, so a stray ' or @ there is no error).
  struct LexDiag {
    DiagId id;
    uint32_t offset;
    uint32_t length;
    std::string message;
    bool reported = false;
  };
  // A file, lexed once however often it is included.
  struct SourceFile {
    uint32_t id = 0;
    std::vector<Token> toks;
    std::vector<LexDiag> lexDiags;  // by offset
    bool once = false;              // #pragma once seen
    std::string_view guard;         // the include guard, when the whole file is one
    ~SourceFile() { keepTokenBuffer(std::move(toks)); }
  };
  // The include guard pattern: the file is `#ifndef X` ... `#endif` and nothing else.
  enum class GuardScan { Start, Inside, After, None };
  struct OpenFile {
    SourceFile* src = nullptr;
    size_t pos = 0;
    size_t condBase = 0;      // conditionals below this index belong to includers
    uint64_t generation = 0;  // State::generation when the file was entered
    Loc includedAt;           // the #include that opened it
    size_t diagPos = 0;
    GuardScan guardScan = GuardScan::Start;
    std::string_view guardName;
    size_t guardCond = 0;
  };
  struct Cond {
    Loc loc;
    std::string_view directive;  // "#if", "#ifdef" or "#ifndef"
    bool taken = false;          // some group of this #if has been kept
    bool sawElse = false;
  };
  // One directive's tokens: [begin, end) after the directive's name.
  struct Line {
    const Token* hash;
    const Token* name;  // nullptr for the null directive
    const Token* begin;
    const Token* end;
  };

  // Files (preprocess.cpp).
  std::unique_ptr<SourceFile> lexFile(uint32_t id);
  bool passesThrough(const SourceFile& f) const;
  void enterFile(SourceFile* f, Loc includedAt);
  void endOfFile();
  void flushLexDiags(uint32_t upTo, bool skipped);
  std::string predefines();
  void include(const Line& line);
  std::optional<std::string> findInclude(const std::string& name, bool angled, uint32_t includer) const;
  void enterInclude(const std::string& path, Loc at);
  void pragmaOperator(Expander& expander, const PTok& use);

  // Directives and conditionals (pp_directives.cpp).
  Line readLine();
  void directive();
  void conditional(std::string_view kind, const Line& line);
  void elseGroup(std::string_view kind, const Line& line);
  void skipGroups();
  bool evaluate(const Line& line);
  void pushCond(Loc loc, std::string_view directive, bool taken);
  void popCond();
  void lineDirective(const Line& line);
  void pragma(const Line& line);
  void undef(const Line& line);
  void extraTokens(const Token* begin, const Token* end, std::string_view directive);
  PTokens expandLine(const Token* begin, const Token* end, bool ifExpr, bool* failed);

  OpenFile& top() { return open_.back(); }
  const Token& current() { return top().src->toks[top().pos]; }

  State st_;
  const PreprocessOptions& options_;
  PreprocessResult result_;
  std::unordered_map<std::string, std::unique_ptr<SourceFile>> byPath_;  // key: canonical path
  std::unique_ptr<SourceFile> mainOwned_;  // the main file until the first #include files it in byPath_
  uint32_t mainFile_ = 0;
  std::vector<std::unique_ptr<SourceFile>> unnamed_;  // the built-in and command-line text
  std::vector<OpenFile> open_;
  std::vector<Cond> conds_;
  std::set<std::tuple<uint32_t, uint32_t, uint32_t, std::string>> lineDirectives_;
  size_t includes_ = 0;
};

}  // namespace cgvk::pp
