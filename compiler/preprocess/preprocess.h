// The preprocessor: raw tokens of the main file in, the program's tokens out,
// each remembering where it was spelled and, for macro expansions, the macro
// use it came from. Follows C99 6.10 as Cg's preprocessor does.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "cgvk/compiler.h"
#include "diag/diag.h"
#include "lex/token.h"

namespace cgvk {

struct PreprocessOptions {
  std::vector<Define> defines;            // -D and -U, in command-line order
  std::vector<std::string> includeDirs;   // -I, searched after the including file's folder
};

// A #pragma the preprocessor does not act on itself, kept for later phases
// (e.g. `#pragma parameter NAME "label" default min max step`).
struct Pragma {
  Loc loc;
  std::vector<Token> tokens;  // the tokens after `#pragma`
};

struct PreprocessResult {
  std::vector<Token> tokens;               // ends with one Tok::Eof
  std::vector<std::string> includedFiles;  // every file opened by #include, in order (for depfiles)
  std::vector<Pragma> pragmas;
  // Owns the text of tokens made by the preprocessor (##, #, __LINE__, __FILE__).
  std::shared_ptr<std::deque<std::string>> arena;
};

// Preprocesses file `mainFile` of `sm`; files it includes are added to `sm`.
PreprocessResult preprocess(SourceManager& sm, uint32_t mainFile, const PreprocessOptions& options,
                            DiagList& diags);

// Spells tokens back as text, one output line per source line (cgc -E).
// With `lineMarkers`, emits `#line N "file"` where the source changes (cgc -E without -P).
std::string tokensToText(const SourceManager& sm, const std::vector<Token>& tokens, bool lineMarkers);

}  // namespace cgvk
