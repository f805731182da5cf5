// Diagnostics as values: what the compiler says about a program.
//
// The library never prints; drivers render these lists (cgc style, clang
// style with a caret line, or JSON).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cgvk {

enum class Severity : uint8_t { Note, Warning, Error };

// A resolved place in a source file; line and column are 1-based, 0 = unknown.
struct SourceLocation {
  std::string file;
  uint32_t line = 0;
  uint32_t column = 0;
};

struct DiagnosticNote {
  SourceLocation location;
  std::string message;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;        // stable code, e.g. "C1008" (see grammar/diagnostics.def)
  SourceLocation location;
  uint32_t length = 0;     // characters covered on the line, for the caret line
  std::string message;     // lower-case, one sentence, no trailing full stop
  std::string sourceLine;  // the text of the line, for the caret line
  std::vector<DiagnosticNote> notes;
  bool internal = false;   // an internal compiler error: a bug of ours, not the user's
};

enum class DiagnosticFormat { Cgc, Clang, Json };

// Renders diagnostics as text in the chosen format. Json yields one JSON
// array holding every diagnostic.
std::string renderDiagnostics(const std::vector<Diagnostic>& diags, DiagnosticFormat format);

bool hasErrors(const std::vector<Diagnostic>& diags);

}  // namespace cgvk
