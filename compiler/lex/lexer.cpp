#include "lex/lexer.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <iterator>

#include "source/source.h"
#include "lex/thread_kept.h"

namespace cgvk {

namespace {

struct Punct {
  const char* spelling;
  Tok kind;
  size_t length = 0;
};

// Every punctuator by its first character, longest first so that the first
// match is the longest.
struct PunctTable {
  std::vector<Punct> byFirst[128];

  PunctTable() {
    std::vector<Punct> all = {
#define TOKEN(id, desc)
#define PUNCT(id, spelling) {spelling, Tok::id},
#define KEYWORD(id, spelling)
#include "tokens.def"
#undef TOKEN
#undef PUNCT
#undef KEYWORD
    };
    for (Punct& p : all) p.length = std::strlen(p.spelling);
    std::stable_sort(all.begin(), all.end(), [](const Punct& a, const Punct& b) { return a.length > b.length; });
    for (const Punct& p : all) byFirst[static_cast<unsigned char>(p.spelling[0]) & 127].push_back(p);
  }

  const Punct* match(std::string_view src, size_t i) const {
    unsigned char c = static_cast<unsigned char>(src[i]);
    if (c >= 128) return nullptr;
    for (const Punct& p : byFirst[c])
      if (src.compare(i, p.length, p.spelling) == 0) return &p;
    return nullptr;
  }
};

// Character classes by byte, one load a character in the loops below.
enum CharClass : uint8_t { kLetter = 1, kDigit = 2, kBlank = 4 };  // kBlank: whitespace but newline

constexpr std::array<uint8_t, 256> kCharClasses = [] {
  std::array<uint8_t, 256> t{};
  for (int c = 'a'; c <= 'z'; ++c) t[c] = kLetter;
  for (int c = 'A'; c <= 'Z'; ++c) t[c] = kLetter;
  t['_'] = kLetter;
  for (int c = '0'; c <= '9'; ++c) t[c] = kDigit;
  for (char c : {' ', '\t', '\r', '\f', '\v'}) t[static_cast<unsigned char>(c)] = kBlank;
  return t;
}();

uint8_t charClass(char c) { return kCharClasses[static_cast<unsigned char>(c)]; }
bool isIdentStart(char c) { return charClass(c) & kLetter; }
bool isDigit(char c) { return charClass(c) & kDigit; }
bool isIdentChar(char c) { return charClass(c) & (kLetter | kDigit); }

}  // namespace

const char* tokenDescription(Tok kind) {
  switch (kind) {
#define TOKEN(id, desc) case Tok::id: return desc;
#define PUNCT(id, spelling) case Tok::id: return "'" spelling "'";
#define KEYWORD(id, spelling) case Tok::id: return "'" spelling "'";
#include "tokens.def"
#undef TOKEN
#undef PUNCT
#undef KEYWORD
  }
  return "token";
}

Tok keywordKind(std::string_view text) {
  // Keywords by first character: an identifier is compared with the two or
  // three that share its first letter, and with none when no keyword does.
  struct Table {
    std::vector<std::pair<std::string_view, Tok>> byFirst[128];
    Table() {
      const std::pair<std::string_view, Tok> all[] = {
#define TOKEN(id, desc)
#define PUNCT(id, spelling)
#define KEYWORD(id, spelling) {spelling, Tok::id},
#include "tokens.def"
#undef TOKEN
#undef PUNCT
#undef KEYWORD
      };
      for (const auto& k : all) byFirst[static_cast<unsigned char>(k.first[0]) & 127].push_back(k);
    }
  };
  static const Table table;
  unsigned char c = text.empty() ? 0 : static_cast<unsigned char>(text[0]);
  if (c >= 128) return Tok::Identifier;
  for (const auto& [spelling, kind] : table.byFirst[c])
    if (spelling == text) return kind;
  return Tok::Identifier;
}

// Longest identifier accepted (glslang's limit too). Names reach SPIR-V as
// OpName strings, whose instruction length is at most 65,535 words (SPIR-V
// 2.17 universal limits); a bound far below that keeps listings readable.
// Identifiers made by ## are lexed here as well, so this covers them.
constexpr size_t kMaxIdentifierLength = 1024;
// Most tokens one file may hold: 64 MiB of `;` would otherwise be 64 million
// tokens (some 2.5 GiB) before the preprocessor's output limit is reached.
// Above pp::kMaxOutputTokens, so that skipped #if groups still have room.
constexpr size_t kMaxFileTokens = size_t{4} << 20;

// A program's token vectors are its largest blocks of memory. Freed at the
// end of every compile, glibc maps and unmaps them (over its mmap
// threshold) or returns them with the top of its heap, and on the virtual
// machines we measured each of their pages then costs microseconds to fault
// in again on the next compile, more than lexing the tokens in it. A thread
// keeps two (the main file's and the preprocessed program's) of up to
// kKeptTokens each; smaller vectors than kSmallTokens come from malloc.
namespace {

constexpr size_t kSmallTokens = 1024, kKeptBuffers = 2;

using KeptTokenBuffers = ThreadKept<std::vector<std::vector<Token>>>;

}  // namespace

std::vector<Token> tokenBuffer(size_t capacity) {
  std::vector<std::vector<Token>>* kept = KeptTokenBuffers::get();
  std::vector<Token> out;
  if (kept && capacity >= kSmallTokens)
    for (auto& k : *kept)
      if (k.capacity() >= capacity) {
        out = std::move(k);
        std::swap(k, kept->back());
        kept->pop_back();
        break;
      }
  if (out.capacity() < capacity) {
    out.reserve(capacity);
    adviseHugePages(out.data(), out.capacity() * sizeof(Token));
  }
  return out;
}

void keepTokenBuffer(std::vector<Token>&& tokens) {
  std::vector<std::vector<Token>>* kept = KeptTokenBuffers::get();
  if (!kept || tokens.capacity() < kSmallTokens || tokens.capacity() > kKeptTokens) return;
  tokens.clear();
  if (kept->size() < kKeptBuffers) {
    kept->push_back(std::move(tokens));
    return;
  }
  // Full: keep the larger ones.
  auto smallest = std::min_element(kept->begin(), kept->end(),
                                   [](const auto& a, const auto& b) { return a.capacity() < b.capacity(); });
  if (smallest->capacity() < tokens.capacity()) *smallest = std::move(tokens);
}

std::vector<Token> lex(const SourceManager& sm, uint32_t file, DiagList& diags) {
  static const PunctTable puncts;
  std::string_view src = sm.text(file);
  // Dense code has a token per 2-3 bytes, commented code one per 6-8: a
  // vector grown by doubling from too small a start copies and faults in
  // each bigger block, which dominates lexing a large program.
  std::vector<Token> out = tokenBuffer(std::min(src.size() / 3, kMaxFileTokens) + 16);
  size_t i = 0;
  // A UTF-8 byte-order mark at the start is not part of the program.
  if (src.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  bool lineStart = true;
  bool space = false;
  auto loc = [&](size_t off) { return Loc{file, static_cast<uint32_t>(off)}; };

  while (i < src.size()) {
    if (out.size() >= kMaxFileTokens) {
      diags.report(DiagId::LimitExceeded, loc(i),
                   "the file has more than the limit of " + std::to_string(kMaxFileTokens) + " tokens");
      break;
    }
    char c = src[i];
    if (c == '\n') { lineStart = true; space = false; ++i; continue; }
    if (charClass(c) & kBlank) {
      do ++i;
      while (i < src.size() && (charClass(src[i]) & kBlank));
      space = true;
      continue;
    }
    // A backslash before a newline joins lines (translation phase 2).
    if (c == '\\' && (i + 1 < src.size()) && (src[i + 1] == '\n' || src[i + 1] == '\r')) {
      i += (src[i + 1] == '\r' && i + 2 < src.size() && src[i + 2] == '\n') ? 3 : 2;
      space = true;
      continue;
    }
    if (c == '/' && i + 1 < src.size() && src[i + 1] == '/') {
      const void* newline = std::memchr(src.data() + i, '\n', src.size() - i);
      i = newline ? static_cast<size_t>(static_cast<const char*>(newline) - src.data()) : src.size();
      space = true;
      continue;
    }
    if (c == '/' && i + 1 < src.size() && src[i + 1] == '*') {
      size_t end = src.find("*/", i + 2);
      if (end == std::string_view::npos) {
        diags.report(DiagId::UnterminatedComment, loc(i), "unterminated comment", 2);
        i = src.size();
        break;
      }
      // A comment that spans lines still counts as whitespace, not a line break,
      // for the preprocessor: directives must start a line of their own.
      i = end + 2;
      space = true;
      continue;
    }

    if (out.size() == out.capacity() && out.capacity() > kKeptTokens) {
      // A large file denser than a token per 3 bytes: grown here, so that
      // the bigger block asks for huge pages too (tokenBuffer).
      std::vector<Token> bigger = tokenBuffer(2 * out.capacity());
      bigger.insert(bigger.end(), std::make_move_iterator(out.begin()), std::make_move_iterator(out.end()));
      out = std::move(bigger);
    }
    // Built in place: a token assembled aside and copied in costs a
    // store-forwarding stall per token.
    Token& t = out.emplace_back();
    t.loc = loc(i);
    t.atLineStart = lineStart;
    t.leadingSpace = space;
    lineStart = false;
    space = false;
    size_t start = i;

    if (isIdentStart(c)) {
      while (i < src.size() && isIdentChar(src[i])) ++i;
      t.kind = Tok::Identifier;
      if (i - start > kMaxIdentifierLength)
        diags.report(DiagId::LimitExceeded, t.loc,
                     "identifier is longer than the limit of " + std::to_string(kMaxIdentifierLength) + " characters",
                     static_cast<uint32_t>(kMaxIdentifierLength));
    } else if (isDigit(c) || (c == '.' && i + 1 < src.size() && isDigit(src[i + 1]))) {
      // A preprocessing number: digits, letters, dots, and signed exponents.
      bool isFloat = false;
      while (i < src.size()) {
        char d = src[i];
        if ((d == 'e' || d == 'E') && i + 1 < src.size() && (src[i + 1] == '+' || src[i + 1] == '-') &&
            !(src[start] == '0' && start + 1 < src.size() && (src[start + 1] == 'x' || src[start + 1] == 'X'))) {
          i += 2;
          isFloat = true;
          continue;
        }
        // A second dot ends the number: `1..xxx`, `1.0.xxx` and `1.5f.xxx`
        // are literals swizzled (Cg 3.1), not one malformed number.
        if (d == '.' && isFloat && i + 1 < src.size() && isIdentStart(src[i + 1])) break;
        if (d == '.') isFloat = true;
        if (isIdentChar(d) || d == '.') { ++i; continue; }
        break;
      }
      std::string_view s = src.substr(start, i - start);
      bool hex = s.size() > 1 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
      if (!hex && (s.find_first_of("eE") != std::string_view::npos)) isFloat = true;
      if (!hex && !s.empty() && (s.back() == 'f' || s.back() == 'F' || s.back() == 'h' || s.back() == 'H' ||
                                 s.back() == 'x' || s.back() == 'X' || s.back() == 'd' || s.back() == 'D'))
        isFloat = true;
      t.kind = isFloat ? Tok::FloatLiteral : Tok::IntLiteral;
    } else if (c == '"') {
      ++i;
      while (i < src.size() && src[i] != '"' && src[i] != '\n') {
        if (src[i] == '\\' && i + 1 < src.size()) ++i;
        ++i;
      }
      if (i >= src.size() || src[i] != '"') {
        diags.report(DiagId::UnterminatedString, t.loc, "unterminated string literal", 1);
      } else {
        ++i;
      }
      t.kind = Tok::StringLiteral;
    } else {
      if (const Punct* match = puncts.match(src, i)) {
        t.kind = match->kind;
        i += match->length;
      } else {
        // Skip a whole UTF-8 sequence as one invalid character.
        ++i;
        while (i < src.size() && (static_cast<unsigned char>(src[i]) & 0xC0) == 0x80) ++i;
        unsigned char b = static_cast<unsigned char>(c);
        std::string what = b == 0 ? "a NUL byte" : b >= 0x80 ? "a non-ASCII byte" : std::string("'") + c + "'";
        diags.report(DiagId::InvalidCharacter, t.loc, "invalid character " + what + " in the source", 1);
        out.pop_back();
        continue;  // reported once here; the parser never sees it
      }
    }
    t.text = src.substr(start, i - start);
  }
  Token eof;
  eof.kind = Tok::Eof;
  eof.loc = loc(src.size());
  eof.atLineStart = true;
  out.push_back(eof);
  return out;
}

}  // namespace cgvk
