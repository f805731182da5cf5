// Tokens back to text, for `cgc -E`: each token on the line of its place (the
// macro use, for tokens of an expansion), a space where there was white space
// or where two tokens would otherwise run together, and `#line` markers where
// the file or line jumps.
#include <algorithm>
#include <cctype>

#include "preprocess/pp_internal.h"
#include "preprocess/preprocess.h"

namespace cgvk {

namespace {

// Lines kept as blank lines rather than a #line marker (as GCC does).
constexpr uint32_t kMaxBlankLines = 8;
// Indentation kept at the start of an output line; deeper places are not
// worth a run of spaces.
constexpr uint32_t kMaxIndent = 128;

bool isWordChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

// Whether `a` then `b`, written with nothing between, would lex as other
// tokens: words and numbers run together, and two punctuators may make a third.
bool wouldJoin(std::string_view a, std::string_view b) {
  if (a.empty() || b.empty()) return false;
  char x = a.back(), y = b.front();
  if (isWordChar(x) && isWordChar(y)) return true;
  // 1e followed by + would become one preprocessing number.
  if ((x == 'e' || x == 'E') && (y == '+' || y == '-') && std::isdigit(static_cast<unsigned char>(a.front()))) return true;
  static const char* const kPuncts[] = {
#define TOKEN(id, desc)
#define PUNCT(id, spelling) spelling,
#define KEYWORD(id, spelling)
#include "tokens.def"
#undef TOKEN
#undef PUNCT
#undef KEYWORD
      "//", "/*"};
  char pair[3] = {x, y, 0};
  return std::any_of(std::begin(kPuncts), std::end(kPuncts),
                     [&](const char* p) { return std::string_view(p).size() >= 2 && std::string_view(p).substr(0, 2) == pair; });
}

// Spelled side by side in one file: the lexer already split them, so writing
// them together again is safe.
bool adjacent(const Token& a, const Token& b) {
  return a.loc.file == b.loc.file && a.loc.valid() && a.loc.offset + a.text.size() == b.loc.offset;
}

}  // namespace

std::string tokensToText(const SourceManager& sm, const std::vector<Token>& tokens, bool lineMarkers) {
  std::string out;
  std::string file;
  uint32_t line = 0;
  const Token* prev = nullptr;
  auto marker = [&](const SourceLocation& at) {
    out += "#line " + std::to_string(at.line) + " " + pp::quote(at.file) + "\n";
  };
  for (const Token& t : tokens) {
    if (t.is(Tok::Eof)) break;
    SourceLocation at = sm.resolve(t.where());
    bool startsLine = true;
    if (!prev) {
      if (lineMarkers) marker(at);
      else if (at.line > 1 && at.line - 1 <= kMaxBlankLines) out.append(at.line - 1, '\n');
    } else if (at.file != file || at.line < line || (at.line - line > kMaxBlankLines)) {
      out += '\n';
      if (lineMarkers) marker(at);
    } else if (at.line > line) {
      out.append(at.line - line, '\n');
    } else if (t.atLineStart) {
      out += '\n';
      if (lineMarkers) marker(at);
    } else {
      startsLine = false;
    }
    if (startsLine) {
      out.append(std::min(at.column > 0 ? at.column - 1 : 0, kMaxIndent), ' ');
    } else if (t.leadingSpace || (!adjacent(*prev, t) && wouldJoin(prev->text, t.text))) {
      out += ' ';
    }
    out += t.text;
    file = at.file;
    line = at.line;
    prev = &t;
  }
  if (prev) out += '\n';
  return out;
}

}  // namespace cgvk
