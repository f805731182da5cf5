// Placeholder pipeline while the phases land; replaced by the real pipeline.
#include "cgvk/compiler.h"

namespace cgvk {

CompileResult compile(std::string_view, std::string_view fileName, const CompileOptions&) {
  CompileResult r;
  Diagnostic d;
  d.code = "CV900";
  d.location.file = std::string(fileName);
  d.message = "internal compiler error: pipeline not built yet";
  d.internal = true;
  r.diagnostics.push_back(d);
  return r;
}

CompileResult compileFile(const std::string& path, const CompileOptions& options) { return compile("", path, options); }

std::string disassemble(const std::vector<uint32_t>&) { return {}; }

const char* versionString() { return CGVK_VERSION; }

const char* stageName(Stage stage) { return stage == Stage::Vertex ? "vertex" : "fragment"; }

const char* scalarName(ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: return "float";
    case ScalarKind::Half: return "half";
    case ScalarKind::Fixed: return "fixed";
    case ScalarKind::Int: return "int";
    case ScalarKind::UInt: return "unsigned int";
    case ScalarKind::Bool: return "bool";
  }
  return "float";
}

}  // namespace cgvk
