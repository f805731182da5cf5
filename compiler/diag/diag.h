// The compiler's internal diagnostics list: stable codes from
// grammar/diagnostics.def, places as Locs, resolved to public Diagnostics
// at the end of a compile.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "cgvk/diagnostics.h"
#include "source/source.h"

namespace cgvk {

// 'name', as messages quote names; built by appending: GCC 12 at -O3 warns
// (-Wrestrict, falsely) of "'" + std::string(name).
inline std::string quoted(std::string_view name) {
  std::string s;
  s.reserve(name.size() + 2);
  s += '\'';
  s += name;
  s += '\'';
  return s;
}

enum class DiagId : uint16_t {
#define DIAG(id, code, severity, summary) id,
#include "diagnostics.def"
#undef DIAG
  Count
};

struct DiagInfo {
  const char* code;
  Severity severity;
  const char* summary;
};

const DiagInfo& diagInfo(DiagId id);
// The whole table, in definition order.
const DiagInfo* diagTable(size_t* count);
// True for a warning that cgc's -strict makes an error (STRICT in the table).
bool strictMakesError(std::string_view code);

class DiagList {
 public:
  explicit DiagList(const SourceManager& sm) : sm_(sm) {}

  // Reports a diagnostic of the table's severity; returns its index so notes can follow.
  size_t report(DiagId id, Loc loc, std::string message, uint32_t length = 1);
  void note(size_t index, Loc loc, std::string message);
  // An internal compiler error: a bug of ours, not the user's.
  void internal(Loc loc, std::string message);

  // Makes the errors among diagnostics [from, to) warnings (never internal
  // errors), their messages followed by `why`; -Werror keeps them errors.
  void demoteErrors(size_t from, size_t to, const std::string& why);

  bool hasErrors() const { return errors_ > 0; }
  size_t errorCount() const { return errors_; }
  // Stops adding errors past this many (keeps runaway recovery bounded).
  static constexpr size_t kMaxErrors = 100;
  bool full() const { return errors_ >= kMaxErrors; }

  bool noWarnings = false;
  bool warningsAsErrors = false;

  // The diagnostics, without the demoted errors that noWarnings drops.
  std::vector<Diagnostic> take();
  const std::vector<Diagnostic>& all() const { return diags_; }

 private:
  const SourceManager& sm_;
  std::vector<Diagnostic> diags_;
  // Demoted errors that -nowarn drops: left in place (the callers hold
  // index ranges into diags_) until take().
  std::vector<size_t> dropped_;
  size_t errors_ = 0;
};

}  // namespace cgvk
