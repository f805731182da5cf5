// Cg's varying semantics, from grammar/semantics.def: the public lookups
// (cgvk/semantics.h) and what only the checker's messages need.
#pragma once

#include <string>
#include <string_view>

#include "cgvk/semantics.h"

namespace cgvk {

const char* semanticUseName(SemanticUse use);

// For a semantic whose base exists with other indices (TEXCOORD8), the
// indices the base has in `use` ("TEXCOORD0-7"); empty otherwise.
std::string semanticIndexRange(std::string_view written, SemanticUse use);

}  // namespace cgvk
