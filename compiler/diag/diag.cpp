#include <algorithm>
#include "diag/diag.h"

namespace cgvk {

namespace {
const DiagInfo kTable[] = {
#define DIAG(id, code, severity, summary) {code, Severity::severity, summary},
#include "diagnostics.def"
#undef DIAG
};
}  // namespace

const DiagInfo& diagInfo(DiagId id) { return kTable[static_cast<size_t>(id)]; }

bool strictMakesError(std::string_view code) {
  static constexpr DiagId kStrict[] = {
#define DIAG(id, code, severity, summary)
#define STRICT(id) DiagId::id,
#include "diagnostics.def"
#undef DIAG
#undef STRICT
  };
  for (DiagId id : kStrict)
    if (code == diagInfo(id).code) return true;
  return false;
}

const DiagInfo* diagTable(size_t* count) {
  *count = sizeof(kTable) / sizeof(kTable[0]);
  return kTable;
}

size_t DiagList::report(DiagId id, Loc loc, std::string message, uint32_t length) {
  const DiagInfo& info = diagInfo(id);
  Severity sev = info.severity;
  if (sev == Severity::Warning) {
    if (noWarnings) return SIZE_MAX;
    if (warningsAsErrors) sev = Severity::Error;
  }
  if (sev == Severity::Error) {
    if (errors_ >= kMaxErrors) return SIZE_MAX;
    ++errors_;
  }
  Diagnostic d;
  d.severity = sev;
  d.code = info.code;
  d.location = sm_.resolve(loc);
  d.length = length;
  d.message = std::move(message);
  d.sourceLine = std::string(sm_.lineText(loc));
  diags_.push_back(std::move(d));
  return diags_.size() - 1;
}

void DiagList::demoteErrors(size_t from, size_t to, const std::string& why) {
  if (warningsAsErrors) return;
  for (size_t i = from; i < to && i < diags_.size(); ++i) {
    Diagnostic& d = diags_[i];
    if (d.severity != Severity::Error || d.internal) continue;
    // Without warnings it goes when the list is taken: erased now, it would
    // move the diagnostics after it, whose ranges the caller still holds.
    d.severity = Severity::Warning;
    d.message += why;
    if (noWarnings) dropped_.push_back(i);
    --errors_;
  }
}

std::vector<Diagnostic> DiagList::take() {
  // Each index once (a demoted error is a warning, not demoted again), last first.
  std::sort(dropped_.begin(), dropped_.end(), std::greater<>());
  for (size_t i : dropped_)
    if (i < diags_.size()) diags_.erase(diags_.begin() + long(i));
  dropped_.clear();
  return std::move(diags_);
}

void DiagList::note(size_t index, Loc loc, std::string message) {
  if (index >= diags_.size()) return;
  diags_[index].notes.push_back({sm_.resolve(loc), std::move(message)});
}

void DiagList::internal(Loc loc, std::string message) {
  size_t i = report(DiagId::InternalError, loc, "internal compiler error: " + message);
  if (i < diags_.size()) diags_[i].internal = true;
}

}  // namespace cgvk
