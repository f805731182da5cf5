// The parser: preprocessed tokens into a TranslationUnit. A recursive-descent
// parser following grammar/cg.ebnf; each function names its rule. On a syntax
// error it reports C0000 and resynchronises at the next ';' or '}' so several
// errors are found in one run.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "diag/diag.h"
#include "syntax/ast.h"

namespace cgvk {

// Takes the tokens by value: the parser classifies keywords in place, and a
// caller done with them moves them in (a copy of a 100,000-line program's
// tokens is some 60 MiB).
std::unique_ptr<TranslationUnit> parse(std::vector<Token> tokens, DiagList& diags);

}  // namespace cgvk
