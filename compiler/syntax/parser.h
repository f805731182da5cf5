// The parser: preprocessed tokens into a TranslationUnit. A recursive-descent
// parser following grammar/cg.ebnf; each function names its rule. On a syntax
// error it reports C0000 and resynchronises at the next ';' or '}' so several
// errors are found in one run.
#pragma once

#include <memory>
#include <vector>

#include "diag/diag.h"
#include "syntax/ast.h"

namespace cgvk {

std::unique_ptr<TranslationUnit> parse(const std::vector<Token>& tokens, DiagList& diags);

// True for the names of Cg's built-in types: float, half4, int2x3, bool,
// sampler2D, void, ... (these are not keywords but predefined type names).
bool isBuiltinTypeName(std::string_view name);

}  // namespace cgvk
