// The names reflection.h gives stages, scalars and types: one spelling for
// cgc's listing, the reflection JSON and the runtime's messages; and the
// value type a name spells, for readers of reflection JSON.
#include "cgvk/reflection.h"

#include <optional>

#include "lex/type_names.h"

namespace cgvk {

const char* stageName(Stage stage) {
  switch (stage) {
    case Stage::Vertex: return "vertex";
    case Stage::Fragment: return "fragment";
    case Stage::Geometry: return "geometry";
    case Stage::TessControl: return "tessellation control";
    case Stage::TessEval: return "tessellation evaluation";
  }
  return "vertex";
}

namespace {
struct PrimitiveRow {
  const char* name;
  uint32_t vertices;
};
constexpr PrimitiveRow kInputPrimitives[] = {
    {"POINT", 1}, {"LINE", 2}, {"LINE_ADJ", 4}, {"TRIANGLE", 3}, {"TRIANGLE_ADJ", 6}};
constexpr const char* kOutputPrimitives[] = {"POINT_OUT", "LINE_OUT", "TRIANGLE_OUT"};
}  // namespace

const char* primitiveName(InputPrimitive p) { return kInputPrimitives[static_cast<size_t>(p)].name; }
const char* primitiveName(OutputPrimitive p) { return kOutputPrimitives[static_cast<size_t>(p)]; }
const char* tessWord(TessDomain d) {
  static constexpr const char* kWords[] = {"QUADS", "TRIANGLES", "ISOLINES"};
  return kWords[static_cast<size_t>(d)];
}
const char* tessWord(TessSpacing s) {
  static constexpr const char* kWords[] = {"SPACE_EQUAL", "SPACE_FRACTIONAL_ODD", "SPACE_FRACTIONAL_EVEN"};
  return kWords[static_cast<size_t>(s)];
}
const char* tessWord(TessOrder o) { return o == TessOrder::Cw ? "ORDER_CW" : "ORDER_CCW"; }
uint32_t primitiveVertices(InputPrimitive p) { return kInputPrimitives[static_cast<size_t>(p)].vertices; }

const char* scalarName(ScalarKind kind) {
  // Cg spells the unsigned scalar `unsigned int`; the other scalars, and the
  // bases of every vector and matrix, as grammar/types.def does.
  if (kind == ScalarKind::UInt) return "unsigned int";
  return scalarBaseName(kind).data();  // a literal of the table: NUL-terminated
}

std::string typeName(const ValueType& type) {
  if (!type.name.empty()) return type.name;
  std::string s = scalarName(type.scalar);
  if (type.matrix) return s + std::to_string(type.rows) + "x" + std::to_string(type.columns);
  if (type.columns > 1) return s + std::to_string(type.columns);
  return s;
}

bool parseValueType(std::string_view name, ValueType* type) {
  std::optional<BuiltinTypeName> t = builtinTypeName(name);
  if (!t || t->kind > BuiltinTypeName::Kind::Matrix) return false;
  *type = ValueType{};
  type->scalar = t->scalar;
  type->rows = t->rows;
  type->columns = t->cols;
  type->matrix = t->kind == BuiltinTypeName::Kind::Matrix;
  type->name = std::string(name);
  return true;
}

}  // namespace cgvk
