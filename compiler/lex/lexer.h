// The lexer: one source file's text into raw tokens (before preprocessing).
// Comments and whitespace vanish but are remembered as atLineStart and
// leadingSpace; identifiers stay identifiers (keywords are classified by the
// parser); numbers are C preprocessing numbers, checked by the parser.
#pragma once

#include <vector>

#include "diag/diag.h"
#include "lex/token.h"

namespace cgvk {

// Lexes file `file` of `sm`; the result ends with one Tok::Eof.
std::vector<Token> lex(const SourceManager& sm, uint32_t file, DiagList& diags);

// Token vectors of a program's size, kept for the thread's next compile
// (lexer.cpp says why): an empty vector with room for `capacity` tokens,
// a kept one where one is large enough; and the giving back of one that is
// no longer needed (the main file's tokens after preprocessing, the
// program's after parsing).
std::vector<Token> tokenBuffer(size_t capacity);
void keepTokenBuffer(std::vector<Token>&& tokens);
constexpr size_t kKeptTokens = size_t{1} << 19;  // the most a kept vector holds

}  // namespace cgvk
