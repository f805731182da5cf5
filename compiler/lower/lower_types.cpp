// Types, constants and conversions in SPIR-V.
#include <cmath>
#include <limits>

#include "sema/opaque.h"
#include "lower/lower_impl.h"

namespace cgvk {

uint32_t Lowerer::scalarTypeId(ScalarKind k) {
  switch (k) {
    case ScalarKind::Bool: return b_.typeBool();
    case ScalarKind::Int: return b_.typeInt(true);
    case ScalarKind::UInt: return b_.typeInt(false);
    default: return b_.typeFloat();  // half and fixed lower to 32-bit float (docs/language.md)
  }
}

uint32_t Lowerer::typeId(const Type* t) {
  auto it = typeIds_.find(t);
  if (it != typeIds_.end()) return it->second;
  uint32_t id = 0;
  switch (t->kind) {
    case TypeKind::Void: id = b_.typeVoid(); break;
    case TypeKind::Scalar: id = scalarTypeId(t->scalar); break;
    case TypeKind::Vector: id = t->cols == 1 ? scalarTypeId(t->scalar) : b_.typeVector(scalarTypeId(t->scalar), t->cols); break;
    case TypeKind::Matrix:
      // SPIR-V matrices are float with 2 to 4 columns (SPIR-V 2.16.1); other
      // Cg matrices (int2x2, bool3x3, float1x3, float3x1) are arrays of
      // their rows, which every matrix operation here reads the same way.
      if (!nativeMatrix(t)) {
        id = b_.typeArray(typeId(rowType(t)), t->rows);
        break;
      }
      id = b_.typeMatrix(b_.typeVector(b_.typeFloat(), t->cols), t->rows);
      break;
    case TypeKind::Array: id = b_.typeArray(typeId(t->element), t->arraySize); break;
    case TypeKind::Struct: {
      std::vector<uint32_t> members;
      // A sampler member keeps its place as an int placeholder: the sampler
      // itself is resolved at compile time (lower_samplers.cpp).
      for (const Type* f : t->fields) members.push_back(f->kind == TypeKind::Sampler ? b_.typeInt(true) : typeId(f));
      id = b_.typeStruct(members);
      b_.name(id, t->name);
      for (size_t i = 0; i < t->fieldNames.size(); ++i) b_.memberName(id, static_cast<uint32_t>(i), t->fieldNames[i]);
      break;
    }
    case TypeKind::Sampler: {
      // RECT textures are 2D images addressed in texels (lower_texture.cpp).
      const SamplerImage& image = samplerImage(t->dim);
      id = b_.typeSampledImage(b_.typeImage(image.dim, false, image.arrayed));
      break;
    }
    default:
      id = b_.typeFloat();
      break;
  }
  typeIds_[t] = id;
  return id;
}

uint32_t Lowerer::blockTypeId(const Type* t, BlockLayout layout) {
  auto& cache = blockTypeIds_[layout == BlockLayout::Registers];
  auto it = cache.find(t);
  if (it != cache.end()) return it->second;
  uint32_t id = 0;
  Std140 l = std140Layout(t, layout);
  switch (t->kind) {
    case TypeKind::Scalar:
    case TypeKind::Vector:
      // A register of a Cg buffer: a 4-vector of the kind, whose first
      // components are the value (fromBlock narrows it). Every member then
      // sits where std140 puts a vec4, which GLSL and HLSL can say.
      if (layout == BlockLayout::Registers) {
        id = typeId(types_.vector(t->scalar == ScalarKind::Bool ? ScalarKind::UInt : t->scalar, 4));
        break;
      }
      // Booleans have no size in memory: the block holds them as 32-bit uints.
      id = t->scalar == ScalarKind::Bool ? typeId(types_.withScalar(t, ScalarKind::UInt)) : typeId(t);
      break;
    case TypeKind::Matrix:
      if (layout == BlockLayout::Registers) {  // rows of 16 bytes: std140's matrix
        id = blockTypeId(t, BlockLayout::Std140);
        break;
      }
      if (nativeMatrix(t)) {
        id = typeId(t);
        break;
      }
      // An array of rows, each padded to 16 bytes as a native matrix's are.
      id = b_.typeArray(blockTypeId(rowType(t), layout), t->rows, true);
      b_.decorate(id, spv::DecorationArrayStride, {l.matrixStride});
      break;
    case TypeKind::Array:
      id = b_.typeArray(blockTypeId(t->element, layout), t->arraySize, true);
      b_.decorate(id, spv::DecorationArrayStride, {l.arrayStride});
      break;
    case TypeKind::Struct: {
      // Members holding only samplers have no place in memory (blockField).
      std::vector<uint32_t> members;
      for (const Type* f : t->fields)
        if (holdsData(f)) members.push_back(blockTypeId(f, layout));
      id = b_.typeStruct(members);
      b_.name(id, t->name + (layout == BlockLayout::Registers ? "_buffer" : "_std140"));
      for (size_t i = 0; i < t->fields.size(); ++i) {
        if (!holdsData(t->fields[i])) continue;
        uint32_t m = blockField(t, static_cast<int>(i));
        b_.memberName(id, m, t->fieldNames[i]);
        b_.memberDecorate(id, m, spv::DecorationOffset, {l.fieldOffsets[i]});
        const Type* f = t->fields[i];
        while (f->kind == TypeKind::Array) f = f->element;
        if (f->kind == TypeKind::Matrix && nativeMatrix(f)) {
          b_.memberDecorate(id, m, spv::DecorationColMajor);
          b_.memberDecorate(id, m, spv::DecorationMatrixStride, {16});
        }
      }
      break;
    }
    default:
      id = typeId(t);
      break;
  }
  cache[t] = id;
  return id;
}

uint32_t Lowerer::boolType(const Type* shape) { return typeId(types_.withScalar(shape, ScalarKind::Bool)); }

bool Lowerer::nativeMatrix(const Type* t) {
  return t->kind == TypeKind::Matrix && t->isFloatLike() && t->rows >= 2 && t->cols >= 2;
}

const Type* Lowerer::rowType(const Type* t) { return types_.vector(t->scalar, t->cols); }

std::vector<uint32_t> Lowerer::elementIndices(const Type* t, uint32_t r, uint32_t c) {
  if (t->cols == 1) return {r};  // rows of one component are scalars
  return {r, c};
}

uint32_t Lowerer::constant(const Type* t, double v) {
  uint32_t scalar = 0;
  switch (t->scalar) {
    case ScalarKind::Bool: scalar = b_.constBool(v != 0); break;
    case ScalarKind::Int: scalar = b_.constInt(static_cast<int32_t>(v)); break;
    case ScalarKind::UInt: scalar = b_.constUint(static_cast<uint32_t>(v)); break;
    default: scalar = b_.constFloat(static_cast<float>(v)); break;
  }
  if (t->components() == 1 && t->kind != TypeKind::Matrix) return scalar;
  if (t->kind == TypeKind::Vector) return b_.constComposite(typeId(t), std::vector<uint32_t>(t->cols, scalar));
  const Type* row = types_.vector(t->scalar, t->cols);
  uint32_t r = constant(row, v);
  return b_.constComposite(typeId(t), std::vector<uint32_t>(t->rows, r));
}

namespace {

// `v` as a value of kind `k`, as the device converts it: integers truncate
// toward zero, floats round to 32 bits. False where the device's result is
// not defined (an integer out of its range, a NaN).
bool convertLiteral(double& v, ScalarKind k) {
  v = constantAs(v, k);
  switch (k) {
    case ScalarKind::Bool: return true;
    case ScalarKind::Int: return v >= -2147483648.0 && v <= 2147483647.0;
    case ScalarKind::UInt: return v >= 0 && v <= 4294967295.0;
    default:
      if (!(std::fabs(v) <= std::numeric_limits<float>::max())) return false;  // NaN or past float's range
      v = static_cast<double>(static_cast<float>(v));
      return true;
  }
}

// The components of a scalar, vector or matrix written with literals alone
// (through constructors, initializer lists, conversions and negation), each
// converted as the device would; false where any part is computed.
bool literalComponents(const Expr* e, std::vector<double>& out) {
  const Type* t = e->type;
  if (!t || !(t->kind == TypeKind::Scalar || t->kind == TypeKind::Vector || t->kind == TypeKind::Matrix)) return false;
  const size_t first = out.size();
  bool smears = false;  // a scalar made into a vector: float3(1), or a converted scalar
  switch (e->kind) {
    case ExprKind::IntLit: out.push_back(static_cast<double>(e->intValue)); break;
    case ExprKind::FloatLit: out.push_back(e->floatValue); break;
    case ExprKind::BoolLit: out.push_back(e->boolValue ? 1 : 0); break;
    case ExprKind::Unary:
      if (e->op != Tok::Minus || !literalComponents(e->operands[0].get(), out)) return false;
      for (size_t i = first; i < out.size(); ++i) out[i] = -out[i];
      break;
    case ExprKind::Call:
      if (e->callKind != CallKind::Constructor) return false;
      [[fallthrough]];
    case ExprKind::Convert:
      smears = t->kind == TypeKind::Vector;
      [[fallthrough]];
    case ExprKind::InitList:
      for (auto& o : e->operands)
        if (!literalComponents(o.get(), out)) return false;
      break;
    default: return false;
  }
  if (smears && out.size() - first == 1) out.insert(out.end(), t->components() - 1, out.back());
  if (out.size() - first != t->components()) return false;
  for (size_t i = first; i < out.size(); ++i)
    if (!convertLiteral(out[i], t->scalar)) return false;
  return true;
}

}  // namespace

// A static's initializer as one constant of `t` where it is written with
// literals alone (a lookup table), or 0. The variable then starts with it,
// where a store at the start of main would leave drivers a table that each
// invocation writes before it reads.
uint32_t Lowerer::constantInit(const Expr* e, const Type* t) {
  if (t->kind == TypeKind::Array || t->kind == TypeKind::Struct) {
    const size_t n = t->kind == TypeKind::Array ? t->arraySize : t->fields.size();
    if (e->kind != ExprKind::InitList || e->operands.size() != n) return 0;
    std::vector<uint32_t> parts;
    for (size_t i = 0; i < n; ++i) {
      parts.push_back(constantInit(e->operands[i].get(), t->kind == TypeKind::Array ? t->element : t->fields[i]));
      if (!parts.back()) return 0;
    }
    return b_.constComposite(typeId(t), parts);
  }
  std::vector<double> values;
  const bool scalarToVector = e->kind != ExprKind::InitList && e->type && e->type->components() == 1 &&
                              t->kind == TypeKind::Vector;  // float3 v = 1 (convertValue smears it)
  if (!literalComponents(e, values)) return 0;
  if (scalarToVector) values.assign(t->components(), values[0]);
  if (values.size() != t->components()) return 0;
  const Type* scalar = types_.scalar(t->scalar);
  std::vector<uint32_t> ids;
  for (double& v : values) {
    if (!convertLiteral(v, t->scalar)) return 0;
    ids.push_back(constant(scalar, v));
  }
  if (t->kind == TypeKind::Scalar || t->components() == 1) return t->kind == TypeKind::Matrix ? 0 : ids[0];
  if (t->kind == TypeKind::Vector) return b_.constComposite(typeId(t), ids);
  std::vector<uint32_t> rows;  // a SPIR-V matrix's columns or an array's elements (nativeMatrix)
  for (uint32_t r = 0; r < t->rows; ++r) {
    std::vector<uint32_t> row(ids.begin() + r * t->cols, ids.begin() + (r + 1) * t->cols);
    rows.push_back(t->cols == 1 ? row[0] : b_.constComposite(typeId(rowType(t)), row));
  }
  return b_.constComposite(typeId(t), rows);
}

uint32_t Lowerer::convertValue(uint32_t v, const Type* from, const Type* to) {
  if (from == to || !from->isNumeric() || !to->isNumeric()) return v;
  // Scalar kind first, on the source's shape.
  const Type* mid = types_.withScalar(from, to->scalar);
  bool fromFloat = from->isFloatLike(), toFloat = to->isFloatLike();
  if (from->scalar != to->scalar && !(fromFloat && toFloat)) {
    if (from->kind == TypeKind::Matrix || mid->kind == TypeKind::Matrix) {
      v = perRow(mid, [&](const Type* rowType, uint32_t row) {
        const Type* fromRow = types_.vector(from->scalar, from->cols);
        uint32_t r = b_.value(spv::OpCompositeExtract, typeId(fromRow), {v, row});
        return convertValue(r, fromRow, rowType);
      });
    } else {
      uint32_t mt = typeId(mid);
      auto sk = from->scalar, tk = to->scalar;
      bool fromInt = sk == ScalarKind::Int, fromUint = sk == ScalarKind::UInt;
      if (tk == ScalarKind::Bool) {
        spv::Op ne = fromFloat ? spv::OpFUnordNotEqual : spv::OpINotEqual;
        v = b_.value(ne, mt, {v, constant(from, 0)});
      } else if (sk == ScalarKind::Bool) {
        v = b_.value(spv::OpSelect, mt, {v, constant(mid, 1), constant(mid, 0)});
      } else if (fromFloat) {
        v = b_.value(tk == ScalarKind::UInt ? spv::OpConvertFToU : spv::OpConvertFToS, mt, {v});
      } else if (toFloat) {
        v = b_.value(fromUint ? spv::OpConvertUToF : spv::OpConvertSToF, mt, {v});
      } else if (fromInt || fromUint) {
        v = b_.value(spv::OpBitcast, mt, {v});
      }
    }
  }
  // Then the shape: smear a scalar, or truncate a vector or matrix.
  if (mid->isScalarLike() && !to->isScalarLike()) {
    if (to->kind == TypeKind::Vector) return b_.value(spv::OpCompositeConstruct, typeId(to), std::vector<uint32_t>(to->cols, v));
    uint32_t r = to->cols == 1 ? v : b_.value(spv::OpCompositeConstruct, typeId(rowType(to)), std::vector<uint32_t>(to->cols, v));
    return b_.value(spv::OpCompositeConstruct, typeId(to), std::vector<uint32_t>(to->rows, r));
  }
  // A matrix of one row or one column and a vector of its size (float1x3
  // and float3), or float1x1 and a scalar, convert into each other.
  if ((mid->kind == TypeKind::Matrix) != (to->kind == TypeKind::Matrix) && mid->components() == to->components()) {
    std::vector<uint32_t> parts = components(v, mid);
    if (to->kind != TypeKind::Matrix) return parts.size() == 1 ? parts[0] : b_.value(spv::OpCompositeConstruct, typeId(to), parts);
    return matrixFromComponents(to, parts);
  }
  if (mid->kind == TypeKind::Matrix && to->isScalarLike()) {  // element (0, 0)
    uint32_t first = components(v, mid)[0];
    return to->kind == TypeKind::Vector ? b_.value(spv::OpCompositeConstruct, typeId(to), {first}) : first;
  }
  if (mid->kind == TypeKind::Vector && !mid->isScalarLike()) {
    if (to->isScalarLike()) return b_.value(spv::OpCompositeExtract, typeId(to), {v, 0});
    if (to->cols < mid->cols) {
      std::vector<uint32_t> ops = {v, v};
      for (uint32_t i = 0; i < to->cols; ++i) ops.push_back(i);
      return b_.value(spv::OpVectorShuffle, typeId(to), ops);
    }
  }
  if (mid->kind == TypeKind::Matrix && to->kind == TypeKind::Matrix && (to->rows < mid->rows || to->cols < mid->cols)) {
    std::vector<uint32_t> rows;
    const Type* midRow = types_.vector(mid->scalar, mid->cols);
    const Type* toRow = types_.vector(to->scalar, to->cols);
    for (uint32_t r = 0; r < to->rows; ++r) {
      uint32_t row = b_.value(spv::OpCompositeExtract, typeId(midRow), {v, r});
      rows.push_back(convertValue(row, midRow, toRow));
    }
    return b_.value(spv::OpCompositeConstruct, typeId(to), rows);
  }
  return v;
}

// Any conversion sema allows, explicit casts included: numeric ones, and
// structs, arrays, vectors and matrices taken apart and put together again
// (Checker::explicitlyConverts).
uint32_t Lowerer::castValue(uint32_t v, const Type* from, const Type* to) {
  if (from == to) return v;
  if (from->isNumeric() && to->isNumeric()) return convertValue(v, from, to);
  auto part = [&](const Type* t, uint32_t i) { return b_.value(spv::OpCompositeExtract, typeId(t), {v, i}); };
  if (from->kind == TypeKind::Struct && to->kind == TypeKind::Struct) {
    std::vector<uint32_t> parts;
    for (uint32_t i = 0; i < from->fields.size(); ++i)
      parts.push_back(castValue(part(from->fields[i], i), from->fields[i], to->fields[i]));
    return b_.value(spv::OpCompositeConstruct, typeId(to), parts);
  }
  if (from->kind == TypeKind::Struct) return castValue(part(from->fields[0], 0), from->fields[0], to);
  // Arrays, vectors and matrices: as a list of elements (an array's
  // elements, a vector's components, a matrix's rows).
  std::vector<uint32_t> items;
  const Type* itemFrom = nullptr;
  if (from->kind == TypeKind::Array) {
    itemFrom = from->element;
    for (uint32_t i = 0; i < from->arraySize; ++i) items.push_back(part(from->element, i));
  } else if (from->kind == TypeKind::Matrix) {
    itemFrom = rowType(from);
    for (uint32_t r = 0; r < from->rows; ++r) items.push_back(part(itemFrom, r));
  } else {
    itemFrom = types_.scalar(from->scalar);
    items = components(v, from);
  }
  const Type* itemTo = to->kind == TypeKind::Array    ? to->element
                       : to->kind == TypeKind::Matrix ? rowType(to)
                                                      : types_.scalar(to->scalar);
  for (uint32_t& item : items) item = castValue(item, itemFrom, itemTo);
  if (to->kind == TypeKind::Matrix) {
    std::vector<uint32_t> scalars;
    for (uint32_t item : items)
      for (uint32_t c : components(item, itemTo)) scalars.push_back(c);
    return matrixFromComponents(to, scalars);
  }
  return b_.value(spv::OpCompositeConstruct, typeId(to), items);
}

}  // namespace cgvk
