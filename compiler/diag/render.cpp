// Renders diagnostics: cgc's "FILE(LINE) : error CNNNN: message", clang's
// "file:line:col: error: message [CNNNN]" with a caret line, or JSON.
#include <nlohmann/json.hpp>

#include "cgvk/diagnostics.h"

namespace cgvk {

namespace {

const char* severityWord(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

std::string cgcPlace(const SourceLocation& loc) {
  if (loc.file.empty()) return "<command line>";
  if (loc.line == 0) return loc.file;
  return loc.file + "(" + std::to_string(loc.line) + ")";
}

std::string clangPlace(const SourceLocation& loc) {
  if (loc.file.empty()) return "<command line>";
  std::string s = loc.file;
  if (loc.line) s += ":" + std::to_string(loc.line);
  if (loc.column) s += ":" + std::to_string(loc.column);
  return s;
}

void renderCgc(const Diagnostic& d, std::string& out) {
  out += cgcPlace(d.location) + " : " + severityWord(d.severity) + " " + d.code + ": " + d.message + "\n";
  for (const auto& n : d.notes) out += cgcPlace(n.location) + " : note: " + n.message + "\n";
}

void renderClang(const Diagnostic& d, std::string& out) {
  out += clangPlace(d.location) + ": " + severityWord(d.severity) + ": " + d.message + " [" + d.code + "]\n";
  if (!d.sourceLine.empty() && d.location.column > 0) {
    out += d.sourceLine + "\n";
    std::string caret;
    for (uint32_t i = 1; i < d.location.column && i <= d.sourceLine.size(); ++i)
      caret += d.sourceLine[i - 1] == '\t' ? '\t' : ' ';
    caret += '^';
    for (uint32_t i = 1; i < d.length && d.location.column + i <= d.sourceLine.size(); ++i) caret += '~';
    out += caret + "\n";
  }
  for (const auto& n : d.notes) out += clangPlace(n.location) + ": note: " + n.message + "\n";
}

nlohmann::json placeJson(const SourceLocation& loc) {
  return {{"file", loc.file}, {"line", loc.line}, {"column", loc.column}};
}

}  // namespace

std::string renderDiagnostics(const std::vector<Diagnostic>& diags, DiagnosticFormat format) {
  std::string out;
  if (format == DiagnosticFormat::Json) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& d : diags) {
      nlohmann::json j = placeJson(d.location);
      j["severity"] = severityWord(d.severity);
      j["code"] = d.code;
      j["message"] = d.message;
      j["length"] = d.length;
      if (d.internal) j["internal"] = true;
      nlohmann::json notes = nlohmann::json::array();
      for (const auto& n : d.notes) {
        nlohmann::json nj = placeJson(n.location);
        nj["message"] = n.message;
        notes.push_back(nj);
      }
      j["notes"] = notes;
      arr.push_back(j);
    }
    // Messages quote the source, which may hold invalid UTF-8; dump() would
    // throw on it, so bad bytes become U+FFFD instead.
    return arr.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  }
  for (const auto& d : diags) (format == DiagnosticFormat::Cgc ? renderCgc : renderClang)(d, out);
  return out;
}

bool hasErrors(const std::vector<Diagnostic>& diags) {
  for (const auto& d : diags)
    if (d.severity == Severity::Error) return true;
  return false;
}

}  // namespace cgvk
