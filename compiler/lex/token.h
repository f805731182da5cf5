// Tokens: the lexer's output, the preprocessor's input and output, the
// parser's input. Kinds come from grammar/tokens.def.
#pragma once

#include <cstdint>
#include <string_view>

#include "source/source.h"

namespace cgvk {

enum class Tok : uint16_t {
#define TOKEN(id, desc) id,
#define PUNCT(id, spelling) id,
#define KEYWORD(id, spelling) id,
#include "tokens.def"
#undef TOKEN
#undef PUNCT
#undef KEYWORD
};

struct Token {
  // The spelling first and the small fields last: 40 bytes, not 48 (a
  // program's tokens are held in vectors of a million and more).
  std::string_view text;  // spelling; points into the source or the preprocessor's arena
  Loc loc;                // where the spelling is
  Loc expansion;          // for tokens from a macro expansion: the macro use; else invalid
  Tok kind = Tok::Eof;
  bool atLineStart = false;
  bool leadingSpace = false;

  // Where diagnostics about this token point: the macro use, or the token itself.
  Loc where() const { return expansion.valid() ? expansion : loc; }
  bool is(Tok k) const { return kind == k; }
};

// "identifier", "'+'": how diagnostics name a token kind.
const char* tokenDescription(Tok kind);
// Keyword kind for an identifier's spelling, or Tok::Identifier.
Tok keywordKind(std::string_view text);
// A binary operator's precedence level, 1 (||) to 10 (* / %), from
// grammar/tokens.def; 0 for a token that is no binary operator.
constexpr int binaryPrecedence(Tok kind) {
  switch (kind) {
#define TOKEN(id, desc)
#define PUNCT(id, spelling)
#define KEYWORD(id, spelling)
#define BINARY_OP(id, level) case Tok::id: return level;
#include "tokens.def"
#undef TOKEN
#undef PUNCT
#undef KEYWORD
#undef BINARY_OP
    default: return 0;
  }
}

}  // namespace cgvk
