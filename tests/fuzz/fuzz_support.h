// What the fuzz targets share: the oracle that turns an internal compiler
// error into a crash, so that libFuzzer reports and keeps the input.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cgvk/diagnostics.h"

namespace cgvk::test {

// An internal compiler error is a bug of ours whatever the input was
// (docs/robustness.md): print it and abort, which libFuzzer reports as a crash.
inline void abortOnInternalError(const std::vector<Diagnostic>& diags, const char* what) {
  for (const Diagnostic& d : diags) {
    if (!d.internal) continue;
    std::fprintf(stderr, "%s: internal compiler error: %s\n", what, d.message.c_str());
    std::abort();
  }
}

// Errors must come with a code and a message, or drivers print nothing useful.
inline void abortOnEmptyDiagnostic(const std::vector<Diagnostic>& diags, const char* what) {
  for (const Diagnostic& d : diags) {
    if (d.code.empty() || d.message.empty()) {
      std::fprintf(stderr, "%s: diagnostic without a code or message (code '%s', message '%s')\n", what,
                   d.code.c_str(), d.message.c_str());
      std::abort();
    }
  }
}

}  // namespace cgvk::test
