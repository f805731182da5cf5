// The names reflection.h gives stages, scalars and types: one spelling for
// cgc's listing, the reflection JSON and the runtime's messages.
#include "cgvk/reflection.h"

namespace cgvk {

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

std::string typeName(const ValueType& type) {
  if (!type.name.empty()) return type.name;
  std::string s = scalarName(type.scalar);
  if (type.matrix) return s + std::to_string(type.rows) + "x" + std::to_string(type.columns);
  if (type.columns > 1) return s + std::to_string(type.columns);
  return s;
}

}  // namespace cgvk
