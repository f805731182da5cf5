#include "sema/layout.h"

namespace cgvk {

namespace {
uint32_t roundUp(uint32_t v, uint32_t a) { return (v + a - 1) / a * a; }
}  // namespace

Std140 std140Layout(const Type* t, BlockLayout layout) {
  Std140 l;
  if (layout == BlockLayout::Registers && (t->kind == TypeKind::Scalar || t->kind == TypeKind::Vector)) {
    l.align = l.size = 16;
    return l;
  }
  switch (t->kind) {
    case TypeKind::Scalar:
      l.align = l.size = 4;
      break;
    case TypeKind::Vector:
      // vec2: 8; vec3 and vec4: 16 (a vec3 occupies 12 bytes).
      l.align = t->cols == 1 ? 4 : t->cols == 2 ? 8 : 16;
      l.size = 4 * t->cols;
      break;
    case TypeKind::Matrix:
      // R rows, each a vector of C components padded to a vec4 (std140 rule 5/7).
      l.align = 16;
      l.matrixStride = 16;
      l.size = 16 * t->rows;
      break;
    case TypeKind::Array: {
      Std140 e = std140Layout(t->element, layout);
      l.align = roundUp(e.align, 16);
      l.arrayStride = roundUp(e.size, l.align);
      l.matrixStride = e.matrixStride;
      l.size = l.arrayStride * t->arraySize;
      break;
    }
    case TypeKind::Struct: {
      uint32_t offset = 0;
      uint32_t align = 16;
      l.fieldOffsets.reserve(t->fields.size());
      for (const Type* f : t->fields) {
        Std140 fl = std140Layout(f, layout);
        offset = roundUp(offset, fl.align);
        l.fieldOffsets.push_back(offset);
        offset += fl.size;
        align = std::max(align, fl.align);
      }
      l.align = align;
      l.size = roundUp(offset, align);
      break;
    }
    default:
      l.align = 4;
      l.size = 0;
      break;
  }
  return l;
}

}  // namespace cgvk
