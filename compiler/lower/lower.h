// Lowering: the checked AST and its entry interface into a SPIR-V module,
// with the reflection that describes the module's interface.
#pragma once

#include <vector>

#include "cgvk/compiler.h"
#include "diag/diag.h"
#include "sema/sema.h"

namespace cgvk {

struct LowerOptions {
  VertexOutputMode vertexMode = VertexOutputMode::Graphics;
  uint32_t spirvVersion = 0x00010000;
  // Compute batch mode: invocations per workgroup, vertices an invocation
  // (1, 2 or 4), and 64-bit stores (CompileOptions::computeWideStores).
  uint32_t computeLocalSize = 64;
  uint32_t computeVertices = 1;
  bool computeWideStores = false;
  // Lower calls of user functions that qualify in place (lower_inline.cpp);
  // the entry's body goes into the wrapper either way.
  bool inlineCalls = false;
};

// Returns the module (empty after an error) and fills `reflection`.
std::vector<uint32_t> lower(const TranslationUnit& tu, const EntryInterface& iface, TypeTable& types,
                            const LowerOptions& options, DiagList& diags, Reflection* reflection);

}  // namespace cgvk
