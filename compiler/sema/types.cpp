#include "sema/types.h"

#include <string>

#include "lex/type_names.h"

namespace cgvk {

namespace {

// Scalars, vectors and matrices of every scalar kind, up to four by four: one
// immutable set built on first use and shared by every table and thread, so a
// compile neither hashes nor allocates to name float3 or float4x4.
constexpr uint32_t kScalarKinds = static_cast<uint32_t>(ScalarKind::Bool) + 1;
constexpr uint32_t kMaxDim = 4;

struct NumericTypes {
  Type scalars[kScalarKinds];
  Type vectors[kScalarKinds][kMaxDim];            // [kind][components - 1]
  Type matrices[kScalarKinds][kMaxDim][kMaxDim];  // [kind][rows - 1][cols - 1]

  NumericTypes() {
    for (uint32_t k = 0; k < kScalarKinds; ++k) {
      auto kind = static_cast<ScalarKind>(k);
      std::string base(scalarBaseName(kind));
      scalars[k].kind = TypeKind::Scalar;
      scalars[k].scalar = kind;
      scalars[k].name = scalarName(kind);
      for (uint32_t n = 1; n <= kMaxDim; ++n) {
        Type& v = vectors[k][n - 1];
        v.kind = TypeKind::Vector;
        v.scalar = kind;
        v.cols = n;
        v.name = base + std::to_string(n);
        for (uint32_t c = 1; c <= kMaxDim; ++c) {
          Type& m = matrices[k][n - 1][c - 1];
          m.kind = TypeKind::Matrix;
          m.scalar = kind;
          m.rows = n;
          m.cols = c;
          m.name = base + std::to_string(n) + "x" + std::to_string(c);
        }
      }
    }
  }
};

const NumericTypes& numericTypes() {
  static const NumericTypes types;
  return types;
}

bool inDim(uint32_t n) { return n >= 1 && n <= kMaxDim; }

}  // namespace

ValueType Type::valueType() const {
  ValueType v;
  v.scalar = scalar;
  v.rows = kind == TypeKind::Matrix ? rows : 1;
  v.columns = cols;
  v.matrix = kind == TypeKind::Matrix;
  v.name = name;
  return v;
}

TypeTable::TypeTable() {
  Type v;
  v.kind = TypeKind::Void;
  v.name = "void";
  void_ = intern(v);
  Type e;
  e.kind = TypeKind::Error;
  e.name = "<error>";
  error_ = intern(e);
  Type s;
  s.kind = TypeKind::String;
  s.name = "string";
  string_ = intern(s);
}

size_t TypeTable::KeyHash::operator()(const Key& k) const {
  uint64_t h = static_cast<uint64_t>(k.kind) | static_cast<uint64_t>(k.scalar) << 8 | static_cast<uint64_t>(k.dim) << 16 |
               static_cast<uint64_t>(k.rows) << 24 | static_cast<uint64_t>(k.cols) << 32;
  h ^= (static_cast<uint64_t>(k.arraySize) << 40) ^ reinterpret_cast<uintptr_t>(k.element);
  h *= 0x9E3779B97F4A7C15ull;  // Fibonacci hashing spreads the packed fields
  return static_cast<size_t>(h ^ (h >> 29));
}

const Type* TypeTable::find(const Key& key) const {
  auto it = byKey_.find(key);
  return it == byKey_.end() ? nullptr : it->second.get();
}

const Type* TypeTable::intern(Type t) {
  Key key = keyOf(t);
  auto [it, inserted] = byKey_.try_emplace(key);
  if (inserted) it->second = std::make_unique<Type>(std::move(t));
  return it->second.get();
}

// Numeric types up to four by four come from the shared table; every other
// constructor looks its key up first, and the name is spelled only for a new type.
const Type* TypeTable::scalar(ScalarKind k) { return &numericTypes().scalars[static_cast<uint32_t>(k)]; }

const Type* TypeTable::vector(ScalarKind k, uint32_t n) {
  if (inDim(n)) return &numericTypes().vectors[static_cast<uint32_t>(k)][n - 1];
  if (const Type* t = find({TypeKind::Vector, k, SamplerDim::Dim2D, 1, n, 0, nullptr})) return t;
  Type t;
  t.kind = TypeKind::Vector;
  t.scalar = k;
  t.cols = n;
  t.name = std::string(k == ScalarKind::UInt ? "uint" : scalarName(k)) + std::to_string(n);
  return intern(std::move(t));
}

const Type* TypeTable::matrix(ScalarKind k, uint32_t rows, uint32_t cols) {
  if (inDim(rows) && inDim(cols)) return &numericTypes().matrices[static_cast<uint32_t>(k)][rows - 1][cols - 1];
  if (const Type* t = find({TypeKind::Matrix, k, SamplerDim::Dim2D, rows, cols, 0, nullptr})) return t;
  Type t;
  t.kind = TypeKind::Matrix;
  t.scalar = k;
  t.rows = rows;
  t.cols = cols;
  t.name = std::string(k == ScalarKind::UInt ? "uint" : scalarName(k)) + std::to_string(rows) + "x" +
           std::to_string(cols);
  return intern(std::move(t));
}

const Type* TypeTable::withScalar(const Type* shape, ScalarKind k) {
  switch (shape->kind) {
    case TypeKind::Scalar: return scalar(k);
    case TypeKind::Vector: return vector(k, shape->cols);
    case TypeKind::Matrix: return matrix(k, shape->rows, shape->cols);
    default: return shape;
  }
}

const Type* TypeTable::array(const Type* element, uint32_t size) {
  if (const Type* t = find({TypeKind::Array, ScalarKind::Float, SamplerDim::Dim2D, 1, 1, size, element})) return t;
  Type t;
  t.kind = TypeKind::Array;
  t.element = element;
  t.arraySize = size;
  t.elements = element->elements * size;
  t.name = element->name + "[" + std::to_string(size) + "]";
  return intern(std::move(t));
}

const Type* TypeTable::sampler(SamplerDim dim) {
  if (const Type* t = find({TypeKind::Sampler, ScalarKind::Float, dim, 1, 1, 0, nullptr})) return t;
  Type t;
  t.kind = TypeKind::Sampler;
  t.dim = dim;
  t.name = samplerTypeName(dim);
  return intern(std::move(t));
}

const Type* TypeTable::structType(const StructDecl* decl, std::string name, std::vector<const Type*> fields,
                                  std::vector<std::string> names) {
  auto t = std::make_unique<Type>();
  t->kind = TypeKind::Struct;
  t->decl = decl;
  t->name = std::move(name);
  t->fields = std::move(fields);
  t->fieldNames = std::move(names);
  t->elements = 0;
  for (const Type* f : t->fields) t->elements += f->elements;
  structs_.push_back(std::move(t));
  return structs_.back().get();
}

const Type* TypeTable::builtin(std::string_view name) {
  std::optional<BuiltinTypeName> t = builtinTypeName(name);
  if (!t) return nullptr;
  switch (t->kind) {
    case BuiltinTypeName::Kind::Scalar: return scalar(t->scalar);
    case BuiltinTypeName::Kind::Vector: return vector(t->scalar, t->cols);
    case BuiltinTypeName::Kind::Matrix: return matrix(t->scalar, t->rows, t->cols);
    case BuiltinTypeName::Kind::Sampler: return sampler(t->dim);
    case BuiltinTypeName::Kind::Void: return void_;
    case BuiltinTypeName::Kind::String: return string_;
  }
  return nullptr;
}

}  // namespace cgvk
