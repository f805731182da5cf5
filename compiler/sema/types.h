// Cg's types as sema sees them, interned: two equal types are one pointer.
#pragma once

#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "cgvk/reflection.h"

namespace cgvk {

struct StructDecl;

// A compile-time constant's value converted to kind `k`, as the program's
// conversion computes it: integers truncate toward zero, bools are 0 or 1.
inline double constantAs(double v, ScalarKind k) {
  if (k == ScalarKind::Int || k == ScalarKind::UInt) return std::trunc(v);
  if (k == ScalarKind::Bool) return v != 0 ? 1 : 0;
  return v;
}

enum class TypeKind : uint8_t { Void, Scalar, Vector, Matrix, Array, Struct, Sampler, String, Error };

struct Type {
  TypeKind kind = TypeKind::Error;
  ScalarKind scalar = ScalarKind::Float;  // Scalar, Vector, Matrix
  uint32_t rows = 1;                      // Matrix rows
  uint32_t cols = 1;                      // Vector size, Matrix columns
  const Type* element = nullptr;          // Array element
  uint32_t arraySize = 0;                 // Array
  const StructDecl* decl = nullptr;       // Struct
  std::vector<const Type*> fields;        // Struct field types, in order
  std::vector<std::string> fieldNames;
  SamplerDim dim = SamplerDim::Dim2D;     // Sampler
  std::string name;                       // as Cg spells it: "float3", "Light", "float[4]"
  // Numeric values (scalars, vectors, matrices) when flattened: arrays
  // multiply, structs add. Kept so limits need no walk of the type tree,
  // which a struct of two of the previous struct, 40 deep, makes 2^40 long.
  uint64_t elements = 1;

  bool isNumeric() const { return kind == TypeKind::Scalar || kind == TypeKind::Vector || kind == TypeKind::Matrix; }
  bool isScalarLike() const { return kind == TypeKind::Scalar || (kind == TypeKind::Vector && cols == 1); }
  bool isError() const { return kind == TypeKind::Error; }
  // Components of a numeric type: 1, vector size, rows*cols.
  uint32_t components() const {
    return kind == TypeKind::Matrix ? rows * cols : kind == TypeKind::Vector ? cols : 1;
  }
  bool isFloatLike() const {
    return scalar == ScalarKind::Float || scalar == ScalarKind::Half || scalar == ScalarKind::Fixed;
  }
  ValueType valueType() const;
};

// A type as the checked tree's printer shows it (printAst's TypeNamer).
inline std::string printedTypeName(const Type& type) { return type.name; }

class TypeTable {
 public:
  TypeTable();
  const Type* voidType() const { return void_; }
  const Type* error() const { return error_; }
  const Type* string() const { return string_; }
  const Type* scalar(ScalarKind k);
  const Type* vector(ScalarKind k, uint32_t n);
  const Type* matrix(ScalarKind k, uint32_t rows, uint32_t cols);
  // Same shape as `shape` with another scalar kind.
  const Type* withScalar(const Type* shape, ScalarKind k);
  const Type* array(const Type* element, uint32_t size);
  const Type* sampler(SamplerDim dim);
  const Type* structType(const StructDecl* decl, std::string name, std::vector<const Type*> fields,
                         std::vector<std::string> names);
  // Resolves a built-in type name: "float4x4", "half", "sampler2D"; null if not one.
  const Type* builtin(std::string_view name);

 private:
  // What makes a non-struct type itself: two types with equal keys are one.
  struct Key {
    TypeKind kind;
    ScalarKind scalar;
    SamplerDim dim;
    uint32_t rows, cols, arraySize;
    const Type* element;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    size_t operator()(const Key& k) const;
  };
  static Key keyOf(const Type& t) { return {t.kind, t.scalar, t.dim, t.rows, t.cols, t.arraySize, t.element}; }
  // The interned type of `key`, or null; interns `t` (which must have that key).
  const Type* find(const Key& key) const;
  const Type* intern(Type t);
  std::unordered_map<Key, std::unique_ptr<Type>, KeyHash> byKey_;
  std::vector<std::unique_ptr<Type>> structs_;
  const Type* void_;
  const Type* error_;
  const Type* string_;
};

}  // namespace cgvk
